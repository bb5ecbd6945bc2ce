//! The reference spheroid along any axis against closed forms: isovolumic with the unit sphere
//! (a b² = 1, V = 4π/3), its semi-axis a = aspect^{2/3} along the axis and b = aspect^{−1/3}
//! across it (the solid's second moment about its centroid is (V/5) a² along ê and (V/5) b²
//! across), and unstressed: at its reference shape the membrane carries no load, so the
//! material points move with the imposed flow.

use capsim::membrane::Skalak;
use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::observables::EquivalentEllipsoid;
use capsim3d::vector::{cross, norm, scale};
use std::f64::consts::PI;

fn quadratic_form(m: &[[f64; 3]; 3], u: [f64; 3]) -> f64 {
    (0..3)
        .map(|i| (0..3).map(|j| u[i] * m[i][j] * u[j]).sum::<f64>())
        .sum()
}

#[test]
fn a_turned_reference_spheroid_is_isovolumic_oriented_and_unstressed() {
    for (aspect, axis) in [
        (2.0, [1.0, 2.0, 3.0]),
        (0.5, [0.0, -1.0, 1.0]),
        (3.0, [-1.0, 0.0, 0.0]),
    ] {
        let shape = ReferenceShape::Spheroid { aspect, axis };
        let law = Box::new(Skalak::new(1.0).unwrap());
        let flow = LinearFlow::simple_shear();
        let capsule = Problem::new(shape, law, flow, 0.1, Resolution::new(12)).unwrap();
        let reference = capsule.reference();
        let ellipsoid = EquivalentEllipsoid::of(&reference.geometry(capsule.transform()));
        let (a, b) = (aspect.powf(2.0 / 3.0), aspect.powf(-1.0 / 3.0));
        let v = 4.0 * PI / 3.0;
        // Measured: V to 6e-15, the moments to 2.2e-15, |v − u∞| to 1.7e-16.
        assert!((ellipsoid.volume - v).abs() < 6e-14, "{}", ellipsoid.volume);
        let e = scale(1.0 / norm(axis), axis);
        let across = cross(e, [0.3, 0.5, 0.7]);
        let across = scale(1.0 / norm(across), across);
        let m = &ellipsoid.second_moment;
        assert!(
            (quadratic_form(m, e) - v * a * a / 5.0).abs() < 2e-14,
            "aspect {aspect}"
        );
        assert!(
            (quadratic_form(m, across) - v * b * b / 5.0).abs() < 2e-14,
            "aspect {aspect}"
        );
        // Unstressed: v = u∞ = (y, 0, 0) at the material points, to round-off.
        let velocity = capsule.velocity(reference);
        let points = capsule.transform().synthesise_many(&reference.position);
        let off = velocity
            .velocity
            .iter()
            .zip(&points)
            .map(|(u, x)| norm([u[0] - x[1], u[1], u[2]]))
            .fold(0.0, f64::max);
        eprintln!(
            "aspect {aspect}: V {:e}, along {:e}, across {:e}, |v − u∞| {off:e}",
            ellipsoid.volume - v,
            quadratic_form(m, e) - v * a * a / 5.0,
            quadratic_form(m, across) - v * b * b / 5.0
        );
        assert!(off < 2e-15, "aspect {aspect}: |v − u∞| up to {off:e}");
    }
}
