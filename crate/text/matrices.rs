//! The symbolic matrices as text for the page: every entry of M, C, K, Ky, Cy as LaTeX and plain
//! text, and the springs and dampers behind each entry. None of it depends on the numbers.

use crate::model::assembly::{full_car_model, full_car_symbolic, PolyMatrix};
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

fn source_names(sources: &[Vec<Vec<usize>>]) -> Vec<Vec<Vec<&'static str>>> {
    let model = full_car_model();
    sources.iter().map(|r| r.iter().map(|c| c.iter().map(|&e| model.elements[e].name).collect()).collect()).collect()
}

/// M, C, K, Ky, Cy as text.
#[derive(Serialize, Clone)]
#[allow(non_snake_case)]
pub struct SymbolicSet {
    M: SymbolicMatrix,
    C: SymbolicMatrix,
    K: SymbolicMatrix,
    Ky: SymbolicMatrix,
    Cy: SymbolicMatrix,
}

/// For C, K, Ky, Cy: the names of the springs and dampers behind each entry.
#[derive(Serialize, Clone)]
#[allow(non_snake_case)]
pub struct SourceSet {
    C: Vec<Vec<Vec<&'static str>>>,
    K: Vec<Vec<Vec<&'static str>>>,
    Ky: Vec<Vec<Vec<&'static str>>>,
    Cy: Vec<Vec<Vec<&'static str>>>,
}

/// The symbolic strings and contributor names do not depend on the numbers: built once.
pub fn symbolic_parts() -> &'static (SymbolicSet, SourceSet) {
    static PARTS: std::sync::OnceLock<(SymbolicSet, SourceSet)> = std::sync::OnceLock::new();
    PARTS.get_or_init(|| {
        let s = full_car_symbolic();
        (
            SymbolicSet {
                M: symbolic_matrix(&s.mass),
                C: symbolic_matrix(&s.damping),
                K: symbolic_matrix(&s.stiffness),
                Ky: symbolic_matrix(&s.input_stiffness),
                Cy: symbolic_matrix(&s.input_damping),
            },
            SourceSet {
                C: source_names(&s.damping_sources),
                K: source_names(&s.stiffness_sources),
                Ky: source_names(&s.input_stiffness_sources),
                Cy: source_names(&s.input_damping_sources),
            },
        )
    })
}

