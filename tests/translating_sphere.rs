//! A rigid sphere translating with velocity U: the uniform drag traction, exerted on the fluid
//! as `g = (3U/2a) e_x` per unit area (Stokes), produces exactly the uniform velocity U on the
//! surface through the single layer (μ = 1).

use capsim::discretization::LoadSymmetry;
use capsim::discretization::{Discretization, DEFAULT_GAUSS_POINTS};
use capsim::exact::translating_sphere_load;
use capsim::shape::Shape;
use capsim::single_layer::single_layer_velocity_with_symmetry;

#[test]
fn uniform_drag_traction_gives_uniform_velocity() {
    let (u, radius) = (0.7, 1.0);
    for m in [8, 16, 32] {
        let disc = Discretization::new(m, DEFAULT_GAUSS_POINTS);
        let sphere = Shape::unit_sphere();
        let (x, r) = sphere.node_positions(&disc.labels);
        let gx = vec![translating_sphere_load(u, radius); m];
        let gr = vec![0.0; m];
        let (vx, vr) = single_layer_velocity_with_symmetry(
            &disc,
            &x,
            &r,
            &gx,
            &gr,
            LoadSymmetry::Antisymmetric,
        );
        let err = (0..m).map(|j| (vx[j] - u).hypot(vr[j])).fold(0.0, f64::max);
        println!("M = {m}: max |v − U| = {err:.2e}");
        let tol = if m < 16 { 1e-9 } else { 1e-12 };
        assert!(err < tol * u, "M = {m}: {err:.2e}");
    }
}
