//! Membrane mechanics in 3D: the surface deformation gradient between the reference and the
//! current surface, principal stretches, principal tensions from capsim's laws (the same
//! implementations as the axisymmetric solver), the tension tensor and the load
//! `q = ∇_s·τ` exerted by the membrane on the fluids (capsim SPEC §3: a tensed sphere has
//! `q = −2σ/R n`).
//!
//! With the labels ξ = (θ, φ), current tangents `a_α = ∂X/∂ξ^α`, reference tangents
//! `A_α = ∂X₀/∂ξ^α`, metrics `g_αβ = a_α·a_β`, `G_αβ = A_α·A_β`:
//!
//! ```text
//! B = G^{αβ} a_α a_βᵀ               left Cauchy–Green tensor of the surface, eigenvalues λ₁², λ₂²
//! λ₁² + λ₂² = G^{αβ} g_αβ,  λ₁²λ₂² = det g / det G
//! τ = T₁ t₁t₁ᵀ + T₂ t₂t₂ᵀ = a P + b B,   P = I − nnᵀ,
//!     b = (T₁ − T₂)/(λ₁² − λ₂²),  a = T₁ − b λ₁²      (no eigenvectors needed)
//! q = ∇_s·τ = a^θ·∂_θ τ + a^φ·∂_φ τ,   a^α = g^{αβ} a_β
//! ```
//!
//! τ is a smooth 3×3 field on the sphere of labels (it does not depend on the
//! parametrisation), so its six components are expanded in spherical harmonics and
//! differentiated spectrally; the products are formed on a finer grid (degree P ≥ p) and the
//! load is filtered back to degree p (dealiasing).

use crate::geometry::sht::{Coefficients, SphericalTransform};
use crate::geometry::surface::{Surface, SurfacePoint};
use crate::geometry::vector::{scale, Vec3};
use capsim_core::membrane::MembraneLaw;

/// The membrane of a capsule: its reference surface and law, on the dealiasing grid.
pub struct Membrane {
    law: Box<dyn MembraneLaw>,
    /// The grid of the material points (degree p).
    transform: SphericalTransform,
    /// The dealiasing grid (degree P ≥ p).
    fine: SphericalTransform,
    reference: Vec<SurfacePoint>,
    fine_reference: Vec<SurfacePoint>,
}

impl std::fmt::Debug for Membrane {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Membrane({:?}, dealiasing degree {})",
            self.law,
            self.fine.degree()
        )
    }
}

/// Stretches, tensions and load at the material points (the grid of degree p).
#[derive(Debug, Clone)]
pub struct MembraneState {
    /// Principal stretches `(λ₁, λ₂)`, λ₁ ≥ λ₂.
    pub stretches: Vec<(f64, f64)>,
    /// Principal tensions `(T₁, T₂)` (units E_s, per unit deformed length).
    pub tensions: Vec<(f64, f64)>,
    /// The load q exerted by the membrane on the fluids, per unit deformed area.
    pub load: Vec<Vec3>,
    /// The single layer's density per unit area of the labels' sphere, `q J`
    /// (`dA = J dS`): formed on the fine grid and filtered to degree p (no aliasing of the
    /// product).
    pub density: [Coefficients; 3],
}

/// The stretches and the tension tensor at one point.
struct LocalTension {
    stretches: (f64, f64),
    tensions: (f64, f64),
    tensor: [[f64; 3]; 3],
}

/// The six independent components of a symmetric 3×3 tensor.
const PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

impl Membrane {
    /// The membrane with reference surface `reference` (the labels' sphere mapped to the
    /// unstressed shape) and `law`, its material points on the grid of degree p, its products
    /// on the grid of degree `dealiasing_degree` (≥ p).
    pub fn new(
        reference: &Surface,
        law: Box<dyn MembraneLaw>,
        degree: usize,
        dealiasing_degree: usize,
    ) -> Self {
        let transform = SphericalTransform::new(degree);
        let fine = SphericalTransform::new(dealiasing_degree.max(degree));
        Membrane {
            law,
            reference: reference.geometry(&transform).points,
            fine_reference: reference.geometry(&fine).points,
            transform,
            fine,
        }
    }

    /// The transform of the material points' grid (degree p).
    pub fn transform(&self) -> &SphericalTransform {
        &self.transform
    }

    /// The law.
    pub fn law(&self) -> &dyn MembraneLaw {
        self.law.as_ref()
    }

    /// Stretches, tensions and the load at the material points: the load computed on the
    /// fine grid and filtered to degree p, the stretches and tensions at the points themselves.
    pub fn state(&self, current: &Surface) -> MembraneState {
        let geometry = current.geometry(&self.fine).points;
        let local: Vec<LocalTension> = geometry
            .iter()
            .zip(&self.fine_reference)
            .map(|(g, g0)| self.local_tension(g, g0))
            .collect();
        let derivatives: Vec<_> = PAIRS
            .iter()
            .map(|&(i, j)| {
                let values: Vec<f64> = local.iter().map(|l| l.tensor[i][j]).collect();
                self.fine.derivatives(&self.fine.analyse(&values))
            })
            .collect();
        let component = |c: usize, k: usize, i: usize, j: usize| -> f64 {
            let slot = PAIRS
                .iter()
                .position(|&pair| pair == (i.min(j), i.max(j)))
                .unwrap();
            if c == 0 {
                derivatives[slot].d_theta[k]
            } else {
                derivatives[slot].d_phi[k]
            }
        };
        let fine_load: Vec<Vec3> = geometry
            .iter()
            .enumerate()
            .map(|(k, g)| {
                let dual = dual_basis(g);
                let mut q = [0.0; 3];
                for (c, a) in dual.iter().enumerate() {
                    for (j, qj) in q.iter_mut().enumerate() {
                        *qj += (0..3).map(|i| a[i] * component(c, k, i, j)).sum::<f64>();
                    }
                }
                q
            })
            .collect();
        let points: Vec<LocalTension> = current
            .geometry(&self.transform)
            .points
            .iter()
            .zip(&self.reference)
            .map(|(g, g0)| self.local_tension(g, g0))
            .collect();
        let p = self.transform.degree();
        let density = [0, 1, 2].map(|c| {
            let values: Vec<f64> = fine_load
                .iter()
                .zip(&geometry)
                .map(|(q, g)| q[c] * g.area_ratio)
                .collect();
            self.fine.analyse(&values).resized(p)
        });
        MembraneState {
            stretches: points.iter().map(|l| l.stretches).collect(),
            tensions: points.iter().map(|l| l.tensions).collect(),
            load: filter(&self.fine, &self.transform, &fine_load),
            density,
        }
    }

    /// Total strain energy `∫ W(λ₁, λ₂) dA₀` over the reference surface (units E_s d²).
    pub fn strain_energy(&self, current: &Surface) -> f64 {
        let geometry = current.geometry(&self.fine).points;
        geometry
            .iter()
            .zip(&self.fine_reference)
            .map(|(g, g0)| {
                let (l1, l2) = principal_stretches(g, g0);
                g0.weight * self.law.strain_energy(l1, l2)
            })
            .sum()
    }

    fn local_tension(&self, g: &SurfacePoint, g0: &SurfacePoint) -> LocalTension {
        let (l1, l2) = principal_stretches(g, g0);
        let (t1, t2) = self.law.tensions(l1, l2);
        let gap = l1 * l1 - l2 * l2;
        let b = if gap.abs() > 1e-12 {
            (t1 - t2) / gap
        } else {
            0.0
        };
        let a = t1 - b * l1 * l1;
        let inverse = inverse_metric(g0.first_form);
        let tangents = [g.d_theta, g.d_phi];
        let mut tensor = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let projector = f64::from(u8::from(i == j)) - g.normal[i] * g.normal[j];
                let mut cauchy_green = 0.0;
                for (alpha, ta) in tangents.iter().enumerate() {
                    for (beta, tb) in tangents.iter().enumerate() {
                        cauchy_green += inverse[alpha][beta] * ta[i] * tb[j];
                    }
                }
                tensor[i][j] = a * projector + b * cauchy_green;
            }
        }
        LocalTension {
            stretches: (l1, l2),
            tensions: (t1, t2),
            tensor,
        }
    }
}

/// `(λ₁, λ₂)`, λ₁ ≥ λ₂: the square roots of the eigenvalues of `M = G⁻¹g` (mixed components
/// of the Cauchy–Green tensor), `λ² = tr M/2 ± √(((M₀₀ − M₁₁)/2)² + M₀₁M₁₀)` — the
/// discriminant from the deviatoric part, accurate near equal stretches, where
/// `(tr M/2)² − det M` would leave √ε of noise.
pub fn principal_stretches(g: &SurfacePoint, g0: &SurfacePoint) -> (f64, f64) {
    let inverse = inverse_metric(g0.first_form);
    let [e, f, gg] = g.first_form;
    let metric = [[e, f], [f, gg]];
    let m = |i: usize, j: usize| inverse[i][0] * metric[0][j] + inverse[i][1] * metric[1][j];
    let half_trace = 0.5 * (m(0, 0) + m(1, 1));
    let half_gap = 0.5 * (m(0, 0) - m(1, 1));
    let root = (half_gap * half_gap + m(0, 1) * m(1, 0)).max(0.0).sqrt();
    let det = (g.area_element / g0.area_element).powi(2);
    let major = half_trace + root;
    (major.sqrt(), (det / major).sqrt())
}

/// `G^{αβ}` from `(E, F, G)`.
fn inverse_metric([e, f, g]: [f64; 3]) -> [[f64; 2]; 2] {
    let det = e * g - f * f;
    [[g / det, -f / det], [-f / det, e / det]]
}

/// The dual tangents `a^θ, a^φ` (`a^α·a_β = δ^α_β`).
fn dual_basis(g: &SurfacePoint) -> [Vec3; 2] {
    let inverse = inverse_metric(g.first_form);
    let combine = |row: [f64; 2]| {
        let (a, b) = (scale(row[0], g.d_theta), scale(row[1], g.d_phi));
        [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
    };
    [combine(inverse[0]), combine(inverse[1])]
}

/// Grid values on `from`'s grid, filtered to `to`'s degree and sampled on its grid.
pub fn filter_scalar(
    from: &SphericalTransform,
    to: &SphericalTransform,
    values: &[f64],
) -> Vec<f64> {
    to.synthesise(&from.analyse(values).resized(to.degree()))
}

/// [`filter_scalar`] for each component of a vector field.
pub fn filter(from: &SphericalTransform, to: &SphericalTransform, values: &[Vec3]) -> Vec<Vec3> {
    let parts: Vec<Vec<f64>> = (0..3)
        .map(|c| filter_scalar(from, to, &values.iter().map(|v| v[c]).collect::<Vec<_>>()))
        .collect();
    (0..parts[0].len())
        .map(|k| [parts[0][k], parts[1][k], parts[2][k]])
        .collect()
}
