//! A generated corpus of bad input for every command — flag values (negative, zero, NaN, inf,
//! huge, tiny, empty, text), malformed ranges and lists, conflicting or misplaced flags, TOML
//! files (unknown keys, wrong types, duplicates, bad values, binary garbage, missing files, a
//! directory), unusable output directories — each run in a fresh working directory. The promise
//! checked for every case: exit status 2, exactly one line on stderr that names the offending
//! field (or flag, key, file), no panic, no file written, done within a time limit.
//!
//! `CAPSIM_BIN=/path/to/capsim cargo test --release --test bad_input_corpus -- --nocapture`
//! runs the corpus against another build and prints the violations by kind.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// One bad input.
#[derive(Debug, Clone)]
struct Case {
    args: Vec<String>,
    /// A config file written as `c.toml` in the working directory, if any.
    config: Option<Vec<u8>>,
    /// Any of these names counts as naming the field.
    fields: Vec<String>,
}

fn case(args: &[&str], fields: &[&str]) -> Case {
    Case {
        args: args.iter().map(|s| s.to_string()).collect(),
        config: None,
        fields: fields.iter().map(|s| s.to_string()).collect(),
    }
}

/// A fit of the measure d12 with `extra` flags, refused naming `field`.
fn fit_case(extra: &[&str], field: &str) -> Case {
    let mut args = vec!["fit", "--measure", "d12", "--data", "m.csv"];
    args.extend(["--viscosity", "1", "--radius", "1"]);
    args.extend(extra);
    case(&args, &[field])
}

fn with_config(command: &[&str], text: &[u8], fields: &[&str]) -> Case {
    let mut c = case(command, fields);
    c.args.extend(["--config".into(), "c.toml".into()]);
    c.config = Some(text.to_vec());
    c
}

/// A numeric flag with the values that are out of its range (all other flags at defaults).
struct NumericFlag {
    flag: &'static str,
    /// Flags that make the value meaningful (e.g. `--law mooney` for `--psi`).
    context: &'static [&'static str],
    commands: &'static [&'static str],
    bad: &'static [&'static str],
}

const SOLVERS: &[&str] = &["run", "steady", "sweep", "critical"];
/// Values no numeric flag accepts.
const NOT_NUMBERS: &[&str] = &[
    "", " ", "abc", "nan", "NaN", "inf", "-inf", "+inf", "infinity", "1e", "0x10", "1,,", "--",
    "½", "١", "1 2", "\u{1}", "1e99999", "-1e99999",
];

fn numeric_flags() -> Vec<NumericFlag> {
    vec![
        NumericFlag {
            flag: "--ca",
            context: &[],
            commands: &["run", "steady"],
            bad: &[
                "-1",
                "0",
                "-0",
                "1e-7",
                "5e-324",
                "1e-310",
                "1001",
                "1e308",
                "0.01,0.02",
                "0.01:0.02:0.01",
            ],
        },
        NumericFlag {
            flag: "--ca",
            context: &[],
            commands: &["sweep"],
            bad: &[
                "-1",
                "0",
                "1e-7",
                "5e-324",
                "1e308",
                "0.01:nan:0.01",
                "0.01:0.02:0",
                "0.02:0.01:0.01",
                "0.01:inf:1",
                "0.01:0.02",
                "0.01:0.02:0.01:0.03",
                ":",
                "0.01,",
                ",0.01",
                "0.01,,0.02",
                "0.01,0.01",
                "1e-6:1e3:1e-6",
                "0.01:0.02:-0.01",
                "nan:0.1:0.01",
                "0.01;0.02",
            ],
        },
        NumericFlag {
            flag: "--aspect",
            context: &["--shape", "spheroid"],
            commands: SOLVERS,
            bad: &["-1", "0", "0.05", "11", "1e308", "5e-324", "1/2", "2,1"],
        },
        NumericFlag {
            flag: "--semi-axes",
            context: &["--shape", "spheroid"],
            commands: SOLVERS,
            bad: &[
                "1",
                "1,2,3",
                "0,1",
                "-1,1",
                "1,-1",
                "1,nan",
                "inf,1",
                "1e308,1e308",
                "5e-324,5e-324",
                "1,20",
                "20,1",
                "1e-3,1e-3",
                "1000,1000",
                "a,b",
                "1;2",
                ",",
                "1,",
            ],
        },
        NumericFlag {
            flag: "--psi",
            context: &["--law", "mooney"],
            commands: SOLVERS,
            bad: &["-0.1", "1.1", "2", "1e308", "-1e308"],
        },
        NumericFlag {
            flag: "--skalak-c",
            context: &["--law", "skalak"],
            commands: SOLVERS,
            bad: &["-1", "-1e-9", "-1e308"],
        },
        NumericFlag {
            flag: "--prestress",
            context: &[],
            commands: &["run", "steady", "sweep", "critical", "run3d", "tube"],
            bad: &["-0.1", "-1e-9", "1.5", "1e308"],
        },
        NumericFlag {
            flag: "--viscosity-ratio",
            context: &[],
            commands: SOLVERS,
            bad: &["-1", "-1e-9", "1.1e4", "1e308"],
        },
        NumericFlag {
            flag: "--nodes",
            context: &[],
            commands: &["run", "steady", "sweep"],
            bad: &[
                "0",
                "3",
                "-1",
                "1025",
                "1e3",
                "3.5",
                "99999999999999999999",
                "0x20",
            ],
        },
        NumericFlag {
            flag: "--nodes",
            context: &[],
            commands: &["critical"],
            bad: &["0", "6", "-1", "1025", "1e3"],
        },
        NumericFlag {
            flag: "--max-seconds",
            context: &[],
            commands: SOLVERS,
            bad: &["0", "-1", "-0"],
        },
        NumericFlag {
            flag: "--t-max",
            context: &[],
            commands: &["run"],
            bad: &["0", "-1", "-0", "-1e308"],
        },
        NumericFlag {
            flag: "--tol",
            context: &[],
            commands: &["run"],
            bad: &["0", "-1", "-1e-6"],
        },
        NumericFlag {
            flag: "--burst-stretch",
            context: &[],
            commands: &["run"],
            bad: &["0", "-1", "0.5", "1"],
        },
        NumericFlag {
            flag: "--ca-max",
            context: &["--continuation"],
            commands: &["sweep"],
            bad: &["0", "-1"],
        },
        NumericFlag {
            flag: "--ca-max",
            context: &[],
            commands: &["critical"],
            bad: &["0", "-1"],
        },
        NumericFlag {
            flag: "--bounds",
            context: &[],
            commands: &["critical"],
            bad: &["0", "-1", "1e-6", "1", "1e308"],
        },
    ]
}

/// The field name as the messages spell it: `--skalak-c` → `skalak_c`.
fn field_of(flag: &str) -> String {
    flag.trim_start_matches('-').replace('-', "_")
}

/// The command's arguments with the list a sweep needs, so that the case is only bad for the
/// value under test.
fn base(command: &str, flag_under_test: &str) -> Vec<String> {
    let mut v = vec![command.to_string()];
    if command == "sweep" && flag_under_test != "--ca" && flag_under_test != "--ca-max" {
        v.extend(["--ca".into(), "0.05".into()]);
    }
    v
}

fn flag_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for nf in numeric_flags() {
        for &command in nf.commands {
            let values = nf
                .bad
                .iter()
                .chain(if nf.flag == "--ca" && command == "sweep" {
                    NOT_NUMBERS[..8].iter()
                } else {
                    NOT_NUMBERS.iter()
                });
            for value in values {
                let mut args = base(command, nf.flag);
                args.extend(nf.context.iter().map(|s| s.to_string()));
                args.extend([nf.flag.to_string(), value.to_string()]);
                cases.push(Case {
                    args,
                    config: None,
                    fields: vec![field_of(nf.flag)],
                });
            }
        }
    }
    for &command in SOLVERS {
        for (flag, values) in [
            (
                "--shape",
                &["cube", "", "Sphere ", "SPHERE", "spheroid2", "\u{7}"][..],
            ),
            (
                "--law",
                &["rubber", "", "Mooney", "neo hookean", "hooke"][..],
            ),
        ] {
            for value in values {
                let mut args = base(command, flag);
                args.extend([flag.to_string(), value.to_string()]);
                cases.push(Case {
                    args,
                    config: None,
                    fields: vec![field_of(flag)],
                });
            }
        }
    }
    cases
}

fn conflict_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for &command in SOLVERS {
        let b = |extra: &[&str]| {
            let mut v = base(command, "");
            v.extend(extra.iter().map(|s| s.to_string()));
            v
        };
        let list: Vec<(Vec<String>, &[&str])> = vec![
            (b(&["--psi", "0.5"]), &["psi"]),
            (b(&["--law", "skalak", "--psi", "0.5"]), &["psi"]),
            (b(&["--law", "drop", "--psi", "0"]), &["psi"]),
            (b(&["--skalak-c", "2"]), &["skalak_c"]),
            (
                b(&["--law", "mooney", "--psi", "0.5", "--skalak-c", "2"]),
                &["skalak_c"],
            ),
            (b(&["--law", "drop", "--skalak-c", "2"]), &["skalak_c"]),
            (b(&["--law", "mooney"]), &["psi"]),
            (b(&["--aspect", "2"]), &["aspect"]),
            (b(&["--semi-axes", "1,2"]), &["semi_axes"]),
            (b(&["--shape", "spheroid"]), &["aspect"]),
            (b(&["--shape", "slug", "--aspect", "0.8"]), &["aspect"]),
            (b(&["--shape", "disk", "--aspect", "1.2"]), &["aspect"]),
            (
                b(&["--shape", "slug", "--semi-axes", "1,2"]),
                &["aspect", "semi_axes"],
            ),
            (
                b(&["--shape", "spheroid", "--aspect", "2", "--semi-axes", "2,1"]),
                &["aspect", "semi_axes"],
            ),
            (b(&["--frobnicate"]), &["frobnicate"]),
            (b(&["--ca=", "0.1"]), &["ca", "0.1"]),
            (b(&["--json=3"]), &["json"]),
            (b(&["--paper-qs-factor=yes"]), &["paper_qs_factor"]),
            // The parser takes `--out` as the value and then meets `o`.
            (b(&["--nodes"]), &["nodes", "o"]),
            (b(&["--law"]), &["law"]),
            (b(&["--config"]), &["config"]),
            (b(&["--config", "missing.toml"]), &["config"]),
            (b(&["--config", "."]), &["config"]),
            (b(&["--config", "/dev/null/x"]), &["config"]),
        ];
        for (args, fields) in list {
            cases.push(Case {
                args,
                config: None,
                fields: fields.iter().map(|s| s.to_string()).collect(),
            });
        }
    }
    let more: Vec<Case> = vec![
        case(&["steady", "--tol", "1e-15"], &["tol"]),
        case(&["steady", "--t-max", "0.001"], &["t_max"]),
        case(&["steady", "--burst-stretch", "3"], &["burst_stretch"]),
        case(&["run", "--vtk-every", "0.1"], &["vtk_every"]),
        case(&["steady", "--vtk", "--vtk-every", "0.1"], &["vtk_every"]),
        case(&["run", "--vtk", "--vtk-every", "0"], &["vtk-every"]),
        case(&["sweep", "--ca", "0.05", "--shard", "3/2"], &["shard"]),
        case(&["sweep", "--ca", "0.05", "--shard", "x"], &["shard"]),
        case(&["merge", "--out", "nothing-here"], &["out"]),
        case(
            &[
                "fit",
                "--flow",
                "uniaxial",
                "--measure",
                "taylor",
                "--data",
                "missing.csv",
                "--viscosity",
                "0.1",
                "--radius",
                "1e-5",
            ],
            &["data"],
        ),
        case(
            &[
                "fit",
                "--data",
                "m.csv",
                "--viscosity",
                "0",
                "--radius",
                "1e-5",
            ],
            &["viscosity"],
        ),
        case(
            &[
                "fit",
                "--data",
                "m.csv",
                "--viscosity",
                "1",
                "--radius",
                "1",
            ],
            &["flow"],
        ),
        fit_case(&["--flow", "shear", "--nodes", "32"], "nodes"),
        fit_case(
            &["--flow", "planar", "--viscosity-ratio", "2"],
            "viscosity_ratio",
        ),
        fit_case(
            &["--flow", "shear", "--shape", "spheroid", "--aspect", "2"],
            "shape",
        ),
        fit_case(
            &["--flow", "shear", "--law", "mooney", "--fit-psi"],
            "fit_psi",
        ),
        fit_case(&["--flow", "uniaxial", "--degree", "8"], "degree"),
        fit_case(&["--flow", "uniaxial", "--ca-max", "0.1"], "ca_max"),
        fit_case(&["--flow", "shear", "--ca-max=-0.1"], "ca-max"),
        fit_case(&["--flow", "planar", "--degree", "70"], "degree"),
        fit_case(&["--flow", "biaxial"], "flow"),
        case(
            &["steady", "--law", "drop", "--prestress", "0.1"],
            &["prestress"],
        ),
        case(&["run3d", "--prestress", "2"], &["prestress"]),
        case(
            &[
                "fit",
                "--flow",
                "uniaxial",
                "--data",
                "m.csv",
                "--viscosity",
                "1",
                "--radius",
                "1",
            ],
            &["measure"],
        ),
        case(
            &[
                "fit",
                "--flow",
                "uniaxial",
                "--measure",
                "D",
                "--data",
                "m.csv",
                "--viscosity",
                "1",
                "--radius",
                "1",
            ],
            &["measure"],
        ),
        case(
            &[
                "fit",
                "--flow",
                "uniaxial",
                "--measure",
                "taylor",
                "--columns",
                "G",
                "--data",
                "m.csv",
                "--viscosity",
                "1",
                "--radius",
                "1",
            ],
            &["columns"],
        ),
        case(&["sweep", "--ca", "0.05", "--tol", "1e-3"], &["tol"]),
        case(&["sweep", "--ca", "0.05", "--t-max", "3"], &["t_max"]),
        case(&["critical", "--tol", "1e-3"], &["tol"]),
        case(&["critical", "--out", "o"], &["out"]),
        case(&["critical", "--ca", "0.5"], &["ca"]),
        case(&["critical", "--ca", "0.01,0.02"], &["ca"]),
        case(&["sweep"], &["ca"]),
        case(&["sweep", "--continuation", "--ca", "0.01,0.02"], &["ca"]),
        case(&["sweep", "--continuation", "--resume"], &["resume"]),
        case(&["sweep", "--ca", "0.05", "--ca-max", "0.2"], &["ca_max"]),
        case(&["run", "--ca-max", "0.2"], &["ca_max"]),
        case(&["run", "--resume"], &["resume"]),
        case(&["run", "--bounds", "0.01"], &["bounds"]),
        case(&["steady", "--continuation"], &["continuation"]),
        case(&["shapes", "--nodes", "8"], &["nodes"]),
        case(&["shapes", "--json", "x"], &["x"]),
        case(&["validate", "--ca", "0.05"], &["ca"]),
        case(&["reproduce", "--nodes", "8"], &["nodes"]),
        case(
            &["reproduce", "--viscosity-ratio", "2e4"],
            &["viscosity_ratio"],
        ),
        case(
            &["reproduce", "--viscosity-ratio", "-1"],
            &["viscosity_ratio"],
        ),
        case(
            &["reproduce", "--viscosity-ratio", "nan"],
            &["viscosity_ratio"],
        ),
        // The name of 0.1, an alias: refused as the key it now is.
        case(&["reproduce", "--lambda", "-1"], &["viscosity_ratio"]),
        case(
            &["run", "--lambda", "-1", "--nodes", "8"],
            &["viscosity_ratio"],
        ),
        case(&["reproduce", "--quick=3"], &["quick"]),
        case(&["reproduce", "--out"], &["out"]),
        case(&["stedy"], &["stedy"]),
        case(&["runn", "--ca", "0.05"], &["runn"]),
        case(&["--ca", "0.05"], &["ca"]),
    ];
    cases.extend(more);
    cases
}

/// TOML keys with values that are out of range or of the wrong type.
fn config_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    let wrong_types = ["\"x\"", "true", "[1, 2]", "{ a = 1 }", "1979-05-27", "[]"];
    let keys_numeric = [
        (
            "ca",
            &["-1.0", "0.0", "1e-9", "1e308", "nan", "inf", "-inf"][..],
        ),
        ("aspect", &["-1.0", "0.0", "11.0", "nan", "inf"][..]),
        ("psi", &["-0.1", "1.5", "nan"][..]),
        ("skalak_c", &["-1.0", "nan", "inf"][..]),
        ("viscosity_ratio", &["-1.0", "2e4", "nan"][..]),
        ("lambda", &["-1.0", "nan"][..]),
        ("nodes", &["0", "3", "-1", "1025", "1e3", "8.5"][..]),
        ("prestress", &["-0.1", "1.5", "nan"][..]),
        ("max_seconds", &["0.0", "-1.0", "nan"][..]),
        ("t_max", &["0.0", "-1.0", "nan", "inf"][..]),
        ("tol", &["0.0", "-1.0", "nan"][..]),
        ("burst_stretch", &["0.0", "1.0", "nan"][..]),
    ];
    for command in ["run", "steady", "sweep"] {
        let cmd: Vec<&str> = if command == "sweep" {
            vec![command, "--ca", "0.05"]
        } else {
            vec![command]
        };
        for (key, values) in keys_numeric {
            let context = match key {
                "aspect" => "shape = \"spheroid\"\n",
                "psi" => "law = \"mooney\"\n",
                "skalak_c" => "law = \"skalak\"\n",
                _ => "",
            };
            let mut all: Vec<&str> = values.to_vec();
            all.extend(wrong_types);
            for v in all {
                if command == "sweep" && key == "ca" {
                    continue; // the flag overrides it; covered below
                }
                let text = format!("{context}{key} = {v}\n");
                // A renamed key (lambda) is refused as the key it now is.
                let names = [key, "viscosity_ratio"];
                let fields = if key == "lambda" {
                    &names[..]
                } else {
                    &names[..1]
                };
                cases.push(with_config(&cmd, text.as_bytes(), fields));
            }
        }
        for (text, fields) in [
            ("tend = 3\n", &["tend"][..]),
            ("Ca = 0.05\n", &["Ca"][..]),
            ("ca = 0.05\nca = 0.06\n", &["ca"][..]),
            ("[run]\nca = 0.05\n", &["run"][..]),
            ("ca = = 0.01\n", &["ca", "config"][..]),
            ("ca = 0.05 0.06\n", &["ca", "config"][..]),
            ("shape = spheroid\n", &["shape", "config"][..]),
            ("shape = \"cube\"\n", &["shape"][..]),
            ("law = \"rubber\"\n", &["law"][..]),
            ("law = 3\n", &["law"][..]),
            ("semi_axes = [1.0, 2.0, 3.0]\n", &["semi_axes"][..]),
            ("semi_axes = [1.0]\n", &["semi_axes"][..]),
            ("semi_axes = \"1,2\"\n", &["semi_axes"][..]),
            (
                "shape = \"spheroid\"\nsemi_axes = [5e-324, 5e-324]\n",
                &["semi_axes"][..],
            ),
            (
                "shape = \"spheroid\"\nsemi_axes = [1e308, 1e308]\n",
                &["semi_axes"][..],
            ),
            ("out = \"\"\n", &["out"][..]),
            ("out = 3\n", &["out"][..]),
            ("paper_qs_factor = \"yes\"\n", &["paper_qs_factor"][..]),
            ("psi = 0.5\n", &["psi"][..]),
            ("skalak_c = 2.0\n", &["skalak_c"][..]),
            ("law = \"mooney\"\n", &["psi"][..]),
            (
                "shape = \"spheroid\"\naspect = 2.0\nsemi_axes = [2.0, 1.0]\n",
                &["aspect", "semi_axes"][..],
            ),
            ("\u{0}\u{1}\u{2}", &["config"][..]),
        ] {
            cases.push(with_config(&cmd, text.as_bytes(), fields));
        }
        if command != "sweep" {
            cases.push(with_config(&cmd, b"ca = \"0.05\"\n", &["ca"]));
        }
        // Binary garbage (a fixed pseudo-random sequence) and invalid UTF-8.
        let mut state: u64 = 0x2545_f491_4f6c_dd1d;
        for len in [1usize, 7, 64, 300] {
            let bytes: Vec<u8> = (0..len)
                .map(|_| {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    (state >> 24) as u8 | 0x80
                })
                .collect();
            cases.push(with_config(&cmd, &bytes, &["config"]));
        }
    }
    for text in ["ca = [0.01, 0.02]\n", "ca = \"0.01:0.02:0.01\"\n"] {
        cases.push(with_config(&["run"], text.as_bytes(), &["ca"]));
        cases.push(with_config(&["steady"], text.as_bytes(), &["ca"]));
        cases.push(with_config(&["critical"], text.as_bytes(), &["ca"]));
    }
    for text in [
        "ca = []\n",
        "ca = [0.01, -1.0]\n",
        "ca = [0.01, \"x\"]\n",
        "ca = \"0.01:nan:0.01\"\n",
        "ca = \"abc\"\n",
        "ca = true\n",
        "ca = 1e-9\n",
        "ca = [0.01, 0.01]\n",
    ] {
        cases.push(with_config(&["sweep"], text.as_bytes(), &["ca"]));
    }
    for text in [
        "t_max = 1.0\n",
        "tol = 1e-3\n",
        "burst_stretch = 3.0\n",
        "out = \"o\"\n",
        "ca = 0.05\n",
    ] {
        let key = text.split(' ').next().unwrap();
        cases.push(with_config(&["critical"], text.as_bytes(), &[key]));
    }
    cases
}

/// Output directories that cannot be used: a file, a path under a file, the empty path, a
/// place where nothing can be created.
fn out_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for command in ["run", "steady", "sweep", "reproduce"] {
        for out in ["f", "f/x", "", "/proc/capsim-out", "/proc/self/x/y"] {
            let mut args = vec![command.to_string()];
            if command == "sweep" {
                args.extend(["--ca".into(), "0.05".into()]);
            }
            args.extend(["--out".into(), out.into()]);
            cases.push(Case {
                args,
                config: None,
                fields: vec!["out".into()],
            });
        }
    }
    cases
}

/// The commands added since the first corpus (run3d, fit, sweep's shards, merge) and the
/// findings of the probe of 0.2.0: missing required arguments listed, a velocity gradient out
/// of scale, a TOML key's wrong type named.
fn newer_command_cases() -> Vec<Case> {
    let mut cases = vec![
        case(&["fit", "--data", "f", "--radius", "1e-5"], &["viscosity"]),
        case(&["fit", "--data", "f"], &["viscosity", "radius"]),
        case(&["fit", "--viscosity", "1", "--radius", "1"], &["data"]),
        case(&["merge", "--out", "nowhere"], &["out"]),
        case(
            &["sweep", "--ca", "0.01,0.02", "--shard", "0/2"],
            &["shard"],
        ),
        case(
            &["sweep", "--ca", "0.01,0.02", "--shard", "3/2"],
            &["shard"],
        ),
        case(&["run3d", "--flow", "vortex"], &["flow"]),
        case(&["run3d", "--ca", "0.1", "--ca-g", "0.3"], &["ca", "ca_g"]),
        case(&["run3d", "--degree", "1"], &["degree"]),
        case(&["run3d", "--degree", "1000"], &["degree"]),
        case(&["run3d", "--t-max", "-1"], &["t_max"]),
        case(&["run3d", "--law", "drop"], &["law"]),
    ];
    for gradient in [
        "0,1e300,0,0,0,0,0,0,0",
        "0,1e-300,0,0,0,0,0,0,0",
        "1,0,0,0,1,0,0,0,1",
        "0,1,0,0,0,0,0,0",
    ] {
        cases.push(case(
            &["run3d", "--velocity-gradient", gradient],
            &["velocity_gradient", "velocity-gradient"],
        ));
    }
    for (key, value) in [
        ("degree", "\"twelve\""),
        ("degree", "12.5"),
        ("ca_g", "\"0.3\""),
        ("t_max", "[1]"),
        ("flow", "3"),
        ("label_clustering", "\"x\""),
    ] {
        let text = format!("{key} = {value}\n");
        cases.push(with_config(&["run3d"], text.as_bytes(), &[key]));
    }
    cases
}

/// `capsim tube`: its numbers out of range, the two capillary numbers at once, a drop, a law's
/// parameter of another law, a TOML key of the wrong type.
fn tube_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for (flag, bad) in [
        ("--confinement", &["0", "1.21", "2", "-0.5", "nan", "x"][..]),
        ("--ca", &["0", "-1", "inf", "1e309"][..]),
        ("--ca-g", &["0", "-0.05", "nan"][..]),
        ("--nodes", &["4", "7", "257", "1.5", "-8"][..]),
        ("--max-seconds", &["0", "-1"][..]),
        ("--skalak-c", &["-1"][..]),
        ("--viscosity-ratio", &["-1", "2e4", "nan", "inf"][..]),
    ] {
        let field = flag.trim_start_matches("--").replace('-', "_");
        for value in bad {
            cases.push(case(&["tube", flag, value], &[field.as_str()]));
        }
    }
    cases.extend([
        case(&["tube", "--ca", "0.01", "--ca-g", "0.03"], &["ca", "ca_g"]),
        case(&["tube", "--law", "drop"], &["law"]),
        case(&["tube", "--law", "rubber"], &["law"]),
        case(&["tube", "--law", "mooney"], &["psi"]),
        case(&["tube", "--psi", "0.5"], &["psi"]),
        // A passage and the critical study start from rest: a/R < 1.
        case(
            &[
                "tube",
                "--confinement",
                "1.05",
                "--channel",
                "constriction",
                "--throat",
                "0.8",
            ],
            &["confinement"],
        ),
        case(
            &["tube", "--confinement", "1.05", "--critical"],
            &["confinement"],
        ),
    ]);
    for (key, value) in [
        ("confinement", "\"0.9\""),
        ("nodes", "32.5"),
        ("ca_g", "[1]"),
        ("law", "3"),
        ("viscosity_ratio", "\"5\""),
    ] {
        let text = format!("{key} = {value}\n");
        cases.push(with_config(&["tube"], text.as_bytes(), &[key]));
    }
    cases
}

/// `capsim tube --critical` and `capsim lut`.
fn tube_study_cases() -> Vec<Case> {
    let mut cases = vec![
        case(&["tube", "--critical", "--nodes", "12"], &["nodes"]),
        case(&["tube", "--critical", "--vtk"], &["vtk"]),
        case(&["lut"], &["shell_thickness"]),
    ];
    let lut = |extra: &[&str], field: &str| {
        let mut args = vec!["lut", "--shell-thickness", "1"];
        args.extend_from_slice(extra);
        case(&args, &[field])
    };
    for (flag, bad) in [
        ("--shell-thickness", &["0", "-1", "nan"][..]),
        ("--channel-width", &["0", "-20", "inf"][..]),
        ("--flow-rate", &["0", "-0.04"][..]),
        ("--viscosity", &["0", "x"][..]),
        (
            "--confinements",
            &["0.5,1.2", "0", "0.5,0.5", "a,b", ""][..],
        ),
        ("--ca-g-min", &["0", "-1"][..]),
        ("--points", &["1", "201", "2.5"][..]),
    ] {
        let field = flag.trim_start_matches("--").replace('-', "_");
        for value in bad {
            cases.push(lut(&[flag, value], &field));
        }
    }
    cases.extend([
        lut(&["--ca-g-min", "0.2", "--ca-g-max", "0.1"], "ca_g_max"),
        lut(&["--identifier", "two words"], "identifier"),
        lut(&["--confinement", "0.5"], "confinement"),
        lut(&["--ca-g", "0.05"], "ca_g"),
        lut(&["--critical"], "critical"),
        lut(&["--law", "drop"], "law"),
    ]);
    cases
}

/// The corpus.
fn corpus() -> Vec<Case> {
    let mut all = flag_cases();
    all.extend(newer_command_cases());
    all.extend(tube_cases());
    all.extend(tube_study_cases());
    all.extend(conflict_cases());
    all.extend(config_cases());
    all.extend(out_cases());
    all
}

/// True when the one-line message names `field`: `invalid FIELD = …` or `invalid FIELD:`
/// (capsim), `'--FLAG <…>'`/`'--FLAG'` (the argument parser), a TOML key in backticks, or the
/// unknown command or argument quoted.
fn names_field(stderr: &str, field: &str) -> bool {
    let flag = field.replace('_', "-");
    // A flag's key: its name with '_' for '-', as the TOML file spells it.
    let key = field.replace('-', "_");
    stderr.contains(&format!("invalid {field} = "))
        || stderr.contains(&format!("invalid {key} = "))
        || stderr.contains(&format!("invalid {field}:"))
        || stderr.contains(&format!("invalid {field} ("))
        || stderr.contains(&format!("'--{flag} <"))
        || stderr.contains(&format!("'--{flag}'"))
        || stderr.contains(&format!("'--{flag}="))
        || stderr.contains(&format!("`{field} = "))
        || stderr.contains(&format!("`{field}`"))
        || stderr.contains(&format!("'{field}'"))
}

/// The binary under test: `CAPSIM_BIN`, else this build's.
fn binary() -> PathBuf {
    std::env::var_os("CAPSIM_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_capsim")))
}

/// Files under `dir` (recursively), except `keep`.
fn files_in(dir: &Path, keep: &[&str]) -> Vec<String> {
    let mut found = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return found;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if keep.contains(&name.as_str()) {
            continue;
        }
        found.push(name);
    }
    found
}

/// Runs one case; returns the violations found (kind, detail).
fn check(case: &Case, dir: &Path) -> Vec<(&'static str, String)> {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("f"), b"a file\n").unwrap();
    if let Some(text) = &case.config {
        std::fs::write(dir.join("c.toml"), text).unwrap();
    }
    let mut args = case.args.clone();
    let has_out = args.iter().any(|a| a == "--out");
    let has_nodes = args.iter().any(|a| a == "--nodes");
    // Cheap settings in case the input is (wrongly) accepted.
    if args
        .first()
        .is_some_and(|c| ["run", "steady", "sweep"].contains(&c.as_str()))
    {
        if !has_out {
            args.extend(["--out".into(), "o".into()]);
        }
        if !has_nodes && case.config.is_none() {
            args.extend(["--nodes".into(), "8".into()]);
        }
    }
    let mut child = Command::new(binary())
        .args(&args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("capsim starts");
    let start = Instant::now();
    let mut timed_out = false;
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            timed_out = true;
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let out = child.wait_with_output().expect("output");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let mut v = Vec::new();
    let config = case
        .config
        .as_ref()
        .map(|c| format!(" with c.toml {:?}", String::from_utf8_lossy(c)))
        .unwrap_or_default();
    let what = format!(
        "{args:?}{config} → {:?}: {}",
        out.status.code(),
        stderr.trim_end()
    );
    if timed_out {
        v.push(("did not finish in 30 s", what.clone()));
    }
    if stderr.contains("panicked") || out.status.code() == Some(101) {
        v.push(("panic", what.clone()));
    }
    if !timed_out && out.status.code() != Some(2) {
        v.push(("exit status not 2", what.clone()));
    }
    let lines = stderr.trim_end().lines().count();
    if lines != 1 {
        v.push(("not one line", what.clone()));
    }
    if lines == 1 && !case.fields.iter().any(|f| names_field(&stderr, f)) {
        v.push((
            "field not named",
            format!("{what} (expected {:?})", case.fields),
        ));
    }
    if stderr.len() > 500 {
        v.push(("message over 500 bytes", what.clone()));
    }
    if stderr.trim_end().chars().any(|c| c.is_control()) {
        v.push(("control characters in the message", what.clone()));
    }
    for internal in [
        "f64",
        "usize",
        "invalid digit",
        "os error",
        "Some(",
        "Err(",
        "Ok(",
    ] {
        if stderr.contains(internal) {
            v.push(("Rust internals in the message", what.clone()));
            break;
        }
    }
    let written = files_in(dir, &["f", "c.toml"]);
    if !written.is_empty() {
        v.push(("files written", format!("{what} wrote {written:?}")));
    }
    let _ = std::fs::remove_dir_all(dir);
    v
}

#[test]
fn every_bad_input_is_refused_with_one_line_naming_the_field() {
    let cases = corpus();
    assert!(cases.len() >= 1000, "corpus of {} cases", cases.len());
    let root = std::env::temp_dir().join(format!("capsim-corpus-{}", std::process::id()));
    let next = AtomicUsize::new(0);
    let found: Mutex<Vec<(&'static str, String)>> = Mutex::new(Vec::new());
    let workers = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(4);
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(c) = cases.get(i) else { break };
                let v = check(c, &root.join(i.to_string()));
                found.lock().unwrap().extend(v);
            });
        }
    });
    let _ = std::fs::remove_dir_all(&root);
    let found = found.into_inner().unwrap();
    let mut kinds: Vec<(&str, usize)> = Vec::new();
    for (k, _) in &found {
        match kinds.iter_mut().find(|e| e.0 == *k) {
            Some(e) => e.1 += 1,
            None => kinds.push((k, 1)),
        }
    }
    let cases_violating: std::collections::BTreeSet<String> = found
        .iter()
        .map(|(_, d)| d.split(" → ").next().unwrap_or("").to_string())
        .collect();
    println!(
        "corpus: {} cases, {} with a violation; by kind: {kinds:?}",
        cases.len(),
        cases_violating.len()
    );
    for (k, d) in found.iter().take(60) {
        println!("  {k}: {d}");
    }
    assert!(
        found.is_empty(),
        "{} violations (first: {:?})",
        found.len(),
        found.first()
    );
}
