//! The car's parameters under the paper's names, in SI units, with their validation.

use crate::error::ModelError;
use serde::{Deserialize, Serialize};

/// What kind of quantity a parameter is; decides its unit and its admissible range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum ParameterKind {
    /// A mass in kg, > 0.
    Mass,
    /// A mass moment of inertia in kg·m², > 0.
    Inertia,
    /// A spring stiffness in N/m, > 0.
    Stiffness,
    /// A viscous damping coefficient in N·s/m, ≥ 0.
    Damping,
    /// A length in m, > 0.
    Length,
    /// A torsional stiffness in N·m/rad, ≥ 0 (an anti-roll bar; 0 is no bar).
    TorsionalStiffness,
    /// A signed position in m (an offset from G3, either way).
    Offset,
}

impl ParameterKind {
    /// The SI unit as plain text.
    pub fn unit(self) -> &'static str {
        match self {
            ParameterKind::Mass => "kg",
            ParameterKind::Inertia => "kg·m²",
            ParameterKind::Stiffness => "N/m",
            ParameterKind::Damping => "N·s/m",
            ParameterKind::Length | ParameterKind::Offset => "m",
            ParameterKind::TorsionalStiffness => "N·m/rad",
        }
    }

    /// Whether zero is an admissible value: damping, an anti-roll bar and an offset may vanish.
    pub fn allows_zero(self) -> bool {
        matches!(self, ParameterKind::Damping | ParameterKind::TorsionalStiffness | ParameterKind::Offset)
    }

    /// Whether a negative value is admissible (only an offset, which points either way).
    pub fn allows_negative(self) -> bool {
        matches!(self, ParameterKind::Offset)
    }
}

/// Static description of one parameter, for validation messages and the page's inputs.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ParameterInfo {
    /// The paper's name, also the JS field name and the URL-hash key.
    pub name: &'static str,
    /// LaTeX symbol.
    pub latex: &'static str,
    /// Quantity kind.
    pub kind: ParameterKind,
    /// SI unit.
    pub unit: &'static str,
    /// One-line meaning.
    pub description: &'static str,
    /// True where the paper gives no value and the default is an assumption of this project.
    pub assumed: bool,
    /// Present only with the extension it belongs to: absent from a caller's object it takes its
    /// default, and its default leaves the paper's car unchanged.
    pub optional: bool,
    /// The values a road car can have, [low, high] in the SI unit: outside them the solver still
    /// answers (it accepts far wider values, see `validate_value`), but no car is built so.
    pub physical_range: [f64; 2],
}

/// The range of each parameter that road cars span, from a small passenger car to a laden light
/// truck, per axle or per corner as the parameter is defined; chosen by this project to bracket its
/// presets and the usual textbook values. The page warns outside them.
const PHYSICAL_RANGES: [[f64; 2]; PARAMETER_COUNT] = [
    [20.0, 400.0],      // m1: front axle with its tyres
    [20.0, 400.0],      // m2
    [300.0, 5000.0],    // m3: the body
    [1.0, 500.0],       // I1: axle roll inertia
    [1.0, 500.0],       // I2
    [50.0, 5000.0],     // I3: body roll inertia
    [200.0, 10_000.0],  // I4: body pitch inertia
    [50_000.0, 1.0e6],  // k1: tyre
    [5_000.0, 300_000.0], // k2: front spring
    [5_000.0, 300_000.0], // k3: rear spring
    [0.0, 2_000.0],     // c1: tyre damping
    [0.0, 20_000.0],    // c2: front damper
    [0.0, 20_000.0],    // c3: rear damper
    [0.3, 4.0],         // L1
    [0.3, 4.0],         // L2
    [0.4, 1.2],         // B: half the track
    // The extensions, this project's reasoned ranges. Anti-roll bars: up to about three times
    // the roll stiffness 2k·B² that a firm car's springs give alone (k = 10⁵ N/m, B = 0.8 m:
    // 1.3×10⁵ N·m/rad); 0 is no bar.
    [0.0, 200_000.0],   // kr1: front anti-roll bar
    [0.0, 200_000.0],   // kr2: rear anti-roll bar
    // A driver alone (75 kg, ISO 2416, 0.35 m off the centre line) moves a 1000 kg car's G3 by
    // 2.6 cm; a car laden on one side by about 10 cm.
    [-0.15, 0.15],      // e: lateral offset of G3
    // Seat and driver: 0 (no seat) up to a 150 kg occupant on a 50 kg seat.
    [0.0, 200.0],       // ms
    // Seat ride frequencies of about 2–6 Hz with 80 kg on the seat: k = m(2πf)², 1.3×10⁴–1.1×10⁵.
    [5_000.0, 200_000.0], // ks
    // Seat damping ratio up to about 1 for 80 kg on the stiffest seat spring.
    [0.0, 8_000.0],     // cs
    [-2.5, 2.5],        // ls: seat ahead of G3 (behind when negative), within the wheelbase
    [-0.8, 0.8],        // bs: seat left of G3 (right when negative), within the track
];

/// The number of parameters.
pub const PARAMETER_COUNT: usize = 24;

/// The parameters: the paper's 16 in its order, then the extensions (anti-roll bars, the body's
/// lateral offset, the driver's seat). The index of each is its `Symbol` index.
pub const PARAMETER_NAMES: [&str; PARAMETER_COUNT] = [
    "m1", "m2", "m3", "I1", "I2", "I3", "I4", "k1", "k2", "k3", "c1", "c2", "c3", "L1", "L2", "B",
    "kr1", "kr2", "e", "ms", "ks", "cs", "ls", "bs",
];

/// The number of the paper's own parameters, which every caller gives; the rest are optional.
pub const PAPER_PARAMETER_COUNT: usize = 16;

const INFO: [(&str, &str, ParameterKind, &str, bool); PARAMETER_COUNT] = [
    ("m1", "m_1", ParameterKind::Mass, "front axle mass, tyres included", false),
    ("m2", "m_2", ParameterKind::Mass, "rear axle mass, tyres included", false),
    ("m3", "m_3", ParameterKind::Mass, "body mass: chassis, engine, body and passengers", false),
    ("I1", "I_1", ParameterKind::Inertia, "front axle roll inertia about G1", false),
    ("I2", "I_2", ParameterKind::Inertia, "rear axle roll inertia about G2", false),
    ("I3", "I_3", ParameterKind::Inertia, "body roll inertia about G3", false),
    ("I4", "I_4", ParameterKind::Inertia, "body pitch inertia about G3", false),
    ("k1", "k_1", ParameterKind::Stiffness, "stiffness of each tyre", false),
    ("k2", "k_2", ParameterKind::Stiffness, "stiffness of each front suspension spring", false),
    ("k3", "k_3", ParameterKind::Stiffness, "stiffness of each rear suspension spring", false),
    ("c1", "c_1", ParameterKind::Damping, "damping of each tyre", true),
    ("c2", "c_2", ParameterKind::Damping, "damping of each front damper", true),
    ("c3", "c_3", ParameterKind::Damping, "damping of each rear damper", true),
    ("L1", "L_1", ParameterKind::Length, "distance of G3 behind the front axle", false),
    ("L2", "L_2", ParameterKind::Length, "distance of G3 ahead of the rear axle", false),
    ("B", "B", ParameterKind::Length, "half the track: tyres and springs sit at ±B", false),
    ("kr1", "k_{r1}", ParameterKind::TorsionalStiffness, "front anti-roll bar: torque per radian of body roll relative to the front axle (0: none)", false),
    ("kr2", "k_{r2}", ParameterKind::TorsionalStiffness, "rear anti-roll bar: torque per radian of body roll relative to the rear axle (0: none)", false),
    ("e", "e", ParameterKind::Offset, "lateral offset of G3 to the left: right corners at B + e, left at B − e from G3 (0: symmetric)", false),
    ("ms", "m_s", ParameterKind::Mass, "driver's seat with the driver, in addition to m3 (0: no seat)", false),
    ("ks", "k_s", ParameterKind::Stiffness, "seat cushion and suspension stiffness", true),
    ("cs", "c_s", ParameterKind::Damping, "seat damping", true),
    ("ls", "l_s", ParameterKind::Offset, "seat ahead of G3 (behind when negative)", true),
    ("bs", "b_s", ParameterKind::Offset, "seat to the left of G3 (right when negative)", true),
];

/// The parameter whose zero value removes the seat and its coordinate.
pub const SEAT_MASS: &str = "ms";

/// Descriptions of all parameters, in order.
pub fn parameter_info() -> Vec<ParameterInfo> {
    INFO.iter()
        .zip(PHYSICAL_RANGES)
        .enumerate()
        .map(|(i, (&(name, latex, kind, description, assumed), physical_range))| ParameterInfo {
            name,
            latex,
            kind,
            unit: kind.unit(),
            description,
            assumed,
            optional: i >= PAPER_PARAMETER_COUNT,
            physical_range,
        })
        .collect()
}

/// The largest magnitude accepted for any parameter. Far beyond any car, it keeps products of
/// parameters (such as k·L², or the matrix exponential's scaling) finite.
pub const MAX_PARAMETER_VALUE: f64 = 1e12;
/// The smallest positive value accepted for the strictly positive parameters.
pub const MIN_POSITIVE_VALUE: f64 = 1e-9;

/// The full-car parameters (paper, section 3), SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case)]
pub struct Parameters {
    /// Front axle mass, kg.
    pub m1: f64,
    /// Rear axle mass, kg.
    pub m2: f64,
    /// Body mass, kg.
    pub m3: f64,
    /// Front axle roll inertia, kg·m².
    pub I1: f64,
    /// Rear axle roll inertia, kg·m².
    pub I2: f64,
    /// Body roll inertia, kg·m².
    pub I3: f64,
    /// Body pitch inertia, kg·m².
    pub I4: f64,
    /// Tyre stiffness, N/m.
    pub k1: f64,
    /// Front suspension stiffness, N/m.
    pub k2: f64,
    /// Rear suspension stiffness, N/m.
    pub k3: f64,
    /// Tyre damping, N·s/m.
    pub c1: f64,
    /// Front damper, N·s/m.
    pub c2: f64,
    /// Rear damper, N·s/m.
    pub c3: f64,
    /// G3 behind the front axle, m.
    pub L1: f64,
    /// G3 ahead of the rear axle, m.
    pub L2: f64,
    /// Half track, m.
    pub B: f64,
    /// Front anti-roll bar, N·m/rad (0: none).
    pub kr1: f64,
    /// Rear anti-roll bar, N·m/rad (0: none).
    pub kr2: f64,
    /// Lateral offset of G3 to the left, m (0: the paper's symmetric body).
    pub e: f64,
    /// Seat and driver mass, kg (0: no seat, seven coordinates).
    pub ms: f64,
    /// Seat stiffness, N/m.
    pub ks: f64,
    /// Seat damping, N·s/m.
    pub cs: f64,
    /// Seat position ahead of G3, m.
    pub ls: f64,
    /// Seat position to the left of G3, m.
    pub bs: f64,
}

/// Where the assumed damping defaults come from, shown on the page beside them.
pub const DAMPING_SOURCE: &str = "The paper gives no damping. c2 = c3 = 2000 N·s/m gives each corner \
a damping ratio c/(2·sqrt(k·m3/4)) of about 0.28, inside the 0.2–0.4 usual for passenger-car ride \
(T. D. Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 5). Tyres damp little: c1 = 100 N·s/m \
is a small, commonly assumed value. All three are assumptions of this project.";

/// The seat's ks, cs, ls, bs when a caller sets only ms: an 80 kg seat with driver on 40 kN/m is a
/// seat ride frequency of 3.6 Hz, inside the 2–6 Hz of car seats (M. J. Griffin, Handbook of Human
/// Vibration, Academic Press 1990, ch. 13); 800 N·s/m is a damping ratio of 0.22; the driver sits
/// 0.3 m ahead of G3 and 0.35 m to its left (a left-hand-drive car). Assumptions of this project.
pub const SEAT_DEFAULTS: [f64; 4] = [40_000.0, 800.0, 0.3, 0.35];

/// Where the seat's assumed values come from, for the page.
pub const SEAT_SOURCE: &str = "The paper has no seat. With ms > 0 a seat and driver of mass ms stand on the body on a \
spring ks and damper cs at (ls, bs) from G3. ks = 40 000 N/m with ms = 80 kg (a 75 kg ISO 2416 occupant and the seat's \
moving part) gives a seat frequency of 3.6 Hz, within the 2–6 Hz of car seats (M. J. Griffin, Handbook of Human \
Vibration, 1990, ch. 13); cs = 800 N·s/m a damping ratio of 0.22. These are assumptions of this project.";

impl Default for Parameters {
    /// The paper's car (section 3), with assumed damping.
    fn default() -> Self {
        Parameters {
            m1: 100.0,
            m2: 100.0,
            m3: 1000.0,
            I1: 20.0,
            I2: 20.0,
            I3: 500.0,
            I4: 1000.0,
            k1: 2.0e5,
            k2: 0.5e5,
            k3: 0.5e5,
            c1: 100.0,
            c2: 2000.0,
            c3: 2000.0,
            L1: 1.0,
            L2: 2.5,
            B: 0.75,
            kr1: 0.0,
            kr2: 0.0,
            e: 0.0,
            ms: 0.0,
            ks: SEAT_DEFAULTS[0],
            cs: SEAT_DEFAULTS[1],
            ls: SEAT_DEFAULTS[2],
            bs: SEAT_DEFAULTS[3],
        }
    }
}

impl Parameters {
    /// Values in the paper's order (`PARAMETER_NAMES`).
    pub fn values(&self) -> [f64; PARAMETER_COUNT] {
        [
            self.m1, self.m2, self.m3, self.I1, self.I2, self.I3, self.I4, self.k1, self.k2, self.k3,
            self.c1, self.c2, self.c3, self.L1, self.L2, self.B, self.kr1, self.kr2, self.e, self.ms, self.ks,
            self.cs, self.ls, self.bs,
        ]
    }

    /// Builds parameters from values in the paper's order, validating each.
    pub fn from_values(v: [f64; PARAMETER_COUNT]) -> Result<Self, ModelError> {
        let p = Parameters {
            m1: v[0],
            m2: v[1],
            m3: v[2],
            I1: v[3],
            I2: v[4],
            I3: v[5],
            I4: v[6],
            k1: v[7],
            k2: v[8],
            k3: v[9],
            c1: v[10],
            c2: v[11],
            c3: v[12],
            L1: v[13],
            L2: v[14],
            B: v[15],
            kr1: v[16],
            kr2: v[17],
            e: v[18],
            ms: v[19],
            ks: v[20],
            cs: v[21],
            ls: v[22],
            bs: v[23],
        };
        p.validate()?;
        Ok(p)
    }

    /// Value of the parameter with the given name, if there is one.
    pub fn get(&self, name: &str) -> Option<f64> {
        PARAMETER_NAMES.iter().position(|&n| n == name).map(|i| self.values()[i])
    }

    /// A copy with one parameter changed, validated.
    pub fn with(&self, name: &str, value: f64) -> Result<Self, ModelError> {
        let index = PARAMETER_NAMES
            .iter()
            .position(|&n| n == name)
            .ok_or_else(|| ModelError::UnknownField { field: name.to_string(), expected: PARAMETER_NAMES.join(", "), parameter: true })?;
        let mut v = self.values();
        v[index] = value;
        Parameters::from_values(v)
    }

    /// Checks every field: finite; masses, inertias, stiffnesses and lengths > 0; damping ≥ 0.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (i, value) in self.values().iter().enumerate() {
            validate_value(i, *value)?;
        }
        Ok(())
    }

    /// Damping set to zero everywhere, for undamped analyses.
    pub fn undamped(&self) -> Self {
        Parameters { c1: 0.0, c2: 0.0, c3: 0.0, cs: 0.0, ..*self }
    }

    /// Whether any damping coefficient is non-zero.
    pub fn is_damped(&self) -> bool {
        self.c1 > 0.0 || self.c2 > 0.0 || self.c3 > 0.0 || (self.has_seat() && self.cs > 0.0)
    }

    /// Whether the car has the driver's seat (ms > 0), and so an eighth coordinate.
    pub fn has_seat(&self) -> bool {
        self.ms > 0.0
    }
}

/// Validates one value against the range of parameter `index`.
pub fn validate_value(index: usize, value: f64) -> Result<(), ModelError> {
    let (name, _, kind, _, _) = INFO[index];
    // ms may vanish (no seat); otherwise a mass is strictly positive.
    let allows_zero = kind.allows_zero() || name == SEAT_MASS;
    let ok = value.is_finite()
        && value.abs() <= MAX_PARAMETER_VALUE
        && if kind.allows_negative() { true } else if allows_zero { value >= 0.0 } else { value >= MIN_POSITIVE_VALUE };
    if ok {
        return Ok(());
    }
    // The message is written only for a value that fails (validation runs on every recompute).
    let unit = kind.unit();
    let expected = if kind.allows_negative() {
        format!("a finite number with |value| ≤ {} {unit}", crate::text::numfmt::exponential(MAX_PARAMETER_VALUE, 3))
    } else if allows_zero {
        format!("a finite number ≥ 0 and ≤ {} {unit}", crate::text::numfmt::exponential(MAX_PARAMETER_VALUE, 3))
    } else {
        format!("a finite number > 0 ({} at least) and ≤ {} {unit}", crate::text::numfmt::exponential(MIN_POSITIVE_VALUE, 3), crate::text::numfmt::exponential(MAX_PARAMETER_VALUE, 3))
    };
    let least = if kind.allows_negative() { -MAX_PARAMETER_VALUE } else if allows_zero { 0.0 } else { MIN_POSITIVE_VALUE };
    Err(ModelError::InvalidParameter { field: name.to_string(), value: crate::text::numfmt::number(value), expected, limits: None }.with_range(least, MAX_PARAMETER_VALUE, unit))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_lies_within_the_physical_ranges_which_lie_within_the_accepted_ones() {
        for preset in crate::model::presets::presets() {
            for (info, value) in parameter_info().iter().zip(preset.params.values()) {
                let [low, high] = info.physical_range;
                assert!((low..=high).contains(&value), "{} preset: {} = {value} outside [{low}, {high}]", preset.id, info.name);
            }
        }
        for (i, info) in parameter_info().iter().enumerate() {
            for bound in info.physical_range {
                assert!(validate_value(i, bound).is_ok(), "{}: the physical bound {bound} is not accepted", info.name);
            }
        }
    }

    #[test]
    fn defaults_are_the_papers_car() {
        // Paper, section 3.
        let p = Parameters::default();
        assert_eq!((p.m1, p.m2, p.m3), (100.0, 100.0, 1000.0));
        assert_eq!((p.I1, p.I2, p.I3, p.I4), (20.0, 20.0, 500.0, 1000.0));
        assert_eq!((p.k1, p.k2, p.k3), (2e5, 5e4, 5e4));
        assert_eq!((p.L1, p.L2, p.B), (1.0, 2.5, 0.75));
        assert!(p.validate().is_ok());
    }

    #[test]
    fn assumed_damping_gives_a_usual_ride_damping_ratio() {
        let p = Parameters::default();
        let zeta = p.c2 / (2.0 * (p.k2 * p.m3 / 4.0).sqrt());
        assert!((0.2..0.4).contains(&zeta), "corner damping ratio {zeta}");
    }

    #[test]
    fn every_bad_value_names_its_field() {
        let p = Parameters::default();
        for (name, bad) in [("m3", 0.0), ("k1", -1.0), ("B", f64::NAN), ("I4", f64::INFINITY), ("c2", -0.1), ("L1", 1e300)] {
            let err = p.with(name, bad).unwrap_err().to_string();
            assert!(err.contains(name), "{err}");
        }
        assert!(p.with("c1", 0.0).is_ok(), "zero damping is allowed");
        assert!(p.with("zz", 1.0).unwrap_err().to_string().contains("zz"));
    }
}
