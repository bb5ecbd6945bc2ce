//! `capsim steady`: the steady shape by Newton's method, with its stability.

use super::args::{RunArgs, DEFAULT_NODES};
use super::run::{
    prepare_results, report_summary, residuals_table, solver_settings, summarize, surface_file,
    write_results, Outcome,
};
use anyhow::Result;
use capsim::solve::budget::Deadline;
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::unstable_modes;
use capsim::solve::workflow::solve_steady;
use std::time::Instant;

/// Default output directory of `capsim steady`.
pub const DEFAULT_OUT: &str = "out/steady";

/// `capsim steady`; returns the status (`steady` or `failed`).
pub fn steady(args: &RunArgs) -> Result<String> {
    let keys = args.keys()?;
    let model = &keys.model;
    let spec = model.resolve(DEFAULT_NODES)?;
    keys.transient.refuse("steady (Newton's method)")?;
    let max_seconds = model.max_seconds()?;
    if let Some(every) = args.vtk_every {
        return Err(capsim::CapsimError::refused(
            "vtk_every",
            every,
            "steady has no transient to take frames of",
        )
        .into());
    }
    let out = prepare_results(&keys.out.dir(DEFAULT_OUT))?;
    let problem = spec.build()?;
    let start = Instant::now();
    let opts = NewtonOptions {
        deadline: Deadline::after_seconds(max_seconds),
        ..Default::default()
    };
    let reference = problem.reference_meridian().clone();
    let (meridian, status, reason, residuals) = match solve_steady(&problem, &reference, &opts) {
        Ok(s) => {
            let modes = match unstable_modes(&problem, &s) {
                Ok(n) => format!("{n} unstable mode(s)"),
                Err(e) => format!("stability unknown ({e})"),
            };
            let reason = format!(
                "Newton residual {:.1e}, volume multiplier {:.1e}, {modes}",
                s.residuals.last().copied().unwrap_or(f64::NAN),
                s.unknowns.multiplier,
            );
            (s.unknowns.meridian, "steady", reason, s.residuals)
        }
        Err(e) => (reference, "failed", e.to_string(), vec![]),
    };
    let outcome = Outcome {
        meridian: &meridian,
        status,
        reason,
        steps: residuals.len().saturating_sub(1),
        time: 0.0,
        solver: solver_settings(&opts, max_seconds),
    };
    let summary = summarize(&problem, &outcome, start.elapsed().as_secs_f64());
    let mut files = vec![(
        "residuals.csv",
        residuals_table(&problem, &residuals, &summary.solver),
    )];
    files.extend(surface_file(args.vtk, &problem, &meridian));
    write_results(&out, &problem, &meridian, &summary, &files)?;
    report_summary(args.json, &summary, out.path())?;
    Ok(summary.status)
}
