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

/// The traction check that Table 1 cannot make (`reference/physics.md`, note for test writers:
/// a wrong isotropic part of the traction still gives v = 0): solves the first-kind equation
/// `(1/8π)∫M·g dl = −v∞` for the force g on the fluid at the `m` nodes of the rigid prolate
/// spheroid, with the constant-pressure null space (`∫M·n dl = 0`) removed by the constraint
/// `Σ_j n_j·g_j = 0` and a Lagrange multiplier, and returns
/// `max_j |g_j − g*_j| / max_j |g*_j|` with g* the exact `−T·n` projected the same way.
pub fn rigid_spheroid_traction_error(shape: &Shape, m: usize) -> Option<f64> {
    use faer::prelude::*;
    use faer::Mat;
    use rayon::prelude::*;
    let (t1, t2) = rigid_prolate_traction(shape.a, shape.b)?;
    let disc = Discretization::new(m, DEFAULT_GAUSS_POINTS);
    let (x, r) = shape.node_positions(&disc.labels);
    let geom = Geometry::new(&disc, &x, &r);
    let n = 2 * m;
    let columns: Vec<(Vec<f64>, Vec<f64>)> = (0..n)
        .into_par_iter()
        .map(|k| {
            let mut gx = vec![0.0; m];
            let mut gr = vec![0.0; m];
            if k < m {
                gx[k] = 1.0;
            } else {
                gr[k - m] = 1.0;
            }
            single_layer_velocity(&disc, &x, &r, &gx, &gr)
        })
        .collect();
    let normal = |i: usize| {
        if i < m {
            geom.normal[i].0
        } else {
            geom.normal[i - m].1
        }
    };
    let a = Mat::<f64>::from_fn(n + 1, n + 1, |i, k| match (i < n, k < n) {
        (true, true) => {
            let (vx, vr) = &columns[k];
            if i < m {
                vx[i]
            } else {
                vr[i - m]
            }
        }
        (true, false) | (false, true) => normal(i.min(k)),
        (false, false) => 0.0,
    });
    let b = Mat::<f64>::from_fn(n + 1, 1, |i, _| {
        if i == n {
            return 0.0;
        }
        let j = i % m;
        let (ux, ur) = Elongational.velocity(x[j], r[j]);
        -(if i < m { ux } else { ur })
    });
    let g = a.partial_piv_lu().solve(&b);
    let exact: Vec<f64> = (0..n)
        .map(|i| {
            if i < m {
                -t1 * normal(i)
            } else {
                -t2 * normal(i)
            }
        })
        .collect();
    let nn: f64 = (0..n).map(|i| normal(i) * normal(i)).sum();
    let p = (0..n).map(|i| normal(i) * exact[i]).sum::<f64>() / nn;
    let scale = exact.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let err = (0..n)
        .map(|i| (g[(i, 0)] - (exact[i] - p * normal(i))).abs())
        .fold(0.0, f64::max);
    Some(err / scale)
}
