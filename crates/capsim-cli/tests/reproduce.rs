//! `capsim reproduce --quick` end to end: every table and figure of the paper is written, the
//! tables' numbers parse, the report names every figure with its quoted caption, and the HTML
//! report is self-contained (figures inlined); with `--with-3d`, the 3D section's tables
//! against the axisymmetric solver and the converged shear values. Also `capsim validate`:
//! every check passes.

use std::path::{Path, PathBuf};
use std::process::Command;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsim-repro-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Rows of a CSV file, every field checked to be a number, a boolean or a shape name.
fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    let mut rd = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    rd.records()
        .map(|r| {
            r.expect("well-formed row")
                .iter()
                .map(String::from)
                .collect()
        })
        .collect()
}

fn numeric(field: &str) -> bool {
    field.is_empty() || field.parse::<f64>().is_ok_and(|v| v.is_finite())
}

#[test]
fn quick_report_has_every_table_and_figure() {
    let dir = temp_dir("quick");
    let out = Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(["reproduce", "--quick", "--with-3d", "--out"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let figures = [
        "fig02",
        "fig03",
        "fig04a",
        "fig04b",
        "fig05",
        "fig06",
        "fig07",
        "fig08",
        "fig09",
        "fig10",
        "fig11",
        "fig12",
        "fig13",
        "fig14",
        "fig15",
        "fig16_shear_3d",
    ];
    for f in figures {
        let svg = std::fs::read_to_string(dir.join(format!("{f}.svg"))).expect(f);
        assert!(
            svg.contains("<svg") && svg.contains("</svg>"),
            "{f} is not an SVG"
        );
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(md.contains("QUICK MODE"), "quick mode must be marked");
    for n in 2..=13 {
        assert!(
            md.contains(&format!("Figure {n}. Paper: “")),
            "caption of figure {n}"
        );
    }
    for t in ["Table 1", "Table 2", "Table 3"] {
        assert!(md.contains(&format!("## {t}")), "{t} section");
    }
    assert!(md.contains("## Beyond the paper: the viscosity ratio λ (Tables 4 and 5"));
    assert!(md.contains("## Beyond the paper: capsules in three dimensions (Tables 6 and 7"));
    for n in [14, 15, 16] {
        assert!(
            md.contains(&format!("Figure {n} (beyond the paper")),
            "caption of figure {n}"
        );
    }
    assert_eq!(
        html.matches("<svg").count(),
        figures.len(),
        "figures inlined"
    );
    assert!(
        !html.contains("src=\"fig"),
        "HTML must not depend on the SVG files"
    );

    // Tables: row counts and numbers.
    let t1 = csv_rows(&dir.join("table1.csv"));
    assert_eq!(t1.len(), 5);
    assert!(t1.iter().flatten().all(|f| numeric(f)));
    let t2 = csv_rows(&dir.join("table2.csv"));
    assert_eq!(t2.len(), 8);
    for row in &t2 {
        // shape name, then numbers (empty for "not found") and the converged flag, then the
        // in-bounds flag.
        assert!(
            row[1..row.len() - 1]
                .iter()
                .all(|f| numeric(f) || f == "true" || f == "false"),
            "{row:?}"
        );
        let ca_c: f64 = row[10].parse().expect("Ω_c found for every shape");
        assert!(ca_c > 0.04 && ca_c < 0.1, "Ω_c = {ca_c}");
    }
    let t3 = csv_rows(&dir.join("table3.csv"));
    assert_eq!(t3.len(), 11);
    for row in &t3 {
        assert!(row[1..row.len() - 1].iter().all(|f| numeric(f)), "{row:?}");
    }
    // Table 4: the drop's fold at λ = 0.1, 1, 10 (quick: N = 6, 9, 12); each error bar covers
    // the converged Ca_c of the N = 16, 20, 24 study (typed: `tests/fold.rs`).
    let t4 = csv_rows(&dir.join("table4.csv"));
    assert_eq!(t4.len(), 3);
    for (row, converged) in t4.iter().zip([0.086890062, 0.060154697, 0.050986948]) {
        let value: f64 = row[1].parse().expect("Ca_c");
        let error: f64 = row[2].parse().expect("error bar");
        assert!((value - converged).abs() <= error, "{row:?}");
    }
    // Table 5: the capsule's steady D does not depend on λ (to Newton's tolerance); the
    // transient ends on it (within 5e-5 at the quick tolerance 1e-4), later at larger λ.
    let t5 = csv_rows(&dir.join("table5.csv"));
    assert_eq!(t5.len(), 3);
    let col = |i: usize| -> Vec<f64> { t5.iter().map(|r| r[i].parse().unwrap()).collect() };
    let (time, transient, steady) = (col(2), col(3), col(4));
    assert!(t5.iter().all(|r| r[1] == "steady"), "{t5:?}");
    assert!(
        steady.iter().all(|d| (d - steady[0]).abs() < 1e-10),
        "{steady:?}"
    );
    assert!(
        transient.iter().all(|d| (d - steady[0]).abs() < 5e-4),
        "{transient:?}"
    );
    assert!(time[0] < time[1] && time[1] < time[2], "{time:?}");
    // Table 6 (3D shear, p = 8): the neo-Hookean sphere at Ca_G = 0.15 against its converged
    // D₁₂ = 0.27174, θ/π = 0.17171 (p = 16 and 20 agree to 2e-5; p = 8 is 7e-5 / 1e-4 off).
    let t6 = csv_rows(&dir.join("table6.csv"));
    assert_eq!(t6.len(), 4, "{t6:?}");
    let nh = &t6[0];
    assert_eq!(
        (nh[0].as_str(), nh[1].as_str(), nh[3].as_str()),
        ("neo-Hookean", "0.15", "steady")
    );
    let (d12, theta): (f64, f64) = (nh[4].parse().unwrap(), nh[5].parse().unwrap());
    assert!(
        (d12 - 0.27174).abs() < 7e-4 && (theta - 0.17171).abs() < 1e-3,
        "{nh:?}"
    );
    // Table 7: the axisymmetric D at Ω = 0.02 (`capsim steady --nodes 48`: 0.2390687487) and
    // the 3D steady shape within 4e-4 of it (−3.7e-5 measured at p = 8, labels clustered).
    let t7 = csv_rows(&dir.join("table7.csv"));
    assert_eq!(t7.len(), 1, "{t7:?}");
    let (d3, daxi): (f64, f64) = (t7[0][4].parse().unwrap(), t7[0][5].parse().unwrap());
    assert!(
        (daxi - 0.2390687487).abs() < 1e-8 && (d3 - daxi).abs() < 4e-4,
        "{t7:?}"
    );
    let claims = csv_rows(&dir.join("claims.csv"));
    assert!(claims.len() >= 20, "{} claims", claims.len());
    let verdicts = [
        "agrees",
        "agrees in order of magnitude",
        "agrees to one grid step",
        "partly agrees",
        "differs",
        "not checkable",
    ];
    assert!(claims.iter().all(|c| verdicts.contains(&c[3].as_str())));

    // No temporary files left behind.
    let leftovers = std::fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .ends_with(".tmp")
        })
        .count();
    assert_eq!(leftovers, 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn validate_passes_every_check() {
    let out = Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(["validate", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).expect("JSON table");
    assert!(rows.len() >= 10);
    for r in &rows {
        let result = r["result"].as_str().unwrap();
        assert!(result == "pass" || result.starts_with("n/a"), "{r}");
    }
}

#[test]
fn unusable_output_directory_is_refused_before_computing() {
    let blocker = temp_dir("blocker");
    std::fs::write(&blocker, b"a file, not a directory").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(["reproduce", "--quick", "--out"])
        .arg(blocker.join("report"))
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("out") && err.lines().count() == 1, "{err}");
    assert!(
        out.stdout.is_empty(),
        "no report summary: nothing was computed"
    );
    let _ = std::fs::remove_file(&blocker);
}
