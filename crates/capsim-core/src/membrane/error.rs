//! The one error of the membrane laws: a parameter outside its range, refused as capsim's
//! [`CapsimError::InvalidParameter`].

use crate::error::CapsimError;

/// A law parameter outside its accepted range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid {parameter} = {value}: expected {expected}")]
pub struct LawError {
    /// The parameter (`psi`, `skalak_c`).
    pub parameter: &'static str,
    /// The offending value.
    pub value: f64,
    /// The accepted range, in words.
    pub expected: &'static str,
}

impl From<LawError> for CapsimError {
    fn from(e: LawError) -> Self {
        CapsimError::invalid(e.parameter, e.value, e.expected)
    }
}
