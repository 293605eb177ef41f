//! The text exports: the matrices as symbols, the derivation of the equations of motion and the
//! errata of the paper's printed equations.

use super::*;

/// M, C, K, Ky, Cy as LaTeX and plain text, with the springs and dampers behind each entry, for
/// the model with the extensions `params` switch on (the paper's car without `params`).
#[wasm_bindgen(js_name = symbolicMatrices, unchecked_return_type = "SymbolicMatrices")]
pub fn symbolic_matrices(#[wasm_bindgen(unchecked_param_type = "CarParameters | undefined")] params: JsValue) -> JsResult {
    let extensions = if params.is_undefined() || params.is_null() { crate::model::Extensions::default() } else { crate::model::Extensions::of(&parameters(&params)?) };
    let (symbolic, sources) = crate::text::matrices::symbolic_parts(extensions);
    let o = Object::new();
    set(&o, "symbolic", &to_js(symbolic)?);
    set(&o, "sources", &to_js(sources)?);
    Ok(o.into())
}

/// The derivation of the equations of motion, step by step, with the paper's errata.
#[wasm_bindgen(unchecked_return_type = "Derivation")]
pub fn derivation(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue) -> JsResult {
    to_js(&crate::text::derivation::derivation(&parameters(&params)?, &crate::output::paper_findings()))
}

/// Every difference found between the paper's printed equations and the derivation.
#[wasm_bindgen(unchecked_return_type = "Erratum[]")]
pub fn errata() -> JsResult {
    to_js(&crate::text::derivation::errata(&crate::output::paper_findings()))
}


