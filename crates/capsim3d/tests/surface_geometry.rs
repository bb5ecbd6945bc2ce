//! Surface geometry against closed forms: the sphere (area, volume, normals, H = 1/R,
//! K = 1/R²), a turned triaxial ellipsoid (volume 4πabc/3, area by Legendre's elliptic
//! integrals with exponential convergence in p, the curvatures of the implicit surface), and a
//! turned body of revolution `r = 1 + 0.2 cos²θ` (volume by a polynomial integral).

use capsim3d::sht::SphericalTransform;
use capsim3d::surface::{rotation, Surface};
use capsim3d::vector::{dot, mat_vec, norm, scale, sub};
use std::f64::consts::PI;

#[test]
fn the_sphere_has_its_area_volume_normals_and_curvatures() {
    let r = 1.3;
    let transform = SphericalTransform::new(4);
    let g = Surface::sphere(&transform, r).geometry(&transform);
    assert!((g.area() - 4.0 * PI * r * r).abs() < 1e-13);
    assert!((g.volume() - 4.0 * PI * r.powi(3) / 3.0).abs() < 1e-13);
    for p in &g.points {
        assert!(norm(sub(p.normal, scale(1.0 / r, p.position))) < 1e-14);
        assert!((p.mean_curvature - 1.0 / r).abs() < 1e-14);
        assert!((p.gaussian_curvature - 1.0 / (r * r)).abs() < 1e-14);
    }
}

/// Area of the ellipsoid with `a ≥ b ≥ c` (Legendre's form):
/// `2πc² + (2πab/sin φ)(E(φ, m) sin²φ + F(φ, m) cos²φ)`, `cos φ = c/a`,
/// `m = a²(b² − c²)/(b²(a² − c²))`.
fn ellipsoid_area(a: f64, b: f64, c: f64) -> f64 {
    let phi = (c / a).acos();
    let m = a * a * (b * b - c * c) / (b * b * (a * a - c * c));
    let e = ellip::ellipeinc(phi, m).unwrap();
    let f = ellip::ellipf(phi, m).unwrap();
    2.0 * PI * c * c
        + 2.0 * PI * a * b / phi.sin() * (e * phi.sin().powi(2) + f * phi.cos().powi(2))
}

const AXES: [f64; 3] = [1.5, 1.0, 0.6];

fn turned_ellipsoid(p: usize) -> (SphericalTransform, Surface, [[f64; 3]; 3]) {
    let transform = SphericalTransform::new(p);
    let turn = rotation([0.3, -0.5, 0.8], 0.9);
    let surface = Surface::ellipsoid(&transform, AXES, &turn);
    (transform, surface, turn)
}

#[test]
fn a_turned_ellipsoid_has_its_volume_and_area() {
    let [a, b, c] = AXES;
    let exact_area = ellipsoid_area(a, b, c);
    // The area element of the ellipsoid is not a polynomial: the area converges exponentially.
    let error = |p: usize| {
        let (transform, surface, _) = turned_ellipsoid(p);
        let g = surface.geometry(&transform);
        let volume = 4.0 * PI * a * b * c / 3.0;
        assert!(
            (g.volume() - volume).abs() < 1e-13 * volume,
            "volume at p = {p}"
        );
        (g.area() - exact_area).abs()
    };
    // Measured: p = 8 3.7e-5, 16 1.1e-8, 24 5.7e-12, 32 4.3e-14 (relative volume errors
    // 1e-15…5e-15 up to p = 32, 2.7e-14 at p = 40: round-off).
    let errors = [8, 16, 24, 32].map(error);
    assert!(
        errors[0] < 1e-4 && errors[0] > 1e-6,
        "p = 8: {:e}",
        errors[0]
    );
    assert!(errors[1] < 1e-7, "p = 16: {:e}", errors[1]);
    assert!(errors[2] < 5e-11, "p = 24: {:e}", errors[2]);
    assert!(errors[3] < 5e-13, "p = 32: {:e}", errors[3]);
}

#[test]
fn a_turned_ellipsoid_has_the_curvatures_of_the_implicit_surface() {
    let [a, b, c] = AXES;
    let (transform, surface, turn) = turned_ellipsoid(10);
    let transpose = [0, 1, 2].map(|i| [turn[0][i], turn[1][i], turn[2][i]]);
    for p in &surface.geometry(&transform).points {
        let [x, y, z] = mat_vec(&transpose, p.position);
        let h = (x * x / a.powi(4) + y * y / b.powi(4) + z * z / c.powi(4)).sqrt();
        let abc2 = (a * b * c).powi(2);
        let mean = (a * a + b * b + c * c - (x * x + y * y + z * z)) / (2.0 * abc2 * h.powi(3));
        let gauss = 1.0 / (abc2 * h.powi(4));
        let gradient = mat_vec(&turn, [x / (a * a * h), y / (b * b * h), z / (c * c * h)]);
        assert!((p.mean_curvature - mean).abs() < 1e-12 * mean, "H");
        assert!((p.gaussian_curvature - gauss).abs() < 1e-12 * gauss, "K");
        assert!((dot(p.normal, gradient) - 1.0).abs() < 1e-14, "normal");
    }
}

#[test]
fn a_turned_body_of_revolution_encloses_its_volume() {
    // r(θ) = 1 + 0.2 cos²θ: V = (2π/3) ∫₋₁¹ (1 + 0.2x²)³ dx = (2π/3)(2 + 0.4 + 0.048 + 0.016/7).
    let exact = 2.0 * PI / 3.0 * (2.0 + 0.4 + 0.048 + 0.016 / 7.0);
    let transform = SphericalTransform::new(6);
    let turn = rotation([1.0, 1.0, 0.0], 0.7);
    let points: Vec<_> = (0..transform.grid().len())
        .map(|k| {
            let (t, ph) = transform.grid().angles(k);
            let r = 1.0 + 0.2 * t.cos().powi(2);
            mat_vec(
                &turn,
                [r * t.sin() * ph.cos(), r * t.sin() * ph.sin(), r * t.cos()],
            )
        })
        .collect();
    let g = Surface::from_grid(&transform, &points).geometry(&transform);
    assert!(
        (g.volume() - exact).abs() < 1e-13,
        "{:e}",
        g.volume() - exact
    );
    let sphere = Surface::sphere(&transform, 1.0).geometry(&transform);
    assert!(sphere
        .points
        .iter()
        .all(|p| (p.area_ratio - 1.0).abs() < 1e-14));
}
