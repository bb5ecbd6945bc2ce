//! `capsim fit` end to end (truth: data made from `capsim steady` at Ω = μGd/E_s with a known
//! E_s): the modulus comes back, its interval covers it, the files are written; bad data are
//! refused naming the field.

use std::path::PathBuf;
use std::process::{Command, Output};

fn capsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capsim"))
        .args(args)
        .output()
        .expect("runs")
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capsim-fit-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}: {out:?}"))
}

/// μ = 0.1 Pa·s, d = 50 µm, E_s = 0.05 N/m: Ω = 1e-4 G.
const RATES: [f64; 5] = [80.0, 200.0, 350.0, 500.0, 650.0];

#[test]
fn the_modulus_behind_steady_states_comes_back() {
    let dir = temp_dir("recover");
    // D at each point from the steady solver, with a small alternating offset (±0.002).
    let mut csv = String::from("# synthetic\nshear_rate,deformation\n");
    for (k, g) in RATES.iter().enumerate() {
        let ca = format!("{}", 1e-4 * g);
        let s = json(&capsim(&[
            "steady",
            "--nodes",
            "16",
            "--ca",
            &ca,
            "--json",
            "--out",
            dir.join("steady").to_str().unwrap(),
        ]));
        let d = s["deformation"].as_f64().unwrap() + if k % 2 == 0 { 0.002 } else { -0.002 };
        csv.push_str(&format!("{g},{d}\n"));
    }
    let data = dir.join("data.csv");
    std::fs::write(&data, csv).unwrap();
    let out_dir = dir.join("fit");
    let out = capsim(&[
        "fit",
        "--flow",
        "uniaxial",
        "--measure",
        "taylor",
        "--data",
        data.to_str().unwrap(),
        "--viscosity",
        "0.1",
        "--radius",
        "50e-6",
        "--nodes",
        "16",
        "--json",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let fit = json(&out);
    let (e, lo, hi) = (
        fit["modulus"].as_f64().unwrap(),
        fit["interval"][0].as_f64().unwrap(),
        fit["interval"][1].as_f64().unwrap(),
    );
    println!("E_s = {e} in [{lo}, {hi}]");
    assert!(
        lo < 0.05 && 0.05 < hi && (e / 0.05 - 1.0).abs() < 0.01,
        "{fit}"
    );
    assert_eq!(fit["degrees_of_freedom"], 4);
    assert_eq!(
        (&fit["flow"], &fit["measure"]),
        (&"uniaxial".into(), &"taylor".into())
    );
    assert_eq!(fit["points"].as_array().unwrap().len(), 5);
    for f in ["fit.json", "fit.csv", "fit.svg", "residuals.svg"] {
        assert!(out_dir.join(f).exists(), "{f}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_data_are_refused_naming_the_field() {
    let dir = temp_dir("bad");
    let cases: [(&str, &str); 6] = [
        ("G,D\n1,0.1\n2,0.2\n", "data"),
        (
            "shear_rate [1/h],deformation\n1,0.1\n2,0.2\n",
            "shear_rate's unit",
        ),
        ("shear_rate,deformation\n-1,0.1\n2,0.2\n", "shear_rate"),
        ("shear_rate,deformation\n1,1.5\n2,0.2\n", "deformation"),
        ("shear_rate,deformation\n1,0.1\n", "data"),
        (
            "shear_rate,deformation,uncertainty\n1,0.1,0.01\n2,0.2,x\n",
            "uncertainty",
        ),
    ];
    for (k, (text, field)) in cases.iter().enumerate() {
        let data = dir.join(format!("bad{k}.csv"));
        std::fs::write(&data, text).unwrap();
        let out = capsim(&[
            "fit",
            "--flow",
            "uniaxial",
            "--measure",
            "taylor",
            "--data",
            data.to_str().unwrap(),
            "--viscosity",
            "0.1",
            "--radius",
            "5e-5",
            "--out",
            dir.join("o").to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{text}: {err}");
        assert!(err.contains(&format!("invalid {field}")), "{text}: {err}");
        assert!(!dir.join("o").exists(), "no output for refused input");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A spreadsheet's export: `;` separators, decimal commas, the rate in 1/ms under the header
/// "G [1/ms]", the deformation under "D", mapped by --columns; the same data as a plain CSV in
/// 1/s give the same modulus to the last digit, and fit.json says where each column came from.
#[test]
fn a_spreadsheets_columns_mapped_by_flag_give_the_same_fit() {
    let dir = temp_dir("mapped");
    let d = [0.0452, 0.1078, 0.1779, 0.2386, 0.2912];
    let mut plain = String::from("shear_rate,deformation\n");
    let mut sheet = String::from("\u{feff}# exported\n\"G [1/ms]\";\"D\"\r\n");
    for (g, d) in RATES.iter().zip(d) {
        plain.push_str(&format!("{g},{d}\n"));
        sheet.push_str(&format!("{};{}\r\n", g / 1000.0, d).replace('.', ","));
    }
    let run = |name: &str, text: &str, extra: &[&str]| {
        let data = dir.join(name);
        std::fs::write(&data, text).unwrap();
        let mut args = vec![
            "fit",
            "--flow",
            "uniaxial",
            "--measure",
            "taylor",
            "--viscosity",
            "0.1",
            "--radius",
            "50e-6",
            "--nodes",
            "12",
            "--json",
            "--data",
        ];
        args.push(data.to_str().unwrap());
        let out = dir.join(format!("out-{name}"));
        args.extend(["--out", out.to_str().unwrap()]);
        args.extend(extra);
        let res = capsim(&args);
        assert_eq!(res.status.code(), Some(0), "{res:?}");
        json(&res)
    };
    let a = run("plain.csv", &plain, &[]);
    let b = run(
        "sheet.csv",
        &sheet,
        &["--columns", "shear_rate=G,deformation=D"],
    );
    assert_eq!(a["modulus"], b["modulus"], "{a} {b}");
    let config = dir.join("fit.toml");
    let toml = "flow = \"uniaxial\"\nmeasure = \"taylor\"\n[columns]\nshear_rate = \"G\"\ndeformation = \"D\"\n";
    std::fs::write(&config, toml).unwrap();
    let c = run(
        "sheet2.csv",
        &sheet,
        &["--config", config.to_str().unwrap()],
    );
    assert_eq!(a["modulus"], c["modulus"], "{a} {c}");
    let columns = b["columns"].as_array().unwrap();
    assert_eq!(columns[0]["header"], "G [1/ms]");
    assert_eq!(columns[0]["unit"], "1/ms");
    assert_eq!(columns[0]["factor"], 1000.0);
    assert_eq!(columns[1]["header"], "D");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A fit whose model has no curve for the data is a failure, exit status 4 (as a steady solve
/// without a steady state), with its reason on stderr and no fit.json: a planar fit whose
/// curve reaches Ω = 5, far past any steady state (the first point, Ω = 0.625, bursts).
#[test]
fn a_model_without_steady_states_fails_with_status_4() {
    let dir = temp_dir("fails");
    let data = dir.join("data.csv");
    std::fs::write(&data, "shear_rate,deformation\n100,0.2\n200,0.3\n").unwrap();
    let out = dir.join("out");
    let res = capsim(&[
        "fit",
        "--data",
        data.to_str().unwrap(),
        "--flow",
        "planar",
        "--measure",
        "d12",
        "--viscosity",
        "0.1",
        "--radius",
        "50e-6",
        "--degree",
        "4",
        "--ca-max",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(4), "{stderr}");
    assert!(
        stderr.contains("no steady state reached at Ω = 0.625"),
        "{stderr}"
    );
    assert!(!out.join("fit.json").exists());
}

/// Tube data in a deformability cytometer's units (truth: `capsim tube` at Ca = μQ/(πR²E_s)
/// with E_s = 0.05 N/m, μ = 15 mPa·s, R = 10 µm, a = 9 µm): the flow rate in µL/s under
/// "Q [µL/s]", 1 − circularity under "deform"; the modulus comes back inside its interval, the
/// rows carry their flow rates, and tube keys without meaning are refused.
#[test]
fn the_modulus_behind_a_tube_s_steady_states_comes_back() {
    let dir = temp_dir("tube");
    let (mu, tube, e_s) = (0.015, 10e-6, 0.05);
    let area = std::f64::consts::PI * tube * tube;
    let mut csv = String::from("Q [µL/s];deform\n");
    for (k, ca) in [0.004, 0.008, 0.012, 0.016, 0.02].iter().enumerate() {
        let s = json(&capsim(&[
            "tube",
            "--nodes",
            "16",
            "--ca",
            &ca.to_string(),
            "--json",
            "--out",
            dir.join("steady").to_str().unwrap(),
        ]));
        let d = s["steady"]["deform"].as_f64().unwrap() * (1.0 + [1e-3, -1e-3][k % 2]);
        let q = ca * e_s * area / mu * 1e9;
        csv.push_str(&format!("{q};{d}\n"));
    }
    let data = dir.join("data.csv");
    std::fs::write(&data, csv).unwrap();
    let out_dir = dir.join("fit");
    let args = |extra: &[&str]| {
        let mut a = vec![
            "fit",
            "--flow",
            "tube",
            "--measure",
            "circularity",
            "--tube-radius",
            "10e-6",
            "--columns",
            "flow_rate=Q,deformation=deform",
            "--data",
            data.to_str().unwrap(),
            "--viscosity",
            "0.015",
            "--radius",
            "9e-6",
            "--nodes",
            "16",
            "--out",
            out_dir.to_str().unwrap(),
        ];
        a.extend_from_slice(extra);
        a.into_iter().map(String::from).collect::<Vec<String>>()
    };
    let run = |extra: &[&str]| {
        let a = args(extra);
        capsim(&a.iter().map(String::as_str).collect::<Vec<&str>>())
    };
    let out = run(&["--json"]);
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let fit = json(&out);
    let (e, lo, hi) = (
        fit["modulus"].as_f64().unwrap(),
        fit["interval"][0].as_f64().unwrap(),
        fit["interval"][1].as_f64().unwrap(),
    );
    println!("E_s = {e} in [{lo}, {hi}]");
    assert!(
        lo < e_s && e_s < hi && (e / e_s - 1.0).abs() < 0.01,
        "{fit}"
    );
    assert_eq!(fit["flow"], "tube");
    assert!((fit["problem"]["confinement"].as_f64().unwrap() - 0.9).abs() < 1e-15);
    let q0 = fit["points"][0]["flow_rate"].as_f64().unwrap();
    assert!((q0 / (0.004 * e_s * area / mu) - 1.0).abs() < 1e-12, "{q0}");
    assert!(out_dir.join("fit.svg").exists());
    let _ = std::fs::remove_dir_all(&out_dir);
    for (extra, field) in [
        (&["--measure", "d12"][..], "measure"),
        (&["--viscosity-ratio", "5"][..], "viscosity_ratio"),
        (&["--degree", "8"][..], "degree"),
        (&["--fit-c", "--law", "skalak"][..], "fit_c"),
        (&["--fit-prestress", "--prestress", "0.1"][..], "prestress"),
    ] {
        let out = run(extra);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(field), "{extra:?}: {err}");
        assert!(!out_dir.exists(), "no output for refused input");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
