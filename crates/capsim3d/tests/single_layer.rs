//! The single layer with its rotated singular quadrature against exact Stokes solutions:
//! the translating sphere (uniform traction, Stokes' law), the sphere held in a straining
//! flow (traction 5μE·n), and a turned rigid 2:1 spheroid held in a turned axisymmetric
//! straining flow (traction T·n with the constant T of `reference/physics.md` §4).

use capsim3d::single_layer::SingleLayer;
use capsim3d::surface::{rotation, Surface};
use capsim3d::vector::{mat_vec, norm, sub, Vec3};

fn worst(a: &[Vec3], b: &[Vec3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| norm(sub(*x, *y)))
        .fold(0.0, f64::max)
}

/// `(1/8π) ∫ G·F dA = (2a/3) F` on a sphere of radius a for a uniform F (Stokes' law:
/// the traction −(3μ/2a)U gives the velocity U).
fn translating_sphere_error(p: usize, q: usize) -> f64 {
    let a = 0.8;
    let layer = SingleLayer::new(p, q);
    let surface = Surface::sphere(layer.transform(), a);
    let force = [0.3, -1.1, 0.7];
    let density = vec![force; layer.grid().len()];
    let u = layer.velocity(&surface, &density);
    let exact = vec![force.map(|f| 2.0 * a / 3.0 * f); u.len()];
    worst(&u, &exact)
}

fn straining_flow(
    e: &[[f64; 3]; 3],
    layer: &SingleLayer,
    surface: &Surface,
    t: &[[f64; 3]; 3],
) -> f64 {
    let g = surface.geometry(layer.transform());
    let density: Vec<Vec3> = g.points.iter().map(|p| mat_vec(t, p.normal)).collect();
    let u = layer.velocity(surface, &density);
    let exact: Vec<Vec3> = g.points.iter().map(|p| mat_vec(e, p.position)).collect();
    worst(&u, &exact)
}

/// A fixed rigid sphere in `u∞ = E·x`: the traction `5E·n` (μ = 1) makes the single layer
/// equal to u∞ on the surface.
fn strained_sphere_error(p: usize, q: usize) -> f64 {
    let e = [[0.4, 0.3, -0.2], [0.3, -0.1, 0.5], [-0.2, 0.5, -0.3]];
    let t = e.map(|row| row.map(|v| 5.0 * v));
    let layer = SingleLayer::new(p, q);
    let surface = Surface::sphere(layer.transform(), 1.0);
    straining_flow(&e, &layer, &surface, &t)
}

/// The traction coefficients `(T₁, T₂)` of a rigid prolate spheroid of aspect a/b held in
/// `G(2x, −y, −z)` along its axis (μ = G = 1; `reference/physics.md` §4.1, Kim & Karrila's
/// stresslet function): `e = √(1 − b²/a²)`, `Λ = ln((1+e)/(1−e))`,
/// `Xᴹ = (8/15)e⁵/((3 − e²)Λ − 6e)`, `N₁ = (1 − e²)/(2e³)(Λ − 2e)`,
/// `T₁ = 15 Xᴹ (a/b)² (1 − N₁)`, `T₂ = −15 Xᴹ (a/b)² N₁`.
fn spheroid_traction(aspect: f64) -> (f64, f64) {
    let e = (1.0 - 1.0 / (aspect * aspect)).sqrt();
    let lambda = ((1.0 + e) / (1.0 - e)).ln();
    let xm = 8.0 / 15.0 * e.powi(5) / ((3.0 - e * e) * lambda - 6.0 * e);
    let n1 = (1.0 - e * e) / (2.0 * e.powi(3)) * (lambda - 2.0 * e);
    let scale = 15.0 * xm * aspect * aspect;
    (scale * (1.0 - n1), -scale * n1)
}

/// The 2:1 prolate spheroid (a along its axis) in `G(2x, −y, −z)` along the axis, both turned
/// by the same rotation R: traction `R T Rᵀ·n`.
fn turned_spheroid_error(p: usize, q: usize) -> f64 {
    let turn = rotation([0.2, 0.9, -0.4], 1.1);
    let conjugate = |d: [f64; 3]| {
        let mut m = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = (0..3).map(|k| turn[i][k] * d[k] * turn[j][k]).sum();
            }
        }
        m
    };
    let layer = SingleLayer::new(p, q);
    let b = (1.0f64 / 4.0).cbrt();
    let surface = Surface::ellipsoid(layer.transform(), [2.0 * b, b, b], &turn);
    let (t1, t2) = spheroid_traction(2.0);
    let t = conjugate([t1, t2, t2]);
    straining_flow(&conjugate([2.0, -1.0, -1.0]), &layer, &surface, &t)
}

#[test]
fn the_tabulated_traction_of_the_2_to_1_spheroid_is_reproduced() {
    let (t1, t2) = spheroid_traction(2.0);
    assert!((t1 - 17.643935022).abs() < 1e-9 && (t2 + 3.705491878).abs() < 1e-9);
}

#[test]
fn a_translating_sphere_obeys_stokes_law_to_round_off() {
    // Measured 7e-16 (p = 4) to 9e-15 (p = 24): the rule is exact on a sphere.
    for p in [4, 8, 16, 24] {
        let error = translating_sphere_error(p, p);
        assert!(error < 1e-13, "p = {p}: {error:e}");
    }
}

#[test]
fn a_sphere_held_in_a_straining_flow_has_the_traction_5e_n() {
    // Measured 8e-16 (p = 4) to 3e-14 (p = 24).
    for p in [4, 8, 16, 24] {
        let error = strained_sphere_error(p, p);
        assert!(error < 3e-13, "p = {p}: {error:e}");
    }
}

#[test]
fn a_turned_rigid_spheroid_in_strain_converges_exponentially_in_the_quadrature_degree() {
    // The spheroid is a degree-1 map: only the turned rule's degree q limits the accuracy.
    // Measured max |v − v∞| (|v∞| up to 2.5): q = 8 4.7e-4, 16 7.8e-8, 24 1.2e-11, 32 1.7e-14;
    // the same at p = 8 with q = 16 as at p = q = 16.
    let errors = [(8, 8), (16, 16), (8, 16), (24, 24)].map(|(p, q)| turned_spheroid_error(p, q));
    assert!(
        errors[0] < 5e-3 && errors[0] > 5e-5,
        "q = 8: {:e}",
        errors[0]
    );
    assert!(errors[1] < 8e-7, "q = 16: {:e}", errors[1]);
    assert!(
        (errors[2] - errors[1]).abs() < 1e-3 * errors[1],
        "p = 8, q = 16: {:e}",
        errors[2]
    );
    assert!(errors[3] < 1.5e-10, "q = 24: {:e}", errors[3]);
    let finest = turned_spheroid_error(16, 32);
    assert!(finest < 2e-13, "q = 32: {finest:e}");
}
