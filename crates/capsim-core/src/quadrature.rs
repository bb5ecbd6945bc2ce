//! Gauss–Legendre rules and their logarithmic product-integration correction.
//!
//! The ring Stokeslet has a logarithmic singularity at the target point. On the two panels that
//! touch the target we integrate `f(u) = a(u) + b(u) ln u` on `[0, 1]` (u measured from the
//! target) with the Gauss–Legendre nodes and two sets of weights: the ordinary ones for the
//! whole kernel and a correction acting on the log coefficient `b`. The rule is exact for
//! `a, b` polynomials of degree `n − 1` (product integration; Kress 1999, *Linear Integral
//! Equations*, §12.3, in its simplest non-periodic form).

use std::f64::consts::PI;

/// An n-point Gauss–Legendre rule on `[0, 1]`: nodes `u_j` (increasing) and weights `w_j`
/// (summing to 1), with the log correction `c_j` such that
/// `∫₀¹ [a(u) + b(u) ln u] du ≈ Σ_j w_j [a(u_j) + b(u_j) ln u_j] + Σ_j c_j b(u_j)`
/// is exact for polynomial `a`, `b` of degree `< n`.
#[derive(Debug, Clone)]
pub struct GaussRule {
    /// Nodes in (0, 1), increasing.
    pub nodes: Vec<f64>,
    /// Weights, summing to 1.
    pub weights: Vec<f64>,
    /// Log-singularity correction weights for a singularity at u = 0:
    /// `c_j = w_j [Σ_k (2k+1) P̃_k(u_j) μ_k − ln u_j]` with `μ_k = ∫₀¹ P̃_k(u) ln u du`.
    pub log_correction: Vec<f64>,
}

/// Legendre polynomial P_n(x) and its derivative by the three-term recurrence.
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, dp)
}

/// Values P_0..P_{n-1} of the Legendre polynomials at x.
fn legendre_all(n: usize, x: f64) -> Vec<f64> {
    let mut p = vec![0.0; n];
    if n > 0 {
        p[0] = 1.0;
    }
    if n > 1 {
        p[1] = x;
    }
    for k in 2..n {
        let kf = k as f64;
        p[k] = ((2.0 * kf - 1.0) * x * p[k - 1] - (kf - 1.0) * p[k - 2]) / kf;
    }
    p
}

/// Moment `∫₀¹ P_k(2u − 1) ln u du`: −1 for k = 0, `(−1)^{k+1} / (k(k+1))` otherwise.
pub fn shifted_legendre_log_moment(k: usize) -> f64 {
    if k == 0 {
        -1.0
    } else {
        let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
        sign / (k as f64 * (k as f64 + 1.0))
    }
}

impl GaussRule {
    /// The n-point rule, built once per n for the whole process and shared (a rule of a size
    /// asked for again and again, e.g. the membrane's 4N points at every evaluation).
    pub fn shared(n: usize) -> &'static GaussRule {
        use std::collections::HashMap;
        use std::sync::{Mutex, OnceLock};
        static RULES: OnceLock<Mutex<HashMap<usize, &'static GaussRule>>> = OnceLock::new();
        let rules = RULES.get_or_init(|| Mutex::new(HashMap::new()));
        let mut rules = rules.lock().unwrap_or_else(|e| e.into_inner());
        rules
            .entry(n)
            .or_insert_with(|| Box::leak(Box::new(GaussRule::new(n))))
    }

    /// Builds the n-point rule (Newton iteration on P_n from Tricomi's initial guesses).
    pub fn new(n: usize) -> Self {
        assert!(n >= 1, "a Gauss rule needs at least one node");
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (p, dp) = legendre_with_derivative(n, x);
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre_with_derivative(n, x);
            // Map [-1, 1] → [0, 1]; x decreases with i, so u increases.
            nodes[i] = 0.5 * (1.0 - x);
            weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);
        }
        let log_correction = nodes
            .iter()
            .zip(&weights)
            .map(|(&u, &w)| {
                let p = legendre_all(n, 2.0 * u - 1.0);
                let s: f64 = (0..n)
                    .map(|k| (2 * k + 1) as f64 * p[k] * shifted_legendre_log_moment(k))
                    .sum();
                w * (s - u.ln())
            })
            .collect();
        GaussRule {
            nodes,
            weights,
            log_correction,
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True for an empty rule (never built by [`GaussRule::new`]).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        let g = GaussRule::new(8);
        for p in 0..16 {
            let s: f64 = g
                .nodes
                .iter()
                .zip(&g.weights)
                .map(|(u, w)| w * u.powi(p))
                .sum();
            assert!((s - 1.0 / (p as f64 + 1.0)).abs() < 1e-14, "degree {p}");
        }
    }

    #[test]
    fn log_rule_exact_for_polynomial_times_log() {
        // ∫₀¹ u^p ln u du = −1/(p+1)².
        let g = GaussRule::new(8);
        for p in 0..8 {
            let s: f64 = (0..g.len())
                .map(|j| {
                    let u = g.nodes[j];
                    let b = u.powi(p);
                    g.weights[j] * b * u.ln() + g.log_correction[j] * b
                })
                .sum();
            let exact = -1.0 / ((p as f64 + 1.0).powi(2));
            assert!((s - exact).abs() < 1e-13, "degree {p}: {s} vs {exact}");
        }
    }
}
