//! Mesh and quadrature convergence of the steady deformation D of the neo-Hookean sphere at
//! Ω = 0.05 (truth: a convergence study). In the Gauss order n of the panels (at fixed N = 32)
//! the error falls geometrically; the default n = 8 leaves a quadrature error of about 2e-10 in
//! D, the floor of the convergence in the number of nodes N at the default quadrature. With
//! n = 16 the changes in N fall geometrically to about 1e-12.

mod common;

use capsim::bim::discretization::QuadratureOptions;
use capsim::geometry::shape::Shape;
use capsim::observables::deformation;
use capsim::problem::{DiscretizationOptions, LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::workflow::solve_steady;

fn steady_deformation(nodes: usize, quadrature: QuadratureOptions) -> f64 {
    let spec = ProblemSpec {
        discretization: DiscretizationOptions { nodes, quadrature },
        ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
    };
    let p = spec.build().unwrap();
    // The finite-difference Jacobian limits the residual near 1e-12 at low Gauss orders.
    let opts = NewtonOptions {
        tol: 1e-11,
        ..Default::default()
    };
    let s = solve_steady(&p, p.reference_meridian(), &opts).unwrap();
    deformation(&p, s.meridian())
}

#[test]
fn deformation_converges_spectrally_in_the_nodes() {
    let ns = [12, 16, 24, 32];
    let fine = QuadratureOptions {
        gauss_points: 16,
        singular_points: 20,
        ..Default::default()
    };
    let d: Vec<f64> = ns.iter().map(|&n| steady_deformation(n, fine)).collect();
    let changes: Vec<f64> = d.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    for (n, v) in ns.iter().zip(&d) {
        println!("N = {n:3}: D = {v:.14}");
    }
    println!("changes: {changes:?}");
    // Decreasing changes down to the floor (N = 8 is left out: at Gauss order 16 it lands 8e-3
    // off, an anomaly recorded in docs/roadmap.md).
    for w in changes.windows(2) {
        assert!(w[1] < w[0], "{changes:?}");
    }
    assert!(changes[2] < CHANGE_FLOOR, "{changes:?}");
    // The validation problem records the converged value (its reference, to 1e-11).
    let reference = capsim::validation::problems::default_sphere(32).reference;
    assert!(
        (d[3] - reference.value).abs() < reference.uncertainty,
        "{} against {}",
        d[3],
        reference.value
    );
}

/// |D(32) − D(24)| at Gauss order 16: 6.3e-13 reached; bound 10× above.
const CHANGE_FLOOR: f64 = 1e-11;

#[test]
fn deformation_converges_in_the_gauss_order() {
    let orders = [3, 4, 6, 8, 12, 16];
    let d: Vec<f64> = orders
        .iter()
        .map(|&n| {
            steady_deformation(
                32,
                QuadratureOptions {
                    gauss_points: n,
                    singular_points: n + 4,
                    ..Default::default()
                },
            )
        })
        .collect();
    let errors: Vec<f64> = d.iter().map(|v| (v - d[d.len() - 1]).abs()).collect();
    for (n, (v, e)) in orders.iter().zip(d.iter().zip(&errors)) {
        println!("Gauss order {n:2}: D = {v:.14}, |D − D(16)| = {e:.2e}");
    }
    for w in errors[..errors.len() - 1].windows(2) {
        assert!(w[1] < w[0] || w[1] < 1e-13, "{errors:?}");
    }
    assert!(errors[3] < DEFAULT_ORDER_ERROR, "{errors:?}");
}

/// |D(n = 8) − D(n = 16)| reached: 2.2e-10; bound 10× above.
const DEFAULT_ORDER_ERROR: f64 = 2e-9;
