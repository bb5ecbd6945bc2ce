//! Laplace law of a drop: isotropic, constant surface tension.

use super::MembraneLaw;

/// Drop interface: σ_ss = σ_φφ = 1 (scale γ; then Ω is the capillary number μGd/γ).
/// Its energy per reference area is the area ratio `W = λ_sλ_φ`.
#[derive(Debug, Clone, Copy)]
pub struct Laplace;

impl MembraneLaw for Laplace {
    fn tensions(&self, _ls: f64, _lp: f64) -> (f64, f64) {
        (1.0, 1.0)
    }

    fn strain_energy(&self, l1: f64, l2: f64) -> f64 {
        l1 * l2
    }

    fn name(&self) -> &'static str {
        "drop"
    }

    fn is_fluid(&self) -> bool {
        true
    }

    /// Taylor: D = 3(19λ+16)/(16λ+16) Ca = 105/32 Ca at λ = 1 in the flow G(2x, −r).
    fn small_deformation_slope(&self) -> f64 {
        105.0 / 32.0
    }

    fn clone_box(&self) -> Box<dyn MembraneLaw> {
        Box::new(*self)
    }
}
