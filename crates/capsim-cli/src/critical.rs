//! `capsim critical`: the critical capillary number Ω_c (the fold of the steady branch) by a
//! mesh study, with the paper-style transient bounds on request. Writes no files.

use super::args::{layered, names, read_config, BoundsKey, CaMaxKey, CriticalArgs, OutKey};
use super::output::json_text;
use super::provenance::Provenance;
use super::run::{progress_bar, solver_settings};
use super::sweep::{problem_at, problem_record};
use super::InputError;
use anyhow::Result;
use capsim::problem::ProblemSpec;
use capsim::solve::bounds::TransientBounds;
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::ContinuationOptions;
use capsim::solve::critical::{critical_study, mesh_study_nodes, CriticalStudy, CRITICAL_NODES};
use capsim::solve::fold::{Fold, BRACKET_TOLERANCE};
use capsim::solve::transient::TransientOptions;
use capsim::CapsimError;
use capsim_front::keys::model2d::Model2dKeys;
use serde::Serialize;
use std::time::Instant;

/// `capsim critical` output.
#[derive(Debug, Serialize)]
struct CriticalReport {
    ca_critical: Option<f64>,
    ca_critical_error: Option<f64>,
    ca_critical_richardson: Option<f64>,
    converged: bool,
    /// The resolutions agreed within the accuracy floor (no order observable).
    converged_at_floor: bool,
    deformation_at_critical: Option<f64>,
    max_stretch_at_critical: Option<f64>,
    equator_tension_at_critical: Option<f64>,
    nodes: Vec<usize>,
    ca_critical_by_nodes: Vec<Option<f64>>,
    /// Estimated Ω_max − Ω_c at each resolution's fold (the last parabola of the maximisation).
    fold_gap_by_nodes: Vec<Option<f64>>,
    /// Whether the fold converged at each resolution (the maximisation of Ω over the pole
    /// position, then the extended system to the same point).
    fold_converged_by_nodes: Vec<Option<bool>>,
    /// The extended system's final residual at each resolution's fold (None: not solved).
    fold_residual_by_nodes: Vec<Option<f64>>,
    /// Why a resolution's fold did not converge (empty when it did).
    fold_failure_by_nodes: Vec<Option<String>>,
    /// D at the fold at each resolution, and its error bar by the same rule as Ω_c.
    deformation_at_critical_by_nodes: Vec<Option<f64>>,
    deformation_at_critical_error: Option<f64>,
    /// The shape δb/δa of the fold's null vector at each resolution.
    fold_mode_by_nodes: Vec<Option<f64>>,
    /// Why the resolutions are not the same fold, when Ω_c converges but D or the null vector
    /// do not (then `converged` is false).
    same_fold_disagreement: Option<String>,
    orders_observed: Vec<f64>,
    ca_max_reached: Option<f64>,
    transient_bounds: Option<[f64; 2]>,
    note: String,
    wall_seconds: f64,
    /// The problem (its `discretization.nodes` is the finest of `nodes`; no capillary number).
    problem: serde_json::Value,
    solver: serde_json::Value,
    provenance: Provenance,
}

/// Accepted spacing of the transient bounds in Ω: finer than 1e-4 resolves nothing that the
/// fold's error bar does not give, at the cost of transients that slow down near the fold.
const BOUNDS_RANGE: std::ops::RangeInclusive<f64> = 1e-4..=0.1;

/// The exit status of a study: 0 converged, 3 a fold without a converged error bar, 4 no fold.
pub fn exit_status(converged: bool, found: bool) -> u8 {
    match (converged, found) {
        (true, _) => 0,
        (false, true) => 3,
        (false, false) => 4,
    }
}

/// A property of each resolution's fold (`None` where there is no fold).
fn fold_records<T>(study: &CriticalStudy, property: impl Fn(&Fold) -> T) -> Vec<Option<T>> {
    study
        .branches
        .iter()
        .map(|b| b.fold.as_ref().map(&property))
        .collect()
}

/// What the flags over the file resolve to.
struct CriticalPlan {
    spec: ProblemSpec,
    nodes: Vec<usize>,
    opts: ContinuationOptions,
    bounds: Option<f64>,
    max_seconds: f64,
}

fn plan(args: &CriticalArgs) -> Result<CriticalPlan> {
    let table = read_config(
        &args.model.config,
        &[
            names::<Model2dKeys>(),
            names::<CaMaxKey>(),
            names::<BoundsKey>(),
            names::<OutKey>(),
        ],
    )?;
    let model = layered(&args.model.keys, &table)?;
    model
        .refuse_ca("critical traces the steady branch from Ω = 0.002 and takes no ca")
        .map_err(InputError::from)?;
    let ca_max = layered(&args.ca_max, &table)?.get()?;
    let bounds = layered(&args.bounds, &table)?.bounds.map(|b| b.get());
    if let Some(out) = &layered(&OutKey::default(), &table)?.out {
        return Err(InputError(format!(
            "invalid out = {}: critical writes no files (use --json for its result)",
            out.path().display()
        ))
        .into());
    }
    let spec = model.resolve(24).map_err(InputError::from)?;
    let nodes: Vec<usize> = match model.nodes {
        Some(n) => mesh_study_nodes(n.get()).map_err(InputError::from)?,
        None => CRITICAL_NODES.to_vec(),
    };
    if let Some(step) = bounds.filter(|s| !BOUNDS_RANGE.contains(s)) {
        return Err(InputError(format!(
            "invalid bounds = {step}: expected a spacing in Ω in [1e-4, 0.1]"
        ))
        .into());
    }
    let max_seconds = model.max_seconds().map_err(InputError::from)?;
    // The study reports folds, not the stability of the branch points.
    let opts = ContinuationOptions {
        stability: false,
        ..ContinuationOptions::bounded(ca_max.unwrap_or(0.5), Deadline::after_seconds(max_seconds))
    };
    Ok(CriticalPlan {
        spec,
        nodes,
        opts,
        bounds,
        max_seconds,
    })
}

/// A failed study (a budget, or no branch at all) is a result too: status 4.
fn failed(args: &CriticalArgs, plan: &CriticalPlan, e: &CapsimError) -> Result<u8> {
    if args.json {
        let failed = serde_json::json!({
            "status": "failed",
            "reason": e.to_string(),
            "nodes": plan.nodes,
            "problem": problem_record(&plan.spec),
            "solver": solver_settings(&plan.opts, plan.max_seconds),
            "provenance": Provenance::current(),
        });
        out!("{}", String::from_utf8(json_text(&failed)?)?);
    } else {
        outln!("capsim critical: failed ({e})");
    }
    Ok(4)
}

impl CriticalReport {
    /// The report of a study made by `plan` (its note, bounds and wall time still to come).
    fn of(study: &CriticalStudy, plan: &CriticalPlan) -> Self {
        let (spec, nodes) = (&plan.spec, &plan.nodes);
        let fold = study.finest_fold();
        let estimate = study.estimate.as_ref();
        CriticalReport {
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
            fold_converged_by_nodes: fold_records(study, |f| f.refined),
            fold_residual_by_nodes: fold_records(study, |f| f.residual)
                .into_iter()
                .map(Option::flatten)
                .collect(),
            fold_failure_by_nodes: fold_records(study, |f| f.failure.clone()),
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
            solver: solver_settings(&plan.opts, plan.max_seconds),
            provenance: Provenance::current(),
        }
    }

    /// The note: how Ω_c and its error bar were found, or why they are not reliable.
    fn annotate(&mut self, study: &CriticalStudy, plan: &CriticalPlan) {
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
                    .zip(&plan.nodes)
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
                    plan.opts.ca_max, finest.end
                )
            }
        };
    }

    /// The paper-style transient bounds at the finest resolution, spaced `step` in Ω.
    fn bound(&mut self, plan: &CriticalPlan, step: f64) -> Result<()> {
        let guess = self.ca_critical.unwrap_or(plan.opts.ca_max);
        let finest_n = plan.nodes[plan.nodes.len() - 1];
        let problem = problem_at(&plan.spec.clone().with_nodes(finest_n), guess)?;
        let transient = TransientOptions {
            deadline: plan.opts.newton.deadline,
            ..Default::default()
        };
        let bounds = TransientBounds::new(&problem, 0.0, step, guess, &transient)?;
        let strict = bounds.strict();
        self.transient_bounds = strict.lower.zip(strict.upper).map(|(lo, hi)| [lo, hi]);
        Ok(())
    }
}

/// `capsim critical`.
pub fn critical(args: &CriticalArgs) -> Result<u8> {
    let plan = plan(args)?;
    let start = Instant::now();
    let pb = progress_bar(args.json);
    let study = critical_study(&plan.spec, &plan.nodes, &plan.opts, &mut |n, p| {
        pb.set_message(format!(
            "N = {n}: Ω = {:.5}, D = {:.4}",
            p.ca, p.deformation
        ))
    });
    let study = match study {
        Ok(study) => study,
        Err(e) => {
            pb.finish_and_clear();
            return failed(args, &plan, &e);
        }
    };
    let mut report = CriticalReport::of(&study, &plan);
    report.annotate(&study, &plan);
    if let Some(step) = plan.bounds {
        pb.set_message("transient bounds");
        report.bound(&plan, step)?;
    }
    pb.finish_and_clear();
    report.wall_seconds = start.elapsed().as_secs_f64();
    if args.json {
        out!("{}", String::from_utf8(json_text(&report)?)?);
    } else {
        print_report(&report, &plan);
    }
    Ok(exit_status(report.converged, report.ca_critical.is_some()))
}

/// The report on the terminal.
fn print_report(report: &CriticalReport, plan: &CriticalPlan) {
    let spec = &plan.spec;
    outln!(
        "capsim critical: {} {} (A/B = {:.3}), N = {:?}",
        spec.law.name(),
        spec.shape.kind.name(),
        spec.shape.aspect(),
        plan.nodes
    );
    match report.ca_critical {
        Some(c) => print_fold(report, plan, c),
        None => outln!("  {}", report.note),
    }
    if let Some([lo, hi]) = report.transient_bounds {
        outln!("  transient bounds {lo:.4} < Ω_c < {hi:.4}");
    }
    outln!("  wall time        {:.2} s", report.wall_seconds);
}

/// The fold's lines of the report: Ω_c by resolution, Richardson, the fold's shape.
fn print_fold(report: &CriticalReport, plan: &CriticalPlan, c: f64) {
    let by_n: Vec<String> = plan
        .nodes
        .iter()
        .zip(&report.ca_critical_by_nodes)
        .map(|(n, f)| match f {
            Some(v) => format!("N = {n}: {v:.9}"),
            None => format!("N = {n}: no fold"),
        })
        .collect();
    let verdict = if report.converged {
        ""
    } else {
        " NOT CONVERGED"
    };
    outln!(
        "  Ω_c              {c:.7} ± {:.1e}{verdict}  ({})",
        report.ca_critical_error.unwrap_or(f64::NAN),
        by_n.join(", ")
    );
    match report.orders_observed.first() {
        _ if report.converged_at_floor => {
            outln!("  Richardson       — (the resolutions agree within the accuracy floor)")
        }
        Some(p) => outln!(
            "  Richardson       {:.7} (observed order {p:.2})",
            report.ca_critical_richardson.unwrap_or(f64::NAN)
        ),
        None => outln!("  Richardson       — (no order observed: equal values)"),
    }
    outln!(
        "  D at Ω_c         {:.6}",
        report.deformation_at_critical.unwrap_or(f64::NAN)
    );
    let stretch = if plan.spec.law.is_fluid() {
        "a/A at Ω_c     "
    } else {
        "max λ_s at Ω_c "
    };
    outln!(
        "  {stretch}  {:.6}",
        report.max_stretch_at_critical.unwrap_or(f64::NAN)
    );
    if let Some(t) = report.equator_tension_at_critical {
        outln!("  σ_ss(eq) at Ω_c  {t:.6}");
    }
    if !report.converged {
        outln!("  {}", report.note);
    }
}
