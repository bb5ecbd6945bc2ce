//! A rigid sphere translating with velocity U: the uniform drag traction, exerted on the fluid
//! as `g = (3U/2a) e_x` per unit area (Stokes), produces exactly the uniform velocity U on the
//! surface through the single layer (μ = 1).

use capsim::bim::discretization::{Discretization, LoadSymmetry, QuadratureOptions};
use capsim::bim::panel::single_layer_velocity_with_symmetry;
use capsim::geometry::shape::Shape;

#[test]
fn uniform_drag_traction_gives_uniform_velocity() {
    let (u, radius) = (0.7, 1.0);
    // Reached: 2.8e-11, 3.9e-15, 9.1e-15.
    for (m, tol) in [(8, 3e-10), (16, 5e-14), (32, 5e-14)] {
        let disc = Discretization::new(m, &QuadratureOptions::default());
        let (x, r) = Shape::unit_sphere().node_positions(disc.labels());
        // Stokes drag: the force per unit area on the fluid is 3U/(2a), uniform.
        let gx = vec![1.5 * u / radius; m];
        let gr = vec![0.0; m];
        let (vx, vr) = single_layer_velocity_with_symmetry(
            &disc,
            &x,
            &r,
            &gx,
            &gr,
            LoadSymmetry::Antisymmetric,
        );
        let err = (0..m).map(|j| (vx[j] - u).hypot(vr[j])).fold(0.0, f64::max) / u;
        println!("M = {m}: max |v − U|/U = {err:.2e}");
        assert!(err < tol, "M = {m}: {err:.2e}");
    }
}
