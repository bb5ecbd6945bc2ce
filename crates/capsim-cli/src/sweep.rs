//! `capsim sweep` and `capsim merge`: the keys read, the sweep workflow run
//! (`capsim_front::workflow::sweep`), the table printed.

use super::args::{layered, names, read_config, CaMaxKey, ContinuationKey, OutKey, SweepArgs};
use super::output::{json_text, OutputDir};
use super::run::progress_bar;
use anyhow::Result;
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::{BranchEnd, ContinuationOptions};
use capsim::solve::newton::NewtonOptions;
use capsim::CapsimError;
use capsim_front::files::sweep::{write_sweep, SWEEP_FILES};
use capsim_front::keys::model2d::Model2dKeys;
use capsim_front::records::sweep::SweepRow;
use capsim_front::workflow::store::{merged_rows, shard_records, Shard};
use capsim_front::workflow::sweep::{list_sweep, trace_sweep, ListSweep, SWEEP_NODES};
use std::path::Path;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/sweep";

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
    let list = model.ca.as_ref().map(|c| c.values()).transpose()?;
    // The list is the sweep's: resolve the model at a placeholder Ω.
    model.ca = None;
    let spec = model.resolve(SWEEP_NODES)?;
    let max_seconds = model.max_seconds()?;
    let deadline = Deadline::after_seconds(max_seconds);
    let out_path = layered(&args.out, &table)?.dir(DEFAULT_OUT);
    if continuation {
        refuse_list_settings(args, list.is_some())?;
        let opts = ContinuationOptions::bounded(ca_max.unwrap_or(0.5), deadline);
        return continuation_sweep(args, &spec, &opts, max_seconds, &out_path);
    }
    if ca_max.is_some() {
        return Err(CapsimError::refused_setting(
            "ca_max",
            "it bounds sweep --continuation; a list sweep takes its Ω from ca",
        )
        .into());
    }
    let Some(values) = list else {
        return Err(CapsimError::refused(
            "ca",
            "(missing)",
            "sweep needs a list 0.01,0.02, a range start:stop:step, or --continuation",
        )
        .into());
    };
    let plan = ListSweep {
        spec: &spec,
        values: &values,
        shard: args.shard.as_deref().map(Shard::parse).transpose()?,
        resume: args.resume,
        vtk: args.vtk,
        newton: NewtonOptions {
            deadline,
            ..Default::default()
        },
        max_seconds,
    };
    let pb = progress_bar(args.json);
    let swept = list_sweep(&plan, &out_path, &|m| pb.set_message(m))?;
    pb.finish_and_clear();
    match swept.shard {
        Some(shard) if !args.json => outln!(
            "shard {shard}: {} of {} points; when every shard is done: capsim merge --out {}",
            swept.rows.len(),
            values.len(),
            out_path.display()
        ),
        Some(_) => {}
        None => report_rows(args.json, &swept.rows, &out_path)?,
    }
    Ok(swept.rows.iter().all(SweepRow::solved))
}

/// `sweep --continuation`: true when the branch ended by one of its stopping rules (not a
/// collapsed step or a budget).
fn continuation_sweep(
    args: &SweepArgs,
    spec: &capsim::problem::ProblemSpec,
    opts: &ContinuationOptions,
    max_seconds: f64,
    out_path: &Path,
) -> Result<bool> {
    let out = OutputDir::prepare(out_path, &SWEEP_FILES)?;
    let pb = progress_bar(args.json);
    let traced = trace_sweep(spec, opts, max_seconds, &out, args.vtk, &mut |m| {
        pb.set_message(m)
    })?;
    pb.finish_and_clear();
    match traced {
        Ok(t) => {
            report_rows(args.json, &t.rows, out.path())?;
            if !args.json {
                outln!("branch end: {}", t.end);
            }
            Ok(!matches!(t.end, BranchEnd::StepCollapsed))
        }
        Err(e) => {
            // Nothing traced: the reason, and no files that look like a result.
            eprintln!("error: continuation failed: {e}");
            Ok(false)
        }
    }
}

/// The settings of a list sweep (a list, shards, resume) refused with `--continuation`.
fn refuse_list_settings(args: &SweepArgs, has_list: bool) -> Result<(), CapsimError> {
    if has_list {
        return Err(CapsimError::refused_setting(
            "ca",
            "sweep --continuation traces the branch from Ω = 0.002 and takes no ca list",
        ));
    }
    if let Some(shard) = &args.shard {
        return Err(CapsimError::refused(
            "shard",
            shard,
            "sweep --continuation traces one branch, which does not split into shards",
        ));
    }
    if args.resume {
        return Err(CapsimError::refused_setting(
            "resume",
            "sweep --continuation traces one branch and has nothing to resume",
        ));
    }
    Ok(())
}

/// `capsim merge`: the shards' rows written as the unsharded sweep; true when every point has
/// a steady state.
pub fn merge(args: &super::args::MergeArgs) -> Result<bool> {
    let dir = args.out.clone().unwrap_or_else(|| DEFAULT_OUT.into());
    let records = shard_records(&dir)?;
    let rows = merged_rows(&records)?;
    let first = &records[0];
    let mut problem = first.problem.clone();
    if let Some(map) = problem.as_object_mut() {
        map.insert("capillary_number".into(), first.values[0].into());
    }
    let spec: capsim::problem::ProblemSpec = serde_json::from_value(problem)
        .map_err(|e| CapsimError::refused_setting("shard problem", e.to_string()))?;
    let out = OutputDir::prepare(&dir, &SWEEP_FILES)?;
    write_sweep(&out, &spec, &first.solver, &rows)?;
    report_rows(args.json, &rows, out.path())?;
    Ok(rows.iter().all(SweepRow::solved))
}

/// The table of a sweep's rows (or its JSON), and where its files are.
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
