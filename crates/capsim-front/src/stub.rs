//! The Python signatures of the keys (`capsim/_capsim.pyi`), generated from the same
//! declarations as the flags, so that an IDE shows the keywords the module accepts. The
//! stub's test (`tests/python_stub.rs`) fails when the file in the package differs;
//! `CAPSIM_WRITE_STUB=1 cargo test -p capsim-front --test python_stub` rewrites it.

use crate::keys::command::CaMaxKey;
use crate::keys::model2d::Model2dKeys;
use crate::keys::model3d::Model3dKeys;
use crate::keys::range::{
    ClusteringStrength, Confinement, Degree, FineDegree, Finite, Nodes, NonNegative, OpenUnit,
    PointCount, Positive, Prestress, Stretch, TubeNodes, UnitInterval,
};
use crate::keys::run3d::Run3dKeys;
use crate::keys::transient2d::Transient2dKeys;
use clap::builder::ArgAction;
use std::any::TypeId;

/// A keyword's Python type from its key's type.
fn python_type(arg: &clap::Arg) -> &'static str {
    if matches!(arg.get_action(), ArgAction::SetTrue) {
        return "bool";
    }
    let id = arg.get_value_parser().type_id();
    let floats = [
        TypeId::of::<f64>(),
        TypeId::of::<Finite>(),
        TypeId::of::<Positive>(),
        TypeId::of::<NonNegative>(),
        TypeId::of::<UnitInterval>(),
        TypeId::of::<Stretch>(),
        TypeId::of::<ClusteringStrength>(),
        TypeId::of::<Prestress>(),
        TypeId::of::<OpenUnit>(),
        TypeId::of::<Confinement>(),
    ];
    let ints = [
        TypeId::of::<usize>(),
        TypeId::of::<Degree>(),
        TypeId::of::<FineDegree>(),
        TypeId::of::<Nodes>(),
        TypeId::of::<TubeNodes>(),
        TypeId::of::<PointCount>(),
    ];
    let list = arg.get_value_delimiter().is_some();
    match (
        floats.iter().any(|t| id == *t),
        ints.iter().any(|t| id == *t),
        list,
    ) {
        (true, _, false) => "float | None",
        (true, _, true) => "Sequence[float] | None",
        (_, true, false) => "int | None",
        (_, true, true) => "Sequence[int] | None",
        _ => "str | None",
    }
}

/// The keyword parameters of a struct of keys, one per line with its help as a comment, in
/// without the keys `skip`.
fn parameters<K: clap::Args>(indent: &str, skip: &[&str]) -> String {
    let command = K::augment_args(clap::Command::new("keys"));
    let mut text = String::new();
    for arg in command.get_arguments() {
        let id = arg.get_id().as_str();
        if skip.contains(&id) {
            continue;
        }
        let name = id;
        let ty = match (id, python_type(arg)) {
            ("ca", _) => "float | None",
            ("semi_axes", _) => "tuple[float, float] | None",
            ("confinements", _) => "Sequence[float] | None",
            (_, ty) => ty,
        };
        let default = if ty == "bool" { "False" } else { "None" };
        let help = arg.get_help().map(|h| h.to_string()).unwrap_or_default();
        text.push_str(&format!(
            "{indent}{name}: {ty} = {default},  # {}\n",
            help.split_whitespace().collect::<Vec<_>>().join(" ")
        ));
    }
    text
}

/// A method taking the run's keys.
fn method(name: &str, returns: &str, doc: &str) -> String {
    // steady() and fold() set their own switch.
    let skip: &[&str] = if name == "run" {
        &[]
    } else {
        &["steady", "fold"]
    };
    format!(
        "    def {name}(\n        self,\n        *,\n{}    ) -> {returns}:\n        \"\"\"{doc}\"\"\"\n",
        parameters::<Run3dKeys>("        ", skip)
    )
}

/// The axisymmetric `Problem`: its keys, and those of `run`, `steady`, `branch` and
/// `critical`.
fn problem_2d() -> String {
    format!(
        "class Problem:\n    \"\"\"A capsule or drop in elongational flow (capsim run's keys).\"\"\"\n    \
         def __init__(\n        self,\n        *,\n{}    ) -> None: ...\n    \
         def run(\n        self,\n        *,\n        max_seconds: float | None = None,\n{}    ) -> Any:\n        \
         \"\"\"A transient from the reference shape (capsim run).\"\"\"\n    \
         def steady(self, *, max_seconds: float | None = None) -> Any:\n        \
         \"\"\"The steady shape by Newton's method (capsim steady).\"\"\"\n    \
         def branch(\n        self,\n        *,\n        stability: bool = True,\n        \
         max_seconds: float | None = None,\n{}    ) -> Any:\n        \
         \"\"\"The steady branch by continuation (capsim sweep --continuation).\"\"\"\n    \
         def critical(\n        self,\n        *,\n        max_seconds: float | None = None,\n{}    ) -> Any:\n        \
         \"\"\"Ω_c by a mesh study (capsim critical).\"\"\"\n    \
         def __getattr__(self, name: str) -> Any: ...\n\n",
        parameters::<Model2dKeys>("        ", &["max_seconds"]),
        parameters::<Transient2dKeys>("        ", &[]),
        parameters::<CaMaxKey>("        ", &[]),
        parameters::<CaMaxKey>("        ", &[]),
    )
}

/// The stub of the module's problem classes.
pub fn python_stub() -> String {
    let mut s = String::from(
        "# Generated from capsim-front's key declarations (capsim_front::stub): do not edit.\n\
         # CAPSIM_WRITE_STUB=1 cargo test -p capsim-front --test python_stub rewrites it.\n\
         from typing import Any, Sequence\n\n\
         def __getattr__(name: str) -> Any: ...  # the results and fit are not in this stub yet\n\n",
    );
    s.push_str(&problem_2d());
    s.push_str("class Problem3d:\n");
    s.push_str(
        "    \"\"\"A capsule in any linear Stokes flow, in 3D (capsim run3d's keys).\"\"\"\n",
    );
    s.push_str(&format!(
        "    def __init__(\n        self,\n        *,\n{}    ) -> None: ...\n",
        parameters::<Model3dKeys>("        ", &[])
    ));
    for (name, ty, doc) in [
        ("ca", "float", "Ω = μGd/E_s."),
        ("ca_g", "float", "Ca_G = 3Ω."),
        ("degree", "int", "The spherical-harmonic degree p."),
        ("flow", "str", "The flow's name."),
    ] {
        s.push_str(&format!(
            "    @property\n    def {name}(self) -> {ty}:\n        \"\"\"{doc}\"\"\"\n"
        ));
    }
    s.push_str(&method(
        "run",
        "Run3d",
        "The run (capsim run3d): the transient, then Newton–Krylov in an extensional flow.",
    ));
    s.push_str(&method(
        "steady",
        "Steady3d",
        "The steady shape by Newton–Krylov (capsim run3d --steady).",
    ));
    s.push_str(&method(
        "fold",
        "Fold3d",
        "The fold of the steady branch (capsim run3d --fold).",
    ));
    for class in ["Run3d", "Steady3d", "Fold3d", "FoldStudy3d"] {
        s.push_str(&format!(
            "\nclass {class}:\n    def __getattr__(self, name: str) -> Any: ...\n    \
             def to_dict(self) -> dict[str, Any]: ...\n"
        ));
    }
    let mut steady_only = vec!["critical"];
    steady_only.extend_from_slice(&crate::keys::tube::CHANNEL_KEYS);
    s.push_str(&format!(
        "\ndef tube(\n    *,\n{}) -> Tube:\n    \"\"\"A capsule's steady motion on the axis of a \
         straight tube (capsim tube).\"\"\"\n\nclass Tube:\n    def __getattr__(self, name: str) -> Any: \
         ...\n    def to_dict(self) -> dict[str, Any]: ...\n",
        parameters::<crate::keys::tube::TubeKeys>("    ", &steady_only)
    ));
    s.push_str(&format!(
        "\ndef passage(\n    *,\n{}) -> Passage:\n    \"\"\"A capsule carried from rest through a \
         constriction or a pore (capsim tube --channel).\"\"\"\n\nclass Passage:\n    def __getattr__(self, name: str) -> Any: \
         ...\n    def to_dict(self) -> dict[str, Any]: ...\n",
        parameters::<crate::keys::tube::TubeKeys>("    ", &["critical"])
    ));
    s.push_str(&format!(
        "\ndef tube_critical(\n    *,\n{}) -> TubeCritical:\n    \"\"\"The loss of a tube \
         capsule's steady state at N/2, 3N/4, N nodes (capsim tube --critical).\"\"\"\n\n\
         class TubeCritical:\n    def __getattr__(self, name: str) -> Any: ...\n    \
         def to_dict(self) -> dict[str, Any]: ...\n",
        parameters::<crate::keys::tube::TubeKeys>("    ", &steady_only)
    ));
    let mut set_by_table = vec!["confinement", "ca", "ca_g", "viscosity_ratio"];
    set_by_table.extend_from_slice(&steady_only);
    s.push_str(&format!(
        "\ndef lut(\n    *,\n{}{}) -> Lut:\n    \"\"\"A look-up table for deformability cytometry \
         in dclab's format (capsim lut).\"\"\"\n\nclass Lut:\n    def __getattr__(self, name: str) -> Any: \
         ...\n    def write(self, path: str) -> None: ...\n    \
         def to_dict(self) -> dict[str, Any]: ...\n",
        parameters::<crate::keys::tube::TubeKeys>("    ", &set_by_table),
        parameters::<crate::keys::lut::LutKeys>("    ", &[])
    ));
    s
}
