//! Skalak membrane (Skalak, Tozeren, Zarda & Chien 1973), strain-hardening.

use super::LawError;
use super::MembraneLaw;

/// Skalak law with area-dilatation parameter C ≥ 0, in units of E_s = 3G_s:
///
/// ```text
/// W = (G_s/4)(I₁² + 2I₁ − 2I₂ + C I₂²),  I₁ = λ₁² + λ₂² − 2,  I₂ = λ₁²λ₂² − 1,  G_s = 1/3
/// σ_ss = (λ_s/(3λ_φ)) [λ_s² − 1 + C λ_φ²(λ_s²λ_φ² − 1)],   σ_φφ with s ↔ φ.
/// ```
/// Small-strain moduli: K_s = G_s(1 + 2C); C = 1 matches the neo-Hookean law at small strain.
#[derive(Debug, Clone, Copy)]
pub struct Skalak {
    /// C.
    pub c: f64,
}

impl Skalak {
    /// Skalak law, C checked ≥ 0 and finite.
    pub fn new(c: f64) -> Result<Self, LawError> {
        if !(c.is_finite() && c >= 0.0) {
            return Err(LawError {
                parameter: "skalak_c",
                value: c,
                expected: "a finite number ≥ 0",
            });
        }
        Ok(Skalak { c })
    }

    fn tension(&self, l1: f64, l2: f64) -> f64 {
        l1 / (3.0 * l2) * (l1 * l1 - 1.0 + self.c * l2 * l2 * (l1 * l1 * l2 * l2 - 1.0))
    }
}

impl MembraneLaw for Skalak {
    fn tensions(&self, ls: f64, lp: f64) -> (f64, f64) {
        (self.tension(ls, lp), self.tension(lp, ls))
    }

    fn strain_energy(&self, l1: f64, l2: f64) -> f64 {
        let i1 = l1 * l1 + l2 * l2 - 2.0;
        let i2 = (l1 * l2).powi(2) - 1.0;
        (i1 * i1 + 2.0 * i1 - 2.0 * i2 + self.c * i2 * i2) / 12.0
    }

    fn clone_box(&self) -> Box<dyn MembraneLaw> {
        Box::new(*self)
    }
}
