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

    fn clone_box(&self) -> Box<dyn MembraneLaw> {
        Box::new(*self)
    }
}
