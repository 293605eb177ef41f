//! The 7-DOF full-car model (paper, section 2) as data: bodies and their coordinates, attachment
//! points given in terms of the coordinates, and the springs and dampers between points.
//! The matrices are not written here; `assembly` derives them from this description.
//!
//! The layer's other modules: `params` (the car's numbers and their ranges), `symbolic` (the small
//! polynomial algebra), `assembly` (M, C, K, Ky, Cy from the elements) and `presets`. The model's
//! facts for the page (`modelInfo()`) are gathered above every layer, in `crate::info`.

pub mod assembly;
pub mod params;
pub mod presets;
#[cfg(test)]
pub mod reference;
pub mod symbolic;

use symbolic::Poly;

/// The most generalized coordinates a car has: the paper's seven and the seat's bounce. Arrays on
/// the hot paths have this size; a car uses the first `System::n()` entries.
pub const MAX_DOF: usize = 8;
/// The paper's car's number of coordinates.
pub const PAPER_DOF: usize = 7;
/// Number of road inputs.
pub const INPUTS: usize = 4;

/// The coordinates in the paper's order X1..X7 (eq. 8 renaming), then the seat's xs: a car has
/// the first n of them.
pub const DOF_NAMES: [&str; MAX_DOF] = ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma", "xs"];
/// LaTeX of each coordinate.
pub const DOF_LATEX: [&str; MAX_DOF] = ["x_1", "x_2", "x_3", "\\lambda", "\\gamma_1", "\\gamma_2", "\\gamma", "x_s"];
/// The road inputs: y1 front right, y2 front left, y3 rear right, y4 rear left.
pub const INPUT_NAMES: [&str; INPUTS] = ["y1", "y2", "y3", "y4"];
/// LaTeX of each road input.
pub const INPUT_LATEX: [&str; INPUTS] = ["y_1", "y_2", "y_3", "y_4"];
/// The four corners in input order.
pub const CORNER_NAMES: [&str; INPUTS] = ["front right", "front left", "rear right", "rear left"];
/// The actuators of a controlled car, one per corner in input order (`crate::analysis::control`).
pub const ACTUATOR_NAMES: [&str; INPUTS] = ["F1", "F2", "F3", "F4"];
/// LaTeX of each actuator's force.
pub const ACTUATOR_LATEX: [&str; INPUTS] = ["F_1", "F_2", "F_3", "F_4"];
/// Plain Unicode symbol of each actuator's force.
pub const ACTUATOR_PLAIN: [&str; INPUTS] = ["F₁", "F₂", "F₃", "F₄"];

/// One matrix of the equations of motion M q̈ + C q̇ + K q = Ky y + Cy ẏ + Bu F, as the page names it.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct MatrixInfo {
    /// Its key in the results ("M", "Ky", "Bu").
    pub key: &'static str,
    /// LaTeX symbol.
    pub latex: &'static str,
    /// What it is ("mass matrix").
    pub name: &'static str,
    /// What its columns are: "dofs" (the coordinates), "inputs" (the wheels' road) or "actuators".
    pub columns: &'static str,
    /// The quantity behind its entries: "mass", "damping", "stiffness" or "lever".
    pub quantity: &'static str,
}

/// The matrices of the equations of motion, in the order the page shows them.
pub const MATRICES: [MatrixInfo; 6] = [
    MatrixInfo { key: "M", latex: "M", name: "mass matrix", columns: "dofs", quantity: "mass" },
    MatrixInfo { key: "C", latex: "C", name: "damping matrix", columns: "dofs", quantity: "damping" },
    MatrixInfo { key: "K", latex: "K", name: "stiffness matrix", columns: "dofs", quantity: "stiffness" },
    MatrixInfo { key: "Ky", latex: "K_y", name: "road-displacement input matrix", columns: "inputs", quantity: "stiffness" },
    MatrixInfo { key: "Cy", latex: "C_y", name: "road-velocity input matrix", columns: "inputs", quantity: "damping" },
    MatrixInfo { key: "Bu", latex: "B_u", name: "actuator input matrix (each corner's row minus its axle end's)", columns: "actuators", quantity: "lever" },
];

/// Whether a coordinate is a displacement or a rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// Vertical displacement, m.
    Bounce,
    /// Rotation about the longitudinal axis, rad.
    Roll,
    /// Rotation about the lateral axis, rad.
    Pitch,
}

/// One generalized coordinate with the inertia that multiplies its acceleration.
#[derive(Debug, Clone)]
pub struct Coordinate {
    /// JS name (`x1`, `lambda`, …).
    pub name: &'static str,
    /// LaTeX symbol.
    pub latex: &'static str,
    /// Index of the body it belongs to.
    pub body: usize,
    /// Kind of motion.
    pub motion: Motion,
    /// The parameter that is its inertia (mass or moment of inertia).
    pub inertia: &'static str,
    /// What moves, in the one wording every panel uses ("front axle bounce", "body pitch").
    pub description: &'static str,
    /// Plain Unicode symbol ("x₁", "λ").
    pub plain: &'static str,
    /// Plain Unicode symbol of the nondimensional coordinate of eq. (24) ("x̃₁", "λ̃").
    pub nondimensional: &'static str,
    /// LaTeX of the nondimensional coordinate ("\\tilde{x}_1").
    pub nondimensional_latex: &'static str,
    /// Which way is positive ("up", "front up", "left up").
    pub positive: &'static str,
}

impl Motion {
    /// The lower-case name: "bounce", "pitch" or "roll".
    pub fn name(self) -> &'static str {
        match self {
            Motion::Bounce => "bounce",
            Motion::Pitch => "pitch",
            Motion::Roll => "roll",
        }
    }

    /// The SI unit of a coordinate with this motion: "m" or "rad".
    pub fn unit(self) -> &'static str {
        match self {
            Motion::Bounce => "m",
            Motion::Pitch | Motion::Roll => "rad",
        }
    }
}

/// Which axle a wheel is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axle {
    /// The front axle (G1, at L1 ahead of G3).
    Front,
    /// The rear axle (G2, at L2 behind G3).
    Rear,
}

/// Which side of the car a wheel is on, looking forward.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The right side, at −B.
    Right,
    /// The left side, at +B.
    Left,
}

/// One road input (wheel) of the model.
#[derive(Debug, Clone, Copy)]
pub struct Wheel {
    /// JS name (`y1`…`y4`).
    pub name: &'static str,
    /// LaTeX symbol.
    pub latex: &'static str,
    /// Plain Unicode symbol ("y₁").
    pub plain: &'static str,
    /// The corner in words ("front right").
    pub corner: &'static str,
    /// Its axle.
    pub axle: Axle,
    /// Its side.
    pub side: Side,
    /// Two-letter short name ("FR").
    pub short: &'static str,
}

impl Axle {
    /// "front" or "rear".
    pub fn name(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }
}

impl Side {
    /// "right" or "left".
    pub fn name(self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }
}

/// The four wheels in input order: y1 front right, y2 front left, y3 rear right, y4 rear left.
pub const WHEELS: [Wheel; INPUTS] = [
    Wheel { name: "y1", latex: "y_1", plain: "y₁", corner: "front right", axle: Axle::Front, side: Side::Right, short: "FR" },
    Wheel { name: "y2", latex: "y_2", plain: "y₂", corner: "front left", axle: Axle::Front, side: Side::Left, short: "FL" },
    Wheel { name: "y3", latex: "y_3", plain: "y₃", corner: "rear right", axle: Axle::Rear, side: Side::Right, short: "RR" },
    Wheel { name: "y4", latex: "y_4", plain: "y₄", corner: "rear left", axle: Axle::Rear, side: Side::Left, short: "RL" },
];

/// The paper's table of natural frequencies (section 3), Hz, by mode id "group.order": for
/// comparison only, never used in a computation.
pub const PAPER_TABLE: [(&str, f64); PAPER_DOF] =
    [("1.1", 1.795), ("1.2", 3.869), ("1.3", 11.290), ("1.4", 11.446), ("2.1", 2.129), ("2.2", 18.873), ("2.3", 18.904)];

/// The paper's tabulated frequency for a mode id, if the table has one.
pub fn paper_frequency(id: &str) -> Option<f64> {
    PAPER_TABLE.iter().find(|(i, _)| *i == id).map(|&(_, f)| f)
}

/// The name of a group of coordinates from the motions in it: "bounce and pitch", "roll", or
/// "bounce, pitch and roll" for a car whose groups do not decouple.
pub fn group_name(coordinates: &[Coordinate], indices: &[usize]) -> String {
    let present: Vec<&str> = [Motion::Bounce, Motion::Pitch, Motion::Roll]
        .into_iter()
        .filter(|m| indices.iter().any(|&i| coordinates.get(i).is_some_and(|c| c.motion == *m)))
        .map(Motion::name)
        .collect();
    match present.as_slice() {
        [] => String::new(),
        [one] => one.to_string(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// What a rigid body is in the car: one of the axles, the body itself, or the driver's seat.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyRole {
    /// A rigid axle with its wheels and tyres (m1 front, m2 rear).
    Axle(Axle),
    /// The body m3: chassis, engine, body and passengers.
    Body,
    /// The driver's seat with the driver (ms).
    Seat,
}

impl BodyRole {
    /// "axle", "body" or "seat".
    pub fn name(self) -> &'static str {
        match self {
            BodyRole::Axle(_) => "axle",
            BodyRole::Body => "body",
            BodyRole::Seat => "seat",
        }
    }

    /// The axle, for an axle.
    pub fn axle(self) -> Option<Axle> {
        match self {
            BodyRole::Axle(axle) => Some(axle),
            _ => None,
        }
    }
}

/// A rigid body of the model.
#[derive(Debug, Clone)]
pub struct Body {
    /// Plain name.
    pub name: &'static str,
    /// Centre-of-mass label in the paper.
    pub centre: &'static str,
    /// What it is in the car.
    pub role: BodyRole,
}

/// A linear form in the coordinates and road inputs with polynomial coefficients:
/// the vertical displacement of a point, or the deflection of an element.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinearForm {
    /// Coefficients of x1..gamma.
    pub coordinates: [Poly; MAX_DOF],
    /// Coefficients of y1..y4.
    pub inputs: [Poly; INPUTS],
}

impl LinearForm {
    /// coefficient × coordinate `i`.
    pub fn coordinate(i: usize, coefficient: Poly) -> Self {
        let mut f = LinearForm::default();
        f.coordinates[i] = coefficient;
        f
    }
    /// The road input `r` with coefficient 1.
    pub fn input(r: usize) -> Self {
        let mut f = LinearForm::default();
        f.inputs[r] = Poly::constant(1.0);
        f
    }
    /// Sum of two forms.
    pub fn plus(&self, other: &LinearForm) -> Self {
        let mut f = self.clone();
        for i in 0..MAX_DOF {
            f.coordinates[i] = &f.coordinates[i] + &other.coordinates[i];
        }
        for r in 0..INPUTS {
            f.inputs[r] = &f.inputs[r] + &other.inputs[r];
        }
        f
    }
    /// Difference of two forms.
    pub fn minus(&self, other: &LinearForm) -> Self {
        let mut neg = other.clone();
        for c in neg.coordinates.iter_mut().chain(neg.inputs.iter_mut()) {
            *c = -&*c;
        }
        self.plus(&neg)
    }
    /// LaTeX, e.g. `x_3 + L_1\lambda - B\gamma`; `dot` puts a dot over every variable. A form
    /// that is a difference, its negative terms all before its positive ones, is written with the
    /// positive ones first: `\gamma - \gamma_1`, not `-\gamma_1 + \gamma`.
    pub fn latex(&self, dot: bool) -> String {
        let variables = DOF_LATEX.iter().zip(self.coordinates.iter()).chain(INPUT_LATEX.iter().zip(self.inputs.iter()));
        let mut terms: Vec<(&Poly, String)> = variables.filter(|(_, c)| !c.is_zero()).map(|(symbol, c)| (c, dotted(symbol, if dot { 1 } else { 0 }))).collect();
        let negative = |c: &Poly| c.latex().starts_with('-');
        let first_positive = terms.iter().position(|(c, _)| !negative(c)).unwrap_or(terms.len());
        if first_positive > 0 && terms[first_positive..].iter().all(|(c, _)| !negative(c)) {
            terms.rotate_left(first_positive);
        }
        let mut out = String::new();
        for (coefficient, variable) in &terms {
            append_signed_term(&mut out, coefficient, variable);
        }
        if out.is_empty() {
            out.push('0');
        }
        out
    }
}

/// A variable with `order` dots, the dots over the base letter: `\dot{x}_1`, `\ddot{\gamma}`.
pub fn dotted(symbol: &str, order: usize) -> String {
    let accent = match order {
        0 => return symbol.to_string(),
        1 => "\\dot",
        _ => "\\ddot",
    };
    match symbol.split_once('_') {
        Some((base, subscript)) => format!("{accent}{{{base}}}_{subscript}"),
        None => format!("{accent}{{{symbol}}}"),
    }
}

/// Appends `± coefficient·variable` to a sum being written, with the paper's sign style.
pub fn append_signed_term(out: &mut String, coefficient: &Poly, variable: &str) {
    let text = coefficient.latex();
    let (negative, magnitude) = match text.strip_prefix('-') {
        Some(rest) => (true, rest.to_string()),
        None => (false, text),
    };
    if out.is_empty() {
        if negative {
            out.push('-');
        }
    } else {
        out.push_str(if negative { " - " } else { " + " });
    }
    let single_term = coefficient.terms().count() == 1;
    // A sum already written in parentheses, as −(B + e) is, needs no second pair.
    let parenthesised = magnitude.starts_with('(') && magnitude.ends_with(')') && magnitude[1..magnitude.len() - 1].chars().all(|c| c != '(' && c != ')');
    if magnitude == "1" {
        out.push_str(variable);
    } else if parenthesised || single_term || magnitude.starts_with(|c: char| c.is_ascii_digit()) && magnitude.contains('(') {
        out.push_str(&magnitude);
        out.push_str(variable);
    } else {
        out.push('(');
        out.push_str(&magnitude);
        out.push(')');
        out.push_str(variable);
    }
}

/// A point of the model whose vertical displacement is a linear form in the coordinates; or,
/// where `rotation` is set, a body's roll angle, where a torsional element (an anti-roll bar) acts.
#[derive(Debug, Clone)]
pub struct Point {
    /// Plain name.
    pub name: &'static str,
    /// Short LaTeX label.
    pub latex: &'static str,
    /// Body it is fixed to, or `None` for a road contact point.
    pub body: Option<usize>,
    /// An angle, not a vertical displacement: the derivation does not list it among the points.
    pub rotation: bool,
    /// Longitudinal position relative to G3, forward positive (a polynomial in L1, L2).
    pub along: Poly,
    /// Lateral position, left positive (±B).
    pub lateral: Poly,
    /// Vertical displacement.
    pub displacement: LinearForm,
}

/// Whether an element stores energy (spring) or dissipates it (damper).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// Linear spring: potential energy ½kδ².
    Spring,
    /// Linear viscous damper: dissipation ½cδ̇².
    Damper,
}

/// A spring or damper between an upper point and a lower point.
#[derive(Debug, Clone)]
pub struct Element {
    /// Plain name, e.g. "front right tyre spring".
    pub name: &'static str,
    /// Spring or damper.
    pub kind: ElementKind,
    /// The parameter that is its coefficient.
    pub coefficient: &'static str,
    /// Index of the upper point.
    pub upper: usize,
    /// Index of the lower point.
    pub lower: usize,
}

/// The whole model description.
#[derive(Debug, Clone)]
pub struct Model {
    /// Rigid bodies.
    pub bodies: Vec<Body>,
    /// Generalized coordinates, in matrix order.
    pub coordinates: Vec<Coordinate>,
    /// Points, including the four road contact points.
    pub points: Vec<Point>,
    /// Springs and dampers.
    pub elements: Vec<Element>,
}

impl Element {
    /// Deflection δ = displacement of the upper point − displacement of the lower point.
    pub fn deflection(&self, model: &Model) -> LinearForm {
        model.points[self.upper].displacement.minus(&model.points[self.lower].displacement)
    }
}

/// One coordinate of the paper's car; `symbols` are the plain, nondimensional and nondimensional
/// LaTeX symbols. Positive is up for a bounce, front up for the pitch, left up for a roll.
fn coordinate(name: &'static str, latex: &'static str, body: usize, motion: Motion, inertia: &'static str, description: &'static str, symbols: [&'static str; 3]) -> Coordinate {
    let positive = match motion {
        Motion::Bounce => "up",
        Motion::Pitch => "front up",
        Motion::Roll => "left up",
    };
    let [plain, nondimensional, nondimensional_latex] = symbols;
    Coordinate { name, latex, body, motion, inertia, description, plain, nondimensional, nondimensional_latex, positive }
}

fn p(name: &str) -> Poly {
    Poly::param(name)
}

/// When a parameter's value switches an extension on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub enum SwitchWhen {
    /// Any value but zero (either sign).
    NonZero,
    /// A value above zero.
    Positive,
}

/// The rule that brings one extension into the model: its parameter's value, and the extension
/// it needs as well (the seat's position only matters with the seat).
#[derive(Debug, Clone, Copy, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ExtensionSwitch {
    /// The extension's name ("frontBar", "seat", …), as `Extensions`'s field in camelCase.
    pub name: &'static str,
    /// The parameter that switches it.
    pub parameter: &'static str,
    /// The values of that parameter that switch it on.
    pub when: SwitchWhen,
    /// The extension it needs as well, if any.
    pub requires: Option<&'static str>,
    /// What it adds to the model, in a few words.
    pub adds: &'static str,
}

/// The one rule of which parameter switches which extension on, in the order of `Extensions`'s
/// fields (and of the bits of `Extensions::index`); `Extensions::of` evaluates it.
pub const EXTENSION_SWITCHES: [ExtensionSwitch; 6] = [
    ExtensionSwitch { name: "frontBar", parameter: "kr1", when: SwitchWhen::NonZero, requires: None, adds: "a front anti-roll bar" },
    ExtensionSwitch { name: "rearBar", parameter: "kr2", when: SwitchWhen::NonZero, requires: None, adds: "a rear anti-roll bar" },
    ExtensionSwitch { name: "offset", parameter: "e", when: SwitchWhen::NonZero, requires: None, adds: "the body's mass centre off the centre line" },
    ExtensionSwitch { name: "seat", parameter: "ms", when: SwitchWhen::Positive, requires: None, adds: "the driver's seat, an eighth coordinate" },
    ExtensionSwitch { name: "seatAhead", parameter: "ls", when: SwitchWhen::NonZero, requires: Some("seat"), adds: "the seat ahead of or behind G3" },
    ExtensionSwitch { name: "seatAside", parameter: "bs", when: SwitchWhen::NonZero, requires: Some("seat"), adds: "the seat to one side of G3" },
];

/// Which of the model's extensions a car has: each is present where its parameter is not zero,
/// so that with every extension at zero the model is exactly the paper's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Extensions {
    /// A front anti-roll bar, kr1 ≠ 0.
    pub front_bar: bool,
    /// A rear anti-roll bar, kr2 ≠ 0.
    pub rear_bar: bool,
    /// The body's mass centre off the centre line, e ≠ 0.
    pub offset: bool,
    /// The driver's seat, ms > 0: an eighth coordinate.
    pub seat: bool,
    /// The seat ahead of or behind G3, ls ≠ 0 (with the seat only).
    pub seat_ahead: bool,
    /// The seat to one side of G3, bs ≠ 0 (with the seat only).
    pub seat_aside: bool,
}

impl Extensions {
    /// How many different sets of extensions there are (each one's model is built once).
    pub const COUNT: usize = 1 << EXTENSION_SWITCHES.len();

    /// The extensions a car's parameters switch on.
    pub fn of(p: &params::Parameters) -> Self {
        let mut on = [false; EXTENSION_SWITCHES.len()];
        for (i, switch) in EXTENSION_SWITCHES.iter().enumerate() {
            let value = p.get(switch.parameter).unwrap_or(0.0);
            let switched = match switch.when {
                SwitchWhen::NonZero => value != 0.0,
                SwitchWhen::Positive => value > 0.0,
            };
            // A required extension comes earlier in the table, so its bit is already known.
            let required = switch.requires.is_none_or(|name| EXTENSION_SWITCHES.iter().position(|s| s.name == name).is_some_and(|j| on[j]));
            on[i] = switched && required;
        }
        let [front_bar, rear_bar, offset, seat, seat_ahead, seat_aside] = on;
        Extensions { front_bar, rear_bar, offset, seat, seat_ahead, seat_aside }
    }

    /// A distinct index below `COUNT`, for caching each set's model.
    pub fn index(self) -> usize {
        let bits = [self.front_bar, self.rear_bar, self.offset, self.seat, self.seat_ahead, self.seat_aside];
        bits.iter().enumerate().map(|(i, &b)| usize::from(b) << i).sum()
    }

    /// Whether this is the paper's car, with no extension.
    pub fn is_none(self) -> bool {
        self == Extensions::default()
    }
}

/// The paper's full car (section 2, with the sign conventions of the project's domain brief):
/// front body corners x3 + L1·λ ∓ B·γ, rear corners x3 − L2·λ ∓ B·γ, axle ends x1 ∓ B·γ1 and
/// x2 ∓ B·γ2, minus on the right (y1, y3) side. Positive λ raises the front, positive γ the left.
pub fn full_car() -> Model {
    full_car_with(Extensions::default())
}

/// The full car with the given extensions: the paper's car plus, as a few lines of data each,
/// anti-roll bars (two torsional springs), the body's lateral offset (the corners' arms) and the
/// driver's seat (a body, a coordinate, two points, a spring and a damper).
pub fn full_car_with(extensions: Extensions) -> Model {
    use ElementKind::{Damper, Spring};
    let bodies = vec![
        Body { name: "front axle", centre: "G_1", role: BodyRole::Axle(Axle::Front) },
        Body { name: "rear axle", centre: "G_2", role: BodyRole::Axle(Axle::Rear) },
        Body { name: "body", centre: "G_3", role: BodyRole::Body },
        Body { name: "driver's seat", centre: "G_s", role: BodyRole::Seat },
    ];
    let coordinates = vec![
        coordinate("x1", "x_1", 0, Motion::Bounce, "m1", "front axle bounce", ["x₁", "x̃₁", "\\tilde{x}_1"]),
        coordinate("x2", "x_2", 1, Motion::Bounce, "m2", "rear axle bounce", ["x₂", "x̃₂", "\\tilde{x}_2"]),
        coordinate("x3", "x_3", 2, Motion::Bounce, "m3", "body bounce", ["x₃", "x̃₃", "\\tilde{x}_3"]),
        coordinate("lambda", "\\lambda", 2, Motion::Pitch, "I4", "body pitch", ["λ", "λ̃", "\\tilde{\\lambda}"]),
        coordinate("gamma1", "\\gamma_1", 0, Motion::Roll, "I1", "front axle roll", ["γ₁", "γ̃₁", "\\tilde{\\gamma}_1"]),
        coordinate("gamma2", "\\gamma_2", 1, Motion::Roll, "I2", "rear axle roll", ["γ₂", "γ̃₂", "\\tilde{\\gamma}_2"]),
        coordinate("gamma", "\\gamma", 2, Motion::Roll, "I3", "body roll", ["γ", "γ̃", "\\tilde{\\gamma}"]),
    ];
    let mut coordinates = coordinates;
    if extensions.seat {
        coordinates.push(coordinate("xs", "x_s", 3, Motion::Bounce, "ms", "seat bounce", ["xₛ", "x̃ₛ", "\\tilde{x}_s"]));
    }
    let one = || Poly::constant(1.0);
    let bounce = |i: usize| LinearForm::coordinate(i, one());
    let lever = |i: usize, arm: Poly| LinearForm::coordinate(i, arm);
    let b = p("B");
    let minus_b = -&b;
    let (l1, l2) = (p("L1"), p("L2"));
    let minus_l2 = -&l2;
    // Sides in input order: right (−B) for y1, y3; left (+B) for y2, y4.
    let side = |r: usize| if r % 2 == 0 { minus_b.clone() } else { b.clone() };
    let mut points = Vec::new();
    // Road contact points 0..4.
    let road_names = ["road under front right wheel", "road under front left wheel", "road under rear right wheel", "road under rear left wheel"];
    let road_latex = ["y_1", "y_2", "y_3", "y_4"];
    for r in 0..INPUTS {
        let along = if r < 2 { l1.clone() } else { minus_l2.clone() };
        points.push(Point { name: road_names[r], latex: road_latex[r], body: None, rotation: false, along, lateral: side(r), displacement: LinearForm::input(r) });
    }
    // Axle ends 4..8.
    let axle_names = ["front axle, right end", "front axle, left end", "rear axle, right end", "rear axle, left end"];
    let axle_latex = ["u_1", "u_2", "u_3", "u_4"];
    for r in 0..INPUTS {
        let (x, roll, along) = if r < 2 { (0, 4, l1.clone()) } else { (1, 5, minus_l2.clone()) };
        let displacement = bounce(x).plus(&lever(roll, side(r)));
        points.push(Point { name: axle_names[r], latex: axle_latex[r], body: Some(if r < 2 { 0 } else { 1 }), rotation: false, along, lateral: side(r), displacement });
    }
    // Body corners 8..12.
    let corner_names = ["body, front right corner", "body, front left corner", "body, rear right corner", "body, rear left corner"];
    let corner_latex = ["z_1", "z_2", "z_3", "z_4"];
    for r in 0..INPUTS {
        let arm = if r < 2 { l1.clone() } else { minus_l2.clone() };
        // The asymmetric body: G3 lies e to the left, so every corner is e further right of it.
        let lateral = if extensions.offset { &side(r) - &p("e") } else { side(r) };
        let displacement = bounce(2).plus(&lever(3, arm.clone())).plus(&lever(6, lateral.clone()));
        points.push(Point { name: corner_names[r], latex: corner_latex[r], body: Some(2), rotation: false, along: arm, lateral, displacement });
    }
    // Roll angles 12..15 of the body and the axles, where the anti-roll bars act.
    for (name, latex, body, coordinate) in [("body roll angle", "\\gamma", 2, 6), ("front axle roll angle", "\\gamma_1", 0, 4), ("rear axle roll angle", "\\gamma_2", 1, 5)] {
        points.push(Point { name, latex, body: Some(body), rotation: true, along: Poly::zero(), lateral: Poly::zero(), displacement: bounce(coordinate) });
    }
    let tyre_springs = ["front right tyre", "front left tyre", "rear right tyre", "rear left tyre"];
    let tyre_dampers = ["front right tyre damping", "front left tyre damping", "rear right tyre damping", "rear left tyre damping"];
    let springs = ["front right spring", "front left spring", "rear right spring", "rear left spring"];
    let dampers = ["front right damper", "front left damper", "rear right damper", "rear left damper"];
    let mut elements = Vec::new();
    for r in 0..INPUTS {
        let (k, c) = if r < 2 { ("k2", "c2") } else { ("k3", "c3") };
        elements.push(Element { name: tyre_springs[r], kind: Spring, coefficient: "k1", upper: 4 + r, lower: r });
        elements.push(Element { name: tyre_dampers[r], kind: Damper, coefficient: "c1", upper: 4 + r, lower: r });
        elements.push(Element { name: springs[r], kind: Spring, coefficient: k, upper: 8 + r, lower: 4 + r });
        elements.push(Element { name: dampers[r], kind: Damper, coefficient: c, upper: 8 + r, lower: 4 + r });
    }
    // The driver's seat: a mass on a spring and damper standing on the body at (ls, bs) from G3.
    if extensions.seat {
        let (ls, bs) = (if extensions.seat_ahead { p("ls") } else { Poly::zero() }, if extensions.seat_aside { p("bs") } else { Poly::zero() });
        let base = bounce(2).plus(&lever(3, ls.clone())).plus(&lever(6, bs.clone()));
        points.push(Point { name: "body, under the seat", latex: "z_s", body: Some(2), rotation: false, along: ls.clone(), lateral: bs.clone(), displacement: base });
        points.push(Point { name: "seat and driver", latex: "x_s", body: Some(3), rotation: false, along: ls, lateral: bs, displacement: bounce(7) });
        elements.push(Element { name: "seat spring", kind: Spring, coefficient: "ks", upper: points::seat(), lower: points::seat_base() });
        elements.push(Element { name: "seat damper", kind: Damper, coefficient: "cs", upper: points::seat(), lower: points::seat_base() });
    }
    // Anti-roll bars: ½kr(γ − γi)² between the body's roll and its axle's roll.
    if extensions.front_bar {
        elements.push(Element { name: "front anti-roll bar", kind: Spring, coefficient: "kr1", upper: points::roll_angle(0), lower: points::roll_angle(1) });
    }
    if extensions.rear_bar {
        elements.push(Element { name: "rear anti-roll bar", kind: Spring, coefficient: "kr2", upper: points::roll_angle(0), lower: points::roll_angle(2) });
    }
    Model { bodies, coordinates, points, elements }
}

/// Indices of the road contact points, axle ends and body corners in `full_car().points`.
pub mod points {
    /// Road contact point under wheel r (0..4).
    pub const fn road(r: usize) -> usize {
        r
    }
    /// Axle end above wheel r.
    pub const fn axle_end(r: usize) -> usize {
        4 + r
    }
    /// Body corner above wheel r.
    pub const fn body_corner(r: usize) -> usize {
        8 + r
    }
    /// Roll angle of the body (0), the front axle (1) or the rear axle (2).
    pub const fn roll_angle(b: usize) -> usize {
        12 + b
    }
    /// The body's point under the seat (with the seat only).
    pub const fn seat_base() -> usize {
        15
    }
    /// The seat and driver (with the seat only).
    pub const fn seat() -> usize {
        16
    }
}
