//! The ring-kernel integral of a density known at every label of a smooth curve: a capsule's
//! membrane load on its spectral meridian, seen from any target (its own nodes, the wall's,
//! the inlet's centre).
//!
//! The curve is cut at given breaks (a capsule: its node labels and the poles) into parts
//! sampled once by a Gauss rule; seen from a target, a part is integrated by its samples when
//! the target (and its image through the axis) is [`SEPARATION`] part lengths away, by
//! recursive bisection otherwise (the rule of [`crate::bim::panels`]). When the target is a
//! break, the half of each adjacent part that touches it takes the product rule of the
//! kernel's logarithm ([`capsim_core::quadrature`]).
//!
//! The same traversal gives the integral's row on a density of the curve's own trigonometric
//! series ([`KnownSource::basis_rows`]): the matrix of an operator such as the membrane's double
//! layer on its nodal velocities.

use crate::bim::kernels::{Block, RingKernel};
use crate::bim::panels::{near_rule, singular_rule, SEPARATION};
use crate::geometry::curve::CurvePoint;
use capsim_core::quadrature::GaussRule;

/// A curve with a density known at every label.
pub trait KnownCurve: Sync {
    /// The point and its label derivative, and the density (g_x, g_r), at label τ.
    fn at(&self, tau: f64) -> (CurvePoint, [f64; 2]);
}

#[derive(Debug, Clone, Copy)]
struct Sample {
    tau: f64,
    point: CurvePoint,
    density: [f64; 2],
    weight: f64,
}

/// A known curve cut into sampled parts (see the module docs).
pub struct KnownSource<'a> {
    curve: &'a dyn KnownCurve,
    breaks: Vec<f64>,
    samples: Vec<Vec<Sample>>,
}

/// Deepest bisection of a part.
const MAX_DEPTH: usize = 40;

impl<'a> KnownSource<'a> {
    /// The curve cut at `breaks` (increasing labels), each part sampled by `points` Gauss points.
    pub fn new(curve: &'a dyn KnownCurve, breaks: Vec<f64>, points: usize) -> Self {
        let rule = GaussRule::shared(points);
        let samples = breaks
            .windows(2)
            .map(|w| sample(curve, (w[0], w[1]), rule))
            .collect();
        KnownSource {
            curve,
            breaks,
            samples,
        }
    }

    /// `∫ K(x₀, y)·g(y) dl(y)` over the curve at `target`; `on` is the index of the break at the
    /// target when the target is on the curve.
    pub fn integral<K: RingKernel>(
        &self,
        kernel: &K,
        target: (f64, f64),
        on: Option<usize>,
    ) -> [f64; 2] {
        let mut acc = [0.0; 2];
        self.visit(kernel, target, on, &mut |_, g, blk| {
            acc[0] += blk[0][0] * g[0] + blk[0][1] * g[1];
            acc[1] += blk[1][0] * g[0] + blk[1][1] * g[1];
        });
        acc
    }

    /// The rows of `∫ K(x₀, y)·g(y) dl(y)` on the coefficients of a density expanded in a basis:
    /// `g_β(τ) = Σ_k c_βk e_βk(τ)` with `basis(τ, e)` filling `e = [e_x0 … e_x(m−1), e_r0 …
    /// e_r(m−1)]`; `rows[α][β m + k]` multiplies `c_βk` in component α of the integral.
    pub fn basis_rows<K: RingKernel>(
        &self,
        kernel: &K,
        target: (f64, f64),
        on: Option<usize>,
        m: usize,
        basis: &dyn Fn(f64, &mut [f64]),
    ) -> [Vec<f64>; 2] {
        let mut rows = [vec![0.0; 2 * m], vec![0.0; 2 * m]];
        let mut e = vec![0.0; 2 * m];
        self.visit(kernel, target, on, &mut |tau, _, blk| {
            basis(tau, &mut e);
            for (alpha, row) in rows.iter_mut().enumerate() {
                for beta in 0..2 {
                    let c = blk[alpha][beta];
                    let part = beta * m..(beta + 1) * m;
                    for (r, v) in row[part.clone()].iter_mut().zip(&e[part]) {
                        *r += c * v;
                    }
                }
            }
        });
        rows
    }

    /// Every quadrature contribution at `target`: `f(τ, g(τ), w K)` with w the weight times the
    /// line element (the log's product rule folded into the block beside a break).
    fn visit<K: RingKernel, F: FnMut(f64, [f64; 2], &Block)>(
        &self,
        kernel: &K,
        target: (f64, f64),
        on: Option<usize>,
        f: &mut F,
    ) {
        for (p, samples) in self.samples.iter().enumerate() {
            let (a, b) = (self.breaks[p], self.breaks[p + 1]);
            if on == Some(p) || on == Some(p + 1) {
                let mid = 0.5 * (a + b);
                let (near, far) = if on == Some(p) {
                    ((a, mid), (mid, b))
                } else {
                    ((b, mid), (mid, a))
                };
                self.singular(kernel, target, near, f);
                let far = (far.0.min(far.1), far.0.max(far.1));
                self.adaptive(kernel, target, far, 0, f);
            } else if separated(target, samples) {
                add(kernel, target, samples, f);
            } else {
                self.adaptive(kernel, target, (a, b), 0, f);
            }
        }
    }

    /// The part `[a, b]` by bisection until separated.
    fn adaptive<K: RingKernel, F: FnMut(f64, [f64; 2], &Block)>(
        &self,
        kernel: &K,
        target: (f64, f64),
        (a, b): (f64, f64),
        depth: usize,
        f: &mut F,
    ) {
        let samples = sample(self.curve, (a, b), near_rule());
        if separated(target, &samples) || depth >= MAX_DEPTH {
            add(kernel, target, &samples, f);
            return;
        }
        let mid = 0.5 * (a + b);
        self.adaptive(kernel, target, (a, mid), depth + 1, f);
        self.adaptive(kernel, target, (mid, b), depth + 1, f);
    }

    /// The half-part from the target's label `from` to `to`, by the product rule of the log.
    fn singular<K: RingKernel, F: FnMut(f64, [f64; 2], &Block)>(
        &self,
        kernel: &K,
        target: (f64, f64),
        (from, to): (f64, f64),
        f: &mut F,
    ) {
        let rule = singular_rule();
        let h = (to - from).abs();
        for ((&v, &w), &c) in rule
            .nodes
            .iter()
            .zip(&rule.weights)
            .zip(&rule.log_correction)
        {
            let tau = from + (to - from) * v;
            let (point, g) = self.curve.at(tau);
            let (blk, log) =
                kernel.block_and_log_part(target.0, target.1, point.x, point.r, point.normal());
            let dl = h * point.speed();
            let weighted = [0, 1].map(|i| [0, 1].map(|j| (w * blk[i][j] + c * log[i][j]) * dl));
            f(tau, g, &weighted);
        }
    }
}

fn sample(curve: &dyn KnownCurve, (a, b): (f64, f64), rule: &GaussRule) -> Vec<Sample> {
    rule.nodes
        .iter()
        .zip(&rule.weights)
        .map(|(&v, &w)| {
            let tau = a + (b - a) * v;
            let (point, density) = curve.at(tau);
            Sample {
                tau,
                point,
                density,
                weight: w * (b - a) * point.speed(),
            }
        })
        .collect()
}

/// True when the target and its axial image are at least [`SEPARATION`] lengths of the part
/// away from every sample.
fn separated((x0, s0): (f64, f64), samples: &[Sample]) -> bool {
    let length: f64 = samples.iter().map(|s| s.weight).sum();
    let least = (SEPARATION * length).powi(2);
    samples.iter().all(|s| {
        let (dx, dr) = (s.point.x - x0, s.point.r - s0.abs());
        dx * dx + dr * dr >= least
    })
}

/// Hands the samples' weighted blocks to `f`, the kernel evaluated in batches of at most
/// [`crate::bim::kernels::stokeslet_batch::BATCH`] ([`RingKernel::blocks`]).
fn add<K: RingKernel, F: FnMut(f64, [f64; 2], &Block)>(
    kernel: &K,
    (x0, s0): (f64, f64),
    samples: &[Sample],
    f: &mut F,
) {
    use crate::bim::kernels::stokeslet_batch::BATCH;
    let mut blocks = [[[0.0; 2]; 2]; BATCH];
    for chunk in samples.chunks(BATCH) {
        let x: Vec<f64> = chunk.iter().map(|s| s.point.x).collect();
        let r: Vec<f64> = chunk.iter().map(|s| s.point.r).collect();
        let n: Vec<(f64, f64)> = if K::USES_NORMAL {
            chunk.iter().map(|s| s.point.normal()).collect()
        } else {
            vec![(0.0, 0.0); chunk.len()]
        };
        let out = &mut blocks[..chunk.len()];
        kernel.blocks(x0, s0, &x, &r, &n, out);
        for (s, blk) in chunk.iter().zip(out.iter()) {
            f(s.tau, s.density, &blk.map(|row| row.map(|b| s.weight * b)));
        }
    }
}
