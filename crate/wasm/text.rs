//! The text exports: the matrices as symbols, the derivation of the equations of motion and the
//! errata of the paper's printed equations.

use super::*;

/// M, C, K, Ky, Cy as LaTeX and plain text, with the springs and dampers behind each entry.
#[wasm_bindgen(js_name = symbolicMatrices)]
pub fn symbolic_matrices() -> JsResult {
    let (symbolic, sources) = crate::text::matrices::symbolic_parts();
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


