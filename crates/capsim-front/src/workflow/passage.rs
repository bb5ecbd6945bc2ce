//! `capsim tube --channel constriction|pore`: a capsule carried from rest through the channel's
//! feature (`capsim::tube::passage`), recorded: the centroid's velocity, the length, the
//! largest tension and Δp⁺ against the centroid's position; entry and exit times; the largest
//! tension reached.

use crate::keys::tube::{PassageChannel, CA_G_PER_CA};
use crate::records::provenance::Provenance;
use capsim::tube::passage::{default_path, pass_through, PassageSummary};
use capsim::tube::spec::TubeSpec;
use capsim::tube::transient::TubeRecord;
use capsim::CapsimError;
use capsim_core::budget::Deadline;
use capsim_core::rkc::IntegratorOptions;
use serde::Serialize;
use std::time::Instant;

/// The channel of a passage in its record.
#[derive(Debug, Clone, Serialize)]
pub struct PassageProblemRecord {
    /// constriction or pore.
    pub channel: &'static str,
    /// The narrowest radius over R.
    pub narrowest: f64,
    /// The feature's extent [x_a, x_b], units R.
    pub feature: [f64; 2],
    /// a/R.
    pub confinement: f64,
    /// Ca = μV/E_s and Ca_G = 3 Ca (V the mean velocity of the wide tube).
    pub ca: f64,
    pub ca_g: f64,
    /// The viscosity ratio λ = 1.
    pub viscosity_ratio: f64,
    pub law: &'static str,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    /// The inflation ratio α.
    pub prestress: f64,
    /// Material points on the whole meridian.
    pub nodes: usize,
    /// The centroid's start (at rest) and end, units R.
    pub path: [f64; 2],
    /// The final time, units R/V.
    pub t_max: f64,
}

/// summary.json of a passage.
#[derive(Debug, Clone, Serialize)]
pub struct PassageRecord {
    /// passed, unfinished (t_max) or failed.
    pub status: &'static str,
    /// Why, in words.
    pub reason: String,
    pub problem: PassageProblemRecord,
    /// What the passage measured.
    pub summary: PassageSummary,
    /// States kept.
    pub states: usize,
    /// Wall-clock time, seconds.
    pub time_seconds: f64,
    pub provenance: Provenance,
}

/// What the workflow gives the faces.
#[derive(Debug, Clone)]
pub struct PassageOutcome {
    pub record: PassageRecord,
    /// The kept states in time.
    pub history: Vec<TubeRecord>,
    /// The final membrane (x, r) and the wall's nodes.
    pub membrane: (Vec<f64>, Vec<f64>),
    pub wall: Vec<[f64; 2]>,
}

/// The passage of `spec`'s capsule through `channel` to `t_max`, stopped at `deadline`;
/// `progress` sees each kept state.
pub fn passage(
    spec: &TubeSpec,
    (channel, t_max): (&PassageChannel, f64),
    deadline: Deadline,
    progress: &mut dyn FnMut(&TubeRecord),
) -> Result<PassageOutcome, CapsimError> {
    spec.validate()?;
    let start = Instant::now();
    let geometry = channel.geometry();
    let a = spec.confinement;
    let path = default_path(geometry, a);
    let options = IntegratorOptions {
        t_max,
        atol: 1e-9,
        rtol: 1e-7,
        max_steps: 1_000_000,
        initial_step: 1e-3,
        deadline,
    };
    let law = spec.law.law_with_prestress(spec.prestress)?;
    let p = pass_through(
        geometry,
        (a, law, spec.ca, spec.nodes),
        path,
        (&spec.resolution, &options),
        progress,
    )?;
    let (xa, xb) = geometry.feature();
    let problem = PassageProblemRecord {
        channel: geometry.name(),
        narrowest: geometry.narrowest(),
        feature: [xa, xb],
        confinement: a,
        ca: spec.ca,
        ca_g: CA_G_PER_CA * spec.ca,
        viscosity_ratio: 1.0,
        law: spec.law.name(),
        psi: spec.law.psi(),
        skalak_c: spec.law.skalak_c(),
        prestress: spec.prestress,
        nodes: spec.nodes,
        path: [path.0, path.1],
        t_max,
    };
    let record = PassageRecord {
        status: p.status.name(),
        reason: p.reason,
        problem,
        summary: p.summary,
        states: p.history.len(),
        time_seconds: start.elapsed().as_secs_f64(),
        provenance: Provenance::current(),
    };
    Ok(PassageOutcome {
        record,
        history: p.history,
        membrane: (p.x, p.r),
        wall: p.wall,
    })
}
