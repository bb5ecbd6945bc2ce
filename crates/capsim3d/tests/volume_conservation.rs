//! Volume conservation in 3D, against two truths: the quadrature's volume V(X) is a cubic in
//! the coefficients, so its derivative along a rate is the Richardson combination of two
//! central differences exactly (to round-off); and the single layer has no flux, so with the
//! discretisation's flux removed from the rate (`TransientOptions::volume_correction`) the volume
//! of a capsule in shear is conserved to the time integration's accuracy, 1e-6, where the
//! uncorrected rate loses 1e-4 (the velocity's truncation to degree p).

use capsim::membrane::Mooney;
use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::sht::SphericalTransform;
use capsim3d::surface::{rotation, Surface};
use capsim3d::transient::{run_transient, TransientOptions};

#[test]
fn the_volume_derivative_is_exact_for_the_quadrature() {
    let transform = SphericalTransform::new(10);
    let turn = rotation([0.3, -0.5, 0.8], 0.7);
    let surface = Surface::ellipsoid(&transform, [1.4, 1.0, 0.7], &turn);
    // A rate: another ellipsoid's coefficients plus a wiggle.
    let grid = transform.grid();
    let rate_points: Vec<[f64; 3]> = (0..grid.len())
        .map(|k| {
            let (t, p) = grid.angles(k);
            [
                (3.0 * p).cos() * t.sin().powi(3),
                t.cos() * t.sin() * p.sin(),
                0.4 * t.cos().powi(2),
            ]
        })
        .collect();
    let rate = Surface::from_grid(&transform, &rate_points);
    let exact = surface.volume_derivative(&rate, &transform);
    let volume_at = |e: f64| {
        let y: Vec<f64> = surface
            .to_vector()
            .iter()
            .zip(rate.to_vector())
            .map(|(a, b)| a + e * b)
            .collect();
        Surface::from_vector(10, &y).geometry(&transform).volume()
    };
    let central = |e: f64| (volume_at(e) - volume_at(-e)) / (2.0 * e);
    // For a cubic, D(ε) = V' + ε²V'''/6: (4D(ε/2) − D(ε))/3 is V' exactly.
    let e = 1e-2;
    let richardson = (4.0 * central(0.5 * e) - central(e)) / 3.0;
    assert!(
        (exact - richardson).abs() < 1e-12 * exact.abs().max(1.0),
        "{exact} {richardson}"
    );
}

/// (drift, removed volume) at t = 5.
fn drift(volume_correction: bool) -> (f64, f64) {
    let law = Box::new(Mooney::new(0.0).unwrap());
    let flow = LinearFlow::simple_shear();
    let capsule = Problem::new(ReferenceShape::Sphere, law, flow, 0.2, Resolution::new(8)).unwrap();
    let options = TransientOptions {
        t_max: 5.0,
        volume_correction,
        ..TransientOptions::default()
    };
    let result = run_transient(&capsule, &options, &mut |_| {});
    let last = result.history.last().unwrap();
    (last.volume_drift, last.removed_volume)
}

/// The neo-Hookean sphere in shear at Ca_G = 0.6 (Ω = 0.2), p = 8, t = 5, atol 1e-8: the drift
/// measured −3.7e-7 corrected (the target 1e-6), −1.64e-4 uncorrected.
#[test]
fn the_corrected_rate_conserves_the_volume() {
    let ((with, removed), (without, none)) = (drift(true), drift(false));
    assert!(with.abs() < 1e-6, "corrected: {with:e}");
    assert!(
        without.abs() > 1e-4 && none == 0.0,
        "uncorrected: {without:e}"
    );
    // The removed volume is what the uncorrected run lost (measured −1.631e-4 against
    // −1.637e-4: the runs differ by the correction's own effect on the shape).
    assert!(
        (removed - without).abs() < 0.04 * without.abs(),
        "{removed:e} {without:e}"
    );
}
