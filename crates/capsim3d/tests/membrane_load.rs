//! The 3D membrane load against independent truths: a uniformly inflated sphere and spheroid
//! (isotropic tension T: q = −2TH n with the closed-form curvature of the ellipsoid), zero net
//! force and torque on any deformed shape (q is a divergence, τ symmetric) — also the check
//! of the dealiasing —, and the virtual work `∫ q·δX dA = −δ∫ W dA₀` against differences of
//! the strain energy.

use capsim::membrane::{MembraneLaw, Mooney, Skalak};
use capsim3d::mechanics::Membrane;
use capsim3d::sht::SphericalTransform;
use capsim3d::surface::{rotation, Surface};
use capsim3d::vector::{cross, dot, mat_vec, norm, scale, Vec3};

fn scaled(transform: &SphericalTransform, surface: &Surface, k: f64) -> Surface {
    let points: Vec<Vec3> = surface
        .geometry(transform)
        .points
        .iter()
        .map(|p| scale(k, p.position))
        .collect();
    Surface::from_grid(transform, &points)
}

#[test]
fn a_uniformly_inflated_sphere_carries_the_laplace_load() {
    let (p, k) = (8, 1.2);
    let transform = SphericalTransform::new(p);
    let reference = Surface::sphere(&transform, 1.0);
    let membrane = Membrane::new(&reference, Box::new(Mooney::new(0.0).unwrap()), p, 2 * p);
    let state = membrane.state(&scaled(&transform, &reference, k));
    // Neo-Hookean at λ₁ = λ₂ = k: T = (k² − k⁻⁴)/(3k²), and q = −(2T/k) n.
    let tension = (k * k - k.powi(-4)) / (3.0 * k * k);
    for (k_point, q) in state.load.iter().enumerate() {
        let (t, ph) = transform.grid().angles(k_point);
        let n = [t.sin() * ph.cos(), t.sin() * ph.sin(), t.cos()];
        let exact = scale(-2.0 * tension / k, n);
        assert!(
            norm([q[0] - exact[0], q[1] - exact[1], q[2] - exact[2]]) < 1e-12,
            "{q:?}"
        );
        let (l1, l2) = state.stretches[k_point];
        assert!((l1 - k).abs() < 1e-13 && (l2 - k).abs() < 1e-13);
    }
}

#[test]
fn an_inflated_turned_spheroid_carries_minus_2_t_h_n() {
    // The load −2TH n is not band-limited: its truncation to degree p converges exponentially.
    // Measured worst |q − q_exact|: p = 8 3.0e-3, 12 1.3e-4, 16 5.1e-6, 24 6.5e-9, 32 8.3e-12.
    let errors = [8, 16, 32].map(inflated_spheroid_error);
    assert!(errors[0] < 3e-2, "p = 8: {:e}", errors[0]);
    assert!(errors[1] < 5e-5, "p = 16: {:e}", errors[1]);
    assert!(errors[2] < 1e-10, "p = 32: {:e}", errors[2]);
}

fn inflated_spheroid_error(p: usize) -> f64 {
    let k = 1.1;
    let [a, b, c] = [1.4, 1.0, 1.0];
    let transform = SphericalTransform::new(p);
    let turn = rotation([1.0, 2.0, 0.5], 0.6);
    let reference = Surface::ellipsoid(&transform, [a, b, c], &turn);
    let law = Skalak::new(1.0).unwrap();
    let membrane = Membrane::new(&reference, Box::new(law), p, 2 * p);
    let current = scaled(&transform, &reference, k);
    let state = membrane.state(&current);
    let (tension, _) = law.tensions(k, k);
    let transpose = [0, 1, 2].map(|i| [turn[0][i], turn[1][i], turn[2][i]]);
    let mut worst: f64 = 0.0;
    for (point, q) in current.geometry(&transform).points.iter().zip(&state.load) {
        // The ellipsoid k·(a, b, c) at the local point x: H = (Σ aᵢ² − |x|²)/(2(abc)² h³).
        let [x, y, z] = mat_vec(&transpose, point.position);
        let [ka, kb, kc] = [k * a, k * b, k * c];
        let h = (x * x / ka.powi(4) + y * y / kb.powi(4) + z * z / kc.powi(4)).sqrt();
        let mean = (ka * ka + kb * kb + kc * kc - (x * x + y * y + z * z))
            / (2.0 * (ka * kb * kc).powi(2) * h.powi(3));
        let exact = scale(-2.0 * tension * mean, point.normal);
        worst = worst.max(norm([q[0] - exact[0], q[1] - exact[1], q[2] - exact[2]]));
    }
    worst
}

/// A smooth, non-axisymmetric deformation of the reference sphere.
fn deformed(
    transform: &SphericalTransform,
    epsilon: f64,
    perturbation: impl Fn(Vec3) -> Vec3,
) -> Surface {
    let points: Vec<Vec3> = (0..transform.grid().len())
        .map(|k| {
            let (t, ph) = transform.grid().angles(k);
            let x = [t.sin() * ph.cos(), t.sin() * ph.sin(), t.cos()];
            let base = [
                x[0] * (1.0 + 0.25 * x[1]),
                x[1] + 0.1 * x[2] * x[2],
                x[2] * (1.0 - 0.2 * x[0] * x[0]),
            ];
            let d = perturbation(x);
            [
                base[0] + epsilon * d[0],
                base[1] + epsilon * d[1],
                base[2] + epsilon * d[2],
            ]
        })
        .collect();
    Surface::from_grid(transform, &points)
}

fn laws() -> Vec<Box<dyn MembraneLaw>> {
    vec![
        Box::new(Mooney::new(0.0).unwrap()),
        Box::new(Mooney::new(0.6).unwrap()),
        Box::new(Skalak::new(1.0).unwrap()),
    ]
}

#[test]
fn the_net_force_and_torque_of_the_load_vanish() {
    for p in [8, 16, 24] {
        let transform = SphericalTransform::new(p);
        let reference = Surface::sphere(&transform, 1.0);
        let current = deformed(&transform, 0.0, |_| [0.0; 3]);
        let geometry = current.geometry(&transform);
        for law in laws() {
            let membrane = Membrane::new(&reference, law, p, 2 * p);
            let state = membrane.state(&current);
            let force = [0, 1, 2].map(|c| geometry.integrate(state.load.iter().map(|q| q[c])));
            let torques: Vec<Vec3> = geometry
                .points
                .iter()
                .zip(&state.load)
                .map(|(g, q)| cross(g.position, *q))
                .collect();
            let torque = [0, 1, 2].map(|c| geometry.integrate(torques.iter().map(|t| t[c])));
            // Measured |F|: p = 8 2e-5, 16 7.5e-10, 24 2e-14; |torque| ≤ 4e-16 (τ symmetric).
            let bound = [(8, 3e-4), (16, 1e-8), (24, 2e-13)]
                .iter()
                .find(|b| b.0 == p)
                .unwrap()
                .1;
            assert!(
                norm(force) < bound,
                "p = {p}, {:?}: force {:e}",
                membrane.law(),
                norm(force)
            );
            assert!(norm(torque) < 5e-15, "p = {p}: torque {:e}", norm(torque));
        }
    }
}

/// |∫ q dA| of the neo-Hookean load on the deformed sphere at degree p, its products formed on
/// the grid of degree `dealiasing`.
fn net_force(p: usize, dealiasing: usize) -> f64 {
    let transform = SphericalTransform::new(p);
    let reference = Surface::sphere(&transform, 1.0);
    let current = deformed(&transform, 0.0, |_| [0.0; 3]);
    let law = Box::new(Mooney::new(0.0).unwrap());
    let state = Membrane::new(&reference, law, p, dealiasing).state(&current);
    let geometry = current.geometry(&transform);
    norm([0, 1, 2].map(|c| geometry.integrate(state.load.iter().map(|q| q[c]))))
}

#[test]
fn the_products_are_dealiased() {
    // The net force vanishes in the continuum. Formed on the degree-p grid the membrane's
    // products alias; on the grid of degree 2p they are resolved, and 3p changes nothing (the
    // rest is the load's truncation to p). Measured |F| at dealiasing degree p / 2p / 3p:
    // p = 12 1.9e-6 / 2.23e-8 / 2.23e-8, p = 24 1.5e-12 / 2.02e-14 / 2.04e-14.
    for p in [12, 24] {
        let [aliased, dealiased, finer] = [p, 2 * p, 3 * p].map(|d| net_force(p, d));
        assert!(
            aliased > 20.0 * dealiased,
            "p = {p}: {aliased:e} vs {dealiased:e}"
        );
        assert!(
            (finer - dealiased).abs() < 0.05 * dealiased,
            "p = {p}: {dealiased:e} vs {finer:e}"
        );
    }
}

#[test]
fn the_load_does_the_virtual_work_of_the_strain_energy() {
    let perturbation = |x: Vec3| [x[1] * x[2], 0.5 * x[0] - x[2] * x[2], (x[0] + x[1]).sin()];
    // Measured |∫q·δX dA + dE/dε|: p = 8 2e-6…4e-5, 16 2e-11…1.1e-9, 24 4e-15…2.7e-12
    // (the fourth-order difference with h = 1e-4 is good to ~1e-13).
    for (p, bound) in [(8, 4e-4), (16, 1e-8), (24, 3e-11)] {
        let transform = SphericalTransform::new(p);
        let reference = Surface::sphere(&transform, 1.0);
        let current = deformed(&transform, 0.0, perturbation);
        let geometry = current.geometry(&transform);
        for law in laws() {
            let membrane = Membrane::new(&reference, law, p, 2 * p);
            let state = membrane.state(&current);
            let work = geometry.integrate((0..geometry.points.len()).map(|k| {
                let (t, ph) = transform.grid().angles(k);
                dot(
                    state.load[k],
                    perturbation([t.sin() * ph.cos(), t.sin() * ph.sin(), t.cos()]),
                )
            }));
            let h = 1e-4;
            let energy = |e: f64| membrane.strain_energy(&deformed(&transform, e, perturbation));
            let derivative = (8.0 * (energy(h) - energy(-h))
                - (energy(2.0 * h) - energy(-2.0 * h)))
                / (12.0 * h);
            let gap = (work + derivative).abs();
            assert!(gap < bound, "p = {p}, {:?}: {gap:e}", membrane.law());
        }
    }
}
