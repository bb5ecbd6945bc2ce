//! The paper's Table 1 test: a rigid prolate spheroid of axis ratio 4 held fixed in the
//! straining flow. With the exact fluid traction `f = T·n` (`reference/physics.md` §4, Kim &
//! Karrila's stresslet function), the single layer `v = v∞ − (1/8π)∫ M·f dl` must vanish on the
//! surface. The paper reached 1e-4 of v∞ with 31 points; we reach 2e-14 with 24 and 32 nodes on
//! the quarter meridian (asserted at 2e-13), and show the error falls geometrically with N.

use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::validation::checks::{max_speed, rigid_spheroid_residual};

/// max |v| / max |v∞| on the nodes of a 4:1 spheroid with M nodes.
fn relative_residual(m: usize) -> f64 {
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 4.0).unwrap();
    max_speed(&rigid_spheroid_residual(&shape, m).unwrap())
}

#[test]
fn rigid_prolate_spheroid_is_held_still() {
    let mut last = 1.0;
    for m in [8, 16, 24, 32] {
        let e = relative_residual(m);
        println!("M = {m:3}: max|v|/max|v∞| = {e:.3e}");
        if m >= 24 {
            assert!(e < 2e-13, "residual {e:.2e} at M = {m}");
        }
        if m > 8 && last > 1e-12 {
            assert!(e < last, "residual must fall with M");
        }
        last = e;
    }
}

/// The traction itself, which the velocity test cannot see in its isotropic part: the
/// first-kind single-layer equation solved for the force on the rigid 4:1 spheroid returns the
/// exact `−T·n` up to a constant pressure, with an error that falls with N.
#[test]
fn traction_solve_recovers_the_exact_traction() {
    use capsim::validation::checks::rigid_spheroid_traction_error;
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 4.0).unwrap();
    let e: Vec<f64> = [8, 16, 24]
        .iter()
        .map(|&m| rigid_spheroid_traction_error(&shape, m).unwrap())
        .collect();
    println!("traction error at M = 8, 16, 24: {e:?}");
    // Reached: 1.2e-5, 9.5e-9, 1.0e-12.
    assert!(e[2] < 1e-11, "{e:?}");
    assert!(e[1] < e[0] && e[2] < e[1], "{e:?}");
}
