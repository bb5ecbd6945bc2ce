//! The record of a critical capillary number's mesh study (`capsim critical --json`,
//! `capsim.Critical.to_dict()`): Ω_c with its error bar, the fold at each resolution, the note
//! on how it was found, the problem, the solver, the provenance.

use super::provenance::Provenance;
use capsim::problem::ProblemSpec;
use capsim::solve::critical::CriticalStudy;
use capsim::solve::fold::{Fold, BRACKET_TOLERANCE};
use serde::Serialize;
use serde_json::Value;

/// A problem as the studies record it: without Ω (a study traces the branch or takes its Ω
/// from a list).
pub fn problem_record(spec: &ProblemSpec) -> Value {
    let mut v = serde_json::to_value(spec).unwrap_or_default();
    if let Some(map) = v.as_object_mut() {
        map.remove("capillary_number");
    }
    v
}

/// A study that failed (a budget, or no branch at all): `capsim critical --json`'s result.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalFailure {
    pub status: &'static str,
    pub reason: String,
    pub nodes: Vec<usize>,
    pub problem: Value,
    pub solver: Value,
    pub provenance: Provenance,
}

/// `capsim critical --json` and `capsim.Critical.to_dict()`.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalRecord {
    pub ca_critical: Option<f64>,
    pub ca_critical_error: Option<f64>,
    pub ca_critical_richardson: Option<f64>,
    pub converged: bool,
    /// The resolutions agreed within the accuracy floor (no order observable).
    pub converged_at_floor: bool,
    pub deformation_at_critical: Option<f64>,
    pub max_stretch_at_critical: Option<f64>,
    pub equator_tension_at_critical: Option<f64>,
    pub nodes: Vec<usize>,
    pub ca_critical_by_nodes: Vec<Option<f64>>,
    /// Estimated Ω_max − Ω_c at each resolution's fold (the last parabola of the maximisation).
    pub fold_gap_by_nodes: Vec<Option<f64>>,
    /// Whether the fold converged at each resolution (the maximisation of Ω over the pole
    /// position, then the extended system to the same point).
    pub fold_converged_by_nodes: Vec<Option<bool>>,
    /// The extended system's final residual at each resolution's fold (None: not solved).
    pub fold_residual_by_nodes: Vec<Option<f64>>,
    /// Why a resolution's fold did not converge (empty when it did).
    pub fold_failure_by_nodes: Vec<Option<String>>,
    /// D at the fold at each resolution, and its error bar by the same rule as Ω_c.
    pub deformation_at_critical_by_nodes: Vec<Option<f64>>,
    pub deformation_at_critical_error: Option<f64>,
    /// The shape δb/δa of the fold's null vector at each resolution.
    pub fold_mode_by_nodes: Vec<Option<f64>>,
    /// Why the resolutions are not the same fold, when Ω_c converges but D or the null vector
    /// do not (then `converged` is false).
    pub same_fold_disagreement: Option<String>,
    pub orders_observed: Vec<f64>,
    pub ca_max_reached: Option<f64>,
    pub transient_bounds: Option<[f64; 2]>,
    pub note: String,
    /// Why Ω_c is not reliable (none when the study converged).
    pub reason: Option<String>,
    pub wall_seconds: f64,
    /// The problem (its `discretization.nodes` is the finest of `nodes`; no capillary number).
    pub problem: Value,
    pub solver: Value,
    pub provenance: Provenance,
}

/// A property of each resolution's fold (`None` where there is no fold).
fn fold_records<T>(study: &CriticalStudy, property: impl Fn(&Fold) -> T) -> Vec<Option<T>> {
    study
        .branches
        .iter()
        .map(|b| b.fold.as_ref().map(&property))
        .collect()
}

impl CriticalRecord {
    /// The record of a study of `spec` at the resolutions `nodes`, up to `ca_max`, with the
    /// solver's settings `solver` (its bounds and wall time still to come).
    pub fn of(
        study: &CriticalStudy,
        spec: &ProblemSpec,
        ca_max: f64,
        solver: Value,
        provenance: Provenance,
    ) -> Self {
        let nodes = &study.nodes;
        let fold = study.finest_fold();
        let estimate = study.estimate.as_ref();
        let mut record = CriticalRecord {
            ca_critical: estimate.map(|e| e.value),
            ca_critical_error: estimate.map(|e| e.error),
            ca_critical_richardson: estimate.map(|e| e.richardson),
            converged: estimate.is_some_and(|e| e.converged),
            converged_at_floor: estimate.is_some_and(|e| e.converged && e.at_floor),
            deformation_at_critical: fold.map(|f| f.deformation),
            max_stretch_at_critical: fold.map(|f| f.max_stretch),
            equator_tension_at_critical: fold
                .filter(|_| !spec.law.is_fluid())
                .map(|f| f.equator_tension),
            nodes: nodes.clone(),
            ca_critical_by_nodes: study.folds(),
            fold_gap_by_nodes: fold_records(study, |f| f.ca_gap),
            fold_converged_by_nodes: fold_records(study, |f| f.refined()),
            fold_residual_by_nodes: fold_records(study, |f| f.residual)
                .into_iter()
                .map(Option::flatten)
                .collect(),
            fold_failure_by_nodes: fold_records(study, |f| f.failure().to_string()),
            deformation_at_critical_by_nodes: fold_records(study, |f| f.deformation),
            deformation_at_critical_error: study.deformation.as_ref().map(|e| e.error),
            fold_mode_by_nodes: fold_records(study, |f| f.mode)
                .into_iter()
                .map(Option::flatten)
                .collect(),
            same_fold_disagreement: study.disagreement.clone(),
            orders_observed: estimate.and_then(|e| e.order).into_iter().collect(),
            ca_max_reached: None,
            transient_bounds: None,
            note: String::new(),
            wall_seconds: 0.0,
            problem: problem_record(&spec.clone().with_nodes(*nodes.last().unwrap_or(&0))),
            solver,
            provenance,
            reason: None,
        };
        record.annotate(study, ca_max);
        record
    }

    /// The note: how Ω_c and its error bar were found, or why they are not reliable.
    fn annotate(&mut self, study: &CriticalStudy, ca_max: f64) {
        let unreliable = "Ω_c is the finest value, its error bar is not reliable";
        self.note = match study.estimate.as_ref() {
            Some(e) if e.converged => format!(
                "fold of the steady branch (pseudo-arclength continuation, the maximum of Ω over \
                 the pole position a by Brent's method to a bracket of {BRACKET_TOLERANCE:e}·a, \
                 then Newton on the extended system of the fold from there, residual in \
                 fold_residual_by_nodes); {}",
                if e.at_floor {
                    "the resolutions agree within the accuracy floor: error bar = the larger of \
                     the changes and the floor (1e-8 relative)"
                } else {
                    "error bar = the larger of the last change and the distance to the \
                     Richardson estimate"
                }
            ),
            Some(_) if study.disagreement.is_some() => format!(
                "NOT CONVERGED: {}; {unreliable}",
                study.disagreement.as_deref().unwrap_or_default()
            ),
            Some(_) if self.fold_converged_by_nodes.contains(&Some(false)) => {
                let failures: Vec<String> = self
                    .fold_failure_by_nodes
                    .iter()
                    .zip(&study.nodes)
                    .filter_map(|(f, n)| {
                        f.as_ref()
                            .filter(|f| !f.is_empty())
                            .map(|f| format!("N = {n}: {f}"))
                    })
                    .collect();
                format!(
                    "NOT CONVERGED: the fold did not converge at some resolution ({}); \
                     {unreliable}",
                    failures.join("; ")
                )
            }
            Some(_) => format!(
                "NOT CONVERGED: the changes between resolutions do not shrink; {unreliable}"
            ),
            None => {
                let finest = study.branches.last().expect("three branches");
                self.ca_max_reached = finest.points.iter().map(|p| p.ca).reduce(f64::max);
                format!(
                    "no fold found up to ca_max = {} at every resolution ({})",
                    ca_max, finest.end
                )
            }
        };
        self.reason = match (study.estimate.as_ref(), &study.disagreement) {
            (_, Some(d)) => Some(d.clone()),
            (Some(e), None) if e.converged => None,
            (Some(_), None) => Some("the mesh study did not converge".to_string()),
            (None, None) => Some("no fold at every resolution".to_string()),
        };
    }
}

/// A fold of the steady branch (`capsim.Branch.fold`): Ω_c, D, the largest stretch and σ_ss
/// at the equator there (none for a drop), whether its refinement converged and why not.
#[derive(Debug, Clone, Serialize)]
pub struct FoldRecord {
    pub ca: f64,
    pub deformation: f64,
    pub max_stretch: f64,
    pub equator_tension: Option<f64>,
    pub refined: bool,
    pub failure: String,
}

impl FoldRecord {
    /// The record of `fold` (of a drop when `fluid`).
    pub fn of(f: &Fold, fluid: bool) -> Self {
        FoldRecord {
            ca: f.ca,
            deformation: f.deformation,
            max_stretch: f.max_stretch,
            equator_tension: (!fluid).then_some(f.equator_tension),
            refined: f.refined(),
            failure: f.failure().to_string(),
        }
    }
}
