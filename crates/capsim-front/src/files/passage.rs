//! The files of a passage (`capsim tube --channel constriction|pore`): passage.csv (every kept
//! state), passage.svg (U/V, L/2a and the largest tension against the centroid's position),
//! pressure.svg (Δp⁺ against it), profile.svg (the membrane at the feature's start, middle
//! and end and at the run's end, in the channel, to scale), with `--vtk` the membrane along the
//! path for ParaView (frames/frame_NNNN.vtp listed with their times by passage.pvd) and
//! wall.vtp, summary.json last.

use crate::workflow::passage::PassageOutcome;
use anyhow::Result;
use capsim::tube::transient::TubeRecord;
use capsim_io::output::{csv_text, OutputDir};
use capsim_io::plot::{line_chart, to_scale, Curve, Frame};

/// The files a passage writes (a folder holding others of them is rewritten whole).
pub const PASSAGE_FILES: [&str; 7] = [
    "summary.json",
    "passage.csv",
    "passage.svg",
    "pressure.svg",
    "profile.svg",
    "passage.pvd",
    "wall.vtp",
];

/// The folder of a passage's frames (`--vtk`).
pub const PASSAGE_FRAMES_DIR: &str = "frames";

/// A plotted quantity: its label and its value at a kept state.
type Series<'a> = (&'a str, fn(&TubeRecord) -> f64);

/// passage.svg or pressure.svg: `series` = (label, value) against the centroid's position.
fn along_path(history: &[TubeRecord], title: &str, series: &[Series]) -> Result<String> {
    let curves: Vec<Curve> = series
        .iter()
        .enumerate()
        .map(|(i, (label, f))| {
            let points = history.iter().map(|s| (s.centroid, f(s))).collect();
            Curve::new(*label, points, i)
        })
        .collect();
    let frame = Frame::fitted(title, "centroid x / R", "", &curves);
    line_chart(&frame, &curves)
}

/// A membrane through its nodes closed through the poles (mirrored below the axis).
fn closed(x: &[f64], r: &[f64]) -> Vec<(f64, f64)> {
    let mut upper: Vec<(f64, f64)> = x.iter().zip(r).map(|(&x, &r)| (x, r)).collect();
    if let (Some(first), Some(last)) = (upper.first().copied(), upper.last().copied()) {
        upper.insert(0, (first.0, 0.0));
        upper.push((last.0, 0.0));
    }
    capsim_io::plot::closed_profile(&upper)
}

/// profile.svg: the membrane as its centroid passed the feature's start, middle and end, and
/// at the end of the run, with the wall through its nodes, to scale.
fn profile_plot(outcome: &PassageOutcome) -> Result<String> {
    let mut curves: Vec<Curve> = outcome
        .snapshots
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let label = format!("t = {:.3} R/V, centroid x = {:.3} R", s.time, s.centroid);
            Curve::new(&label, closed(&s.x, &s.r), i)
        })
        .collect();
    let (x, r) = &outcome.membrane;
    curves.push(Curve::new("end of the run", closed(x, r), curves.len()));
    let [xa, xb] = outcome.record.problem.feature;
    let (lo, hi) = (
        xa - 1.0,
        xb.max(x.iter().copied().fold(f64::NEG_INFINITY, f64::max)) + 1.0,
    );
    let near: Vec<[f64; 2]> = outcome
        .wall
        .iter()
        .copied()
        .filter(|w| (lo..=hi).contains(&w[0]))
        .collect();
    let wall = curves.len();
    curves.push(Curve::new(
        "wall",
        near.iter().map(|w| (w[0], w[1])).collect(),
        wall,
    ));
    curves.push(Curve::new(
        "",
        near.iter().map(|w| (w[0], -w[1])).collect(),
        wall,
    ));
    let mut frame = to_scale("The capsule along its path (flow to the right)", &curves);
    frame.x_label = "x / R".into();
    frame.y_label = "r / R".into();
    line_chart(&frame, &curves)
}

/// The passage for ParaView: `frames/frame_NNNN.vtp` listed with their times by passage.pvd,
/// and wall.vtp.
fn write_surfaces(out: &OutputDir, outcome: &PassageOutcome) -> Result<()> {
    let (frames, wall) = &outcome.surfaces;
    let _ = std::fs::remove_dir_all(out.path().join(PASSAGE_FRAMES_DIR));
    let folder = OutputDir::prepare(&out.path().join(PASSAGE_FRAMES_DIR), &[])?;
    let mut listed = Vec::new();
    for (k, (time, mesh)) in frames.iter().enumerate() {
        let name = format!("frame_{k:04}.vtp");
        folder.write(&name, capsim_io::vtk::polydata(mesh).as_bytes())?;
        listed.push((*time, format!("{PASSAGE_FRAMES_DIR}/{name}")));
    }
    out.write(
        "passage.pvd",
        capsim_io::vtk::collection(&listed).as_bytes(),
    )?;
    out.write("wall.vtp", capsim_io::vtk::polydata(wall).as_bytes())?;
    Ok(())
}

/// Writes the files of `outcome` in `out` (with `vtk` its surfaces), summary.json (`summary`)
/// last.
pub fn write_passage_files(
    out: &OutputDir,
    outcome: &PassageOutcome,
    (summary, vtk): (&[u8], bool),
    comments: &[String],
) -> Result<()> {
    if vtk {
        write_surfaces(out, outcome)?;
    }
    out.write("passage.csv", &csv_text(comments, &outcome.history)?)?;
    let motion = along_path(
        &outcome.history,
        "The passage: velocity, length and largest tension",
        &[
            ("U/V", |s| s.velocity),
            ("L/2a", |s| s.length),
            ("largest tension / E_s", |s| s.max_tension),
        ],
    )?;
    out.write("passage.svg", motion.as_bytes())?;
    let pressure = along_path(
        &outcome.history,
        "The extra pressure drop Δp⁺ R/μV",
        &[("Δp⁺", |s| s.extra_pressure_drop)],
    )?;
    out.write("pressure.svg", pressure.as_bytes())?;
    out.write("profile.svg", profile_plot(outcome)?.as_bytes())?;
    out.write("summary.json", summary)?;
    Ok(())
}
