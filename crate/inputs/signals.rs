//! Road input signals for one wheel, composable by summation, and road-level helpers that turn a
//! bump, a pothole or an ISO 8608 random road into the four wheels' signals.

use crate::error::ModelError;
use crate::model::{INPUTS, INPUT_NAMES};
use crate::inputs::profile::Track;
use std::f64::consts::PI;
use std::sync::Arc;

/// Longest delay or duration accepted for a signal, s.
pub const MAX_SIGNAL_TIME: f64 = 1.0e6;
/// Largest displacement height accepted, m.
pub const MAX_HEIGHT: f64 = 10.0;

/// The fastest road speed accepted, m/s (720 km/h).
pub const MAX_SPEED: f64 = 200.0;

/// One number of a signal kind: its key in the options, its label, unit and the value a new
/// signal of that kind starts from.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct SignalField {
    /// Its key in a signal object ("height", "frequencyHz").
    pub key: &'static str,
    /// Its name in words ("height", "frequency").
    pub label: &'static str,
    /// Its unit ("m", "s", "Hz", "°", "m/s").
    pub unit: &'static str,
    /// The value a new signal of this kind starts from.
    pub default: f64,
    /// Whether it may be left out (it then takes 0).
    pub optional: bool,
}

/// One kind of wheel signal, as `wheels` takes it: `{ kind, …fields }`.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct SignalKind {
    /// Its `kind` ("step", "halfSine", …).
    pub kind: &'static str,
    /// Its name in words ("half-sine bump").
    pub name: &'static str,
    /// What y(t) is, in words.
    pub description: &'static str,
    /// Its numbers, in the order a link lists them.
    pub fields: &'static [SignalField],
}

const fn field(key: &'static str, label: &'static str, unit: &'static str, default: f64, optional: bool) -> SignalField {
    SignalField { key, label, unit, default, optional }
}

/// Every signal kind with its fields: the one list the options reader and `modelInfo()` share.
/// The starting values are the paper's pulse (0.1 m for 0.05 s) and its impulse (500 m/s), a 5 cm
/// step or hump and a 1 cm sine near the body's bounce frequency.
pub const SIGNAL_KINDS: [SignalKind; 5] = [
    SignalKind { kind: "step", name: "step", description: "y = h from the delay on", fields: &[field("height", "height", "m", 0.05, false), field("delay", "delay", "s", 0.0, true)] },
    SignalKind {
        kind: "pulse",
        name: "rectangular pulse",
        description: "y = h for a duration from the delay on",
        fields: &[field("height", "height", "m", 0.1, false), field("duration", "duration", "s", 0.05, false), field("delay", "delay", "s", 0.0, true)],
    },
    SignalKind {
        kind: "halfSine",
        name: "half-sine bump",
        description: "y = h·sin(π(t − delay)/duration) for a duration from the delay on",
        fields: &[field("height", "height", "m", 0.05, false), field("duration", "duration", "s", 0.1, false), field("delay", "delay", "s", 0.0, true)],
    },
    SignalKind {
        kind: "harmonic",
        name: "harmonic",
        description: "y = a·sin(2πf(t − delay) + φ) from the delay on",
        fields: &[field("amplitude", "amplitude", "m", 0.01, false), field("frequencyHz", "frequency", "Hz", 1.8, false), field("phaseDeg", "phase", "°", 0.0, true), field("delay", "delay", "s", 0.0, true)],
    },
    SignalKind {
        kind: "impulse",
        name: "velocity impulse",
        description: "a road velocity v fed to the tyre damper for a short width while y stays 0 (the paper's ẏ1(0) = 500 m/s)",
        fields: &[field("velocity", "velocity", "m/s", 500.0, false), field("width", "width", "s", 0.001, false), field("delay", "delay", "s", 0.0, true)],
    },
];

/// The signal kind of that name, if there is one.
pub fn signal_kind(kind: &str) -> Option<&'static SignalKind> {
    SIGNAL_KINDS.iter().find(|k| k.kind == kind)
}

/// The sides a bump can be met by, as `road.sides` takes them, in `Sides`'s order.
pub const BUMP_SIDES: [&str; 3] = ["both", "right", "left"];
/// The shapes of a bump, as `road.shape` takes them, in `BumpShape`'s order.
pub const BUMP_SHAPES: [&str; 2] = ["halfSine", "pulse"];

/// One input signal y(t) of a wheel.
#[derive(Debug, Clone)]
pub enum Signal {
    /// y = h for t ≥ delay.
    Step { height: f64, delay: f64 },
    /// y = h for delay ≤ t < delay + duration.
    Pulse { height: f64, duration: f64, delay: f64 },
    /// y = h·sin(π(t − delay)/duration) for delay ≤ t ≤ delay + duration.
    HalfSine { height: f64, duration: f64, delay: f64 },
    /// y = a·sin(2πf(t − delay) + φ) for t ≥ delay.
    Harmonic { amplitude: f64, frequency_hz: f64, phase_deg: f64, delay: f64 },
    /// The paper's ẏ1(0) = 500 m/s case: a road velocity v fed to the tyre damper for `width`
    /// seconds while y stays 0. No road moves like that (ẏ would make y change); what it does is
    /// the force c1·v on the axle end over delay ≤ t < delay + width, an impulse c1·v·width.
    Impulse { velocity: f64, width: f64, delay: f64 },
    /// A road track z(x) (generated or measured) crossed at speed V: y(t) = z(V·t − offset), the
    /// wheel `offset` metres behind the track's origin at t = 0.
    Road { profile: Arc<Track>, speed: f64, offset: f64 },
}

impl Signal {
    /// The displacement y(t).
    pub fn value(&self, t: f64) -> f64 {
        match *self {
            Signal::Step { height, delay } => {
                if t >= delay {
                    height
                } else {
                    0.0
                }
            }
            Signal::Pulse { height, duration, delay } => {
                if t >= delay && t < delay + duration {
                    height
                } else {
                    0.0
                }
            }
            Signal::HalfSine { height, duration, delay } => {
                if t >= delay && t <= delay + duration {
                    height * (PI * (t - delay) / duration).sin()
                } else {
                    0.0
                }
            }
            Signal::Harmonic { amplitude, frequency_hz, phase_deg, delay } => {
                if t >= delay {
                    amplitude * (2.0 * PI * frequency_hz * (t - delay) + phase_deg.to_radians()).sin()
                } else {
                    0.0
                }
            }
            Signal::Impulse { .. } => 0.0,
            Signal::Road { ref profile, speed, offset } => profile.height(speed * t - offset),
        }
    }

    /// The impulse ∫ẏ dt this signal delivers through the tyre damper, when it starts and how
    /// long it lasts.
    pub fn impulse(&self) -> Option<(f64, f64, f64)> {
        match *self {
            Signal::Impulse { velocity, width, delay } => Some((velocity * width, delay, width)),
            _ => None,
        }
    }

    /// The times where y or ẏ is not smooth (a jump or a kink), or where an impulse's road
    /// velocity starts or stops; a road profile has none.
    pub fn breakpoints(&self) -> Vec<f64> {
        match *self {
            Signal::Step { delay, .. } | Signal::Harmonic { delay, .. } => vec![delay],
            Signal::Pulse { duration, delay, .. } | Signal::HalfSine { duration, delay, .. } => vec![delay, delay + duration],
            Signal::Impulse { width, delay, .. } => vec![delay, delay + width],
            Signal::Road { .. } => Vec::new(),
        }
    }

    /// The value at t of the smooth piece of y that contains the time `inside`: between two
    /// breakpoints a and b, with a < inside < b, this is y(a⁺) at t = a and y(b⁻) at t = b, the
    /// one-sided limits an integrator needs on each side of a jump.
    pub fn value_on_piece(&self, t: f64, inside: f64) -> f64 {
        match *self {
            Signal::Step { height, delay } => {
                if inside >= delay {
                    height
                } else {
                    0.0
                }
            }
            Signal::Pulse { height, duration, delay } => {
                if inside >= delay && inside < delay + duration {
                    height
                } else {
                    0.0
                }
            }
            Signal::HalfSine { height, duration, delay } => {
                if inside >= delay && inside <= delay + duration {
                    height * (PI * (t - delay) / duration).sin()
                } else {
                    0.0
                }
            }
            Signal::Harmonic { amplitude, frequency_hz, phase_deg, delay } => {
                if inside >= delay {
                    amplitude * (2.0 * PI * frequency_hz * (t - delay) + phase_deg.to_radians()).sin()
                } else {
                    0.0
                }
            }
            Signal::Impulse { .. } => 0.0,
            Signal::Road { .. } => self.value(t),
        }
    }

    /// ẏ at t on the smooth piece of y that contains `inside` (the derivative of
    /// `value_on_piece`), m/s: zero on a step's or a pulse's flat pieces; a road profile's by a
    /// central difference over 1 mm of road.
    pub fn slope_on_piece(&self, t: f64, inside: f64) -> f64 {
        match *self {
            Signal::Step { .. } | Signal::Pulse { .. } | Signal::Impulse { .. } => 0.0,
            Signal::HalfSine { height, duration, delay } => {
                if inside >= delay && inside <= delay + duration {
                    height * PI / duration * (PI * (t - delay) / duration).cos()
                } else {
                    0.0
                }
            }
            Signal::Harmonic { amplitude, frequency_hz, phase_deg, delay } => {
                if inside >= delay {
                    amplitude * 2.0 * PI * frequency_hz * (2.0 * PI * frequency_hz * (t - delay) + phase_deg.to_radians()).cos()
                } else {
                    0.0
                }
            }
            Signal::Road { ref profile, speed, offset } => {
                let dx = 1e-3;
                let x = speed * t - offset;
                speed * (profile.height(x + dx) - profile.height(x - dx)) / (2.0 * dx)
            }
        }
    }

    /// The road velocity fed to the tyre damper alone (an impulse's v on delay ≤ t < delay +
    /// width), m/s; every other signal's ẏ comes from its y and gives 0 here.
    pub fn damper_velocity(&self, t: f64) -> f64 {
        match *self {
            Signal::Impulse { velocity, width, delay } if t >= delay && t < delay + width => velocity,
            _ => 0.0,
        }
    }

    /// Checks the signal's numbers; `path` names it in messages (e.g. `wheels.y1[0]`).
    pub fn validate(&self, path: &str) -> Result<(), ModelError> {
        let time = |name: &str, v: f64, positive: bool| -> Result<(), ModelError> {
            let ok = v.is_finite() && v <= MAX_SIGNAL_TIME && if positive { v > 0.0 } else { v >= 0.0 };
            if ok {
                Ok(())
            } else {
                let expected = if positive { "a time > 0 and ≤ 1e6 s" } else { "a time ≥ 0 and ≤ 1e6 s" };
                Err(ModelError::option(format!("{path}.{name}"), v, expected).with_range(if positive { f64::MIN_POSITIVE } else { 0.0 }, MAX_SIGNAL_TIME, "s"))
            }
        };
        let height = |name: &str, v: f64| -> Result<(), ModelError> {
            if v.is_finite() && v.abs() <= MAX_HEIGHT {
                Ok(())
            } else {
                Err(ModelError::option(format!("{path}.{name}"), v, "a height from −10 to 10 m").with_range(-MAX_HEIGHT, MAX_HEIGHT, "m"))
            }
        };
        match *self {
            Signal::Step { height: h, delay } => {
                height("height", h)?;
                time("delay", delay, false)
            }
            Signal::Pulse { height: h, duration, delay } | Signal::HalfSine { height: h, duration, delay } => {
                height("height", h)?;
                time("duration", duration, true)?;
                time("delay", delay, false)
            }
            Signal::Harmonic { amplitude, frequency_hz, phase_deg, delay } => {
                height("amplitude", amplitude)?;
                if !(frequency_hz.is_finite() && (0.0..=1e4).contains(&frequency_hz)) {
                    return Err(ModelError::option(format!("{path}.frequencyHz"), frequency_hz, "a frequency from 0 to 10000 Hz").with_range(0.0, 1e4, "Hz"));
                }
                if !(phase_deg.is_finite() && phase_deg.abs() <= 1e6) {
                    return Err(ModelError::option(format!("{path}.phaseDeg"), phase_deg, "a finite phase in degrees, |φ| ≤ 1e6").with_range(-1e6, 1e6, "°"));
                }
                time("delay", delay, false)
            }
            Signal::Impulse { velocity, width, delay } => {
                if !(velocity.is_finite() && velocity.abs() <= 1e4) {
                    return Err(ModelError::option(format!("{path}.velocity"), velocity, "a road velocity from −10000 to 10000 m/s").with_range(-1e4, 1e4, "m/s"));
                }
                time("width", width, true)?;
                if width > 1.0 {
                    return Err(ModelError::option(format!("{path}.width"), width, "a width ≤ 1 s (an impulse is short)").with_range(f64::MIN_POSITIVE, 1.0, "s"));
                }
                time("delay", delay, false)
            }
            Signal::Road { speed, offset, .. } => {
                if !(speed.is_finite() && speed > 0.0 && speed <= MAX_SPEED) {
                    return Err(ModelError::option(format!("{path}.speed"), speed, "a speed > 0 and ≤ 200 m/s").with_range(f64::MIN_POSITIVE, MAX_SPEED, "m/s"));
                }
                if !offset.is_finite() {
                    return Err(ModelError::option(format!("{path}.offset"), offset, "a finite distance"));
                }
                Ok(())
            }
        }
    }
}

/// The signals of the four wheels; each wheel's input is the sum of its list.
#[derive(Debug, Clone, Default)]
pub struct WheelSignals(pub [Vec<Signal>; INPUTS]);

impl WheelSignals {
    /// No input at any wheel.
    pub fn none() -> Self {
        WheelSignals::default()
    }
    /// Validates every signal, naming it as `wheels.y1[0]`.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (r, list) in self.0.iter().enumerate() {
            for (k, s) in list.iter().enumerate() {
                s.validate(&format!("wheels.{}[{k}]", INPUT_NAMES[r]))?;
            }
        }
        Ok(())
    }
    /// Adds the signals of another set.
    pub fn extend(&mut self, other: WheelSignals) {
        for (mine, theirs) in self.0.iter_mut().zip(other.0) {
            mine.extend(theirs);
        }
    }
}

/// Which side of the car meets a bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sides {
    /// Both tracks.
    Both,
    /// Right wheels only (y1, y3).
    Right,
    /// Left wheels only (y2, y4).
    Left,
}

/// The shape of a bump or pothole.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BumpShape {
    /// A smooth half-sine hump.
    HalfSine,
    /// A flat-topped block (or a sharp-edged pothole when negative).
    Pulse,
}

/// A bump of `length` m and `height` m (negative for a pothole), met at `speed` m/s by the given
/// sides; the front wheels meet it at `start` s, the rear ones a wheelbase/V later.
pub fn bump(length: f64, height: f64, speed: f64, sides: Sides, shape: BumpShape, start: f64, wheelbase: f64) -> Result<WheelSignals, ModelError> {
    if !(length.is_finite() && length > 0.0 && length <= 1000.0) {
        return Err(ModelError::option("road.length", length, "a length > 0 and ≤ 1000 m").with_range(f64::MIN_POSITIVE, 1000.0, "m"));
    }
    if !(height.is_finite() && height.abs() <= 1.0 && height != 0.0) {
        return Err(ModelError::option("road.height", height, "a non-zero height from −1 to 1 m (negative: a pothole)"));
    }
    if !(speed.is_finite() && speed >= 0.01 && speed <= MAX_SPEED) {
        return Err(ModelError::option("road.speed", speed, "a speed from 0.01 to 200 m/s").with_range(0.01, MAX_SPEED, "m/s"));
    }
    let duration = length / speed;
    let rear_delay = wheelbase / speed;
    let make = |delay: f64| match shape {
        BumpShape::HalfSine => Signal::HalfSine { height, duration, delay },
        BumpShape::Pulse => Signal::Pulse { height, duration, delay },
    };
    let mut w = WheelSignals::none();
    for r in 0..INPUTS {
        let right = r % 2 == 0;
        let hit = match sides {
            Sides::Both => true,
            Sides::Right => right,
            Sides::Left => !right,
        };
        if hit {
            let delay = start + if r < 2 { 0.0 } else { rear_delay };
            w.0[r].push(make(delay));
        }
    }
    Ok(w)
}

/// The four wheels on a two-track road at speed V: the front wheels `lead` metres behind each
/// track's origin at t = 0, the rear wheels a wheelbase further behind.
pub fn road_profile_wheels(right: Arc<Track>, left: Arc<Track>, speed: f64, lead: f64, wheelbase: f64) -> WheelSignals {
    let mut w = WheelSignals::none();
    w.0[0].push(Signal::Road { profile: right.clone(), speed, offset: lead });
    w.0[1].push(Signal::Road { profile: left.clone(), speed, offset: lead });
    w.0[2].push(Signal::Road { profile: right, speed, offset: lead + wheelbase });
    w.0[3].push(Signal::Road { profile: left, speed, offset: lead + wheelbase });
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_sine_follows_its_definition() {
        let s = Signal::HalfSine { height: 0.05, duration: 0.2, delay: 0.1 };
        assert_eq!(s.value(0.05), 0.0);
        assert!((s.value(0.2) - 0.05).abs() < 1e-15);
        assert!((s.value(0.15) - 0.05 * (PI / 4.0).sin()).abs() < 1e-15);
        assert_eq!(s.value(0.31), 0.0);
    }

    #[test]
    fn bump_delays_the_rear_by_wheelbase_over_speed() {
        let w = bump(0.5, 0.05, 10.0, Sides::Right, BumpShape::HalfSine, 0.0, 3.5).unwrap();
        assert_eq!((w.0[0].len(), w.0[1].len(), w.0[2].len(), w.0[3].len()), (1, 0, 1, 0));
        match w.0[2][0] {
            Signal::HalfSine { delay, duration, .. } => {
                assert!((delay - 0.35).abs() < 1e-12);
                assert!((duration - 0.05).abs() < 1e-12);
            }
            _ => panic!("expected a half-sine"),
        }
        assert!(bump(0.5, 0.0, 10.0, Sides::Both, BumpShape::Pulse, 0.0, 3.5).unwrap_err().to_string().contains("road.height"));
    }

    #[test]
    fn bad_signal_values_are_named() {
        let mut w = WheelSignals::none();
        w.0[1].push(Signal::Pulse { height: 0.1, duration: -1.0, delay: 0.0 });
        assert!(w.validate().unwrap_err().to_string().contains("wheels.y2[0].duration"));
    }
}
