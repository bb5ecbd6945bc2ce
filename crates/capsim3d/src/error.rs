//! The errors of the 3D solver are capsim's ([`CapsimError`], from the shared engine): a refused
//! input names its field and the accepted range.

pub use capsim_core::error::CapsimError;

/// A positive finite setting: `value` when given and valid, else `default`; refused naming
/// `field` otherwise (the command line's and Python's options alike).
pub fn positive(field: &'static str, value: Option<f64>, default: f64) -> Result<f64, CapsimError> {
    match value {
        None => Ok(default),
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        Some(v) => Err(CapsimError::invalid(field, v, "a finite number > 0")),
    }
}
