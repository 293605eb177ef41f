//! The one reader of JS inputs: turns a caller's value into the core's [`Value`] tree, once, and
//! never lets a JS exception unwind through Rust. Every JS operation on a caller's value goes
//! through a binding with wasm-bindgen's `catch` (a throwing getter, a Proxy trap, a revoked
//! Proxy all become an error naming the path); typed arrays are read by their real byte length
//! from the prototype's getter (an own `length` property is never consulted) and a detached buffer
//! is refused. Own string keys are read from every object, null-prototype ones included, so the
//! core can refuse unknown keys anywhere. Sizes are bounded before anything is copied.

use crate::error::ModelError;
use crate::options::Value;
use js_sys::{Array, Float64Array, JsString};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

// A caught exception must not cost anything: wasm-bindgen's `catch` on an import that returns a
// JS value leaks one externref-table slot each time the import throws (the slot of the value it
// never returned). So the two reads that return values put them into a holder array and return
// nothing; the holder is read afterwards, which cannot throw.
#[wasm_bindgen(inline_js = "export function getInto(holder, target, key) { holder[0] = Reflect.get(target, key); }
export function ownKeysInto(holder, target) { holder[0] = Reflect.ownKeys(target); }
export function numbersInto(out, target) { for (let i = 0; i < out.length; i++) { const v = Reflect.get(target, i); if (typeof v !== 'number') return false; out[i] = v; } return true; }")]
extern "C" {
    /// Copies `target[0 .. out.length]` into `out` while every element is a number; `false` at
    /// the first one that is not (the array is then read element by element, to say which).
    #[wasm_bindgen(catch, js_name = numbersInto)]
    fn numbers_into(out: &Float64Array, target: &JsValue) -> Result<bool, JsValue>;
    /// `holder[0] = Reflect.get(target, key)`.
    #[wasm_bindgen(catch, js_name = getInto)]
    fn get_into(holder: &Array, target: &JsValue, key: &JsValue) -> Result<(), JsValue>;
    /// `holder[0] = Reflect.ownKeys(target)`.
    #[wasm_bindgen(catch, js_name = ownKeysInto)]
    fn own_keys_into(holder: &Array, target: &JsValue) -> Result<(), JsValue>;
}

/// `Reflect.get(target, key)`; `Err` if a getter or a Proxy trap threw.
fn reflect_get(target: &JsValue, key: &JsValue) -> Result<JsValue, ()> {
    HOLDER.with(|holder| {
        get_into(holder, target, key).map_err(|_| ())?;
        Ok(holder.pop())
    })
}

/// `Reflect.ownKeys(target)`; `Err` if a Proxy trap threw.
fn reflect_own_keys(target: &JsValue) -> Result<Array, ()> {
    HOLDER.with(|holder| {
        own_keys_into(holder, target).map_err(|_| ())?;
        Ok(holder.pop().unchecked_into())
    })
}

thread_local! {
    /// The holder of a value being read (an array this module made; emptied by each read).
    static HOLDER: Array = Array::new();
}

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    fn is_array(value: &JsValue) -> Result<bool, JsValue>;
    #[wasm_bindgen(catch, js_namespace = ArrayBuffer, js_name = isView)]
    fn is_view(value: &JsValue) -> Result<bool, JsValue>;

    /// A `Float64Array` whose methods are the prototype's, as they were when the module loaded.
    #[wasm_bindgen(js_name = Float64Array)]
    type RealFloat64Array;
    /// `%TypedArray%.prototype.byteLength` called on the value: the real length, 0 if detached;
    /// throws for anything that is not a typed array (a Proxy over one included).
    #[wasm_bindgen(catch, method, getter, final, js_class = "Float64Array", js_name = byteLength)]
    fn byte_length(this: &RealFloat64Array) -> Result<f64, JsValue>;
    /// `%TypedArray%.prototype.set`, called on an array this module made, from the caller's.
    #[wasm_bindgen(catch, method, final, js_class = "Float64Array", js_name = set)]
    fn set_from(this: &RealFloat64Array, source: &RealFloat64Array) -> Result<(), JsValue>;

    /// A string primitive with `String.prototype.slice` as it was when the module loaded.
    #[wasm_bindgen(js_name = String)]
    type RealString;
    #[wasm_bindgen(catch, method, final, js_class = "String", js_name = slice)]
    fn slice(this: &RealString, start: u32, end: u32) -> Result<JsString, JsValue>;
}

/// Most entries of one array of any values (the largest list of objects or names any option
/// takes).
pub const MAX_ENTRIES: usize = crate::analysis::frf::MAX_FREQUENCIES;
/// Most entries of one array whose entries are all numbers, or of a `Float64Array`: a road
/// profile's distances or elevations.
pub const MAX_NUMBERS: usize = crate::inputs::profile::MAX_PROFILE_POINTS;
/// Most own keys of one object (no option object has more than seven).
pub const MAX_KEYS: usize = 64;
/// Deepest nesting read (`wheels.y1[0].height` is four levels below the options).
pub const MAX_DEPTH: usize = 6;
/// Most values read from one argument in all: a two-track profile's three series and more.
pub const MAX_VALUES: usize = 3 * MAX_NUMBERS + 4 * MAX_ENTRIES;
/// Longest string kept (no option takes a long one).
const MAX_TEXT: usize = 64;

/// Reads one argument; `root` names it ("params" or "options"), `parameter` says whether a
/// refusal is about the car's parameters.
pub fn read(value: &JsValue, root: &'static str) -> Result<Value, ModelError> {
    let mut reader = Reader { budget: MAX_VALUES, parameters: root == "params", root, max_numbers: MAX_NUMBERS };
    reader.value(value, "", 0)
}

/// Reads a record's samples, the one argument that may be longer than [`MAX_ENTRIES`]: a
/// `Float64Array` or an array of at most `MAX_RECORD_SAMPLES` values, named `samples`.
pub fn read_samples(value: &JsValue) -> Result<Value, ModelError> {
    let max = crate::measures::vibration::MAX_RECORD_SAMPLES;
    let mut reader = Reader { budget: max + 1, parameters: false, root: "samples", max_numbers: max };
    reader.value(value, "samples", 0)
}

struct Reader {
    budget: usize,
    parameters: bool,
    root: &'static str,
    /// Most entries of one array whose entries are all numbers, or of a `Float64Array` (a road
    /// profile's or, read by `read_samples`, a record's).
    max_numbers: usize,
}

impl Reader {
    fn refuse(&self, path: &str, value: impl Into<String>, expected: impl Into<String>) -> ModelError {
        let field = if path.is_empty() { self.root.to_string() } else { path.to_string() };
        if self.parameters && !path.is_empty() {
            ModelError::InvalidParameter { field, value: value.into(), expected: expected.into(), limits: None }
        } else {
            ModelError::option(field, value.into(), expected)
        }
    }

    fn value(&mut self, value: &JsValue, path: &str, depth: usize) -> Result<Value, ModelError> {
        if self.budget == 0 {
            return Err(self.refuse(path, "one value too many", format!("an input of at most {MAX_VALUES} values")));
        }
        self.budget -= 1;
        if value.is_undefined() {
            return Ok(Value::Undefined);
        }
        if value.is_null() {
            return Ok(Value::Null);
        }
        if let Some(n) = value.as_f64() {
            return Ok(Value::Number(n));
        }
        if let Some(b) = value.as_bool() {
            return Ok(Value::Bool(b));
        }
        if let Some(s) = value.dyn_ref::<JsString>() {
            // Only the first characters are copied into the module: a long string is never an option.
            let head = if s.length() as usize > MAX_TEXT { s.unchecked_ref::<RealString>().slice(0, MAX_TEXT as u32).map_err(|_| self.refuse(path, "an unreadable string", "a string"))? } else { s.clone() };
            return Ok(Value::Text(String::from(head).chars().take(MAX_TEXT).collect()));
        }
        if value.is_function() {
            return Ok(Value::Other("a function"));
        }
        if !value.is_object() {
            return Ok(Value::Other("a value of another type"));
        }
        if depth >= MAX_DEPTH {
            return Err(self.refuse(path, "nested too deeply", format!("at most {MAX_DEPTH} levels of objects and arrays")));
        }
        let unreadable = |reader: &Self| reader.refuse(path, "unreadable", "a readable value (a getter or a Proxy threw)");
        if is_view(value).map_err(|_| unreadable(self))? {
            return self.typed_array(value, path);
        }
        if is_array(value).map_err(|_| unreadable(self))? {
            return self.array(value, path, depth);
        }
        self.record(value, path, depth)
    }

    /// A `Float64Array` by its real length; any other view is described, not read.
    fn typed_array(&mut self, value: &JsValue, path: &str) -> Result<Value, ModelError> {
        let Some(array) = value.dyn_ref::<Float64Array>() else { return Ok(Value::Other("a typed array other than a Float64Array")) };
        let array: &RealFloat64Array = array.unchecked_ref();
        let bytes = array.byte_length().map_err(|_| self.refuse(path, "an unreadable typed array", "a Float64Array"))?;
        let length = (bytes / 8.0) as usize;
        if length > self.max_numbers || length > self.budget {
            return Err(self.refuse(path, format!("{length} values"), format!("at most {} values", self.max_numbers)));
        }
        self.budget = self.budget.saturating_sub(length);
        let copy = Float64Array::new_with_length(length as u32);
        // `set` refuses a detached source (and any view whose buffer has shrunk) with a TypeError.
        copy.unchecked_ref::<RealFloat64Array>().set_from(array).map_err(|_| self.refuse(path, "a typed array over a detached buffer", "a Float64Array with its data"))?;
        Ok(Value::Numbers(copy.to_vec()))
    }

    fn array(&mut self, value: &JsValue, path: &str, depth: usize) -> Result<Value, ModelError> {
        let length = reflect_get(value, &JsValue::from_str("length")).map_err(|_| self.refuse(path, "an array whose length cannot be read", "an array"))?;
        let length = match length.as_f64() {
            Some(n) if n >= 0.0 && n.fract() == 0.0 => n,
            _ => return Err(self.refuse(path, "an array without a length", "an array")),
        };
        let too_many = |reader: &Self, most: usize| reader.refuse(path, format!("{} values", crate::numfmt::number(length)), format!("at most {most} values ({} if all are numbers)", reader.max_numbers));
        if length > self.max_numbers as f64 || length as usize > self.budget {
            return Err(too_many(self, MAX_ENTRIES));
        }
        // An array of numbers, the usual case, crosses into JS once instead of once per element;
        // a long one (a road profile's) is kept as numbers alone, 8 bytes each.
        if length > 0.0 {
            let numbers = Float64Array::new_with_length(length as u32);
            if numbers_into(&numbers, value) == Ok(true) {
                self.budget = self.budget.saturating_sub(length as usize);
                let numbers = numbers.to_vec();
                return Ok(if numbers.len() > MAX_ENTRIES { Value::Numbers(numbers) } else { Value::List(numbers.into_iter().map(Value::Number).collect()) });
            }
        }
        if length > MAX_ENTRIES as f64 {
            return Err(too_many(self, MAX_ENTRIES));
        }
        let mut items = Vec::with_capacity(length as usize);
        for i in 0..length as u32 {
            let item_path = format!("{path}[{i}]");
            let item = reflect_get(value, &JsValue::from(i)).map_err(|_| self.refuse(&item_path, "unreadable", "a readable element"))?;
            items.push(self.value(&item, &item_path, depth + 1)?);
        }
        Ok(Value::List(items))
    }

    fn record(&mut self, value: &JsValue, path: &str, depth: usize) -> Result<Value, ModelError> {
        let keys = reflect_own_keys(value).map_err(|_| self.refuse(path, "an object whose keys cannot be read", "a plain object"))?;
        if keys.length() as usize > MAX_KEYS {
            return Err(self.refuse(path, format!("an object with {} keys", keys.length()), format!("an object with at most {MAX_KEYS} keys")));
        }
        let mut entries = Vec::new();
        for k in keys.iter() {
            // Symbol keys name nothing an option can mean; they are left unread.
            let Some(key) = k.as_string() else { continue };
            let key_path = join(path, &key);
            let item = reflect_get(value, &k).map_err(|_| self.refuse(&key_path, "unreadable", "a readable property (its getter threw)"))?;
            let item = self.value(&item, &key_path, depth + 1)?;
            entries.push((key.chars().take(MAX_TEXT).collect(), item));
        }
        Ok(Value::Record(entries))
    }
}

fn join(path: &str, key: &str) -> String {
    let key: String = key.chars().take(40).collect();
    if path.is_empty() {
        key
    } else {
        format!("{path}.{key}")
    }
}
