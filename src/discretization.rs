//! The discretisation of the meridian: material labels, panels and quadrature points, and the
//! precomputed spectral matrices that map nodal values to derivatives and to quadrature points.
//!
//! Panels: the full meridian `t ∈ [0, π]` is cut at the 2M nodes (M on each half, the second
//! half mirrored by fore-aft symmetry) into 2M + 1 panels, each carrying an n-point
//! Gauss–Legendre rule. The target at node i owns the two panels that end at it, where the
//! logarithmic singularity is integrated by product integration ([`crate::quadrature`]).

use crate::quadrature::GaussRule;
use crate::spectral::{evaluation_matrix, node_labels, Matrix, Parity};
use std::f64::consts::PI;

/// Default Gauss points per panel.
pub const DEFAULT_GAUSS_POINTS: usize = 8;

/// Spectral operators and the quadrature layout for M material points.
#[derive(Debug, Clone)]
pub struct Discretization {
    /// Number of material points on the quarter meridian.
    pub nodes: usize,
    /// Their labels t_j.
    pub labels: Vec<f64>,
    /// The per-panel Gauss rule.
    pub rule: GaussRule,
    /// The finer rule used on the two panels that touch the target. Each such panel is halved:
    /// the half at the target takes the product rule (log correction), the other half plain
    /// Gauss. Twice the points, and the halving, because the product rule is exact only to
    /// degree n − 1 and, for a target near the axis, the split parts of the kernel are singular
    /// at the pole and at the target's mirror image, a panel length away.
    pub singular_rule: GaussRule,
    /// Panel breakpoints on [0, π] (2M + 2 values).
    pub breaks: Vec<f64>,
    /// Labels of all quadrature points, panel by panel.
    pub quad_labels: Vec<f64>,
    /// Quadrature weights (panel length × Gauss weight).
    pub quad_weights: Vec<f64>,
    /// Labels of the singular-rule points, panel by panel, left half then right half.
    pub singular_labels: Vec<f64>,
    /// Node → node derivative matrices: (class, order) → matrix.
    d_cos_odd: [Matrix; 2],
    d_sin_odd: [Matrix; 2],
    d_cos_even: Matrix,
    /// Node → quadrature-point matrices (value, first derivative) for the two position classes.
    q_cos_odd: [Matrix; 2],
    q_sin_odd: [Matrix; 2],
    /// The same at the singular-rule points.
    s_cos_odd: [Matrix; 2],
    s_sin_odd: [Matrix; 2],
    /// Node → (pole, equator) values of an even scalar.
    ends_cos_even: Matrix,
    /// Node → (pole, equator) values of x (CosOdd) and r (SinOdd).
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
        let mut quad_labels = Vec::with_capacity((breaks.len() - 1) * gauss_points);
        let mut quad_weights = Vec::with_capacity(quad_labels.capacity());
        for w in breaks.windows(2) {
            let h = w[1] - w[0];
            for j in 0..rule.len() {
                quad_labels.push(w[0] + h * rule.nodes[j]);
                quad_weights.push(h * rule.weights[j]);
            }
        }
        let singular_labels: Vec<f64> = breaks
            .windows(2)
            .flat_map(|w| {
                let half = 0.5 * (w[1] - w[0]);
                let rule = &singular_rule;
                (0..2).flat_map(move |side| {
                    let start = w[0] + side as f64 * half;
                    rule.nodes.iter().map(move |u| start + half * u)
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
            q_cos_odd: [
                e(Parity::CosOdd, &quad_labels, 0),
                e(Parity::CosOdd, &quad_labels, 1),
            ],
            q_sin_odd: [
                e(Parity::SinOdd, &quad_labels, 0),
                e(Parity::SinOdd, &quad_labels, 1),
            ],
            s_cos_odd: [
                e(Parity::CosOdd, &singular_labels, 0),
                e(Parity::CosOdd, &singular_labels, 1),
            ],
            s_sin_odd: [
                e(Parity::SinOdd, &singular_labels, 0),
                e(Parity::SinOdd, &singular_labels, 1),
            ],
            ends_cos_even: e(Parity::CosEven, &ends, 0),
            ends_cos_odd: e(Parity::CosOdd, &ends, 0),
            ends_sin_odd: e(Parity::SinOdd, &ends, 0),
            labels,
            rule,
            singular_rule,
            singular_labels,
            breaks,
            quad_labels,
            quad_weights,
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

    /// Values and label derivatives at the quadrature points of an axial-class field.
    pub fn axial_at_quadrature(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.q_cos_odd[0].apply(x), self.q_cos_odd[1].apply(x))
    }

    /// Values and label derivatives at the quadrature points of a radial-class field.
    pub fn radial_at_quadrature(&self, r: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.q_sin_odd[0].apply(r), self.q_sin_odd[1].apply(r))
    }

    /// Values and label derivatives at the singular-rule points of an axial-class field.
    pub fn axial_at_singular_points(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.s_cos_odd[0].apply(x), self.s_cos_odd[1].apply(x))
    }

    /// Values and label derivatives at the singular-rule points of a radial-class field.
    pub fn radial_at_singular_points(&self, r: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.s_sin_odd[0].apply(r), self.s_sin_odd[1].apply(r))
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
}
