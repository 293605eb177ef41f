//! The derivation of the equations of motion, step by step, generated from the model description
//! and the assembled matrices (nothing here is typed-in mathematics except the paper's printed
//! equations, kept for comparison), with the errata where the print differs from the derivation.

use crate::model::assembly::{full_car_symbolic, model_for, symbolic_for, PolyMatrix, SymbolicSystem};
use crate::model::{append_signed_term, ElementKind, Extensions, LinearForm, Model, DOF_LATEX, INPUTS, INPUT_LATEX, PAPER_DOF};
use crate::model::params::{Parameters, PARAMETER_COUNT};
use crate::numfmt::fixed;
use crate::model::symbolic::Poly;
use serde::Serialize;

/// One displayed equation.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct Equation {
    /// Stable identifier.
    pub id: String,
    /// The paper's equation number, e.g. "(1)", or "".
    pub label: String,
    /// Symbolic LaTeX.
    pub latex: String,
    /// The same with the current numbers substituted.
    pub numeric: String,
    /// The paper's printed form, where it prints this equation.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub printed: Option<String>,
    /// Set when the printed form differs from the derivation.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub erratum: Option<ErratumNote>,
}

/// What is wrong with a printed equation.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct ErratumNote {
    /// "typesetting" (a misprint that a careful reader repairs) or "substance" (changes the result).
    pub kind: &'static str,
    /// Explanation: plain text with inline LaTeX between \\( and \\).
    pub note: String,
}

/// One step of the derivation.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct Step {
    /// Identifier.
    pub id: &'static str,
    /// Title.
    pub title: &'static str,
    /// Paragraphs of explanation (plain text with inline $…$ LaTeX).
    pub prose: Vec<String>,
    /// Equations in order.
    pub equations: Vec<Equation>,
}

/// One difference between the paper's print and the derivation.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct Erratum {
    /// The paper's equation number or section.
    pub equation: &'static str,
    /// The printed fragment, LaTeX.
    pub printed: &'static str,
    /// What the derivation gives, LaTeX (generated from the matrices where it is an entry).
    pub derived: String,
    /// "typesetting", "substance" or "notReproduced" (a claim about a result that this model does not
    /// confirm but that cannot be checked either: it rests on an assumed damping or a missing figure).
    pub kind: &'static str,
    /// Explanation.
    pub note: String,
}

/// The whole derivation.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct Derivation {
    /// The steps.
    pub steps: Vec<Step>,
    /// Every difference found between the print and the derivation.
    pub errata: Vec<Erratum>,
}

/// A number for LaTeX: four significant digits, powers of ten for large and small values.
pub fn latex_number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-3..1e4).contains(&a) {
        let digits = (3 - a.log10().floor() as i32).max(0) as u32;
        let s = crate::numfmt::fixed(x, digits);
        let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
        return s;
    }
    // Four significant digits in exponent form, "2.5e5", rewritten as 2.5×10⁵.
    let written = crate::numfmt::exponential(x, 4);
    let (m, exponent) = written.split_once('e').unwrap_or((&written, "0"));
    if m == "1" {
        format!("10^{{{exponent}}}")
    } else if m == "-1" {
        format!("-10^{{{exponent}}}")
    } else {
        format!("{m}\\times 10^{{{exponent}}}")
    }
}

/// Appends `± value·variable` with a numeric value.
fn append_numeric_term(out: &mut String, value: f64, variable: &str) {
    if value == 0.0 {
        return;
    }
    if out.is_empty() {
        if value < 0.0 {
            out.push('-');
        }
    } else {
        out.push_str(if value < 0.0 { " - " } else { " + " });
    }
    let magnitude = value.abs();
    if (magnitude - 1.0).abs() > 1e-12 {
        out.push_str(&latex_number(magnitude));
        if !variable.is_empty() {
            out.push('\\');
            out.push(',');
        }
    }
    out.push_str(variable);
}

fn dot(v: &str, order: usize) -> String {
    crate::model::dotted(v, order)
}

/// LaTeX of a linear form with numbers substituted.
fn numeric_form(form: &LinearForm, p: &Parameters, order: usize) -> String {
    let values = p.values();
    let mut out = String::new();
    for (symbol, c) in DOF_LATEX.iter().zip(&form.coordinates).chain(INPUT_LATEX.iter().zip(&form.inputs)) {
        if !c.is_zero() {
            append_numeric_term(&mut out, c.eval_values(&values), &dot(symbol, order));
        }
    }
    if out.is_empty() {
        "0".into()
    } else {
        out
    }
}

/// A sum Σ cᵣ·vᵣ written with the common coefficient taken out when all |cᵣ| agree, as the
/// paper writes k₁(y₁ + y₂) and −k₁B(y₁ − y₂).
fn factored_sum(terms: &[(Poly, String)]) -> String {
    let nonzero: Vec<&(Poly, String)> = terms.iter().filter(|(c, _)| !c.is_zero()).collect();
    if nonzero.is_empty() {
        return String::new();
    }
    let first = &nonzero[0].0;
    let all_same = nonzero.len() > 1 && nonzero.iter().all(|(c, _)| c == first || *c == -first);
    if !all_same {
        let mut out = String::new();
        for (c, v) in nonzero {
            append_signed_term(&mut out, c, v);
        }
        return out;
    }
    let mut inner = String::new();
    for (c, v) in &nonzero {
        let sign = if c == first { Poly::constant(1.0) } else { Poly::constant(-1.0) };
        append_signed_term(&mut inner, &sign, v);
    }
    let mut out = String::new();
    append_signed_term(&mut out, first, &format!("({inner})"));
    out
}

/// The same with numbers.
fn factored_numeric_sum(terms: &[(f64, String)]) -> String {
    let nonzero: Vec<&(f64, String)> = terms.iter().filter(|(c, _)| *c != 0.0).collect();
    if nonzero.is_empty() {
        return String::new();
    }
    let first = nonzero[0].0;
    let all_same = nonzero.len() > 1 && nonzero.iter().all(|(c, _)| (c.abs() - first.abs()).abs() <= 1e-12 * first.abs());
    let mut out = String::new();
    if !all_same {
        for (c, v) in nonzero {
            append_numeric_term(&mut out, *c, v);
        }
        return out;
    }
    let mut inner = String::new();
    for (c, v) in &nonzero {
        append_numeric_term(&mut inner, if (*c > 0.0) == (first > 0.0) { 1.0 } else { -1.0 }, v);
    }
    append_numeric_term(&mut out, first, &format!("({inner})"));
    out
}

/// `a + b` for two signed sums, either of which may be empty: `k_1(y_1 + y_2) - c_1B(…)`.
fn join_sums(a: String, b: String) -> String {
    match (a.is_empty(), b.is_empty()) {
        (_, true) => a,
        (true, false) => b,
        (false, false) => match b.strip_prefix('-') {
            Some(rest) => format!("{a} - {rest}"),
            None => format!("{a} + {b}"),
        },
    }
}

/// Equation of motion of coordinate `i`, from row `i` of the matrices: inertia, stiffness, then
/// damping terms on the left as the paper orders them; inputs on the right.
fn equation_of_motion(i: usize, mass: &PolyMatrix, damping: &PolyMatrix, stiffness: &PolyMatrix, ky: &PolyMatrix, cy: &PolyMatrix) -> String {
    let mut lhs = String::new();
    for (matrix, order) in [(mass, 2), (stiffness, 0), (damping, 1)] {
        for j in 0..matrix[i].len() {
            if !matrix[i][j].is_zero() {
                append_signed_term(&mut lhs, &matrix[i][j], &dot(DOF_LATEX[j], order));
            }
        }
    }
    let ky_terms: Vec<(Poly, String)> = (0..INPUTS).map(|r| (ky[i][r].clone(), INPUT_LATEX[r].to_string())).collect();
    let cy_terms: Vec<(Poly, String)> = (0..INPUTS).map(|r| (cy[i][r].clone(), dot(INPUT_LATEX[r], 1))).collect();
    let mut rhs = join_sums(factored_sum(&ky_terms), factored_sum(&cy_terms));
    if rhs.is_empty() {
        rhs.push('0');
    }
    format!("{lhs} = {rhs}")
}

fn numeric_equation_of_motion(s: &SymbolicSystem, i: usize, p: &Parameters) -> String {
    let v = p.values();
    let mut lhs = String::new();
    for (matrix, order) in [(&s.mass, 2), (&s.stiffness, 0), (&s.damping, 1)] {
        for j in 0..matrix[i].len() {
            if !matrix[i][j].is_zero() {
                append_numeric_term(&mut lhs, matrix[i][j].eval_values(&v), &dot(DOF_LATEX[j], order));
            }
        }
    }
    if lhs.is_empty() {
        lhs.push('0');
    }
    let ky: Vec<(f64, String)> = (0..INPUTS).map(|r| (s.input_stiffness[i][r].eval_values(&v), INPUT_LATEX[r].to_string())).collect();
    let cy: Vec<(f64, String)> = (0..INPUTS).map(|r| (s.input_damping[i][r].eval_values(&v), dot(INPUT_LATEX[r], 1))).collect();
    let mut rhs = join_sums(factored_numeric_sum(&ky), factored_numeric_sum(&cy));
    if rhs.is_empty() {
        rhs.push('0');
    }
    format!("{lhs} = {rhs}")
}

/// The paper's equation number for each coordinate's equation: (1) x1, (2) γ1, (3) x2, (4) γ2,
/// (5) x3, (6) γ, (7) λ.
const PAPER_EQUATION: [(usize, &str); PAPER_DOF] = [(0, "(1)"), (4, "(2)"), (1, "(3)"), (5, "(4)"), (2, "(5)"), (6, "(6)"), (3, "(7)")];

/// The paper's printed equations (1)–(7), transcribed from the text with its misprints kept.
const PRINTED: [&str; PAPER_DOF] = [
    "m_{1}\\ddot{x}_{1} + 2(k_{1} + k_{2})x_{1} - (2k_{2})x_{3} - (2k_{2}L_{1}) + 2(c_{1} + c_{2})\\dot{x}_{1} - (2c_{2})\\dot{x}_{3} - (2c_{2}L_{1})\\dot{\\lambda} = k_{1}(y_{1} + y_{2}) + c_{1}(\\dot{y}_{1} + \\dot{y}_{2})",
    "l_{1}\\ddot{y}_{1} + 2(k_{1} + k_{2})B^{2}\\gamma_{1} - (2k_{2}B^{2})\\gamma + 2(c_{1} + c_{2})B^{2}\\dot{y}_{1} - (2c_{2}B^{2})\\dot{y} = -k_{1}B(y_{1} - y_{2}) - c_{1}B(\\dot{y}_{1} - \\dot{y}_{2})",
    "m_{2}\\ddot{x}_{2} + 2(k_{1} + k_{3})x_{2} - (2k_{3})x_{3} + (2k_{3}L_{2})\\lambda + 2(c_{1} + c_{3})\\dot{x}_{2} - (2c_{3})\\dot{x}_{3} + (2c_{3}L_{2})\\dot{\\lambda} = k_{1}(y_{3} + y_{4}) + c_{1}(\\dot{y}_{3} + \\dot{y}_{4})",
    "l_{2}\\ddot{y}_{2} + 2(k_{1} + k_{3})B^{2}\\gamma_{2} - (2k_{3}B^{2})\\gamma + 2(c_{1} + c_{3})B^{2}\\dot{\\gamma}_{2} - (2c_{3}B^{2})\\dot{\\gamma} = -k_{1}B(y_{3} - y_{4}) - c_{1}B(\\dot{y}_{3} - \\dot{y}_{4})",
    "m_{3}\\ddot{x}_{3} - (2k_{2})x_{1} - (2k_{3})x_{2} + 2(k_{2} + k_{3})x_{3} + 2(k_{2}L_{1} - k_{3}L_{2})\\lambda - (2c_{2})\\dot{x}_{1} - (2c_{3})\\dot{x}_{2} + 2(c_{2} + c_{3})\\dot{x}_{3} + 2(c_{2}L_{1} - c_{3}L_{2})\\dot{\\lambda} = 0",
    "I_{3}\\gamma - (2k_{2}B^{2})\\gamma_{1} - (2k_{3}B^{2})\\gamma_{2} + 2(k_{2} + k_{3})B^{2}\\gamma - (2c_{2}B^{2})\\dot{\\gamma}_{1} - (2c_{3}B^{2})\\dot{\\gamma}_{2} + 2(c_{2} + c_{3})B^{2}\\dot{\\gamma} = 0",
    "I_{4}\\ddot{\\lambda} - (2k_{2}L_{1})x_{1} + (2k_{3}L_{2})x_{2} + 2(k_{2}L_{1} - k_{3}L_{2})x_{3} - (2k_{2}L_{1}^{2} +)\\lambda - (2c_{2}L_{1})\\dot{x}_{1} + (2c_{3}L_{2})\\dot{x}_{2} - (2c_{2}L_{1} - c_{3}L_{2})\\dot{x}_{3} + 2(c_{2}L_{1}^{2} + c_{3}L_{2}^{2})\\dot{\\lambda} = 0",
];

/// The numbers behind the errata on the paper's section 4 findings, computed for the paper's car
/// by the caller (the modal analysis and the frequency response), so that the text runs no analysis
/// of its own. A number that could not be computed is NaN and reads as such.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Findings {
    /// x1/x3 in the fundamental (lowest) natural mode's shape.
    pub mode_axle_to_body: f64,
    /// The peak x1 amplitude over the peak x3 amplitude, both over 0.01–4 Hz, for a sinusoidal
    /// road at the front right wheel (y1).
    pub peak_axle_to_body: f64,
    /// The peak λ amplitude (rad) over the peak x3 amplitude (m) of the same response.
    pub peak_pitch_to_body: f64,
}

impl Findings {
    /// No numbers: every ratio NaN.
    pub const UNKNOWN: Findings = Findings { mode_axle_to_body: f64::NAN, peak_axle_to_body: f64::NAN, peak_pitch_to_body: f64::NAN };
}

/// The paper's printed eqs. (18) and (19), with their misprints.
const PRINTED_18: &str = "X^{(2)} = [Y_1\\ Y_2\\ Y]^T";
const PRINTED_19: &str = "F^{(2)} = \\{ k_1 B(y_1 + y_2) + c_1 B(\\dot{y}_1 + \\dot{y}_2) : k_1 B(y_3 + y_4) + c_1 B(\\dot{y}_3 + \\dot{y}_4) : 0\\}^T";

/// The note shown beside a printed equation: every erratum filed under its number, the worst
/// kind first.
fn erratum_note(errata: &[Erratum], label: &str) -> Option<ErratumNote> {
    let notes: Vec<&Erratum> = errata.iter().filter(|e| e.equation == label).collect();
    if notes.is_empty() {
        return None;
    }
    let kind = if notes.iter().any(|n| n.kind == "substance") { "substance" } else { "typesetting" };
    let note = notes.iter().map(|n| format!("printed \\({}\\) where the derivation gives \\({}\\): {}", n.printed, n.derived, n.note)).collect::<Vec<_>>().join(" ");
    Some(ErratumNote { kind, note })
}

/// Every difference between the paper's print and the derivation, with the derived fragment
/// generated from the assembled matrices and the section 4 claims read against `findings`.
pub fn errata(findings: &Findings) -> Vec<Erratum> {
    let mut all = equation_errata();
    all.extend(section_errata(findings));
    all
}

/// The differences in the printed equations (1)–(19) themselves.
fn equation_errata() -> Vec<Erratum> {
    let s = full_car_symbolic();
    let term = |c: &Poly, v: &str| {
        let mut out = String::new();
        append_signed_term(&mut out, c, v);
        out
    };
    // Coordinate indices: x1 0, x2 1, x3 2, λ 3, γ1 4, γ2 5, γ 6.
    let roll_inputs = |row: usize, pair: [usize; 2]| {
        let ky: Vec<(Poly, String)> = pair.iter().map(|&r| (s.input_stiffness[row][r].clone(), INPUT_LATEX[r].to_string())).collect();
        let cy: Vec<(Poly, String)> = pair.iter().map(|&r| (s.input_damping[row][r].clone(), dot(INPUT_LATEX[r], 1))).collect();
        join_sums(factored_sum(&ky), factored_sum(&cy))
    };
    vec![
        Erratum {
            equation: "(1)",
            printed: "-(2k_{2}L_{1})",
            derived: term(&s.stiffness[0][3], "\\lambda"),
            kind: "typesetting",
            note: "The pitch coordinate λ is missing from the stiffness coupling of the front axle to the body's pitch; eq. (12) has it.".into(),
        },
        Erratum {
            equation: "(2)",
            printed: "l_{1}\\ddot{y}_{1}",
            derived: term(&s.mass[4][4], "\\ddot{\\gamma}_1"),
            kind: "typesetting",
            note: "The inertia term of the front-axle roll: I₁ is printed as l₁ and γ̈₁ as ÿ₁ (the road input y₁ has no second derivative in the model).".into(),
        },
        Erratum {
            equation: "(2)",
            printed: "2(c_{1} + c_{2})B^{2}\\dot{y}_{1} - (2c_{2}B^{2})\\dot{y}",
            derived: format!("{} {}", term(&s.damping[4][4], "\\dot{\\gamma}_1"), term(&s.damping[4][6], "\\dot{\\gamma}")),
            kind: "typesetting",
            note: "The damping terms act on the roll rates γ̇₁ and γ̇, printed as ẏ₁ and ẏ; eq. (4), its rear-axle twin, prints them correctly.".into(),
        },
        Erratum {
            equation: "(4)",
            printed: "l_{2}\\ddot{y}_{2}",
            derived: term(&s.mass[5][5], "\\ddot{\\gamma}_2"),
            kind: "typesetting",
            note: "The inertia term of the rear-axle roll: I₂γ̈₂ printed as l₂ÿ₂.".into(),
        },
        Erratum {
            equation: "(6)",
            printed: "I_{3}\\gamma",
            derived: term(&s.mass[6][6], "\\ddot{\\gamma}"),
            kind: "typesetting",
            note: "The body-roll inertia term has lost its two dots: it is I₃γ̈, an acceleration, not a displacement.".into(),
        },
        Erratum {
            equation: "(7)",
            printed: "-(2k_{2}L_{1}^{2} +)\\lambda",
            derived: term(&s.stiffness[3][3], "\\lambda"),
            kind: "substance",
            note: "The pitch stiffness is printed with the wrong sign and without its rear term 2k₃L₂². Read as printed it would make the pitch stiffness negative; eq. (12) prints it correctly.".into(),
        },
        Erratum {
            equation: "(7)",
            printed: "-(2c_{2}L_{1} - c_{3}L_{2})\\dot{x}_{3}",
            derived: term(&s.damping[3][2], "\\dot{x}_3"),
            kind: "substance",
            note: "The coupling of body bounce rate into pitch has the wrong sign and a misplaced factor 2; the damping matrix would not be symmetric. Eq. (11) prints it correctly.".into(),
        },
        Erratum {
            equation: "(9b)",
            printed: "M^{(2)}\\overline{X}^{(2)} + C^{(2)}\\overline{X}^{(2)} + K^{(2)}\\overline{X}^{(2)} = F^{(2)}",
            derived: "M^{(2)}\\ddot{X}^{(2)} + C^{(2)}\\dot{X}^{(2)} + K^{(2)}X^{(2)} = F^{(2)}".into(),
            kind: "typesetting",
            note: "The roll group's equation has lost its derivative marks (the slip of eq. 6): the mass acts on the accelerations Ẍ⁽²⁾ and the damping on the velocities Ẋ⁽²⁾, as in eq. (9a).".into(),
        },
        Erratum {
            equation: "(18)",
            printed: PRINTED_18,
            derived: format!("X^{{(2)}} = [{}\\ {}\\ {}]^T", DOF_LATEX[4], DOF_LATEX[5], DOF_LATEX[6]),
            kind: "typesetting",
            note: "The roll coordinates γ₁, γ₂, γ are printed as Y₁, Y₂, Y.".into(),
        },
        Erratum {
            equation: "(19)",
            printed: "k_{1}B(y_{1} + y_{2}) + c_{1}B(\\dot{y}_{1} + \\dot{y}_{2})",
            derived: roll_inputs(4, [0, 1]),
            kind: "substance",
            note: "The roll group is driven by the difference of a pair's inputs, as eqs. (2) and (4) say, not by their sum. With the printed sums an even road (y₁ = y₂) would roll the axles, and a road that rolls the car would not.".into(),
        },
        Erratum {
            equation: "(19)",
            printed: "k_{1}B(y_{3} + y_{4}) + c_{1}B(\\dot{y}_{3} + \\dot{y}_{4})",
            derived: roll_inputs(5, [2, 3]),
            kind: "substance",
            note: "The same for the rear axle: the difference y₃ − y₄ drives its roll.".into(),
        },
    ]
}

/// The differences in eqs. (22), (23) and in section 4's claims, checked against this model's answers.
fn section_errata(findings: &Findings) -> Vec<Erratum> {
    let paper = Parameters::default();
    let tyre_to_spring = paper.k1 / paper.k2;
    vec![
        Erratum {
            equation: "(22), (23)",
            printed: "y_{m_1}\\sin(2\\pi f)t",
            derived: "y_{m_1}\\sin(2\\pi f t)".into(),
            kind: "typesetting",
            note: "The time belongs inside the sine (and the cosine of eq. 23).".into(),
        },
        Erratum {
            equation: "Section 4, Fig. 4(e)",
            printed: "\\tilde{x}_1 \\approx \\tilde{x}_3 \\text{ at resonance}",
            derived: format!("\\tilde{{x}}_1 \\approx {}\\,\\tilde{{x}}_3 \\text{{ in the fundamental mode}}", fixed(findings.mode_axle_to_body, 2)),
            kind: "notReproduced",
            note: format!("Not reproduced. With the paper's own matrices the fundamental mode moves the front axle {} times as much as the body (the tyre, {} times stiffer than the spring, compresses little), and the computed frequency response to the front right wheel gives a peak x̃₁ of {} times the peak x̃₃ with this project's damping. The figure is missing from the text, so the claim cannot be checked against it.", fixed(findings.mode_axle_to_body, 2), fixed(tyre_to_spring, 0), fixed(findings.peak_axle_to_body, 2)),
        },
        Erratum {
            equation: "Section 4, Fig. 4(e)",
            printed: "\\tilde{\\lambda} \\text{ very small}",
            derived: format!("\\tilde{{\\lambda}} = \\lambda L_2/y_{{m_1}} \\approx {}\\,\\tilde{{x}}_3 \\text{{ at the peak}}", fixed(findings.peak_pitch_to_body, 2)),
            kind: "notReproduced",
            note: format!("Not reproduced: made nondimensional with L₂ as in eq. (24), the pitch response to front-wheel input peaks at {} times the bounce (the front corner sits L₁ ahead of G₃ and the rear L₂ behind). Perhaps the paper plotted λ in radians, which is L₂ times smaller.", fixed(findings.peak_pitch_to_body, 2)),
        },
        Erratum {
            equation: "Section 4",
            printed: "\\text{the equations (20) are integrated}",
            derived: "M\\ddot{X} + C\\dot{X} + KX = F \\quad (9)".into(),
            kind: "substance",
            note: "Eqs. (20) are the undamped, unforced free-vibration equations; the forced response needs eqs. (9) with the damping and the road input F.".into(),
        },
    ]
}

fn prose(parts: &[&str]) -> Vec<String> {
    parts.iter().map(|s| s.to_string()).collect()
}

fn coordinate_vector(model: &Model) -> String {
    format!("X = [{}]^T", model.coordinates.iter().map(|c| c.latex).collect::<Vec<_>>().join(",\\ "))
}

/// The derivation for the given parameters: the symbolic text is that of the model with the
/// extensions the parameters switch on, and the numbers enter only the numeric forms; the errata
/// read section 4's claims against `findings` (the paper's car's, the same for every car).
pub fn derivation(p: &Parameters, findings: &Findings) -> Derivation {
    static TEMPLATES: [std::sync::OnceLock<Derivation>; Extensions::COUNT] = [const { std::sync::OnceLock::new() }; Extensions::COUNT];
    let extensions = Extensions::of(p);
    let template = TEMPLATES[extensions.index()].get_or_init(|| build(p, Mode { symbolic: true, numeric: false }, findings));
    let numbers = build(p, Mode { symbolic: false, numeric: true }, findings);
    let mut out = template.clone();
    for (step, numeric_step) in out.steps.iter_mut().zip(numbers.steps) {
        for (e, n) in step.equations.iter_mut().zip(numeric_step.equations) {
            e.numeric = n.numeric;
        }
    }
    out
}

/// Which halves of the equations to write: the symbolic text is the same for every car and is
/// built once; only the numeric half is written for each call.
#[derive(Debug, Clone, Copy)]
struct Mode {
    symbolic: bool,
    numeric: bool,
}

/// What every step of the derivation is written from: the car, the model, its symbolic matrices
/// and which halves of the equations to write.
struct Context<'a> {
    p: &'a Parameters,
    values: [f64; PARAMETER_COUNT],
    mode: Mode,
    extensions: Extensions,
    model: &'static Model,
    s: &'static SymbolicSystem,
    errata: Vec<Erratum>,
}

impl Context<'_> {
    /// An equation whose symbolic and numeric halves are written only when asked for.
    fn eq(&self, id: String, label: &str, latex: &dyn Fn() -> String, numeric: &dyn Fn() -> String) -> Equation {
        Equation {
            id,
            label: label.into(),
            latex: if self.mode.symbolic { latex() } else { String::new() },
            numeric: if self.mode.numeric { numeric() } else { String::new() },
            printed: None,
            erratum: None,
        }
    }

    /// An equation that reads the same in both halves.
    fn same(&self, id: &str, label: &str, latex: &str) -> Equation {
        self.eq(id.into(), label, &|| latex.into(), &|| latex.into())
    }

    /// A matrix of polynomials as a LaTeX bmatrix.
    fn matrix_latex(&self, m: &PolyMatrix) -> String {
        let rows: Vec<String> = m.iter().map(|r| r.iter().map(|p| p.latex()).collect::<Vec<_>>().join(" & ")).collect();
        format!("\\begin{{bmatrix}} {} \\end{{bmatrix}}", rows.join(" \\\\ "))
    }

    /// The same matrix evaluated for this car.
    fn numeric_matrix(&self, m: &PolyMatrix) -> String {
        let rows: Vec<String> = m.iter().map(|r| r.iter().map(|p| latex_number(p.eval_values(&self.values))).collect::<Vec<_>>().join(" & ")).collect();
        format!("\\begin{{bmatrix}} {} \\end{{bmatrix}}", rows.join(" \\\\ "))
    }

    /// `name = matrix`, symbolic and numeric.
    fn matrix_equation(&self, id: String, label: &str, name: &str, m: &PolyMatrix) -> Equation {
        self.eq(id, label, &|| format!("{name} = {}", self.matrix_latex(m)), &|| format!("{name} = {}", self.numeric_matrix(m)))
    }
}

fn build(p: &Parameters, mode: Mode, findings: &Findings) -> Derivation {
    let errata = if mode.symbolic { errata(findings) } else { Vec::new() };
    let extensions = Extensions::of(p);
    let c = Context { p, values: p.values(), mode, extensions, model: model_for(extensions), s: symbolic_for(extensions), errata };
    let steps = vec![coordinates_step(&c), points_step(&c), deflections_step(&c), energies_step(&c), lagrange_step(&c), matrix_step(&c), groups_step(&c), eigenproblem_step(&c), actuators_step(&c)];
    Derivation { steps, errata: c.errata }
}

/// 1. Coordinates and assumptions.
fn coordinates_step(c: &Context) -> Step {
    let vector = || coordinate_vector(c.model);
    let mut equations = vec![c.eq("coordinates".into(), "", &vector, &vector)];
    for coordinate in &c.model.coordinates {
        // A rotation says which way is positive ("body pitch, front up").
        let meaning = if coordinate.motion == crate::model::Motion::Bounce { coordinate.description.to_string() } else { format!("{}, {}", coordinate.description, coordinate.positive) };
        let text = format!("{} : \\text{{{meaning}}}", coordinate.latex);
        equations.push(c.same(&format!("coordinate-{}", coordinate.name), "", &text));
    }
    let mut paragraphs = prose(&[
        "Three rigid bodies: the body m₃ (chassis, engine, body and passengers) and the front and rear axles m₁ and m₂, whose masses include the tyres.",
        "Seven coordinates describe small motions about static equilibrium: the bounce and roll of each axle, and the bounce, pitch and roll of the body. Horizontal motion and yaw are left out.",
        "Springs and dampers are linear and act vertically. Each tyre is a spring k₁ with damper c₁ to the road; each front corner has a spring k₂ and damper c₂, each rear corner k₃ and c₃. Tyres and springs sit at the same track, ±B.",
        "Angles are small, so a point at a lateral distance b and a longitudinal distance a from a centre of mass moves vertically by x + aλ + bγ. Gravity only sets the static equilibrium, about which all coordinates are measured.",
    ]);
    paragraphs.extend(extension_prose(c.extensions));
    Step { id: "coordinates", title: "Coordinates and assumptions", prose: paragraphs, equations }
}

/// What the car's extensions add to the paper's model, one paragraph each.
fn extension_prose(extensions: Extensions) -> Vec<String> {
    let mut out = Vec::new();
    if extensions.front_bar || extensions.rear_bar {
        out.push("Beyond the paper: an anti-roll bar is a torsion spring between the body and its axle, twisted by their difference in roll. It stores ½k_r(γ − γᵢ)² (k_r1 at the front, k_r2 at the rear) and leaves bounce and pitch alone.".to_string());
    }
    if extensions.seat {
        out.push("Beyond the paper: the driver's seat, a mass m_s (seat and driver, in addition to m₃) on a spring k_s and damper c_s standing on the body at l_s ahead of G₃ and b_s to its left, adds an eighth coordinate, the seat's absolute bounce x_s; the body under it moves x₃ + l_sλ + b_sγ.".to_string());
    }
    if extensions.offset {
        out.push("Beyond the paper: the body's centre of mass G₃ lies e to the left of the centre line, so the right corners are B + e and the left corners B − e from G₃, while the axles stay symmetric about their own centres.".to_string());
    }
    out
}

/// 2. Positions of the attachment points.
fn points_step(c: &Context) -> Step {
    let equations = c
        .model
        .points
        .iter()
        .filter(|pt| pt.body.is_some() && !pt.rotation)
        .map(|point| {
            c.eq(
                format!("point-{}", point.latex.replace(['{', '}', '_'], "")),
                "",
                &|| format!("{} = {} \\qquad \\text{{({})}}", point.latex, point.displacement.latex(false), point.name),
                &|| format!("{} = {}", point.latex, numeric_form(&point.displacement, c.p, 0)),
            )
        })
        .collect();
    Step {
        id: "points",
        title: "Positions of the attachment points",
        prose: prose(&[
            "The vertical displacement of every point where a spring, damper or tyre is attached, in terms of the coordinates. The front axle is L₁ ahead of the body's centre of mass G₃, the rear axle L₂ behind; the right side (y₁, y₃) is at −B, the left at +B.",
            "u₁…u₄ are the axle ends above the wheels y₁…y₄; z₁…z₄ are the body corners above them. Positive λ raises the front; positive γ, γ₁, γ₂ raise the left side.",
        ]),
        equations,
    }
}

/// 3. Deflections of the springs (and of the dampers beside them).
fn deflections_step(c: &Context) -> Step {
    let mut equations = Vec::new();
    for (k, e) in c.model.elements.iter().filter(|e| e.kind == ElementKind::Spring).enumerate() {
        let upper = &c.model.points[e.upper];
        let lower = &c.model.points[e.lower];
        let delta = e.deflection(c.model);
        let n = k + 1;
        let symbol = crate::model::symbolic::Symbol::named(e.coefficient).map_or("", |s| s.latex());
        equations.push(c.eq(
            format!("deflection-{n}"),
            "",
            &|| format!("\\delta_{{{n}}} = {} - {} = {} \\qquad \\text{{({}, }}{symbol}\\text{{)}}", upper.latex, lower.latex, delta.latex(false), e.name),
            &|| format!("\\delta_{{{n}}} = {}", numeric_form(&delta, c.p, 0)),
        ));
    }
    Step {
        id: "deflections",
        title: "Deflections of the springs and dampers",
        prose: prose(&[
            "Each element's deflection is the displacement of its upper point minus that of its lower point (positive in extension). The damper beside each spring has the same deflection, so its rate is δ̇.",
        ]),
        equations,
    }
}

/// Σ coefficient·(deflection)² over the springs or the dampers (`order` 1: of the rates).
fn energy_sum(c: &Context, kind: ElementKind, order: usize, numeric: bool) -> String {
    let mut terms = Vec::new();
    for e in c.model.elements.iter().filter(|e| e.kind == kind) {
        let delta = e.deflection(c.model);
        if numeric {
            terms.push(format!("{}\\,({})^2", latex_number(c.p.get(e.coefficient).unwrap_or(0.0)), numeric_form(&delta, c.p, order)));
        } else {
            let symbol = crate::model::symbolic::Symbol::named(e.coefficient).map_or("", |s| s.latex());
            terms.push(format!("{symbol}({})^2", delta.latex(order == 1)));
        }
    }
    terms.join(" + ")
}

/// 4. Kinetic energy, potential energy and the dissipation function.
fn energies_step(c: &Context) -> Step {
    let kinetic = |numeric: bool| -> String {
        let terms: Vec<String> = c
            .model
            .coordinates
            .iter()
            .map(|q| {
                if numeric {
                    format!("{}\\,\\dot{{{}}}^2", latex_number(c.p.get(q.inertia).unwrap_or(0.0)), q.latex)
                } else {
                    format!("{}\\dot{{{}}}^2", crate::model::symbolic::Symbol::named(q.inertia).map_or("", |s| s.latex()), q.latex)
                }
            })
            .collect();
        terms.join(" + ")
    };
    let energy = |kind: ElementKind, order: usize, numeric: bool| energy_sum(c, kind, order, numeric);
    Step {
        id: "energies",
        title: "Kinetic energy, potential energy and dissipation function",
        prose: prose(&[
            "Each coordinate's velocity carries kinetic energy with its own mass or moment of inertia: the centres of mass G₁, G₂, G₃ are the reference points, so no cross terms appear.",
            "The springs store ½kδ² and the dampers dissipate at the rate 2D, with Rayleigh's dissipation function D = ½Σcδ̇².",
        ]),
        equations: vec![
            c.eq("kinetic".into(), "", &|| format!("T = \\tfrac12\\left({}\\right)", kinetic(false)), &|| format!("T = \\tfrac12\\left({}\\right)", kinetic(true))),
            c.eq("potential".into(), "", &|| format!("V = \\tfrac12\\left[{}\\right]", energy(ElementKind::Spring, 0, false)), &|| format!("V = \\tfrac12\\left[{}\\right]", energy(ElementKind::Spring, 0, true))),
            c.eq("dissipation".into(), "", &|| format!("D = \\tfrac12\\left[{}\\right]", energy(ElementKind::Damper, 1, false)), &|| format!("D = \\tfrac12\\left[{}\\right]", energy(ElementKind::Damper, 1, true))),
        ],
    }
}

/// ∂V/∂qᵢ written out element by element, two springs a line in an aligned block, so that the
/// sum stays readable on a page.
fn potential_partial(model: &Model, i: usize) -> String {
    let mut lines: Vec<String> = Vec::new();
    let mut count = 0;
    for e in model.elements.iter().filter(|e| e.kind == ElementKind::Spring) {
        let delta = e.deflection(model);
        let d = &delta.coordinates[i];
        if d.is_zero() {
            continue;
        }
        let k = Poly::param(e.coefficient);
        if count % 2 == 0 {
            lines.push(String::new());
        }
        let Some(line) = lines.last_mut() else { continue };
        if line.is_empty() && count > 0 {
            // Continuation lines start with their sign: write after a placeholder term.
            let mut signed = String::from("_");
            append_signed_term(&mut signed, &(&k * d), &format!("({})", delta.latex(false)));
            *line = signed[1..].trim_start().to_string();
        } else {
            append_signed_term(line, &(&k * d), &format!("({})", delta.latex(false)));
        }
        count += 1;
    }
    lines.join(" \\\\ &\\quad ")
}

/// 5. Lagrange's equation for each coordinate: eqs. (1)–(7), each beside the paper's printed form.
fn lagrange_step(c: &Context) -> Step {
    let s = c.s;
    let mut equations = vec![c.eq(
        "lagrange".into(),
        "",
        &|| "\\frac{d}{dt}\\frac{\\partial T}{\\partial \\dot{q}_i} - \\frac{\\partial T}{\\partial q_i} + \\frac{\\partial D}{\\partial \\dot{q}_i} + \\frac{\\partial V}{\\partial q_i} = 0, \\qquad \\frac{\\partial V}{\\partial q_i} = \\sum_e k_e\\,\\delta_e\\,\\frac{\\partial \\delta_e}{\\partial q_i}".into(),
        &|| "\\frac{d}{dt}\\frac{\\partial T}{\\partial \\dot{q}_i} - \\frac{\\partial T}{\\partial q_i} + \\frac{\\partial D}{\\partial \\dot{q}_i} + \\frac{\\partial V}{\\partial q_i} = 0".into(),
    )];
    // The paper prints its own car's equations: beside a car with extensions they would differ by
    // the new terms, not by misprints, so the printed forms are shown for the paper's car only.
    let papers_car = c.extensions.is_none();
    // The paper's seven equations in its order, then any coordinate the paper lacks (the seat's).
    let order: Vec<(usize, &str)> = PAPER_EQUATION.iter().copied().chain((PAPER_DOF..c.model.coordinates.len()).map(|i| (i, ""))).collect();
    for (printed_index, &(i, label)) in order.iter().enumerate() {
        equations.push(c.eq(
            format!("partial-{}", DOF_LATEX[i].replace('\\', "")),
            "",
            &|| format!("\\begin{{aligned}} \\frac{{\\partial V}}{{\\partial {}}} ={{}} & {} \\end{{aligned}}", DOF_LATEX[i], potential_partial(c.model, i)),
            &|| format!("\\frac{{\\partial V}}{{\\partial {}}} = \\ldots", DOF_LATEX[i]),
        ));
        equations.push(Equation {
            id: format!("eom-{}", printed_index + 1),
            label: label.into(),
            latex: if c.mode.symbolic { equation_of_motion(i, &s.mass, &s.damping, &s.stiffness, &s.input_stiffness, &s.input_damping) } else { String::new() },
            numeric: if c.mode.numeric { numeric_equation_of_motion(s, i, c.p) } else { String::new() },
            printed: if papers_car { PRINTED.get(printed_index).map(|p| p.to_string()) } else { None },
            erratum: if papers_car { erratum_note(&c.errata, label) } else { None },
        });
    }
    Step {
        id: "lagrange",
        title: "Lagrange's equation for each coordinate: eqs. (1)–(7)",
        prose: prose(&[
            "For each coordinate qᵢ, Lagrange's equation with the dissipation function gives one equation of motion. T depends only on the velocities, so ∂T/∂qᵢ = 0 and d/dt(∂T/∂q̇ᵢ) is the inertia term. ∂V/∂qᵢ collects, from every spring whose deflection contains qᵢ, its force kδ times the lever ∂δ/∂qᵢ; the dampers do the same with δ̇.",
            if papers_car {
                "The road displacements appear inside the tyre deflections; moved to the right-hand side they become the excitation. The equations are listed in the paper's order, each beside the paper's printed form."
            } else {
                "The road displacements appear inside the tyre deflections; moved to the right-hand side they become the excitation. The equations are listed in the paper's order; this car's extensions add terms the paper does not have, so its printed forms are shown only for the paper's car."
            },
        ]),
        equations,
    }
}

/// 6. Matrix form: eq. (8).
fn matrix_step(c: &Context) -> Step {
    let s = c.s;
    Step {
        id: "matrix-form",
        title: "Matrix form: eq. (8)",
        prose: prose(&[
            "Collecting the coefficients of the accelerations, velocities and displacements of each equation row by row gives the mass, damping and stiffness matrices; the road terms give the input matrices Ky and Cy, so that F = Ky y + Cy ẏ with y = [y₁ y₂ y₃ y₄]ᵀ. The matrices are symmetric because every entry comes from an energy: Kᵢⱼ = ∂²V/∂qᵢ∂qⱼ.",
        ]),
        equations: vec![
            c.eq("eq8".into(), "(8)", &|| "M\\ddot{X} + C\\dot{X} + KX = F = K_y\\,y + C_y\\,\\dot{y}".into(), &|| "M\\ddot{X} + C\\dot{X} + KX = K_y\\,y + C_y\\,\\dot{y}".into()),
            c.matrix_equation("M".into(), "", "M", &s.mass),
            c.matrix_equation("K".into(), "", "K", &s.stiffness),
            c.matrix_equation("C".into(), "", "C", &s.damping),
            c.matrix_equation("Ky".into(), "", "K_y", &s.input_stiffness),
            c.matrix_equation("Cy".into(), "", "C_y", &s.input_damping),
        ],
    }
}

/// Beyond the paper: the control panel's actuators, a force between each body corner and its
/// axle end, and what a linear controller does to the matrices.
fn actuators_step(c: &Context) -> Step {
    let s = c.s;
    let names: Vec<&str> = crate::model::ACTUATOR_LATEX.to_vec();
    Step {
        id: "actuators",
        title: "Beyond the paper: actuators at the corners",
        prose: prose(&[
            "The control panel puts a force actuator at each corner, beside the spring and damper, between the body corner z_i and the axle end u_i. A force F_i > 0 pushes the corner up and the axle end down; its virtual work is F_i·(δz_i − δu_i), so the generalized force of coordinate j is F_i·(∂z_i/∂q_j − ∂u_i/∂q_j): column i of B_u is the corner's row minus the axle end's (their deflection rows above).",
            "A linear controller feeds back the motion, F = −G_q q − G_v q̇. It only changes the matrices of the equations: the closed loop is M q̈ + (C + B_u G_v) q̇ + (K + B_u G_q) q = K_y y + C_y ẏ, whose damping and stiffness need no longer be symmetric. Skyhook is G_v = g·Z (Z the corners' rows: F_i = −g·ż_i), groundhook G_v = −g·U (F_i = g·u̇_i), and an LQ-optimal gain fills G_q and G_v from the Riccati equation. A semi-active damper can only dissipate: its law makes the car nonlinear, so it has a transient response but no matrices of its own.",
        ]),
        equations: vec![
            c.same("eq-actuators", "", "M\\ddot{X} + C\\dot{X} + KX = K_y\\,y + C_y\\,\\dot{y} + B_u F"),
            c.same("actuator-force", "", &format!("F = [{}]^T", names.join(",\\ "))),
            c.matrix_equation("Bu".into(), "", "B_u", &s.actuators),
            c.same("closed-loop", "", "F = -G_q X - G_v \\dot{X}:\\quad M\\ddot{X} + (C + B_u G_v)\\dot{X} + (K + B_u G_q) X = K_y\\,y + C_y\\,\\dot{y}"),
        ],
    }
}

/// The rows `idx` of a matrix, and its columns `idx` too unless `cols` are given.
fn block(m: &PolyMatrix, idx: &[usize], cols: Option<&[usize]>) -> PolyMatrix {
    idx.iter()
        .map(|&i| match cols {
            Some(c) => c.iter().map(|&j| m[i][j].clone()).collect(),
            None => idx.iter().map(|&j| m[i][j].clone()).collect(),
        })
        .collect()
}

/// Eqs. (10)–(14) or (15)–(19): one group's M, C, K, coordinates X and forcing F.
fn group_equations(c: &Context, g: usize, idx: &[usize]) -> Vec<Equation> {
    let s = c.s;
    let n = g + 1;
    let labels = [["(10)", "(11)", "(12)", "(13)", "(14)"], ["(15)", "(16)", "(17)", "(18)", "(19)"]];
    // The paper's numbers belong to its two groups; a coupled car's one set has none.
    let l = if s.groups.len() == 2 { labels.get(g).copied().unwrap_or(["", "", "", "", ""]) } else { ["", "", "", "", ""] };
    let coordinates: Vec<&str> = idx.iter().map(|&i| DOF_LATEX[i]).collect();
    let forcing: Vec<String> = idx
        .iter()
        .map(|&i| {
            let ky: Vec<(Poly, String)> = (0..INPUTS).map(|r| (s.input_stiffness[i][r].clone(), INPUT_LATEX[r].to_string())).collect();
            let cy: Vec<(Poly, String)> = (0..INPUTS).map(|r| (s.input_damping[i][r].clone(), dot(INPUT_LATEX[r], 1))).collect();
            let sum = join_sums(factored_sum(&ky), factored_sum(&cy));
            if sum.is_empty() {
                "0".to_string()
            } else {
                sum
            }
        })
        .collect();
    let x_text = format!("X^{{({n})}} = [{}]^T", coordinates.join("\\ "));
    let mut x_eq = c.same(&format!("X{n}"), l[3], &x_text);
    let mut f_eq = c.eq(format!("F{n}"), l[4], &|| format!("F^{{({n})}} = \\begin{{bmatrix}} {} \\end{{bmatrix}}", forcing.join(" \\\\ ")), &|| format!("F^{{({n})}} = K_y^{{({n})}} y + C_y^{{({n})}}\\dot y"));
    if g == 1 && c.mode.symbolic && c.extensions.is_none() {
        x_eq.printed = Some(PRINTED_18.into());
        x_eq.erratum = erratum_note(&c.errata, "(18)");
        f_eq.printed = Some(PRINTED_19.into());
        f_eq.erratum = erratum_note(&c.errata, "(19)");
    }
    vec![
        c.matrix_equation(format!("M{n}"), l[0], &format!("M^{{({n})}}"), &block(&s.mass, idx, None)),
        c.matrix_equation(format!("C{n}"), l[1], &format!("C^{{({n})}}"), &block(&s.damping, idx, None)),
        c.matrix_equation(format!("K{n}"), l[2], &format!("K^{{({n})}}"), &block(&s.stiffness, idx, None)),
        x_eq,
        f_eq,
    ]
}

/// 7. The two decoupled groups: eqs. (9a), (9b) through (19).
fn groups_step(c: &Context) -> Step {
    let groups = &c.s.groups;
    let mut equations: Vec<Equation> = (0..groups.len())
        .map(|g| {
            let n = g + 1;
            let label = match (groups.len(), g) {
                (1, _) => "(9)",
                (_, 0) => "(9a)",
                _ => "(9b)",
            };
            c.same(&format!("eq9-{n}"), label, &format!("M^{{({n})}}\\ddot{{X}}^{{({n})}} + C^{{({n})}}\\dot{{X}}^{{({n})}} + K^{{({n})}}X^{{({n})}} = F^{{({n})}}"))
        })
        .collect();
    for (g, idx) in groups.iter().enumerate() {
        equations.extend(group_equations(c, g, idx));
    }
    let coupled = groups.len() == 1;
    let mut paragraphs = vec![if coupled {
        "Searching the matrices for entries that couple one coordinate to another finds one connected set: the off-diagonal blocks of M, C and K are not all zero, and in this model the coordinates do not split into independent groups.".to_string()
    } else {
        let sets: Vec<String> = groups
            .iter()
            .map(|g| format!("({}), {}", g.iter().map(|&i| c.model.coordinates[i].plain).collect::<Vec<_>>().join(", "), crate::model::group_name(&c.model.coordinates, g)))
            .collect();
        let sizes: Vec<String> = groups.iter().map(|g| format!("a {}-DOF", g.len())).collect();
        format!("Searching the matrices for entries that couple one coordinate to another finds {} connected sets and no entry between them: {}. Reordered, M, C and K are block diagonal, and the equations split into {} system.", groups.len(), sets.join(" and "), sizes.join(" and "))
    }];
    paragraphs.push("Why they split in the paper's car: every tyre and spring sits at the same track ±B about the body's centre of mass, so bounce and pitch move the left and right points of a pair equally and roll moves them oppositely; the cross terms of the right side cancel those of the left. Road input still drives both groups: the sum of a pair's inputs drives group 1, their difference group 2.".to_string());
    if c.extensions.front_bar || c.extensions.rear_bar {
        paragraphs.push("The anti-roll bars add stiffness between the rolls only (terms in γ and γᵢ), so they stiffen the roll group and keep the split.".to_string());
    }
    if c.extensions.offset {
        paragraphs.push("What breaks it here: with G₃ off the centre line by e, the right corners are B + e and the left B − e from it, so the two sides no longer cancel, and a body bounce x₃ now rolls the body through the terms in e (K and C gain entries between x₃, λ and γ). That one asymmetry joins bounce, pitch and roll into one set.".to_string());
    }
    Step {
        id: "groups",
        title: if coupled { "One coupled set instead of two groups: eq. (9)" } else { "Two decoupled groups: eqs. (9a), (9b) through (19)" },
        prose: paragraphs,
        equations,
    }
}

/// 8. Free vibration and the eigenproblem: eq. (20).
fn eigenproblem_step(c: &Context) -> Step {
    Step {
        id: "eigenproblem",
        title: "Free vibration and the eigenproblem: eq. (20)",
        prose: prose(&[
            "Without damping and road input each group vibrates freely. Trying X = φ sin ωt turns each group's equations into a symmetric generalized eigenproblem; its roots ω² are the squared natural frequencies and φ the mode shapes.",
            "The paper solves it by matrix iteration with sweeping: iterating φ ← K⁻¹Mφ converges to the lowest mode, and multiplying by the sweeping matrix removes each mode found before the next is sought.",
        ]),
        equations: vec![
            c.same("eq20a", "(20a)", "M^{(1)}\\ddot{X}^{(1)} + K^{(1)}X^{(1)} = 0"),
            c.same("eq20b", "(20b)", "M^{(2)}\\ddot{X}^{(2)} + K^{(2)}X^{(2)} = 0"),
            c.eq("eigen".into(), "", &|| "\\left(K^{(g)} - \\omega^2 M^{(g)}\\right)\\varphi = 0, \\qquad \\det\\left(K^{(g)} - \\omega^2 M^{(g)}\\right) = 0, \\qquad f = \\frac{\\omega}{2\\pi}".into(), &|| "\\left(K^{(g)} - \\omega^2 M^{(g)}\\right)\\varphi = 0".into()),
            c.eq("iteration".into(), "", &|| "\\varphi_{k+1} = \\frac{D\\,\\varphi_k}{\\max|D\\,\\varphi_k|}, \\quad D = K^{-1}M, \\qquad D \\leftarrow D\\left(I - \\frac{\\varphi\\varphi^T M}{\\varphi^T M \\varphi}\\right)".into(), &|| "D = K^{-1}M".into()),
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_equation_1_reads_like_the_paper_with_lambda_restored() {
        let s = full_car_symbolic();
        let e = equation_of_motion(0, &s.mass, &s.damping, &s.stiffness, &s.input_stiffness, &s.input_damping);
        assert_eq!(e, "m_1\\ddot{x}_1 + 2(k_1 + k_2)x_1 - 2k_2x_3 - 2k_2L_1\\lambda + 2(c_1 + c_2)\\dot{x}_1 - 2c_2\\dot{x}_3 - 2c_2L_1\\dot{\\lambda} = k_1(y_1 + y_2) + c_1(\\dot{y}_1 + \\dot{y}_2)");
    }

    #[test]
    fn roll_equations_are_driven_by_differences() {
        let s = full_car_symbolic();
        let e = equation_of_motion(4, &s.mass, &s.damping, &s.stiffness, &s.input_stiffness, &s.input_damping);
        assert!(e.ends_with("= -k_1B(y_1 - y_2) - c_1B(\\dot{y}_1 - \\dot{y}_2)"), "{e}");
    }

    #[test]
    fn every_erratum_differs_from_its_derivation_and_the_known_ones_are_found() {
        let list = errata(&crate::output::paper_findings());
        for e in &list {
            assert_ne!(e.printed.replace(['{', '}'], ""), e.derived.replace(['{', '}'], ""), "{}", e.equation);
        }
        let pitch = list.iter().find(|e| e.equation == "(7)" && e.printed.contains("k_{2}L_{1}^{2}")).unwrap();
        assert_eq!(pitch.derived, "2(k_2L_1^{2} + k_3L_2^{2})\\lambda");
        let bounce_rate = list.iter().find(|e| e.equation == "(7)" && e.printed.contains("\\dot{x}_{3}")).unwrap();
        assert_eq!(bounce_rate.derived, "2(c_2L_1 - c_3L_2)\\dot{x}_3");
        let lost_lambda = list.iter().find(|e| e.equation == "(1)").unwrap();
        assert_eq!(lost_lambda.derived, "-2k_2L_1\\lambda");
        let roll_drive = list.iter().find(|e| e.equation == "(19)").unwrap();
        assert_eq!(roll_drive.derived, "-k_1B(y_1 - y_2) - c_1B(\\dot{y}_1 - \\dot{y}_2)");
        for key in ["(1)", "(2)", "(4)", "(6)", "(7)", "(9b)", "(18)", "(19)", "Section 4"] {
            assert!(list.iter().any(|e| e.equation == key), "{key}");
        }
        // The paper's Fig. 4(e) is missing from its text and its claims rest on assumed damping:
        // they are not reproduced, which is weaker than an error shown in a printed equation.
        let figure = list.iter().filter(|e| e.equation == "Section 4, Fig. 4(e)").map(|e| e.kind).collect::<Vec<_>>();
        assert_eq!(figure, ["notReproduced", "notReproduced"]);
    }

    #[test]
    fn derivation_has_the_eight_steps_and_all_seven_equations() {
        // The paper's eight steps, then the actuators of the control panel.
        let d = derivation(&Parameters::default(), &Findings::UNKNOWN);
        assert_eq!(d.steps.len(), 9);
        assert_eq!(d.steps[8].id, "actuators");
        let labels: Vec<&str> = d.steps[4].equations.iter().map(|e| e.label.as_str()).filter(|l| !l.is_empty()).collect();
        assert_eq!(labels, ["(1)", "(2)", "(3)", "(4)", "(5)", "(6)", "(7)"]);
        let eq7 = d.steps[4].equations.iter().find(|e| e.label == "(7)").unwrap();
        assert_eq!(eq7.erratum.as_ref().unwrap().kind, "substance");
        let eq3 = d.steps[4].equations.iter().find(|e| e.label == "(3)").unwrap();
        assert!(eq3.erratum.is_none(), "eq. (3) is printed correctly");
    }

    #[test]
    fn the_actuators_columns_are_each_corners_row_minus_its_axle_ends() {
        // Domain conventions: corner 1 (front right) x3 + L1·λ − B·γ, axle end x1 − B·γ1.
        let s = crate::model::assembly::full_car_symbolic();
        let column: Vec<String> = s.actuators.iter().map(|row| row[0].text()).collect();
        assert_eq!(column, ["-1", "0", "1", "L1", "B", "0", "-B"]);
        let step = derivation(&Parameters::default(), &Findings::UNKNOWN).steps.into_iter().find(|s| s.id == "actuators").unwrap();
        let bu = step.equations.iter().find(|e| e.id == "Bu").unwrap();
        assert!(bu.latex.starts_with("B_u = \\begin{bmatrix} -1 & -1 & 0 & 0"), "{}", bu.latex);
    }

    #[test]
    fn numbers_follow_the_car_and_the_symbols_do_not() {
        let a = derivation(&Parameters::default(), &Findings::UNKNOWN);
        let b = derivation(&Parameters { k2: 60_000.0, ..Parameters::default() }, &Findings::UNKNOWN);
        let eq1 = |d: &Derivation| d.steps[4].equations.iter().find(|e| e.label == "(1)").unwrap().clone();
        assert_eq!(eq1(&a).latex, eq1(&b).latex);
        // 2k2 = 1.2e5 couples x1 to x3 in the numeric form of eq. (1).
        assert!(eq1(&b).numeric.contains("1.2\\times 10^{5}\\,x_3"), "{}", eq1(&b).numeric);
        assert!(eq1(&a).numeric.contains("10^{5}\\,x_3"));
        assert!(a.steps.iter().flat_map(|s| &s.equations).all(|e| !e.latex.is_empty() && !e.numeric.is_empty()));
    }

    #[test]
    fn equations_with_every_extension_equal_the_sympy_derivation_term_by_term() {
        // tests/reference/fullcar_extended.py derives every coefficient from the energies; each
        // equation written from those coefficients must read exactly as the derivation's.
        let p = Parameters { kr1: 20_000.0, kr2: 10_000.0, e: 0.1, ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.35, ..Parameters::default() };
        let d = derivation(&p, &Findings::UNKNOWN);
        let lagrange = d.steps.iter().find(|s| s.id == "lagrange").unwrap();
        let n = 8;
        let reference = |key: &str, columns: usize| -> PolyMatrix { (0..n).map(|i| (0..columns).map(|j| crate::model::reference::term(key, i, j).0).collect()).collect() };
        let (m, c, k, ky, cy) = (reference("M", n), reference("C", n), reference("K", n), reference("Ky", INPUTS), reference("Cy", INPUTS));
        for (number, &(i, _)) in PAPER_EQUATION.iter().chain(&[(7, "")]).enumerate() {
            let ours = lagrange.equations.iter().find(|e| e.id == format!("eom-{}", number + 1)).unwrap();
            assert_eq!(ours.latex, equation_of_motion(i, &m, &c, &k, &ky, &cy), "equation of {}", DOF_LATEX[i]);
            assert!(ours.printed.is_none(), "the paper prints no equation of this car");
        }
        let energies = d.steps.iter().find(|s| s.id == "energies").unwrap();
        let potential = &energies.equations.iter().find(|e| e.id == "potential").unwrap().latex;
        assert!(potential.contains("k_{r1}(\\gamma - \\gamma_1)^2") && potential.contains("k_{r2}(\\gamma - \\gamma_2)^2"), "{potential}");
        let groups = d.steps.iter().find(|s| s.id == "groups").unwrap();
        assert!(groups.prose.iter().any(|p| p.contains("What breaks it")), "the groups step says why the offset couples them");
        assert!(groups.equations.iter().any(|e| e.label == "(9)"));
        // The seat's coordinate, mass and spring are in the derivation.
        let coordinates = d.steps.iter().find(|s| s.id == "coordinates").unwrap();
        assert!(coordinates.equations[0].latex.ends_with("\\gamma,\\ x_s]^T"), "{}", coordinates.equations[0].latex);
        let kinetic = &energies.equations.iter().find(|e| e.id == "kinetic").unwrap().latex;
        assert!(kinetic.contains("m_s\\dot{x_s}^2"), "{kinetic}");
        assert!(potential.contains("k_s(x_s - x_3 - l_s\\lambda - b_s\\gamma)^2"), "{potential}");
    }

    #[test]
    fn numbers_are_written_compactly() {
        assert_eq!(latex_number(250000.0), "2.5\\times 10^{5}");
        assert_eq!(latex_number(0.75), "0.75");
        assert_eq!(latex_number(-2.0), "-2");
        assert_eq!(latex_number(1000.0), "1000");
        assert_eq!(latex_number(100000.0), "10^{5}");
    }
}
