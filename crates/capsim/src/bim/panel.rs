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

pub(crate) use crate::bim::discretization::SampleSet;
use crate::bim::discretization::{Derived, Discretization, LoadSymmetry, Samples};
use crate::bim::kernels::stokeslet_batch::BATCH;
use crate::bim::kernels::{Block, RingKernel, Stokeslet};
use crate::bim::spectral::Parity;
use rayon::prelude::*;
use std::f64::consts::PI;

fn accumulate(acc: &mut [f64; 2], m: &Block, w: f64, fx: f64, fr: f64) {
    acc[0] += w * (m[0][0] * fx + m[0][1] * fr);
    acc[1] += w * (m[1][0] * fx + m[1][1] * fr);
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
            let on = |set| tabulated(disc, set, nodal);
            let (singular, (regular, groups)) = rayon::join(
                || on(SampleSet::Singular),
                || (on(SampleSet::Regular), on(SampleSet::Groups)),
            );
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

/// Largest resolution whose samples come from the odd bases tabulated at every sample (the
/// crate's `SampleBasis`: 2 · samples · M values, applied to the spectral coefficients by two
/// matrix products) rather than from summing the series with its trigonometric recurrence at
/// every sample (the faster of the two up to here: docs/defaults.md).
pub const TABULATED_NODES: usize = 128;

/// The samples of a set through the tabulated bases (a fore-aft symmetric density).
fn tabulated(disc: &Discretization, set: SampleSet, nodal: [&[f64]; 4]) -> Samples {
    let [x, r, gx, gr] = nodal;
    let (a, b) = (
        disc.coefficients(Parity::CosOdd, x),
        disc.coefficients(Parity::SinOdd, r),
    );
    let (ga, gb) = (
        disc.coefficients(Parity::CosOdd, gx),
        disc.coefficients(Parity::SinOdd, gr),
    );
    disc.sample_basis().samples(set, [&a, &b, &ga, &gb])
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

/// One quadrature point seen from a target: sample `q` of a set with its weight.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Contribution {
    set: SampleSet,
    q: usize,
    weight: f64,
}

/// A quadrature point on a halved panel's half at the target, with the weight of its log
/// correction.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Corrected {
    at: Contribution,
    log_weight: f64,
}

/// The quadrature points seen from every node, in the order the traversal of the hierarchy
/// visits them (the plain ones and the log-corrected ones apart): they depend on the labels
/// only, so they are listed once per discretisation.
#[derive(Debug, Clone)]
pub(crate) struct QuadraturePlan {
    plain: Vec<Vec<Contribution>>,
    corrected: Vec<Vec<Corrected>>,
}

impl QuadraturePlan {
    /// The plan of `disc`: for each node, the coarsest well-separated groups of the hierarchy,
    /// level-0 panels near it, the halved singular panels at it.
    pub(crate) fn new(disc: &Discretization) -> Self {
        let (plain, corrected) = (0..disc.nodes())
            .map(|i| {
                let mut walk = Walk {
                    disc,
                    i,
                    plain: Vec::new(),
                    corrected: Vec::new(),
                };
                walk.run();
                (walk.plain, walk.corrected)
            })
            .unzip();
        QuadraturePlan { plain, corrected }
    }
}

impl Discretization {
    /// The quadrature points seen from every node, listed once.
    pub(crate) fn quadrature_plan(&self) -> &QuadraturePlan {
        self.derived(Derived::QuadraturePlan, || QuadraturePlan::new(self))
    }
}

/// The walk of the hierarchy seen from target i, listing its contributions.
struct Walk<'a> {
    disc: &'a Discretization,
    i: usize,
    plain: Vec<Contribution>,
    corrected: Vec<Corrected>,
}

impl Walk<'_> {
    fn push(&mut self, set: SampleSet, q: usize, weight: f64, log_weight: Option<f64>) {
        let at = Contribution { set, q, weight };
        match log_weight {
            Some(log_weight) => self.corrected.push(Corrected { at, log_weight }),
            None => self.plain.push(at),
        }
    }

    /// The two halved panels p ∈ {i, i+1} touching target i.
    fn singular_panel(&mut self, p: usize) {
        let disc = self.disc;
        let rule = &disc.singular_rule;
        let n = rule.len();
        let half = 0.5 * disc.panel_length(p);
        // Target at the right end of panel i (its right half is near), at the left end of i + 1.
        let near_side = if p == self.i { 1 } else { 0 };
        for side in 0..2 {
            for j in 0..n {
                let q = (2 * p + side) * n + j;
                let log_weight = (side == near_side)
                    .then(|| half * rule.log_correction[if p == self.i { n - 1 - j } else { j }]);
                self.push(SampleSet::Singular, q, half * rule.weights[j], log_weight);
            }
        }
    }

    /// Plain Gauss over the sample range of a set, weights `w`.
    fn regular_range(&mut self, set: SampleSet, w: &[f64], range: std::ops::Range<usize>) {
        for q in range {
            self.push(set, q, w[q], None);
        }
    }

    /// The panels under group `index` of `level`.
    fn descend(&mut self, level: usize, index: usize) {
        let disc = self.disc;
        let n = disc.rule.len();
        if level == 0 {
            let p = index;
            if p == self.i || p == self.i + 1 {
                self.singular_panel(p);
            } else {
                let range = p * n..(p + 1) * n;
                self.regular_range(SampleSet::Regular, &disc.quad_weights, range);
            }
            return;
        }
        let g = disc.levels[level - 1][index];
        if g.separated_from(disc.labels()[self.i], disc.options().separation) {
            let range = g.offset..g.offset + n;
            self.regular_range(SampleSet::Groups, &disc.group_weights, range);
            return;
        }
        let children = if level == 1 {
            disc.panels()
        } else {
            disc.levels[level - 2].len()
        };
        for c in [2 * index, 2 * index + 1] {
            if c < children {
                self.descend(level - 1, c);
            }
        }
    }

    /// Every contribution seen from the target.
    fn run(&mut self) {
        let disc = self.disc;
        let top = disc.levels.len();
        let count = if top == 0 {
            disc.panels()
        } else {
            disc.levels[top - 1].len()
        };
        for g in 0..count {
            self.descend(top, g);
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
/// samples are `s` (in the order of the discretisation's [`QuadraturePlan`]: the plain ones,
/// then the log-corrected ones on the halved panels at the target). The kernel is evaluated
/// for runs of up to [`BATCH`] contributions at once ([`RingKernel::blocks`], and
/// [`RingKernel::blocks_and_log_parts`] for the log-corrected ones).
pub(crate) fn visit<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    s: &AllSamples,
    x: &[f64],
    r: &[f64],
    i: usize,
    sink: &mut impl Sink,
) {
    RUNS.with_borrow_mut(|runs| visit_with(kernel, disc, s, (x[i], r[i]), i, sink, runs));
}

/// The arrays of [`visit`], kept per thread (zeroing them for every target cost 3 % of an
/// evaluation).
struct Runs {
    plain: Sources,
    corrected: Sources,
    log_parts: [Block; BATCH],
}

thread_local! {
    static RUNS: std::cell::RefCell<Runs> = std::cell::RefCell::new(Runs {
        plain: Sources::new(),
        corrected: Sources::new(),
        log_parts: [[[0.0; 2]; 2]; BATCH],
    });
}

fn visit_with<K: RingKernel>(
    kernel: &K,
    disc: &Discretization,
    s: &AllSamples,
    (x0, r0): (f64, f64),
    i: usize,
    sink: &mut impl Sink,
    runs: &mut Runs,
) {
    let Runs {
        plain,
        corrected,
        log_parts,
    } = runs;
    let plan = disc.quadrature_plan();
    for run in plan.plain[i].chunks(BATCH) {
        plain.len = 0;
        for c in run {
            plain.push::<K>(s.set(c.set), c.q);
        }
        plain.evaluate(kernel, x0, r0, None);
        for (c, m) in run.iter().zip(&plain.blocks) {
            sink.add(c.set, c.q, c.weight, m);
        }
    }
    for run in plan.corrected[i].chunks(BATCH) {
        corrected.len = 0;
        for c in run {
            corrected.push::<K>(s.set(c.at.set), c.at.q);
        }
        corrected.evaluate(kernel, x0, r0, Some(log_parts));
        for ((c, m), l) in run.iter().zip(&corrected.blocks).zip(log_parts.iter()) {
            sink.add(c.at.set, c.at.q, c.at.weight, m);
            sink.add_log(c.at.set, c.at.q, c.log_weight, l);
        }
    }
}

/// The source points of one run of contributions and their kernel blocks.
struct Sources {
    len: usize,
    x: [f64; BATCH],
    r: [f64; BATCH],
    normals: [(f64, f64); BATCH],
    blocks: [Block; BATCH],
}

impl Sources {
    fn new() -> Self {
        Sources {
            len: 0,
            x: [0.0; BATCH],
            r: [0.0; BATCH],
            normals: [(0.0, 0.0); BATCH],
            blocks: [[[0.0; 2]; 2]; BATCH],
        }
    }

    fn push<K: RingKernel>(&mut self, samples: &Samples, q: usize) {
        let n = self.len;
        self.x[n] = samples.x[q];
        self.r[n] = samples.r[q];
        if K::USES_NORMAL {
            self.normals[n] = samples.normal(q);
        }
        self.len += 1;
    }

    /// The blocks at the sources (and their log parts into `log_parts`).
    fn evaluate<K: RingKernel>(
        &mut self,
        kernel: &K,
        x0: f64,
        r0: f64,
        log_parts: Option<&mut [Block; BATCH]>,
    ) {
        let n = self.len;
        if n == 0 {
            return;
        }
        let (x, r, normals) = (&self.x[..n], &self.r[..n], &self.normals[..n]);
        match log_parts {
            Some(l) => kernel.blocks_and_log_parts(
                x0,
                r0,
                x,
                r,
                normals,
                &mut self.blocks[..n],
                &mut l[..n],
            ),
            None => kernel.blocks(x0, r0, x, r, normals, &mut self.blocks[..n]),
        }
    }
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
