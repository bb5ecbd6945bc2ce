//! A sweep's files: sweep.csv, sweep.svg, then sweep.json (the marker of a complete sweep);
//! with `--vtk` the steady surfaces for ParaView.

use crate::records::critical::problem_record;
use crate::records::provenance::Provenance;
use crate::records::sweep::{SweepFile, SweepRow};
use anyhow::Result;
use capsim::geometry::meridian::Meridian;
use capsim::observables::revolved::{revolved_surface, DEFAULT_AZIMUTHS};
use capsim::problem::{Problem, ProblemSpec};
use capsim::solve::continuation::Branch;
use capsim_io::output::{csv_text, json_text, OutputDir};
use capsim_io::plot::{line_chart, Curve, Frame, PALETTE};
use serde::Serialize;
use serde_json::Value;

/// The sweep's tables, the completeness marker (sweep.json) first.
pub const SWEEP_FILES: [&str; 4] = ["sweep.json", "sweep.csv", "sweep.svg", "branch.pvd"];
/// The folder of a continuation's surfaces (`--vtk`).
const BRANCH_FRAMES: &str = "branch";

/// The `.vtp` text of a steady shape ([`capsim_io::vtk`]).
pub fn surface_text(problem: &Problem, meridian: &Meridian) -> String {
    let surface = revolved_surface(problem, meridian, DEFAULT_AZIMUTHS);
    capsim_io::vtk::polydata(&surface)
}

/// D(Ω) of the rows with a steady state.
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
        line: true,
    }];
    line_chart(&Frame::fitted(title, "Ω", "D", &curves), &curves)
}

/// sweep.csv rows: for a drop without the equator tension.
#[derive(Serialize)]
struct DropRow<'a> {
    ca: f64,
    deformation: Option<f64>,
    taylor_deformation: Option<f64>,
    max_stretch: Option<f64>,
    status: &'a str,
    unstable_modes: Option<usize>,
    reason: &'a str,
}

/// sweep.csv's text, its `#` header the provenance, the problem and the solver.
fn sweep_csv(spec: &ProblemSpec, comments: &[String], rows: &[SweepRow]) -> Result<Vec<u8>> {
    if !spec.law.is_fluid() {
        return csv_text(comments, rows);
    }
    let drop_rows: Vec<DropRow> = rows
        .iter()
        .map(|r| DropRow {
            ca: r.ca,
            deformation: r.deformation,
            taylor_deformation: r.taylor_deformation,
            max_stretch: r.max_stretch,
            status: &r.status,
            unstable_modes: r.unstable_modes,
            reason: &r.reason,
        })
        .collect();
    csv_text(comments, &drop_rows)
}

/// Writes sweep.csv and sweep.svg, then sweep.json (the marker).
pub fn write_sweep(
    out: &OutputDir,
    spec: &ProblemSpec,
    solver: &Value,
    rows: &[SweepRow],
) -> Result<()> {
    let provenance = Provenance::current();
    let problem = problem_record(spec);
    let comments = [
        provenance.one_line(),
        format!("problem: {}", serde_json::to_string(&problem)?),
        format!("solver: {}", serde_json::to_string(solver)?),
    ];
    let title = format!(
        "{} {} (A/B = {:.2}), N = {}",
        spec.law.name(),
        spec.shape.kind.name(),
        spec.shape.aspect(),
        spec.discretization.nodes
    );
    out.write("sweep.csv", &sweep_csv(spec, &comments, rows)?)?;
    out.write("sweep.svg", sweep_plot(rows, &title)?.as_bytes())?;
    let file = SweepFile {
        provenance,
        problem: &problem,
        solver,
        rows,
    };
    out.write("sweep.json", &json_text(&file)?)?;
    Ok(())
}

/// A continuation's surfaces for ParaView: `branch/point_NNNN.vtp` in the order along the
/// branch, listed by `branch.pvd` with the point's index as its time step (Ω is not monotone
/// past the fold).
pub fn branch_surfaces(out: &OutputDir, problem: &Problem, branch: &Branch) -> Result<()> {
    let _ = std::fs::remove_dir_all(out.path().join(BRANCH_FRAMES));
    let folder = OutputDir::prepare(&out.path().join(BRANCH_FRAMES), &[])?;
    let mut listed = Vec::new();
    for (k, p) in branch.points.iter().enumerate() {
        let name = format!("point_{k:04}.vtp");
        let at = problem.with_capillary_number(p.ca);
        folder.write(&name, surface_text(&at, &p.meridian).as_bytes())?;
        listed.push((k as f64, format!("{BRANCH_FRAMES}/{name}")));
    }
    out.write("branch.pvd", capsim_io::vtk::collection(&listed).as_bytes())?;
    Ok(())
}
