//! The one error type of the core. Every variant carries the state that explains it.

use std::fmt;

/// The numbers of a refusal, so that a caller can write its own message: the least and the largest
/// value accepted (either may be absent), or the limit that the value, or a quantity it decides,
/// went past (a step beyond RK4's stability limit), in `unit`; and for a refusal by one of the
/// solver's own limits, which one (`kind`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// The least value accepted.
    pub min: Option<f64>,
    /// The largest value accepted.
    pub max: Option<f64>,
    /// The limit passed, where the refusal is by a limit the car sets rather than the field's range.
    pub limit: Option<f64>,
    /// The unit of the numbers ("" for a pure number).
    pub unit: &'static str,
    /// Which of the solver's limits refused it ([`RK4_STEP_LIMIT`], [`EXACT_ACCURACY`]); `None` for
    /// a range.
    pub kind: Option<&'static str>,
}

/// The kind of a time step beyond RK4's stability limit for the car (`limit`: that step, s).
pub const RK4_STEP_LIMIT: &str = "rk4StepLimit";
/// The kind of a car whose matrix exponential cannot be computed accurately enough for the exact
/// method (`limit`, where the check has one, a pure number: the largest factor by which a step may
/// raise the free car's energy, or the largest drift from equilibrium or energy gained over the
/// run, as a fraction of the equilibrium or of the peak energy).
pub const EXACT_ACCURACY: &str = "exactAccuracy";

/// Everything that can go wrong in the core, with the field, the value and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A car parameter out of range.
    InvalidParameter { field: String, value: String, expected: String, limits: Option<Limits> },
    /// A field name that the model does not know: `field` is its path, `expected` the names
    /// allowed there; `parameter` says whether it was among the car's parameters.
    UnknownField { field: String, expected: String, parameter: bool },
    /// An option of an analysis out of range (frequencies, durations, input signals…).
    InvalidOption { field: String, value: String, expected: String, limits: Option<Limits> },
    /// A numerical procedure did not succeed; `reason` says why, with numbers.
    Numerical { what: String, reason: String },
}

impl ModelError {
    /// Shorthand for an invalid option.
    pub fn option(field: impl Into<String>, value: impl MessageValue, expected: impl Into<String>) -> Self {
        ModelError::InvalidOption { field: field.into(), value: value.message_text(), expected: expected.into(), limits: None }
    }

    /// The same refusal carrying the range it was checked against, as numbers.
    pub fn with_range(self, min: f64, max: f64, unit: &'static str) -> Self {
        self.with_limits(Limits { min: Some(min), max: Some(max), limit: None, unit, kind: None })
    }

    /// The same refusal carrying its largest accepted value (a limit), as a number.
    pub fn with_max(self, max: f64, unit: &'static str) -> Self {
        self.with_limits(Limits { min: None, max: Some(max), limit: None, unit, kind: None })
    }

    /// The same refusal carrying its least accepted value, as a number.
    pub fn with_min(self, min: f64, unit: &'static str) -> Self {
        self.with_limits(Limits { min: Some(min), max: None, limit: None, unit, kind: None })
    }

    /// The same refusal as one by the solver's limit `kind`, with the limit passed where it has one.
    pub fn with_limit(self, kind: &'static str, limit: Option<f64>, unit: &'static str) -> Self {
        self.with_limits(Limits { min: None, max: None, limit, unit, kind: Some(kind) })
    }

    fn with_limits(mut self, new: Limits) -> Self {
        if let ModelError::InvalidOption { limits, .. } | ModelError::InvalidParameter { limits, .. } = &mut self {
            *limits = Some(new);
        }
        self
    }

    /// The range's numbers, where the refusal has them.
    pub fn limits(&self) -> Option<Limits> {
        match self {
            ModelError::InvalidOption { limits, .. } | ModelError::InvalidParameter { limits, .. } => *limits,
            _ => None,
        }
    }

    /// The range (min, max) where both are known: for tests and messages.
    pub fn range(&self) -> Option<(f64, f64)> {
        self.limits().and_then(|l| Some((l.min?, l.max?)))
    }

    /// Shorthand for a numerical failure.
    pub fn numerical(what: impl Into<String>, reason: impl Into<String>) -> Self {
        ModelError::Numerical { what: what.into(), reason: reason.into() }
    }

    /// Shorthand for an unknown key of an options object, with the keys allowed there.
    pub fn unknown_option(field: impl Into<String>, allowed: &[&str]) -> Self {
        ModelError::UnknownField { field: field.into(), expected: allowed.join(", "), parameter: false }
    }

    /// The field the error is about, if any.
    pub fn field(&self) -> Option<&str> {
        match self {
            ModelError::InvalidParameter { field, .. }
            | ModelError::UnknownField { field, .. }
            | ModelError::InvalidOption { field, .. } => Some(field),
            ModelError::Numerical { .. } => None,
        }
    }

    /// The error's parts for a structured report: field path, the value as quoted, what was
    /// expected, and its kind ("parameter", "unknownField", "option" or "numerical", or for an
    /// option refused by one of the solver's limits that limit's kind). A numerical failure is
    /// about the car as a whole, the field "params".
    pub fn parts(&self) -> ErrorParts<'_> {
        match self {
            ModelError::InvalidOption { field, value, expected, limits: Some(Limits { kind: Some(kind), .. }) } => ErrorParts { field, value, expected: expected.clone(), kind },
            ModelError::InvalidParameter { field, value, expected, .. } => ErrorParts { field, value, expected: expected.clone(), kind: "parameter" },
            ModelError::UnknownField { field, expected, .. } => ErrorParts { field, value: field, expected: format!("one of {expected}"), kind: "unknownField" },
            ModelError::InvalidOption { field, value, expected, .. } => ErrorParts { field, value, expected: expected.clone(), kind: "option" },
            ModelError::Numerical { what, reason } => ErrorParts { field: "params", value: reason, expected: format!("a car for which the {what} succeeds"), kind: "numerical" },
        }
    }

    /// For an error about the car's parameters, the field it names (a parameter's name, or a path
    /// such as "params" for the car as a whole: the model's list of names tells them apart).
    pub fn parameter_field(&self) -> Option<&str> {
        match self {
            ModelError::InvalidParameter { field, .. } => Some(field),
            _ => None,
        }
    }
}

/// The parts of a [`ModelError`] that a caller can act on, beside its message.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorParts<'a> {
    /// The path of the field, as the caller wrote it.
    pub field: &'a str,
    /// The offending value, as the message quotes it.
    pub value: &'a str,
    /// What was expected.
    pub expected: String,
    /// "parameter", "unknownField", "option" or "numerical", or a limit's kind ([`Limits::kind`]).
    pub kind: &'static str,
}

/// A value quoted in an error message: numbers are written by [`crate::numfmt::number`] (as a
/// JavaScript caller wrote them), text as it is.
pub trait MessageValue {
    /// The value as the message shows it.
    fn message_text(self) -> String;
}

impl MessageValue for f64 {
    fn message_text(self) -> String {
        crate::numfmt::number(self)
    }
}

impl MessageValue for &str {
    fn message_text(self) -> String {
        self.to_string()
    }
}

impl MessageValue for usize {
    fn message_text(self) -> String {
        self.to_string()
    }
}

impl MessageValue for char {
    fn message_text(self) -> String {
        self.to_string()
    }
}

impl MessageValue for String {
    fn message_text(self) -> String {
        self
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidParameter { field, value, expected, .. } => {
                write!(f, "parameter {field} = {value} is invalid: expected {expected}")
            }
            ModelError::UnknownField { field, expected, parameter: true } => write!(f, "unknown field params.{field} (the parameters are {expected})"),
            ModelError::UnknownField { field, expected, parameter: false } => write!(f, "unknown field options.{field} (expected one of {expected})"),
            ModelError::InvalidOption { field, value, expected, .. } => {
                write!(f, "{field} = {value} is invalid: expected {expected}")
            }
            ModelError::Numerical { what, reason } => write!(f, "{what} failed: {reason}"),
        }
    }
}

impl std::error::Error for ModelError {}

/// A caller's string as a message quotes it: in double quotes, with `"`, `\` and the ASCII control
/// characters escaped as Rust's `{:?}` escapes them (so a message never carries a raw newline or a
/// stray quote), every other character as it is. Written out rather than `{:?}` because the Debug
/// formatting of `str`, with its Unicode tables, costs the first-view wasm module 7 KiB.
pub fn quoted(s: &str) -> String {
    const HEX: &[u8; 16] = b"0123456789abcdef";
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\0' => out.push_str("\\0"),
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                let n = c as usize;
                out.push_str("\\u{");
                if n >= 16 {
                    out.push(HEX[n >> 4] as char);
                }
                out.push(HEX[n & 15] as char);
                out.push('}');
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::quoted;

    #[test]
    fn quoted_escapes_as_debug_does() {
        // The reference is the standard library's own Debug formatting of the same strings.
        for s in ["", "k_2", "say \"hi\"", "back\\slash", "line\nbreak\r\t\0", "\u{1}\u{1f}\u{7f}", "<img src=x>", "é ünïcode ✓"] {
            assert_eq!(quoted(s), format!("{s:?}"), "{s}");
        }
    }
}
