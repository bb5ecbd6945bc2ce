//! `capsim tube --channel constriction|pore`: the capsule carried from rest through the
//! channel (`capsim_front::workflow::passage`), written as summary.json, passage.csv,
//! passage.svg, pressure.svg and profile.svg (with `--vtk` also frames/, passage.pvd and
//! wall.vtp).

use super::output::{json_text, OutputDir};
use super::run::progress_bar;
use super::tube::TubeArgs;
use anyhow::Result;
use capsim::solve::budget::Deadline;
use capsim::solve::transient::Status;
use capsim::tube::spec::TubeSpec;
use capsim_front::files::passage::{write_passage_files, PASSAGE_FILES};
use capsim_front::keys::command::OutKey;
use capsim_front::keys::tube::PassageChannel;
use capsim_front::workflow::passage::{passage, PassageRecord};

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/passage";

/// Runs the passage; returns the exit status (0 passed, 3 t_max reached, 4 failed).
pub fn passage_command(
    args: &TubeArgs,
    spec: &TubeSpec,
    channel: (&PassageChannel, f64),
    files: &OutKey,
    deadline: Deadline,
) -> Result<u8> {
    let out = OutputDir::prepare(&files.dir(DEFAULT_OUT), &PASSAGE_FILES)?;
    let pb = progress_bar(args.json);
    let outcome = passage(spec, channel, deadline, &mut |s| {
        pb.set_message(format!(
            "t = {:.4}  x_c/R = {:.4}  U/V = {:.5}  L/2a = {:.5}  T_max = {:.4}  Δp⁺ = {:.4}",
            s.time, s.centroid, s.velocity, s.length, s.max_tension, s.extra_pressure_drop
        ));
        pb.tick();
    })?;
    pb.finish_and_clear();
    let record = &outcome.record;
    let summary = json_text(record)?;
    let (p, c) = (&record.problem, &record.problem.capsule);
    let comments = vec![format!(
        "capsim tube --channel {}: narrowest R/R₀ = {}, a/R = {}, law {}, prestress {}, Ca = {}, N = {}",
        c.channel, p.narrowest, c.confinement, c.law, c.prestress, c.ca, c.nodes
    )];
    write_passage_files(&out, &outcome, (&summary, args.vtk), &comments)?;
    if args.json {
        out!("{}", String::from_utf8(summary)?);
    } else {
        print_passage(record, &out);
    }
    Ok(Status::from_name(record.status).map_or(0, |s| s.exit_code()))
}

/// The passage on the terminal.
fn print_passage(s: &PassageRecord, out: &OutputDir) {
    let (p, c, m) = (&s.problem, &s.problem.capsule, &s.summary);
    outln!(
        "capsim tube --channel {}: {} capsule, a/R = {}, prestress α = {}, Ca = {} (Ca_G = {}), λ = {}, N = {}; narrowest radius {} R over x/R in [{}, {}]",
        c.channel, c.law, c.confinement, c.prestress, c.ca, c.ca_g, c.viscosity_ratio, c.nodes, p.narrowest, p.feature[0], p.feature[1]
    );
    outln!("  status              {} ({})", s.status, s.reason);
    let time = |t: Option<f64>| t.map_or("not reached".to_string(), |t| format!("{t:.5} R/V"));
    outln!("  front enters        {}", time(m.entry_time));
    outln!("  rear leaves         {}", time(m.exit_time));
    outln!(
        "  largest tension     {:.6} E_s at t = {:.4} R/V, centroid x = {:.4} R",
        m.max_tension[0],
        m.max_tension[1],
        m.max_tension[2]
    );
    outln!(
        "  largest L/2a        {:.6} at centroid x = {:.4} R",
        m.max_length[0],
        m.max_length[1]
    );
    outln!(
        "  U/V                 {:.6} … {:.6}",
        m.velocity_range[0],
        m.velocity_range[1]
    );
    outln!("  volume drift        {:.1e}", m.volume_drift);
    for note in &s.notes {
        outln!("  note                {note}");
    }
    outln!(
        "  work                {} states kept, {:.1} s; path x/R from {} to {}",
        s.states,
        s.time_seconds,
        p.path[0],
        p.path[1]
    );
    outln!("  files               {}", out.path().display());
}
