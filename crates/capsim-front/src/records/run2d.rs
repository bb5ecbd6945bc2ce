//! The record of an axisymmetric result (summary.json of `capsim run` and `capsim steady`, the
//! dictionary of `capsim.State.to_dict()`): the result's observables, the full problem and
//! solver settings, and where it comes from.

use super::provenance::Provenance;
use capsim::geometry::meridian::Meridian;
use capsim::observables::Observables;
use capsim::problem::{Problem, ProblemSpec};
use serde::Serialize;

/// summary.json of `capsim run` and `capsim steady`.
#[derive(Debug, Clone, Serialize)]
pub struct Run2dRecord {
    pub status: String,
    pub reason: String,
    pub ca: f64,
    pub lambda: f64,
    pub law: String,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    pub shape: String,
    pub aspect: f64,
    pub nodes: usize,
    pub deformation: f64,
    pub taylor_deformation: f64,
    pub max_stretch: f64,
    /// σ_ss at the equator; absent for a drop (its tension is γ everywhere).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub equator_tension: Option<f64>,
    pub semi_axes: [f64; 2],
    pub reference_semi_axes: [f64; 2],
    pub volume_drift: f64,
    pub steps: usize,
    pub time: f64,
    pub wall_seconds: f64,
    pub problem: ProblemSpec,
    pub solver: serde_json::Value,
    pub provenance: Provenance,
}

/// What a solver returns for the record.
pub struct Outcome<'a> {
    pub meridian: &'a Meridian,
    pub status: &'a str,
    pub reason: String,
    pub steps: usize,
    pub time: f64,
    pub solver: serde_json::Value,
}

impl Run2dRecord {
    /// The record of a finished computation of `problem`, `wall` seconds long.
    pub fn of(problem: &Problem, o: &Outcome, wall: f64, provenance: Provenance) -> Self {
        let obs = Observables::of(problem, o.meridian);
        let spec = problem.spec();
        let (a, b) = obs.semi_axes;
        Run2dRecord {
            status: o.status.into(),
            reason: o.reason.clone(),
            ca: spec.capillary_number,
            lambda: spec.viscosity_ratio,
            law: spec.law.name().into(),
            psi: spec.law.psi(),
            skalak_c: spec.law.skalak_c(),
            shape: spec.shape.kind.name().into(),
            aspect: spec.shape.aspect(),
            nodes: problem.nodes(),
            deformation: obs.deformation,
            taylor_deformation: obs.taylor_deformation,
            max_stretch: obs.max_stretch,
            equator_tension: (!problem.is_fluid()).then_some(obs.equator_tension),
            semi_axes: [a, b],
            reference_semi_axes: [spec.shape.a, spec.shape.b],
            volume_drift: obs.volume_drift,
            steps: o.steps,
            time: o.time,
            wall_seconds: wall,
            problem: spec.clone(),
            solver: o.solver.clone(),
            provenance,
        }
    }
}
