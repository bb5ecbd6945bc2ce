//! Mooney membrane of Li, Barthès-Biesel & Helmy (1988), §3.

use super::LawError;
use super::MembraneLaw;

/// Mooney law with nonlinearity ψ' ∈ [0, 1]; ψ' = 0 is neo-Hookean (E_s = 3G_s).
///
/// ```text
/// W = (1/6)(1−ψ')[λ₁² + λ₂² + (λ₁λ₂)⁻² − 3] + (1/6)ψ'[λ₁⁻² + λ₂⁻² + (λ₁λ₂)² − 3]
/// σ_ss = (1/(3λ_sλ_φ)) (λ_s² − 1/(λ_s²λ_φ²)) [(1 − ψ') + λ_φ² ψ']          (3.9a)
/// σ_φφ = (1/(3λ_sλ_φ)) (λ_φ² − 1/(λ_s²λ_φ²)) [(1 − ψ') + λ_s² ψ']          (3.9b)
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Mooney {
    /// ψ'.
    pub psi: f64,
}

impl Mooney {
    /// Mooney law, ψ' checked to lie in [0, 1].
    pub fn new(psi: f64) -> Result<Self, LawError> {
        if !(0.0..=1.0).contains(&psi) {
            return Err(LawError {
                parameter: "psi",
                value: psi,
                expected: "a number in [0, 1]",
            });
        }
        Ok(Mooney { psi })
    }

    /// Tension in direction 1 (eq. 3.9a with 1 = s, 2 = φ).
    fn tension(&self, l1: f64, l2: f64) -> f64 {
        let j = l1 * l2;
        (l1 * l1 - 1.0 / (j * j)) * ((1.0 - self.psi) + l2 * l2 * self.psi) / (3.0 * j)
    }
}

impl MembraneLaw for Mooney {
    fn tensions(&self, ls: f64, lp: f64) -> (f64, f64) {
        (self.tension(ls, lp), self.tension(lp, ls))
    }

    fn strain_energy(&self, l1: f64, l2: f64) -> f64 {
        let j2 = (l1 * l2).powi(2);
        let p = self.psi;
        (1.0 - p) / 6.0 * (l1 * l1 + l2 * l2 + 1.0 / j2 - 3.0)
            + p / 6.0 * (1.0 / (l1 * l1) + 1.0 / (l2 * l2) + j2 - 3.0)
    }

    fn clone_box(&self) -> Box<dyn MembraneLaw> {
        Box::new(*self)
    }
}
