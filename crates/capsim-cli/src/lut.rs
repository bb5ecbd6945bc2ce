//! `capsim lut`: a look-up table for real-time deformability cytometry in dclab's format
//! (`capsim_front::workflow::lut`), written as lut.txt, lut.csv and summary.json.

use super::output::{json_text, OutputDir};
use super::provenance::Provenance;
use super::run::progress_bar;
use anyhow::Result;
use capsim::solve::transient::Status;
use capsim_front::files::lut::{write_lut_files, LUT_FILES};
use capsim_front::keys::command::OutKey;
use capsim_front::keys::lut::LutKeys;
use capsim_front::keys::tube::TubeKeys;
use capsim_front::keys::{self};
use capsim_front::workflow::lut::{lut, lut_inputs, LutRecord};
use capsim_front::CapsimError;
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/lut";

/// Flags of `capsim lut`: the capsule's keys of `capsim tube` (law, psi, skalak_c, prestress,
/// nodes, max_seconds), the table's (`capsim_front::keys::lut`), the output's.
#[derive(Debug, Args, Clone, Default)]
#[command(after_help = capsim_front::keys::PRECEDENCE)]
pub struct LutArgs {
    #[command(flatten)]
    pub capsule: TubeKeys,
    #[command(flatten)]
    pub table: LutKeys,
    #[command(flatten)]
    pub out: OutKey,
    /// Configuration file (TOML, the flags' names with '_' for '-')
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Print the summary as JSON on stdout (and no progress bar)
    #[arg(long)]
    pub json: bool,
}

/// summary.json: the record and where it was made.
#[derive(Serialize)]
struct Summary<'a> {
    #[serde(flatten)]
    record: &'a LutRecord,
    provenance: &'a Provenance,
}

/// The flags over the `--config` file.
fn layered(args: &LutArgs) -> Result<(TubeKeys, LutKeys, OutKey), CapsimError> {
    let names = [
        keys::names::<TubeKeys>(),
        keys::names::<LutKeys>(),
        keys::names::<OutKey>(),
    ];
    let table = keys::read_config(&args.config, &names)?;
    Ok((
        keys::layered(&args.capsule, &table)?,
        keys::layered(&args.table, &table)?,
        keys::layered(&args.out, &table)?,
    ))
}

/// Runs the command; returns the exit status.
pub fn lut_command(args: &LutArgs) -> Result<u8> {
    let (capsule, table, files) = layered(args)?;
    let (template, plan) = lut_inputs(&capsule, &table)?;
    let max_seconds = capsule.max_seconds()?;
    let deadline = capsim::solve::budget::Deadline::after_seconds(max_seconds).interruptible();
    let out = OutputDir::prepare(&files.dir(DEFAULT_OUT), &LUT_FILES)?;
    let pb = progress_bar(args.json);
    let outcome = lut(&template, &plan, deadline, &mut |a, p| {
        pb.set_message(format!(
            "a/R = {a}  Ca_G = {:.4}  L/2a = {:.5}  deform = {:.5}",
            3.0 * p.ca,
            p.length,
            p.deform
        ));
        pb.tick();
    })?;
    pb.finish_and_clear();
    let provenance = Provenance::current();
    let software = format!(
        "capsim {} ({})",
        provenance.capsim_version, provenance.commit
    );
    let record = &outcome.record;
    let summary = json_text(&Summary {
        record,
        provenance: &provenance,
    })?;
    write_lut_files(&out, &outcome, &summary, &software)?;
    if args.json {
        out!("{}", String::from_utf8(summary)?);
    } else {
        print_summary(record, &out);
    }
    Ok(Status::from_name(record.status).map_or(0, |s| s.exit_code()))
}

fn print_summary(s: &LutRecord, out: &OutputDir) {
    let p = &s.plan;
    outln!(
        "capsim lut: {} capsule (prestress α = {}, N = {}) in a channel of W = {} µm (tube R = {:.4} µm), Q = {} µL/s, η = {} mPa·s",
        s.law,
        s.prestress,
        s.nodes,
        p.channel_width,
        s.tube_radius,
        p.flow_rate,
        p.viscosity
    );
    outln!("  status              {} ({})", s.status, s.reason);
    for r in &s.rows {
        let stop = r
            .stopped
            .as_deref()
            .map_or(String::new(), |w| format!(" (stopped: {w})"));
        outln!(
            "  a/R = {:<6}        {} steady states{stop}",
            r.confinement,
            r.points
        );
    }
    outln!("  modulus             {}", s.modulus);
    outln!("  identifier          {}", p.identifier);
    outln!(
        "  work                {} points, {:.1} s",
        s.points,
        s.time_seconds
    );
    outln!("  files               {}", out.path().display());
}
