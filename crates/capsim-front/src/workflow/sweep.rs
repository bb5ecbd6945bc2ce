//! The axisymmetric sweep: steady states at a list of capillary numbers (in parallel, each
//! kept as it completes; resumed, or split over a job array's shards), or the whole branch by
//! pseudo-arclength continuation.

use super::store::{earlier_points, keep_point, surface_name, Shard, POINTS};
use crate::files::sweep::{branch_surfaces, surface_text, write_sweep, SWEEP_FILES};
use crate::records::critical::problem_record;
use crate::records::solver_record;
use crate::records::sweep::SweepRow;
use crate::CapsimError;
use anyhow::Result;
use capsim::observables::{taylor_deformation, Observables};
use capsim::problem::{Problem, ProblemSpec};
use capsim::solve::continuation::{trace_branch, Branch, BranchEnd, ContinuationOptions};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::unstable_modes;
use capsim::solve::workflow::solve_steady;
use capsim_io::output::OutputDir;
use rayon::prelude::*;
use std::path::Path;

/// Default resolution of a sweep.
pub const SWEEP_NODES: usize = 24;

/// The problem of `spec` at Ω = `ca`.
pub fn problem_at(spec: &ProblemSpec, ca: f64) -> Result<Problem, CapsimError> {
    ProblemSpec {
        capillary_number: ca,
        ..spec.clone()
    }
    .build()
}

/// The row of a steady state `s` found at Ω = `ca`, with its stability.
fn steady_row(problem: &Problem, ca: f64, s: &capsim::solve::steady::SteadyState) -> SweepRow {
    let o = Observables::of(problem, s.meridian());
    let modes = unstable_modes(problem, s);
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

/// The steady state at one Ω: its row (a failed solve is a row too, with its reason).
/// With `vtk`, also the point's surface for ParaView (the text of `points/ca_Ω.vtp`).
pub fn solve_point(
    spec: &ProblemSpec,
    ca: f64,
    opts: &NewtonOptions,
    vtk: bool,
) -> Result<(SweepRow, Option<String>), CapsimError> {
    let problem = problem_at(spec, ca)?;
    let row = match solve_steady(&problem, problem.reference_meridian(), opts) {
        Ok(s) => {
            let surface = vtk.then(|| surface_text(&problem, s.meridian()));
            return Ok((steady_row(&problem, ca, &s), surface));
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
    Ok((row, None))
}

/// The rows of a traced branch, in its order.
pub fn branch_rows(problem: &Problem, branch: &Branch) -> Vec<SweepRow> {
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

/// A sweep over a list of Ω.
pub struct ListSweep<'a> {
    /// The problem (its Ω replaced by each point's).
    pub spec: &'a ProblemSpec,
    /// The whole list, in the order given.
    pub values: &'a [f64],
    /// This job's shard of the list (every point without).
    pub shard: Option<Shard>,
    /// Keep the points already computed for the same problem.
    pub resume: bool,
    /// Also write each steady surface (`points/ca_Ω.vtp`).
    pub vtk: bool,
    /// Newton's settings (with the time limit).
    pub newton: NewtonOptions,
    /// The time limit, s, as recorded.
    pub max_seconds: f64,
}

/// A list sweep's rows, in the list's order (this shard's, with a shard).
pub struct ListSwept {
    /// The rows.
    pub rows: Vec<SweepRow>,
    /// The shard computed, whose rows went to `shards/` (no sweep files yet: `merge` writes
    /// them).
    pub shard: Option<Shard>,
}

/// The sweep over the list of `plan` (or its shard's part of it) into `out_path`, each point
/// kept in the points folder as it completes; `progress` is told each point's completion.
pub fn list_sweep(
    plan: &ListSweep,
    out_path: &Path,
    progress: &(dyn Fn(String) + Sync),
) -> Result<ListSwept> {
    let problem = problem_record(plan.spec);
    let points_path = out_path.join(POINTS);
    // The shards of a job array share the points folder: each keeps the others' points (and
    // its own from an earlier attempt), as a resume does.
    let keep_points = plan.resume || plan.shard.is_some();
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
    let solver = solver_record(&plan.newton, plan.max_seconds);
    let mine: Vec<f64> = match &plan.shard {
        Some(shard) => shard.values(plan.values),
        None => plan.values.to_vec(),
    };
    let is_done = |ca: f64| earlier.iter().any(|r| r.ca == ca && r.answered());
    let todo: Vec<f64> = mine.iter().copied().filter(|&v| !is_done(v)).collect();
    progress(format!(
        "{} of {} points to compute",
        todo.len(),
        plan.values.len()
    ));
    let computed = solve_points(plan, &todo, &points, (&problem, &solver), progress)?;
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
    match plan.shard {
        Some(shard) => shard.write(&out, plan.values, (&problem, &solver), &rows)?,
        None => write_sweep(&out, plan.spec, &solver, &rows)?,
    }
    Ok(ListSwept {
        rows,
        shard: plan.shard,
    })
}

/// The points `todo` solved in parallel, each written to `points` as it completes with the
/// problem's and the solver's `record`.
fn solve_points(
    plan: &ListSweep,
    todo: &[f64],
    points: &OutputDir,
    record: (&serde_json::Value, &serde_json::Value),
    progress: &(dyn Fn(String) + Sync),
) -> Result<Vec<SweepRow>> {
    let done = std::sync::atomic::AtomicUsize::new(0);
    todo.par_iter()
        .map(|&ca| {
            let (row, surface) = solve_point(plan.spec, ca, &plan.newton, plan.vtk)?;
            if let Some(text) = surface {
                points.write(&surface_name(ca), text.as_bytes())?;
            }
            if row.answered() {
                // Kept as each point completes: an interrupted sweep keeps what it finished.
                keep_point(points, &row, record)?;
            }
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(format!("{n} of {} points done", todo.len()));
            Ok(row)
        })
        .collect()
}

/// A traced branch's rows and how it ended.
pub struct Traced {
    /// The rows along the branch.
    pub rows: Vec<SweepRow>,
    /// Why the continuation stopped.
    pub end: BranchEnd,
}

/// `sweep --continuation`: the branch of `spec` up to `opts.ca_max` into `out` (with `vtk`,
/// its surfaces and `branch.pvd`); `Ok(Err(e))` when nothing was traced (no files written).
pub fn trace_sweep(
    spec: &ProblemSpec,
    opts: &ContinuationOptions,
    max_seconds: f64,
    out: &OutputDir,
    vtk: bool,
    progress: &mut dyn FnMut(String),
) -> Result<Result<Traced, CapsimError>> {
    let problem = problem_at(spec, opts.ca_start)?;
    let traced = trace_branch(&problem, opts, &mut |p| {
        progress(format!("Ω = {:.5}  D = {:.4}", p.ca, p.deformation))
    });
    let branch = match traced {
        Ok(b) => b,
        Err(e) => return Ok(Err(e)),
    };
    let rows = branch_rows(&problem, &branch);
    if vtk {
        branch_surfaces(out, &problem, &branch)?;
    }
    write_sweep(out, spec, &solver_record(opts, max_seconds), &rows)?;
    Ok(Ok(Traced {
        rows,
        end: branch.end,
    }))
}
