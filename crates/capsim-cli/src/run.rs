//! `capsim run`: a transient from the reference shape to steady state, burst or failure.

use super::args::{read_config, RunArgs};
use super::output::{csv_text, json_text, write_atomic};
use anyhow::Result;
use capsim::geometry::meridian::Meridian;
use capsim::observables::Observables;
use capsim::problem::Problem;
use capsim::solve::transient::{run_transient, HistoryPoint, TransientResult};
use capsim_report::plot::{closed_profile, line_chart, to_scale, Curve, Frame, PALETTE};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::style::RGBColor;
use serde::Serialize;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Default output directory of `capsim run`.
pub const DEFAULT_OUT: &str = "out/run";

/// summary.json (keys fixed by the issue).
#[derive(Debug, Serialize)]
pub struct Summary {
    pub status: String,
    pub reason: String,
    pub ca: f64,
    pub lambda: f64,
    pub law: String,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    pub shape: String,
    pub aspect: f64,
    pub nodes: usize,
    pub deformation: f64,
    pub max_stretch: f64,
    pub equator_tension: f64,
    pub semi_axes: [f64; 2],
    pub reference_semi_axes: [f64; 2],
    pub volume_drift: f64,
    pub steps: usize,
    pub time: f64,
    pub wall_seconds: f64,
}

/// One row of profile.csv, equator (S = 0) to pole.
#[derive(Debug, Serialize)]
struct ProfileRow {
    #[serde(rename = "S")]
    s: f64,
    x: f64,
    r: f64,
    lambda_s: f64,
    lambda_phi: f64,
    tension_s: f64,
    tension_phi: f64,
    q_s: f64,
    q_n: f64,
    area_dilatation: f64,
}

/// One row of history.csv.
#[derive(Debug, Serialize)]
struct HistoryRow {
    t: f64,
    deformation: f64,
    equator_tension: f64,
    max_speed: f64,
}

/// A spinner on stderr, hidden when stderr is not a terminal or `hidden`.
pub fn progress_bar(hidden: bool) -> ProgressBar {
    if hidden || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new_spinner();
    pb.set_style(
        ProgressStyle::with_template("{spinner} {elapsed_precise} {msg}").expect("valid template"),
    );
    pb
}

/// Runs the command; returns the run's status.
pub fn run(args: &RunArgs) -> Result<String> {
    let file = read_config(&args.model.config)?;
    let spec = args.model.resolve(&file)?;
    let opts = args.transient_options(&file)?;
    let out: PathBuf = args
        .out
        .clone()
        .or(file.out.clone())
        .unwrap_or_else(|| DEFAULT_OUT.into());
    let problem = spec.build()?;
    let pb = progress_bar(args.json);
    let start = Instant::now();
    let mut count = 0usize;
    let result = run_transient(&problem, &opts, &mut |p: &HistoryPoint| {
        count += 1;
        if count.is_multiple_of(10) {
            pb.set_message(format!(
                "t = {:.4}  D = {:.6}  max|v| = {:.2e}",
                p.t, p.deformation, p.max_speed
            ));
            pb.tick();
        }
    });
    pb.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let outcome = Outcome {
        meridian: &result.meridian,
        status: result.status.name(),
        reason: result.reason.clone(),
        steps: result.steps,
        time: result.time,
    };
    let summary = summarize(&problem, &outcome, wall);
    write_results(
        &out,
        &problem,
        &result.meridian,
        &summary,
        &history_rows(&result),
    )?;
    if args.json {
        out!("{}", String::from_utf8(json_text(&summary)?)?);
    } else {
        print_summary(&summary, &out);
    }
    Ok(summary.status)
}

fn history_rows(result: &TransientResult) -> Vec<(f64, f64, f64, f64)> {
    result
        .history
        .iter()
        .map(|p| (p.t, p.deformation, p.equator_tension, p.max_speed))
        .collect()
}

/// What a solver returns for the summary.
pub struct Outcome<'a> {
    pub meridian: &'a Meridian,
    pub status: &'a str,
    pub reason: String,
    pub steps: usize,
    pub time: f64,
}

/// The summary of a finished computation.
pub fn summarize(problem: &Problem, o: &Outcome, wall: f64) -> Summary {
    let obs = Observables::of(problem, o.meridian);
    let spec = problem.spec();
    let (a, b) = obs.semi_axes;
    Summary {
        status: o.status.into(),
        reason: o.reason.clone(),
        ca: spec.capillary_number,
        lambda: spec.viscosity_ratio,
        law: spec.law.name().into(),
        psi: spec.law.psi(),
        skalak_c: spec.law.skalak_c(),
        shape: spec.shape.kind.name().into(),
        aspect: spec.shape.aspect(),
        nodes: problem.nodes(),
        deformation: obs.deformation,
        max_stretch: obs.max_stretch,
        equator_tension: obs.equator_tension,
        semi_axes: [a, b],
        reference_semi_axes: [spec.shape.a, spec.shape.b],
        volume_drift: obs.volume_drift,
        steps: o.steps,
        time: o.time,
        wall_seconds: wall,
    }
}

/// profile.csv and profile.svg contents of the state (x, r).
fn profile_files(
    problem: &Problem,
    meridian: &Meridian,
    summary: &Summary,
) -> Result<(Vec<u8>, String)> {
    let (x, r) = (&meridian.x, &meridian.r);
    let (_, m) = problem.mechanics(meridian);
    let profile: Vec<ProfileRow> = (0..problem.nodes())
        .rev()
        .map(|j| ProfileRow {
            s: problem.reference_arclength()[j],
            x: x[j],
            r: r[j],
            lambda_s: m.stretch_s[j],
            lambda_phi: m.stretch_phi[j],
            tension_s: m.tension_s[j],
            tension_phi: m.tension_phi[j],
            q_s: m.load_s[j],
            q_n: m.load_n[j],
            area_dilatation: m.stretch_s[j] * m.stretch_phi[j],
        })
        .collect();
    let reference = closed_profile(&problem.meridian_curve(problem.reference_meridian(), 400));
    let deformed = closed_profile(&problem.meridian_curve(meridian, 400));
    let curves = vec![
        Curve {
            label: "reference".into(),
            points: reference,
            color: RGBColor(120, 120, 120),
            dashed: true,
            markers: false,
        },
        Curve {
            label: format!("{} (Ω = {})", summary.status, summary.ca),
            points: deformed,
            color: PALETTE[0],
            dashed: false,
            markers: false,
        },
    ];
    let title = format!(
        "{} {}, D = {:.4}",
        summary.law, summary.shape, summary.deformation
    );
    let svg = line_chart(&to_scale(&title, &curves), &curves)?;
    Ok((csv_text(&profile)?, svg))
}

/// Writes history.csv and history.svg (rows (t, D, σ_ss at the equator, max speed)), then
/// profile.csv, profile.svg and summary.json (last: its presence means a complete result).
pub fn write_results(
    out: &Path,
    problem: &Problem,
    meridian: &Meridian,
    summary: &Summary,
    history: &[(f64, f64, f64, f64)],
) -> Result<()> {
    let rows: Vec<HistoryRow> = history
        .iter()
        .map(|&(t, d, s, v)| HistoryRow {
            t,
            deformation: d,
            equator_tension: s,
            max_speed: v,
        })
        .collect();
    let d_curve = vec![Curve {
        label: "D".into(),
        points: history.iter().map(|h| (h.0, h.1)).collect(),
        color: PALETTE[0],
        dashed: false,
        markers: false,
    }];
    let frame = Frame::fitted(
        &format!("Deformation history, Ω = {}", summary.ca),
        "t G",
        "D",
        &d_curve,
    );
    let history_svg = line_chart(&frame, &d_curve)?;
    let (profile_csv, profile_svg) = profile_files(problem, meridian, summary)?;
    write_atomic(out, "history.csv", &csv_text(&rows)?)?;
    write_atomic(out, "history.svg", history_svg.as_bytes())?;
    write_state(out, summary, &profile_csv, &profile_svg)
}

/// Writes residuals.csv (Newton iteration, max-norm residual), then the profile and summary.
pub fn write_steady_results(
    out: &Path,
    problem: &Problem,
    meridian: &Meridian,
    summary: &Summary,
    residuals: &[f64],
) -> Result<()> {
    #[derive(Serialize)]
    struct Row {
        iteration: usize,
        residual: f64,
    }
    let rows: Vec<Row> = residuals
        .iter()
        .enumerate()
        .map(|(iteration, &residual)| Row {
            iteration,
            residual,
        })
        .collect();
    let (profile_csv, profile_svg) = profile_files(problem, meridian, summary)?;
    write_atomic(out, "residuals.csv", &csv_text(&rows)?)?;
    write_state(out, summary, &profile_csv, &profile_svg)
}

fn write_state(out: &Path, summary: &Summary, profile_csv: &[u8], profile_svg: &str) -> Result<()> {
    write_atomic(out, "profile.csv", profile_csv)?;
    write_atomic(out, "profile.svg", profile_svg.as_bytes())?;
    write_atomic(out, "summary.json", &json_text(summary)?)?;
    Ok(())
}

/// The one-screen summary.
pub fn print_summary(s: &Summary, out: &Path) {
    outln!(
        "capsim: {} (A/B = {:.3}), law {}, Ω = {}, λ = {}, N = {}",
        s.shape,
        s.aspect,
        s.law,
        s.ca,
        s.lambda,
        s.nodes
    );
    outln!("  status           {} ({})", s.status, s.reason);
    outln!("  deformation D    {:.6}", s.deformation);
    outln!("  max stretch λ_s  {:.6}", s.max_stretch);
    outln!("  σ_ss at equator  {:.6}", s.equator_tension);
    outln!(
        "  semi-axes a, b   {:.6}, {:.6}  (reference {:.4}, {:.4})",
        s.semi_axes[0],
        s.semi_axes[1],
        s.reference_semi_axes[0],
        s.reference_semi_axes[1]
    );
    outln!("  volume drift     {:.2e}", s.volume_drift);
    outln!("  steps, time      {}, t = {:.4} / G", s.steps, s.time);
    outln!("  wall time        {:.2} s", s.wall_seconds);
    outln!("  files            {}/", out.display());
}
