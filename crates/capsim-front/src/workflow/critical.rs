//! The critical capillary number Ω_c: the fold of the steady branch traced at several
//! resolutions, its error bar by the one rule of the resolution study, and optionally the
//! paper's bracketing by transient runs.

use crate::keys::model2d::Model2dKeys;
use crate::records::critical::{problem_record, CriticalFailure, CriticalRecord};
use crate::records::provenance::Provenance;
use crate::records::solver_record;
use crate::workflow::sweep::problem_at;
use crate::CapsimError;
use capsim::problem::ProblemSpec;
use capsim::solve::bounds::TransientBounds;
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::{BranchPoint, ContinuationOptions};
use capsim::solve::critical::{critical_study, mesh_study_nodes, CriticalStudy, CRITICAL_NODES};
use capsim::solve::transient::TransientOptions;
use std::time::Instant;

/// Accepted spacing of the transient bounds in Ω: finer than 1e-4 resolves nothing that the
/// fold's error bar does not give, at the cost of transients that slow down near the fold.
const BOUNDS_RANGE: std::ops::RangeInclusive<f64> = 1e-4..=0.1;

/// The finest resolution of the study when the keys give none.
pub const CRITICAL_DEFAULT_NODES: usize = 24;

/// The exit status of a study: 0 converged, 3 a fold without a converged error bar, 4 no fold.
pub fn exit_status(converged: bool, found: bool) -> u8 {
    match (converged, found) {
        (true, _) => 0,
        (false, true) => 3,
        (false, false) => 4,
    }
}

/// A study, checked: the problem, its resolutions, the continuation's settings, the bounds.
pub struct CriticalPlan {
    /// The problem (at its finest resolution).
    pub spec: ProblemSpec,
    /// The resolutions N of the study, coarsest first.
    pub nodes: Vec<usize>,
    /// The continuation's settings (no stability of the branch points: the study reports
    /// folds).
    pub opts: ContinuationOptions,
    /// The spacing in Ω of the transient bounds, when asked for.
    pub bounds: Option<f64>,
    /// The time limit, s, as recorded.
    pub max_seconds: f64,
}

impl CriticalPlan {
    /// The study of `model` (its Ω refused: the branch starts at Ω = 0.002) up to `ca_max`
    /// (default 0.5): resolutions 16, 20, 24, or N/2, 3N/4, N when the keys give nodes = N;
    /// stopped at `deadline`, the time limit of `max_seconds`.
    pub fn new(
        model: &Model2dKeys,
        ca_max: Option<f64>,
        bounds: Option<f64>,
        (deadline, max_seconds): (Deadline, f64),
    ) -> Result<CriticalPlan, CapsimError> {
        model.refuse_ca("critical traces the steady branch from Ω = 0.002 and takes no ca")?;
        let spec = model.resolve(CRITICAL_DEFAULT_NODES)?;
        let nodes: Vec<usize> = match model.nodes {
            Some(n) => mesh_study_nodes(n.get())?,
            None => CRITICAL_NODES.to_vec(),
        };
        if let Some(step) = bounds.filter(|s| !BOUNDS_RANGE.contains(s)) {
            return Err(CapsimError::invalid(
                "bounds",
                step,
                "a spacing in Ω in [1e-4, 0.1]",
            ));
        }
        let opts = ContinuationOptions {
            stability: false,
            ..ContinuationOptions::bounded(ca_max.unwrap_or(0.5), deadline)
        };
        Ok(CriticalPlan {
            spec,
            nodes,
            opts,
            bounds,
            max_seconds,
        })
    }

    /// The record of a study that failed (a budget, or no branch at all): status 4.
    pub fn failure(&self, e: &CapsimError, provenance: Provenance) -> CriticalFailure {
        CriticalFailure {
            status: "failed",
            reason: e.to_string(),
            nodes: self.nodes.clone(),
            problem: problem_record(&self.spec),
            solver: solver_record(&self.opts, self.max_seconds),
            provenance,
        }
    }
}

/// What `progress` is told: a branch point at resolution N, or the start of the bounds.
pub enum CriticalProgress<'a> {
    /// A point of the branch at N nodes.
    Point(usize, &'a BranchPoint),
    /// The transient bounds begin.
    Bounds,
}

/// A study's results: the branches and folds, and the record.
pub struct CriticalDone {
    /// The study (each resolution's branch and fold).
    pub study: CriticalStudy,
    /// Its record, with the bounds and the wall time.
    pub record: CriticalRecord,
}

/// The study of `plan`.
pub fn critical(
    plan: &CriticalPlan,
    provenance: Provenance,
    progress: &mut dyn FnMut(CriticalProgress),
) -> Result<CriticalDone, CapsimError> {
    let start = Instant::now();
    let study = critical_study(&plan.spec, &plan.nodes, &plan.opts, &mut |n, p| {
        progress(CriticalProgress::Point(n, p))
    })?;
    let solver = solver_record(&plan.opts, plan.max_seconds);
    let mut record = CriticalRecord::of(&study, &plan.spec, plan.opts.ca_max, solver, provenance);
    if let Some(step) = plan.bounds {
        progress(CriticalProgress::Bounds);
        bound(&mut record, plan, step)?;
    }
    record.wall_seconds = start.elapsed().as_secs_f64();
    Ok(CriticalDone { study, record })
}

/// The paper-style transient bounds at the finest resolution, spaced `step` in Ω.
fn bound(record: &mut CriticalRecord, plan: &CriticalPlan, step: f64) -> Result<(), CapsimError> {
    let guess = record.ca_critical.unwrap_or(plan.opts.ca_max);
    let finest_n = plan.nodes[plan.nodes.len() - 1];
    let problem = problem_at(&plan.spec.clone().with_nodes(finest_n), guess)?;
    let transient = TransientOptions {
        deadline: plan.opts.newton.deadline,
        ..Default::default()
    };
    let bounds = TransientBounds::new(&problem, 0.0, step, guess, &transient)?;
    let strict = bounds.strict();
    record.transient_bounds = strict.lower.zip(strict.upper).map(|(lo, hi)| [lo, hi]);
    Ok(())
}
