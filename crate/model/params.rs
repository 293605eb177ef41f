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
    /// For an extension's parameter, the parameter whose non-zero value brings it into the model:
    /// itself (kr1, kr2, e, ms) or the seat's mass (ks, cs, ls, bs); none for the paper's 16.
    pub in_play_with: Option<&'static str>,
    /// The values a road car can have, [low, high] in the SI unit: outside them the solver still
    /// answers (it accepts far wider values, see `validate_value`), but no car is built so.
    pub physical_range: [f64; 2],
}

/// The one table of the parameters: each row a parameter's name (the paper's symbol, the JS field
/// and the URL-hash key), kind, LaTeX symbol, default, the range road cars span, whether the
/// default is this project's assumption, its one-line meaning and its field's doc comment. The
/// struct, the names, the ranges, the defaults and `modelInfo()`'s list are all derived from it,
/// so adding a parameter is one row plus its physics. The paper's 16 come first, in its order,
/// then the extensions (anti-roll bars, the body's lateral offset, the driver's seat), whose
/// defaults leave the paper's car unchanged.
///
/// The ranges road cars span (from a small passenger car to a laden light truck, per axle or per
/// corner as the parameter is defined) are this project's choice, bracketing its presets and the
/// usual textbook values; the page warns outside them (the solver accepts far wider values, see
/// `validate_value`). The extensions' reasoning: anti-roll bars up to about three times the roll
/// stiffness 2k·B² a firm car's springs give alone (k = 10⁵ N/m, B = 0.8 m: 1.3×10⁵ N·m/rad); a
/// driver alone (75 kg, ISO 2416, 0.35 m off the centre line) moves a 1000 kg car's G3 by 2.6 cm,
/// a car laden on one side by about 10 cm; seat and driver up to a 150 kg occupant on a 50 kg
/// seat; seat ride frequencies of about 2–6 Hz with 80 kg on the seat (k = m(2πf)²,
/// 1.3×10⁴–1.1×10⁵ N/m) and a seat damping ratio up to about 1; the seat within the wheelbase and
/// the track.
macro_rules! parameter_table {
    (paper { $($paper:tt)* } extensions { $($extension:tt)* }) => {
        parameter_table!(@typescript [$($paper)*] [$($extension)*]);
        parameter_table!(@rows $($paper)* $($extension)*);
    };
    (@typescript [$( $field:ident: $kind:ident, $latex:literal, $default:expr, [$low:expr, $high:expr], $assumed:literal, $description:literal, $doc:literal; )*]
        [$( $xfield:ident: $xkind:ident, $xlatex:literal, $xdefault:expr, [$xlow:expr, $xhigh:expr], $xassumed:literal, $xdescription:literal, $xdoc:literal; )*]) => {
        /// The number of the paper's own parameters, which every caller gives; the rest are optional.
        pub const PAPER_PARAMETER_COUNT: usize = [$( stringify!($field) ),*].len();

        /// The number of parameters.
        pub const PARAMETER_COUNT: usize = [$( stringify!($field) ),* $(, stringify!($xfield) )*].len();

        /// The TypeScript interface of a car's parameters object, from the table: the paper's
        /// parameters required, the extensions' optional (absent, they take their defaults).
        pub const PARAMETERS_TYPESCRIPT: &str = concat!(
            "/** The full-car parameters (paper, section 3), SI units. */\nexport interface CarParameters {\n",
            $( "  /** ", $doc, " */\n  ", stringify!($field), ": number;\n", )*
            $( "  /** ", $xdoc, " */\n  ", stringify!($xfield), "?: number;\n", )*
            "}\n"
        );
    };
    (@rows $( $field:ident: $kind:ident, $latex:literal, $default:expr, [$low:expr, $high:expr], $assumed:literal, $description:literal, $doc:literal; )*) => {
        /// The full-car parameters (paper, section 3), SI units.
        #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
        #[allow(non_snake_case)]
        pub struct Parameters {
            $( #[doc = $doc] pub $field: f64, )*
        }

        /// The parameters' names in the table's order; the index of each is its `Symbol` index.
        pub const PARAMETER_NAMES: [&str; PARAMETER_COUNT] = [$( stringify!($field) ),*];

        /// The parameters' LaTeX symbols in the table's order.
        pub const PARAMETER_LATEX: [&str; PARAMETER_COUNT] = [$( $latex ),*];

        /// Each parameter's row of the table.
        const TABLE: [Row; PARAMETER_COUNT] = [$(
            Row { name: stringify!($field), latex: $latex, kind: ParameterKind::$kind, default: $default, physical_range: [$low, $high], assumed: $assumed, description: $description },
        )*];

        impl Parameters {
            /// Values in the table's order (`PARAMETER_NAMES`).
            pub fn values(&self) -> [f64; PARAMETER_COUNT] {
                [$( self.$field ),*]
            }

            /// The parameters with the given values in the table's order, unvalidated.
            #[allow(non_snake_case)]
            fn from_array(values: [f64; PARAMETER_COUNT]) -> Self {
                let [$( $field ),*] = values;
                Parameters { $( $field ),* }
            }
        }
    };
}

/// One row of the parameter table.
struct Row {
    name: &'static str,
    latex: &'static str,
    kind: ParameterKind,
    default: f64,
    physical_range: [f64; 2],
    assumed: bool,
    description: &'static str,
}


parameter_table! {
    paper {
    m1: Mass, "m_1", 100.0, [20.0, 400.0], false, "front axle mass, tyres included", "Front axle mass, kg.";
    m2: Mass, "m_2", 100.0, [20.0, 400.0], false, "rear axle mass, tyres included", "Rear axle mass, kg.";
    m3: Mass, "m_3", 1000.0, [300.0, 5000.0], false, "body mass: chassis, engine, body and passengers", "Body mass, kg.";
    I1: Inertia, "I_1", 20.0, [1.0, 500.0], false, "front axle roll inertia about G1", "Front axle roll inertia, kg·m².";
    I2: Inertia, "I_2", 20.0, [1.0, 500.0], false, "rear axle roll inertia about G2", "Rear axle roll inertia, kg·m².";
    I3: Inertia, "I_3", 500.0, [50.0, 5000.0], false, "body roll inertia about G3", "Body roll inertia, kg·m².";
    I4: Inertia, "I_4", 1000.0, [200.0, 10_000.0], false, "body pitch inertia about G3", "Body pitch inertia, kg·m².";
    k1: Stiffness, "k_1", 2.0e5, [50_000.0, 1.0e6], false, "stiffness of each tyre", "Tyre stiffness, N/m.";
    k2: Stiffness, "k_2", 0.5e5, [5_000.0, 300_000.0], false, "stiffness of each front suspension spring", "Front suspension stiffness, N/m.";
    k3: Stiffness, "k_3", 0.5e5, [5_000.0, 300_000.0], false, "stiffness of each rear suspension spring", "Rear suspension stiffness, N/m.";
    c1: Damping, "c_1", 100.0, [0.0, 2_000.0], true, "damping of each tyre", "Tyre damping, N·s/m.";
    c2: Damping, "c_2", 2000.0, [0.0, 20_000.0], true, "damping of each front damper", "Front damper, N·s/m.";
    c3: Damping, "c_3", 2000.0, [0.0, 20_000.0], true, "damping of each rear damper", "Rear damper, N·s/m.";
    L1: Length, "L_1", 1.0, [0.3, 4.0], false, "distance of G3 behind the front axle", "G3 behind the front axle, m.";
    L2: Length, "L_2", 2.5, [0.3, 4.0], false, "distance of G3 ahead of the rear axle", "G3 ahead of the rear axle, m.";
    B: Length, "B", 0.75, [0.4, 1.2], false, "half the track: tyres and springs sit at ±B", "Half track, m.";
    }
    extensions {
    kr1: TorsionalStiffness, "k_{r1}", 0.0, [0.0, 200_000.0], false, "front anti-roll bar: torque per radian of body roll relative to the front axle (0: none)", "Front anti-roll bar, N·m/rad (0: none).";
    kr2: TorsionalStiffness, "k_{r2}", 0.0, [0.0, 200_000.0], false, "rear anti-roll bar: torque per radian of body roll relative to the rear axle (0: none)", "Rear anti-roll bar, N·m/rad (0: none).";
    e: Offset, "e", 0.0, [-0.15, 0.15], false, "lateral offset of G3 to the left: right corners at B + e, left at B − e from G3 (0: symmetric)", "Lateral offset of G3 to the left, m (0: the paper's symmetric body).";
    ms: Mass, "m_s", 0.0, [0.0, 200.0], false, "driver's seat with the driver, in addition to m3 (0: no seat)", "Seat and driver mass, kg (0: no seat, seven coordinates).";
    ks: Stiffness, "k_s", SEAT_DEFAULTS[0], [5_000.0, 200_000.0], true, "seat cushion and suspension stiffness", "Seat stiffness, N/m.";
    cs: Damping, "c_s", SEAT_DEFAULTS[1], [0.0, 8_000.0], true, "seat damping", "Seat damping, N·s/m.";
    ls: Offset, "l_s", SEAT_DEFAULTS[2], [-2.5, 2.5], true, "seat ahead of G3 (behind when negative)", "Seat position ahead of G3, m.";
    bs: Offset, "b_s", SEAT_DEFAULTS[3], [-0.8, 0.8], true, "seat to the left of G3 (right when negative)", "Seat position to the left of G3, m.";
    }
}

/// The parameter whose zero value removes the seat and its coordinate.
pub const SEAT_MASS: &str = "ms";

/// The seat's own parameters: part of the model only while it has the seat (ms > 0).
pub const SEAT_PARAMETERS: [&str; 4] = ["ks", "cs", "ls", "bs"];

/// Descriptions of all parameters, in order.
pub fn parameter_info() -> Vec<ParameterInfo> {
    TABLE
        .iter()
        .enumerate()
        .map(|(i, row)| ParameterInfo {
            name: row.name,
            latex: row.latex,
            kind: row.kind,
            unit: row.kind.unit(),
            description: row.description,
            assumed: row.assumed,
            optional: i >= PAPER_PARAMETER_COUNT,
            in_play_with: (i >= PAPER_PARAMETER_COUNT).then(|| if SEAT_PARAMETERS.contains(&row.name) { SEAT_MASS } else { row.name }),
            physical_range: row.physical_range,
        })
        .collect()
}

/// The largest magnitude accepted for any parameter. Far beyond any car, it keeps products of
/// parameters (such as k·L², or the matrix exponential's scaling) finite.
pub const MAX_PARAMETER_VALUE: f64 = 1e12;
/// The smallest positive value accepted for the strictly positive parameters.
pub const MIN_POSITIVE_VALUE: f64 = 1e-9;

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
    /// The paper's car (section 3), with assumed damping: the table's defaults.
    fn default() -> Self {
        Parameters::from_array(std::array::from_fn(|i| TABLE[i].default))
    }
}

impl Parameters {
    /// Builds parameters from values in the table's order, validating each.
    pub fn from_values(v: [f64; PARAMETER_COUNT]) -> Result<Self, ModelError> {
        let p = Parameters::from_array(v);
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
    let Row { name, kind, .. } = TABLE[index];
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
        format!("a finite number with |value| ≤ {} {unit}", crate::numfmt::exponential(MAX_PARAMETER_VALUE, 3))
    } else if allows_zero {
        format!("a finite number ≥ 0 and ≤ {} {unit}", crate::numfmt::exponential(MAX_PARAMETER_VALUE, 3))
    } else {
        format!("a finite number > 0 ({} at least) and ≤ {} {unit}", crate::numfmt::exponential(MIN_POSITIVE_VALUE, 3), crate::numfmt::exponential(MAX_PARAMETER_VALUE, 3))
    };
    let least = if kind.allows_negative() { -MAX_PARAMETER_VALUE } else if allows_zero { 0.0 } else { MIN_POSITIVE_VALUE };
    Err(ModelError::InvalidParameter { field: name.to_string(), value: crate::numfmt::number(value), expected, limits: None }.with_range(least, MAX_PARAMETER_VALUE, unit))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_extension_parameter_names_what_brings_it_into_the_model() {
        let info = parameter_info();
        let with = |name: &str| info.iter().find(|p| p.name == name).unwrap().in_play_with;
        assert_eq!(with("m1"), None);
        assert_eq!(with("kr1"), Some("kr1"));
        assert_eq!(with("e"), Some("e"));
        assert_eq!((with("ms"), with("ks"), with("cs"), with("ls"), with("bs")), (Some("ms"), Some("ms"), Some("ms"), Some("ms"), Some("ms")));
        assert!(info.iter().all(|p| p.optional == p.in_play_with.is_some()));
    }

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
    fn the_typescript_interface_has_one_field_per_parameter_the_papers_required() {
        let fields: Vec<&str> = PARAMETERS_TYPESCRIPT.lines().filter(|l| l.ends_with(": number;")).map(str::trim).collect();
        assert_eq!(fields.len(), PARAMETER_COUNT);
        for (i, (line, name)) in fields.iter().zip(PARAMETER_NAMES).enumerate() {
            let optional = if i < PAPER_PARAMETER_COUNT { "" } else { "?" };
            assert_eq!(*line, format!("{name}{optional}: number;"));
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
