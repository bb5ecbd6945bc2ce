//! A sweep split over a job array: `capsim sweep --shard K/N` for K = 1…N into one folder,
//! then `capsim merge`, gives the unsharded sweep's tables (every row, the problem and the
//! solver; only the provenance line differs); a missing or foreign shard is refused by name.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn capsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(args)
        .output()
        .expect("runs")
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsim-shards-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// sweep.csv without its provenance line (the command line and time differ).
fn table(dir: &Path) -> Vec<String> {
    std::fs::read_to_string(dir.join("sweep.csv"))
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("# capsim "))
        .map(String::from)
        .collect()
}

fn rows(dir: &Path) -> serde_json::Value {
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("sweep.json")).unwrap()).unwrap();
    serde_json::json!({"rows": v["rows"], "problem": v["problem"], "solver": v["solver"]})
}

// Ω = 0.2 lies beyond the fold (Ω_c ≈ 0.082): a row without a steady state.
const LIST: &str = "0.01,0.02,0.03,0.05,0.2";
const MODEL: [&str; 2] = ["--nodes", "8"];

#[test]
fn merged_shards_are_the_unsharded_sweep() {
    let (whole, parts) = (temp_dir("whole"), temp_dir("parts"));
    let w = whole.to_str().unwrap();
    let p = parts.to_str().unwrap();
    let out = capsim(&[&["sweep", "--ca", LIST, "--out", w][..], &MODEL].concat());
    assert_eq!(out.status.code(), Some(4), "{out:?}");
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let out = capsim(
            &[
                &["sweep", "--ca", LIST, "--shard", &shard, "--out", p][..],
                &MODEL,
            ]
            .concat(),
        );
        assert!(!parts.join("sweep.csv").exists());
        assert!(matches!(out.status.code(), Some(0 | 4)), "{out:?}");
    }
    let out = capsim(&["merge", "--out", p]);
    assert_eq!(out.status.code(), Some(4), "{out:?}");
    assert_eq!(table(&parts), table(&whole));
    assert_eq!(rows(&parts), rows(&whole));
    assert_eq!(table(&whole).len(), 3 + 5, "comments, header, rows");
    let _ = std::fs::remove_dir_all(&whole);
    let _ = std::fs::remove_dir_all(&parts);
}

#[test]
fn a_missing_or_foreign_shard_is_refused_by_name() {
    let dir = temp_dir("missing");
    let d = dir.to_str().unwrap();
    let out = capsim(
        &[
            &[
                "sweep",
                "--ca",
                "0.01,0.02,0.03",
                "--shard",
                "1/2",
                "--out",
                d,
            ][..],
            &MODEL,
        ]
        .concat(),
    );
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let out = capsim(&["merge", "--out", d]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(err.contains("shard 2/2 missing"), "{err}");
    // Shard 2 of another list.
    let out = capsim(
        &[
            &["sweep", "--ca", "0.01,0.04", "--shard", "2/2", "--out", d][..],
            &MODEL,
        ]
        .concat(),
    );
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let out = capsim(&["merge", "--out", d]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.contains("not of the same sweep") && err.contains("list of ca"),
        "{err}"
    );
    assert!(!dir.join("sweep.csv").exists());
    let out = capsim(&["sweep", "--continuation", "--shard", "1/2", "--out", d]);
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}
