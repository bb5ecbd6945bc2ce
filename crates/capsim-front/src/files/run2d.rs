//! The files of an axisymmetric run or steady solve: history.csv and history.svg (a
//! transient), residuals.csv (Newton), profile.csv and profile.svg, surface.vtp and the frames
//! of surface.pvd for ParaView, then summary.json (the marker of a complete result).

use crate::records::provenance::Provenance;
use crate::records::run2d::Run2dRecord as Summary;
use anyhow::Result;
use capsim::geometry::meridian::Meridian;
use capsim::observables::revolved::{revolved_surface, DEFAULT_AZIMUTHS};
use capsim::problem::Problem;
use capsim::solve::transient::TransientResult;
use capsim_io::output::{csv_columns, json_text, OutputDir};
use capsim_io::plot::{closed_profile, line_chart, to_scale, Curve, Frame, PALETTE};
use std::path::Path;

/// The files that `run` and `steady` write, the completeness marker first (removed first and
/// written last; see [`capsim_io::output`]).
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

/// The output directory of run and steady, prepared: the previous results removed (the
/// marker first) with the previous frames.
pub fn prepare_results(path: &Path) -> Result<OutputDir> {
    let out = OutputDir::prepare(path, &RESULT_FILES)?;
    let _ = std::fs::remove_dir_all(out.path().join(FRAMES));
    Ok(out)
}

/// history.csv: t, D, σ_ss at the equator and the smallest principal tension (capsules only),
/// max speed.
pub fn history_table(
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

pub fn history_plot(result: &TransientResult, ca: f64) -> Result<String> {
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

/// surface.vtp, the revolved final surface for ParaView ([`capsim_io::vtk`]), when `wanted`.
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
pub fn surface_series(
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
