//! `capsim steady`, `capsim sweep` and `capsim critical`: Newton, continuation and the fold.

use super::args::{read_config, refuse_run_settings, CriticalArgs, RunArgs, SweepArgs};
use super::output::{csv_text, json_text, write_atomic};
use super::run::{print_summary, progress_bar, summarize, write_steady_results, Outcome};
use super::InputError;
use anyhow::Result;
use capsim::observables::Observables;
use capsim::problem::{Problem, ProblemSpec};
use capsim::solve::bounds::TransientBounds;
use capsim::solve::continuation::{trace_branch, Branch, ContinuationOptions};
use capsim::solve::fold::{critical_study, mesh_study_nodes, CRITICAL_NODES};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::unstable_modes;
use capsim::solve::steady::solve_steady;
use capsim::solve::transient::TransientOptions;
use capsim_report::plot::{line_chart, Curve, Frame, PALETTE};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// The problem of `spec` at Ω = `ca`.
fn problem_at(spec: &ProblemSpec, ca: f64) -> Result<Problem> {
    Ok(ProblemSpec {
        capillary_number: ca,
        ..spec.clone()
    }
    .build()?)
}

/// `capsim steady`; returns the status (`steady` or `failed`).
pub fn steady(args: &RunArgs) -> Result<String> {
    let file = read_config(&args.model.config)?;
    let spec = args.model.resolve(&file)?;
    refuse_run_settings(
        "steady (Newton's method)",
        [args.tol, args.t_max, args.burst_stretch],
        &file,
    )?;
    let out: PathBuf = args
        .out
        .clone()
        .or(file.out.clone())
        .unwrap_or_else(|| "out/steady".into());
    let problem = spec.build()?;
    let start = Instant::now();
    let opts = NewtonOptions::default();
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
    let wall = start.elapsed().as_secs_f64();
    let outcome = Outcome {
        meridian: &meridian,
        status,
        reason,
        steps: residuals.len().saturating_sub(1),
        time: 0.0,
    };
    let summary = summarize(&problem, &outcome, wall);
    write_steady_results(&out, &problem, &meridian, &summary, &residuals)?;
    if args.json {
        out!("{}", String::from_utf8(json_text(&summary)?)?);
    } else {
        print_summary(&summary, &out);
    }
    Ok(summary.status)
}

/// One row of a sweep.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SweepRow {
    pub ca: f64,
    pub deformation: Option<f64>,
    pub max_stretch: Option<f64>,
    pub equator_tension: Option<f64>,
    pub status: String,
    pub unstable_modes: Option<usize>,
}

/// Parses `a,b,c` or `start:stop:step` (stop included); range values are rounded to 12
/// significant digits, so that `0.01:0.08:0.01` gives 0.06 and not 0.060000000000000005.
fn parse_ca_list(s: &str) -> Result<Vec<f64>, InputError> {
    let bad = || {
        InputError(format!(
            "invalid ca = {s}: expected a list 0.01,0.02 or a range start:stop:step of numbers in [1e-6, 1e3]"
        ))
    };
    let values: Vec<f64> = if s.contains(':') {
        let p: Vec<f64> = s
            .split(':')
            .map(|v| v.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?;
        if p.len() != 3 || p.iter().any(|v| !v.is_finite()) || p[2] <= 0.0 || p[1] < p[0] {
            return Err(bad());
        }
        let n = ((p[1] - p[0]) / p[2] + 1e-9).floor();
        if n > 10_000.0 {
            return Err(bad());
        }
        (0..=n as usize)
            .map(|i| round_to_12_digits(p[0] + i as f64 * p[2]))
            .collect()
    } else {
        s.split(',')
            .map(|v| v.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?
    };
    let range = capsim::problem::CAPILLARY_NUMBER_RANGE;
    if values.is_empty() || values.iter().any(|v| !range.contains(v)) {
        return Err(bad());
    }
    Ok(values)
}

/// The nearest double to `v` rounded to 12 significant decimal digits.
fn round_to_12_digits(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap_or(v)
}

fn read_existing(path: &Path) -> Vec<SweepRow> {
    let Ok(mut rdr) = csv::Reader::from_path(path) else {
        return vec![];
    };
    rdr.deserialize().filter_map(|r| r.ok()).collect()
}

fn sweep_plot(rows: &[SweepRow], title: &str) -> Result<String> {
    let pts: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| r.deformation.map(|d| (r.ca, d)))
        .collect();
    let curves = vec![Curve {
        label: "D".into(),
        points: pts,
        color: PALETTE[0],
        dashed: false,
        markers: false,
    }];
    line_chart(&Frame::fitted(title, "Ω", "D", &curves), &curves)
}

fn write_sweep(out: &Path, rows: &[SweepRow], title: &str) -> Result<()> {
    write_atomic(out, "sweep.csv", &csv_text(rows)?)?;
    write_atomic(out, "sweep.json", &json_text(&rows)?)?;
    write_atomic(out, "sweep.svg", sweep_plot(rows, title)?.as_bytes())?;
    Ok(())
}

fn branch_rows(branch: &Branch) -> Vec<SweepRow> {
    branch
        .points
        .iter()
        .map(|p| SweepRow {
            ca: p.ca,
            deformation: Some(p.deformation),
            max_stretch: Some(p.max_stretch),
            equator_tension: Some(p.equator_tension),
            status: match p.unstable_modes {
                Some(0) => "steady".into(),
                Some(_) => "unstable".into(),
                None => "stability unknown".into(),
            },
            unstable_modes: p.unstable_modes,
        })
        .collect()
}

/// `capsim sweep`.
pub fn sweep(args: &SweepArgs) -> Result<()> {
    let file = read_config(&args.model.config)?;
    refuse_run_settings("sweep", [None; 3], &file)?;
    if let Some(ca) = file.ca {
        return Err(InputError(format!(
            "invalid ca = {ca} in the config file: sweep takes its Ω list from --ca"
        ))
        .into());
    }
    // --ca holds the list here: resolve the model at a placeholder Ω.
    let mut model_args = args.model.clone();
    let list = model_args.ca.take();
    let spec = model_args.resolve_with_nodes(&file, 24)?;
    let out: PathBuf = args
        .out
        .clone()
        .or(file.out.clone())
        .unwrap_or_else(|| "out/sweep".into());
    let title = format!(
        "{} {} (A/B = {:.2}), N = {}",
        spec.law.name(),
        spec.shape.kind.name(),
        spec.shape.aspect(),
        spec.discretization.nodes
    );
    if args.continuation {
        let opts = ContinuationOptions {
            ca_max: args.ca_max.unwrap_or(0.5),
            ..Default::default()
        };
        let problem = problem_at(&spec, opts.ca_start)?;
        let pb = progress_bar(args.json);
        let branch = trace_branch(&problem, &opts, &mut |p| {
            pb.set_message(format!("Ω = {:.5}  D = {:.4}", p.ca, p.deformation))
        })?;
        pb.finish_and_clear();
        let rows = branch_rows(&branch);
        write_sweep(&out, &rows, &title)?;
        return report_rows(args.json, &rows, &out);
    }
    let Some(list) = &list else {
        return Err(
            InputError("sweep needs --ca LIST|start:stop:step or --continuation".into()).into(),
        );
    };
    let values = parse_ca_list(list)?;
    let existing = if args.resume {
        read_existing(&out.join("sweep.csv"))
    } else {
        vec![]
    };
    let done: Vec<f64> = existing.iter().map(|r| r.ca).collect();
    let todo: Vec<f64> = values
        .iter()
        .copied()
        .filter(|v| !done.iter().any(|d| (d - v).abs() < 1e-12 * v.abs()))
        .collect();
    let rows = Mutex::new(existing);
    let pb = progress_bar(args.json);
    pb.set_message(format!(
        "{} of {} points to compute",
        todo.len(),
        values.len()
    ));
    let results: Vec<Result<()>> = todo
        .par_iter()
        .map(|&ca| {
            let problem = problem_at(&spec, ca)?;
            let start = problem.reference_meridian();
            let row = match solve_steady(&problem, start, &NewtonOptions::default()) {
                Ok(s) => {
                    let o = Observables::of(&problem, s.meridian());
                    let modes = unstable_modes(&problem, &s).ok();
                    SweepRow {
                        ca,
                        deformation: Some(o.deformation),
                        max_stretch: Some(o.max_stretch),
                        equator_tension: Some(o.equator_tension),
                        status: match modes {
                            Some(0) => "steady".into(),
                            Some(_) => "unstable".into(),
                            None => "stability unknown".into(),
                        },
                        unstable_modes: modes,
                    }
                }
                Err(_) => SweepRow {
                    ca,
                    deformation: None,
                    max_stretch: None,
                    equator_tension: None,
                    status: "no steady state".into(),
                    unstable_modes: None,
                },
            };
            // Written as each point completes: an interrupted sweep keeps what it finished.
            let mut guard = rows.lock().expect("no poisoning");
            guard.push(row);
            guard.sort_by(|a, b| a.ca.total_cmp(&b.ca));
            write_atomic(&out, "sweep.csv", &csv_text(&guard)?)?;
            pb.set_message(format!("{} points done", guard.len()));
            Ok(())
        })
        .collect();
    pb.finish_and_clear();
    results.into_iter().collect::<Result<Vec<_>>>()?;
    let rows = rows.into_inner().expect("no poisoning");
    write_sweep(&out, &rows, &title)?;
    report_rows(args.json, &rows, &out)
}

fn report_rows(json: bool, rows: &[SweepRow], out: &Path) -> Result<()> {
    if json {
        out!("{}", String::from_utf8(json_text(&rows)?)?);
        return Ok(());
    }
    outln!(
        "{:>10} {:>10} {:>10} {:>10}  {:>8} status",
        "ca",
        "D",
        "max λ_s",
        "σ_ss(eq)",
        "unstable"
    );
    for r in rows {
        let f = |v: Option<f64>| {
            v.map(|v| format!("{v:10.6}"))
                .unwrap_or_else(|| format!("{:>10}", "—"))
        };
        let u = r
            .unstable_modes
            .map(|v| v.to_string())
            .unwrap_or_else(|| "—".into());
        outln!(
            "{:>10.6} {} {} {}  {:>8} {}",
            r.ca,
            f(r.deformation),
            f(r.max_stretch),
            f(r.equator_tension),
            u,
            r.status
        );
    }
    outln!("files: {}/sweep.{{csv,json,svg}}", out.display());
    Ok(())
}

/// `capsim critical` output.
#[derive(Debug, Serialize)]
struct CriticalReport {
    ca_critical: Option<f64>,
    ca_critical_error: Option<f64>,
    ca_critical_richardson: Option<f64>,
    converged: bool,
    deformation_at_critical: Option<f64>,
    max_stretch_at_critical: Option<f64>,
    equator_tension_at_critical: Option<f64>,
    nodes: Vec<usize>,
    ca_critical_by_nodes: Vec<Option<f64>>,
    orders_observed: Vec<f64>,
    ca_max_reached: Option<f64>,
    transient_bounds: Option<[f64; 2]>,
    note: String,
    wall_seconds: f64,
}

/// `capsim critical`.
pub fn critical(args: &CriticalArgs) -> Result<()> {
    let file = read_config(&args.model.config)?;
    if let Some(ca) = args.model.ca.clone().or(file.ca.map(|c| c.to_string())) {
        return Err(InputError(format!(
            "invalid ca = {ca}: critical traces the steady branch from Ω = 0.002 and takes no ca"
        ))
        .into());
    }
    refuse_run_settings("critical", [None; 3], &file)?;
    if let Some(out) = &file.out {
        return Err(InputError(format!(
            "invalid out = {}: critical writes no files (use --json for its result)",
            out.display()
        ))
        .into());
    }
    let spec = args.model.resolve_with_nodes(&file, 24)?;
    let nodes: Vec<usize> = match args.model.nodes.or(file.nodes) {
        Some(n) => mesh_study_nodes(n).map_err(InputError::from)?,
        None => CRITICAL_NODES.to_vec(),
    };
    let start = Instant::now();
    let opts = ContinuationOptions {
        ca_max: args.ca_max.unwrap_or(0.5),
        ..Default::default()
    };
    let pb = progress_bar(args.json);
    let study = critical_study(&spec, &nodes, &opts, &mut |n, p| {
        pb.set_message(format!(
            "N = {n}: Ω = {:.5}, D = {:.4}",
            p.ca, p.deformation
        ))
    })?;
    let folds = study.folds();
    let finest = study.branches.last().expect("three branches");
    let fold = study.finest_fold();
    let estimate = study.estimate.as_ref();
    let mut report = CriticalReport {
        ca_critical: estimate.map(|e| e.value),
        ca_critical_error: estimate.map(|e| e.error),
        ca_critical_richardson: estimate.map(|e| e.richardson),
        converged: estimate.is_some_and(|e| e.converged),
        deformation_at_critical: fold.map(|f| f.deformation),
        max_stretch_at_critical: fold.map(|f| f.max_stretch),
        equator_tension_at_critical: fold.map(|f| f.equator_tension),
        nodes: nodes.clone(),
        ca_critical_by_nodes: folds.clone(),
        orders_observed: estimate.and_then(|e| e.order).into_iter().collect(),
        ca_max_reached: None,
        transient_bounds: None,
        note: String::new(),
        wall_seconds: 0.0,
    };
    report.note = match estimate {
        Some(e) if e.converged => "fold of the steady branch (pseudo-arclength continuation, refined by maximising Ω over the pole position); error bar = the larger of the last change and the distance to the Richardson estimate".into(),
        Some(_) => "NOT CONVERGED: the changes between resolutions do not shrink or a fold refinement stopped early; Ω_c is the finest value, its error bar is not reliable".into(),
        None => {
            report.ca_max_reached = finest.points.iter().map(|p| p.ca).reduce(f64::max);
            format!(
                "no fold found up to ca_max = {} at every resolution ({})",
                opts.ca_max, finest.end
            )
        }
    };
    if let Some(step) = args.bounds {
        pb.set_message("transient bounds");
        let guess = report.ca_critical.unwrap_or(opts.ca_max);
        let finest_n = nodes[nodes.len() - 1];
        let problem = problem_at(&spec.clone().with_nodes(finest_n), guess)?;
        let bounds =
            TransientBounds::new(&problem, 0.0, step, guess, &TransientOptions::default())?;
        let strict = bounds.strict();
        report.transient_bounds = strict.lower.zip(strict.upper).map(|(lo, hi)| [lo, hi]);
    }
    pb.finish_and_clear();
    report.wall_seconds = start.elapsed().as_secs_f64();
    if args.json {
        out!("{}", String::from_utf8(json_text(&report)?)?);
    } else {
        outln!(
            "capsim critical: {} {} (A/B = {:.3}), N = {:?}",
            spec.law.name(),
            spec.shape.kind.name(),
            spec.shape.aspect(),
            nodes
        );
        match report.ca_critical {
            Some(c) => {
                let by_n: Vec<String> = nodes
                    .iter()
                    .zip(&folds)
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
                outln!(
                    "  max λ_s at Ω_c   {:.6}",
                    report.max_stretch_at_critical.unwrap_or(f64::NAN)
                );
                outln!(
                    "  σ_ss(eq) at Ω_c  {:.6}",
                    report.equator_tension_at_critical.unwrap_or(f64::NAN)
                );
                if !report.converged {
                    outln!("  {}", report.note);
                }
            }
            None => outln!("  {}", report.note),
        }
        if let Some([lo, hi]) = report.transient_bounds {
            outln!("  transient bounds {lo:.4} < Ω_c < {hi:.4}");
        }
        outln!("  wall time        {:.2} s", report.wall_seconds);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_values_are_the_decimals_typed() {
        let v = parse_ca_list("0.01:0.08:0.01").unwrap();
        assert_eq!(v.len(), 8);
        assert_eq!(v[5], 0.06);
        assert_eq!(format!("{}", v[2]), "0.03");
        assert_eq!(v[7], 0.08);
    }

    #[test]
    fn bad_ranges_are_refused() {
        for bad in [
            "0.01:nan:0.01",
            "0.01:0.02:0",
            "0.02:0.01:0.01",
            "0.01:inf:1",
            "1e-9",
            "a,b",
        ] {
            assert!(parse_ca_list(bad).is_err(), "{bad}");
        }
    }
}
