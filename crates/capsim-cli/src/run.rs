//! `capsim run`: a transient from the reference shape to steady state, burst or failure.

use super::args::{RunArgs, DEFAULT_NODES};
use super::output::{json_text, OutputDir};
use super::provenance::Provenance;
use anyhow::Result;
use capsim::geometry::meridian::Meridian;
use capsim::problem::Problem;
use capsim::solve::budget::Deadline;
use capsim::solve::transient::{run_transient, HistoryPoint, TransientResult};
use capsim::surface::{revolved_surface, DEFAULT_AZIMUTHS};
use capsim_io::plot::{closed_profile, line_chart, to_scale, Curve, Frame, PALETTE};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::io::IsTerminal;
use std::path::Path;
use std::time::Instant;

/// Default output directory of `capsim run`.
pub const DEFAULT_OUT: &str = "out/run";

/// The files that `run` and `steady` write, the completeness marker first (removed first and
/// written last; see [`crate::output`]).
pub const RESULT_FILES: [&str; 8] = [
    "summary.json",
    "history.csv",
    "history.svg",
    "residuals.csv",
    "profile.csv",
    "profile.svg",
    "surface.vtp",
    "surface.pvd",
];

/// The folder of the transient's surface frames (listed by surface.pvd).
pub const FRAMES: &str = "surface";

/// Default time between two frames of the surface series (units 1/G).
const DEFAULT_VTK_EVERY: f64 = 0.1;

/// The output directory of run and steady, prepared: the previous results removed (the
/// marker first) with the previous frames.
pub fn prepare_results(path: &Path) -> Result<OutputDir> {
    let out = OutputDir::prepare(path, &RESULT_FILES)?;
    let _ = std::fs::remove_dir_all(out.path().join(FRAMES));
    Ok(out)
}

/// summary.json of run and steady: the front door's record.
pub use capsim_front::records::run2d::{Outcome, Run2dRecord as Summary};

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
    let keys = args.keys()?;
    let model = &keys.model;
    let spec = model.resolve(DEFAULT_NODES)?;
    let mut opts = keys.transient.options()?;
    let max_seconds = model.max_seconds()?;
    opts.frame_interval = match (args.vtk, args.vtk_every) {
        (true, every) => Some(every.unwrap_or(DEFAULT_VTK_EVERY)),
        (false, Some(every)) => {
            return Err(capsim::CapsimError::refused(
                "vtk_every",
                every,
                "it spaces the frames of --vtk (give --vtk too)",
            )
            .into())
        }
        (false, None) => None,
    };
    let out = prepare_results(&keys.out.dir(DEFAULT_OUT))?;
    let problem = spec.build()?;
    opts.deadline = Deadline::after_seconds(max_seconds);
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
    let outcome = Outcome {
        meridian: &result.meridian,
        status: result.status.name(),
        reason: result.reason.clone(),
        steps: result.steps,
        time: result.time,
        solver: solver_settings(&opts, max_seconds),
    };
    let summary = summarize(&problem, &outcome, start.elapsed().as_secs_f64());
    let history = history_table(&problem, &result, &summary.solver);
    let plot = history_plot(&result, summary.ca)?;
    let mut files = vec![("history.csv", history), ("history.svg", plot.into_bytes())];
    files.extend(surface_file(args.vtk, &problem, &result.meridian));
    if args.vtk {
        files.push((
            "surface.pvd",
            surface_series(&out, &problem, &result.frames)?,
        ));
    }
    write_results(&out, &problem, &result.meridian, &summary, &files)?;
    report_summary(args.json, &summary, out.path())?;
    Ok(summary.status)
}

/// The solver's settings as recorded: the options and the time limit.
pub fn solver_settings<T: Serialize>(options: &T, max_seconds: f64) -> serde_json::Value {
    let mut v = serde_json::to_value(options).unwrap_or_default();
    if let Some(map) = v.as_object_mut() {
        map.insert("max_seconds".into(), max_seconds.into());
    }
    v
}

/// Prints the summary (JSON or the one-screen text).
pub fn report_summary(json: bool, summary: &Summary, out: &Path) -> Result<()> {
    if json {
        out!("{}", String::from_utf8(json_text(summary)?)?);
    } else {
        print_summary(summary, out);
    }
    Ok(())
}

/// history.csv: t, D, σ_ss at the equator and the smallest principal tension (capsules only),
/// max speed.
fn history_table(
    problem: &Problem,
    result: &TransientResult,
    solver: &serde_json::Value,
) -> Vec<u8> {
    let h = &result.history;
    let mut columns = vec![
        ("t", h.iter().map(|p| p.t).collect()),
        ("deformation", h.iter().map(|p| p.deformation).collect()),
    ];
    if !problem.is_fluid() {
        columns.push((
            "equator_tension",
            h.iter().map(|p| p.equator_tension).collect(),
        ));
        columns.push(("min_tension", h.iter().map(|p| p.min_tension).collect()));
    }
    columns.push(("max_speed", h.iter().map(|p| p.max_speed).collect()));
    columns.push(("roughness", h.iter().map(|p| p.roughness).collect()));
    columns.push((
        "roughness_ratio",
        h.iter().map(|p| p.roughness_ratio).collect(),
    ));
    csv_columns(&provenance_comments(problem, solver), &columns)
}

fn history_plot(result: &TransientResult, ca: f64) -> Result<String> {
    let d_curve = vec![Curve {
        label: "D".into(),
        points: result
            .history
            .iter()
            .map(|h| (h.t, h.deformation))
            .collect(),
        color: PALETTE[0],
        dashed: false,
        markers: false,
        line: true,
    }];
    let frame = Frame::fitted(
        &format!("Deformation history, Ω = {ca}"),
        "t G",
        "D",
        &d_curve,
    );
    line_chart(&frame, &d_curve)
}

/// The summary of a finished computation.
pub fn summarize(problem: &Problem, o: &Outcome, wall: f64) -> Summary {
    Summary::of(problem, o, wall, Provenance::current())
}

/// The comment lines of a result table: provenance, the problem and the solver settings.
pub fn provenance_comments(problem: &Problem, solver: &serde_json::Value) -> Vec<String> {
    vec![
        Provenance::current().one_line(),
        format!(
            "problem: {}",
            serde_json::to_string(problem.spec()).unwrap_or_default()
        ),
        format!("solver: {solver}"),
    ]
}

/// A CSV table of named columns after comment lines.
pub fn csv_columns(comments: &[String], columns: &[(&str, Vec<f64>)]) -> Vec<u8> {
    let rows: Vec<Vec<String>> = (0..columns.first().map_or(0, |c| c.1.len()))
        .map(|i| columns.iter().map(|c| format!("{:?}", c.1[i])).collect())
        .collect();
    let mut text: Vec<u8> = comments
        .iter()
        .flat_map(|c| c.lines().map(|l| format!("# {l}\n")).collect::<Vec<_>>())
        .collect::<String>()
        .into_bytes();
    let names: Vec<&str> = columns.iter().map(|c| c.0).collect();
    text.extend(names.join(",").into_bytes());
    text.push(b'\n');
    for row in rows {
        text.extend(row.join(",").into_bytes());
        text.push(b'\n');
    }
    text
}

/// profile.csv (capsule: S, x, r, stretches, tensions, loads, area dilatation; drop: x, r,
/// q_n) and profile.svg (reference and deformed meridian to scale), equator to pole.
fn profile_files(
    problem: &Problem,
    meridian: &Meridian,
    summary: &Summary,
) -> Result<(Vec<u8>, String)> {
    let columns = capsim::observables::profile_columns(problem, meridian);
    let reference = closed_profile(&problem.meridian_curve(problem.reference_meridian(), 400));
    let deformed = closed_profile(&problem.meridian_curve(meridian, 400));
    let curves = vec![
        Curve {
            label: "reference".into(),
            points: reference,
            color: capsim_io::plot::GREY,
            dashed: true,
            markers: false,
            line: true,
        },
        Curve {
            label: format!("{} (Ω = {})", summary.status, summary.ca),
            points: deformed,
            color: PALETTE[0],
            dashed: false,
            markers: false,
            line: true,
        },
    ];
    let title = format!(
        "{} {}, D = {:.4}",
        summary.law, summary.shape, summary.deformation
    );
    let svg = line_chart(&to_scale(&title, &curves), &curves)?;
    Ok((
        csv_columns(&provenance_comments(problem, &summary.solver), &columns),
        svg,
    ))
}

/// Writes the command's own `files`, then profile.csv, profile.svg and summary.json (last: its
/// presence means a complete result).
pub fn write_results(
    out: &OutputDir,
    problem: &Problem,
    meridian: &Meridian,
    summary: &Summary,
    files: &[(&str, Vec<u8>)],
) -> Result<()> {
    let (profile_csv, profile_svg) = profile_files(problem, meridian, summary)?;
    for (name, bytes) in files {
        out.write(name, bytes)?;
    }
    out.write("profile.csv", &profile_csv)?;
    out.write("profile.svg", profile_svg.as_bytes())?;
    out.write("summary.json", &json_text(summary)?)?;
    Ok(())
}

/// surface.vtp, the revolved final surface for ParaView ([`crate::vtk`]), when `wanted`.
pub fn surface_file(
    wanted: bool,
    problem: &Problem,
    meridian: &Meridian,
) -> Option<(&'static str, Vec<u8>)> {
    wanted.then(|| {
        let surface = revolved_surface(problem, meridian, DEFAULT_AZIMUTHS);
        (
            "surface.vtp",
            capsim_io::vtk::polydata(&surface).into_bytes(),
        )
    })
}

/// The frames of a transient as `surface/frame_NNNN.vtp` (written now) and the text of
/// surface.pvd, the ParaView collection that lists them with their times.
fn surface_series(
    out: &OutputDir,
    problem: &Problem,
    frames: &[(f64, Meridian)],
) -> Result<Vec<u8>> {
    let folder = OutputDir::prepare(&out.path().join(FRAMES), &[])?;
    let mut listed = Vec::with_capacity(frames.len());
    for (k, (t, meridian)) in frames.iter().enumerate() {
        let name = format!("frame_{k:04}.vtp");
        let surface = revolved_surface(problem, meridian, DEFAULT_AZIMUTHS);
        folder.write(&name, capsim_io::vtk::polydata(&surface).as_bytes())?;
        listed.push((*t, format!("{FRAMES}/{name}")));
    }
    Ok(capsim_io::vtk::collection(&listed).into_bytes())
}

/// residuals.csv of a steady solve: Newton iteration, max-norm residual.
pub fn residuals_table(
    problem: &Problem,
    residuals: &[f64],
    solver: &serde_json::Value,
) -> Vec<u8> {
    let columns = [
        (
            "iteration",
            (0..residuals.len()).map(|i| i as f64).collect(),
        ),
        ("residual", residuals.to_vec()),
    ];
    csv_columns(&provenance_comments(problem, solver), &columns)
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
    if s.law == "drop" {
        outln!("  a/A              {:.6}", s.max_stretch);
    } else {
        outln!("  max stretch λ_s  {:.6}", s.max_stretch);
    }
    if let Some(t) = s.equator_tension {
        outln!("  σ_ss at equator  {t:.6}");
    }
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
