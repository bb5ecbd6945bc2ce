//! Validation problems: a problem together with its reference solution and the source of the
//! truth (the shape of diffsol's test models, `ode_equations/test_models/robertson.rs`), so
//! that the tests, the benchmarks and `capsim validate` solve the same problem against the
//! same truth. The reference values are literals or closed forms from the literature, never
//! computed by the solvers.

/// A reference value of one quantity, with where it comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// The quantity, in words (e.g. `lim D/Ω as Ω → 0`).
    pub quantity: &'static str,
    /// Its value.
    pub value: f64,
    /// The uncertainty of the value itself (0 for a closed form; a converged study's error
    /// bar otherwise).
    pub uncertainty: f64,
    /// The source: a paper and equation, a closed form, a convergence study.
    pub source: &'static str,
}

/// A problem with its reference solution.
#[derive(Debug, Clone)]
pub struct Validation<P> {
    /// A short name.
    pub name: &'static str,
    /// The problem to solve (a specification of the discretisation).
    pub problem: P,
    /// What its solution must give.
    pub reference: Reference,
}

impl Reference {
    /// The relative error of `value` against the reference.
    pub fn relative_error(&self, value: f64) -> f64 {
        (value - self.value).abs() / self.value.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_error_is_against_the_reference() {
        let r = Reference {
            quantity: "x",
            value: 4.0,
            uncertainty: 0.0,
            source: "closed form",
        };
        assert_eq!(r.relative_error(5.0), 0.25);
        assert_eq!(r.relative_error(3.0), 0.25);
    }
}
