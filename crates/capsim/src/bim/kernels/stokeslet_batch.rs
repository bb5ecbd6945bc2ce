//! The ring Stokeslet from one target to many sources at once ([`ring_stokeslets`]).
//!
//! The same formulas and branches as [`super::stokeslet::ring_stokeslet`] (the module docs there
//! give them), reorganised for throughput: the pairs are sorted by branch (azimuthal quadrature
//! for m < 0.1, the closed form with the expansions about m₁ = 0 for m₁ < 0.1, the closed form
//! with the AGM elsewhere) and each branch is a loop without calls over contiguous arrays, which
//! the compiler vectorises. The loops are compiled for AVX2 and FMA as well, and the variant is
//! chosen at run time from the CPU's features (`pulp::Arch`).
//!
//! On the closed-form branch away from the singularity (m, m₁ ≥ 0.1) K and E come from the
//! arithmetic–geometric mean (DLMF 19.8.1, 19.8.6): `a₀ = 1`, `b₀ = √m₁`, `c₀² = m`,
//! `K = π/(2 a_n)`, `E = K (1 − Σ_{j=0}^{n} 2^{j−1} c_j²)`. At m₁ ≥ 0.1, `AGM_STEPS` = 5
//! steps leave c₅ < 4e-14 and a relative error below 1e-15 in K and E (measured against
//! `ellip::ellipke`, `tests/kernel.rs`).

use super::stokeslet::{
    ring_stokeslet, ring_stokeslet_log_part, ring_stokeslet_with_log_part, Block,
    AZIMUTHAL_INTERVALS, AZIMUTHAL_RULE, SMALL_M,
};
use crate::bim::elliptic::{near_branch, SERIES};
use std::f64::consts::PI;

/// Largest number of sources of one call.
pub const BATCH: usize = 64;
/// Pairs of one register block (a multiple of it fills [`BATCH`]).
const LANES: usize = 8;

/// AGM steps on the far branch (see the module docs).
const AGM_STEPS: usize = 5;

/// `out[j] = M(x₀, σ₀; x[j], σ[j])` ([`ring_stokeslet`]) for up to [`BATCH`] sources, none
/// coincident with the target. Equal to the scalar kernel to rounding (the AGM instead of
/// `ellipke` on the far branch, reciprocals instead of divisions).
pub fn ring_stokeslets(x0: f64, s0: f64, x: &[f64], s: &[f64], out: &mut [Block]) {
    dispatch(x0, s0, x, s, out, None);
}

/// [`ring_stokeslets`] and the log coefficients `log_out[j] = L(x₀, σ₀; x[j], σ[j])`
/// ([`super::stokeslet::ring_stokeslet_log_part`]) at the same sources, from one summation of
/// the series where the pair is near the singularity (as
/// [`super::stokeslet::ring_stokeslet_with_log_part`], pair by pair elsewhere).
pub fn ring_stokeslets_with_log_part(
    x0: f64,
    s0: f64,
    x: &[f64],
    s: &[f64],
    out: &mut [Block],
    log_out: &mut [Block],
) {
    dispatch(x0, s0, x, s, out, Some(log_out));
}

fn dispatch(
    x0: f64,
    s0: f64,
    x: &[f64],
    s: &[f64],
    out: &mut [Block],
    log_out: Option<&mut [Block]>,
) {
    let n = x.len();
    let shape = s.len() == n && out.len() == n && log_out.as_ref().is_none_or(|l| l.len() == n);
    assert!(n <= BATCH && shape, "batch shape");
    if s0 == 0.0 {
        for j in 0..n {
            out[j] = ring_stokeslet(x0, s0, x[j], s[j]);
        }
        if let Some(log_out) = log_out {
            for j in 0..n {
                log_out[j] = ring_stokeslet_log_part(x0, s0, x[j], s[j]);
            }
        }
        return;
    }
    WORKSPACE.with_borrow_mut(|workspace| {
        pulp::Arch::new().dispatch(Call {
            workspace,
            target: (x0, s0),
            sources: (x, s),
            out,
            log_out,
        })
    });
}

/// One call of [`batch`], for pulp's dispatch (everything it calls is inlined into the variant
/// compiled for the CPU's features).
struct Call<'a> {
    workspace: &'a mut Workspace,
    target: (f64, f64),
    sources: (&'a [f64], &'a [f64]),
    out: &'a mut [Block],
    log_out: Option<&'a mut [Block]>,
}

impl pulp::WithSimd for Call<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let (x0, s0) = self.target;
        let (x, s) = self.sources;
        batch(self.workspace, x0, s0, x, s, self.out, self.log_out);
    }
}

/// The arrays of one call, kept per thread (zeroing them at every call cost more than the
/// kernel at N = 16).
struct Workspace {
    branches: [Branch; 3],
    elliptic: Elliptic,
    m1: [f64; BATCH],
    log: [f64; BATCH],
    integrals: [[f64; BATCH]; 5],
}

/// K, E and their log coefficients `(2/π)K(m₁)`, `(2/π)[K(m₁) − E(m₁)]` at a branch's pairs.
struct Elliptic {
    k: [f64; BATCH],
    e: [f64; BATCH],
    log_k: [f64; BATCH],
    log_e: [f64; BATCH],
}

thread_local! {
    static WORKSPACE: std::cell::RefCell<Workspace> = std::cell::RefCell::new(Workspace {
        branches: [Branch::new(), Branch::new(), Branch::new()],
        elliptic: Elliptic {
            k: [0.0; BATCH],
            e: [0.0; BATCH],
            log_k: [0.0; BATCH],
            log_e: [0.0; BATCH],
        },
        m1: [0.0; BATCH],
        log: [0.0; BATCH],
        integrals: [[0.0; BATCH]; 5],
    });
}

/// The pairs of one branch, copied contiguously, and their blocks.
struct Branch {
    len: usize,
    index: [usize; BATCH],
    xh: [f64; BATCH],
    s: [f64; BATCH],
    rh2: [f64; BATCH],
    den: [f64; BATCH],
    m: [[f64; BATCH]; 4],
    log: [[f64; BATCH]; 4],
}

impl Branch {
    fn new() -> Self {
        Branch {
            len: 0,
            index: [0; BATCH],
            xh: [0.0; BATCH],
            s: [0.0; BATCH],
            rh2: [0.0; BATCH],
            den: [0.0; BATCH],
            m: [[0.0; BATCH]; 4],
            log: [[0.0; BATCH]; 4],
        }
    }

    #[inline(always)]
    fn push(&mut self, j: usize, xh: f64, s: f64, rh2: f64, den: f64) {
        let k = self.len;
        self.index[k] = j;
        self.xh[k] = xh;
        self.s[k] = s;
        self.rh2[k] = rh2;
        self.den[k] = den;
        self.len += 1;
    }

    #[inline(always)]
    fn scatter(blocks: &[[f64; BATCH]; 4], index: &[usize], out: &mut [Block]) {
        for (k, &j) in index.iter().enumerate() {
            out[j] = [[blocks[0][k], blocks[1][k]], [blocks[2][k], blocks[3][k]]];
        }
    }
}

#[inline(always)]
fn batch(
    w: &mut Workspace,
    x0: f64,
    s0: f64,
    x: &[f64],
    s: &[f64],
    out: &mut [Block],
    mut log_out: Option<&mut [Block]>,
) {
    let [azimuthal, near, far] = &mut w.branches;
    for b in [&mut *azimuthal, &mut *near, &mut *far] {
        b.len = 0;
    }
    for j in 0..x.len() {
        let (xh, sj) = (x[j] - x0, s[j]);
        let rh2 = xh * xh + (sj - s0) * (sj - s0);
        let den = xh * xh + (sj + s0) * (sj + s0);
        let m1 = rh2 / den;
        let azimuthal_branch = 4.0 * sj * s0 / den < SMALL_M;
        if let Some(log_out) = log_out.as_deref_mut() {
            if sj == 0.0 || m1 < 1e-100 || azimuthal_branch || !near_branch(m1) {
                (out[j], log_out[j]) = ring_stokeslet_with_log_part(x0, s0, x[j], sj);
            } else {
                near.push(j, xh, sj, rh2, den);
            }
        } else if sj == 0.0 || m1 < 1e-100 {
            out[j] = ring_stokeslet(x0, s0, x[j], sj);
        } else if azimuthal_branch {
            azimuthal.push(j, xh, sj, rh2, den);
        } else if near_branch(m1) {
            near.push(j, xh, sj, rh2, den);
        } else {
            far.push(j, xh, sj, rh2, den);
        }
    }
    by_azimuthal_quadrature(s0, azimuthal, &mut w.integrals);
    near_elliptic(near, &mut w.m1, &mut w.log, &mut w.elliptic);
    if let Some(log_out) = log_out {
        closed_form::<true>(s0, near, &w.elliptic);
        Branch::scatter(&near.log, &near.index[..near.len], log_out);
    } else {
        closed_form::<false>(s0, near, &w.elliptic);
    }
    far_elliptic(far, &mut w.elliptic);
    closed_form::<false>(s0, far, &w.elliptic);
    for b in [&*azimuthal, &*near, &*far] {
        Branch::scatter(&b.m, &b.index[..b.len], out);
    }
}

/// K and E on the near branch from the expansions about m₁ = 0 (as
/// [`crate::bim::elliptic::near_singular`]); the logarithms first, in their own loop.
#[inline(always)]
fn near_elliptic(b: &Branch, m1: &mut [f64; BATCH], log: &mut [f64; BATCH], out: &mut Elliptic) {
    let n = b.len;
    for j in 0..n {
        m1[j] = b.rh2[j] / b.den[j];
        log[j] = -0.5 * m1[j].ln();
    }
    // Horner's rule on the four series of `SERIES`, four pairs at a time in registers (the
    // lanes past n compute on stale entries and are not read).
    for j0 in (0..n).step_by(LANES) {
        let z: [f64; LANES] = std::array::from_fn(|l| m1[j0 + l]);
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
            out.k[j0 + l] = dk[l] + log[j0 + l] * ck[l];
            out.e[j0 + l] = 1.0 + z[l] * (de[l] + log[j0 + l] * ce[l]);
            out.log_k[j0 + l] = ck[l];
            out.log_e[j0 + l] = z[l] * ce[l];
        }
    }
}

/// K and E on the far branch by [`AGM_STEPS`] steps of the AGM (module docs).
#[inline(always)]
fn far_elliptic(b: &Branch, out: &mut Elliptic) {
    let (k, e) = (&mut out.k, &mut out.e);
    for j in 0..b.len {
        let m1 = b.rh2[j] / b.den[j];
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
        k[j] = PI / (2.0 * a);
        e[j] = k[j] * (1.0 - sum);
    }
}

/// The closed form `M = A_F K + A_E E` (the coefficients of [`super::stokeslet`]'s module docs)
/// at the branch's pairs, given K and E there; with `LOG` also the log coefficient
/// `L = −A_F (2/π)K(m₁) − A_E (2/π)[K(m₁) − E(m₁)]`.
#[inline(always)]
fn closed_form<const LOG: bool>(s0: f64, b: &mut Branch, elliptic: &Elliptic) {
    let inv_s0 = 1.0 / s0;
    let s02 = s0 * s0;
    for j in 0..b.len {
        let (xh, s) = (b.xh[j], b.s[j]);
        let inv_sq = 1.0 / b.den[j].sqrt();
        let inv_rh2 = 1.0 / b.rh2[j];
        let xh2 = xh * xh;
        let s2 = s * s;
        let cxx = 4.0 * s * inv_sq;
        let cxs = 2.0 * inv_sq * xh;
        let csx = -2.0 * s * inv_s0 * inv_sq * xh;
        let css = 2.0 * inv_s0 * inv_sq;
        let d = s02 - s2;
        let af = [cxx, cxs, csx, css * (2.0 * xh2 + s02 + s2)];
        let ae = [
            cxx * xh2 * inv_rh2,
            -cxs * (xh2 + d) * inv_rh2,
            -csx * (xh2 - d) * inv_rh2,
            -css * (2.0 * xh2 * xh2 + 3.0 * xh2 * (s02 + s2) + d * d) * inv_rh2,
        ];
        let (k, e) = (elliptic.k[j], elliptic.e[j]);
        for c in 0..4 {
            b.m[c][j] = af[c] * k + ae[c] * e;
        }
        if LOG {
            let (lk, le) = (elliptic.log_k[j], elliptic.log_e[j]);
            for c in 0..4 {
                b.log[c][j] = -(af[c] * lk + ae[c] * le);
            }
        }
    }
}

/// The kernel from the azimuthal integrals `I_mn` by the trapezoidal rule (as
/// [`super::stokeslet`]'s small-m branch), the rule's nodes outermost.
#[inline(always)]
fn by_azimuthal_quadrature(s0: f64, b: &mut Branch, i: &mut [[f64; BATCH]; 5]) {
    let n = b.len;
    for integral in i.iter_mut() {
        integral[..n].fill(0.0);
    }
    for &(w, c) in &AZIMUTHAL_RULE {
        for j in 0..n {
            let (xh, s) = (b.xh[j], b.s[j]);
            let d = xh * xh + s * s + s0 * s0 - 2.0 * s * s0 * c;
            let d1 = 1.0 / d.sqrt();
            let d3 = d1 * d1 * d1;
            i[0][j] += w * d1;
            i[1][j] += w * c * d1;
            i[2][j] += w * d3;
            i[3][j] += w * c * d3;
            i[4][j] += w * c * c * d3;
        }
    }
    // ∫₀^{2π} = 2 ∫₀^π, trapezoid step π/n.
    let h = 2.0 * PI / AZIMUTHAL_INTERVALS as f64;
    for j in 0..n {
        let (xh, s) = (b.xh[j], b.s[j]);
        let [i10, i11, i30, i31, i32] =
            [i[0][j], i[1][j], i[2][j], i[3][j], i[4][j]].map(|v| v * h);
        b.m[0][j] = s * (i10 + xh * xh * i30);
        b.m[1][j] = s * xh * (s * i30 - s0 * i31);
        b.m[2][j] = s * xh * (s * i31 - s0 * i30);
        b.m[3][j] = s * (i11 + (s * s + s0 * s0) * i31 - s * s0 * (i30 + i32));
    }
}
