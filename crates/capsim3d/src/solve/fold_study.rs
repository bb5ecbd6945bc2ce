//! Ω_c's error bar from the fold at several degrees p: the fold of [`crate::solve::fold`] carries
//! only the error of its search at one resolution, so the discretisation's error comes from
//! a study in p with capsim's one resolution study ([`study_folds`], [`MeshEstimate::from_sequence`]: the last
//! change or the distance to the extrapolation, whichever is larger; not converged unless
//! every fold converged and the changes contract). With the order observed from the last
//! three degrees, its extrapolation `w₃ + d₂/(d₁/d₂ − 1)` is the geometric one — that of
//! spectral convergence — when the degrees are equally spaced.
//!
//! The quadrature degree grows with p in the study, so the rule alone can be fooled when the
//! quadrature's error and the degree's partly cancel (as in planar extension's flat fold:
//! docs/defaults.md). So the study also solves the fold at the second-finest
//! degree with the quadrature degree raised by a third ([`check_resolution`]), and its error
//! bar is the larger of the rule's and that change.

use crate::capsule::Resolution;
use crate::error::CapsimError;
use crate::geometry::surface::Surface;
use crate::problem::ProblemSpec;
use crate::solve::fold::{fold, FoldOptions, FoldResult};
use capsim_core::continuation::{study_folds, FoldAtResolution, MeshEstimate};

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
    problem: &ProblemSpec,
    degree: usize,
    start: &Surface,
    options: &FoldOptions,
) -> Result<FoldResult, CapsimError> {
    let capsule = ProblemSpec {
        resolution: at_degree(&problem.resolution, degree),
        ..problem.clone()
    }
    .build()?;
    Ok(fold(&capsule, &start.resized(degree), options))
}

/// The quadrature check's resolution: the quadrature degree raised by a third (rounded up, at
/// most 128).
pub fn check_resolution(resolution: &Resolution) -> Resolution {
    Resolution {
        quadrature_degree: (resolution.quadrature_degree
            + resolution.quadrature_degree.div_ceil(3))
        .min(128),
        ..*resolution
    }
}

/// The study's degrees: the `lower` ones (increasing, at least two, in [2, degree)) then
/// `degree`; refused naming `fold_degrees` otherwise.
pub fn study_degrees(lower: &[usize], degree: usize) -> Result<Vec<usize>, CapsimError> {
    let increasing = lower.windows(2).all(|w| w[0] < w[1]);
    let in_range = lower.first().is_some_and(|&d| d >= 2) && lower.last() < Some(&degree);
    if lower.len() < 2 || !increasing || !in_range {
        return Err(CapsimError::invalid(
            "fold_degrees",
            format!("{lower:?}"),
            format!("at least two increasing degrees in [2, {degree}) (below the degree {degree})"),
        ));
    }
    Ok(lower.iter().copied().chain([degree]).collect())
}

/// The fold again at the study's second-finest degree with the quadrature degree raised.
#[derive(Debug, Clone)]
pub struct QuadratureCheck {
    /// The resolution ([`check_resolution`] of the study's at that degree).
    pub resolution: Resolution,
    /// Its Ω_c (NaN when the fold did not converge).
    pub ca: f64,
    /// Whether the fold converged, and its reason.
    pub converged: bool,
    /// The fold's reason.
    pub reason: String,
    /// Its Ω_c minus the study's at that degree.
    pub change: f64,
}

/// Ω_c's study in p: the folds' values, the rule's estimate and the quadrature check.
#[derive(Debug, Clone)]
pub struct DegreeStudy {
    /// The degrees, increasing.
    pub degrees: Vec<usize>,
    /// The resolution at each degree ([`at_degree`]).
    pub resolutions: Vec<Resolution>,
    /// Ω_c at each degree (NaN where the fold did not converge).
    pub ca_by_degree: Vec<f64>,
    /// Whether each fold converged.
    pub folds_converged: Vec<bool>,
    /// Each fold's reason.
    pub reasons: Vec<String>,
    /// The rule's estimate over the degrees ([`degree_estimate`]).
    pub estimate: Option<MeshEstimate>,
    /// The quadrature check (None when a fold of the study failed: it is then not run).
    pub check: Option<QuadratureCheck>,
}

/// The study of `problem`'s fold at `degrees` (from [`study_degrees`]; the finest fold
/// `finest` is given, the others solved here from `start` resized), then the quadrature
/// check; `observe` sees a line before each fold.
pub fn degree_study(
    problem: &ProblemSpec,
    start: &Surface,
    options: &FoldOptions,
    degrees: &[usize],
    finest: &FoldResult,
    observe: &mut dyn FnMut(String),
) -> Result<DegreeStudy, CapsimError> {
    let (lower, _) = degrees.split_at(degrees.len().saturating_sub(1));
    let mut folds = Vec::with_capacity(lower.len());
    for &degree in lower {
        observe(format!("the fold's study in p: the fold at p = {degree}"));
        folds.push(fold_at_degree(problem, degree, start, options)?);
    }
    let all: Vec<&FoldResult> = folds.iter().chain([finest]).collect();
    let estimate = degree_estimate(degrees, &all);
    let check = match (estimate.as_ref(), lower.last()) {
        (Some(_), Some(&degree)) => {
            let resolution = check_resolution(&at_degree(&problem.resolution, degree));
            observe(format!(
                "the fold's study in p: the quadrature check at p = {degree}, q = {}",
                resolution.quadrature_degree
            ));
            let capsule = ProblemSpec {
                resolution,
                ..problem.clone()
            }
            .build()?;
            let found = fold(&capsule, &start.resized(degree), options);
            let base = all[all.len() - 2].ca;
            Some(QuadratureCheck {
                resolution,
                ca: found.ca,
                converged: found.converged(),
                reason: found.reason.clone(),
                change: found.ca - base,
            })
        }
        _ => None,
    };
    Ok(DegreeStudy {
        degrees: degrees.to_vec(),
        resolutions: degrees
            .iter()
            .map(|&d| at_degree(&problem.resolution, d))
            .collect(),
        ca_by_degree: all.iter().map(|f| f.ca).collect(),
        folds_converged: all.iter().map(|f| f.converged()).collect(),
        reasons: all.iter().map(|f| f.reason.clone()).collect(),
        estimate,
        check,
    })
}

impl DegreeStudy {
    /// True when every fold converged, the rule's estimate converged and the quadrature
    /// check's fold converged with a higher quadrature degree.
    pub fn converged(&self) -> bool {
        let raised = |c: &QuadratureCheck| {
            let index = self.degrees.len() - 2;
            c.converged
                && c.resolution.quadrature_degree > self.resolutions[index].quadrature_degree
        };
        self.estimate.as_ref().is_some_and(|e| e.converged)
            && self.check.as_ref().is_some_and(raised)
    }

    /// The error bar of the finest Ω_c: the larger of the rule's and the quadrature check's
    /// change (NaN without both).
    pub fn error(&self) -> f64 {
        match (&self.estimate, &self.check) {
            (Some(e), Some(c)) => e.error.max(c.change.abs()),
            _ => f64::NAN,
        }
    }

    /// One line: the degrees, the values, the check and whether the study converged.
    pub fn verdict(&self) -> String {
        let values: Vec<String> = self
            .ca_by_degree
            .iter()
            .map(|v| format!("{v:.8}"))
            .collect();
        let check = self.check.as_ref().map_or(String::new(), |c| {
            format!(
                "; with q = {} at p = {}: {:.8} (change {:.1e})",
                c.resolution.quadrature_degree, c.resolution.degree, c.ca, c.change
            )
        });
        let verdict = if self.converged() {
            "converged"
        } else if !self.folds_converged.iter().all(|&c| c) {
            "not converged: a fold did not converge"
        } else if !self.estimate.as_ref().is_some_and(|e| e.converged) {
            "not converged: the changes do not contract"
        } else {
            "not converged: the quadrature check failed"
        };
        format!(
            "the study in p = {:?} ({}){check}: {verdict}",
            self.degrees,
            values.join(", ")
        )
    }
}

/// The rule's estimate from folds at increasing `degrees` (at least three): None with fewer or
/// non-increasing degrees, or when a fold did not converge (it has no Ω_c: there is nothing
/// to estimate from).
pub fn degree_estimate(degrees: &[usize], folds: &[&FoldResult]) -> Option<MeshEstimate> {
    if degrees.len() != folds.len() {
        return None;
    }
    let folds: Vec<&dyn FoldAtResolution> =
        folds.iter().map(|f| *f as &dyn FoldAtResolution).collect();
    study_folds(degrees, &folds).ca
}

/// A fold search's result as the resolution study reads it: Ω_c only when the search
/// converged (D at the fold is not studied: the search pins Ω, not the fold's position).
impl FoldAtResolution for FoldResult {
    fn ca(&self) -> Option<f64> {
        self.converged().then_some(self.ca)
    }

    fn refined(&self) -> bool {
        self.converged()
    }
}
