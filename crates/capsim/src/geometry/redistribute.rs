//! Redistribution of drop nodes along the meridian.
//!
//! A drop surface is not material: only the normal velocity moves it, and its nodes are placed
//! back after every accepted step at the arclength fractions of the reference clustering,
//! `s_j / L = (2/π) g(t_j)` (s from the pole, L the quarter length), by Newton's method on the
//! spectral interpolant of the current meridian. The shape itself is unchanged to spectral
//! accuracy.

use crate::bim::discretization::Discretization;
use crate::bim::quadrature::GaussRule;
use crate::bim::spectral::Parity;
use crate::geometry::meridian::Meridian;
use crate::geometry::shape::clustering_map;
use std::f64::consts::PI;

/// Spectral series of the current meridian.
struct Series {
    a: Vec<f64>,
    b: Vec<f64>,
}

impl Series {
    fn value(&self, t: f64, d: usize) -> (f64, f64) {
        let x = self
            .a
            .iter()
            .enumerate()
            .map(|(k, c)| c * Parity::CosOdd.basis(k, t, d))
            .sum();
        let r = self
            .b
            .iter()
            .enumerate()
            .map(|(k, c)| c * Parity::SinOdd.basis(k, t, d))
            .sum();
        (x, r)
    }

    fn metric(&self, t: f64) -> f64 {
        let (xt, rt) = self.value(t, 1);
        xt.hypot(rt)
    }

    /// ∫_{t0}^{t1} |x_t| dt by Gauss–Legendre.
    fn length(&self, rule: &GaussRule, t0: f64, t1: f64) -> f64 {
        let h = t1 - t0;
        (0..rule.len())
            .map(|j| h * rule.weights[j] * self.metric(t0 + h * rule.nodes[j]))
            .sum()
    }
}

impl Series {
    /// The series of the meridian through the nodes.
    fn of(disc: &Discretization, meridian: &Meridian) -> Self {
        Series {
            a: disc.coefficients(Parity::CosOdd, &meridian.x),
            b: disc.coefficients(Parity::SinOdd, &meridian.r),
        }
    }
}

/// Breakpoints 0, t_0, …, t_{M−1}, π/2 and the cumulative arclength from the pole at each
/// ([`crate::bim::discretization::Discretization::cumulative_arclength`]).
fn cumulative(disc: &Discretization, meridian: &Meridian) -> (Vec<f64>, Vec<f64>) {
    let mut breaks = vec![0.0];
    breaks.extend(disc.labels().iter().copied());
    breaks.push(PI / 2.0);
    (breaks, disc.cumulative_arclength(&meridian.x, &meridian.r))
}

/// Arclength fractions `s(t_j)/L` of the nodes (s from the pole, L the quarter length) and the
/// reference fractions `(2/π) g(t_j)` that [`redistribute`] restores: the tangential gauge of a
/// steady drop. `clustering` is the reference shape's node clustering α
/// ([`crate::geometry::shape::clustering_map`]).
pub fn arclength_fractions(
    disc: &Discretization,
    clustering: f64,
    meridian: &Meridian,
) -> (Vec<f64>, Vec<f64>) {
    let labels = disc.labels();
    let (_, cumulative) = cumulative(disc, meridian);
    let total = *cumulative.last().expect("non-empty");
    let alpha = clustering;
    let target = labels
        .iter()
        .map(|&t| 2.0 / PI * clustering_map(alpha, t).0)
        .collect();
    let s = &cumulative[1..=labels.len()];
    (s.iter().map(|v| v / total).collect(), target)
}

/// Nodes of the meridian moved along it to the reference arclength fractions (of the
/// reference shape's node clustering α, `clustering`).
pub fn redistribute(disc: &Discretization, clustering: f64, meridian: &Meridian) -> Meridian {
    let labels = disc.labels();
    let series = Series::of(disc, meridian);
    let rule = GaussRule::new(12);
    let (breaks, cumulative) = cumulative(disc, meridian);
    let total = *cumulative.last().expect("non-empty");
    let alpha = clustering;
    let mut xn = Vec::with_capacity(labels.len());
    let mut rn = Vec::with_capacity(labels.len());
    for &tj in labels {
        let target = total * 2.0 / PI * clustering_map(alpha, tj).0;
        // Bracketing interval, then Newton from its start.
        let p = cumulative
            .partition_point(|&s| s <= target)
            .clamp(1, breaks.len() - 1)
            - 1;
        let (lo, hi) = (breaks[p], breaks[p + 1]);
        let mut tau =
            lo + (hi - lo) * (target - cumulative[p]) / (cumulative[p + 1] - cumulative[p]);
        for _ in 0..20 {
            let s = cumulative[p] + series.length(&rule, lo, tau);
            let step = (s - target) / series.metric(tau);
            tau = (tau - step).clamp(lo, hi);
            if step.abs() < 1e-15 {
                break;
            }
        }
        let (xv, rv) = series.value(tau, 0);
        xn.push(xv);
        rn.push(rv);
    }
    Meridian::new(xn, rn)
}
