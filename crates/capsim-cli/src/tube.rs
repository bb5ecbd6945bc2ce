//! `capsim tube`: a capsule's steady motion on the axis of a straight tube
//! (`capsim_front::workflow::tube`), written as summary.json, branch.csv/svg and
//! profile.csv/svg; with `--channel constriction|pore`, the passage (`super::passage`).

use super::output::{json_text, OutputDir};
use super::provenance::Provenance;
use super::run::progress_bar;
use anyhow::Result;
use capsim::solve::transient::Status;
use capsim::tube::critical::LossKind;
use capsim::tube::spec::TubeSpec;
use capsim_front::files::tube::{
    write_tube_critical_files, write_tube_files, TUBE_CRITICAL_FILES, TUBE_FILES,
};
use capsim_front::keys::command::OutKey;
use capsim_front::keys::tube::TubeKeys;
use capsim_front::keys::{self};
use capsim_front::records::tube::{TubeCriticalRecord, TubeRecord};
use capsim_front::workflow::critical::exit_status;
use capsim_front::workflow::tube::{critical_nodes, tube, tube_critical};
use capsim_front::CapsimError;
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/tube";

/// Flags of `capsim tube`: the problem's keys (`capsim_front::keys::tube`), the output's.
#[derive(Debug, Args, Clone, Default)]
#[command(after_help = capsim_front::keys::PRECEDENCE)]
pub struct TubeArgs {
    #[command(flatten)]
    pub keys: TubeKeys,
    #[command(flatten)]
    pub out: OutKey,
    /// Configuration file (TOML, the flags' names with '_' for '-')
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Print the summary as JSON on stdout (and no progress bar)
    #[arg(long)]
    pub json: bool,
    /// Also write the steady membrane and the wall for ParaView (capsule.vtp with the stretches
    /// and tensions, wall.vtp); with a passage, the membrane along the path (frames/, listed by
    /// passage.pvd with their times) and wall.vtp
    #[arg(long)]
    pub vtk: bool,
}

/// summary.json: the record and where it was made.
#[derive(Serialize)]
struct Summary<'a> {
    #[serde(flatten)]
    record: &'a TubeRecord,
    provenance: Provenance,
}

/// The flags over the `--config` file.
fn layered(args: &TubeArgs) -> Result<(TubeKeys, OutKey), CapsimError> {
    let table = keys::read_config(
        &args.config,
        &[keys::names::<TubeKeys>(), keys::names::<OutKey>()],
    )?;
    Ok((
        keys::layered(&args.keys, &table)?,
        keys::layered(&args.out, &table)?,
    ))
}

/// Runs the command; returns the exit status.
pub fn tube_command(args: &TubeArgs) -> Result<u8> {
    let (model, files) = layered(args)?;
    let spec = model.resolve()?;
    let max_seconds = model.max_seconds()?;
    let deadline = capsim::solve::budget::Deadline::after_seconds(max_seconds).interruptible();
    if let Some(channel) = model.passage_channel()? {
        let channel = (&channel, model.t_max());
        return super::passage::passage_command(args, &spec, channel, &files, deadline);
    }
    if model.critical {
        if args.vtk {
            return Err(CapsimError::refused(
                "vtk",
                "true",
                "the critical study writes no surfaces (run without --critical at a Ca for them)",
            )
            .into());
        }
        return critical_command(args, &spec, &files, deadline);
    }
    let out = OutputDir::prepare(&files.dir(DEFAULT_OUT), &TUBE_FILES)?;
    let pb = progress_bar(args.json);
    let outcome = tube(&spec, deadline, &mut |p| {
        pb.set_message(format!(
            "Ca_G = {:.4}  U/V = {:.6}  Δp⁺ = {:.5}  L/2a = {:.5}",
            3.0 * p.ca,
            p.velocity,
            p.extra_pressure_drop,
            p.length
        ));
        pb.tick();
    })?;
    pb.finish_and_clear();
    let record = &outcome.record;
    let summary = json_text(&Summary {
        record,
        provenance: Provenance::current(),
    })?;
    let comments = vec![format!(
        "capsim tube: a/R = {}, law {}, prestress {}, Ca = {} (Ca_G = {}), N = {}",
        record.problem.confinement,
        record.problem.law,
        record.problem.prestress,
        short(record.problem.ca),
        short(record.problem.ca_g),
        record.problem.nodes
    )];
    write_tube_files(&out, &outcome, (&summary, args.vtk), &comments)?;
    if args.json {
        out!("{}", String::from_utf8(summary)?);
    } else {
        print_summary(record, &out);
    }
    Ok(Status::from_name(record.status).map_or(0, |s| s.exit_code()))
}

/// `capsim tube --critical`: the loss of the steady state at three resolutions; exit 0 when
/// the critical Ca converged, 3 for a fold without a converged error bar, 4 for no fold.
fn critical_command(
    args: &TubeArgs,
    spec: &TubeSpec,
    files: &OutKey,
    deadline: capsim::solve::budget::Deadline,
) -> Result<u8> {
    critical_nodes(spec)?;
    let out = OutputDir::prepare(&files.dir(DEFAULT_OUT), &TUBE_CRITICAL_FILES)?;
    let pb = progress_bar(args.json);
    let outcome = tube_critical(spec, deadline, &mut |n, p| {
        pb.set_message(format!(
            "N = {n}  L₁/a = {:.5}  Ca_G = {:.6}  U/V = {:.6}",
            p.length,
            3.0 * p.ca,
            p.state.velocity
        ));
        pb.tick();
    })?;
    pb.finish_and_clear();
    let record = &outcome.record;
    let summary = json_text(&CriticalSummary {
        record,
        provenance: Provenance::current(),
    })?;
    let comments = vec![format!(
        "capsim tube --critical: a/R = {}, law {}, prestress {}, from Ca = {}, N = {:?}",
        record.problem.confinement,
        record.problem.law,
        record.problem.prestress,
        short(record.problem.ca),
        outcome.walks.iter().map(|w| w.0).collect::<Vec<_>>()
    )];
    write_tube_critical_files(&out, &outcome.walks, &summary, &comments)?;
    if args.json {
        out!("{}", String::from_utf8(summary)?);
    } else {
        print_critical(record, &out);
    }
    let found = record.kind == LossKind::Fold && record.ca_critical.is_some();
    Ok(exit_status(record.converged, found))
}

/// summary.json of the critical study.
#[derive(Serialize)]
struct CriticalSummary<'a> {
    #[serde(flatten)]
    record: &'a TubeCriticalRecord,
    provenance: Provenance,
}

fn print_critical(s: &TubeCriticalRecord, out: &OutputDir) {
    let p = &s.problem;
    outln!(
        "capsim tube --critical: {} capsule, a/R = {}, prestress α = {}, from Ca = {} (Ca_G = {})",
        p.law,
        p.confinement,
        p.prestress,
        short(p.ca),
        short(p.ca_g)
    );
    for r in &s.resolutions {
        outln!(
            "  N = {:<4} {:<16} Ca = {:.8e} (Ca_G = {:.8e}), L₁/a = {:.6}, L/2a = {:.6}",
            r.nodes,
            kind_name(r.kind),
            r.ca,
            r.ca_g,
            r.elongation,
            r.steady.length
        );
    }
    match (s.ca_critical, s.ca_critical_error) {
        (Some(c), Some(e)) => outln!(
            "  critical Ca         {c:.8e} ± {e:.1e} (Ca_G {:.8e} ± {:.1e}), {}",
            3.0 * c,
            3.0 * e,
            if s.converged {
                "converged in N"
            } else {
                "NOT converged in N"
            }
        ),
        _ => outln!("  critical Ca         none ({})", kind_name(s.kind)),
    }
    outln!("  note                {}", s.reason);
    outln!("  work                {:.1} s", s.time_seconds);
    outln!("  files               {}", out.path().display());
}

/// The loss's name as the record writes it.
fn kind_name(kind: LossKind) -> &'static str {
    match kind {
        LossKind::Fold => "fold",
        LossKind::UnboundedLength => "unbounded-length",
        LossKind::Stalled => "stalled",
    }
}

fn print_summary(s: &TubeRecord, out: &OutputDir) {
    let p = &s.problem;
    outln!(
        "capsim tube: {} capsule, a/R = {}, prestress α = {}, Ca = μV/E_s = {} (Ca_G = μV/G_s = {}), λ = {} (a steady state does not depend on it), N = {}",
        p.law,
        p.confinement,
        p.prestress,
        short(p.ca),
        short(p.ca_g),
        p.viscosity_ratio,
        p.nodes
    );
    outln!("  status              {} ({})", s.status, s.reason);
    if let Some(st) = &s.steady {
        outln!("  U/V                 {:.8}", st.velocity);
        outln!(
            "  Δp⁺ R/μV            {:.8} (end pressures), {:.8} (reciprocal theorem)",
            st.extra_pressure_drop,
            st.extra_pressure_drop_reciprocal
        );
        outln!("  L/2a, width/a       {:.6}, {:.6}", st.length, st.width);
        outln!("  gap to the wall     {:.6} R", st.gap);
        outln!("  volume multiplier   {:.1e}", st.volume_multiplier);
    }
    if let Some(note) = &s.compression {
        outln!("  compression         {note}");
    }
    if let Some(note) = &s.ends {
        outln!("  warning             {note}");
    }
    outln!(
        "  work                {} steady states along Ca, {:.1} s; wall {} nodes, sections at x/R = {:?}",
        s.branch_points,
        s.time_seconds,
        p.wall_nodes,
        p.sections
    );
    outln!("  files               {}", out.path().display());
}

/// A number to 10 significant digits without trailing zeros (0.0333333333, not
/// 0.03333333333333333).
fn short(v: f64) -> String {
    let text = format!("{v:.9e}");
    text.parse::<f64>().map_or(text, |r| format!("{r}"))
}
