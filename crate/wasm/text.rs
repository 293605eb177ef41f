//! The text exports: the matrices as symbols, the derivation of the equations of motion and the
//! errata of the paper's printed equations.

use super::*;
use crate::model::assembly::{full_car_model, full_car_symbolic, PolyMatrix};


#[derive(Serialize, Clone)]
struct SymbolicMatrix {
    latex: Vec<Vec<String>>,
    text: Vec<Vec<String>>,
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

#[derive(Serialize, Clone)]
#[allow(non_snake_case)]
struct SymbolicSet {
    M: SymbolicMatrix,
    C: SymbolicMatrix,
    K: SymbolicMatrix,
    Ky: SymbolicMatrix,
    Cy: SymbolicMatrix,
}

#[derive(Serialize, Clone)]
#[allow(non_snake_case)]
struct SourceSet {
    C: Vec<Vec<Vec<&'static str>>>,
    K: Vec<Vec<Vec<&'static str>>>,
    Ky: Vec<Vec<Vec<&'static str>>>,
    Cy: Vec<Vec<Vec<&'static str>>>,
}

/// The symbolic strings and contributor names do not depend on the numbers: built once.
fn symbolic_parts() -> &'static (SymbolicSet, SourceSet) {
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

/// M, C, K, Ky, Cy as LaTeX and plain text, with the springs and dampers behind each entry.
#[wasm_bindgen(js_name = symbolicMatrices)]
pub fn symbolic_matrices() -> JsResult {
    let (symbolic, sources) = symbolic_parts();
    let o = Object::new();
    set(&o, "symbolic", &to_js(symbolic)?);
    set(&o, "sources", &to_js(sources)?);
    Ok(o.into())
}

/// The derivation of the equations of motion, step by step, with the paper's errata.
#[wasm_bindgen]
pub fn derivation(params: JsValue) -> JsResult {
    to_js(&crate::text::derivation::derivation(&parameters(&params)?))
}

/// Every difference found between the paper's printed equations and the derivation.
#[wasm_bindgen]
pub fn errata() -> JsResult {
    to_js(&crate::text::derivation::errata())
}


