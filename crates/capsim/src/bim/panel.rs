//! The panel integrator of a ring kernel over the meridian, evaluated at the material points,
//! and the single layer built on it:
//!
//! ```text
//! u(x_i) = (1/8π) ∫_C K(x_i, y) · g(y) dl(y)        (μ = 1)
//! ```
//! with K a ring kernel ([`crate::bim::kernels::RingKernel`]; the Stokeslet M for the single
//! layer) and g a density given at the nodes and interpolated spectrally (g_x axial class, g_r
//! radial class): for the single layer, the force per unit area exerted on the fluid.
//! The two panels touching the target are halved; the halves at the target use a finer Gauss
//! rule with product integration of the logarithmic singularity (`M = S + L ln|t − t_i|`, [`crate::bim::kernels::stokeslet::ring_stokeslet_log_part`]);
//! every other panel uses plain Gauss–Legendre.

use crate::bim::discretization::{Discretization, LoadSymmetry, Samples};
use crate::bim::kernels::{Block, RingKernel, Stokeslet};
use rayon::prelude::*;
use std::f64::consts::PI;

fn accumulate(acc: &mut [f64; 2], m: &Block, w: f64, fx: f64, fr: f64) {
    acc[0] += w * (m[0][0] * fx + m[0][1] * fr);
    acc[1] += w * (m[1][0] * fx + m[1][1] * fr);
}

/// Samples of one evaluation: level-0 panels, the halved panels at the targets, far groups.
struct AllSamples {
    regular: Samples,
    singular: Samples,
    groups: Samples,
}

/// Contribution of the two halved panels p ∈ {i, i+1} touching target i.
fn singular_panel<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    s: &Samples,
    p: usize,
    i: usize,
    x0: f64,
    r0: f64,
    acc: &mut [f64; 2],
) {
    let rule = &disc.singular_rule;
    let n = rule.len();
    let half = 0.5 * disc.panel_length(p);
    // Target at the right end of panel i (its right half is near), at the left end of i + 1.
    let near_side = if p == i { 1 } else { 0 };
    for side in 0..2 {
        for j in 0..n {
            let q = (2 * p + side) * n + j;
            let m = kernel.block(x0, r0, s.x[q], s.r[q], s.normal(q));
            accumulate(acc, &m, half * rule.weights[j], s.fx[q], s.fr[q]);
            if side == near_side {
                let c = rule.log_correction[if p == i { n - 1 - j } else { j }];
                let l = kernel.log_part(x0, r0, s.x[q], s.r[q], s.normal(q));
                accumulate(acc, &l, half * c, s.fx[q], s.fr[q]);
            }
        }
    }
}

/// Plain Gauss over the sample range, weights `w`.
fn regular_range<K: RingKernel>(
    kernel: &K,
    s: &Samples,
    w: &[f64],
    range: std::ops::Range<usize>,
    x0: f64,
    r0: f64,
    acc: &mut [f64; 2],
) {
    for q in range {
        let m = kernel.block(x0, r0, s.x[q], s.r[q], s.normal(q));
        accumulate(acc, &m, w[q], s.fx[q], s.fr[q]);
    }
}

/// Adds the panels [first, end) seen from target i: the coarsest well-separated groups of the
/// hierarchy, level-0 panels near the target, the halved singular panels at it.
#[allow(clippy::too_many_arguments)]
fn descend<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    s: &AllSamples,
    level: usize,
    index: usize,
    i: usize,
    x0: f64,
    r0: f64,
    acc: &mut [f64; 2],
) {
    let n = disc.rule.len();
    if level == 0 {
        let p = index;
        if p == i || p == i + 1 {
            singular_panel(kernel, disc, &s.singular, p, i, x0, r0, acc);
        } else {
            regular_range(
                kernel,
                &s.regular,
                &disc.quad_weights,
                p * n..(p + 1) * n,
                x0,
                r0,
                acc,
            );
        }
        return;
    }
    let g = disc.levels[level - 1][index];
    if g.separated_from(disc.labels()[i], disc.options().separation) {
        regular_range(
            kernel,
            &s.groups,
            &disc.group_weights,
            g.offset..g.offset + n,
            x0,
            r0,
            acc,
        );
        return;
    }
    let children = if level == 1 {
        disc.panels()
    } else {
        disc.levels[level - 2].len()
    };
    for c in [2 * index, 2 * index + 1] {
        if c < children {
            descend(kernel, disc, s, level - 1, c, i, x0, r0, acc);
        }
    }
}

/// Velocity at node i from the whole meridian.
fn velocity_at_node<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    s: &AllSamples,
    x0: f64,
    r0: f64,
    i: usize,
) -> [f64; 2] {
    let mut acc = [0.0; 2];
    let top = disc.levels.len();
    let count = if top == 0 {
        disc.panels()
    } else {
        disc.levels[top - 1].len()
    };
    for g in 0..count {
        descend(kernel, disc, s, top, g, i, x0, r0, &mut acc);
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
/// itself is always fore-aft symmetric).
pub fn single_layer_velocity_with_symmetry(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    gx: &[f64],
    gr: &[f64],
    symmetry: LoadSymmetry,
) -> (Vec<f64>, Vec<f64>) {
    integrate(&Stokeslet, disc, x, r, gx, gr, symmetry)
}

/// `(1/8π) ∫_C K(x_i, y)·g(y) dl(y)` at every node i, for the meridian through the nodes (x, r)
/// and the density (g_x, g_r) at the nodes of the given symmetry. Targets are processed in
/// parallel.
pub fn integrate<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    gx: &[f64],
    gr: &[f64],
    symmetry: LoadSymmetry,
) -> (Vec<f64>, Vec<f64>) {
    let nodal = [x, r, gx, gr];
    let samples = AllSamples {
        regular: disc.regular_samples(nodal, symmetry),
        singular: disc.singular_samples(nodal, symmetry),
        groups: disc.group_samples(nodal, symmetry),
    };
    let v: Vec<[f64; 2]> = (0..disc.nodes())
        .into_par_iter()
        .map(|i| velocity_at_node(kernel, disc, &samples, x[i], r[i], i))
        .collect();
    v.iter().map(|a| (a[0], a[1])).unzip()
}
