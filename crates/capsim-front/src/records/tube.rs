//! The record of `capsim tube` (summary.json): the problem as resolved, the steady state's
//! observables, the membrane's compression, the work done.

use crate::keys::tube::CA_G_PER_CA;
use capsim::geometry::channel::END_DISTANCE;
use capsim::tube::capsule::CapsuleInTube;
use capsim::tube::critical::LossKind;
use capsim::tube::spec::{TubePoint, TubeSpec};
use serde::Serialize;

/// The tube problem as resolved.
#[derive(Debug, Clone, Serialize)]
pub struct TubeProblemRecord {
    /// The channel: tube (straight), constriction or pore.
    pub channel: &'static str,
    /// a/R.
    pub confinement: f64,
    /// Ca = μV/E_s.
    pub ca: f64,
    /// Ca_G = μV/G_s = 3 Ca.
    pub ca_g: f64,
    /// The viscosity ratio λ: a passage's motion depends on it, a steady state in the
    /// straight tube does not (its membrane moves rigidly).
    pub viscosity_ratio: f64,
    pub law: &'static str,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    /// The inflation ratio α.
    pub prestress: f64,
    /// Material points on the whole meridian.
    pub nodes: usize,
    /// Gauss points per wall panel, and the wall's nodes.
    pub wall_order: usize,
    pub wall_nodes: usize,
    /// The truncation: inlet and outlet sections, x/R.
    pub sections: [f64; 2],
}

impl TubeProblemRecord {
    /// The record of `spec` built into `problem`.
    pub fn of(spec: &TubeSpec, problem: &CapsuleInTube) -> Self {
        let sections = [problem.outer.inlet[0], problem.outer.outlet[0]];
        let wall = (problem.outer.wall.nodes().len(), sections);
        TubeProblemRecord::in_channel(spec, "tube", wall)
    }

    /// The record of `spec` in the channel named `channel`, its wall of `wall` = (nodes,
    /// sections' x).
    pub fn in_channel(spec: &TubeSpec, channel: &'static str, wall: (usize, [f64; 2])) -> Self {
        TubeProblemRecord {
            channel,
            confinement: spec.confinement,
            ca: spec.ca,
            ca_g: CA_G_PER_CA * spec.ca,
            viscosity_ratio: spec.viscosity_ratio,
            law: spec.law.name(),
            psi: spec.law.psi(),
            skalak_c: spec.law.skalak_c(),
            prestress: spec.prestress,
            nodes: spec.nodes,
            wall_order: spec.resolution.order,
            wall_nodes: wall.0,
            sections: wall.1,
        }
    }
}

/// summary.json of `capsim tube`.
#[derive(Debug, Clone, Serialize)]
pub struct TubeRecord {
    /// steady or failed.
    pub status: &'static str,
    /// Why, in words.
    pub reason: String,
    pub problem: TubeProblemRecord,
    /// The steady state at the problem's Ca (none when the branch stopped short).
    pub steady: Option<TubePoint>,
    /// Where the membrane is compressed at the last steady state, in words (none when both
    /// tensions are positive everywhere).
    pub compression: Option<String>,
    /// When the capsule comes within 5 R of an end section, in words.
    pub ends: Option<String>,
    /// Points of the continuation in Ca solved.
    pub branch_points: usize,
    /// Wall-clock time, seconds.
    pub time_seconds: f64,
}

/// The words of a capsule too near an end section, if it is.
pub fn end_note(point: &TubePoint) -> Option<String> {
    (point.end_distance < END_DISTANCE).then(|| {
        format!(
            "the capsule comes within {:.2} R of an end section (less than {END_DISTANCE} R): \
             the ends' disturbance there exceeds 2e-10 of the flow",
            point.end_distance
        )
    })
}

/// The words of a compressed membrane at a steady state, if it is.
pub fn compression_note(point: &TubePoint) -> Option<String> {
    let [meridional, azimuthal] = point.min_tensions;
    if meridional >= 0.0 && azimuthal >= 0.0 {
        return None;
    }
    let mut parts = Vec::new();
    if meridional < 0.0 {
        parts.push(format!(
            "the meridional tension falls to {meridional:.3e} E_s: a membrane without bending \
             stiffness is ill-posed under compression, so the shape there depends on the \
             resolution (raise --prestress)"
        ));
    }
    if azimuthal < 0.0 {
        parts.push(format!(
            "the azimuthal tension falls to {azimuthal:.3e} E_s: the parallels are compressed, \
             where a real membrane wrinkles around the axis, which an axisymmetric model cannot \
             show"
        ));
    }
    Some(parts.join("; "))
}

/// The loss of the steady state at one resolution.
#[derive(Debug, Clone, Serialize)]
pub struct LossRecord {
    /// Material points on the meridian.
    pub nodes: usize,
    /// fold, unbounded-length or stalled.
    pub kind: LossKind,
    /// The critical Ca of a fold; else the largest Ca reached (a lower bound).
    pub ca: f64,
    /// 3 Ca.
    pub ca_g: f64,
    /// The elongation L₁/a there (the walk's coordinate).
    pub elongation: f64,
    /// Brent's bracket converged (a fold only).
    pub refined: bool,
    /// The steady state's observables there.
    pub steady: TubePoint,
    /// What happened, in words.
    pub reason: String,
}

/// summary.json of `capsim tube --critical`: the critical Ca with its error bar.
#[derive(Debug, Clone, Serialize)]
pub struct TubeCriticalRecord {
    /// How the steady state is lost (the same at every resolution, else stalled).
    pub kind: LossKind,
    /// The critical Ca = μV/E_s of the finest resolution's fold, its error bar and
    /// Richardson estimate by the resolution study's rule.
    pub ca_critical: Option<f64>,
    pub ca_critical_error: Option<f64>,
    pub ca_critical_richardson: Option<f64>,
    /// The same in Ca_G = 3 Ca.
    pub ca_g_critical: Option<f64>,
    pub ca_g_critical_error: Option<f64>,
    /// The error bar is a promise (the order observed above 1, or the floor reached).
    pub converged: bool,
    /// The observed order of convergence in N.
    pub order: Option<f64>,
    /// The elongation L₁/a at the fold, by the same rule.
    pub elongation_at_critical: Option<f64>,
    pub elongation_at_critical_error: Option<f64>,
    /// Why the resolutions are not one fold, if they are not.
    pub same_fold_disagreement: Option<String>,
    /// The study in words.
    pub reason: String,
    pub problem: TubeProblemRecord,
    /// The loss at each resolution, coarsest first.
    pub resolutions: Vec<LossRecord>,
    /// Wall-clock time, seconds.
    pub time_seconds: f64,
}
