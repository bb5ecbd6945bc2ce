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

/// The sample sets of one evaluation: level-0 panels, the halved panels at the targets, far
/// groups.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SampleSet {
    Regular,
    Singular,
    Groups,
}

/// Samples of one evaluation: level-0 panels, the halved panels at the targets, far groups.
pub(crate) struct AllSamples {
    pub(crate) regular: Samples,
    pub(crate) singular: Samples,
    pub(crate) groups: Samples,
}

impl AllSamples {
    pub(crate) fn of(disc: &Discretization, nodal: [&[f64]; 4], symmetry: LoadSymmetry) -> Self {
        if symmetry == LoadSymmetry::ForeAft && disc.nodes() <= TABULATED_NODES {
            let sets = [SampleSet::Regular, SampleSet::Singular, SampleSet::Groups];
            let [regular, singular, groups] = sets.map(|set| tabulated(disc, set, nodal));
            return AllSamples {
                regular,
                singular,
                groups,
            };
        }
        AllSamples {
            regular: disc.regular_samples(nodal, symmetry),
            singular: disc.singular_samples(nodal, symmetry),
            groups: disc.group_samples(nodal, symmetry),
        }
    }

    pub(crate) fn set(&self, set: SampleSet) -> &Samples {
        match set {
            SampleSet::Regular => &self.regular,
            SampleSet::Singular => &self.singular,
            SampleSet::Groups => &self.groups,
        }
    }
}

/// Largest resolution whose samples come from the interpolation tables
/// ([`crate::bim::tables`]) rather than from summing the series at every sample: the tables
/// cost O(samples · M²) once and 6 · samples · M multiply-adds per evaluation (memory-bound),
/// the series 8 · samples · M plus two sine–cosine pairs per sample. Measured, one whole
/// evaluation with tables against series (interleaved, median of 40): 0.84 at N = 16, 0.95 at
/// 32, 1.09 at 48, 1.18 at 64.
pub const TABULATED_NODES: usize = 32;

/// The samples of a set through the interpolation tables (a fore-aft symmetric density).
fn tabulated(disc: &Discretization, set: SampleSet, nodal: [&[f64]; 4]) -> Samples {
    let [x, r, gx, gr] = nodal;
    let (values, rates) = (disc.interpolation_tables(0), disc.interpolation_tables(1));
    let axial_rate = rates.apply(set, 0, x);
    let radial_rate = rates.apply(set, 1, r);
    let metric: Vec<f64> = axial_rate
        .iter()
        .zip(&radial_rate)
        .map(|(a, b)| (a * a + b * b).sqrt())
        .collect();
    let scaled = |g: Vec<f64>| g.iter().zip(&metric).map(|(g, l)| g * l).collect();
    let (x, fx) = values.apply_to_pair(set, 0, [x, gx]);
    let (r, fr) = values.apply_to_pair(set, 1, [r, gr]);
    Samples {
        x,
        r,
        fx: scaled(fx),
        fr: scaled(fr),
        metric,
        axial_rate,
        radial_rate,
    }
}

/// One quadrature contribution `weight · block` at sample `q` of a set (the block applied to
/// the density there, which the samples hold times the metric).
pub(crate) trait Sink {
    fn add(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block);
    /// The log-correction contribution `weight · L` at sample q (L the kernel's
    /// [`RingKernel::log_part`]); a sink that needs to know it is the log part overrides this.
    fn add_log(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block) {
        self.add(set, q, weight, block);
    }
}

/// The traversal of the meridian seen from target i at (x0, r0): every quadrature contribution
/// of the kernel, handed to a sink.
struct Traversal<'a, K: RingKernel> {
    kernel: &'a K,
    disc: &'a Discretization,
    s: &'a AllSamples,
    i: usize,
    x0: f64,
    r0: f64,
}

impl<K: RingKernel> Traversal<'_, K> {
    /// Contribution of the two halved panels p ∈ {i, i+1} touching target i.
    fn singular_panel(&self, p: usize, sink: &mut impl Sink) {
        let (disc, s) = (self.disc, &self.s.singular);
        let rule = &disc.singular_rule;
        let n = rule.len();
        let half = 0.5 * disc.panel_length(p);
        // Target at the right end of panel i (its right half is near), at the left end of i + 1.
        let near_side = if p == self.i { 1 } else { 0 };
        for side in 0..2 {
            for j in 0..n {
                let q = (2 * p + side) * n + j;
                let (x, r, nrm) = (s.x[q], s.r[q], s.normal(q));
                let m = self.kernel.block(self.x0, self.r0, x, r, nrm);
                sink.add(SampleSet::Singular, q, half * rule.weights[j], &m);
                if side == near_side {
                    let c = rule.log_correction[if p == self.i { n - 1 - j } else { j }];
                    let l = self.kernel.log_part(self.x0, self.r0, x, r, nrm);
                    sink.add_log(SampleSet::Singular, q, half * c, &l);
                }
            }
        }
    }

    /// Plain Gauss over the sample range of a set, weights `w`.
    fn regular_range(
        &self,
        set: SampleSet,
        w: &[f64],
        range: std::ops::Range<usize>,
        sink: &mut impl Sink,
    ) {
        let s = self.s.set(set);
        for q in range {
            let m = self
                .kernel
                .block(self.x0, self.r0, s.x[q], s.r[q], s.normal(q));
            sink.add(set, q, w[q], &m);
        }
    }

    /// Adds the panels under group `index` of `level`: the coarsest well-separated groups of
    /// the hierarchy, level-0 panels near the target, the halved singular panels at it.
    fn descend(&self, level: usize, index: usize, sink: &mut impl Sink) {
        let disc = self.disc;
        let n = disc.rule.len();
        if level == 0 {
            let p = index;
            if p == self.i || p == self.i + 1 {
                self.singular_panel(p, sink);
            } else {
                let range = p * n..(p + 1) * n;
                self.regular_range(SampleSet::Regular, &disc.quad_weights, range, sink);
            }
            return;
        }
        let g = disc.levels[level - 1][index];
        if g.separated_from(disc.labels()[self.i], disc.options().separation) {
            let range = g.offset..g.offset + n;
            self.regular_range(SampleSet::Groups, &disc.group_weights, range, sink);
            return;
        }
        let children = if level == 1 {
            disc.panels()
        } else {
            disc.levels[level - 2].len()
        };
        for c in [2 * index, 2 * index + 1] {
            if c < children {
                self.descend(level - 1, c, sink);
            }
        }
    }

    /// Every contribution seen from the target.
    fn run(&self, sink: &mut impl Sink) {
        let disc = self.disc;
        let top = disc.levels.len();
        let count = if top == 0 {
            disc.panels()
        } else {
            disc.levels[top - 1].len()
        };
        for g in 0..count {
            self.descend(top, g, sink);
        }
    }
}

/// The sink of an evaluation: the kernel applied to the sampled density, summed.
struct Velocity<'a> {
    s: &'a AllSamples,
    acc: [f64; 2],
}

impl Sink for Velocity<'_> {
    fn add(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block) {
        let s = self.s.set(set);
        accumulate(&mut self.acc, block, weight, s.fx[q], s.fr[q]);
    }
}

/// Visits every quadrature contribution of `kernel` seen from node i of the meridian whose
/// samples are `s`.
pub(crate) fn visit<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    s: &AllSamples,
    x: &[f64],
    r: &[f64],
    i: usize,
    sink: &mut impl Sink,
) {
    Traversal {
        kernel,
        disc,
        s,
        i,
        x0: x[i],
        r0: r[i],
    }
    .run(sink);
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
    let samples = AllSamples::of(disc, [x, r, gx, gr], symmetry);
    let v: Vec<[f64; 2]> = (0..disc.nodes())
        .into_par_iter()
        .map(|i| {
            let mut sink = Velocity {
                s: &samples,
                acc: [0.0; 2],
            };
            visit(kernel, disc, &samples, x, r, i, &mut sink);
            sink.acc.map(|a| a / (8.0 * PI))
        })
        .collect();
    v.iter().map(|a| (a[0], a[1])).unzip()
}
