//! The command line: bad input is refused with exit status 2, one line naming the field and the
//! accepted range, and no output files; a good run writes every result file with the summary
//! keys of the specification; the TOML file takes the flags' keys and flags override it.

use std::path::PathBuf;
use std::process::Command;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsim-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn capsim(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(args)
        .output()
        .expect("runs")
}

fn refused(args: &[&str], field: &str) {
    let out = temp_dir(&format!("bad-{field}"));
    let mut all: Vec<&str> = args.to_vec();
    let o = out.to_str().unwrap().to_string();
    all.extend(
        ["--out", &o, "--nodes", "8"]
            .iter()
            .filter(|_| !args.contains(&"--nodes")),
    );
    let res = capsim(&all);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "{args:?}: one line expected, got {stderr}"
    );
    assert!(
        names_field(&stderr, field),
        "{args:?}: field '{field}' not named in {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert!(!out.exists(), "{args:?}: output directory was created");
}

/// A command without an output directory (`critical`) refused with exit 2 naming `field`.
fn refused_as_is(args: &[&str], field: &str) {
    let res = capsim(args);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(2), "{args:?}: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    assert!(names_field(&stderr, field), "{args:?}: {stderr}");
}

/// True when the one-line message names `field` as a field: `invalid FIELD = …` (capsim),
/// `… for '--FLAG <…>'` or `unexpected argument '--FLAG'` (the argument parser), or a TOML key
/// in backticks, `` `FIELD = …` `` / `` `FIELD` ``.
fn names_field(stderr: &str, field: &str) -> bool {
    let flag = field.replace('_', "-");
    // A flag's key: its name with '_' for '-', as the TOML file spells it.
    let key = field.replace('-', "_");
    stderr.contains(&format!("invalid {field} = "))
        || stderr.contains(&format!("invalid {key} = "))
        || stderr.contains(&format!("for '--{flag} <"))
        || stderr.contains(&format!("unexpected argument '--{flag}'"))
        || stderr.contains(&format!("`{field} = "))
        || stderr.contains(&format!("`{field}`"))
}

#[test]
fn bad_input_is_refused_cleanly() {
    refused(&["run", "--shape", "cube"], "shape");
    refused(&["run", "--law", "rubber"], "law");
    refused(&["run", "--ca", "-0.1"], "ca");
    refused(&["run", "--ca", "0"], "ca");
    refused(&["run", "--ca", "nan"], "ca");
    refused(&["run", "--ca", "inf"], "ca");
    refused(&["run", "--psi", "1.5"], "psi");
    refused(&["run", "--law", "skalak", "--skalak-c", "-1"], "skalak_c");
    refused(&["run", "--shape", "spheroid", "--aspect", "0"], "aspect");
    refused(&["run", "--shape", "slug", "--aspect", "0.8"], "aspect");
    refused(&["run", "--shape", "disk", "--aspect", "1.2"], "aspect");
    refused(&["run", "--nodes", "2"], "nodes");
    refused(&["run", "--semi-axes", "1,x"], "semi-axes");
    refused(&["run", "--viscosity-ratio", "2e4"], "viscosity_ratio");
    // The name of 0.1 is an alias, refused as the key it now is.
    refused(&["run", "--lambda", "2e4"], "viscosity_ratio");
    refused(&["run", "--lambda", "2", "--nodes", "300"], "nodes");
    // A parameter of another law is refused, not ignored.
    refused(&["run", "--psi", "0.5"], "psi");
    refused(
        &["run", "--law", "mooney", "--psi", "0.5", "--skalak-c", "2"],
        "skalak_c",
    );
    refused(&["run", "--law", "mooney"], "psi");
    // Settings a command does not use are refused, not recorded.
    refused(&["steady", "--tol", "1e-15"], "tol");
    refused(&["steady", "--t-max", "0.001"], "t_max");
    refused(&["steady", "--burst-stretch", "3"], "burst_stretch");
    refused_as_is(&["critical", "--ca", "0.5"], "ca");
    // A mesh study needs three distinct resolutions.
    refused_as_is(&["critical", "--nodes", "6"], "nodes");
    refused(&["run", "--frobnicate"], "frobnicate");
}

#[test]
fn extreme_capillary_numbers_and_ranges_are_refused() {
    refused(&["run", "--ca", "5e-324"], "ca");
    refused(&["steady", "--ca", "1e-9"], "ca");
    refused(&["sweep", "--ca", "0.01:nan:0.01"], "ca");
    refused(&["sweep", "--ca", "0.01:inf:0.01"], "ca");
}

#[test]
fn exit_status_follows_the_run_status() {
    let dir = temp_dir("short");
    let o = dir.to_str().unwrap();
    // Stopped long before the steady state at Ω = 0.05 (below Ω_c): unfinished, exit 3.
    let res = capsim(&[
        "run", "--t-max", "0.01", "--nodes", "8", "--out", o, "--json",
    ]);
    let summary: serde_json::Value = serde_json::from_slice(&res.stdout).expect("JSON");
    assert_eq!(summary["status"], "unfinished", "{summary}");
    assert_eq!(res.status.code(), Some(3));
    let res = capsim(&["run", "--nodes", "8", "--out", o, "--json"]);
    let summary: serde_json::Value = serde_json::from_slice(&res.stdout).expect("JSON");
    assert_eq!(summary["status"], "steady", "{summary}");
    assert_eq!(res.status.code(), Some(0));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_closed_stdout_ends_quietly() {
    for args in [&["shapes"][..], &["shapes", "--json"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_capsim"))
            .args(args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("runs");
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("finishes");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
    }
}

#[test]
fn no_command_is_a_usage_error_and_suggestions_are_kept() {
    let res = capsim(&[]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("Usage: capsim"), "{stderr}");
    let res = capsim(&["stedy"]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.contains("'steady'"), "{stderr}");
}

#[test]
fn bad_config_is_refused_cleanly() {
    let dir = temp_dir("cfg");
    std::fs::create_dir_all(&dir).unwrap();
    let unknown = dir.join("unknown.toml");
    std::fs::write(&unknown, "ca = 0.01\ntend = 3\n").unwrap();
    refused(&["run", "--config", unknown.to_str().unwrap()], "tend");
    // A run-only key in a command that does not use it is refused, not ignored.
    let run_only = dir.join("run_only.toml");
    std::fs::write(&run_only, "t_max = 5.0\n").unwrap();
    let cfg = run_only.to_str().unwrap();
    refused(&["steady", "--config", cfg], "t_max");
    refused(&["sweep", "--config", cfg, "--ca", "0.01"], "t_max");
    refused_as_is(&["critical", "--config", cfg], "t_max");
    // A list is sweep's only.
    let list_in_file = dir.join("list.toml");
    std::fs::write(&list_in_file, "ca = [0.01, 0.02]\n").unwrap();
    refused(&["run", "--config", list_in_file.to_str().unwrap()], "ca");
    let malformed = dir.join("malformed.toml");
    std::fs::write(&malformed, "ca = = 0.01\n").unwrap();
    let res = capsim(&["run", "--config", malformed.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(2), "{stderr}");
    assert!(names_field(&stderr, "config"), "{stderr}");
    let wrong_type = dir.join("type.toml");
    std::fs::write(&wrong_type, "nodes = \"many\"\n").unwrap();
    refused(&["run", "--config", wrong_type.to_str().unwrap()], "nodes");
    let bad_value = dir.join("value.toml");
    std::fs::write(&bad_value, "ca = -1.0\n").unwrap();
    refused(&["run", "--config", bad_value.to_str().unwrap()], "ca");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_run_writes_all_files_and_the_summary_keys() {
    let dir = temp_dir("good");
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("run.toml");
    std::fs::write(&cfg, "ca = 0.5\nnodes = 12\nlaw = \"neo-hookean\"\n").unwrap();
    let out = dir.join("out");
    // The flag --ca overrides the file's 0.5 (which would burst).
    let res = capsim(&[
        "run",
        "--config",
        cfg.to_str().unwrap(),
        "--ca",
        "0.01",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&res.stdout).expect("JSON on stdout");
    let keys: Vec<&str> = summary
        .as_object()
        .unwrap()
        .keys()
        .map(|k| k.as_str())
        .collect();
    let expected = [
        "status",
        "reason",
        "ca",
        "lambda",
        "law",
        "psi",
        "skalak_c",
        "shape",
        "aspect",
        "nodes",
        "deformation",
        "taylor_deformation",
        "max_stretch",
        "equator_tension",
        "semi_axes",
        "reference_semi_axes",
        "volume_drift",
        "steps",
        "time",
        "wall_seconds",
        "problem",
        "solver",
        "provenance",
    ];
    let mut sorted = keys.clone();
    sorted.sort();
    let mut want = expected.to_vec();
    want.sort();
    assert_eq!(sorted, want);
    assert_eq!(summary["status"], "steady");
    assert_eq!(summary["ca"], 0.01);
    assert_eq!(summary["nodes"], 12);
    for f in [
        "summary.json",
        "profile.csv",
        "history.csv",
        "profile.svg",
        "history.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let profile = std::fs::read_to_string(out.join("profile.csv")).unwrap();
    let header = |text: &str| {
        text.lines()
            .find(|l| !l.starts_with('#'))
            .unwrap()
            .to_string()
    };
    assert_eq!(
        header(&profile),
        "S,x,r,lambda_s,lambda_phi,tension_s,tension_phi,q_s,q_n,area_dilatation"
    );
    assert_eq!(profile.lines().filter(|l| !l.starts_with('#')).count(), 13);
    let history = std::fs::read_to_string(out.join("history.csv")).unwrap();
    assert_eq!(
        header(&history),
        "t,deformation,equator_tension,min_tension,max_speed,roughness,roughness_ratio"
    );
    assert_eq!(summary["solver"]["t_max"], 50.0);
    assert_eq!(summary["solver"]["max_seconds"], 900.0);
    assert_eq!(summary["problem"]["discretization"]["nodes"], 12);
    assert_eq!(
        summary["provenance"]["capsim_version"],
        env!("CARGO_PKG_VERSION")
    );
    let leftovers: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left behind");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn shapes_prints_table_3_and_flags_the_misprint() {
    let res = capsim(&["shapes"]);
    assert!(res.status.success());
    let text = String::from_utf8_lossy(&res.stdout);
    assert_eq!(text.matches("DIFFERS").count(), 2, "{text}"); // the 4:1 row and the footnote
    assert!(text.contains("0.7819"));
}

/// The names of 0.1 still work: `--lambda` and the file's `lambda` are the viscosity ratio,
/// with one warning each on stderr once the run is done; both names at once are refused.
#[test]
fn the_renamed_viscosity_ratio_is_read_with_a_warning() {
    let out = temp_dir("lambda-alias");
    let config = out.with_extension("toml");
    std::fs::write(&config, "lambda = 2\n").unwrap();
    for args in [
        vec!["run", "--lambda", "2"],
        vec!["run", "--config", config.to_str().unwrap()],
    ] {
        let mut all = args.clone();
        all.extend([
            "--nodes",
            "8",
            "--t-max",
            "0.01",
            "--json",
            "--out",
            out.to_str().unwrap(),
        ]);
        let res = capsim(&all);
        let stderr = String::from_utf8_lossy(&res.stderr);
        assert_eq!(res.status.code(), Some(3), "{args:?}: {stderr}");
        assert!(stderr.contains("is now"), "{args:?}: {stderr}");
        let summary: serde_json::Value = serde_json::from_slice(&res.stdout).unwrap();
        assert_eq!(summary["lambda"], 2.0, "{args:?}");
    }
    std::fs::write(&config, "lambda = 2\nviscosity_ratio = 2\n").unwrap();
    let res = capsim(&[
        "run",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(res.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_file(&config);
}

#[test]
fn the_version_names_the_commit() {
    let out = capsim(&["--version"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let prefix = format!("capsim {} (commit ", env!("CARGO_PKG_VERSION"));
    assert!(text.starts_with(&prefix), "{text}");
    let commit = text[prefix.len()..].trim_end().trim_end_matches(')');
    let hex = commit.trim_end_matches("-dirty");
    assert!(
        commit == "unknown" || (hex.len() == 40 && hex.chars().all(|c| c.is_ascii_hexdigit())),
        "{text}"
    );
}
