//! Small deformation against asymptotic theory: for an initially spherical capsule the steady
//! D/Ω tends to 75/4 as Ω → 0 for the Mooney law at any ψ' (Barthès-Biesel & Rallison 1981;
//! reference/physics.md §1) and to (45/4)(2+3C)/(1+2C) for Skalak; for a drop at λ = 1, D/Ca
//! tends to Taylor's 105/32 (§3). The limit is taken by quadratic extrapolation of Newton
//! steady states at Ω, 2Ω, 4Ω (error O(Ω³) of the extrapolation). The problems are the
//! validation problems of `capsim::validation::problems`; their truths are typed here too.

use capsim::problem::LawSpec;
use capsim::validation::checks::small_deformation_limit_of;
use capsim::validation::problems::small_deformation_sphere;

/// Relative error of the extrapolated limit of D/Ω (N = 16) against the validation problem's
/// reference, which must be `theory`.
fn error(law: LawSpec, h: f64, theory: f64) -> f64 {
    let v = small_deformation_sphere(law, h);
    assert_eq!(v.reference.value, theory, "{}", v.reference.source);
    let limit = small_deformation_limit_of(&v.problem.with_nodes(16), h).unwrap();
    let err = v.reference.relative_error(limit);
    println!("{law:?}: lim D/Ω = {limit:.8}; theory {theory:.8}; rel. error {err:.2e}");
    err
}

#[test]
fn neo_hookean_sphere_slope_is_75_over_4() {
    // Reached: 3.5e-5 relative.
    assert!(error(LawSpec::NeoHookean, 5e-4, 75.0 / 4.0) < 4e-4);
}

#[test]
fn mooney_slope_does_not_depend_on_psi() {
    // Reached: 8.9e-5 relative.
    assert!(error(LawSpec::Mooney { psi: 1.0 }, 5e-4, 75.0 / 4.0) < 9e-4);
}

#[test]
fn skalak_slope() {
    let c = 10.0;
    let theory = 45.0 / 4.0 * (2.0 + 3.0 * c) / (1.0 + 2.0 * c);
    // Reached: 1.05e-3 relative (the largest of the four; see docs/roadmap.md).
    assert!(error(LawSpec::Skalak { c }, 5e-4, theory) < 1e-2);
}

#[test]
fn drop_slope_is_taylors_105_over_32() {
    // Reached: 5.4e-5 relative.
    assert!(error(LawSpec::Drop, 2.5e-3, 105.0 / 32.0) < 6e-4);
}
