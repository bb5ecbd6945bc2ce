//! The Gauss–Legendre (θ) × uniform (φ) grid of a degree-p expansion.

use capsim_core::quadrature::GaussRule;
use std::f64::consts::PI;

/// Grid of `p+1` Gauss–Legendre latitudes (in `x = cos θ`, θ increasing from the north pole)
/// and `2p+2` equispaced longitudes `φⱼ = 2πj/(2p+2)`. Values on it are stored row-major,
/// `index = i·n_phi + j`. The rule `Σᵢⱼ wᵢ (2π/n_phi) f(θᵢ, φⱼ)` integrates every spherical
/// harmonic of degree ≤ 2p+1 exactly over the unit sphere.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Degree p of the expansions that live on the grid.
    pub degree: usize,
    /// `cos θᵢ`, decreasing.
    pub cos_theta: Vec<f64>,
    /// `sin θᵢ > 0`.
    pub sin_theta: Vec<f64>,
    /// θᵢ in (0, π), increasing.
    pub theta: Vec<f64>,
    /// Gauss–Legendre weights in x on [−1, 1] (summing to 2).
    pub weights: Vec<f64>,
    /// Longitudes φⱼ.
    pub phi: Vec<f64>,
}

impl Grid {
    /// The grid of degree `p`.
    pub fn new(degree: usize) -> Self {
        let rule = GaussRule::new(degree + 1);
        let cos_theta: Vec<f64> = rule.nodes.iter().map(|u| 1.0 - 2.0 * u).collect();
        let sin_theta = cos_theta.iter().map(|x| (1.0 - x * x).sqrt()).collect();
        let theta = cos_theta.iter().map(|x| x.acos()).collect();
        let weights = rule.weights.iter().map(|w| 2.0 * w).collect();
        let n_phi = 2 * degree + 2;
        let phi = (0..n_phi)
            .map(|j| 2.0 * PI * j as f64 / n_phi as f64)
            .collect();
        Grid {
            degree,
            cos_theta,
            sin_theta,
            theta,
            weights,
            phi,
        }
    }

    /// Number of latitudes, p+1.
    pub fn n_theta(&self) -> usize {
        self.cos_theta.len()
    }

    /// Number of longitudes, 2p+2.
    pub fn n_phi(&self) -> usize {
        self.phi.len()
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.n_theta() * self.n_phi()
    }

    /// Never true (a grid has at least 1 × 2 points).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The point `(θᵢ, φⱼ)` of a flat index.
    pub fn angles(&self, index: usize) -> (f64, f64) {
        let (i, j) = (index / self.n_phi(), index % self.n_phi());
        (self.theta[i], self.phi[j])
    }

    /// Quadrature weight of grid point `(i, j)` on the unit sphere, `wᵢ · 2π/n_phi`:
    /// `∫ f dS ≈ Σ weight·f`. Multiply by the area ratio `J = |X_θ × X_φ|/sin θ` for a surface.
    pub fn sphere_weight(&self, i: usize) -> f64 {
        self.weights[i] * 2.0 * PI / self.n_phi() as f64
    }

    /// Values of `f(θ, φ)` at every grid point, row-major.
    pub fn sample(&self, f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
        (0..self.len())
            .map(|k| {
                let (t, p) = self.angles(k);
                f(t, p)
            })
            .collect()
    }
}
