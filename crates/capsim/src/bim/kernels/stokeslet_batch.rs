//! The ring Stokeslet from one target to many sources at once ([`ring_stokeslets`]).
//!
//! The same formulas and branches as [`super::stokeslet::ring_stokeslet`] (the module docs there
//! give them), reorganised for throughput: the pairs are sorted by branch (azimuthal quadrature
//! for m < 0.1, the closed form with the expansions about m₁ = 0 for m₁ < 0.1, the closed form
//! with the AGM elsewhere) and each branch is a loop without calls over contiguous arrays, which
//! the compiler vectorises (the crate's `bim::kernels::batch`).

pub use super::batch::BATCH;
use super::batch::{Branch, Elliptic};
use super::stokeslet::{
    ring_stokeslet, ring_stokeslet_log_part, ring_stokeslet_with_log_part, Block,
    AZIMUTHAL_INTERVALS, AZIMUTHAL_RULE, SMALL_M,
};
use crate::bim::elliptic::near_branch;
use std::f64::consts::PI;

/// `out[j] = M(x₀, σ₀; x[j], σ[j])` ([`ring_stokeslet`]) for up to [`BATCH`] sources, none
/// coincident with the target. Equal to the scalar kernel to rounding (the AGM instead of
/// `ellipke` on the far branch, reciprocals instead of divisions).
pub fn ring_stokeslets(x0: f64, s0: f64, x: &[f64], s: &[f64], out: &mut [Block]) {
    evaluate(x0, s0, x, s, out, None);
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
    evaluate(x0, s0, x, s, out, Some(log_out));
}

fn evaluate(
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
        super::batch::dispatch(Call {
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
    /// Indexed by [`AZIMUTHAL`], [`NEAR`], [`FAR`], [`PAIRWISE`].
    branches: [Branch; 4],
    pairs: Pairs,
    elliptic: Elliptic,
    integrals: [[f64; BATCH]; 5],
}

/// The branches of a call: the azimuthal rule, the closed form near the singularity and away
/// from it, and the pairs left to the pairwise kernel (the axis, coincidence, and with log
/// coefficients every pair off the near branch).
const AZIMUTHAL: usize = 0;
const NEAR: usize = 1;
const FAR: usize = 2;
const PAIRWISE: usize = 3;

/// The invariants of a call's pairs (as [`Branch`]'s) and their parameters m₁ and m.
struct Pairs {
    xh: [f64; BATCH],
    rho2: [f64; BATCH],
    den: [f64; BATCH],
    m1: [f64; BATCH],
    m: [f64; BATCH],
}

thread_local! {
    static WORKSPACE: std::cell::RefCell<Workspace> = std::cell::RefCell::new(Workspace {
        branches: [Branch::new(), Branch::new(), Branch::new(), Branch::new()],
        pairs: Pairs {
            xh: [0.0; BATCH],
            rho2: [0.0; BATCH],
            den: [0.0; BATCH],
            m1: [0.0; BATCH],
            m: [0.0; BATCH],
        },
        elliptic: Elliptic::new(),
        integrals: [[0.0; BATCH]; 5],
    });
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
    for b in w.branches.iter_mut() {
        b.len = 0;
    }
    // The pairs' invariants in one vectorised loop, then each pair's branch (pair by pair when
    // none of the batched ones applies) without jumps.
    let n = x.len();
    let p = &mut w.pairs;
    for j in 0..n {
        let (xh, sj) = (x[j] - x0, s[j]);
        p.xh[j] = xh;
        p.rho2[j] = xh * xh + (sj - s0) * (sj - s0);
        p.den[j] = xh * xh + (sj + s0) * (sj + s0);
        p.m1[j] = p.rho2[j] / p.den[j];
        p.m[j] = 4.0 * sj * s0 / p.den[j];
    }
    let with_log = log_out.is_some();
    for j in 0..n {
        let (m1, azimuthal) = (p.m1[j], p.m[j] < SMALL_M);
        let near = near_branch(m1);
        let pairwise = s[j] == 0.0 || m1 < 1e-100 || (with_log && (azimuthal || !near));
        let class = if pairwise {
            PAIRWISE
        } else if azimuthal {
            AZIMUTHAL
        } else if near {
            NEAR
        } else {
            FAR
        };
        w.branches[class].push(j, p.xh[j], s[j], p.rho2[j], p.den[j], (0.0, 0.0));
    }
    let [azimuthal, near, far, pairwise] = &mut w.branches;
    for &j in &pairwise.index[..pairwise.len] {
        match log_out.as_deref_mut() {
            Some(log_out) => {
                (out[j], log_out[j]) = ring_stokeslet_with_log_part(x0, s0, x[j], s[j])
            }
            None => out[j] = ring_stokeslet(x0, s0, x[j], s[j]),
        }
    }
    by_azimuthal_quadrature(s0, azimuthal, &mut w.integrals);
    w.elliptic.near_singular(near);
    if let Some(log_out) = log_out {
        closed_form::<true>(s0, near, &w.elliptic);
        near.scatter(true, log_out);
    } else {
        closed_form::<false>(s0, near, &w.elliptic);
    }
    w.elliptic.by_agm(far);
    closed_form::<false>(s0, far, &w.elliptic);
    for b in [&*azimuthal, &*near, &*far] {
        b.scatter(false, out);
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
        let inv_rh2 = 1.0 / b.rho2[j];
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
