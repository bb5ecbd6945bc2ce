//! The linearisation of the single layer in the geometry: Newton's Jacobian at the cost of a few
//! velocity evaluations instead of 2M.
//!
//! The single layer at node i, `S[g]_i = (1/8π) Σ_q w_q M(x_i; y_q) g_q |y_t|_q` (the panel
//! integrator's quadrature, [`crate::bim::panel`]), depends on the node positions
//! `y = (X_1..X_M, R_1..R_M)` through the target `x_i = (X_i, R_i)`, the samples
//! `y_q = (E^x_q·X, E^r_q·R)`, their metric `|y_t|_q = |(D^x_q·X, D^r_q·R)|` and the nodal density
//! g itself (E, D the interpolation rows of the values and label derivatives to sample q, fixed
//! per discretisation: [`crate::bim::tables`]). So
//!
//! ```text
//! ∂S[g]_i/∂y = (1/8π) Σ_q w_q { ∂M/∂x₀ g_q|y_t|_q e_i + ∂M/∂y_q g_q|y_t|_q E_q
//!                               + M g_q (y_t/|y_t|)_q D_q }   (geometry at fixed nodal g)
//!            + (1/8π) Σ_q w_q M |y_t|_q E_q ∂g/∂y              (the operator on g)
//! ```
//!
//! The same traversal linearises the double layer (λ ≠ 1), whose kernel also depends on the
//! source normal `n_q = (r_t, −x_t)/|y_t|`: Q is linear in n, so `∂Q/∂y_t` follows from the two
//! blocks at n = e_x, e_σ and the derivative of the unit normal, chained through the derivative
//! rows D_q.
//!
//! The kernel's gradient comes from central differences of the ring Stokeslet in its three
//! independent arguments (M depends on x̂ = x − x₀, σ₀, σ), with steps 1e-5 of the pair's distance
//! ρ and radii, where the kernel's scale of variation is (relative error ≈ 1e-10); the log
//! correction's smooth block L (product integration at the target) is differentiated the same
//! way with steps on the scale of the radii. Everything else is exact. The two matrices are
//! accumulated in one traversal of the panels, like the double layer's matrix.

use crate::bim::discretization::{Discretization, LoadSymmetry};
use crate::bim::kernels::stokeslet;
use crate::bim::kernels::stresslet::{self, ring_stresslet, ring_stresslet_log_part};
use crate::bim::kernels::{Block, RingKernel, Stokeslet, Stresslet};
use crate::bim::panel::{visit, AllSamples, SampleSet, Sink};
use crate::bim::tables::InterpolationTables;
use faer::Mat;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Relative step of the central differences of the kernel.
const KERNEL_STEP: f64 = 1e-5;

/// `[∂/∂x̂, ∂/∂σ₀, ∂/∂σ]` of a ring-kernel block `k(x̂, σ₀, σ)` by central differences with the
/// steps `(hx, hs0, hs)`.
fn central_gradient(k: impl Fn(f64, f64, f64) -> Block, at: [f64; 3], h: [f64; 3]) -> [Block; 3] {
    let mut out = [[[0.0; 2]; 2]; 3];
    for (d, o) in out.iter_mut().enumerate() {
        let (mut p, mut m) = (at, at);
        p[d] += h[d];
        m[d] -= h[d];
        let (kp, km) = (k(p[0], p[1], p[2]), k(m[0], m[1], m[2]));
        for a in 0..2 {
            for b in 0..2 {
                o[a][b] = (kp[a][b] - km[a][b]) / (2.0 * h[d]);
            }
        }
    }
    out
}

/// Central-difference steps in (x̂, σ₀, σ) for a pair at distance ρ: on the scale of ρ for the
/// kernel (singular at ρ = 0), of the radii for its smooth log coefficient.
fn steps(log: bool, x0: f64, s0: f64, x: f64, s: f64) -> [f64; 3] {
    let rho = (x - x0).hypot(s - s0);
    let scale = |v: f64| if log { v } else { v.min(rho) };
    [
        KERNEL_STEP * scale(s0.max(s)),
        KERNEL_STEP * scale(s0),
        KERNEL_STEP * scale(s),
    ]
}

/// A ring kernel with the derivatives the linearisation needs.
pub(crate) trait Linearisable: RingKernel {
    /// `[∂/∂x̂, ∂/∂σ₀, ∂/∂σ]` of the block (or of its log coefficient, `log`) at target (x₀, σ₀),
    /// source (x, σ) with normal n.
    fn gradient(&self, log: bool, x0: f64, s0: f64, x: f64, s: f64, n: (f64, f64)) -> [Block; 3];
    /// The blocks at the unit normals e_x and e_σ, for a kernel linear in the source normal.
    fn normal_blocks(&self, log: bool, x0: f64, s0: f64, x: f64, s: f64) -> Option<[Block; 2]>;
}

impl Linearisable for Stokeslet {
    fn gradient(&self, log: bool, x0: f64, s0: f64, x: f64, s: f64, _: (f64, f64)) -> [Block; 3] {
        stokeslet::ring_stokeslet_gradient(log, x - x0, s0, s)
    }

    fn normal_blocks(&self, _: bool, _: f64, _: f64, _: f64, _: f64) -> Option<[Block; 2]> {
        None
    }
}

impl Linearisable for Stresslet {
    fn gradient(&self, log: bool, x0: f64, s0: f64, x: f64, s: f64, n: (f64, f64)) -> [Block; 3] {
        let (at, h) = ([x - x0, s0, s], steps(log, x0, s0, x, s));
        if log {
            central_gradient(
                |xh, s0, s| ring_stresslet_log_part(0.0, s0, xh, s, n.0, n.1),
                at,
                h,
            )
        } else {
            let b = stresslet::branch(x0, s0, x, s);
            central_gradient(
                |xh, s0, s| stresslet::ring_stresslet_on(0.0, s0, xh, s, n, b),
                at,
                h,
            )
        }
    }

    fn normal_blocks(&self, log: bool, x0: f64, s0: f64, x: f64, s: f64) -> Option<[Block; 2]> {
        let k = |nx, ns| {
            if log {
                ring_stresslet_log_part(x0, s0, x, s, nx, ns)
            } else {
                ring_stresslet(x0, s0, x, s, nx, ns)
            }
        };
        Some([k(1.0, 0.0), k(0.0, 1.0)])
    }
}

/// The sink of target i: rows α = x, r of the geometric part (2M columns X, R) and of the
/// operator on the nodal density (2M columns g_x, g_r).
struct Linearisation<'a, K: Linearisable> {
    kernel: &'a K,
    values: &'a InterpolationTables,
    rates: &'a InterpolationTables,
    s: &'a AllSamples,
    x0: f64,
    r0: f64,
    geometric: [Vec<f64>; 2],
    operator: [Vec<f64>; 2],
    /// ∂/∂X_i and ∂/∂R_i of rows α (the target's own position).
    target: [[f64; 2]; 2],
}

impl<K: Linearisable> Linearisation<'_, K> {
    fn contribution(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block, log: bool) {
        let m = self.values.nodes();
        let smp = self.s.set(set);
        let (x, r, metric) = (smp.x[q], smp.r[q], smp.metric[q]);
        let f = [smp.fx[q], smp.fr[q]];
        let g = [f[0] / metric, f[1] / metric];
        let (x0, r0) = (self.x0, self.r0);
        let [d_xh, d_s0, d_s] = self.kernel.gradient(log, x0, r0, x, r, smp.normal(q));
        let normal = self.kernel.normal_blocks(log, x0, r0, x, r);
        let apply = |k: &Block, v: [f64; 2], a: usize| weight * (k[a][0] * v[0] + k[a][1] * v[1]);
        let (ex, er) = (self.values.row(set, 0, q), self.values.row(set, 1, q));
        let (dx, dr) = (self.rates.row(set, 0, q), self.rates.row(set, 1, q));
        let (xt, rt) = (smp.axial_rate[q], smp.radial_rate[q]);
        let (tx, tr) = (xt / metric, rt / metric);
        // ∂n/∂x_t and ∂n/∂r_t of n = (r_t, −x_t)/|y_t|.
        let l3 = metric * metric * metric;
        let dn_dxt = (-rt * xt / l3, -rt * rt / l3);
        let dn_drt = (xt * xt / l3, xt * rt / l3);
        for a in 0..2 {
            // ∂K/∂x₀ = −∂K/∂x̂.
            self.target[a][0] -= apply(&d_xh, f, a);
            self.target[a][1] += apply(&d_s0, f, a);
            let (cx, cr) = (apply(&d_xh, f, a), apply(&d_s, f, a));
            let kg = apply(block, g, a);
            // Through the normal: ∂K/∂y_t = K(e_x) ∂n_x/∂y_t + K(e_σ) ∂n_σ/∂y_t.
            let (mut kx_t, mut kr_t) = (0.0, 0.0);
            if let Some([ke_x, ke_s]) = &normal {
                let (fx_, fs_) = (apply(ke_x, f, a), apply(ke_s, f, a));
                kx_t = fx_ * dn_dxt.0 + fs_ * dn_dxt.1;
                kr_t = fx_ * dn_drt.0 + fs_ * dn_drt.1;
            }
            let (kx, kr) = (weight * block[a][0] * metric, weight * block[a][1] * metric);
            let (geo_x, geo_r) = self.geometric[a].split_at_mut(m);
            let (op_x, op_r) = self.operator[a].split_at_mut(m);
            let (ax, ar) = (kg * tx + kx_t, kg * tr + kr_t);
            for (((g, o), e), d) in geo_x.iter_mut().zip(op_x.iter_mut()).zip(ex).zip(dx) {
                *g += cx * e + ax * d;
                *o += kx * e;
            }
            for (((g, o), e), d) in geo_r.iter_mut().zip(op_r.iter_mut()).zip(er).zip(dr) {
                *g += cr * e + ar * d;
                *o += kr * e;
            }
        }
    }
}

impl<K: Linearisable> Sink for Linearisation<'_, K> {
    fn add(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block) {
        self.contribution(set, q, weight, block, false);
    }

    fn add_log(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block) {
        self.contribution(set, q, weight, block, true);
    }
}

/// The linearised single layer at the meridian through the nodes (x, r) with the nodal density
/// (g_x, g_r), fore-aft symmetric: `(G, S)` with `G = ∂S[g]/∂y` at fixed nodal g and S the
/// matrix of `g ↦ S[g]`, both 2M × 2M on `[·_x; ·_r]` (see the module docs), so that
/// `dS[g(y)]/dy = G + S ∂g/∂y`. Rows in parallel over the targets.
pub fn single_layer_linearisation(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    gx: &[f64],
    gr: &[f64],
) -> (Mat<f64>, Mat<f64>) {
    linearisation(&Stokeslet, disc, x, r, gx, gr)
}

/// The linearised double layer `DL[u]` ([`crate::bim::double_layer`]) at the meridian through
/// (x, r) for the nodal velocity (u_x, u_r): `(G, K)` as in [`single_layer_linearisation`]
/// (`G = ∂DL[u]/∂y` at fixed nodal u, K the matrix of `u ↦ DL[u]`).
pub fn double_layer_linearisation(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    ux: &[f64],
    ur: &[f64],
) -> (Mat<f64>, Mat<f64>) {
    linearisation(&Stresslet, disc, x, r, ux, ur)
}

fn linearisation<K: Linearisable>(
    kernel: &K,
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    gx: &[f64],
    gr: &[f64],
) -> (Mat<f64>, Mat<f64>) {
    let m = disc.nodes();
    let samples = AllSamples::of(disc, [x, r, gx, gr], LoadSymmetry::ForeAft);
    let (values, rates) = (disc.interpolation_tables(0), disc.interpolation_tables(1));
    let rows: Vec<Linearisation<K>> = (0..m)
        .into_par_iter()
        .map(|i| {
            let mut sink = Linearisation {
                kernel,
                values,
                rates,
                s: &samples,
                x0: x[i],
                r0: r[i],
                geometric: [vec![0.0; 2 * m], vec![0.0; 2 * m]],
                operator: [vec![0.0; 2 * m], vec![0.0; 2 * m]],
                target: [[0.0; 2]; 2],
            };
            visit(kernel, disc, &samples, x, r, i, &mut sink);
            sink
        })
        .collect();
    let c = 1.0 / (8.0 * PI);
    let geometric = Mat::from_fn(2 * m, 2 * m, |row, col| {
        let (a, i) = (row / m, row % m);
        let own = if col == i {
            rows[i].target[a][0]
        } else if col == m + i {
            rows[i].target[a][1]
        } else {
            0.0
        };
        c * (rows[i].geometric[a][col] + own)
    });
    let operator = Mat::from_fn(2 * m, 2 * m, |row, col| {
        let (a, i) = (row / m, row % m);
        c * rows[i].operator[a][col]
    });
    (geometric, operator)
}
