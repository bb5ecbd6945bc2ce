//! The single-layer potential `(1/8π) ∫ G(x₀, y)·f(y) dA(y)`, `G = I/r + r r/r³`,
//! `r = x₀ − y`, at every grid point of the surface, with spectrally accurate singular
//! quadrature by rotation (Graham & Sloan 2002; Veerapaneni et al. 2011, §3.2).
//!
//! For a target at the label `ŷ₀` on the unit sphere, the integral over the surface is one
//! over the sphere, `∫ G·f J dS(ŷ)` (J the area ratio), written as `∫ H(ŷ)/|ŷ − ŷ₀| dS` with
//! `H = G·f J |ŷ − ŷ₀|` bounded. In a frame turned so that `ŷ₀` is the north pole,
//! `1/|ŷ − ẑ| = Σₙ Pₙ(cos θ')`, so that the rule on the turned grid of degree q,
//!
//! `∫ H/|ŷ − ẑ| dS ≈ Σₐ Σ_b wₐ (2π/(2q+2)) [Σₙ₌₀^q Pₙ(xₐ)] H(θ'ₐ, φ'_b)`,
//!
//! is exact for H of degree ≤ q and converges superalgebraically for the smooth-but-for-the-
//! direction H of a smooth surface. The turned grid's points are found in the labels, where
//! the surface X and the density g = fJ are degree-p expansions: for all targets of one
//! latitude θ₀ the turned points differ only by a shift of φ, so the expansions' values at
//! the turned points of all 2p+2 targets of that latitude come from one real FFT per point.
//! Cost O(p²·q²·p) per evaluation (O(p⁵) at q = p), parallel over the latitudes.

use crate::geometry::sht::{
    fill_normalized_legendre, triangle_index, triangle_len, Coefficients, Grid, SphericalTransform,
};
use crate::geometry::surface::Surface;
use crate::geometry::vector::Vec3;
use capsim_core::quadrature::GaussRule;
use rayon::prelude::*;
use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner};
use std::f64::consts::PI;
use std::sync::Arc;

/// The rotated quadrature of degree q for the targets of a degree-p grid.
pub struct SingleLayer {
    transform: SphericalTransform,
    quadrature_degree: usize,
    /// Turned grid of the target latitude i (at φ₀ = 0): per point the labels (cos θ, sin θ, φ).
    turned: Vec<Vec<[f64; 3]>>,
    /// The weight of each turned point, latitude-major: `wₐ (2π/n'_φ) Σₙ Pₙ(xₐ) · 2 sin(θ'ₐ/2)`.
    weights: Vec<f64>,
    inverse: Arc<dyn ComplexToReal<f64>>,
}

impl std::fmt::Debug for SingleLayer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "SingleLayer(degree {}, quadrature {})",
            self.transform.degree(),
            self.quadrature_degree()
        )
    }
}

impl SingleLayer {
    /// The operator for surfaces of degree p, with the turned rule of degree `q ≥ p`.
    pub fn new(degree: usize, quadrature_degree: usize) -> Self {
        let transform = SphericalTransform::new(degree);
        let q = quadrature_degree.max(degree);
        let rule = GaussRule::new(q + 1);
        let n_phi_turned = 2 * q + 2;
        let mut weights = Vec::with_capacity(rule.len() * n_phi_turned);
        let mut turned_local = Vec::with_capacity(weights.capacity());
        for (u, w) in rule.nodes.iter().zip(&rule.weights) {
            let x = 1.0 - 2.0 * u;
            let legendre_sum = legendre_sum(q, x);
            let distance = (2.0 * (1.0 - x)).sqrt();
            let weight = 2.0 * w * 2.0 * PI / n_phi_turned as f64 * legendre_sum * distance;
            let s = (1.0 - x * x).sqrt();
            for b in 0..n_phi_turned {
                let phi = 2.0 * PI * b as f64 / n_phi_turned as f64;
                weights.push(weight);
                turned_local.push([s * phi.cos(), s * phi.sin(), x]);
            }
        }
        let grid = transform.grid();
        let turned = (0..grid.n_theta())
            .map(|i| {
                let (c0, s0) = (grid.cos_theta[i], grid.sin_theta[i]);
                turned_local
                    .iter()
                    .map(|&[x, y, z]| {
                        // R_y(θ₀): the north pole to (sin θ₀, 0, cos θ₀).
                        let (xr, yr, zr) = (c0 * x + s0 * z, y, -s0 * x + c0 * z);
                        let zr = zr.clamp(-1.0, 1.0);
                        [zr, (xr * xr + yr * yr).sqrt(), yr.atan2(xr)]
                    })
                    .collect()
            })
            .collect();
        let inverse = RealFftPlanner::<f64>::new().plan_fft_inverse(grid.n_phi());
        SingleLayer {
            transform,
            quadrature_degree: q,
            turned,
            weights,
            inverse,
        }
    }

    /// Degree p of the surfaces and of the target grid.
    pub fn degree(&self) -> usize {
        self.transform.degree()
    }

    /// Degree q of the turned rule.
    pub fn quadrature_degree(&self) -> usize {
        self.quadrature_degree
    }

    /// The target grid.
    pub fn grid(&self) -> &Grid {
        self.transform.grid()
    }

    /// The transform of degree p.
    pub fn transform(&self) -> &SphericalTransform {
        &self.transform
    }

    /// `(1/8π) ∫ G(X(ŷ₀), y)·f(y) dA(y)` at every grid point ŷ₀ of degree p, for the density f
    /// given at the grid points (row-major).
    pub fn velocity(&self, surface: &Surface, density: &[Vec3]) -> Vec<Vec3> {
        let geometry = surface.geometry(&self.transform);
        let sphere_density = [0, 1, 2].map(|c| {
            let values: Vec<f64> = density
                .iter()
                .zip(&geometry.points)
                .map(|(f, g)| f[c] * g.area_ratio)
                .collect();
            self.transform.analyse(&values)
        });
        self.velocity_of_sphere_density(surface, &sphere_density)
    }

    /// The same from the density per unit area of the labels' sphere, `g = f J`, as
    /// expansions (of degree p; higher degrees are dropped).
    pub fn velocity_of_sphere_density(
        &self,
        surface: &Surface,
        density: &[Coefficients; 3],
    ) -> Vec<Vec3> {
        let p = self.degree();
        let expansions: Vec<Coefficients> = surface
            .position
            .iter()
            .chain(density)
            .map(|c| c.resized(p))
            .collect();
        let fields: Vec<[f64; 12]> = (0..triangle_len(p))
            .map(|k| {
                let mut packed = [0.0; 12];
                for (f, e) in expansions.iter().enumerate() {
                    packed[2 * f] = e.cos[k];
                    packed[2 * f + 1] = e.sin[k];
                }
                packed
            })
            .collect();
        let targets = self.transform.synthesise_many(&surface.position);
        let n_phi = self.grid().n_phi();
        let rows: Vec<Vec<Vec3>> = (0..self.grid().n_theta())
            .into_par_iter()
            .map(|i| self.latitude(i, &fields, &targets[i * n_phi..(i + 1) * n_phi]))
            .collect();
        rows.concat()
    }

    /// The velocities at the targets of latitude i (all longitudes). `fields` holds, per
    /// (n, m) in triangle order, the cos and sin coefficients of x, y, z, g_x, g_y, g_z.
    fn latitude(&self, i: usize, fields: &[[f64; 12]], targets: &[Vec3]) -> Vec<Vec3> {
        let p = self.degree();
        let n_phi = targets.len();
        let mut table = vec![0.0; triangle_len(p)];
        let mut spectra = vec![self.inverse.make_input_vec(); 6];
        let mut values = vec![vec![0.0; n_phi]; 6];
        let mut velocity = vec![[0.0; 3]; n_phi];
        for (&[x, s, phi], &weight) in self.turned[i].iter().zip(&self.weights) {
            fill_normalized_legendre(p, x, s, &mut table);
            let (sin_1, cos_1) = phi.sin_cos();
            let (mut cos_m, mut sin_m) = (1.0, 0.0);
            for m in 0..=p {
                // Cₘ, Sₘ of the six fields at this point: Σₙ P̄ₙᵐ (aₙₘ, bₙₘ).
                let mut sums = [0.0; 12];
                for n in m..=p {
                    let k = triangle_index(n, m);
                    let (t, f) = (table[k], &fields[k]);
                    for (acc, c) in sums.iter_mut().zip(f) {
                        *acc += t * c;
                    }
                }
                // Σₘ Cₘ cos m(φ + φ₀) + Sₘ sin m(φ + φ₀) = Σₘ αₘ cos mφ₀ + βₘ sin mφ₀.
                for (field, spectrum) in spectra.iter_mut().enumerate() {
                    let (cm, sm) = (sums[2 * field], sums[2 * field + 1]);
                    let alpha = cm * cos_m + sm * sin_m;
                    let beta = sm * cos_m - cm * sin_m;
                    spectrum[m] = if m == 0 {
                        Complex::new(alpha, 0.0)
                    } else {
                        Complex::new(0.5 * alpha, -0.5 * beta)
                    };
                }
                (cos_m, sin_m) = (cos_m * cos_1 - sin_m * sin_1, sin_m * cos_1 + cos_m * sin_1);
            }
            for (spectrum, out) in spectra.iter_mut().zip(values.iter_mut()) {
                spectrum[p + 1..]
                    .iter_mut()
                    .for_each(|z| *z = Complex::new(0.0, 0.0));
                self.inverse
                    .process(spectrum, out)
                    .expect("FFT buffers sized by the plan");
            }
            for (k, (target, u)) in targets.iter().zip(velocity.iter_mut()).enumerate() {
                let r = [
                    target[0] - values[0][k],
                    target[1] - values[1][k],
                    target[2] - values[2][k],
                ];
                let g = [values[3][k], values[4][k], values[5][k]];
                let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                let inv = 1.0 / r2.sqrt();
                let projection = (r[0] * g[0] + r[1] * g[1] + r[2] * g[2]) * inv * inv;
                let scale = weight * inv / (8.0 * PI);
                for c in 0..3 {
                    u[c] += scale * (g[c] + projection * r[c]);
                }
            }
        }
        velocity
    }
}

/// `Σₙ₌₀^q Pₙ(x)`.
fn legendre_sum(q: usize, x: f64) -> f64 {
    let (mut previous, mut current, mut sum) = (1.0, x, 1.0);
    if q == 0 {
        return sum;
    }
    sum += current;
    for n in 2..=q {
        let nf = n as f64;
        let next = ((2.0 * nf - 1.0) * x * current - (nf - 1.0) * previous) / nf;
        sum += next;
        previous = current;
        current = next;
    }
    sum
}
