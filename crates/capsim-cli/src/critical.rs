//! `capsim critical`: the critical capillary number Ω_c (the fold of the steady branch) by a
//! mesh study, with the paper-style transient bounds on request. Writes no files.

use super::args::{layered, names, read_config, BoundsKey, CaMaxKey, CriticalArgs, OutKey};
use super::output::json_text;
use super::provenance::Provenance;
use super::run::progress_bar;
use anyhow::Result;
use capsim::solve::budget::Deadline;
use capsim::CapsimError;
use capsim_front::keys::model2d::Model2dKeys;
use capsim_front::records::critical::CriticalRecord;
use capsim_front::workflow::critical::{
    critical as run_study, exit_status, CriticalPlan, CriticalProgress,
};

/// The study's plan from the flags over the file.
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
    let max_seconds = model.max_seconds()?;
    let budget = (Deadline::after_seconds(max_seconds), max_seconds);
    Ok(CriticalPlan::new(&model, ca_max, bounds, budget)?)
}

/// `capsim critical`.
pub fn critical(args: &CriticalArgs) -> Result<u8> {
    let plan = plan(args)?;
    let pb = progress_bar(args.json);
    let done = run_study(&plan, Provenance::current(), &mut |p| match p {
        CriticalProgress::Point(n, p) => pb.set_message(format!(
            "N = {n}: Ω = {:.5}, D = {:.4}",
            p.ca, p.deformation
        )),
        CriticalProgress::Bounds => pb.set_message("transient bounds"),
    });
    pb.finish_and_clear();
    let report = match done {
        Ok(done) => done.record,
        // A failed study (a budget, or no branch at all) is a result too: status 4.
        Err(e) if args.json => {
            let failed = plan.failure(&e, Provenance::current());
            out!("{}", String::from_utf8(json_text(&failed)?)?);
            return Ok(4);
        }
        Err(e) => {
            outln!("capsim critical: failed ({e})");
            return Ok(4);
        }
    };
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
