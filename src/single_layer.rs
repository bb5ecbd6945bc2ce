//! The single-layer (Stokeslet) integral on the meridian, evaluated at the material points.
//!
//! ```text
//! u(x_i) = (1/8π) ∫_C M(x_i, y) · g(y) dl(y)        (μ = 1)
//! ```
//! with M the ring Stokeslet ([`crate::kernel`]) and g the force per unit area exerted on the
//! fluid, given at the nodes and interpolated spectrally (g_x axial class, g_r radial class).
//! The two panels touching the target are halved; the halves at the target use a finer Gauss
//! rule with product integration of the logarithmic singularity (`M = S + L ln|t − t_i|`, [`crate::kernel::ring_stokeslet_log_part`]);
//! every other panel uses plain Gauss–Legendre.

use crate::discretization::{Discretization, LoadSymmetry, Samples};
use crate::kernel::{ring_stokeslet, ring_stokeslet_log_part, Block};
use rayon::prelude::*;
use std::f64::consts::PI;

fn accumulate(acc: &mut [f64; 2], m: &Block, w: f64, fx: f64, fr: f64) {
    acc[0] += w * (m[0][0] * fx + m[0][1] * fr);
    acc[1] += w * (m[1][0] * fx + m[1][1] * fr);
}

/// Velocity at node i from the whole meridian.
fn velocity_at_node(
    disc: &Discretization,
    regular: &Samples,
    singular: &Samples,
    x0: f64,
    r0: f64,
    i: usize,
) -> [f64; 2] {
    let mut acc = [0.0; 2];
    for p in 0..disc.panels() {
        let h = disc.panel_length(p);
        if p == i || p == i + 1 {
            // Target at the right end of panel i, at the left end of panel i + 1.
            let rule = &disc.singular_rule;
            let n = rule.len();
            let half = 0.5 * h;
            let near_side = if p == i { 1 } else { 0 };
            for side in 0..2 {
                for j in 0..n {
                    let q = (2 * p + side) * n + j;
                    let (sx, sr) = (singular.x[q], singular.r[q]);
                    let m = ring_stokeslet(x0, r0, sx, sr);
                    accumulate(&mut acc, &m, half * rule.weights[j], singular.fx[q], singular.fr[q]);
                    if side == near_side {
                        let c = rule.log_correction[if p == i { n - 1 - j } else { j }];
                        let l = ring_stokeslet_log_part(x0, r0, sx, sr);
                        accumulate(&mut acc, &l, half * c, singular.fx[q], singular.fr[q]);
                    }
                }
            }
        } else {
            let n = disc.rule.len();
            for q in p * n..(p + 1) * n {
                let m = ring_stokeslet(x0, r0, regular.x[q], regular.r[q]);
                accumulate(&mut acc, &m, disc.quad_weights[q], regular.fx[q], regular.fr[q]);
            }
        }
    }
    [acc[0] / (8.0 * PI), acc[1] / (8.0 * PI)]
}

/// Single-layer velocity `(1/8π)∫ M·g dl` at every node, for the meridian through the nodes
/// (x, r) and the density (g_x, g_r) at the nodes, fore-aft symmetric.
pub fn single_layer_velocity(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    gx: &[f64],
    gr: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    single_layer_velocity_with_symmetry(disc, x, r, gx, gr, LoadSymmetry::ForeAft)
}

/// [`single_layer_velocity`] for a density of either symmetry about the equator (the meridian
/// itself is always fore-aft symmetric). Targets are processed in parallel.
pub fn single_layer_velocity_with_symmetry(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    gx: &[f64],
    gr: &[f64],
    symmetry: LoadSymmetry,
) -> (Vec<f64>, Vec<f64>) {
    let nodal = [x, r, gx, gr];
    let regular = disc.regular_samples(nodal, symmetry);
    let singular = disc.singular_samples(nodal, symmetry);
    let v: Vec<[f64; 2]> = (0..disc.nodes)
        .into_par_iter()
        .map(|i| velocity_at_node(disc, &regular, &singular, x[i], r[i], i))
        .collect();
    v.iter().map(|a| (a[0], a[1])).unzip()
}
