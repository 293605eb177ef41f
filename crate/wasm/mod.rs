//! The one boundary between JavaScript and the core: reads each JS argument once into the core's
//! value tree (`reader`), calls the core, converts its result back. Errors become JS `Error`s with
//! `field`, `value`, `expected` and `kind` here and only here; all validation is the core's, so no
//! input can reach a panic.
//!
//! The exports come in three modules, built separately so that the page's first view downloads
//! only what its opening panels show: `first` (feature "first": parameters, model facts, presets,
//! matrices, natural and damped modes), `solver` (feature "solver": those and every response) and
//! `text` (feature "text": the symbolic matrices, the derivation and the errata, which only the
//! panels that typeset equations need). This file holds what they share.
#![cfg_attr(not(all(feature = "solver", feature = "text")), allow(dead_code, unused_imports))]

use crate::error::ModelError;
use crate::model::params::Parameters;
use crate::output::Out;
use js_sys::{Array, Float64Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

mod reader;
#[cfg(feature = "first")]
mod solver;
#[cfg(feature = "first")]
pub use solver::*;
#[cfg(feature = "text")]
mod text;
#[cfg(feature = "text")]
pub use text::*;

type JsResult = Result<JsValue, JsValue>;

// The declarations the exports' signatures name (`www/pkg/*.d.ts`), each from the table the code
// reads or gives: the parameters from `parameter_table!`, the option objects from `option_objects!`,
// the results from the results themselves (`results.d.ts`, generated and checked by
// tests/result_types.rs). wasm-bindgen moves them into the .d.ts and leaves no byte in the module.
#[wasm_bindgen(typescript_custom_section)]
const CAR_PARAMETERS: &str = crate::model::params::PARAMETERS_TYPESCRIPT;
#[wasm_bindgen(typescript_custom_section)]
const OPTIONS: &str = crate::options::OPTIONS_TYPESCRIPT;
#[wasm_bindgen(typescript_custom_section)]
const RESULTS: &str = include_str!("results.d.ts");

// The first-view module's allocator (feature "small-alloc"): wasm runs one thread, which is what
// `AssumeSingleThreaded` asserts.
#[cfg(feature = "small-alloc")]
#[global_allocator]
static ALLOCATOR: lol_alloc::AssumeSingleThreaded<lol_alloc::FreeListAllocator> =
    unsafe { lol_alloc::AssumeSingleThreaded::new(lol_alloc::FreeListAllocator::new()) };

/// The one conversion of a core error: a JS `Error` with the core's message and, as own
/// properties, `field` (the path the caller passed), `value`, `expected`, `kind`, for a car
/// parameter `parameter`, and where the refusal has numbers its range `min` and/or `max`, or the
/// `limit` it went past, with `unit` (a refusal by one of the solver's limits has that limit's `kind`).
fn js_error(e: ModelError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    let parts = e.parts();
    set(&error, "field", &JsValue::from_str(parts.field));
    set(&error, "value", &JsValue::from_str(parts.value));
    set(&error, "expected", &JsValue::from_str(&parts.expected));
    set(&error, "kind", &JsValue::from_str(parts.kind));
    if let Some(name) = e.parameter_field().filter(|name| crate::model::params::PARAMETER_NAMES.contains(name)) {
        set(&error, "parameter", &JsValue::from_str(name));
    }
    // The range's numbers, so that the page writes its message without reading `expected`.
    if let Some(limits) = e.limits() {
        for (key, bound) in [("min", limits.min), ("max", limits.max), ("limit", limits.limit)] {
            if let Some(v) = bound {
                set(&error, key, &JsValue::from_f64(v));
            }
        }
        set(&error, "unit", &JsValue::from_str(limits.unit));
    }
    error.into()
}

/// Serializes small results as plain objects (never `Map`); `None` becomes `null`.
fn to_js<T: Serialize + ?Sized>(value: &T) -> JsResult {
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true).serialize_missing_as_null(true);
    value.serialize(&serializer).map_err(|e| js_error(ModelError::numerical("conversion of a result to JS", e.to_string())))
}

/// Converts a result tree as it is: records to objects, series to `Float64Array`s.
fn out_to_js(out: &Out) -> JsValue {
    match out {
        Out::Number(n) => JsValue::from_f64(*n),
        Out::Optional(n) => n.map_or(JsValue::NULL, JsValue::from_f64),
        Out::Flag(b) => JsValue::from_bool(*b),
        Out::Text(s) => JsValue::from_str(s),
        Out::Texts(list) => list.iter().map(|s| JsValue::from_str(s)).collect::<Array>().into(),
        Out::Series(values) => Float64Array::from(&values[..]).into(),
        Out::List(items) => items.iter().map(out_to_js).collect::<Array>().into(),
        Out::Record(fields) => {
            let o = Object::new();
            for (key, value) in fields {
                set(&o, key, &out_to_js(value));
            }
            o.into()
        }
    }
}

fn set(target: &Object, key: &str, value: &JsValue) {
    // Reflect.set on an object this module made cannot fail.
    let _ = Reflect::set(target, &JsValue::from_str(key), value);
}

/// Reads the car's parameters from JS and validates them.
fn parameters(params: &JsValue) -> Result<Parameters, JsValue> {
    reader::read(params, "params").and_then(|v| crate::options::parameters(&v)).map_err(js_error)
}

/// Reads an options argument from JS into the core's value tree.
fn options(options: &JsValue) -> Result<crate::options::Value, JsValue> {
    reader::read(options, "options").map_err(js_error)
}

/// Installs the panic hook (feature "panic-hook"), for diagnosis only: a panic still ends the module.
#[cfg(feature = "panic-hook")]
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}
