//! The replica of the paper's own quadrature (§4, Table 1; `capsim::bim::low_order`): Simpson's rule
//! on points evenly spaced in arclength, with either the paper's subtraction of the logarithmic
//! singularity or the Rallison–Acrivos singular interval. Truth: the exact traction of the rigid
//! 4:1 spheroid held in the flow gives zero surface velocity. The subtraction must converge as
//! the points are refined and beat the Rallison–Acrivos treatment by an order of magnitude at
//! the paper's 31 points (the paper's Table 1 shows 1e-4 against 1e-2).

use capsim::bim::low_order::SingularTreatment;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::validation::rigid_spheroid::rigid_spheroid_velocity;

/// Max |v| over the interior points (I < n − 1: the paper interpolates at N − 1, and the pole
/// has its own bounded kernel), normalised by max |v∞|.
fn residual(n: usize, t: SingularTreatment) -> f64 {
    let s = Shape::isovolumic(ShapeKind::Spheroid, 4.0).unwrap();
    let v = rigid_spheroid_velocity(s.a, s.b, n, t).unwrap();
    v[..n - 1]
        .iter()
        .map(|p| p.0.hypot(p.1))
        .fold(0.0, f64::max)
}

#[test]
fn subtraction_converges_and_beats_rallison_acrivos() {
    let coarse = residual(30, SingularTreatment::Subtraction);
    let fine = residual(60, SingularTreatment::Subtraction);
    let ra = residual(30, SingularTreatment::RallisonAcrivos);
    println!(
        "subtraction: n = 30 {coarse:.2e}, n = 60 {fine:.2e}; Rallison–Acrivos n = 30 {ra:.2e}"
    );
    assert!(coarse < 1e-3, "subtraction at 31 points: {coarse:.2e}");
    assert!(
        fine < 0.5 * coarse,
        "no convergence: {coarse:.2e} → {fine:.2e}"
    );
    assert!(
        ra > 10.0 * coarse,
        "Rallison–Acrivos {ra:.2e} vs subtraction {coarse:.2e}"
    );
}

#[test]
fn oblate_body_is_refused() {
    assert!(rigid_spheroid_velocity(1.0, 2.0, 30, SingularTreatment::Subtraction).is_none());
}
