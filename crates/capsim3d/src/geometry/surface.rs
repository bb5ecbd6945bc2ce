//! A closed surface as a map of the unit sphere, `X(θ, φ)`, expanded in real spherical
//! harmonics, and its differential geometry on a grid.
//!
//! Conventions: the labels (θ, φ) are those of the reference sphere; `X_θ × X_φ` points out of
//! a surface that the map does not turn inside out; the normal n is outward; the mean curvature
//! `H = (κ₁ + κ₂)/2` is positive on a sphere (`H = 1/R`), the Gaussian curvature `K = κ₁κ₂`.

use crate::geometry::sht::{Coefficients, SphericalTransform};
use crate::geometry::vector::{cross, dot, mat_vec, norm, scale, Vec3};

/// The three Cartesian components of `X(θ, φ)`, each an expansion of degree p.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Coefficients of x, y and z.
    pub position: [Coefficients; 3],
}

impl Surface {
    /// The surface through the points `X(θᵢ, φⱼ)` of the transform's grid (row-major).
    pub fn from_grid(transform: &SphericalTransform, points: &[Vec3]) -> Self {
        let component =
            |c: usize| transform.analyse(&points.iter().map(|x| x[c]).collect::<Vec<_>>());
        Surface {
            position: [component(0), component(1), component(2)],
        }
    }

    /// The ellipsoid `(x/a)² + (y/b)² + (z/c)² = 1` labelled by `X = (a sinθ cosφ, b sinθ sinφ,
    /// c cosθ)`, turned by the rotation matrix `rotation` (row-major) about the origin. The map is
    /// of degree 1, so it is exact at every degree.
    pub fn ellipsoid(
        transform: &SphericalTransform,
        semi_axes: Vec3,
        rotation: &[[f64; 3]; 3],
    ) -> Self {
        let grid = transform.grid();
        let points: Vec<Vec3> = (0..grid.len())
            .map(|k| {
                let (t, p) = grid.angles(k);
                let local = [
                    semi_axes[0] * t.sin() * p.cos(),
                    semi_axes[1] * t.sin() * p.sin(),
                    semi_axes[2] * t.cos(),
                ];
                mat_vec(rotation, local)
            })
            .collect();
        Surface::from_grid(transform, &points)
    }

    /// The sphere of radius `radius` about the origin, labelled by its own (θ, φ).
    pub fn sphere(transform: &SphericalTransform, radius: f64) -> Self {
        Surface::ellipsoid(transform, [radius; 3], &IDENTITY)
    }

    /// The point `X(θ, φ)` of any label (direct summation, O(p²)).
    pub fn point(&self, theta: f64, phi: f64) -> Vec3 {
        self.position.each_ref().map(|c| c.evaluate(theta, phi))
    }

    /// The same surface at another degree (zero-padded or truncated).
    pub fn resized(&self, degree: usize) -> Surface {
        Surface {
            position: self.position.each_ref().map(|c| c.resized(degree)),
        }
    }

    /// Degree p of the expansion.
    pub fn degree(&self) -> usize {
        self.position[0].degree
    }

    /// The derivative along `rate` of the quadrature's volume
    /// `V(X) = (1/3) Σₖ wₖ X·(X_θ × X_φ) / sin θₖ` (`Geometry::volume`): exact for the quadrature,
    /// `(1/3) Σₖ wₖ [Ẋ·(X_θ × X_φ) + X·(Ẋ_θ × X_φ) + X·(X_θ × Ẋ_φ)] / sin θₖ`.
    pub fn volume_derivative(&self, rate: &Surface, transform: &SphericalTransform) -> f64 {
        let d = self.position.each_ref().map(|c| transform.derivatives(c));
        let r = rate.position.each_ref().map(|c| transform.derivatives(c));
        let grid = transform.grid();
        let pick = |g: &[crate::geometry::sht::GridDerivatives; 3], k: usize| -> [Vec3; 3] {
            [
                [g[0].value[k], g[1].value[k], g[2].value[k]],
                [g[0].d_theta[k], g[1].d_theta[k], g[2].d_theta[k]],
                [g[0].d_phi[k], g[1].d_phi[k], g[2].d_phi[k]],
            ]
        };
        let sum: f64 = (0..grid.len())
            .map(|k| {
                let i = k / grid.n_phi();
                let [x, xt, xp] = pick(&d, k);
                let [v, vt, vp] = pick(&r, k);
                let triple = dot(v, cross(xt, xp)) + dot(x, cross(vt, xp)) + dot(x, cross(xt, vp));
                grid.sphere_weight(i) / grid.sin_theta[i] * triple
            })
            .sum();
        sum / 3.0
    }

    /// The geometry on the grid of `transform` (of degree ≥ p to sample finely: products of
    /// the geometry are then computed on the finer grid).
    pub fn geometry(&self, transform: &SphericalTransform) -> Geometry {
        let d = self.position.each_ref().map(|c| transform.derivatives(c));
        let grid = transform.grid();
        let at = |field: fn(&crate::geometry::sht::GridDerivatives) -> &Vec<f64>,
                  k: usize|
         -> Vec3 { [field(&d[0])[k], field(&d[1])[k], field(&d[2])[k]] };
        let mut points = Vec::with_capacity(grid.len());
        for k in 0..grid.len() {
            let i = k / grid.n_phi();
            let x = at(|g| &g.value, k);
            let xt = at(|g| &g.d_theta, k);
            let xp = at(|g| &g.d_phi, k);
            let (xtt, xtp, xpp) = (
                at(|g| &g.d_theta_theta, k),
                at(|g| &g.d_theta_phi, k),
                at(|g| &g.d_phi_phi, k),
            );
            let area_normal = cross(xt, xp);
            let area_element = norm(area_normal);
            let normal = scale(1.0 / area_element, area_normal);
            let first = [dot(xt, xt), dot(xt, xp), dot(xp, xp)];
            let second = [dot(xtt, normal), dot(xtp, normal), dot(xpp, normal)];
            let w2 = area_element * area_element;
            let mean_curvature = -(first[0] * second[2] - 2.0 * first[1] * second[1]
                + first[2] * second[0])
                / (2.0 * w2);
            let gaussian_curvature = (second[0] * second[2] - second[1] * second[1]) / w2;
            let area_ratio = area_element / grid.sin_theta[i];
            points.push(SurfacePoint {
                position: x,
                d_theta: xt,
                d_phi: xp,
                normal,
                first_form: first,
                second_form: second,
                area_element,
                area_ratio,
                mean_curvature,
                gaussian_curvature,
                weight: grid.sphere_weight(i) * area_ratio,
            });
        }
        Geometry { points }
    }
}

/// The identity rotation.
pub const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// The rotation by `angle` about the unit vector `axis` (Rodrigues), row-major.
pub fn rotation(axis: Vec3, angle: f64) -> [[f64; 3]; 3] {
    let a = scale(1.0 / norm(axis), axis);
    let (s, c) = angle.sin_cos();
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let skew = match (i, j) {
                (0, 1) => -a[2],
                (0, 2) => a[1],
                (1, 0) => a[2],
                (1, 2) => -a[0],
                (2, 0) => -a[1],
                (2, 1) => a[0],
                _ => 0.0,
            };
            r[i][j] = c * IDENTITY[i][j] + s * skew + (1.0 - c) * a[i] * a[j];
        }
    }
    r
}

/// The differential geometry at one grid point.
#[derive(Debug, Clone, Copy)]
pub struct SurfacePoint {
    /// X.
    pub position: Vec3,
    /// ∂X/∂θ.
    pub d_theta: Vec3,
    /// ∂X/∂φ.
    pub d_phi: Vec3,
    /// Outward unit normal `X_θ × X_φ / |X_θ × X_φ|`.
    pub normal: Vec3,
    /// First fundamental form `(E, F, G) = (X_θ·X_θ, X_θ·X_φ, X_φ·X_φ)`.
    pub first_form: [f64; 3],
    /// Second fundamental form `(L, M, N) = (X_θθ·n, X_θφ·n, X_φφ·n)`.
    pub second_form: [f64; 3],
    /// `W = |X_θ × X_φ| = √(EG − F²)`: `dA = W dθ dφ`.
    pub area_element: f64,
    /// `J = W / sin θ`, the ratio of the surface's area to the unit sphere's: `dA = J dS`.
    pub area_ratio: f64,
    /// `H = −(EN − 2FM + GL) / (2W²)`, positive on a sphere.
    pub mean_curvature: f64,
    /// `K = (LN − M²) / W²`.
    pub gaussian_curvature: f64,
    /// The quadrature weight of the point for `∫ f dA`.
    pub weight: f64,
}

/// The geometry at every grid point, row-major.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// One entry per grid point.
    pub points: Vec<SurfacePoint>,
}

impl Geometry {
    /// `∫ f dA` of grid values f.
    pub fn integrate(&self, values: impl IntoIterator<Item = f64>) -> f64 {
        self.points
            .iter()
            .zip(values)
            .map(|(p, f)| p.weight * f)
            .sum()
    }

    /// Area `∫ dA`.
    pub fn area(&self) -> f64 {
        self.points.iter().map(|p| p.weight).sum()
    }

    /// Enclosed volume `(1/3) ∫ X·n dA`.
    pub fn volume(&self) -> f64 {
        self.integrate(self.points.iter().map(|p| dot(p.position, p.normal))) / 3.0
    }
}
