//! The symbolic matrices as text for the page: every entry of M, C, K, Ky, Cy as LaTeX and plain
//! text, and the springs and dampers behind each entry. None of it depends on the numbers.

use crate::model::assembly::{model_for, symbolic_for, PolyMatrix};
use crate::model::{Extensions, Model};
use serde::Serialize;

/// One matrix of polynomials, as LaTeX and as plain text.
#[derive(Serialize, Clone)]
pub struct SymbolicMatrix {
    /// Each entry as LaTeX.
    pub latex: Vec<Vec<String>>,
    /// Each entry as plain text.
    pub text: Vec<Vec<String>>,
}

fn symbolic_matrix(m: &PolyMatrix) -> SymbolicMatrix {
    SymbolicMatrix {
        latex: m.iter().map(|r| r.iter().map(|p| p.latex()).collect()).collect(),
        text: m.iter().map(|r| r.iter().map(|p| p.text()).collect()).collect(),
    }
}

fn source_names(model: &Model, sources: &[Vec<Vec<usize>>]) -> Vec<Vec<Vec<&'static str>>> {
    sources.iter().map(|r| r.iter().map(|c| c.iter().map(|&e| model.elements[e].name).collect()).collect()).collect()
}

/// What each column of Bu is, for its entries' sources.
const ACTUATOR_SOURCES: [&str; 4] = ["front right actuator", "front left actuator", "rear right actuator", "rear left actuator"];

/// M, C, K, Ky, Cy, Bu as text.
#[derive(Serialize, Clone)]
#[allow(non_snake_case)]
pub struct SymbolicSet {
    M: SymbolicMatrix,
    C: SymbolicMatrix,
    K: SymbolicMatrix,
    Ky: SymbolicMatrix,
    Cy: SymbolicMatrix,
    Bu: SymbolicMatrix,
}

/// For C, K, Ky, Cy: the names of the springs and dampers behind each entry.
#[derive(Serialize, Clone)]
#[allow(non_snake_case)]
pub struct SourceSet {
    C: Vec<Vec<Vec<&'static str>>>,
    K: Vec<Vec<Vec<&'static str>>>,
    Ky: Vec<Vec<Vec<&'static str>>>,
    Cy: Vec<Vec<Vec<&'static str>>>,
    Bu: Vec<Vec<Vec<&'static str>>>,
}

/// The symbolic strings and contributor names depend only on which extensions the car has, not
/// on its numbers: built once for each set.
pub fn symbolic_parts(extensions: Extensions) -> &'static (SymbolicSet, SourceSet) {
    static PARTS: [std::sync::OnceLock<(SymbolicSet, SourceSet)>; Extensions::COUNT] = [const { std::sync::OnceLock::new() }; Extensions::COUNT];
    PARTS[extensions.index()].get_or_init(|| {
        let s = symbolic_for(extensions);
        let model = model_for(extensions);
        (
            SymbolicSet {
                M: symbolic_matrix(&s.mass),
                C: symbolic_matrix(&s.damping),
                K: symbolic_matrix(&s.stiffness),
                Ky: symbolic_matrix(&s.input_stiffness),
                Cy: symbolic_matrix(&s.input_damping),
                Bu: symbolic_matrix(&s.actuators),
            },
            SourceSet {
                C: source_names(model, &s.damping_sources),
                K: source_names(model, &s.stiffness_sources),
                Ky: source_names(model, &s.input_stiffness_sources),
                Cy: source_names(model, &s.input_damping_sources),
                // Each entry of Bu is a lever of its corner's actuator.
                Bu: s.actuators.iter().map(|row| row.iter().enumerate().map(|(a, p)| if p.is_zero() { Vec::new() } else { vec![ACTUATOR_SOURCES[a]] }).collect()).collect(),
            },
        )
    })
}

