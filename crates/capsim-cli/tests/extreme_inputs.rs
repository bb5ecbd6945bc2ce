//! Valid but extreme inputs end in bounded time with a status that says what happened, and
//! their files hold finite numbers only: a stiff membrane fails at once as too stiff for
//! explicit stepping, long computations stop at the time limit (`--max-seconds`) with status
//! failed and exit 4, the extreme capillary numbers give the physical answers (steady at
//! Ω = 1e-6, burst at Ω = 1e3).

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsim-extreme-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Runs `args --json` (and `--out` for the commands that write), checks the bound on the wall
/// time, the exit status, the status and its reason; returns the JSON.
fn ends(args: &[&str], code: i32, status: &str, says: &str) -> serde_json::Value {
    let out = temp_dir(&args.join("_").replace(['-', '.', ' '], ""));
    let mut c = Command::new(env!("CARGO_BIN_EXE_capsim"));
    c.args(args).arg("--json");
    if args[0] != "critical" {
        c.arg("--out").arg(&out);
    }
    let start = Instant::now();
    let res = c.output().expect("runs");
    let wall = start.elapsed().as_secs_f64();
    let stderr = String::from_utf8_lossy(&res.stderr);
    let v: serde_json::Value = serde_json::from_slice(&res.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: no JSON ({e}); stderr {stderr}"));
    println!(
        "{args:?}: exit {:?} in {wall:.1} s: {} ({})",
        res.status.code(),
        v["status"],
        v["reason"]
    );
    assert!(wall < 60.0, "{args:?} took {wall:.0} s");
    assert_eq!(res.status.code(), Some(code), "{args:?}: {stderr}");
    assert_eq!(v["status"], status, "{args:?}: {v}");
    assert!(
        v["reason"].as_str().unwrap_or("").contains(says),
        "{args:?}: {v}"
    );
    for key in ["deformation", "max_stretch", "volume_drift"] {
        if let Some(x) = v.get(key) {
            assert!(
                x.as_f64().is_some_and(f64::is_finite),
                "{args:?}: {key} = {x}"
            );
        }
    }
    if out.exists() {
        for f in std::fs::read_dir(&out).unwrap().flatten() {
            let text = std::fs::read_to_string(f.path()).unwrap_or_default();
            assert!(
                !text.contains("NaN") && !text.contains("inf,"),
                "{:?}",
                f.path()
            );
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
    v
}

#[test]
fn a_huge_area_modulus_fails_at_once_as_too_stiff() {
    ends(
        &["run", "--law", "skalak", "--skalak-c", "1e30"],
        4,
        "failed",
        "too stiff",
    );
}

#[test]
fn long_computations_stop_at_the_time_limit() {
    ends(
        &[
            "run",
            "--law",
            "skalak",
            "--skalak-c",
            "1e6",
            "--max-seconds",
            "2",
        ],
        4,
        "failed",
        "max_seconds",
    );
    ends(
        &["run", "--nodes", "512", "--max-seconds", "1"],
        4,
        "failed",
        "max_seconds",
    );
    ends(
        &["steady", "--nodes", "512", "--max-seconds", "1"],
        4,
        "failed",
        "max_seconds",
    );
    ends(
        &["critical", "--nodes", "128", "--max-seconds", "2"],
        4,
        "failed",
        "max_seconds",
    );
}

#[test]
fn extreme_capillary_numbers_give_the_physical_answers() {
    ends(
        &["run", "--ca", "1e-6", "--nodes", "8"],
        0,
        "steady",
        "below tol",
    );
    ends(
        &["run", "--ca", "1e3", "--nodes", "8"],
        0,
        "burst",
        "burst threshold",
    );
    ends(
        &["steady", "--ca", "1e3", "--nodes", "8"],
        4,
        "failed",
        "no steady state",
    );
}
