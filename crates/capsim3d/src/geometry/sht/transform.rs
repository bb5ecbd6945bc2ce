//! Forward and backward real spherical-harmonic transforms on a [`Grid`], with spectral
//! derivatives: Legendre matrices per order m (faer) and a real FFT in φ (realfft).

use super::grid::Grid;
use super::legendre::{
    fill_normalized_legendre, legendre_theta_derivatives, triangle_index, triangle_len,
};
use faer::Mat;
use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::sync::Arc;

/// Coefficients of `f(θ, φ) = Σₙ Σₘ₌₀ⁿ P̄ₙᵐ(cos θ) [aₙₘ cos mφ + bₙₘ sin mφ]`, degree ≤ p,
/// in [`triangle_index`] order (`b_{n0}` is kept zero).
#[derive(Debug, Clone, PartialEq)]
pub struct Coefficients {
    /// Degree p.
    pub degree: usize,
    /// aₙₘ.
    pub cos: Vec<f64>,
    /// bₙₘ.
    pub sin: Vec<f64>,
}

impl Coefficients {
    /// All-zero coefficients of degree p.
    pub fn zeros(degree: usize) -> Self {
        let len = triangle_len(degree);
        Coefficients {
            degree,
            cos: vec![0.0; len],
            sin: vec![0.0; len],
        }
    }

    /// The same function at degree `degree`: zero-padded or truncated (the filter of a
    /// dealiased product).
    pub fn resized(&self, degree: usize) -> Self {
        let mut out = Coefficients::zeros(degree);
        let common = triangle_len(degree.min(self.degree));
        out.cos[..common].copy_from_slice(&self.cos[..common]);
        out.sin[..common].copy_from_slice(&self.sin[..common]);
        out
    }

    /// `f(θ, φ)` at any point, by direct summation (O(p²)).
    pub fn evaluate(&self, theta: f64, phi: f64) -> f64 {
        let p = self.degree;
        let mut table = vec![0.0; triangle_len(p)];
        fill_normalized_legendre(p, theta.cos(), theta.sin(), &mut table);
        let mut sum = 0.0;
        for m in 0..=p {
            let (s, c) = (m as f64 * phi).sin_cos();
            for n in m..=p {
                let k = triangle_index(n, m);
                sum += table[k] * (self.cos[k] * c + self.sin[k] * s);
            }
        }
        sum
    }

    /// Squared L² norm over the unit sphere per degree n:
    /// `Σₘ (aₙₘ² + bₙₘ²)·(2π if m = 0 else π)` — the spectrum that shows resolution.
    pub fn degree_spectrum(&self) -> Vec<f64> {
        (0..=self.degree)
            .map(|n| {
                (0..=n)
                    .map(|m| {
                        let k = triangle_index(n, m);
                        let azimuth = if m == 0 { 2.0 } else { 1.0 };
                        azimuth * std::f64::consts::PI * (self.cos[k].powi(2) + self.sin[k].powi(2))
                    })
                    .sum()
            })
            .collect()
    }
}

/// A function and its first and second derivatives in the labels (θ, φ) on the grid.
#[derive(Debug, Clone)]
pub struct GridDerivatives {
    /// f.
    pub value: Vec<f64>,
    /// ∂f/∂θ.
    pub d_theta: Vec<f64>,
    /// ∂f/∂φ.
    pub d_phi: Vec<f64>,
    /// ∂²f/∂θ².
    pub d_theta_theta: Vec<f64>,
    /// ∂²f/∂θ∂φ.
    pub d_theta_phi: Vec<f64>,
    /// ∂²f/∂φ².
    pub d_phi_phi: Vec<f64>,
}

/// The transform plan of degree p: the grid, the Legendre matrices `P̄ₙᵐ(xᵢ)` per order m and
/// their θ-derivatives, and the FFTs in φ.
pub struct SphericalTransform {
    grid: Grid,
    /// Per m: `(p+1) × (p+1−m)` matrices, row i (latitude), column n−m.
    legendre: Vec<Mat<f64>>,
    legendre_d1: Vec<Mat<f64>>,
    legendre_d2: Vec<Mat<f64>>,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
}

impl std::fmt::Debug for SphericalTransform {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "SphericalTransform(degree {})", self.grid.degree)
    }
}

/// The per-order Fourier coefficients of one field at every latitude: `cos[m][i]`, `sin[m][i]`,
/// with `f(θᵢ, φ) = Σₘ cos[m][i] cos mφ + sin[m][i] sin mφ`.
struct Fourier {
    cos: Vec<Vec<f64>>,
    sin: Vec<Vec<f64>>,
}

impl SphericalTransform {
    /// The plan of degree `p ≥ 1`.
    pub fn new(degree: usize) -> Self {
        let grid = Grid::new(degree.max(1));
        let p = grid.degree;
        let (mut legendre, mut legendre_d1, mut legendre_d2) = (vec![], vec![], vec![]);
        let tables: Vec<_> = (0..grid.n_theta())
            .map(|i| {
                let (x, s) = (grid.cos_theta[i], grid.sin_theta[i]);
                let values = super::legendre::normalized_legendre(p, x, s);
                let (d1, d2) = legendre_theta_derivatives(p, x, s, &values);
                (values, d1, d2)
            })
            .collect();
        for m in 0..=p {
            let build = |which: usize| {
                Mat::from_fn(grid.n_theta(), p + 1 - m, |i, col| {
                    let k = triangle_index(m + col, m);
                    match which {
                        0 => tables[i].0[k],
                        1 => tables[i].1[k],
                        _ => tables[i].2[k],
                    }
                })
            };
            legendre.push(build(0));
            legendre_d1.push(build(1));
            legendre_d2.push(build(2));
        }
        let mut planner = RealFftPlanner::<f64>::new();
        let forward = planner.plan_fft_forward(grid.n_phi());
        let inverse = planner.plan_fft_inverse(grid.n_phi());
        SphericalTransform {
            grid,
            legendre,
            legendre_d1,
            legendre_d2,
            forward,
            inverse,
        }
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Degree p.
    pub fn degree(&self) -> usize {
        self.grid.degree
    }

    /// Coefficients of the degree-p expansion from grid values (row-major, [`Grid`]): exact for
    /// a band-limited f of degree ≤ p (Gauss–Legendre in x, the trapezoidal rule in φ);
    /// otherwise the discrete projection, aliasing included.
    pub fn analyse(&self, values: &[f64]) -> Coefficients {
        assert_eq!(
            values.len(),
            self.grid.len(),
            "grid values of the wrong length"
        );
        let p = self.degree();
        let fourier = self.fourier_analysis(values);
        let mut out = Coefficients::zeros(p);
        for m in 0..=p {
            let rhs = Mat::from_fn(self.grid.n_theta(), 2, |i, c| {
                let f = if c == 0 {
                    fourier.cos[m][i]
                } else {
                    fourier.sin[m][i]
                };
                f * self.grid.weights[i]
            });
            let coefficients = self.legendre[m].transpose() * &rhs;
            for col in 0..p + 1 - m {
                let k = triangle_index(m + col, m);
                out.cos[k] = coefficients[(col, 0)];
                out.sin[k] = if m == 0 { 0.0 } else { coefficients[(col, 1)] };
            }
        }
        out
    }

    /// Grid values of an expansion (of degree ≤ p; higher degrees are dropped).
    pub fn synthesise(&self, coefficients: &Coefficients) -> Vec<f64> {
        let fourier = self.legendre_synthesis(&self.legendre, &coefficients.resized(self.degree()));
        self.fourier_synthesis(&fourier, 0)
    }

    /// f and its first and second derivatives in θ and φ on the grid, spectrally.
    pub fn derivatives(&self, coefficients: &Coefficients) -> GridDerivatives {
        let c = coefficients.resized(self.degree());
        let plain = self.legendre_synthesis(&self.legendre, &c);
        let d1 = self.legendre_synthesis(&self.legendre_d1, &c);
        let d2 = self.legendre_synthesis(&self.legendre_d2, &c);
        GridDerivatives {
            value: self.fourier_synthesis(&plain, 0),
            d_phi: self.fourier_synthesis(&plain, 1),
            d_phi_phi: self.fourier_synthesis(&plain, 2),
            d_theta: self.fourier_synthesis(&d1, 0),
            d_theta_phi: self.fourier_synthesis(&d1, 1),
            d_theta_theta: self.fourier_synthesis(&d2, 0),
        }
    }

    /// Grid points of a vector field given by three expansions.
    pub fn synthesise_many(
        &self,
        components: &[Coefficients; 3],
    ) -> Vec<crate::geometry::vector::Vec3> {
        let [x, y, z] = components.each_ref().map(|c| self.synthesise(c));
        (0..x.len()).map(|k| [x[k], y[k], z[k]]).collect()
    }

    /// Integral over the unit sphere of grid values: `∫ f dS`.
    pub fn integrate(&self, values: &[f64]) -> f64 {
        let n_phi = self.grid.n_phi();
        (0..self.grid.n_theta())
            .map(|i| {
                self.grid.sphere_weight(i) * values[i * n_phi..(i + 1) * n_phi].iter().sum::<f64>()
            })
            .sum()
    }

    fn fourier_analysis(&self, values: &[f64]) -> Fourier {
        let (n_theta, n_phi, p) = (self.grid.n_theta(), self.grid.n_phi(), self.degree());
        let mut cos = vec![vec![0.0; n_theta]; p + 1];
        let mut sin = vec![vec![0.0; n_theta]; p + 1];
        let mut row = vec![0.0; n_phi];
        let mut spectrum = self.forward.make_output_vec();
        for i in 0..n_theta {
            row.copy_from_slice(&values[i * n_phi..(i + 1) * n_phi]);
            self.forward
                .process(&mut row, &mut spectrum)
                .expect("FFT buffers sized by the plan");
            for m in 0..=p {
                let scale = if m == 0 { 1.0 } else { 2.0 } / n_phi as f64;
                cos[m][i] = scale * spectrum[m].re;
                sin[m][i] = -scale * spectrum[m].im;
            }
        }
        Fourier { cos, sin }
    }

    fn legendre_synthesis(&self, matrices: &[Mat<f64>], c: &Coefficients) -> Fourier {
        let p = self.degree();
        let n_theta = self.grid.n_theta();
        let mut cos = Vec::with_capacity(p + 1);
        let mut sin = Vec::with_capacity(p + 1);
        for (m, matrix) in matrices.iter().enumerate() {
            let block = Mat::from_fn(p + 1 - m, 2, |col, which| {
                let k = triangle_index(m + col, m);
                if which == 0 {
                    c.cos[k]
                } else {
                    c.sin[k]
                }
            });
            let values = matrix * &block;
            cos.push((0..n_theta).map(|i| values[(i, 0)]).collect());
            sin.push((0..n_theta).map(|i| values[(i, 1)]).collect());
        }
        Fourier { cos, sin }
    }

    /// Grid values of the `phi_order`-th φ-derivative of the field with these Fourier
    /// coefficients: `∂φ (a cos mφ + b sin mφ) = m b cos mφ − m a sin mφ`.
    fn fourier_synthesis(&self, fourier: &Fourier, phi_order: u32) -> Vec<f64> {
        let (n_theta, n_phi, p) = (self.grid.n_theta(), self.grid.n_phi(), self.degree());
        let mut out = vec![0.0; self.grid.len()];
        let mut spectrum = self.inverse.make_input_vec();
        for i in 0..n_theta {
            spectrum
                .iter_mut()
                .for_each(|z| *z = Complex::new(0.0, 0.0));
            for m in 0..=p {
                let (mut a, mut b) = (fourier.cos[m][i], fourier.sin[m][i]);
                let mf = m as f64;
                for _ in 0..phi_order {
                    (a, b) = (mf * b, -mf * a);
                }
                let half = if m == 0 { 1.0 } else { 0.5 };
                spectrum[m] = Complex::new(half * a, if m == 0 { 0.0 } else { -half * b });
            }
            self.inverse
                .process(&mut spectrum, &mut out[i * n_phi..(i + 1) * n_phi])
                .expect("FFT buffers sized by the plan");
        }
        out
    }
}
