//! The paper's own low-order evaluation of the single layer (§4, Table 1), rebuilt so that its
//! comparison of singular treatments can be reproduced rather than quoted.
//!
//! A prolate spheroid (semi-axes a along x, b) carries `n + 1` points evenly spaced in
//! arclength on the half meridian from the equator (I = 0) to the pole (I = n), mirrored to the
//! whole pole-to-pole meridian (`2n` intervals of length h). The integral of (3.4)
//!
//! ```text
//! v(x_i) = v∞(x_i) + (1/8π) ∫₀^{2L} M(x_i, y(s))·g(s) ds       (g = −f, force on the fluid)
//! ```
//!
//! is computed by composite Simpson's rule on the nodes, with the logarithmic singularity at
//! `s = s_i` (`M ≈ L₀ ln|s − s_i| + C_i`, L₀ = −2·I at coincidence) treated in one of two ways:
//!
//! - [`SingularTreatment::Subtraction`] (the paper's "present" procedure): Simpson's rule on
//!   `M·g − L₀ g_i ln|s − s_i|`, whose value at the node is the constant `C_i g_i`, plus the
//!   exact integral `L₀ g_i ∫₀^{2L} ln|s − s_i| ds`;
//! - [`SingularTreatment::RallisonAcrivos`]: the Simpson panel(s) containing the singular
//!   point are replaced by the exact integral of the local expansion `J* = L₀ ln|s − s_i| + C_i`
//!   with the load frozen at g_i (Rallison & Acrivos 1978, as described in §4); Simpson's rule
//!   elsewhere.
//!
//! The constant `C_i` of the local expansion is the limit of `M − L₀ ln|s − s_i|`, taken from
//! the closed-form kernel on both sides at `|s − s_i| = 10⁻⁶ h` (error O(10⁻⁶ h ln h)).
//! At the pole the kernel is bounded (`M_xx → 2π`, the paper's `J*_xx = −2π`).

use crate::bim::kernels::stokeslet::{ring_stokeslet, Block};
use crate::bim::quadrature::GaussRule;
use std::f64::consts::PI;

/// How the interval containing the singular point is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SingularTreatment {
    /// The paper's singularity subtraction over the whole meridian.
    Subtraction,
    /// Rallison & Acrivos: the singular interval by the local expansion with frozen load.
    RallisonAcrivos,
}

/// Nodes of the whole meridian, pole (x = a, k = 0) to pole (x = −a, k = 2n).
#[derive(Debug, Clone)]
pub struct EvenMeridian {
    /// Interval length h (arclength).
    pub spacing: f64,
    /// Axial coordinates.
    pub x: Vec<f64>,
    /// Radii.
    pub r: Vec<f64>,
    /// Outward normals (n_x, n_r).
    pub normal: Vec<(f64, f64)>,
}

/// Arclength from the pole (θ = 0) to parametric angle θ of `x = a cos θ, r = b sin θ`.
fn spheroid_arclength(a: f64, b: f64, theta: f64) -> f64 {
    let rule = GaussRule::new(24);
    let panels = 8;
    let h = theta / panels as f64;
    (0..panels)
        .flat_map(|p| (0..rule.len()).map(move |j| (p, j)))
        .map(|(p, j)| {
            let th = (p as f64 + rule.nodes[j]) * h;
            h * rule.weights[j] * (a * a * th.sin().powi(2) + b * b * th.cos().powi(2)).sqrt()
        })
        .sum()
}

/// Parametric angle at arclength `s` from the pole (bisection; the map is monotone).
fn angle_at_arclength(a: f64, b: f64, s: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, PI);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if spheroid_arclength(a, b, mid) < s {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

impl EvenMeridian {
    /// `n` intervals evenly spaced in arclength on each half meridian of the spheroid (a, b).
    pub fn spheroid(a: f64, b: f64, n: usize) -> Self {
        let half = spheroid_arclength(a, b, PI / 2.0);
        let spacing = half / n as f64;
        let mut m = EvenMeridian {
            spacing,
            x: vec![],
            r: vec![],
            normal: vec![],
        };
        for k in 0..=2 * n {
            let th = if k == n {
                PI / 2.0
            } else if k < n {
                angle_at_arclength(a, b, k as f64 * spacing)
            } else {
                PI - angle_at_arclength(a, b, (2 * n - k) as f64 * spacing)
            };
            let (x, r) = (a * th.cos(), b * th.sin());
            // Outward normal ∝ (x/a², r/b²).
            let (nx, nr) = (x / (a * a), r / (b * b));
            let len = nx.hypot(nr);
            m.x.push(if k == n { 0.0 } else { x });
            m.r.push(if k == 0 || k == 2 * n { 0.0 } else { r });
            m.normal.push((nx / len, nr / len));
        }
        m
    }

    /// Number of intervals on the whole meridian.
    pub fn intervals(&self) -> usize {
        self.x.len() - 1
    }
}

fn apply(m: &Block, g: (f64, f64)) -> [f64; 2] {
    [m[0][0] * g.0 + m[0][1] * g.1, m[1][0] * g.0 + m[1][1] * g.1]
}

/// `∫_lo^hi ln|s − c| ds`.
fn log_integral(lo: f64, hi: f64, c: f64) -> f64 {
    let f = |u: f64| if u == 0.0 { 0.0 } else { u * u.abs().ln() - u };
    f(hi - c) - f(lo - c)
}

/// Local expansion at node i: `(L₀, C_i·g_i)` as vectors, with `M·g ≈ L₀ g_i ln|Δs| + C_i g_i`.
fn local_expansion(mer: &EvenMeridian, i: usize, g: &[(f64, f64)]) -> (f64, [f64; 2]) {
    let (x0, r0) = (mer.x[i], mer.r[i]);
    if r0 == 0.0 {
        // Pole: bounded kernel, M_xx → 2π, M_rx = 0 (no logarithm).
        return (0.0, [2.0 * PI * g[i].0, 0.0]);
    }
    // Sample the kernel on both sides, with the geometry of the spheroid through node i
    // (second-order Taylor expansion of the curve is enough at |Δs| = 1e-6 h).
    let eps = 1e-6 * mer.spacing;
    let (nx, nr) = mer.normal[i];
    let (tx, tr) = (nr, -nx); // direction of increasing k (pole x = a towards x = −a)
    let l0 = -2.0;
    let mut c = [0.0; 2];
    for sign in [-1.0, 1.0] {
        let ds = sign * eps;
        let m = ring_stokeslet(x0, r0, x0 + tx * ds, r0 + tr * ds);
        let v = apply(&m, g[i]);
        for a in 0..2 {
            c[a] += 0.5 * (v[a] - l0 * [g[i].0, g[i].1][a] * eps.ln());
        }
    }
    (l0, c)
}

/// Simpson weight of node k on the uniform grid of `n` (even) intervals of length h.
fn simpson_weight(k: usize, n: usize, h: f64) -> f64 {
    if k == 0 || k == n {
        h / 3.0
    } else if k % 2 == 1 {
        4.0 * h / 3.0
    } else {
        2.0 * h / 3.0
    }
}

/// Single-layer velocity `(1/8π) ∫ M·g ds` at node `i` of the meridian for the load `g`
/// (force per unit area on the fluid, at the nodes).
pub fn single_layer_at(
    mer: &EvenMeridian,
    g: &[(f64, f64)],
    i: usize,
    treatment: SingularTreatment,
) -> (f64, f64) {
    let n = mer.intervals();
    let h = mer.spacing;
    let (l0, c) = local_expansion(mer, i, g);
    let si = i as f64 * h;
    let integrand = |k: usize| {
        apply(
            &ring_stokeslet(mer.x[i], mer.r[i], mer.x[k], mer.r[k]),
            g[k],
        )
    };
    let mut acc = [0.0; 2];
    match treatment {
        SingularTreatment::Subtraction => {
            for k in 0..=n {
                let w = simpson_weight(k, n, h);
                let v = if k == i {
                    c
                } else {
                    let m = integrand(k);
                    let lg = (((k as f64) - i as f64).abs() * h).ln();
                    [m[0] - l0 * g[i].0 * lg, m[1] - l0 * g[i].1 * lg]
                };
                acc[0] += w * v[0];
                acc[1] += w * v[1];
            }
            let li = log_integral(0.0, n as f64 * h, si);
            acc[0] += l0 * g[i].0 * li;
            acc[1] += l0 * g[i].1 * li;
        }
        SingularTreatment::RallisonAcrivos => {
            // Simpson panels [2p, 2p+2] that contain node i (one if i is a midpoint, two if it
            // is a panel boundary, one at the ends).
            let singular = |p: usize| i >= 2 * p && i <= 2 * p + 2;
            for p in 0..n / 2 {
                let (lo, hi) = ((2 * p) as f64 * h, (2 * p + 2) as f64 * h);
                if singular(p) {
                    let li = log_integral(lo, hi, si);
                    for a in 0..2 {
                        acc[a] += l0 * [g[i].0, g[i].1][a] * li + c[a] * (hi - lo);
                    }
                } else {
                    for (k, w) in [(2 * p, 1.0), (2 * p + 1, 4.0), (2 * p + 2, 1.0)] {
                        let v = integrand(k);
                        acc[0] += w * h / 3.0 * v[0];
                        acc[1] += w * h / 3.0 * v[1];
                    }
                }
            }
        }
    }
    (acc[0] / (8.0 * PI), acc[1] / (8.0 * PI))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn even_meridian_is_evenly_spaced_and_closed() {
        let m = EvenMeridian::spheroid(2.0, 0.5, 10);
        assert_eq!(m.intervals(), 20);
        assert!((m.x[0] - 2.0).abs() < 1e-12 && (m.x[20] + 2.0).abs() < 1e-12);
        for k in 0..20 {
            let chord = (m.x[k + 1] - m.x[k]).hypot(m.r[k + 1] - m.r[k]);
            assert!(chord <= m.spacing * (1.0 + 1e-12) && chord > 0.9 * m.spacing);
        }
    }

    #[test]
    fn log_integral_matches_quadrature() {
        let rule = GaussRule::new(20);
        // Regular case (c outside the interval).
        let q: f64 = (0..rule.len())
            .map(|j| rule.weights[j] * (1.0 + rule.nodes[j] - (-0.5f64)).abs().ln())
            .sum();
        assert!((log_integral(1.0, 2.0, -0.5) - q).abs() < 1e-13);
    }
}
