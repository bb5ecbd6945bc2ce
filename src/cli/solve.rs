//! `capsim steady`, `capsim sweep` and `capsim critical`: Newton, continuation and the fold.

use super::args::{read_config, CriticalArgs, Model, RunArgs, SweepArgs};
use super::output::{csv_text, json_text, write_atomic};
use super::plot::{line_chart, Curve, Frame, PALETTE};
use super::run::{print_summary, progress_bar, summarize, write_steady_results, Outcome};
use super::InputError;
use anyhow::Result;
use capsim::continuation::{trace_branch, unstable_modes, Branch, ContinuationOptions};
use capsim::model::Problem;
use capsim::steady::{solve_steady, SteadyOptions};
use capsim::transient::{run_transient, Status, TransientOptions};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

fn problem_at(model: &Model, ca: f64, nodes: usize) -> Result<Problem> {
    Ok(Problem::new(model.shape, model.law.clone_box(), ca, nodes)?
        .with_paper_qs_factor(model.paper_qs_factor))
}

/// `capsim steady`.
pub fn steady(args: &RunArgs) -> Result<()> {
    let file = read_config(&args.model.config)?;
    let model = args.model.resolve(&file)?;
    let _ = args.transient_options(&file)?;
    let out: PathBuf = args
        .out
        .clone()
        .or(file.out.clone())
        .unwrap_or_else(|| "out/steady".into());
    let problem = problem_at(&model, model.ca, model.nodes)?;
    let start = Instant::now();
    let (x0, r0) = problem.reference_positions();
    let opts = SteadyOptions::default();
    let (x, r, status, reason, residuals) = match solve_steady(&problem, &x0, &r0, &opts) {
        Ok(s) => {
            let modes = unstable_modes(&problem, &s.packed(), &s.jacobian);
            let reason = format!(
                "Newton residual {:.1e}, volume multiplier {:.1e}, {} unstable mode(s)",
                s.residuals.last().copied().unwrap_or(f64::NAN),
                s.multiplier,
                modes
            );
            (s.x, s.r, "steady", reason, s.residuals)
        }
        Err(e) => (x0, r0, "failed", e.to_string(), vec![]),
    };
    let wall = start.elapsed().as_secs_f64();
    let outcome = Outcome {
        x: &x,
        r: &r,
        status,
        reason,
        steps: residuals.len().saturating_sub(1),
        time: 0.0,
    };
    let summary = summarize(&problem, &model, &outcome, wall);
    write_steady_results(&out, &problem, &x, &r, &summary, &residuals)?;
    if args.json {
        print!("{}", String::from_utf8(json_text(&summary)?)?);
    } else {
        print_summary(&summary, &out);
    }
    Ok(())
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

/// Parses `a,b,c` or `start:stop:step`.
fn parse_ca_list(s: &str) -> Result<Vec<f64>, InputError> {
    let bad = || {
        InputError(format!(
            "invalid ca = {s}: expected a list 0.01,0.02 or a range start:stop:step of numbers > 0"
        ))
    };
    let values: Vec<f64> = if s.contains(':') {
        let p: Vec<f64> = s
            .split(':')
            .map(|v| v.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?;
        if p.len() != 3 || p[2].is_nan() || p[2] <= 0.0 || p[1] < p[0] {
            return Err(bad());
        }
        let n = ((p[1] - p[0]) / p[2] + 1e-9).floor() as usize;
        if n > 10_000 {
            return Err(bad());
        }
        (0..=n).map(|i| p[0] + i as f64 * p[2]).collect()
    } else {
        s.split(',')
            .map(|v| v.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?
    };
    if values.is_empty() || values.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(bad());
    }
    Ok(values)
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
            status: if p.unstable_modes == 0 {
                "steady".into()
            } else {
                "unstable".into()
            },
            unstable_modes: Some(p.unstable_modes),
        })
        .collect()
}

/// `capsim sweep`.
pub fn sweep(args: &SweepArgs) -> Result<()> {
    let file = read_config(&args.model.config)?;
    // --ca holds the list here: resolve the model at a placeholder Ω.
    let mut model_args = args.model.clone();
    let list = model_args.ca.take();
    let model = model_args.resolve_with_nodes(&file, 24)?;
    let out: PathBuf = args.out.clone().unwrap_or_else(|| "out/sweep".into());
    let title = format!(
        "{} {} (A/B = {:.2}), N = {}",
        model.law_name,
        model.shape.kind.name(),
        model.shape.aspect(),
        model.nodes
    );
    if args.continuation {
        let opts = ContinuationOptions {
            ca_max: args.ca_max.unwrap_or(0.5),
            ..Default::default()
        };
        let problem = problem_at(&model, opts.ca_start, model.nodes)?;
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
            let problem = problem_at(&model, ca, model.nodes)?;
            let (x0, r0) = problem.reference_positions();
            let row = match solve_steady(&problem, &x0, &r0, &SteadyOptions::default()) {
                Ok(s) => {
                    let (_, m) = problem.mechanics(&s.x, &s.r);
                    SweepRow {
                        ca,
                        deformation: Some(problem.deformation(&s.x, &s.r)),
                        max_stretch: Some(problem.max_stretch(&m)),
                        equator_tension: Some(problem.equator_tension(&m)),
                        status: "steady".into(),
                        unstable_modes: Some(unstable_modes(&problem, &s.packed(), &s.jacobian)),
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
        print!("{}", String::from_utf8(json_text(&rows)?)?);
        return Ok(());
    }
    println!(
        "{:>10} {:>10} {:>10} {:>10}  {:>8} status",
        "ca", "D", "max λ_s", "σ_ss(eq)", "unstable"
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
        println!(
            "{:>10.6} {} {} {}  {:>8} {}",
            r.ca,
            f(r.deformation),
            f(r.max_stretch),
            f(r.equator_tension),
            u,
            r.status
        );
    }
    println!("files: {}/sweep.{{csv,json,svg}}", out.display());
    Ok(())
}

/// `capsim critical` output.
#[derive(Debug, Serialize)]
struct CriticalReport {
    ca_critical: Option<f64>,
    ca_critical_error: Option<f64>,
    ca_critical_richardson: Option<f64>,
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

/// Mesh-study resolutions of `capsim critical` (the last is the reported one).
const CRITICAL_NODES: [usize; 3] = [16, 20, 24];

/// `capsim critical`.
pub fn critical(args: &CriticalArgs) -> Result<()> {
    let file = read_config(&args.model.config)?;
    let model = args.model.resolve_with_nodes(&file, 24)?;
    let nodes: Vec<usize> = match args.model.nodes.or(file.nodes) {
        Some(n) => vec![n / 2, (3 * n) / 4, n]
            .into_iter()
            .map(|v| v.max(capsim::model::MIN_NODES))
            .collect(),
        None => CRITICAL_NODES.to_vec(),
    };
    let start = Instant::now();
    let opts = ContinuationOptions {
        ca_max: args.ca_max.unwrap_or(0.5),
        ..Default::default()
    };
    let pb = progress_bar(args.json);
    let mut branches = Vec::new();
    for &n in &nodes {
        pb.set_message(format!("branch at N = {n}"));
        let problem = problem_at(&model, opts.ca_start, n)?;
        branches.push(trace_branch(&problem, &opts, &mut |p| {
            pb.set_message(format!(
                "N = {n}: Ω = {:.5}, D = {:.4}",
                p.ca, p.deformation
            ))
        })?);
    }
    let folds: Vec<Option<f64>> = branches
        .iter()
        .map(|b| b.fold.as_ref().map(|f| f.ca))
        .collect();
    let mut report = CriticalReport {
        ca_critical: None,
        ca_critical_error: None,
        ca_critical_richardson: None,
        deformation_at_critical: None,
        max_stretch_at_critical: None,
        equator_tension_at_critical: None,
        nodes: nodes.clone(),
        ca_critical_by_nodes: folds.clone(),
        orders_observed: vec![],
        ca_max_reached: None,
        transient_bounds: None,
        note: String::new(),
        wall_seconds: 0.0,
    };
    let finest = branches.last().expect("three branches");
    match (&finest.fold, folds.iter().all(|f| f.is_some())) {
        (Some(f), true) => {
            let w: Vec<f64> = folds.iter().map(|v| v.expect("checked")).collect();
            let (d1, d2) = ((w[1] - w[0]).abs(), (w[2] - w[1]).abs());
            let ratio = nodes[2] as f64 / nodes[1] as f64;
            let p = if d2 > 0.0 && d1 > 0.0 {
                (d1 / d2).ln() / ratio.ln()
            } else {
                f64::NAN
            };
            report.orders_observed = vec![p];
            let richardson = if p.is_finite() && p > 0.0 {
                w[2] + (w[2] - w[1]) / (ratio.powf(p) - 1.0)
            } else {
                w[2]
            };
            report.ca_critical = Some(f.ca);
            report.ca_critical_richardson = Some(richardson);
            // The last change is an upper bound of the finest error when convergence is faster
            // than first order, as observed (spectral): reported as the error bar.
            report.ca_critical_error = Some(d2.max((richardson - w[2]).abs()));
            report.deformation_at_critical = Some(f.deformation);
            report.max_stretch_at_critical = Some(f.max_stretch);
            report.equator_tension_at_critical = Some(f.equator_tension);
            report.note = "fold of the steady branch (pseudo-arclength continuation, refined by maximising Ω over the pole position); error bar = change from the previous resolution".into();
        }
        _ => {
            report.ca_max_reached = finest.points.iter().map(|p| p.ca).reduce(f64::max);
            report.note = format!(
                "no fold found up to ca-max = {} at every resolution ({})",
                opts.ca_max, finest.reason
            );
        }
    }
    if let Some(step) = args.bounds {
        pb.set_message("transient bounds");
        report.transient_bounds = transient_bounds(
            &model,
            step,
            report.ca_critical.unwrap_or(opts.ca_max),
            nodes[nodes.len() - 1],
        )?;
    }
    pb.finish_and_clear();
    report.wall_seconds = start.elapsed().as_secs_f64();
    if args.json {
        print!("{}", String::from_utf8(json_text(&report)?)?);
    } else {
        println!(
            "capsim critical: {} {} (A/B = {:.3}), N = {:?}",
            model.law_name,
            model.shape.kind.name(),
            model.shape.aspect(),
            nodes
        );
        match report.ca_critical {
            Some(c) => {
                println!(
                    "  Ω_c              {c:.7} ± {:.1e}  (by N: {:?})",
                    report.ca_critical_error.unwrap_or(f64::NAN),
                    folds
                );
                println!(
                    "  Richardson       {:.7} (observed order {:.2})",
                    report.ca_critical_richardson.unwrap_or(f64::NAN),
                    report.orders_observed.first().copied().unwrap_or(f64::NAN)
                );
                println!(
                    "  D at Ω_c         {:.6}",
                    report.deformation_at_critical.unwrap_or(f64::NAN)
                );
                println!(
                    "  max λ_s at Ω_c   {:.6}",
                    report.max_stretch_at_critical.unwrap_or(f64::NAN)
                );
                println!(
                    "  σ_ss(eq) at Ω_c  {:.6}",
                    report.equator_tension_at_critical.unwrap_or(f64::NAN)
                );
            }
            None => println!("  {}", report.note),
        }
        if let Some([lo, hi]) = report.transient_bounds {
            println!("  transient bounds {lo:.4} < Ω_c < {hi:.4}");
        }
        println!("  wall time        {:.2} s", report.wall_seconds);
    }
    Ok(())
}

/// Paper-style bounds: transient runs at Ω = k·step until one is not steady; returns the last
/// steady and the first not steady Ω. Starts a few steps below the expected Ω_c.
fn transient_bounds(
    model: &Model,
    step: f64,
    guess: f64,
    nodes: usize,
) -> Result<Option<[f64; 2]>> {
    let mut k = ((0.8 * guess) / step).floor().max(1.0) as usize;
    let opts = TransientOptions::default();
    let mut last_steady = None;
    for _ in 0..200 {
        let ca = k as f64 * step;
        let problem = problem_at(model, ca, nodes)?;
        let res = run_transient(&problem, &opts, &mut |_| {});
        if res.status == Status::Steady {
            last_steady = Some(ca);
        } else if let Some(lo) = last_steady {
            return Ok(Some([lo, ca]));
        } else if k > 1 {
            k = k.saturating_sub(4).max(1);
            continue;
        } else {
            return Ok(None);
        }
        k += 1;
    }
    Ok(None)
}
