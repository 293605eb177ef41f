//! The one boundary between JavaScript and the core: converts JS values to core types, calls the
//! core, converts back. Errors become JS `Error`s with `field`, `value`, `expected` and `kind` here and only here; every input is validated
//! before it reaches the core, so no input can reach a panic.
//!
//! The exports come in two modules, built separately so that the page's first view downloads only
//! the numbers: `solver` (feature "solver": parameters, matrices, modes, responses) and `text`
//! (feature "text": the symbolic matrices, the derivation and the errata, which only the panels
//! that typeset equations need). This file holds what both share.
#![cfg_attr(not(all(feature = "solver", feature = "text")), allow(dead_code, unused_imports))]

use crate::model::assembly::System;
use crate::error::ModelError;
use crate::model::params::{self, Parameters, PARAMETER_NAMES};
use js_sys::{Array, Float64Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[cfg(feature = "solver")]
mod options;
#[cfg(feature = "solver")]
mod solver;
#[cfg(feature = "solver")]
pub use solver::*;
#[cfg(feature = "text")]
mod text;
#[cfg(feature = "text")]
pub use text::*;

type JsResult = Result<JsValue, JsValue>;

/// The one conversion of a core error: a JS `Error` with the core's message and, as own
/// properties, `field` (the path the caller passed), `value`, `expected`, `kind` and, for a car
/// parameter, `parameter`.
fn js_error(e: ModelError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    let parts = e.parts();
    set(&error, "field", &JsValue::from_str(parts.field));
    set(&error, "value", &JsValue::from_str(parts.value));
    set(&error, "expected", &JsValue::from_str(&parts.expected));
    set(&error, "kind", &JsValue::from_str(parts.kind));
    if let Some(name) = e.parameter() {
        set(&error, "parameter", &JsValue::from_str(name));
    }
    error.into()
}

/// An internal failure (a result that cannot be converted): an `Error` of kind "numerical".
fn internal_error(message: &str) -> JsValue {
    js_error(ModelError::numerical("conversion of a result to JS", message))
}

/// Serializes small results as plain objects (never `Map`); `None` becomes `null`.
fn to_js<T: Serialize + ?Sized>(value: &T) -> JsResult {
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true).serialize_missing_as_null(true);
    value.serialize(&serializer).map_err(|e| internal_error(&e.to_string()))
}

fn set(target: &Object, key: &str, value: &JsValue) {
    // Reflect.set on a fresh plain object cannot fail.
    let _ = Reflect::set(target, &JsValue::from_str(key), value);
}

fn float_array(values: &[f64]) -> JsValue {
    Float64Array::from(values).into()
}

/// Describes a JS value for an error message, briefly.
fn describe(value: &JsValue) -> String {
    if value.is_undefined() {
        "undefined".into()
    } else if value.is_null() {
        "null".into()
    } else if let Some(s) = value.as_string() {
        let short: String = s.chars().take(40).collect();
        format!("the string {short:?}")
    } else if let Some(n) = value.as_f64() {
        crate::text::numfmt::number(n)
    } else if value.is_array() || Array::is_array(value) {
        "an array".into()
    } else if value.is_function() {
        "a function".into()
    } else if value.is_object() {
        "an object".into()
    } else if value.as_bool().is_some() {
        format!("the boolean {}", value.as_bool().unwrap_or_default())
    } else {
        "a value of another type".into()
    }
}

/// Reads a property without invoking a getter that throws into Rust.
fn get(source: &JsValue, key: &str) -> Result<JsValue, ModelError> {
    Reflect::get(source, &JsValue::from_str(key)).map_err(|_| ModelError::option(key, "unreadable", "a readable property"))
}

/// Checks that a value is a plain (non-array) object.
fn expect_object(value: &JsValue, what: &str) -> Result<(), ModelError> {
    if value.is_object() && !Array::is_array(value) && !value.is_function() {
        Ok(())
    } else {
        Err(ModelError::option(what, describe(value), "an object"))
    }
}

/// The own enumerable keys of an object.
/// The own string keys of an object, through a binding that catches: a Proxy whose trap
/// throws gives an error here instead of a JS exception unwinding through Rust.
fn keys(value: &JsValue) -> Result<Vec<String>, ModelError> {
    let Some(o) = value.dyn_ref::<Object>() else { return Ok(Vec::new()) };
    let own = Reflect::own_keys(o).map_err(|_| ModelError::option("object", "whose keys cannot be read", "a plain object"))?;
    let mut out = Vec::new();
    for i in 0..own.length() {
        if let Some(k) = own.get(i).as_string() {
            out.push(k);
        }
    }
    Ok(out)
}

/// The length of an array, read without copying it (`Array.from` would walk every slot first).
fn array_length(value: &JsValue, path: &str) -> Result<usize, ModelError> {
    match get(value, "length")?.as_f64() {
        Some(n) if n >= 0.0 && n.fract() == 0.0 => Ok(n.min(usize::MAX as f64) as usize),
        _ => Err(ModelError::option(path, "an array without a length", "an array")),
    }
}

/// Element `i` of an array, through a binding that catches.
fn element(value: &JsValue, i: usize, path: &str) -> Result<JsValue, ModelError> {
    Reflect::get_u32(value, i as u32).map_err(|_| ModelError::option(format!("{path}[{i}]"), "unreadable", "a readable element"))
}

/// Converts a JS object with the paper's 16 names into validated parameters.
pub(crate) fn parse_parameters(value: &JsValue) -> Result<Parameters, ModelError> {
    expect_object(value, "params")?;
    for key in keys(value)? {
        if !PARAMETER_NAMES.contains(&key.as_str()) {
            let short: String = key.chars().take(40).collect();
            return Err(ModelError::UnknownField { field: short, expected: PARAMETER_NAMES.join(", "), parameter: true });
        }
    }
    let mut values = [0.0; params::PARAMETER_COUNT];
    for (i, name) in PARAMETER_NAMES.iter().enumerate() {
        let v = get(value, name)?;
        if v.is_undefined() {
            return Err(ModelError::InvalidParameter { field: name.to_string(), value: "missing".into(), expected: "a number".into() });
        }
        let number = v.as_f64().ok_or_else(|| ModelError::InvalidParameter {
            field: name.to_string(),
            value: describe(&v),
            expected: "a number".into(),
        })?;
        values[i] = number;
    }
    Parameters::from_values(values)
}

/// Reads an optional number field of an options object.
pub(crate) fn optional_number(options: &JsValue, key: &str, path: &str) -> Result<Option<f64>, ModelError> {
    let v = get(options, key)?;
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    match v.as_f64() {
        Some(n) if n.is_finite() => Ok(Some(n)),
        Some(n) => Err(ModelError::option(format!("{path}{key}"), n, "a finite number")),
        None => Err(ModelError::option(format!("{path}{key}"), describe(&v), "a number")),
    }
}

/// Installs the panic hook, for diagnosis only: a panic still ends the module.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}
