//! Membrane constitutive laws: principal tensions from the principal stretches.
//!
//! Tensions are per unit deformed length, scaled by the surface modulus E_s (for the drop, by
//! the surface tension γ). Principal directions are the meridian (s) and the parallel (φ).
//! Every law derives from a strain energy W(λ₁, λ₂) per unit reference area, with
//! `T₁ = (1/λ₂) ∂W/∂λ₁` and `T₂ = (1/λ₁) ∂W/∂λ₂` (Green & Adkins 1960).

mod laplace;
mod mooney;
mod skalak;

pub use laplace::Laplace;
pub use mooney::Mooney;
pub use skalak::Skalak;

use crate::error::CapsimError;

/// A membrane law.
pub trait MembraneLaw: Send + Sync + std::fmt::Debug {
    /// Principal tensions `(σ_ss, σ_φφ)` at stretches `(λ_s, λ_φ)`.
    fn tensions(&self, stretch_s: f64, stretch_phi: f64) -> (f64, f64);
    /// Strain energy per unit reference area, W(λ_s, λ_φ).
    fn strain_energy(&self, stretch_s: f64, stretch_phi: f64) -> f64;
    /// Short name (`mooney`, `neo-hookean`, `skalak`, `drop`).
    fn name(&self) -> &'static str;
    /// True for a fluid interface (a drop): nodes are not material.
    fn is_fluid(&self) -> bool {
        false
    }
    /// First-order small-deformation slope D/Ω of an initially spherical particle at λ = 1
    /// (Barthès-Biesel & Rallison 1981; Taylor 1932 for the drop), `reference/physics.md` §1, §3.
    fn small_deformation_slope(&self) -> f64;
    /// A boxed copy.
    fn clone_box(&self) -> Box<dyn MembraneLaw>;
}

/// The law names the CLI accepts.
pub const LAW_NAMES: &str = "one of mooney, neo-hookean, skalak, drop";

/// Builds a law from its CLI name and parameters, checking their ranges.
pub fn law_from_name(
    name: &str,
    psi: f64,
    skalak_c: f64,
) -> Result<Box<dyn MembraneLaw>, CapsimError> {
    match name {
        "mooney" => Ok(Box::new(Mooney::new(psi)?)),
        "neo-hookean" | "neohookean" | "nh" => Ok(Box::new(Mooney::new(0.0)?)),
        "skalak" => Ok(Box::new(Skalak::new(skalak_c)?)),
        "drop" | "laplace" => Ok(Box::new(Laplace)),
        _ => Err(CapsimError::invalid("law", name, LAW_NAMES)),
    }
}
