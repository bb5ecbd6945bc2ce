//! Typed errors of the library.

use thiserror::Error;

/// Errors raised by the library: bad parameters (naming the field and its accepted range) and
/// numerical failures.
#[derive(Debug, Error)]
pub enum CapsimError {
    /// A parameter is outside its accepted range.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidParameter {
        /// Name of the field, as the CLI and config file spell it.
        field: String,
        /// Offending value, printed.
        value: String,
        /// Accepted range, in words.
        expected: String,
    },
    /// A numerical procedure failed.
    #[error("numerical failure: {0}")]
    Numerical(String),
}

impl CapsimError {
    /// Builds an [`CapsimError::InvalidParameter`].
    pub fn invalid(field: &str, value: impl std::fmt::Display, expected: &str) -> Self {
        CapsimError::InvalidParameter {
            field: field.to_string(),
            value: value.to_string(),
            expected: expected.to_string(),
        }
    }
}
