//! The axisymmetric validation problems, each with its reference solution
//! ([`capsim_core::validation::Validation`]): used by the tests, the benchmarks and
//! `capsim validate`.

use crate::geometry::shape::Shape;
use crate::problem::{LawSpec, ProblemSpec};
use capsim_core::validation::{Reference, Validation};

/// The initially spherical capsule (or drop) with `law` at the small capillary number `ca`,
/// λ = 1: its steady D/Ω tends to the first-order slope of Barthès-Biesel & Rallison 1981
/// (`reference/physics.md` §1) as Ω → 0: 75/4 for the Mooney law at any ψ' (neo-Hookean
/// included), `(45/4)(2+3C)/(1+2C)` for Skalak's; for a drop Taylor's `3(19λ+16)/(16λ+16)`,
/// 105/32 at λ = 1 (§3). Ω = μGd/E_s, E_s = 3G_s.
pub fn small_deformation_sphere(law: LawSpec, ca: f64) -> Validation<ProblemSpec> {
    let (value, source) = match law {
        LawSpec::NeoHookean | LawSpec::Mooney { .. } => (
            75.0 / 4.0,
            "Barthès-Biesel & Rallison 1981, first order: 75/4 for any Mooney ψ'",
        ),
        LawSpec::Skalak { c } => (
            45.0 / 4.0 * (2.0 + 3.0 * c) / (1.0 + 2.0 * c),
            "Barthès-Biesel & Rallison 1981, first order: (45/4)(2+3C)/(1+2C)",
        ),
        LawSpec::Drop => (105.0 / 32.0, "Taylor 1932: 3(19λ+16)/(16λ+16) at λ = 1"),
    };
    Validation {
        name: "small deformation of a sphere in axisymmetric extension",
        problem: ProblemSpec::new(Shape::unit_sphere(), law, ca),
        reference: Reference {
            quantity: "lim D/Ω as Ω → 0",
            value,
            uncertainty: 0.0,
            source,
        },
    }
}

/// The default problem of `capsim run`: the neo-Hookean sphere at Ω = 0.05 on `nodes` nodes,
/// whose steady D converges spectrally in N to 0.46508346268 (the convergence study of
/// `tests/convergence.rs` at Gauss order 16, N = 12…32: its last change 1.1e-13; the default
/// order 8 leaves about 2e-10).
pub fn default_sphere(nodes: usize) -> Validation<ProblemSpec> {
    Validation {
        name: "the neo-Hookean sphere at Ω = 0.05",
        problem: ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
            .with_nodes(nodes),
        reference: Reference {
            quantity: "steady D",
            value: 0.46508346268,
            uncertainty: 1e-11,
            source: "the convergence study in N (tests/convergence.rs)",
        },
    }
}
