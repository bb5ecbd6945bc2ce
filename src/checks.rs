//! Problems with known answers, shared by the tests, `capsim validate` and `capsim reproduce`.

use crate::discretization::{Discretization, DEFAULT_GAUSS_POINTS};
use crate::exact::rigid_prolate_traction;
use crate::flow::{Elongational, ImposedFlow};
use crate::geometry::Geometry;
use crate::shape::Shape;
use crate::single_layer::single_layer_velocity;

/// The paper's Table 1 test with capsim's quadrature: the rigid prolate spheroid `shape` held
/// in `v∞ = (2x, −r)` with its exact traction `f = T·n`; returns the surface velocity
/// `v = v∞ − (1/8π)∫M·f dl` at the `m` nodes divided by max |v∞| over the nodes (zero for an
/// exact quadrature), or `None` for an oblate shape.
pub fn rigid_spheroid_residual(shape: &Shape, m: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    let (t1, t2) = rigid_prolate_traction(shape.a, shape.b)?;
    let disc = Discretization::new(m, DEFAULT_GAUSS_POINTS);
    let (x, r) = shape.node_positions(&disc.labels);
    let geom = Geometry::new(&disc, &x, &r);
    // The force on the fluid is −f.
    let gx: Vec<f64> = geom.normal.iter().map(|n| -t1 * n.0).collect();
    let gr: Vec<f64> = geom.normal.iter().map(|n| -t2 * n.1).collect();
    let (mut vx, mut vr) = single_layer_velocity(&disc, &x, &r, &gx, &gr);
    let mut vinf: f64 = 0.0;
    for j in 0..m {
        let (ux, ur) = Elongational.velocity(x[j], r[j]);
        vx[j] += ux;
        vr[j] += ur;
        vinf = vinf.max(ux.hypot(ur));
    }
    vx.iter_mut().chain(vr.iter_mut()).for_each(|v| *v /= vinf);
    Some((vx, vr))
}

/// Largest magnitude of a residual velocity field.
pub fn max_speed(v: &(Vec<f64>, Vec<f64>)) -> f64 {
    v.0.iter()
        .zip(&v.1)
        .map(|(a, b)| a.hypot(*b))
        .fold(0.0, f64::max)
}
