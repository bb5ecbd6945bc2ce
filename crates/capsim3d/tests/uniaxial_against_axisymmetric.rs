//! The 3D transient of the neo-Hookean sphere in uniaxial extension `G(2x, −y, −z)` at
//! Ω = 0.05 against capsim's validated axisymmetric solver (an independent code: ring kernels,
//! a meridian, its own quadrature). Truth at t = 0.1 from `capsim run --nodes 48 --t-max 0.1`:
//! half-length a = 1.2030560470, equatorial radius b = 0.9122036121 (N = 32 agrees to 4e-9).
//! Three orientations of the flow axis: along the labels' pole (z), across it (x) and oblique
//! ((1, 1, 1)/√3: a velocity gradient with every entry nonzero, given as a matrix).

use capsim::membrane::Mooney;
use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::observables::axial_semi_axes;
use capsim3d::transient::{run_transient, Status, TransientOptions};

const AXISYMMETRIC_A: f64 = 1.2030560469694387;
const AXISYMMETRIC_B: f64 = 0.9122036120708552;

/// `(a error, b error, volume drift)` at t = 0.1 for degree p, flow axis `axis` (0, 1, 2).
fn errors_at_t_01(p: usize, axis: usize) -> (f64, f64, f64) {
    let mut unit = [0.0; 3];
    unit[axis] = 1.0;
    errors_along(p, unit)
}

/// The same along any unit axis ê: the gradient `3 ê êᵀ − I` (2 along ê, −1 across).
fn errors_along(p: usize, unit: [f64; 3]) -> (f64, f64, f64) {
    let mut gradient = [[0.0; 3]; 3];
    for (i, row) in gradient.iter_mut().enumerate() {
        for (j, g) in row.iter_mut().enumerate() {
            *g = 3.0 * unit[i] * unit[j] - if i == j { 1.0 } else { 0.0 };
        }
    }
    let flow = LinearFlow::from_gradient(gradient).unwrap();
    let law = Box::new(Mooney::new(0.0).unwrap());
    let capsule =
        Problem::new(ReferenceShape::Sphere, law, flow, 0.05, Resolution::new(p)).unwrap();
    let options = TransientOptions {
        t_max: 0.1,
        atol: 1e-8,
        ..TransientOptions::default()
    };
    let result = run_transient(&capsule, &options, &mut |_| {});
    assert_eq!(result.status, Status::Unfinished, "{}", result.reason);
    let (a, b) = axial_semi_axes(&result.surface, unit);
    let last = result.history.last().unwrap();
    assert!((last.t - 0.1).abs() < 1e-14);
    (a - AXISYMMETRIC_A, b - AXISYMMETRIC_B, last.volume_drift)
}

#[test]
fn the_transient_matches_the_axisymmetric_solver_with_the_axis_along_the_labels_pole() {
    // Measured: p = 8 a −8.8e-5, b −1.8e-5; p = 12 a −2.5e-6, b −4.0e-7, drift 4.0e-7 (the
    // step's tolerance: atol 1e-9 gives 8.7e-8; p = 16 then gives a −1.2e-7).
    let (da8, db8, _) = errors_at_t_01(8, 2);
    let (da, db, drift) = errors_at_t_01(12, 2);
    assert!(da8.abs() > 3e-5, "p = 8 is resolution-limited: {da8:e}");
    assert!(
        da.abs() < 2.5e-5 && db.abs() < 4e-6,
        "p = 12: a {da:e}, b {db:e} (p = 8: {da8:e}, {db8:e})"
    );
    assert!(drift.abs() < 4e-6, "volume drift {drift:e}");
}

#[test]
fn the_transient_matches_the_axisymmetric_solver_with_the_axis_across_the_labels_pole() {
    // Measured at p = 12: a −2.5e-6, b −4.0e-7, drift 4.0e-7.
    let (da, db, drift) = errors_at_t_01(12, 0);
    assert!(
        da.abs() < 2.5e-5 && db.abs() < 4e-6,
        "p = 12: a {da:e}, b {db:e}"
    );
    assert!(drift.abs() < 4e-6, "volume drift {drift:e}");
}

#[test]
fn the_transient_matches_the_axisymmetric_solver_with_an_oblique_axis() {
    // The gradient (3 ê êᵀ − I) with ê = (1, 1, 1)/√3 has every entry nonzero. Measured at
    // p = 12: a −2.3e-6, b −4.0e-7, drift 5.3e-7 (as with the axis along the pole).
    let e = 1.0 / 3f64.sqrt();
    let (da, db, drift) = errors_along(12, [e, e, e]);
    eprintln!("oblique, p = 12: a {da:e}, b {db:e}, drift {drift:e}");
    assert!(
        da.abs() < 2.5e-5 && db.abs() < 4e-6,
        "p = 12: a {da:e}, b {db:e}"
    );
    assert!(drift.abs() < 4e-6, "volume drift {drift:e}");
}
