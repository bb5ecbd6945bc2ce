//! Observables against closed forms: the equivalent ellipsoid of an exact ellipsoid is itself
//! (semi-axes, D₁₂ = (a − b)/(a + b), inclination), wherever its centre.

use capsim3d::observables::EquivalentEllipsoid;
use capsim3d::sht::SphericalTransform;
use capsim3d::surface::{rotation, Surface};
use capsim3d::vector::{add, Vec3};

#[test]
fn an_ellipsoid_turned_in_the_shear_plane_is_its_own_equivalent_ellipsoid() {
    let transform = SphericalTransform::new(16);
    let (a, b, c, angle) = (1.6, 0.9, 0.7, 0.4);
    let turn = rotation([0.0, 0.0, 1.0], angle);
    let centred = Surface::ellipsoid(&transform, [a, b, c], &turn);
    let shift: Vec3 = [0.3, -0.2, 0.1];
    let points: Vec<Vec3> = centred
        .geometry(&transform)
        .points
        .iter()
        .map(|p| add(p.position, shift))
        .collect();
    let surface = Surface::from_grid(&transform, &points);
    let ellipsoid = EquivalentEllipsoid::of(&surface.geometry(&transform));
    let plane = ellipsoid.shear_plane();
    assert!((ellipsoid.volume - 4.0 * std::f64::consts::PI * a * b * c / 3.0).abs() < 1e-13);
    assert!(ellipsoid
        .centroid
        .iter()
        .zip(shift)
        .all(|(x, s)| (x - s).abs() < 1e-13));
    for (got, exact) in ellipsoid.semi_axes().iter().zip([a, b, c]) {
        assert!((got - exact).abs() < 1e-13, "semi-axis {got} vs {exact}");
    }
    assert!((plane.deformation - (a - b) / (a + b)).abs() < 1e-13);
    assert!(
        (plane.inclination - angle).abs() < 1e-13,
        "{}",
        plane.inclination
    );
}
