//! The one error type of the core. Every variant carries the state that explains it.

use std::fmt;

/// Everything that can go wrong in the core, with the field, the value and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A car parameter out of range.
    InvalidParameter { field: String, value: String, expected: String },
    /// A field name that the model does not know.
    UnknownField { field: String },
    /// An option of an analysis out of range (frequencies, durations, input signals…).
    InvalidOption { field: String, value: String, expected: String },
    /// A numerical procedure did not succeed; `reason` says why, with numbers.
    Numerical { what: String, reason: String },
}

impl ModelError {
    /// Shorthand for an invalid option.
    pub fn option(field: impl Into<String>, value: impl MessageValue, expected: impl Into<String>) -> Self {
        ModelError::InvalidOption { field: field.into(), value: value.message_text(), expected: expected.into() }
    }

    /// Shorthand for a numerical failure.
    pub fn numerical(what: impl Into<String>, reason: impl Into<String>) -> Self {
        ModelError::Numerical { what: what.into(), reason: reason.into() }
    }

    /// The field the error is about, if any.
    pub fn field(&self) -> Option<&str> {
        match self {
            ModelError::InvalidParameter { field, .. }
            | ModelError::UnknownField { field }
            | ModelError::InvalidOption { field, .. } => Some(field),
            ModelError::Numerical { .. } => None,
        }
    }
}

/// A value quoted in an error message: numbers are written by [`crate::text::numfmt::number`] (as a
/// JavaScript caller wrote them), text as it is.
pub trait MessageValue {
    /// The value as the message shows it.
    fn message_text(self) -> String;
}

impl MessageValue for f64 {
    fn message_text(self) -> String {
        crate::text::numfmt::number(self)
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
            ModelError::InvalidParameter { field, value, expected } => {
                write!(f, "parameter {field} = {value} is invalid: expected {expected}")
            }
            ModelError::UnknownField { field } => write!(f, "unknown field {field}"),
            ModelError::InvalidOption { field, value, expected } => {
                write!(f, "{field} = {value} is invalid: expected {expected}")
            }
            ModelError::Numerical { what, reason } => write!(f, "{what} failed: {reason}"),
        }
    }
}

impl std::error::Error for ModelError {}
