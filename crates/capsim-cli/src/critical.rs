//! `capsim critical`: the critical capillary number Ω_c (the fold of the steady branch) by a
//! mesh study, with the paper-style transient bounds on request. Writes no files.

use super::args::{layered, names, read_config, BoundsKey, CaMaxKey, CriticalArgs, OutKey};
use super::output::json_text;
use super::provenance::Provenance;
use super::run::{progress_bar, solver_settings};
use anyhow::Result;
use capsim::problem::ProblemSpec;
use capsim::solve::bounds::TransientBounds;
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::ContinuationOptions;
use capsim::solve::critical::{critical_study, mesh_study_nodes, CRITICAL_NODES};
use capsim::solve::transient::TransientOptions;
use capsim::CapsimError;
use capsim_front::keys::model2d::Model2dKeys;
use capsim_front::records::critical::{problem_record, CriticalFailure, CriticalRecord};
use capsim_front::workflow::sweep::problem_at;
use std::time::Instant;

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
    model.refuse_ca("critical traces the steady branch from Ω = 0.002 and takes no ca")?;
    let ca_max = layered(&args.ca_max, &table)?.get()?;
    let bounds = layered(&args.bounds, &table)?.bounds.map(|b| b.get());
    if let Some(out) = &layered(&OutKey::default(), &table)?.out {
        return Err(CapsimError::refused(
            "out",
            out.path().display(),
            "critical writes no files (use --json for its result)",
        )
        .into());
    }
    let spec = model.resolve(24)?;
    let nodes: Vec<usize> = match model.nodes {
        Some(n) => mesh_study_nodes(n.get())?,
        None => CRITICAL_NODES.to_vec(),
    };
    if let Some(step) = bounds.filter(|s| !BOUNDS_RANGE.contains(s)) {
        return Err(CapsimError::invalid("bounds", step, "a spacing in Ω in [1e-4, 0.1]").into());
    }
    let max_seconds = model.max_seconds()?;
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
        let failed = CriticalFailure {
            status: "failed",
            reason: e.to_string(),
            nodes: plan.nodes.clone(),
            problem: problem_record(&plan.spec),
            solver: solver_settings(&plan.opts, plan.max_seconds),
            provenance: Provenance::current(),
        };
        out!("{}", String::from_utf8(json_text(&failed)?)?);
    } else {
        outln!("capsim critical: failed ({e})");
    }
    Ok(4)
}

/// The paper-style transient bounds at the finest resolution, spaced `step` in Ω.
fn bound(record: &mut CriticalRecord, plan: &CriticalPlan, step: f64) -> Result<()> {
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
    let solver = solver_settings(&plan.opts, plan.max_seconds);
    let mut report = CriticalRecord::of(
        &study,
        &plan.spec,
        plan.opts.ca_max,
        solver,
        Provenance::current(),
    );
    if let Some(step) = plan.bounds {
        pb.set_message("transient bounds");
        bound(&mut report, &plan, step)?;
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
fn print_report(report: &CriticalRecord, plan: &CriticalPlan) {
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
fn print_fold(report: &CriticalRecord, plan: &CriticalPlan, c: f64) {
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
