//! `capsim tube` end to end: the command reports what the library computes for the same
//! problem (its continuation's last steady state), writes its files, reads a TOML file under
//! its flags, and stops with status failed (exit 4) when the branch does not reach its Ca.

use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::spec::TubeSpec;
use capsim::tube::TubeResolution;
use std::path::PathBuf;
use std::process::{Command, Output};

fn capsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(args)
        .output()
        .expect("runs")
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsim-tube-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn the_command_reports_the_librarys_steady_state() {
    let dir = temp_dir("steady");
    let out = dir.join("out");
    let config = dir.join("tube.toml");
    std::fs::write(&config, "confinement = 0.7\nnodes = 16\nca_g = 0.9\n").unwrap();
    let o = capsim(&[
        "tube",
        "--config",
        config.to_str().unwrap(),
        "--ca-g",
        "0.06",
        "--json",
        "--vtk",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{o:?}");
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(summary["status"], "steady");
    let spec = TubeSpec {
        confinement: 0.7,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca: 0.02,
        nodes: 16,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    let points = spec
        .steady_branch(&NewtonOptions::default(), &mut |_| {})
        .unwrap()
        .points;
    let last = points[points.len() - 1];
    let steady = &summary["steady"];
    let u = steady["velocity"].as_f64().unwrap();
    let dp = steady["extra_pressure_drop"].as_f64().unwrap();
    println!(
        "U/V {u}, Δp⁺ {dp} (library {}, {})",
        last.velocity, last.extra_pressure_drop
    );
    assert_eq!(u, last.velocity);
    assert_eq!(dp, last.extra_pressure_drop);
    assert!((summary["problem"]["ca_g"].as_f64().unwrap() - 0.06).abs() < 1e-15);
    for file in [
        "summary.json",
        "branch.csv",
        "branch.svg",
        "profile.csv",
        "profile.svg",
    ] {
        assert!(out.join(file).is_file(), "{file}");
    }
    let branch = std::fs::read_to_string(out.join("branch.csv")).unwrap();
    assert_eq!(
        branch.lines().filter(|l| !l.starts_with('#')).count(),
        points.len() + 1
    );
}

/// A capsule that does not fit the tube at rest (a/R = 1.02): the library's route through
/// a/R = 0.9 and the continuation in a/R, its branch down in Ca recorded.
#[test]
fn a_capsule_wider_than_the_tube_is_reached_by_continuation_in_confinement() {
    let dir = temp_dir("wide");
    let o = capsim(&[
        "tube",
        "--confinement",
        "1.02",
        "--nodes",
        "16",
        "--json",
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{o:?}");
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let spec = TubeSpec {
        confinement: 1.02,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca: 0.05 / 3.0,
        nodes: 16,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    let b = spec
        .steady_branch(&NewtonOptions::default(), &mut |_| {})
        .unwrap();
    assert_eq!(summary["problem"]["confinement"].as_f64(), Some(1.02));
    assert_eq!(
        summary["steady"]["velocity"].as_f64(),
        Some(b.points[b.points.len() - 1].velocity)
    );
    assert!(summary["reason"]
        .as_str()
        .unwrap()
        .contains("continuation in a/R"));
    assert_eq!(
        summary["branch_points"].as_u64(),
        Some(b.points.len() as u64)
    );
    // At a/R = 1.2 the continuation stalls at N = 16 (near 1.16): no steady state, exit 4,
    // the a/R reached in the reason (not a refusal of the input).
    let o = capsim(&[
        "tube",
        "--confinement",
        "1.2",
        "--nodes",
        "16",
        "--json",
        "--out",
        dir.join("wider").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(4), "{o:?}");
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let reason = summary["reason"].as_str().unwrap();
    assert!(
        reason.contains("no steady state reached at a/R = 1.2"),
        "{reason}"
    );
}

#[test]
fn a_branch_that_stops_short_is_failed_with_exit_4() {
    let dir = temp_dir("failed");
    let out = dir.join("out");
    // An uninflated capsule's compressed rear stalls the branch; the time limit ends it.
    let o = capsim(&[
        "tube",
        "--confinement",
        "0.5",
        "--prestress",
        "0",
        "--ca",
        "0.05",
        "--nodes",
        "16",
        "--max-seconds",
        "3",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(4), "{o:?}");
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(summary["status"], "failed");
    assert!(summary["steady"].is_null());
    println!("{}", summary["reason"]);
    assert!(out.join("branch.csv").is_file() && out.join("summary.json").is_file());
}

/// `--critical` reports the library's loss of the steady state at N/2, 3N/4, N (here 12, 18,
/// 24, the finest the library's fold at N = 24 from the same Ca), with its exit status.
#[test]
fn the_critical_study_reports_the_librarys_fold() {
    let dir = temp_dir("critical");
    let out = dir.join("out");
    let o = capsim(&[
        "tube",
        "--critical",
        "--nodes",
        "24",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let code = o.status.code().unwrap();
    let converged = summary["converged"].as_bool().unwrap();
    let found = summary["kind"] == "fold" && summary["ca_critical"].is_number();
    assert_eq!(
        code,
        if converged {
            0
        } else if found {
            3
        } else {
            4
        }
    );
    let spec = TubeSpec {
        confinement: 0.9,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca: 0.05 / 3.0,
        nodes: 24,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    let (_, loss) = spec
        .steady_loss(&NewtonOptions::default(), &mut |_| {})
        .unwrap();
    let finest = &summary["resolutions"][2];
    println!("exit {code}, finest {finest}");
    assert_eq!(finest["nodes"], 24);
    assert_eq!(finest["ca"].as_f64().unwrap(), loss.ca);
    assert_eq!(finest["kind"], "fold");
    for file in [
        "summary.json",
        "critical.csv",
        "critical.svg",
        "critical.png",
    ] {
        assert!(out.join(file).is_file(), "{file}");
    }
    let o = capsim(&["tube", "--critical", "--nodes", "12"]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    let message = String::from_utf8_lossy(&o.stderr);
    assert!(
        message.contains("nodes") && message.contains("[16, 256]"),
        "{message}"
    );
}

/// A passage through a constriction (truth: the library's passage of the same capsule, the
/// same numbers in summary.json) and through a pore stopped by t_max (exit 3); the channel's
/// keys refused where they do not apply, with no output folder made.
#[test]
fn a_passage_reports_the_librarys_and_bad_channels_are_refused() {
    use capsim::geometry::channel::Constriction;
    use capsim::tube::passage::{default_path, pass_through};
    use capsim_core::budget::Deadline;
    use capsim_core::rkc::IntegratorOptions;
    let dir = temp_dir("passage");
    let out = dir.join("out");
    let o = capsim(&[
        "tube",
        "--channel",
        "constriction",
        "--throat",
        "0.8",
        "--confinement",
        "0.4",
        "--nodes",
        "12",
        "--vtk",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(s["status"], "passed");
    let channel = Constriction::new(0.8, 1.0).unwrap();
    let law = LawSpec::NeoHookean.law_with_prestress(0.05).unwrap();
    let options = IntegratorOptions {
        t_max: 30.0,
        atol: 1e-9,
        rtol: 1e-7,
        max_steps: 1_000_000,
        initial_step: 1e-3,
        deadline: Deadline::none(),
    };
    let p = pass_through(
        &channel,
        ((0.4, law, 0.05 / 3.0, 12), 1.0),
        default_path(&channel, 0.4),
        (&TubeResolution::default(), &options),
        &mut |_| {},
    )
    .unwrap();
    let (entry, exit) = (p.summary.entry_time.unwrap(), p.summary.exit_time.unwrap());
    println!(
        "entry {entry}, exit {exit}, largest tension {:?}",
        p.summary.max_tension
    );
    assert_eq!(s["summary"]["entry_time"].as_f64(), Some(entry));
    assert_eq!(
        s["summary"]["max_tension"][0].as_f64(),
        Some(p.summary.max_tension[0])
    );
    assert!(entry < exit);
    for f in [
        "passage.csv",
        "passage.svg",
        "pressure.svg",
        "profile.svg",
        "summary.json",
        "wall.vtp",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    // The membrane along the path for ParaView: every frame of the library's passage, listed
    // with its time, each a surface with its tensions.
    let pvd = std::fs::read_to_string(out.join("passage.pvd")).unwrap();
    let frames = &p.surfaces.0;
    assert!(frames.len() >= 40, "{} frames", frames.len());
    assert_eq!(pvd.matches("<DataSet").count(), frames.len());
    let (time, _) = frames[frames.len() / 2];
    assert!(pvd.contains(&format!("timestep=\"{time:?}\"")), "{pvd}");
    let last = format!("frames/frame_{:04}.vtp", frames.len() - 1);
    let vtp = std::fs::read_to_string(out.join(&last)).unwrap();
    assert!(vtp.contains("Name=\"tension_s\""), "{last}");
    let pore = capsim(&[
        "tube",
        "--channel",
        "pore",
        "--pore-radius",
        "0.6",
        "--confinement",
        "0.4",
        "--nodes",
        "12",
        "--t-max",
        "0.2",
        "--json",
        "--out",
        dir.join("pore").to_str().unwrap(),
    ]);
    assert_eq!(pore.status.code(), Some(3), "{pore:?}");
    // A wall read from a table in µm (examples/data/wall_profile.csv: narrowest 7.5 µm of 10).
    let wall = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/data/wall_profile.csv"
    );
    let profile = capsim(&[
        "tube",
        "--channel",
        "profile",
        "--wall-profile",
        wall,
        "--confinement",
        "0.4",
        "--nodes",
        "12",
        "--t-max",
        "0.2",
        "--json",
        "--out",
        dir.join("profile").to_str().unwrap(),
    ]);
    assert_eq!(profile.status.code(), Some(3), "{profile:?}");
    let s: serde_json::Value = serde_json::from_slice(&profile.stdout).unwrap();
    let narrowest = s["problem"]["narrowest"].as_f64().unwrap();
    assert!((narrowest - 0.75).abs() < 1e-5, "{narrowest}");
    for (args, field) in [
        (&["--channel", "constriction"][..], "throat"),
        (&["--throat", "0.5"][..], "throat"),
        (
            &[
                "--channel",
                "pore",
                "--pore-radius",
                "0.6",
                "--throat",
                "0.5",
            ][..],
            "throat",
        ),
        (
            &[
                "--channel",
                "pore",
                "--pore-radius",
                "0.6",
                "--corner",
                "0.5",
            ][..],
            "corner",
        ),
        (
            &["--channel", "constriction", "--throat", "0.5", "--critical"][..],
            "critical",
        ),
        (&["--t-max", "3"][..], "t_max"),
        (&["--channel", "venturi"][..], "channel"),
        (&["--wall-profile", "wall.csv"][..], "wall_profile"),
        (&["--channel", "profile"][..], "wall_profile"),
        (
            &["--channel", "profile", "--wall-profile", "/nonexistent.csv"][..],
            "wall_profile",
        ),
    ] {
        let bad = dir.join("bad");
        let mut all = vec!["tube"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", bad.to_str().unwrap()]);
        let o = capsim(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(field), "{args:?}: {err}");
        assert!(!bad.exists(), "{args:?}: no output for refused input");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
