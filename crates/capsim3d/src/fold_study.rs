//! Ω_c's error bar from the fold at several degrees p: the fold of [`crate::fold`] carries
//! only the error of its search at one resolution, so the discretisation's error comes from
//! a study in p with capsim's mesh-study rule ([`MeshEstimate::from_sequence`]: the last
//! change or the distance to the extrapolation, whichever is larger; not converged unless
//! every fold converged and the changes contract). With the order observed from the last
//! three degrees, its extrapolation `w₃ + d₂/(d₁/d₂ − 1)` is the geometric one — that of
//! spectral convergence — when the degrees are equally spaced.

use crate::capsule::Resolution;
use crate::error::Error3d;
use crate::fold::{fold, FoldOptions, FoldResult};
use crate::problem::Problem3d;
use crate::surface::Surface;
use capsim::solve::fold::MeshEstimate;

/// The resolution of `resolution` at another degree: the dealiasing and quadrature degrees
/// kept in proportion to p (rounded, at least p), the label maps the same.
pub fn at_degree(resolution: &Resolution, degree: usize) -> Resolution {
    let scaled = |d: usize| ((d * degree) as f64 / resolution.degree as f64).round() as usize;
    Resolution {
        degree,
        dealiasing_degree: scaled(resolution.dealiasing_degree).max(degree),
        quadrature_degree: scaled(resolution.quadrature_degree).max(degree),
        ..*resolution
    }
}

/// The fold of `problem` at degree `degree` ([`at_degree`]), from `start` truncated or padded
/// to that degree.
pub fn fold_at_degree(
    problem: &Problem3d,
    degree: usize,
    start: &Surface,
    options: &FoldOptions,
) -> Result<FoldResult, Error3d> {
    let capsule = Problem3d {
        resolution: at_degree(&problem.resolution, degree),
        ..problem.clone()
    }
    .build()?;
    Ok(fold(&capsule, &start.resized(degree), options))
}

/// Ω_c's estimate from folds at increasing `degrees` (at least three): None with fewer or
/// non-increasing degrees, or when a fold did not converge (it has no Ω_c: there is nothing
/// to estimate from).
pub fn degree_estimate(degrees: &[usize], folds: &[&FoldResult]) -> Option<MeshEstimate> {
    if degrees.len() != folds.len() || !folds.iter().all(|f| f.converged) {
        return None;
    }
    let values: Vec<f64> = folds.iter().map(|f| f.capillary_number).collect();
    MeshEstimate::from_sequence(degrees, &values, true)
}
