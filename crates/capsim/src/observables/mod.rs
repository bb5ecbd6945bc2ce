//! Observables of a meridian: one function each, one meaning each, used by every solver and
//! front end.

pub mod revolved;
pub mod silhouette;

use crate::geometry::meridian::Meridian;
use crate::mechanics::MembraneState;
use crate::problem::Problem;
use std::f64::consts::PI;

/// Deformation `D = (a/A − b/B)/(a/A + b/B)` (§5.1): a, b the deformed pole half-length and
/// equatorial radius, A, B the reference ones. For a sphere it is Taylor's (L − B)/(L + B).
pub fn deformation(problem: &Problem, m: &Meridian) -> f64 {
    let (a, b) = problem.semi_axes(m);
    let shape = problem.shape();
    let (p, q) = (a / shape.a, b / shape.b);
    (p - q) / (p + q)
}

/// Taylor's deformation `(L − B)/(L + B)` of the deformed shape, from its pole half-length
/// L = a and equatorial radius B = b alone (no reference): equal to [`deformation`] for a
/// sphere; for another reference shape it is not zero at rest.
pub fn taylor_deformation(problem: &Problem, m: &Meridian) -> f64 {
    let (a, b) = problem.semi_axes(m);
    (a - b) / (a + b)
}

/// D12 `(L₁ − L₂)/(L₁ + L₂)` of the ellipsoid with the body's second moments of volume
/// (Ramanujan & Pozrikidis 1998): semi-axes `L₁ = √(5∫x²dV/V)`, `L₂ = √(5∫y²dV/V)`, as an
/// ellipsoid (L₁, L₂, L₂) has them. Equal to Taylor's D for an ellipsoid, not for other shapes.
pub fn ellipsoid_deformation(problem: &Problem, m: &Meridian) -> f64 {
    let moments = problem.discretization().profile_moments(&m.x, &m.r);
    let l1 = (5.0 * moments.axial_moment / moments.volume).sqrt();
    let l2 = (5.0 * moments.transverse_moment / moments.volume).sqrt();
    (l1 - l2) / (l1 + l2)
}

/// `1 − c` of the side profile, c = 2√(πA)/P its circularity (A its area, P its perimeter):
/// the deformation of real-time deformability cytometry (0 for a circle).
pub fn one_minus_circularity(problem: &Problem, m: &Meridian) -> f64 {
    let moments = problem.discretization().profile_moments(&m.x, &m.r);
    1.0 - 2.0 * (PI * moments.profile_area).sqrt() / moments.profile_perimeter
}

/// The length L/2a of the profile: its axial extent over the diameter 2a of the sphere of the
/// rest shape's volume (1 at rest for a sphere).
pub fn length_ratio(problem: &Problem, m: &Meridian) -> f64 {
    let a = (3.0 * problem.reference_volume() / (4.0 * PI)).cbrt();
    problem.semi_axes(m).0 / a
}

/// The deformation measure that measured data use, as a shape's function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeformationMeasure {
    /// Taylor's (L − B)/(L + B) of the profile, [`taylor_deformation`].
    Taylor,
    /// D12 of the ellipsoid of second moments, [`ellipsoid_deformation`].
    Ellipsoid,
    /// 1 − circularity of the side profile, [`one_minus_circularity`].
    Circularity,
    /// The length L/2a: the axial extent over the diameter 2a of the sphere of the rest
    /// shape's volume, [`length_ratio`].
    Length,
}

impl DeformationMeasure {
    /// The measure of the shape `m`.
    pub fn of(self, problem: &Problem, m: &Meridian) -> f64 {
        match self {
            DeformationMeasure::Taylor => taylor_deformation(problem, m),
            DeformationMeasure::Ellipsoid => ellipsoid_deformation(problem, m),
            DeformationMeasure::Circularity => one_minus_circularity(problem, m),
            DeformationMeasure::Length => length_ratio(problem, m),
        }
    }

    /// Its key's value: `taylor`, `d12`, `circularity`.
    pub fn name(self) -> &'static str {
        match self {
            DeformationMeasure::Taylor => "taylor",
            DeformationMeasure::Ellipsoid => "d12",
            DeformationMeasure::Circularity => "circularity",
            DeformationMeasure::Length => "length",
        }
    }

    /// What it is, in words.
    pub fn describe(self) -> &'static str {
        match self {
            DeformationMeasure::Taylor => "Taylor's D = (L − B)/(L + B) of the profile (L the half-length, B the largest radius)",
            DeformationMeasure::Ellipsoid => "D12 = (L₁ − L₂)/(L₁ + L₂) of the ellipsoid with the body's second moments of volume",
            DeformationMeasure::Circularity => "1 − circularity 2√(πA)/P of the side profile (A its area, P its perimeter; in a tube, of the convex silhouette of its side view), as in deformability cytometry",
            DeformationMeasure::Length => "the length L/2a: the axial extent L over the diameter of the sphere of the rest shape's volume",
        }
    }
}

/// Largest meridional stretch λ_s over the membrane, pole and equator included (interpolated
/// there).
pub fn max_meridional_stretch(problem: &Problem, membrane: &MembraneState) -> f64 {
    let (pole, eq) = problem.discretization().scalar_at_ends(&membrane.stretch_s);
    membrane
        .stretch_s
        .iter()
        .copied()
        .fold(pole.max(eq), f64::max)
}

/// The stretch compared with the burst threshold and reported as `max_stretch`: the largest
/// meridional stretch λ_s for a capsule; for a drop, whose interface is not material, the
/// half-length ratio a/A.
pub fn max_stretch(problem: &Problem, m: &Meridian, membrane: &MembraneState) -> f64 {
    if problem.is_fluid() {
        problem.semi_axes(m).0 / problem.shape().a
    } else {
        max_meridional_stretch(problem, membrane)
    }
}

/// Meridional tension σ_ss at the equator (x = 0), interpolated (units E_s; γ for a drop).
pub fn equator_tension(problem: &Problem, membrane: &MembraneState) -> f64 {
    problem
        .discretization()
        .scalar_at_ends(&membrane.tension_s)
        .1
}

/// Relative volume change `(V − V₀)/V₀` from the discrete reference meridian.
pub fn volume_drift(problem: &Problem, m: &Meridian) -> f64 {
    let v0 = problem.reference_volume();
    (problem.volume(m) - v0) / v0
}

/// The observables of a steady or transient state.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Observables {
    /// Deformation D, [`deformation`].
    pub deformation: f64,
    /// Taylor's (L − B)/(L + B), [`taylor_deformation`].
    pub taylor_deformation: f64,
    /// [`max_stretch`]: max λ_s (capsule), a/A (drop).
    pub max_stretch: f64,
    /// σ_ss at the equator, [`equator_tension`].
    pub equator_tension: f64,
    /// Deformed semi-axes (a, b).
    pub semi_axes: (f64, f64),
    /// [`volume_drift`].
    pub volume_drift: f64,
}

impl Observables {
    /// The observables of the meridian `m` with its mechanics `membrane`.
    pub fn with_mechanics(problem: &Problem, m: &Meridian, membrane: &MembraneState) -> Self {
        Observables {
            deformation: deformation(problem, m),
            taylor_deformation: taylor_deformation(problem, m),
            max_stretch: max_stretch(problem, m, membrane),
            equator_tension: equator_tension(problem, membrane),
            semi_axes: problem.semi_axes(m),
            volume_drift: volume_drift(problem, m),
        }
    }

    /// The observables of the meridian `m`.
    pub fn of(problem: &Problem, m: &Meridian) -> Self {
        let (_, membrane) = problem.mechanics(m);
        Self::with_mechanics(problem, m, &membrane)
    }
}

/// The fields along the meridian, equator to pole, as named columns (the vocabulary of
/// profile.csv and of the Python module's profile): for a capsule S (reference arclength from
/// the equator), x, r, lambda_s, lambda_phi, tension_s, tension_phi (σ_ss, σ_φφ, units E_s),
/// q_s, q_n (the load on the fluid, units E_s/d) and area_dilatation λ_sλ_φ; for a drop x, r
/// and q_n (units γ/d).
pub fn profile_columns(problem: &Problem, m: &Meridian) -> Vec<(&'static str, Vec<f64>)> {
    let (_, membrane) = problem.mechanics(m);
    let order: Vec<usize> = (0..problem.nodes()).rev().collect();
    let col = |v: &[f64]| order.iter().map(|&j| v[j]).collect::<Vec<f64>>();
    if problem.is_fluid() {
        return vec![
            ("x", col(&m.x)),
            ("r", col(&m.r)),
            ("q_n", col(&membrane.load_n)),
        ];
    }
    let dilatation: Vec<f64> = (0..problem.nodes())
        .map(|j| membrane.stretch_s[j] * membrane.stretch_phi[j])
        .collect();
    vec![
        ("S", col(problem.reference_arclength())),
        ("x", col(&m.x)),
        ("r", col(&m.r)),
        ("lambda_s", col(&membrane.stretch_s)),
        ("lambda_phi", col(&membrane.stretch_phi)),
        ("tension_s", col(&membrane.tension_s)),
        ("tension_phi", col(&membrane.tension_phi)),
        ("q_s", col(&membrane.load_s)),
        ("q_n", col(&membrane.load_n)),
        ("area_dilatation", col(&dilatation)),
    ]
}
