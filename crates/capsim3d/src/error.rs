//! Errors of the 3D solver: a refused input names its field and the accepted range.

/// An error of capsim3d.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error3d {
    /// An input outside its accepted range.
    #[error("invalid {field} = {value}: expected {expected}")]
    Invalid {
        /// The offending field, as the user wrote it.
        field: &'static str,
        /// Its value, printed.
        value: String,
        /// The accepted range.
        expected: String,
    },
    /// A membrane law refused by capsim (its message names the parameter).
    #[error("{0}")]
    Law(String),
}

impl Error3d {
    /// The refusal of `field = value`.
    pub fn invalid(
        field: &'static str,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Error3d::Invalid {
            field,
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}

/// A positive finite setting: `value` when given and valid, else `default`; refused naming
/// `field` otherwise (the command line's and Python's options alike).
pub fn positive(field: &'static str, value: Option<f64>, default: f64) -> Result<f64, Error3d> {
    match value {
        None => Ok(default),
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        Some(v) => Err(Error3d::invalid(field, v, "a finite number > 0")),
    }
}
