//! The discretisation of the meridian: material labels, panels and quadrature points, the
//! spectral derivative matrices at the nodes, and the sampling of fields at quadrature points.
//!
//! Panels: the full meridian `t ∈ [0, π]` is cut at the 2M nodes (M on each half, the second
//! half the fore-aft mirror of the first) into 2M + 1 panels, each carrying an n-point
//! Gauss–Legendre rule. Fields are sampled on the first M + 1 panels (up to and across the
//! equator) by summing their trigonometric series, and mirrored onto the others.
//! The target at node i owns the two panels that end at it (panels i and i + 1), which are
//! halved; the halves at the target take a 2n-point product rule for the logarithmic
//! singularity ([`crate::quadrature`]), the other halves plain 2n-point Gauss. Twice the points
//! and the halving, because the product rule is exact only to degree n − 1 and, for a target
//! near the axis, the split parts of the kernel are singular at the pole and at the target's
//! mirror image, a panel length away.

use crate::quadrature::GaussRule;
use crate::spectral::{coefficient_matrix, evaluation_matrix, node_labels, Matrix, Parity};
use std::f64::consts::PI;

/// Default Gauss points per panel.
pub const DEFAULT_GAUSS_POINTS: usize = 8;

/// Symmetry of a load density about the equatorial plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadSymmetry {
    /// Fore-aft symmetric (a capsule in the straining flow): g_x odd, g_r even about x = 0.
    ForeAft,
    /// Fore-aft antisymmetric (e.g. a translating body): g_x even, g_r odd about x = 0.
    Antisymmetric,
}

impl LoadSymmetry {
    fn classes(self) -> (Parity, Parity) {
        match self {
            LoadSymmetry::ForeAft => (Parity::CosOdd, Parity::SinOdd),
            LoadSymmetry::Antisymmetric => (Parity::CosEven, Parity::SinEven),
        }
    }

    /// Signs of (g_x, g_r) under the mirror t → π − t.
    fn mirror_signs(self) -> (f64, f64) {
        match self {
            LoadSymmetry::ForeAft => (-1.0, 1.0),
            LoadSymmetry::Antisymmetric => (1.0, -1.0),
        }
    }
}

/// Meridian and density sampled at a set of quadrature points.
#[derive(Debug, Clone)]
pub struct Samples {
    /// Axial positions.
    pub x: Vec<f64>,
    /// Radial positions.
    pub r: Vec<f64>,
    /// Metric |d(x, r)/dt|.
    pub metric: Vec<f64>,
    /// Label derivative of the axial position, dx/dt.
    pub axial_rate: Vec<f64>,
    /// Axial density times the metric, g_x |x_t|.
    pub fx: Vec<f64>,
    /// Radial density times the metric, g_r |x_t|.
    pub fr: Vec<f64>,
}

/// Spectral operators and the quadrature layout for M material points.
#[derive(Debug, Clone)]
pub struct Discretization {
    /// Number of material points on the quarter meridian.
    pub nodes: usize,
    /// Their labels t_j.
    pub labels: Vec<f64>,
    /// The per-panel Gauss rule.
    pub rule: GaussRule,
    /// The finer rule of the halved panels at the target (see the module docs).
    pub singular_rule: GaussRule,
    /// Panel breakpoints on [0, π] (2M + 2 values).
    pub breaks: Vec<f64>,
    /// Quadrature weights of all regular points (panel length × Gauss weight), panel by panel.
    pub quad_weights: Vec<f64>,
    /// Labels of the regular points of panels 0..=M.
    regular_labels: Vec<f64>,
    /// Labels of the singular-rule points of panels 0..=M, per panel left half then right half.
    singular_labels: Vec<f64>,
    d_cos_odd: [Matrix; 2],
    d_sin_odd: [Matrix; 2],
    d_cos_even: Matrix,
    ends_cos_even: Matrix,
    ends_cos_odd: Matrix,
    ends_sin_odd: Matrix,
}

impl Discretization {
    /// Discretisation with M material points and n Gauss points per panel.
    pub fn new(m: usize, gauss_points: usize) -> Self {
        let labels = node_labels(m);
        let rule = GaussRule::new(gauss_points);
        let singular_rule = GaussRule::new(2 * gauss_points);
        let mut breaks = vec![0.0];
        breaks.extend(labels.iter().copied());
        breaks.extend(labels.iter().rev().map(|t| PI - t));
        breaks.push(PI);
        let quad_weights = breaks
            .windows(2)
            .flat_map(|w| rule.weights.iter().map(move |g| (w[1] - w[0]) * g))
            .collect();
        let regular_labels = breaks[..m + 2]
            .windows(2)
            .flat_map(|w| rule.nodes.iter().map(move |u| w[0] + (w[1] - w[0]) * u))
            .collect();
        let singular_labels = breaks[..m + 2]
            .windows(2)
            .flat_map(|w| {
                let half = 0.5 * (w[1] - w[0]);
                let nodes = &singular_rule.nodes;
                (0..2).flat_map(move |side| {
                    let start = w[0] + side as f64 * half;
                    nodes.iter().map(move |u| start + half * u)
                })
            })
            .collect();
        let ends = [0.0, PI / 2.0];
        let e = |p: Parity, at: &[f64], d: usize| evaluation_matrix(p, m, at, d);
        Discretization {
            nodes: m,
            d_cos_odd: [e(Parity::CosOdd, &labels, 1), e(Parity::CosOdd, &labels, 2)],
            d_sin_odd: [e(Parity::SinOdd, &labels, 1), e(Parity::SinOdd, &labels, 2)],
            d_cos_even: e(Parity::CosEven, &labels, 1),
            ends_cos_even: e(Parity::CosEven, &ends, 0),
            ends_cos_odd: e(Parity::CosOdd, &ends, 0),
            ends_sin_odd: e(Parity::SinOdd, &ends, 0),
            labels,
            rule,
            singular_rule,
            breaks,
            quad_weights,
            regular_labels,
            singular_labels,
        }
    }

    /// Number of panels (2M + 1).
    pub fn panels(&self) -> usize {
        self.breaks.len() - 1
    }

    /// Length of panel p.
    pub fn panel_length(&self, p: usize) -> f64 {
        self.breaks[p + 1] - self.breaks[p]
    }

    /// First and second label derivatives at the nodes of an axial-class field (x).
    pub fn axial_derivatives(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.d_cos_odd[0].apply(x), self.d_cos_odd[1].apply(x))
    }

    /// First and second label derivatives at the nodes of a radial-class field (r).
    pub fn radial_derivatives(&self, r: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.d_sin_odd[0].apply(r), self.d_sin_odd[1].apply(r))
    }

    /// Label derivative at the nodes of an even scalar field (tension, stretch).
    pub fn scalar_derivative(&self, f: &[f64]) -> Vec<f64> {
        self.d_cos_even.apply(f)
    }

    /// Values of an even scalar at the pole (t = 0) and at the equator (t = π/2).
    pub fn scalar_at_ends(&self, f: &[f64]) -> (f64, f64) {
        let v = self.ends_cos_even.apply(f);
        (v[0], v[1])
    }

    /// Pole half-length x(0) and equatorial radius r(π/2).
    pub fn semi_axes(&self, x: &[f64], r: &[f64]) -> (f64, f64) {
        (self.ends_cos_odd.apply(x)[0], self.ends_sin_odd.apply(r)[1])
    }

    /// Meridian and density at all regular quadrature points of the full meridian.
    pub fn regular_samples(&self, nodal: [&[f64]; 4], symmetry: LoadSymmetry) -> Samples {
        let half = sample(&self.regular_labels, nodal, symmetry);
        mirror(&half, self.nodes, self.rule.len(), symmetry)
    }

    /// Meridian and density at the singular-rule points of panels 0..=M.
    pub fn singular_samples(&self, nodal: [&[f64]; 4], symmetry: LoadSymmetry) -> Samples {
        sample(&self.singular_labels, nodal, symmetry)
    }
}

/// Sums the series of x, r (with derivatives) and of the density at the labels. The angles
/// `(2k+1)t` and `2kt` advance by rotation through 2t, so a point costs O(M).
fn sample(labels: &[f64], nodal: [&[f64]; 4], symmetry: LoadSymmetry) -> Samples {
    let [x, r, gx, gr] = nodal;
    let m = x.len();
    let a = coefficient_matrix(Parity::CosOdd, m).apply(x);
    let b = coefficient_matrix(Parity::SinOdd, m).apply(r);
    let (px, pr) = symmetry.classes();
    let ga = coefficient_matrix(px, m).apply(gx);
    let gb = coefficient_matrix(pr, m).apply(gr);
    let n = labels.len();
    let mut s = Samples {
        x: vec![0.0; n],
        r: vec![0.0; n],
        metric: vec![0.0; n],
        axial_rate: vec![0.0; n],
        fx: vec![0.0; n],
        fr: vec![0.0; n],
    };
    for (q, &t) in labels.iter().enumerate() {
        let (c2, s2) = ((2.0 * t).cos(), (2.0 * t).sin());
        // Odd angles (2k+1)t and even angles 2kt (for SinEven, 2(k+1)t).
        let (mut co, mut so) = (t.cos(), t.sin());
        let (mut ce, mut se) = (1.0, 0.0);
        let (mut xv, mut xt, mut rv, mut rt, mut gxv, mut grv) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for k in 0..m {
            let w = (2 * k + 1) as f64;
            xv += a[k] * co;
            xt -= w * a[k] * so;
            rv += b[k] * so;
            rt += w * b[k] * co;
            match symmetry {
                LoadSymmetry::ForeAft => {
                    gxv += ga[k] * co;
                    grv += gb[k] * so;
                }
                LoadSymmetry::Antisymmetric => {
                    gxv += ga[k] * ce;
                    // sin(2(k+1)t) = se·c2 + ce·s2.
                    grv += gb[k] * (se * c2 + ce * s2);
                }
            }
            (co, so) = (co * c2 - so * s2, so * c2 + co * s2);
            (ce, se) = (ce * c2 - se * s2, se * c2 + ce * s2);
        }
        let dl = xt.hypot(rt);
        s.x[q] = xv;
        s.r[q] = rv;
        s.metric[q] = dl;
        s.axial_rate[q] = xt;
        s.fx[q] = gxv * dl;
        s.fr[q] = grv * dl;
    }
    s
}

/// Extends samples of panels 0..=M to all 2M + 1 panels by the fore-aft mirror t → π − t.
fn mirror(half: &Samples, m: usize, n: usize, symmetry: LoadSymmetry) -> Samples {
    let (sx, sr) = symmetry.mirror_signs();
    let mut full = half.clone();
    for p in m + 1..=2 * m {
        let src = 2 * m - p;
        for j in 0..n {
            let q = src * n + (n - 1 - j);
            full.x.push(-half.x[q]);
            full.r.push(half.r[q]);
            full.metric.push(half.metric[q]);
            full.axial_rate.push(half.axial_rate[q]);
            full.fx.push(sx * half.fx[q]);
            full.fr.push(sr * half.fr[q]);
        }
    }
    full
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirrored_samples_equal_direct_series() {
        // Samples on the second half (mirrored) equal the series summed there directly.
        let m = 12;
        let d = Discretization::new(m, 4);
        let t = &d.labels;
        let x: Vec<f64> = t.iter().map(|t| 1.3 * t.cos() + 0.1 * (3.0 * t).cos()).collect();
        let r: Vec<f64> = t.iter().map(|t| 0.8 * t.sin()).collect();
        let gx: Vec<f64> = t.iter().map(|t| (3.0 * t).cos()).collect();
        let gr: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        let full = d.regular_samples([&x, &r, &gx, &gr], LoadSymmetry::ForeAft);
        let all: Vec<f64> = d
            .breaks
            .windows(2)
            .flat_map(|w| d.rule.nodes.iter().map(move |u| w[0] + (w[1] - w[0]) * u))
            .collect();
        let direct = sample(&all, [&x, &r, &gx, &gr], LoadSymmetry::ForeAft);
        for q in 0..all.len() {
            assert!((full.x[q] - direct.x[q]).abs() < 1e-13);
            assert!((full.fx[q] - direct.fx[q]).abs() < 1e-13);
            assert!((full.fr[q] - direct.fr[q]).abs() < 1e-13);
        }
    }
}
