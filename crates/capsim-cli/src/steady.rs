//! `capsim steady`: the steady shape by Newton's method, with its stability.

use super::args::{RunArgs, DEFAULT_NODES};
use super::run::{report_summary, summarize, Outcome};
use anyhow::Result;
use capsim::solve::budget::Deadline;
use capsim::solve::newton::NewtonOptions;
use capsim_front::files::run2d::{prepare_results, residuals_table, surface_file, write_results};
use capsim_front::records::solver_record;
use capsim_front::workflow::steady2d::steady;
use std::time::Instant;

/// Default output directory of `capsim steady`.
pub const DEFAULT_OUT: &str = "out/steady";

/// `capsim steady`; returns the status (`steady` or `failed`).
pub fn steady_command(args: &RunArgs) -> Result<String> {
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
    let (meridian, status, reason, residuals) = match steady(&problem, &opts) {
        Ok(s) => {
            let reason = s.reason();
            (
                s.state.unknowns.meridian,
                "steady",
                reason,
                s.state.residuals,
            )
        }
        Err(e) => (
            problem.reference_meridian().clone(),
            "failed",
            e.to_string(),
            vec![],
        ),
    };
    let outcome = Outcome {
        meridian: &meridian,
        status,
        reason,
        steps: residuals.len().saturating_sub(1),
        time: 0.0,
        solver: solver_record(&opts, max_seconds),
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
