//! The records of a sweep: one row per capillary number, and sweep.json.

use super::provenance::Provenance;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// One row of a sweep: the steady state at one Ω, or why there is none.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct SweepRow {
    /// The capillary number Ω.
    pub ca: f64,
    /// D = (L − B)/(L + B) of the steady profile.
    pub deformation: Option<f64>,
    /// Taylor's D of the profile's inertia ellipse.
    pub taylor_deformation: Option<f64>,
    /// The largest principal stretch.
    pub max_stretch: Option<f64>,
    /// σ_ss at the equator (absent for a drop).
    pub equator_tension: Option<f64>,
    /// `steady`, `unstable`, `stability unknown`, `no steady state` or `failed`.
    pub status: String,
    /// Unstable eigenmodes of the linearised dynamics (absent when not computed).
    pub unstable_modes: Option<usize>,
    /// Why, in words (the Newton residual, the stability's or the solve's failure).
    pub reason: String,
}

impl SweepRow {
    /// True when the point has a steady state (stable, unstable or of unknown stability).
    pub fn solved(&self) -> bool {
        self.deformation.is_some()
    }

    /// True when the point was answered (a steady state, or none): a `failed` point (a budget
    /// ran out) is computed again by a resumed sweep.
    pub fn answered(&self) -> bool {
        self.status != "failed"
    }
}

/// sweep.json.
#[derive(Debug, Serialize)]
pub struct SweepFile<'a> {
    /// Where the sweep comes from.
    pub provenance: Provenance,
    /// The problem without its capillary number (the rows give it).
    pub problem: &'a Value,
    /// The solver's settings.
    pub solver: &'a Value,
    /// The rows, in the list's order (or along the branch).
    pub rows: &'a [SweepRow],
}
