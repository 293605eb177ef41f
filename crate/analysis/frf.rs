//! Steady-state response to harmonic road input (paper, section 4): at each frequency solve
//! (K − ω²M + iωC) X = (Ky + iωCy) Y, one decoupled group at a time.

use crate::model::assembly::System;
use crate::error::ModelError;
use crate::model::{MAX_DOF, INPUTS, INPUT_NAMES};
use nalgebra::Complex;
use std::f64::consts::PI;

type C64 = Complex<f64>;

/// Index of the body's bounce x3.
const BODY_BOUNCE: usize = 2;

/// Largest number of frequencies accepted in one call.
pub const MAX_FREQUENCIES: usize = 100_000;
/// Highest frequency accepted, Hz: far above the model's range, still finite in ω².
pub const MAX_FREQUENCY_HZ: f64 = 1.0e4;

/// Largest |phase| accepted for a wheel, degrees.
pub const PHASE_LIMIT_DEG: f64 = 1e6;
/// Smallest amplitude of a driven wheel, m (a nanometre; 0 leaves a wheel undriven). The
/// nondimensional amplitude divides by the reference wheel's amplitude (eq. 24), so with every
/// amplitude at most 10 m the ratio stays within 1e10 and finite: 5e-324 m would give ∞.
pub const MIN_WHEEL_AMPLITUDE: f64 = 1e-9;

/// One wheel's harmonic input y = a·sin(2πft + φ) (eq. 22 with a phase).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude a, m.
    pub amplitude: f64,
    /// Phase φ, degrees.
    pub phase_deg: f64,
}

/// The harmonic inputs of the four wheels; `None` for an undriven wheel.
pub type WheelHarmonics = [Option<Harmonic>; INPUTS];

/// The response at every frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Physical amplitude of each coordinate (m or rad), `[coordinate][frequency]`.
    pub magnitude: Vec<Vec<f64>>,
    /// Nondimensional amplitude (eq. 24): x/ym, λ·L2/ym, B·γ/ym.
    pub amplitude: Vec<Vec<f64>>,
    /// Phase relative to the sine reference, degrees in (−180, 180].
    pub phase_deg: Vec<Vec<f64>>,
    /// Index of the reference wheel (the lowest-numbered driven one).
    pub reference_wheel: usize,
    /// Its amplitude ym.
    pub reference_amplitude: f64,
    /// Frequencies at which an undamped group is resonant (within 1e-9 of a natural frequency):
    /// the response is unbounded and reported as +∞ with phase 0.
    pub unbounded: Vec<f64>,
    /// A controlled car's actuator forces F = −(Gq + iωGv)X, N, `[actuator][frequency]`: their
    /// amplitude (empty for a passive car).
    pub force_magnitude: Vec<Vec<f64>>,
    /// Their phase relative to the sine reference, degrees.
    pub force_phase_deg: Vec<Vec<f64>>,
    /// The ride's outputs' amplitudes, per frequency: the body's vertical acceleration ω²|X3|
    /// (m/s²), the same Wk-weighted (ISO 2631-1), each corner's suspension travel |Z − U| (m) and
    /// each tyre's dynamic load |(k1 + iωc1)(Y − U)| (N).
    pub body_acceleration: Vec<f64>,
    /// See `body_acceleration`.
    pub weighted_body_acceleration: Vec<f64>,
    /// `[corner][frequency]`.
    pub suspension_travel: Vec<Vec<f64>>,
    /// `[wheel][frequency]`.
    pub tyre_load: Vec<Vec<f64>>,
}

/// Validates wheel inputs and returns (reference wheel, its amplitude).
pub fn validate_wheels(wheels: &WheelHarmonics) -> Result<(usize, f64), ModelError> {
    for (r, w) in wheels.iter().enumerate() {
        if let Some(h) = w {
            if !(h.amplitude == 0.0 || (MIN_WHEEL_AMPLITUDE..=10.0).contains(&h.amplitude)) {
                return Err(ModelError::option(format!("wheels.{}.amplitude", INPUT_NAMES[r]), h.amplitude, "0 (undriven) or a number from 1e-9 to 10 m"));
            }
            if !(h.phase_deg.is_finite() && h.phase_deg.abs() <= PHASE_LIMIT_DEG) {
                return Err(ModelError::option(format!("wheels.{}.phaseDeg", INPUT_NAMES[r]), h.phase_deg, "a finite number of degrees, |φ| ≤ 1e6").with_range(-PHASE_LIMIT_DEG, PHASE_LIMIT_DEG, "°"));
            }
        }
    }
    wheels
        .iter()
        .enumerate()
        .find_map(|(r, w)| w.filter(|h| h.amplitude > 0.0).map(|h| (r, h.amplitude)))
        .ok_or_else(|| ModelError::option("wheels", "no wheel with amplitude > 0", "at least one driven wheel (y1..y4) with amplitude > 0"))
}

/// Validates a list of frequencies.
pub fn validate_frequencies(frequencies: &[f64]) -> Result<(), ModelError> {
    if frequencies.is_empty() {
        return Err(ModelError::option("frequenciesHz", "an empty list", "at least one frequency"));
    }
    if frequencies.len() > MAX_FREQUENCIES {
        return Err(ModelError::option("frequenciesHz", format!("{} values", frequencies.len()), format!("at most {MAX_FREQUENCIES} frequencies")));
    }
    for (i, &f) in frequencies.iter().enumerate() {
        if !(f.is_finite() && (0.0..=MAX_FREQUENCY_HZ).contains(&f)) {
            return Err(ModelError::option(format!("frequenciesHz[{i}]"), f, format!("a frequency from 0 to {} Hz", crate::numfmt::number(MAX_FREQUENCY_HZ))).with_range(0.0, MAX_FREQUENCY_HZ, "Hz"));
        }
    }
    Ok(())
}

/// The eq. (24) scale of each coordinate: 1 for displacements, L2 for pitch, B for the rolls.
pub fn nondimensional_scale(system: &System) -> [f64; MAX_DOF] {
    let p = &system.params;
    let mut scale = [1.0; MAX_DOF];
    for (s, c) in scale.iter_mut().zip(&system.model.coordinates) {
        *s = match c.motion {
            crate::model::Motion::Bounce => 1.0,
            crate::model::Motion::Pitch => p.L2,
            crate::model::Motion::Roll => p.B,
        };
    }
    scale
}

/// Complex amplitudes X (physical) of every coordinate at one circular frequency ω;
/// `None` when the dynamic stiffness is singular (undamped resonance).
pub fn complex_response(system: &System, omega: f64, wheels: &WheelHarmonics) -> Option<[C64; MAX_DOF]> {
    let y = phasors(wheels);
    let mut out = [C64::new(0.0, 0.0); MAX_DOF];
    let mut matrix = [C64::new(0.0, 0.0); MAX_DOF * MAX_DOF];
    let mut rhs = [C64::new(0.0, 0.0); MAX_DOF];
    for idx in &system.groups {
        if !solve_group(system, idx, omega, &y, &mut matrix, &mut rhs) {
            return None;
        }
        for (r, &i) in idx.iter().enumerate() {
            out[i] = rhs[r];
        }
    }
    Some(out)
}

/// The input phasors Y_r = a_r·e^{iφ_r} (sine reference).
fn phasors(wheels: &WheelHarmonics) -> [C64; INPUTS] {
    let mut y = [C64::new(0.0, 0.0); INPUTS];
    for (r, w) in wheels.iter().enumerate() {
        if let Some(h) = w {
            y[r] = C64::from_polar(h.amplitude, h.phase_deg.to_radians());
        }
    }
    y
}

/// Builds and solves one group's system at ω; the solution is left in `rhs[..n]`.
fn solve_group(system: &System, idx: &[usize], omega: f64, y: &[C64; INPUTS], matrix: &mut [C64], rhs: &mut [C64]) -> bool {
    let n = idx.len();
    let w2 = omega * omega;
    for (r, &i) in idx.iter().enumerate() {
        for (c, &j) in idx.iter().enumerate() {
            matrix[r * n + c] = C64::new(system.loop_stiffness[(i, j)] - w2 * system.mass[(i, j)], omega * system.loop_damping[(i, j)]);
        }
        let mut s = C64::new(0.0, 0.0);
        for (k, yk) in y.iter().enumerate() {
            s += C64::new(system.input_stiffness[(i, k)], omega * system.input_damping[(i, k)]) * yk;
        }
        rhs[r] = s;
    }
    // Symmetric scaling by the row maxima, so that a stiff tyre beside a soft spring (k1 ≫ k2)
    // does not swamp the soft rows in the elimination.
    let mut scaling = [1.0f64; MAX_DOF];
    for r in 0..n {
        let big = (0..n).map(|c| matrix[r * n + c].re.abs() + matrix[r * n + c].im.abs()).fold(0.0, |m, s| if s > m { s } else { m });
        scaling[r] = if big > 0.0 && big.is_finite() { 1.0 / big.sqrt() } else { 1.0 };
    }
    for r in 0..n {
        for c in 0..n {
            matrix[r * n + c] *= scaling[r] * scaling[c];
        }
        rhs[r] *= scaling[r];
    }
    let solved = crate::linalg::solve_in_place(&mut matrix[..n * n], &mut rhs[..n], n) && rhs[..n].iter().all(|x| x.re.is_finite() && x.im.is_finite());
    for r in 0..n {
        rhs[r] *= scaling[r];
    }
    solved
}

/// The natural circular frequencies of the groups that have no damping at all (None for a
/// damped group): only there is a response unbounded, exactly at those frequencies.
fn undamped_resonances(system: &System) -> Vec<Option<Vec<f64>>> {
    let undamped: Vec<bool> = system
        .groups
        .iter()
        .map(|idx| system.feedback.is_none() && idx.iter().all(|&i| idx.iter().all(|&j| system.damping[(i, j)] == 0.0) && (0..INPUTS).all(|r| system.input_damping[(i, r)] == 0.0)))
        .collect();
    // The modes are needed only where a group has no damping at all.
    let modes = if undamped.contains(&true) { crate::analysis::modal::natural_modes(system).unwrap_or_default() } else { Vec::new() };
    undamped
        .iter()
        .enumerate()
        .map(|(g, &u)| u.then(|| modes.iter().filter(|m| m.group == g + 1).map(|m| m.omega).collect()))
        .collect()
}

/// The steady-state frequency response at the given frequencies (Hz).
///
/// The same road under all four wheels, in phase, at 0 Hz: no spring changes its length, so the
/// car rises as a whole by the road's amplitude and neither pitches nor rolls.
///
/// ```
/// use fullcar::analysis::frf::{frequency_response, Harmonic};
/// use fullcar::{Parameters, System};
/// let car = System::new(&Parameters::default()).unwrap();
/// let road = Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 });
/// let response = frequency_response(&car, &[0.0], &[road; 4]).unwrap();
/// for bounce in 0..3 {
///     // x1, x2, x3: 0.01 m, and eq. (24)'s x/ym = 1.
///     assert!((response.magnitude[bounce][0] - 0.01).abs() < 1e-12);
///     assert!((response.amplitude[bounce][0] - 1.0).abs() < 1e-9);
/// }
/// for rotation in 3..7 {
///     assert!(response.magnitude[rotation][0] < 1e-12); // λ, γ1, γ2, γ
/// }
/// ```
pub fn frequency_response(system: &System, frequencies_hz: &[f64], wheels: &WheelHarmonics) -> Result<FrequencyResponse, ModelError> {
    validate_frequencies(frequencies_hz)?;
    let (reference_wheel, reference_amplitude) = validate_wheels(wheels)?;
    let scale = nondimensional_scale(system);
    let count = frequencies_hz.len();
    let n = system.n();
    let mut magnitude = vec![vec![0.0; count]; n];
    let mut amplitude = vec![vec![0.0; count]; n];
    let mut phase_deg = vec![vec![0.0; count]; n];
    let mut unbounded = Vec::new();
    let y = phasors(wheels);
    let mut matrix = [C64::new(0.0, 0.0); MAX_DOF * MAX_DOF];
    let mut rhs = [C64::new(0.0, 0.0); MAX_DOF];
    let resonances = undamped_resonances(system);
    let actuators = if system.feedback.is_some() { INPUTS } else { 0 };
    let kinematics = crate::model::assembly::Kinematics::of(system);
    let (k1, c1) = (system.params.k1, system.params.c1);
    let mut body_acceleration = vec![0.0; count];
    let mut weighted_body_acceleration = vec![0.0; count];
    let mut suspension_travel = vec![vec![0.0; count]; INPUTS];
    let mut tyre_load = vec![vec![0.0; count]; INPUTS];
    let mut force_magnitude = vec![vec![0.0; count]; actuators];
    let mut force_phase_deg = vec![vec![0.0; count]; actuators];
    let mut x_all = [C64::new(0.0, 0.0); MAX_DOF];
    for (k, &f) in frequencies_hz.iter().enumerate() {
        let omega = 2.0 * PI * f;
        let mut singular = false;
        for (g, idx) in system.groups.iter().enumerate() {
            let at_resonance = resonances[g].as_ref().is_some_and(|w| w.iter().any(|&wn| (omega - wn).abs() <= 1e-9 * wn));
            if !at_resonance && solve_group(system, idx, omega, &y, &mut matrix, &mut rhs) {
                for (r, &i) in idx.iter().enumerate() {
                    let x = rhs[r];
                    x_all[i] = x;
                    // hypot: a response of 1e-170 m must not square to 0.
                    let m = x.norm();
                    magnitude[i][k] = m;
                    amplitude[i][k] = m * scale[i] / reference_amplitude;
                    phase_deg[i][k] = if m > 0.0 { x.arg().to_degrees() } else { 0.0 };
                }
            } else {
                singular = true;
                for &i in idx {
                    magnitude[i][k] = f64::INFINITY;
                    amplitude[i][k] = f64::INFINITY;
                    phase_deg[i][k] = 0.0;
                }
            }
        }
        if singular {
            unbounded.push(f);
        }
        if singular {
            body_acceleration[k] = f64::INFINITY;
            weighted_body_acceleration[k] = f64::INFINITY;
            for r in 0..INPUTS {
                suspension_travel[r][k] = f64::INFINITY;
                tyre_load[r][k] = f64::INFINITY;
            }
        } else {
            let a = (x_all[BODY_BOUNCE] * (omega * omega)).norm();
            body_acceleration[k] = a;
            weighted_body_acceleration[k] = a * crate::weighting::Weighting::Wk.magnitude(f);
            let tyre = C64::new(k1, omega * c1);
            for r in 0..INPUTS {
                let (mut s, mut u) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
                for i in 0..n {
                    s += x_all[i] * kinematics.bu[r][i];
                    u += x_all[i] * kinematics.axle[r][i];
                }
                suspension_travel[r][k] = s.norm();
                tyre_load[r][k] = (tyre * (y[r] - u)).norm();
            }
        }
        if let Some(feedback) = &system.feedback {
            for a in 0..INPUTS {
                let force: C64 = (0..n).map(|i| -C64::new(feedback.gain_q[a][i], omega * feedback.gain_v[a][i]) * x_all[i]).sum();
                let m = if singular { f64::INFINITY } else { force.norm() };
                force_magnitude[a][k] = m;
                force_phase_deg[a][k] = if m > 0.0 && m.is_finite() { force.arg().to_degrees() } else { 0.0 };
            }
        }
    }
    Ok(FrequencyResponse {
        frequency_hz: frequencies_hz.to_vec(),
        magnitude,
        amplitude,
        phase_deg,
        reference_wheel,
        reference_amplitude,
        unbounded,
        force_magnitude,
        force_phase_deg,
        body_acceleration,
        weighted_body_acceleration,
        suspension_travel,
        tyre_load,
    })
}

/// The wheel phases of a sinusoidal road of wavelength L (eq. 21: f = V/L): the rear wheels meet
/// the same crest (L1 + L2)/V later, a phase lag of 360°·(L1 + L2)/L whatever the speed.
/// The names of the sinusoidal road's track patterns as `tracks` takes them, in `Tracks`'s order.
pub const TRACK_PATTERNS: [&str; 3] = ["inPhase", "antiPhase", "rightOnly"];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tracks {
    /// Left and right tracks identical: bounce and pitch only.
    InPhase,
    /// Left track shifted by half a wavelength: roll as well.
    AntiPhase,
    /// Only the right wheels (y1, y3) see the undulation.
    RightOnly,
}

/// Wheel inputs for a sinusoidal road of wavelength `wavelength` and amplitude `amplitude`.
pub fn road_wheels(system: &System, wavelength: f64, amplitude: f64, tracks: Tracks) -> Result<WheelHarmonics, ModelError> {
    if !(wavelength.is_finite() && wavelength >= 0.01 && wavelength <= 1e4) {
        return Err(ModelError::option("wavelength", wavelength, "a wavelength from 0.01 to 10000 m").with_range(0.01, 1e4, "m"));
    }
    if !(MIN_WHEEL_AMPLITUDE..=10.0).contains(&amplitude) {
        return Err(ModelError::option("amplitude", amplitude, "an amplitude from 1e-9 to 10 m").with_range(MIN_WHEEL_AMPLITUDE, 10.0, "m"));
    }
    let wheelbase = system.params.L1 + system.params.L2;
    let rear_lag = -360.0 * wheelbase / wavelength;
    // The wheels' phases are inputs too (|φ| ≤ 1e6°, with 180° more on an anti-phase track): a
    // short wavelength under a long car exceeds that, and the wavelength is what to change.
    if rear_lag.abs() + 180.0 > PHASE_LIMIT_DEG {
        let shortest = 360.0 * wheelbase / (PHASE_LIMIT_DEG - 180.0);
        return Err(ModelError::option(
            "wavelength",
            wavelength,
            format!("a wavelength ≥ {} m for this car's wheelbase of {} m (the rear wheels' phase lag 360°·(L1 + L2)/L stays within 1e6°)", crate::numfmt::exponential(shortest, 3), crate::numfmt::number(wheelbase)),
        ).with_min(shortest, "m"));
    }
    let left = match tracks {
        Tracks::InPhase => Some(0.0),
        Tracks::AntiPhase => Some(180.0),
        Tracks::RightOnly => None,
    };
    let h = |phase: f64| Some(Harmonic { amplitude, phase_deg: phase });
    Ok([h(0.0), left.and_then(|l| h(l)), h(rear_lag), left.and_then(|l| h(l + rear_lag))])
}

/// The steady motion at one frequency, physical units, for animating the forced response.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedShape {
    /// The frequency, Hz.
    pub frequency_hz: f64,
    /// Amplitude of each of the car's coordinates, m or rad.
    pub amplitude: Vec<f64>,
    /// Phase of each coordinate relative to the sine input, degrees.
    pub phase_deg: Vec<f64>,
    /// Nondimensional amplitude of each coordinate (eq. 24): x/ym, λ·L2/ym, B·γ/ym.
    pub nondimensional: Vec<f64>,
    /// True at an undamped resonance (the amplitudes are then +∞).
    pub unbounded: bool,
}

/// The steady motion at `frequency_hz` under the given wheel inputs.
pub fn forced_shape(system: &System, frequency_hz: f64, wheels: &WheelHarmonics) -> Result<ForcedShape, ModelError> {
    if !(frequency_hz.is_finite() && (0.0..=MAX_FREQUENCY_HZ).contains(&frequency_hz)) {
        return Err(ModelError::option("frequencyHz", frequency_hz, format!("a frequency from 0 to {} Hz", crate::numfmt::number(MAX_FREQUENCY_HZ))).with_range(0.0, MAX_FREQUENCY_HZ, "Hz"));
    }
    let r = frequency_response(system, &[frequency_hz], wheels)?;
    Ok(ForcedShape { frequency_hz, amplitude: r.magnitude.iter().map(|m| m[0]).collect(), phase_deg: r.phase_deg.iter().map(|p| p[0]).collect(), nondimensional: r.amplitude.iter().map(|a| a[0]).collect(), unbounded: !r.unbounded.is_empty() })
}

/// A sinusoidal road of one wavelength crossed at a range of speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSpeedOptions {
    /// Wavelength L, m.
    pub wavelength: f64,
    /// Speeds V, m/s.
    pub speeds_mps: Vec<f64>,
    /// Road amplitude, m.
    pub amplitude: f64,
    /// How the two tracks relate.
    pub tracks: Tracks,
}

/// The speed at which the road excites one natural mode: V = f·L (eq. 21).
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeed {
    /// The mode's group.
    pub group: usize,
    /// The mode's id ("1.1") and label ("1.1 body bounce"), as the mode table names it.
    pub id: String,
    /// See `id`.
    pub label: String,
    /// Its natural frequency, Hz.
    pub frequency_hz: f64,
    /// f·L, m/s.
    pub speed_mps: f64,
}

/// The response over the speeds, with the rear wheels' lag and the critical speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSpeedResponse {
    /// The frequency response at f = V/L for each speed.
    pub response: FrequencyResponse,
    /// The speeds, m/s.
    pub speed_mps: Vec<f64>,
    /// The rear wheels meet each crest (L1 + L2)/V later: a lag of 360°·(L1 + L2)/L.
    pub rear_lag_deg: f64,
    /// One per natural mode.
    pub critical_speeds: Vec<CriticalSpeed>,
}

/// The response to a sinusoidal road of one wavelength over a range of speeds (eq. 21: f = V/L);
/// `modes` names the critical speeds.
pub fn road_speed_response(system: &System, options: &RoadSpeedOptions, modes: &crate::analysis::modal::ModeTable) -> Result<RoadSpeedResponse, ModelError> {
    let RoadSpeedOptions { wavelength, ref speeds_mps, amplitude, tracks } = *options;
    if speeds_mps.is_empty() {
        return Err(ModelError::option("speedsMps", "an empty list", "at least one speed"));
    }
    for (i, &v) in speeds_mps.iter().enumerate() {
        if !(v.is_finite() && (0.0..=200.0).contains(&v)) {
            return Err(ModelError::option(format!("speedsMps[{i}]"), v, "a speed from 0 to 200 m/s").with_range(0.0, 200.0, "m/s"));
        }
    }
    let wheels = road_wheels(system, wavelength, amplitude, tracks)?;
    let frequencies: Vec<f64> = speeds_mps.iter().map(|v| v / wavelength).collect();
    if let Some(i) = frequencies.iter().position(|&f| f > MAX_FREQUENCY_HZ) {
        return Err(ModelError::option(
            format!("speedsMps[{i}]"),
            speeds_mps[i],
            format!("a speed whose excitation V/L stays within {} Hz on this {} m wavelength", crate::numfmt::number(MAX_FREQUENCY_HZ), crate::numfmt::number(wavelength)),
        ));
    }
    let response = frequency_response(system, &frequencies, &wheels)?;
    let critical_speeds = modes
        .modes
        .iter()
        .map(|m| CriticalSpeed { group: m.mode.group, id: m.id.clone(), label: m.label.clone(), frequency_hz: m.mode.frequency_hz, speed_mps: m.mode.frequency_hz * wavelength })
        .collect();
    Ok(RoadSpeedResponse { response, speed_mps: speeds_mps.clone(), rear_lag_deg: -wheels[2].map_or(0.0, |h| h.phase_deg), critical_speeds })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::modal::natural_modes;
    use crate::model::params::Parameters;

    fn all_wheels(amplitude: f64) -> WheelHarmonics {
        [Some(Harmonic { amplitude, phase_deg: 0.0 }); 4]
    }

    fn front_right(amplitude: f64) -> WheelHarmonics {
        [Some(Harmonic { amplitude, phase_deg: 0.0 }), None, None, None]
    }

    #[test]
    fn static_limit_all_wheels_equal_lifts_the_car_rigidly() {
        // Closed form: with every wheel raised by a, the static solution is x = a, rotations 0.
        let sys = System::new(&Parameters::default()).unwrap();
        let r = frequency_response(&sys, &[0.0, 1e-4], &all_wheels(0.02)).unwrap();
        for k in 0..2 {
            for i in 0..3 {
                assert!((r.amplitude[i][k] - 1.0).abs() < 1e-6, "x{} = {}", i + 1, r.amplitude[i][k]);
            }
            for i in 3..7 {
                assert!(r.amplitude[i][k] < 1e-6);
            }
        }
    }

    #[test]
    fn peaks_sit_at_the_natural_frequencies_with_light_damping() {
        let p = Parameters { c1: 0.0, c2: 50.0, c3: 50.0, ..Parameters::default() };
        let sys = System::new(&p).unwrap();
        let modes = natural_modes(&sys).unwrap();
        let freqs: Vec<f64> = (1..=3000).map(|i| i as f64 * 0.01).collect();
        let right = [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None];
        let r = frequency_response(&sys, &freqs, &right).unwrap();
        // Body bounce x3 peaks at the fundamental; body roll at the lowest roll mode.
        let argmax = |v: &[f64], lo: f64, hi: f64| {
            let mut best = (0.0, 0.0);
            for (k, &f) in freqs.iter().enumerate() {
                if f >= lo && f <= hi && v[k] > best.1 {
                    best = (f, v[k]);
                }
            }
            best.0
        };
        let f1 = modes[0].frequency_hz;
        let roll = modes.iter().find(|m| m.group == 2).unwrap().frequency_hz;
        assert!((argmax(&r.amplitude[2], 0.5, 3.0) - f1).abs() < 0.02);
        assert!((argmax(&r.amplitude[6], 1.5, 3.0) - roll).abs() < 0.02);
        for m in &modes {
            // Right-side input drives both axles and both groups: every mode shows a peak of its
            // dominant coordinate, within a window narrower than the gap to its neighbour.
            let dominant = (0..7).max_by(|&a, &b| m.shape[a].abs().total_cmp(&m.shape[b].abs())).unwrap();
            let peak = argmax(&r.magnitude[dominant], m.frequency_hz - 0.07, m.frequency_hz + 0.07);
            assert!((peak - m.frequency_hz).abs() < 0.03, "mode {} Hz, peak at {}", m.frequency_hz, peak);
        }
    }

    #[test]
    fn the_papers_findings_for_front_right_input_hold() {
        // Paper, section 4, front right wheel driven (eq. 22): x1, x3 and λ peak near the
        // fundamental 1.795 Hz and the rolls near 2.129 Hz; the rear axle moves much less than the
        // front; the body roll lies between the two axle rolls and is negligible at high
        // frequency. (Its claims that x̃1 ≈ x̃3 at resonance and that the pitch is small do not
        // follow from its matrices; see `derivation::errata`.)
        let sys = System::new(&Parameters::default()).unwrap();
        let freqs: Vec<f64> = (1..=2500).map(|i| i as f64 * 0.01).collect();
        let r = frequency_response(&sys, &freqs, &front_right(0.01)).unwrap();
        let at = |f: f64| freqs.iter().position(|&x| (x - f).abs() < 1e-9).unwrap();
        let peak = |i: usize, below: f64| {
            let k = (0..at(below)).max_by(|&a, &b| r.amplitude[i][a].total_cmp(&r.amplitude[i][b])).unwrap();
            (freqs[k], r.amplitude[i][k])
        };
        for i in [0, 2, 3] {
            let (f, _) = peak(i, 3.0);
            assert!((f - 1.795).abs() < 0.25, "coordinate {i} peaks at {f} Hz");
        }
        for i in 4..7 {
            let (f, _) = peak(i, 3.0);
            assert!((f - 2.129).abs() < 0.15, "roll coordinate {i} peaks at {f} Hz");
        }
        let (_, front) = peak(0, 25.0);
        let (_, rear) = peak(1, 25.0);
        assert!(rear < 0.2 * front, "rear axle {rear} much less than front {front}");
        for f in [0.5, 1.0, 3.0, 4.0, 6.0, 8.0, 11.0, 15.0] {
            let k = at(f);
            let (g1, g2, g) = (r.amplitude[4][k], r.amplitude[5][k], r.amplitude[6][k]);
            assert!(g2 < g && g < g1, "at {f} Hz body roll {g} between axle rolls {g2} and {g1}");
        }
        let k = at(19.0);
        assert!(r.amplitude[6][k] < 0.05 * r.amplitude[4][k]);
    }

    #[test]
    fn in_the_fundamental_mode_the_axle_moves_a_quarter_as_much_as_the_body() {
        // Why the paper's "x̃1 ≈ x̃3 at resonance" is not reproduced: with k1 = 4·k2 the tyre
        // compresses little, so the front axle follows only ~k2/(k1 + k2) of the body's corner.
        let sys = System::new(&Parameters::default()).unwrap();
        let m = &crate::analysis::modal::natural_modes(&sys).unwrap()[0];
        let ratio = m.shape[0] / m.shape[2];
        assert!(ratio > 0.15 && ratio < 0.4, "x1/x3 = {ratio}");
    }

    #[test]
    fn solution_satisfies_the_complex_equations() {
        let sys = System::new(&Parameters::default()).unwrap();
        let omega = 2.0 * PI * 3.3;
        let wheels = [Some(Harmonic { amplitude: 0.01, phase_deg: 30.0 }), Some(Harmonic { amplitude: 0.02, phase_deg: -70.0 }), None, Some(Harmonic { amplitude: 0.005, phase_deg: 0.0 })];
        let x = complex_response(&sys, omega, &wheels).unwrap();
        let y = phasors(&wheels);
        for i in 0..MAX_DOF {
            let mut lhs = C64::new(0.0, 0.0);
            for j in 0..MAX_DOF {
                lhs += C64::new(sys.stiffness[(i, j)] - omega * omega * sys.mass[(i, j)], omega * sys.damping[(i, j)]) * x[j];
            }
            let mut rhs = C64::new(0.0, 0.0);
            for k in 0..INPUTS {
                rhs += C64::new(sys.input_stiffness[(i, k)], omega * sys.input_damping[(i, k)]) * y[k];
            }
            assert!((lhs - rhs).norm() < 1e-9 * rhs.norm().max(1.0));
        }
    }

    #[test]
    fn undamped_exact_resonance_is_reported_not_nan() {
        let p = Parameters::default().undamped();
        let sys = System::new(&p).unwrap();
        let f = natural_modes(&sys).unwrap()[0].frequency_hz;
        let r = frequency_response(&sys, &[f, 1.0], &front_right(0.01)).unwrap();
        assert_eq!(r.unbounded, vec![f]);
        assert!(r.amplitude[0][0].is_infinite());
        assert!(r.amplitude.iter().flatten().all(|a| !a.is_nan()));
        assert!(r.phase_deg.iter().flatten().all(|a| a.is_finite()));
        assert!(r.amplitude[0][1].is_finite());
    }

    #[test]
    fn rejects_bad_options_by_name() {
        let sys = System::new(&Parameters::default()).unwrap();
        let e = frequency_response(&sys, &[1.0, f64::NAN], &front_right(0.01)).unwrap_err();
        assert!(e.to_string().contains("frequenciesHz[1]"));
        let e = frequency_response(&sys, &[1.0], &[None; 4]).unwrap_err();
        assert!(e.to_string().contains("wheels"));
        let e = frequency_response(&sys, &[], &front_right(0.01)).unwrap_err();
        assert!(e.to_string().contains("frequenciesHz"));
    }

    #[test]
    fn a_reference_amplitude_below_a_nanometre_is_refused_by_name_and_one_above_answers_finitely() {
        let sys = System::new(&Parameters::default()).unwrap();
        // 5e-324 m on the reference wheel and 1 cm on another made x/ym overflow to ∞ (eq. 24).
        let mut wheels = front_right(5e-324);
        wheels[1] = Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 });
        let e = frequency_response(&sys, &[1.0], &wheels).unwrap_err();
        assert_eq!(e.field(), Some("wheels.y1.amplitude"), "{e}");
        assert!(e.to_string().contains("1e-9"), "{e}");
        assert_eq!(road_wheels(&sys, 10.0, 5e-324, Tracks::InPhase).unwrap_err().field(), Some("amplitude"));
        // At the bound the response is linear in the input: a nanometre alone gives the same
        // nondimensional amplitude as a centimetre alone, and 10 m beside it stays finite.
        let frequencies = [0.5, 1.8, 11.0];
        let small = frequency_response(&sys, &frequencies, &front_right(MIN_WHEEL_AMPLITUDE)).unwrap();
        let large = frequency_response(&sys, &frequencies, &front_right(0.01)).unwrap();
        for (a, b) in small.amplitude.iter().flatten().zip(large.amplitude.iter().flatten()) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-300), "{a} against {b}");
        }
        let mut mixed = front_right(MIN_WHEEL_AMPLITUDE);
        mixed[3] = Some(Harmonic { amplitude: 10.0, phase_deg: 0.0 });
        let r = frequency_response(&sys, &frequencies, &mixed).unwrap();
        assert!(r.amplitude.iter().flatten().all(|a| a.is_finite()) && r.unbounded.is_empty());
    }

    #[test]
    fn in_phase_road_excites_no_roll_and_anti_phase_does() {
        let sys = System::new(&Parameters::default()).unwrap();
        let w = road_wheels(&sys, 10.0, 0.01, Tracks::InPhase).unwrap();
        let r = frequency_response(&sys, &[2.0], &w).unwrap();
        assert!(r.amplitude[6][0] < 1e-12 && r.amplitude[2][0] > 0.1);
        let w = road_wheels(&sys, 10.0, 0.01, Tracks::AntiPhase).unwrap();
        let r = frequency_response(&sys, &[2.0], &w).unwrap();
        assert!(r.amplitude[6][0] > 0.1 && r.amplitude[2][0] < 1e-12);
    }
}
