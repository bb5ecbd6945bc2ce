//! Small deformation against asymptotic theory: for an initially spherical capsule the steady
//! D/Ω tends to 75/4 as Ω → 0 for the Mooney law at any ψ' (Barthès-Biesel & Rallison 1981;
//! reference/physics.md §1) and to (45/4)(2+3C)/(1+2C) for Skalak; for a drop at λ = 1, D/Ca
//! tends to Taylor's 105/32 (§3). The limit is taken by quadratic extrapolation of steady
//! transient results at Ω, 2Ω, 4Ω, and must agree to 0.5 %.

use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::Shape;
use capsim::transient::{run_transient, Status, TransientOptions};

fn steady_slope(law: &str, psi: f64, c: f64, ca: f64) -> f64 {
    let p = Problem::new(
        Shape::unit_sphere(),
        law_from_name(law, psi, c).unwrap(),
        ca,
        16,
    )
    .unwrap();
    let opts = TransientOptions {
        tol: 1e-8,
        ..Default::default()
    };
    let res = run_transient(&p, &opts, &mut |_| {});
    assert_eq!(res.status, Status::Steady, "{law} at {ca}: {}", res.reason);
    p.deformation(&res.x, &res.r) / ca
}

/// Quadratic extrapolation to 0 of f(h), f(2h), f(4h).
fn extrapolate(f1: f64, f2: f64, f4: f64) -> f64 {
    (8.0 * f1 - 6.0 * f2 + f4) / 3.0
}

fn check(law: &str, psi: f64, c: f64, h: f64) {
    let s: Vec<f64> = [h, 2.0 * h, 4.0 * h]
        .iter()
        .map(|&ca| steady_slope(law, psi, c, ca))
        .collect();
    let limit = extrapolate(s[0], s[1], s[2]);
    let theory = law_from_name(law, psi, c)
        .unwrap()
        .small_deformation_slope();
    let err = (limit - theory).abs() / theory;
    println!("{law} (ψ' = {psi}, C = {c}): D/Ω = {:.4}, {:.4}, {:.4} → {limit:.5}; theory {theory:.5}; rel. error {err:.2e}", s[0], s[1], s[2]);
    assert!(err < 5e-3, "{law}: {limit} vs {theory}");
}

#[test]
fn neo_hookean_sphere_slope_is_75_over_4() {
    check("neo-hookean", 0.0, 0.0, 0.0005);
}

#[test]
fn mooney_slope_does_not_depend_on_psi() {
    check("mooney", 1.0, 0.0, 0.0005);
}

#[test]
fn skalak_slope() {
    check("skalak", 0.0, 10.0, 0.0005);
}

#[test]
fn drop_slope_is_taylors_105_over_32() {
    check("drop", 0.0, 0.0, 0.0025);
}
