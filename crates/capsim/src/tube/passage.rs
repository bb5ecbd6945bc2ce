//! A capsule carried from rest through a channel's feature (a constriction, a pore, a wall
//! profile) in the channel's frame ([`TubeMotion::through`]): its centroid from upstream of
//! the feature to downstream of it, and what the passage measures: the time the front enters
//! the feature and the time the rear leaves it, the largest tension reached (where a capsule
//! would break) and the largest length; the shapes at the feature's start, middle and end, and
//! the revolved membrane along the path for ParaView.

use super::capsule::CapsuleInTube;
use super::spec::check_viscosity_ratio;
use super::steady::capsule_in_channel;
use super::transient::{Snapshot, TubeMotion, TubeRecord};
use super::TubeResolution;
use crate::geometry::channel::Channel;
use crate::membrane::MembraneLaw;
use crate::CapsimError;
use capsim_core::mesh::PolygonMesh;
use capsim_core::outcome::Status;
use capsim_core::rkc::IntegratorOptions;

/// The default clearance of the path's ends from the feature, beyond the capsule's radius
/// (units R): the capsule starts at rest this far upstream of the feature and the run ends
/// this far downstream of it.
pub const PATH_CLEARANCE: f64 = 2.0;

/// What the passage measured.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PassageSummary {
    /// The feature's extent `[x_a, x_b]` (units R).
    pub feature: [f64; 2],
    /// When the front reached x_a (units R/V; linear between kept states).
    pub entry_time: Option<f64>,
    /// When the rear passed x_b.
    pub exit_time: Option<f64>,
    /// The largest tension (units E_s), with its time and the centroid's position then.
    pub max_tension: [f64; 3],
    /// The largest length L/2a, with the centroid's position then.
    pub max_length: [f64; 2],
    /// The smallest and largest centroid velocities (units V).
    pub velocity_range: [f64; 2],
    /// The largest relative volume change.
    pub volume_drift: f64,
}

/// A passage: its outcome, its kept states, what it measured, the final nodes (x, r).
#[derive(Debug, Clone)]
pub struct Passage {
    /// Passed, or unfinished (t_max) or failed.
    pub status: Status,
    /// Why, in words.
    pub reason: String,
    /// The kept states.
    pub history: Vec<TubeRecord>,
    /// What it measured.
    pub summary: PassageSummary,
    /// The final nodes' axial positions.
    pub x: Vec<f64>,
    /// Their radial positions.
    pub r: Vec<f64>,
    /// The wall's nodes (x, r), inlet to outlet.
    pub wall: Vec<[f64; 2]>,
    /// The inlet's and the outlet's x (units R).
    pub sections: [f64; 2],
    /// The shapes as the centroid passed the feature's start, its middle and its end (the
    /// first state at or past each).
    pub snapshots: Vec<Snapshot>,
    /// The revolved membrane at [`PASSAGE_FRAMES`] + 1 evenly spaced centroid positions along
    /// the path (the first state at or past each) with its time, and the revolved wall: the
    /// passage for ParaView.
    pub surfaces: (Vec<(f64, PolygonMesh)>, PolygonMesh),
}

/// Intervals of the path between the frames of a passage.
pub const PASSAGE_FRAMES: usize = 40;

/// Points per ring of a passage's revolved surfaces.
const FRAME_AZIMUTHS: usize = 48;

/// The default path of the centroid through `channel` for a capsule of rest radius `a`:
/// [`PATH_CLEARANCE`] + a upstream of its feature to as far downstream.
pub fn default_path(channel: &dyn Channel, a: f64) -> (f64, f64) {
    let (xa, xb) = channel.feature();
    (xa - a - PATH_CLEARANCE, xb + a + PATH_CLEARANCE)
}

/// The capsule of `capsule` = (a/R, law, Ca, nodes) with the inner fluid's viscosity ratio
/// `lambda` carried through `channel` along `path` (the centroid's start, at rest, and end),
/// integrated with `options` (its `t_max` the limit); `progress` sees each kept state.
pub fn pass_through(
    channel: &dyn Channel,
    (capsule, lambda): ((f64, Box<dyn MembraneLaw>, f64, usize), f64),
    path: (f64, f64),
    (resolution, options): (&TubeResolution, &IntegratorOptions),
    progress: &mut dyn FnMut(&TubeRecord),
) -> Result<Passage, CapsimError> {
    if !(path.0.is_finite() && path.1.is_finite() && path.0 < path.1) {
        return Err(CapsimError::invalid(
            "path",
            format!("[{}, {}]", path.0, path.1),
            "a start upstream of the end",
        ));
    }
    check_viscosity_ratio(lambda)?;
    let (mut problem, x, r) = capsule_in_channel(channel, capsule, path, resolution)?;
    problem.set_viscosity_ratio(lambda);
    let mut motion = TubeMotion::through(&problem, path.1, options.t_max);
    motion.progress = Some(Box::new(|s: &TubeRecord| progress(s)));
    let (xa, xb) = channel.feature();
    motion.snapshots_at = vec![xa, 0.5 * (xa + xb), xb];
    let step = (path.1 - path.0) / PASSAGE_FRAMES as f64;
    motion.frames_at = (0..=PASSAGE_FRAMES)
        .map(|k| path.0 + step * k as f64)
        .collect();
    let end = motion.run(x.iter().chain(&r).copied().collect(), options);
    let wall = problem
        .outer
        .wall
        .nodes()
        .iter()
        .map(|n| [n.x, n.r])
        .collect();
    let sections = [problem.outer.inlet[0], problem.outer.outlet[0]];
    let n = x.len();
    let history = std::mem::take(&mut motion.history);
    let snapshots = std::mem::take(&mut motion.snapshots);
    let frames = std::mem::take(&mut motion.frames);
    drop(motion);
    let meshes = frames
        .iter()
        .map(|f| {
            let state = problem.membrane_state(&f.x, &f.r);
            let mesh = problem.membrane_mesh((&f.x, &f.r), &state, FRAME_AZIMUTHS);
            (f.time, mesh)
        })
        .collect();
    let summary = summarise(&problem, &history, channel.feature());
    Ok(Passage {
        status: end.stop.status,
        reason: end.stop.reason,
        summary,
        x: end.y[..n].to_vec(),
        r: end.y[n..].to_vec(),
        history,
        wall,
        sections,
        snapshots,
        surfaces: (meshes, problem.wall_mesh(FRAME_AZIMUTHS)),
    })
}

/// The summary of the kept states `h` of a passage through the feature `(x_a, x_b)`.
fn summarise(problem: &CapsuleInTube, h: &[TubeRecord], (xa, xb): (f64, f64)) -> PassageSummary {
    let crossing = |value: &dyn Fn(&TubeRecord) -> f64, level: f64| {
        h.windows(2).find_map(|w| {
            let (v0, v1) = (value(&w[0]) - level, value(&w[1]) - level);
            (v0 < 0.0 && v1 >= 0.0).then(|| w[0].time + (w[1].time - w[0].time) * v0 / (v0 - v1))
        })
    };
    let by = |f: fn(&TubeRecord) -> f64| {
        h.iter()
            .copied()
            .max_by(|a, b| f(a).total_cmp(&f(b)))
            .unwrap_or(h[0])
    };
    let tension = by(|s| s.max_tension);
    let length = by(|s| s.length);
    let (slow, fast) = h
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.velocity), hi.max(s.velocity))
        });
    let v0 = problem.reference_volume();
    PassageSummary {
        feature: [xa, xb],
        entry_time: crossing(&|s| s.front, xa),
        exit_time: crossing(&|s| s.rear, xb),
        max_tension: [tension.max_tension, tension.time, tension.centroid],
        max_length: [length.length, length.centroid],
        velocity_range: [slow, fast],
        volume_drift: h
            .iter()
            .map(|s| (s.volume / v0 - 1.0).abs())
            .fold(0.0, f64::max),
    }
}
