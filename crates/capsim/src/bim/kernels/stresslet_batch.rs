//! The ring stresslet contracted with the source normal from one target to many sources at
//! once ([`ring_stresslets`]).
//!
//! The same formulas and branches as [`super::stresslet::ring_stresslet`] (the module docs there
//! give them), reorganised for throughput like [`super::stokeslet_batch`]: the pairs are sorted
//! by branch (the integrals `H_k` in closed form with K and E from the expansions about m₁ = 0
//! for m₁ < 0.1 or from the AGM for m₁ < `CLOSED_FORM_M1`; the trapezoidal rule in ω in its two
//! bands of m beyond), and each branch is a loop without calls over contiguous arrays
//! (the crate's `bim::kernels::batch`).

use super::batch::{Branch, Elliptic, BATCH};
use super::stokeslet::Block;
use super::stresslet::{ring_stresslet, trapezoid_rules, CLOSED_FORM_M1, TRAPEZOID_BANDS};
use crate::bim::elliptic::near_branch;

/// `out[j] = Q(x₀, σ₀; x[j], σ[j])·n[j]` ([`ring_stresslet`]) for up to [`BATCH`] sources with
/// their outward unit normals, none coincident with the target. Equal to the scalar kernel to
/// rounding (the AGM instead of `ellipke` on the closed-form branch away from the singularity).
pub fn ring_stresslets(
    x0: f64,
    s0: f64,
    x: &[f64],
    s: &[f64],
    n: &[(f64, f64)],
    out: &mut [Block],
) {
    let len = x.len();
    let shape = s.len() == len && n.len() == len && out.len() == len;
    assert!(len <= BATCH && shape, "batch shape");
    if s0 == 0.0 {
        for j in 0..len {
            out[j] = ring_stresslet(x0, s0, x[j], s[j], n[j].0, n[j].1);
        }
        return;
    }
    WORKSPACE.with_borrow_mut(|workspace| {
        super::batch::dispatch(Call {
            workspace,
            target: (x0, s0),
            sources: (x, s, n),
            out,
        })
    });
}

/// One call of [`batch`], for pulp's dispatch.
struct Call<'a> {
    workspace: &'a mut Workspace,
    target: (f64, f64),
    sources: (&'a [f64], &'a [f64], &'a [(f64, f64)]),
    out: &'a mut [Block],
}

impl pulp::WithSimd for Call<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let (x0, s0) = self.target;
        batch(self.workspace, x0, s0, self.sources, self.out);
    }
}

/// The arrays of one call, kept per thread.
struct Workspace {
    /// Near the singularity, the AGM, the two trapezoid bands.
    branches: [Branch; 4],
    elliptic: Elliptic,
    integrals: [[f64; BATCH]; 4],
}

thread_local! {
    static WORKSPACE: std::cell::RefCell<Workspace> = std::cell::RefCell::new(Workspace {
        branches: [Branch::new(), Branch::new(), Branch::new(), Branch::new()],
        elliptic: Elliptic::new(),
        integrals: [[0.0; BATCH]; 4],
    });
}

#[inline(always)]
fn batch(
    w: &mut Workspace,
    x0: f64,
    s0: f64,
    (x, s, n): (&[f64], &[f64], &[(f64, f64)]),
    out: &mut [Block],
) {
    let [near, agm, low, high] = &mut w.branches;
    for b in [&mut *near, &mut *agm, &mut *low, &mut *high] {
        b.len = 0;
    }
    for j in 0..x.len() {
        let (xh, sj) = (x[j] - x0, s[j]);
        let rho2 = xh * xh + (sj - s0) * (sj - s0);
        let den = xh * xh + (sj + s0) * (sj + s0);
        let m1 = rho2 / den;
        let to = if sj == 0.0 || m1 < 1e-100 {
            out[j] = ring_stresslet(x0, s0, x[j], sj, n[j].0, n[j].1);
            continue;
        } else if m1 >= CLOSED_FORM_M1 {
            if 4.0 * sj * s0 / den > TRAPEZOID_BANDS[0].0 {
                &mut *high
            } else {
                &mut *low
            }
        } else if near_branch(m1) {
            &mut *near
        } else {
            &mut *agm
        };
        to.push(j, xh, sj, rho2, den, n[j]);
    }
    let h = &mut w.integrals;
    w.elliptic.near_singular(near);
    closed_form(near, &w.elliptic, h);
    contract(s0, near, h);
    w.elliptic.by_agm(agm);
    closed_form(agm, &w.elliptic, h);
    contract(s0, agm, h);
    let rules = trapezoid_rules();
    for (band, rule) in [&mut *low, &mut *high].into_iter().zip(rules) {
        by_rule(s0, band, rule, h);
        contract(s0, band, h);
    }
    for b in [&*near, &*agm, &*low, &*high] {
        b.scatter(false, out);
    }
}

/// `[H0, H1, H2, H3]` in closed form from K and E (the module docs of [`super::stresslet`]).
#[inline(always)]
fn closed_form(b: &Branch, elliptic: &Elliptic, h: &mut [[f64; BATCH]; 4]) {
    for j in 0..b.len {
        let den = b.den[j];
        let m1 = b.rho2[j] / den;
        let (k, e) = (elliptic.k[j], elliptic.e[j]);
        let p = 4.0 / (den * den * den.sqrt());
        let m = 1.0 - m1;
        h[0][j] = p * (2.0 * (1.0 + m1) * e - m1 * k) / (3.0 * m1 * m1);
        h[1][j] = 2.0 * p * ((1.0 - 2.0 * m1) * e + m1 * k) / (3.0 * m1 * m);
        h[2][j] = 4.0 * p * ((3.0 - m1) * k - (4.0 - 2.0 * m1) * e) / (3.0 * m * m);
        h[3][j] = 8.0 * p * ((3.0 + 7.0 * m1 - 2.0 * m1 * m1) * e - (9.0 - m1) * m1 * k)
            / (3.0 * m * m * m);
    }
}

/// `[H0, H1, H2, H3]` by a trapezoidal rule given as `(u_j, w_j)` on [0, π], the rule's nodes
/// outermost.
#[inline(always)]
fn by_rule(s0: f64, b: &Branch, rule: &[(f64, f64)], h: &mut [[f64; BATCH]; 4]) {
    let n = b.len;
    for integral in h.iter_mut() {
        integral[..n].fill(0.0);
    }
    for &(u, w) in rule {
        for j in 0..n {
            let d = b.rho2[j] + 2.0 * b.s[j] * s0 * u;
            let d5 = 2.0 * w / (d * d * d.sqrt());
            h[0][j] += d5;
            h[1][j] += d5 * u;
            h[2][j] += d5 * u * u;
            h[3][j] += d5 * u * u * u;
        }
    }
}

/// The blocks `Q_αβγ n_γ` from the integrals (as the scalar kernel's contraction).
#[inline(always)]
fn contract(s0: f64, b: &mut Branch, h: &[[f64; BATCH]; 4]) {
    for j in 0..b.len {
        let (xh, s) = (b.xh[j], b.s[j]);
        let (nx, ns) = (b.normal[0][j], b.normal[1][j]);
        let d = s - s0;
        let a = xh * nx + d * ns;
        let bn = s0 * ns;
        let [h0, h1, h2, h3] = [h[0][j], h[1][j], h[2][j], h[3][j]];
        let k = -6.0 * s;
        b.m[0][j] = k * xh * xh * (a * h0 + bn * h1);
        b.m[1][j] = k * xh * (d * a * h0 + (d * bn + s0 * a) * h1 + s0 * bn * h2);
        b.m[2][j] = k * xh * (d * a * h0 + (d * bn - s * a) * h1 - s * bn * h2);
        b.m[3][j] = k
            * (d * d * a * h0 + d * (d * bn - d * a) * h1
                - (d * d * bn + s * s0 * a) * h2
                - s * s0 * bn * h3);
    }
}
