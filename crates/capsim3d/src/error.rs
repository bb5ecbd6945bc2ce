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
