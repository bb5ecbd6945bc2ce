//! `capsim tube --channel constriction|pore`: a capsule carried from rest through the channel's
//! feature (`capsim::tube::passage`), recorded: the centroid's velocity, the length, the
//! largest tension and Δp⁺ against the centroid's position; entry and exit times; the largest
//! tension reached.

use crate::keys::tube::PassageChannel;
use crate::records::provenance::Provenance;
use crate::records::tube::TubeProblemRecord;
use capsim::tube::passage::{default_path, pass_through, PassageSummary};
use capsim::tube::spec::TubeSpec;
use capsim::tube::transient::{Snapshot, TubeRecord};
use capsim::CapsimError;
use capsim_core::budget::Deadline;
use capsim_core::mesh::PolygonMesh;
use capsim_core::rkc::IntegratorOptions;
use serde::Serialize;
use std::time::Instant;

/// The problem of a passage in its record: the capsule and the wall as `capsim tube` records
/// them, and the channel's feature, the path and the final time.
#[derive(Debug, Clone, Serialize)]
pub struct PassageProblemRecord {
    #[serde(flatten)]
    pub capsule: TubeProblemRecord,
    /// The narrowest radius over R.
    pub narrowest: f64,
    /// The feature's extent [x_a, x_b], units R.
    pub feature: [f64; 2],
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
    /// What to know about the run (a volume drift that says the resolution is too coarse).
    pub notes: Vec<String>,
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
    /// The revolved membrane along the path with its times, and the revolved wall.
    pub surfaces: (Vec<(f64, PolygonMesh)>, PolygonMesh),
    pub wall: Vec<[f64; 2]>,
    /// The shapes at the feature's start, middle and end.
    pub snapshots: Vec<Snapshot>,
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
        ((a, law, spec.ca, spec.nodes), spec.viscosity_ratio),
        path,
        (&spec.resolution, &options),
        progress,
    )?;
    let (xa, xb) = geometry.feature();
    let wall = (p.wall.len(), p.sections);
    let problem = PassageProblemRecord {
        capsule: TubeProblemRecord::in_channel(spec, geometry.name(), wall),
        narrowest: geometry.narrowest(),
        feature: [xa, xb],
        path: [path.0, path.1],
        t_max,
    };
    let notes = notes(&p.summary, spec.nodes);
    let record = PassageRecord {
        status: p.status.name(),
        reason: p.reason,
        notes,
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
        snapshots: p.snapshots,
        surfaces: p.surfaces,
    })
}

/// The largest volume drift a passage accepts without a note.
pub const VOLUME_DRIFT_NOTE: f64 = 1e-4;

/// The notes of a passage measured by `summary` on `nodes` nodes.
fn notes(summary: &PassageSummary, nodes: usize) -> Vec<String> {
    let drift = summary.volume_drift;
    (drift > VOLUME_DRIFT_NOTE)
        .then(|| {
            format!(
                "the volume drifted by {drift:.1e} (more than {VOLUME_DRIFT_NOTE:.0e}): the membrane is too coarse for its shapes at N = {nodes}; raise --nodes"
            )
        })
        .into_iter()
        .collect()
}
