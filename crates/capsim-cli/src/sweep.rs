//! `capsim sweep`: steady states over a list of Ω (independent points, in parallel, each kept
//! in its own file as it completes so that `--resume` computes only the missing ones), or the
//! whole branch by pseudo-arclength continuation.

use super::args::{layered, names, read_config, CaMaxKey, ContinuationKey, OutKey, SweepArgs};
use super::output::{csv_text, json_text, OutputDir};
use super::provenance::Provenance;
use super::run::{progress_bar, solver_settings};
use super::shard::Shard;
use super::InputError;
use anyhow::Result;
use capsim::observables::{taylor_deformation, Observables};
use capsim::problem::{Problem, ProblemSpec};
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::{trace_branch, Branch, BranchEnd, ContinuationOptions};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::unstable_modes;
use capsim::solve::workflow::solve_steady;
use capsim::surface::{revolved_surface, DEFAULT_AZIMUTHS};
use capsim_front::keys::model2d::{CaKey, Model2dKeys};
use capsim_io::plot::{line_chart, Curve, Frame, PALETTE};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::path::Path;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/sweep";
/// The sweep's tables, the completeness marker (sweep.json) first.
pub(crate) const SWEEP_FILES: [&str; 4] = ["sweep.json", "sweep.csv", "sweep.svg", "branch.pvd"];
/// The folder of the per-point files.
const POINTS: &str = "points";
/// Default resolution of a sweep.
const SWEEP_NODES: usize = 24;

/// One row of a sweep.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct SweepRow {
    pub ca: f64,
    pub deformation: Option<f64>,
    pub taylor_deformation: Option<f64>,
    pub max_stretch: Option<f64>,
    /// σ_ss at the equator (absent for a drop).
    pub equator_tension: Option<f64>,
    /// `steady`, `unstable`, `stability unknown`, `no steady state` or `failed`.
    pub status: String,
    pub unstable_modes: Option<usize>,
    pub reason: String,
}

impl SweepRow {
    /// True when the point has a steady state (stable, unstable or of unknown stability).
    pub(crate) fn solved(&self) -> bool {
        self.deformation.is_some()
    }
}

/// A point's file, `points/ca_Ω.json`: its row and the problem it solves.
#[derive(Debug, Serialize, Deserialize)]
struct PointFile {
    problem: Value,
    solver: Value,
    provenance: Provenance,
    row: SweepRow,
}

/// sweep.json.
#[derive(Debug, Serialize)]
struct SweepFile<'a> {
    provenance: Provenance,
    /// The problem without its capillary number (the rows give it).
    problem: &'a Value,
    solver: &'a Value,
    rows: &'a [SweepRow],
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
    if values.is_empty() || values.len() > 10_001 || values.iter().any(|v| !range.contains(v)) {
        return Err(bad());
    }
    let mut unique = values.clone();
    unique.sort_by(f64::total_cmp);
    unique.dedup();
    if unique.len() != values.len() {
        return Err(InputError(format!("invalid ca = {s}: a value is repeated")));
    }
    Ok(values)
}

/// The nearest double to `v` rounded to 12 significant decimal digits.
fn round_to_12_digits(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// The problem of `spec` at Ω = `ca`.
pub fn problem_at(spec: &ProblemSpec, ca: f64) -> Result<Problem> {
    Ok(ProblemSpec {
        capillary_number: ca,
        ..spec.clone()
    }
    .build()?)
}

pub use capsim_front::records::critical::problem_record;

/// The fields where two recorded problems differ, as `path: old → new`.
pub(crate) fn differences(old: &Value, new: &Value, path: &str, found: &mut Vec<String>) {
    match (old, new) {
        (Value::Object(a), Value::Object(b)) => {
            let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let sub = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                differences(
                    a.get(k).unwrap_or(&Value::Null),
                    b.get(k).unwrap_or(&Value::Null),
                    &sub,
                    found,
                );
            }
        }
        (a, b) if a != b => found.push(format!("{path}: {a} → {b}")),
        _ => {}
    }
}

/// The file name of a point: the decimal of Ω as typed (shortest round trip).
fn point_name(ca: f64) -> String {
    format!("ca_{ca}.json")
}

/// The file name of a point's surface (`--vtk`).
fn surface_name(ca: f64) -> String {
    format!("ca_{ca}.vtp")
}

/// The `.vtp` text of a steady shape ([`capsim_io::vtk`]).
fn surface_text(problem: &Problem, meridian: &capsim::geometry::meridian::Meridian) -> String {
    let surface = revolved_surface(problem, meridian, DEFAULT_AZIMUTHS);
    capsim_io::vtk::polydata(&surface)
}

/// The rows of the earlier points of the same problem in `points` (for `--resume`); refuses a
/// folder holding another problem's points, naming the fields that differ.
fn earlier_points(points: &Path, problem: &Value) -> Result<Vec<SweepRow>, InputError> {
    let Ok(entries) = std::fs::read_dir(points) else {
        return Ok(vec![]);
    };
    let mut rows = Vec::new();
    let mut names: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    names.sort();
    for path in names {
        let Ok(text) = std::fs::read(&path) else {
            continue;
        };
        let Ok(point) = serde_json::from_slice::<PointFile>(&text) else {
            continue;
        };
        let mut found = Vec::new();
        differences(&point.problem, problem, "", &mut found);
        if !found.is_empty() {
            return Err(InputError(format!(
                "invalid resume: {} holds points of another problem ({}); use another out or drop --resume",
                points.parent().unwrap_or(points).display(),
                found.join("; ")
            )));
        }
        rows.push(point.row);
    }
    Ok(rows)
}

/// The steady state at one Ω: its row (a failed solve is a row too, with its reason).
/// With `vtk`, also the point's surface for ParaView (the text of `points/ca_Ω.vtp`).
fn solve_point(
    spec: &ProblemSpec,
    ca: f64,
    opts: &NewtonOptions,
    vtk: bool,
) -> Result<(SweepRow, Option<String>)> {
    let problem = problem_at(spec, ca)?;
    let mut surface = None;
    let row = match solve_steady(&problem, problem.reference_meridian(), opts) {
        Ok(s) => {
            if vtk {
                surface = Some(surface_text(&problem, s.meridian()));
            }
            let o = Observables::of(&problem, s.meridian());
            let modes = unstable_modes(&problem, &s);
            SweepRow {
                ca,
                deformation: Some(o.deformation),
                taylor_deformation: Some(o.taylor_deformation),
                max_stretch: Some(o.max_stretch),
                equator_tension: (!problem.is_fluid()).then_some(o.equator_tension),
                status: match modes {
                    Ok(0) => "steady".into(),
                    Ok(_) => "unstable".into(),
                    Err(_) => "stability unknown".into(),
                },
                unstable_modes: modes.as_ref().ok().copied(),
                reason: match modes {
                    Ok(_) => format!("Newton residual {:.1e}", s.residuals.last().unwrap_or(&0.0)),
                    Err(e) => e.to_string(),
                },
            }
        }
        Err(e) => SweepRow {
            ca,
            deformation: None,
            taylor_deformation: None,
            max_stretch: None,
            equator_tension: None,
            status: if e.is_budget() {
                "failed"
            } else {
                "no steady state"
            }
            .into(),
            unstable_modes: None,
            reason: e.to_string(),
        },
    };
    Ok((row, surface))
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

/// Writes sweep.csv and sweep.svg, then sweep.json (the marker).
pub(crate) fn write_sweep(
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
    let csv = if spec.law.is_fluid() {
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
        csv_text(&comments, &drop_rows)?
    } else {
        csv_text(&comments, rows)?
    };
    let title = format!(
        "{} {} (A/B = {:.2}), N = {}",
        spec.law.name(),
        spec.shape.kind.name(),
        spec.shape.aspect(),
        spec.discretization.nodes
    );
    out.write("sweep.csv", &csv)?;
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

/// The folder of a continuation's surfaces (`--vtk`).
const BRANCH_FRAMES: &str = "branch";

/// A continuation's surfaces for ParaView: `branch/point_NNNN.vtp` in the order along the
/// branch, listed by `branch.pvd` with the point's index as its time step (Ω is not monotone
/// past the fold).
fn branch_surfaces(out: &OutputDir, problem: &Problem, branch: &Branch) -> Result<()> {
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

fn branch_rows(problem: &Problem, branch: &Branch) -> Vec<SweepRow> {
    branch
        .points
        .iter()
        .map(|p| SweepRow {
            ca: p.ca,
            deformation: Some(p.deformation),
            taylor_deformation: Some(taylor_deformation(problem, &p.meridian)),
            max_stretch: Some(p.max_stretch),
            equator_tension: (!problem.is_fluid()).then_some(p.equator_tension),
            status: match p.unstable_modes {
                Some(0) => "steady".into(),
                Some(_) => "unstable".into(),
                None => "stability unknown".into(),
            },
            unstable_modes: p.unstable_modes,
            reason: "pseudo-arclength continuation".into(),
        })
        .collect()
}

/// The Ω list of the command (`ca`: a number, list or range text; flag over file).
fn ca_list(ca: &Option<CaKey>) -> Result<Option<Vec<f64>>, InputError> {
    match ca {
        Some(CaKey::List(v)) if v.is_empty() => Err(InputError(
            "invalid ca = []: expected at least one value".into(),
        )),
        Some(value) => parse_ca_list(&value.as_flag_text()).map(Some),
        None => Ok(None),
    }
}

/// `capsim sweep`; returns true when every point has a steady state (exit status 0).
pub fn sweep(args: &SweepArgs) -> Result<bool> {
    let table = read_config(
        &args.model.config,
        &[
            names::<Model2dKeys>(),
            names::<ContinuationKey>(),
            names::<CaMaxKey>(),
            names::<OutKey>(),
        ],
    )?;
    let mut model = layered(&args.model.keys, &table)?;
    let continuation = layered(&args.continuation, &table)?.continuation;
    let ca_max = layered(&args.ca_max, &table)?.get()?;
    let list = ca_list(&model.ca)?;
    // The list is the sweep's: resolve the model at a placeholder Ω.
    model.ca = None;
    let spec = model.resolve(SWEEP_NODES).map_err(InputError::from)?;
    let max_seconds = model.max_seconds().map_err(InputError::from)?;
    let deadline = Deadline::after_seconds(max_seconds);
    let out_path = layered(&args.out, &table)?.dir(DEFAULT_OUT)?;
    if continuation {
        refuse_list_settings(args, list.is_some())?;
        let out = OutputDir::prepare(&out_path, &SWEEP_FILES)?;
        return trace(args, ca_max, &spec, &out, deadline, max_seconds);
    }
    if ca_max.is_some() {
        return Err(InputError(
            "invalid ca_max: it bounds sweep --continuation; a list sweep takes its Ω from ca"
                .into(),
        )
        .into());
    }
    let Some(values) = list else {
        return Err(
            InputError(
                "invalid ca = (missing): sweep needs a list 0.01,0.02, a range start:stop:step, or --continuation"
                    .into(),
            ).into(),
        );
    };
    let opts = NewtonOptions {
        deadline,
        ..Default::default()
    };
    list_sweep(args, &spec, &values, &out_path, &opts, max_seconds)
}

/// The settings of a list sweep (a list, shards, resume) refused with `--continuation`.
fn refuse_list_settings(args: &SweepArgs, has_list: bool) -> Result<(), InputError> {
    if has_list {
        return Err(InputError(
            "invalid ca: sweep --continuation traces the branch from Ω = 0.002 and takes no ca list"
                .into(),
        ));
    }
    if let Some(shard) = &args.shard {
        return Err(InputError(format!(
            "invalid shard = {shard}: sweep --continuation traces one branch, which does not split into shards"
        )));
    }
    if args.resume {
        return Err(InputError(
            "invalid resume: sweep --continuation traces one branch and has nothing to resume"
                .into(),
        ));
    }
    Ok(())
}

/// A sweep over the list `values` (or this shard's part of it), each point kept in the points
/// folder as it completes; true when every point has a steady state.
fn list_sweep(
    args: &SweepArgs,
    spec: &ProblemSpec,
    values: &[f64],
    out_path: &Path,
    opts: &NewtonOptions,
    max_seconds: f64,
) -> Result<bool> {
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let problem = problem_record(spec);
    let points_path = out_path.join(POINTS);
    // The shards of a job array share the points folder: each keeps the others' points (and
    // its own from an earlier attempt), as a resume does.
    let keep_points = args.resume || shard.is_some();
    // Checked before anything in the folder changes: a refused resume keeps the old sweep.
    let earlier = if keep_points {
        earlier_points(&points_path, &problem)?
    } else {
        vec![]
    };
    let out = OutputDir::prepare(out_path, &SWEEP_FILES)?;
    if !keep_points {
        let _ = std::fs::remove_dir_all(&points_path);
    }
    let points = OutputDir::prepare(&points_path, &[])?;
    let solver = solver_settings(opts, max_seconds);
    let mine: Vec<f64> = match &shard {
        Some(shard) => shard.values(values),
        None => values.to_vec(),
    };
    let is_done = |ca: f64| earlier.iter().any(|r| r.ca == ca && r.status != "failed");
    let todo: Vec<f64> = mine.iter().copied().filter(|&v| !is_done(v)).collect();
    let record = (&problem, &solver);
    let computed = solve_points(args, spec, &todo, values.len(), opts, &points, record)?;
    // The rows of the requested list, in its order (earlier points outside it are not results).
    let rows: Vec<SweepRow> = mine
        .iter()
        .filter_map(|&ca| {
            computed
                .iter()
                .chain(earlier.iter())
                .find(|r| r.ca == ca)
                .cloned()
        })
        .collect();
    if let Some(shard) = shard {
        shard.write(&out, values, &problem, &solver, &rows)?;
        if !args.json {
            outln!(
                "shard {shard}: {} of {} points; when every shard is done: capsim merge --out {}",
                rows.len(),
                values.len(),
                out.path().display()
            );
        }
        return Ok(rows.iter().all(SweepRow::solved));
    }
    write_sweep(&out, spec, &solver, &rows)?;
    report_rows(args.json, &rows, out.path())?;
    Ok(rows.iter().all(SweepRow::solved))
}

/// The points `todo` (of a list of `total`) solved in parallel, each written to `points` as
/// it completes with the problem's and the solver's `record`.
fn solve_points(
    args: &SweepArgs,
    spec: &ProblemSpec,
    todo: &[f64],
    total: usize,
    opts: &NewtonOptions,
    points: &OutputDir,
    (problem, solver): (&Value, &Value),
) -> Result<Vec<SweepRow>> {
    let pb = progress_bar(args.json);
    pb.set_message(format!("{} of {total} points to compute", todo.len()));
    let done = std::sync::atomic::AtomicUsize::new(0);
    let computed = todo
        .par_iter()
        .map(|&ca| {
            let (row, surface) = solve_point(spec, ca, opts, args.vtk)?;
            if let Some(text) = surface {
                points.write(&surface_name(ca), text.as_bytes())?;
            }
            if row.status != "failed" {
                // Kept as each point completes: an interrupted sweep keeps what it finished.
                let point = PointFile {
                    problem: problem.clone(),
                    solver: solver.clone(),
                    provenance: Provenance::current(),
                    row: row.clone(),
                };
                points.write(&point_name(ca), &json_text(&point)?)?;
            }
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            pb.set_message(format!("{n} of {} points done", todo.len()));
            Ok(row)
        })
        .collect::<Result<_>>();
    pb.finish_and_clear();
    computed
}

/// `sweep --continuation`; true when the branch ended by one of its stopping rules (not a
/// collapsed step or a budget).
fn trace(
    args: &SweepArgs,
    ca_max: Option<f64>,
    spec: &ProblemSpec,
    out: &OutputDir,
    deadline: Deadline,
    max_seconds: f64,
) -> Result<bool> {
    let opts = ContinuationOptions::bounded(ca_max.unwrap_or(0.5), deadline);
    let problem = problem_at(spec, opts.ca_start)?;
    let json = args.json;
    let pb = progress_bar(json);
    let traced = trace_branch(&problem, &opts, &mut |p| {
        pb.set_message(format!("Ω = {:.5}  D = {:.4}", p.ca, p.deformation))
    });
    pb.finish_and_clear();
    let solver = solver_settings(&opts, max_seconds);
    let branch = match traced {
        Ok(b) => b,
        Err(e) => {
            // Nothing traced: the reason, and no files that look like a result.
            eprintln!("error: continuation failed: {e}");
            return Ok(false);
        }
    };
    let rows = branch_rows(&problem, &branch);
    if args.vtk {
        branch_surfaces(out, &problem, &branch)?;
    }
    write_sweep(out, spec, &solver, &rows)?;
    report_rows(json, &rows, out.path())?;
    if !json {
        outln!("branch end: {}", branch.end);
    }
    Ok(!matches!(branch.end, BranchEnd::StepCollapsed))
}

pub(crate) fn report_rows(json: bool, rows: &[SweepRow], out: &Path) -> Result<()> {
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
            "{:>10} {} {} {}  {:>8} {}",
            format!("{}", r.ca),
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
        assert_eq!(point_name(v[5]), "ca_0.06.json");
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
            "0.01,0.01",
        ] {
            assert!(parse_ca_list(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn differences_name_the_fields() {
        let a = serde_json::json!({"law": "NeoHookean", "shape": {"a": 1.0, "b": 1.0}});
        let b = serde_json::json!({"law": "Drop", "shape": {"a": 1.0, "b": 2.0}});
        let mut found = vec![];
        differences(&a, &b, "", &mut found);
        assert_eq!(
            found,
            vec![
                "law: \"NeoHookean\" → \"Drop\"".to_string(),
                "shape.b: 1.0 → 2.0".to_string()
            ]
        );
    }
}
