//! Trigonometric interpolation on the whole meridian, without the fore-aft symmetry: a capsule
//! in a tube, whose front and rear differ.
//!
//! The label τ ∈ [0, π] runs from the front pole (τ = 0, the largest x) to the rear pole; the N
//! material points sit at `τ_j = (j + ½)π/N`. The axial position and every scalar (stretches,
//! tensions, the axial load) are expanded in `cos(kτ)`, k = 0..N−1, the radius and the radial
//! load in `sin(kτ)`, k = 1..N (the axis symmetry built in). With t = τ/2 these are the
//! quarter meridian's [`Parity::CosEven`] and [`Parity::SinEven`] classes on N nodes, whose
//! matrices [`crate::bim::spectral`] builds; derivatives in τ are half those in t.

use crate::bim::spectral::{coefficient_matrix, evaluation_matrix, Matrix, Parity};
use std::f64::consts::PI;

/// The label derivatives at the nodes that the meridian's geometry and mechanics need, for
/// either discretisation of the meridian.
pub trait LabelDerivatives {
    /// First and second label derivatives of the axial position.
    fn axial_derivatives(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>);
    /// First and second label derivatives of the radius.
    fn radial_derivatives(&self, r: &[f64]) -> (Vec<f64>, Vec<f64>);
    /// Label derivative of a scalar (even about the axis: a tension, a stretch).
    fn scalar_derivative(&self, f: &[f64]) -> Vec<f64>;
}

/// Spectral operators of the whole meridian on N material points.
#[derive(Debug, Clone)]
pub struct FullMeridian {
    labels: Vec<f64>,
    cos_coefficients: Matrix,
    sin_coefficients: Matrix,
    d_cos: [Matrix; 2],
    d_sin: [Matrix; 2],
}

impl FullMeridian {
    /// The operators on N ≥ 2 points.
    pub fn new(n: usize) -> Self {
        let labels: Vec<f64> = (0..n).map(|j| (j as f64 + 0.5) * PI / n as f64).collect();
        let half: Vec<f64> = labels.iter().map(|t| 0.5 * t).collect();
        let scaled = |p: Parity, d: usize| {
            let m = evaluation_matrix(p, n, &half, d);
            let f = 0.5f64.powi(d as i32);
            let (rows, cols) = m.shape();
            Matrix::from_data(
                rows,
                cols,
                m.into_data().into_iter().map(|v| v * f).collect(),
            )
        };
        FullMeridian {
            cos_coefficients: coefficient_matrix(Parity::CosEven, n),
            sin_coefficients: coefficient_matrix(Parity::SinEven, n),
            d_cos: [scaled(Parity::CosEven, 1), scaled(Parity::CosEven, 2)],
            d_sin: [scaled(Parity::SinEven, 1), scaled(Parity::SinEven, 2)],
            labels,
        }
    }

    /// Number of material points N.
    pub fn nodes(&self) -> usize {
        self.labels.len()
    }

    /// The labels τ_j.
    pub fn labels(&self) -> &[f64] {
        &self.labels
    }

    /// The coefficients `a_k` of `Σ a_k cos(kτ)` through nodal values.
    pub fn cos_series(&self, values: &[f64]) -> Vec<f64> {
        self.cos_coefficients.apply(values)
    }

    /// The coefficients `b_k` of `Σ b_k sin(kτ)`, k = 1..N, through nodal values.
    pub fn sin_series(&self, values: &[f64]) -> Vec<f64> {
        self.sin_coefficients.apply(values)
    }

    /// The bases of the two classes at τ into `e` (2N values): `cos kτ`, k = 0..N−1, then
    /// `sin kτ`, k = 1..N (the series of an axial and a radial component).
    pub fn basis(&self, tau: f64, e: &mut [f64]) {
        let n = self.nodes();
        let (s1, c1) = tau.sin_cos();
        let (mut c, mut s) = (1.0, 0.0);
        for k in 0..=n {
            if k < n {
                e[k] = c;
            }
            if k > 0 {
                e[n + k - 1] = s;
            }
            (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
        }
    }

    /// Rows on the coefficients of the two classes ([`FullMeridian::basis`]'s order) as rows
    /// on the nodal values `[v_x; v_r]`: the rows times the coefficient matrices.
    pub fn nodal_rows(&self, rows: &faer::Mat<f64>) -> faer::Mat<f64> {
        let n = self.nodes();
        let mut out = faer::Mat::<f64>::zeros(rows.nrows(), 2 * n);
        for (half, matrix) in [&self.cos_coefficients, &self.sin_coefficients]
            .into_iter()
            .enumerate()
        {
            let c = faer::Mat::<f64>::from_fn(n, n, |k, j| matrix.get(k, j));
            let product = rows.subcols(half * n, n) * &c;
            out.subcols_mut(half * n, n).copy_from(&product);
        }
        out
    }
}

/// `(Σ a_k cos kτ, d/dτ)` of a cosine series, by the recurrence of cos kτ and sin kτ.
pub fn cos_sum(a: &[f64], tau: f64) -> (f64, f64) {
    let (s1, c1) = tau.sin_cos();
    let (mut c, mut s) = (1.0, 0.0);
    let (mut value, mut slope) = (0.0, 0.0);
    for (k, ak) in a.iter().enumerate() {
        value += ak * c;
        slope -= ak * k as f64 * s;
        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
    }
    (value, slope)
}

/// `(Σ b_k sin kτ, d/dτ)` of a sine series whose entry k − 1 multiplies sin kτ.
pub fn sin_sum(b: &[f64], tau: f64) -> (f64, f64) {
    let (s1, c1) = tau.sin_cos();
    let (mut c, mut s) = (c1, s1);
    let (mut value, mut slope) = (0.0, 0.0);
    for (i, bk) in b.iter().enumerate() {
        let k = (i + 1) as f64;
        value += bk * s;
        slope += bk * k * c;
        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
    }
    (value, slope)
}

impl LabelDerivatives for FullMeridian {
    fn axial_derivatives(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.d_cos[0].apply(x), self.d_cos[1].apply(x))
    }
    fn radial_derivatives(&self, r: &[f64]) -> (Vec<f64>, Vec<f64>) {
        (self.d_sin[0].apply(r), self.d_sin[1].apply(r))
    }
    fn scalar_derivative(&self, f: &[f64]) -> Vec<f64> {
        self.d_cos[0].apply(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differentiates_an_asymmetric_meridian() {
        // x = cos τ + 0.1 cos 2τ, r = sin τ + 0.2 sin 2τ: exact in the bases at N ≥ 3.
        let d = FullMeridian::new(8);
        let x: Vec<f64> = d
            .labels()
            .iter()
            .map(|t| t.cos() + 0.1 * (2.0 * t).cos())
            .collect();
        let r: Vec<f64> = d
            .labels()
            .iter()
            .map(|t| t.sin() + 0.2 * (2.0 * t).sin())
            .collect();
        let (xt, xtt) = d.axial_derivatives(&x);
        let (rt, _) = d.radial_derivatives(&r);
        for (j, t) in d.labels().iter().enumerate() {
            assert!((xt[j] + t.sin() + 0.2 * (2.0 * t).sin()).abs() < 1e-13);
            assert!((xtt[j] + t.cos() + 0.4 * (2.0 * t).cos()).abs() < 1e-12);
            assert!((rt[j] - t.cos() - 0.4 * (2.0 * t).cos()).abs() < 1e-13);
        }
        let (a, b) = (d.cos_series(&x), d.sin_series(&r));
        let (v, s) = cos_sum(&a, 0.3);
        assert!((v - 0.3f64.cos() - 0.1 * 0.6f64.cos()).abs() < 1e-14);
        assert!((s + 0.3f64.sin() + 0.2 * 0.6f64.sin()).abs() < 1e-13);
        let (v, s) = sin_sum(&b, 2.9);
        assert!((v - 2.9f64.sin() - 0.2 * 5.8f64.sin()).abs() < 1e-14);
        assert!((s - 2.9f64.cos() - 0.4 * 5.8f64.cos()).abs() < 1e-13);
    }

    #[test]
    fn a_basis_row_on_nodal_values_interpolates() {
        // The row of the evaluation at τ = 0.7 as a nodal row reproduces x(0.7) and r(0.7).
        let d = FullMeridian::new(8);
        let tau = 0.7;
        let mut e = vec![0.0; 16];
        d.basis(tau, &mut e);
        let row = d.nodal_rows(&faer::Mat::from_fn(1, 16, |_, k| e[k]));
        let row: Vec<f64> = (0..16).map(|k| row[(0, k)]).collect();
        let x: Vec<f64> = d.labels().iter().map(|t| (2.0 * t).cos()).collect();
        let r: Vec<f64> = d.labels().iter().map(|t| (3.0 * t).sin()).collect();
        let ex: f64 = row[..8].iter().zip(&x).map(|(a, b)| a * b).sum();
        let er: f64 = row[8..].iter().zip(&r).map(|(a, b)| a * b).sum();
        assert!((ex - (2.0 * tau).cos()).abs() < 1e-13);
        assert!((er - (3.0 * tau).sin()).abs() < 1e-13);
    }
}
