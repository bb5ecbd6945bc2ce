//! The machinery the batched ring kernels share ([`super::stokeslet_batch`],
//! [`super::stresslet_batch`]): the pairs of one branch copied into contiguous arrays, K and E
//! on arrays of pairs (the expansions about m₁ = 0 near the singularity, the AGM elsewhere),
//! and pulp's run-time dispatch to the variant compiled for the CPU's features (AVX2 and FMA
//! where present). Every function here is `#[inline(always)]` so that it is compiled inside
//! the dispatched variant.
//!
//! Away from the singularity (m₁ ≥ 0.1) K and E come from the arithmetic–geometric mean
//! (DLMF 19.8.1, 19.8.6): `a₀ = 1`, `b₀ = √m₁`, `c₀² = m`, `K = π/(2 a_n)`,
//! `E = K (1 − Σ_{j=0}^{n} 2^{j−1} c_j²)`. At m₁ ≥ 0.1, `AGM_STEPS` = 5 steps leave
//! c₅ < 4e-14 and a relative error below 1e-15 in K and E (`tests/kernel.rs`,
//! `tests/double_layer_kernel.rs`).

use super::stokeslet::Block;
use crate::bim::elliptic::SERIES;
use std::f64::consts::PI;

/// Largest number of sources of one call.
pub const BATCH: usize = 64;
/// Pairs of one register block (a multiple of it fills [`BATCH`]).
const LANES: usize = 8;
/// AGM steps away from the singularity (see the module docs).
const AGM_STEPS: usize = 5;

/// Runs `op` compiled for the CPU's features.
#[inline(always)]
pub(crate) fn dispatch<Op: pulp::WithSimd>(op: Op) -> Op::Output {
    pulp::Arch::new().dispatch(op)
}

/// The pairs of one branch, copied contiguously (offset x̂ = x − x₀, source radius σ, squared
/// distance ρ² in the meridian plane, `den = x̂² + (σ + σ₀)²`, source normal), and their blocks.
pub(crate) struct Branch {
    pub(crate) len: usize,
    pub(crate) index: [usize; BATCH],
    pub(crate) xh: [f64; BATCH],
    pub(crate) s: [f64; BATCH],
    pub(crate) rho2: [f64; BATCH],
    pub(crate) den: [f64; BATCH],
    pub(crate) normal: [[f64; BATCH]; 2],
    pub(crate) m: [[f64; BATCH]; 4],
    pub(crate) log: [[f64; BATCH]; 4],
}

impl Branch {
    pub(crate) fn new() -> Self {
        Branch {
            len: 0,
            index: [0; BATCH],
            xh: [0.0; BATCH],
            s: [0.0; BATCH],
            rho2: [0.0; BATCH],
            den: [0.0; BATCH],
            normal: [[0.0; BATCH]; 2],
            m: [[0.0; BATCH]; 4],
            log: [[0.0; BATCH]; 4],
        }
    }

    /// Appends source j of the call.
    #[inline(always)]
    pub(crate) fn push(&mut self, j: usize, xh: f64, s: f64, rho2: f64, den: f64, n: (f64, f64)) {
        let k = self.len;
        self.index[k] = j;
        self.xh[k] = xh;
        self.s[k] = s;
        self.rho2[k] = rho2;
        self.den[k] = den;
        self.normal[0][k] = n.0;
        self.normal[1][k] = n.1;
        self.len += 1;
    }

    /// The branch's blocks (or log blocks) into their places in `out`.
    #[inline(always)]
    pub(crate) fn scatter(&self, log: bool, out: &mut [Block]) {
        let blocks = if log { &self.log } else { &self.m };
        for (k, &j) in self.index[..self.len].iter().enumerate() {
            out[j] = [[blocks[0][k], blocks[1][k]], [blocks[2][k], blocks[3][k]]];
        }
    }
}

/// K, E and their log coefficients `(2/π)K(m₁)`, `(2/π)[K(m₁) − E(m₁)]` at a branch's pairs,
/// with the scratch of their computation.
pub(crate) struct Elliptic {
    pub(crate) k: [f64; BATCH],
    pub(crate) e: [f64; BATCH],
    pub(crate) log_k: [f64; BATCH],
    pub(crate) log_e: [f64; BATCH],
    m1: [f64; BATCH],
    log: [f64; BATCH],
}

impl Elliptic {
    pub(crate) fn new() -> Self {
        Elliptic {
            k: [0.0; BATCH],
            e: [0.0; BATCH],
            log_k: [0.0; BATCH],
            log_e: [0.0; BATCH],
            m1: [0.0; BATCH],
            log: [0.0; BATCH],
        }
    }

    /// K, E and the log coefficients at the pairs of `b` (all with m₁ < 0.125) from the
    /// expansions about m₁ = 0 (as [`crate::bim::elliptic::near_singular_with_log_coefficients`]):
    /// the logarithms first, in their own loop, then Horner's rule on the four series, LANES
    /// pairs at a time in registers (the lanes past the branch's length compute on stale
    /// entries and are not read).
    #[inline(always)]
    pub(crate) fn near_singular(&mut self, b: &Branch) {
        let n = b.len;
        for j in 0..n {
            self.m1[j] = b.rho2[j] / b.den[j];
            self.log[j] = -0.5 * self.m1[j].ln();
        }
        for j0 in (0..n).step_by(LANES) {
            let z: [f64; LANES] = std::array::from_fn(|l| self.m1[j0 + l]);
            let mut sums = [[0.0; LANES]; 4];
            for row in SERIES.iter().rev() {
                for (sum, c) in sums.iter_mut().zip(row) {
                    for l in 0..LANES {
                        sum[l] = sum[l] * z[l] + c;
                    }
                }
            }
            let [ck, dk, ce, de] = sums;
            for l in 0..LANES {
                let log = self.log[j0 + l];
                self.k[j0 + l] = dk[l] + log * ck[l];
                self.e[j0 + l] = 1.0 + z[l] * (de[l] + log * ce[l]);
                self.log_k[j0 + l] = ck[l];
                self.log_e[j0 + l] = z[l] * ce[l];
            }
        }
    }

    /// K and E at the pairs of `b` (all with m₁ ≥ 0.1) by `AGM_STEPS` steps of the AGM
    /// (module docs).
    #[inline(always)]
    pub(crate) fn by_agm(&mut self, b: &Branch) {
        for j in 0..b.len {
            let m1 = b.rho2[j] / b.den[j];
            let (mut a, mut g) = (1.0, m1.sqrt());
            let mut sum = 0.5 * (1.0 - m1);
            let mut power = 0.5;
            for _ in 0..AGM_STEPS {
                let c = 0.5 * (a - g);
                let next = 0.5 * (a + g);
                g = (a * g).sqrt();
                a = next;
                power *= 2.0;
                sum += power * c * c;
            }
            self.k[j] = PI / (2.0 * a);
            self.e[j] = self.k[j] * (1.0 - sum);
        }
    }
}
