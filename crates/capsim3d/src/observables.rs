//! Observables of a 3D capsule: the ellipsoid of equal inertia (Taylor deformation D₁₂ and
//! inclination in the shear plane), area change, volume, the largest principal tension and
//! where it acts.

use crate::geometry::surface::{Geometry, Surface};
use crate::geometry::vector::{cross, dot, norm, scale, sub, Vec3};

/// The ellipsoid with the volume's second moments: for a solid ellipsoid of semi-axes aₖ the
/// tensor `Mᵢⱼ = ∫_V (xᵢ − cᵢ)(xⱼ − cⱼ) dV` is `(V/5) Σₖ aₖ² eₖeₖᵀ`, so `aₖ = √(5mₖ/V)` from its
/// eigenvalues. The volume integrals come from the surface by the divergence theorem:
/// `∫_V dV = (1/3)∫ x·n dA`, `∫_V xᵢ dV = (1/4)∫ xᵢ (x·n) dA`,
/// `∫_V xᵢxⱼ dV = (1/5)∫ xᵢxⱼ (x·n) dA`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquivalentEllipsoid {
    /// Volume V.
    pub volume: f64,
    /// Centroid c.
    pub centroid: Vec3,
    /// `M` about the centroid, row-major.
    pub second_moment: [[f64; 3]; 3],
}

impl EquivalentEllipsoid {
    /// The ellipsoid of the surface.
    pub fn of(geometry: &Geometry) -> Self {
        let flux: Vec<f64> = geometry
            .points
            .iter()
            .map(|p| dot(p.position, p.normal))
            .collect();
        let volume = geometry.integrate(flux.iter().copied()) / 3.0;
        let centroid = [0, 1, 2].map(|i| {
            geometry.integrate(
                geometry
                    .points
                    .iter()
                    .zip(&flux)
                    .map(|(p, f)| p.position[i] * f),
            ) / (4.0 * volume)
        });
        let mut second_moment = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in i..3 {
                let raw = geometry.integrate(
                    geometry
                        .points
                        .iter()
                        .zip(&flux)
                        .map(|(p, f)| p.position[i] * p.position[j] * f),
                ) / 5.0;
                second_moment[i][j] = raw - volume * centroid[i] * centroid[j];
                second_moment[j][i] = second_moment[i][j];
            }
        }
        EquivalentEllipsoid {
            volume,
            centroid,
            second_moment,
        }
    }

    /// The semi-axes `(L, B)` in the x–y plane (the shear plane) and the inclination θ of L to
    /// the x axis (flow direction), in (−π/2, π/2]: from the 2×2 block of M, whose eigenvalues
    /// are `(V/5)L²` and `(V/5)B²` when z is a principal axis (as in simple shear).
    pub fn shear_plane(&self) -> ShearPlane {
        let m = &self.second_moment;
        let (mxx, myy, mxy) = (m[0][0], m[1][1], m[0][1]);
        let mean = 0.5 * (mxx + myy);
        let radius = (0.25 * (mxx - myy).powi(2) + mxy * mxy).sqrt();
        let axis = |eig: f64| (5.0 * eig.max(0.0) / self.volume).sqrt();
        let major = axis(mean + radius);
        let minor = axis(mean - radius);
        ShearPlane {
            major,
            minor,
            deformation: (major - minor) / (major + minor),
            inclination: 0.5 * (2.0 * mxy).atan2(mxx - myy),
        }
    }

    /// The three semi-axes, largest first (eigenvalues of M by the trigonometric formula for
    /// symmetric 3×3 matrices).
    pub fn semi_axes(&self) -> [f64; 3] {
        let mut eig = symmetric_eigenvalues(&self.second_moment);
        eig.sort_by(|a, b| b.total_cmp(a));
        eig.map(|e| (5.0 * e.max(0.0) / self.volume).sqrt())
    }
}

/// The ellipsoid's section in the shear plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShearPlane {
    /// L, the major semi-axis.
    pub major: f64,
    /// B, the minor semi-axis.
    pub minor: f64,
    /// Taylor's `D₁₂ = (L − B)/(L + B)`.
    pub deformation: f64,
    /// Inclination θ of L to the flow direction x, radians.
    pub inclination: f64,
}

/// Eigenvalues of a symmetric 3×3 matrix (Smith 1961).
pub fn symmetric_eigenvalues(m: &[[f64; 3]; 3]) -> [f64; 3] {
    let off = m[0][1].powi(2) + m[0][2].powi(2) + m[1][2].powi(2);
    let q = (m[0][0] + m[1][1] + m[2][2]) / 3.0;
    if off == 0.0 {
        return [m[0][0], m[1][1], m[2][2]];
    }
    let p2 = (m[0][0] - q).powi(2) + (m[1][1] - q).powi(2) + (m[2][2] - q).powi(2) + 2.0 * off;
    let p = (p2 / 6.0).sqrt();
    let b = |i: usize, j: usize| (m[i][j] - if i == j { q } else { 0.0 }) / p;
    let det = b(0, 0) * (b(1, 1) * b(2, 2) - b(1, 2) * b(2, 1))
        - b(0, 1) * (b(1, 0) * b(2, 2) - b(1, 2) * b(2, 0))
        + b(0, 2) * (b(1, 0) * b(2, 1) - b(1, 1) * b(2, 0));
    let phi = (0.5 * det).clamp(-1.0, 1.0).acos() / 3.0;
    let first = q + 2.0 * p * phi.cos();
    let third = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    [first, 3.0 * q - first - third, third]
}

/// The label (θ, φ) of the direction `u` on the reference sphere.
pub fn label_of(u: Vec3) -> (f64, f64) {
    let u = scale(1.0 / norm(u), u);
    (u[2].clamp(-1.0, 1.0).acos(), u[1].atan2(u[0]))
}

/// For a capsule whose reference is the unit sphere, deformed symmetrically about the axis ê
/// through the origin (uniaxial extension along ê): the half-length a of the material point
/// labelled ê (it stays on the axis) and the distance b from the axis of a material point on
/// the labels' equator ⊥ ê — the axisymmetric solver's semi-axes (its D = (a − b)/(a + b)).
pub fn axial_semi_axes(surface: &Surface, axis: Vec3) -> (f64, f64) {
    let e = scale(1.0 / norm(axis), axis);
    let (t, p) = label_of(e);
    let a = dot(surface.point(t, p), e);
    let helper = if e[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let (t, p) = label_of(cross(e, helper));
    let x = surface.point(t, p);
    (a, norm(sub(x, scale(dot(x, e), e))))
}
