//! The one error of the membrane laws: a parameter outside its range.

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
