//! A capsule's motion from rest in a channel (at the problem's viscosity ratio λ), by the
//! engine's adaptive RKC integrator, in one of two frames:
//! - the frame moving with its centroid, in a straight tube ([`TubeMotion::new`]): the nodes
//!   move at `u − U_c e_x`, U_c the centroid's velocity; the run is steady when no node moves
//!   faster than a tolerance in that frame;
//! - the channel's frame, through a constriction, a pore or a wall profile
//!   ([`TubeMotion::through`]): the nodes move at u, and the run has passed when the centroid
//!   reaches the end of its path.
//!
//! Each kept state records the centroid's position and velocity, the length L/2a, the largest
//! tension and the extra pressure drop Δp⁺ = p_in − p_in⁰ (p_in⁰ the particle-free channel's
//! inlet pressure at the same flow rate; units μV/R).

use super::capsule::CapsuleInTube;
use capsim_core::outcome::Status;
use capsim_core::rkc::{integrate, Evolution, Integration, IntegratorOptions, Stop};

/// One kept state of the motion.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TubeRecord {
    /// Time (units R/V).
    pub time: f64,
    /// The centroid's velocity U_c (units V).
    pub velocity: f64,
    /// The fastest node in the run's frame.
    pub speed: f64,
    /// Enclosed volume.
    pub volume: f64,
    /// The centroid's axial position (units R; in the moving frame, near 0).
    pub centroid: f64,
    /// The axial extent's downstream end (units R).
    pub front: f64,
    /// Its upstream end.
    pub rear: f64,
    /// The length L/2a.
    pub length: f64,
    /// The largest tension, meridional or azimuthal (units E_s).
    pub max_tension: f64,
    /// Δp⁺ R/μV from the end pressures.
    pub extra_pressure_drop: f64,
}

/// What one evaluation yields.
#[derive(Debug, Clone, Copy)]
pub struct MotionSample {
    velocity: f64,
    speed: f64,
    positive: bool,
    inlet_pressure: f64,
    max_tension: f64,
}

/// The frame of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Frame {
    /// Moving with the centroid; steady below this node speed.
    Capsule(f64),
    /// The channel's; passed when the centroid reaches this position.
    Channel(f64),
}

/// What sees each kept state of a motion.
pub type Progress<'a> = Box<dyn FnMut(&TubeRecord) + 'a>;

/// The capsule's motion as an [`Evolution`] of its nodes `(x_j, r_j)`.
pub struct TubeMotion<'a> {
    problem: &'a CapsuleInTube,
    /// The frame and its stopping rule.
    pub frame: Frame,
    /// Final time.
    pub t_max: f64,
    /// The kept states.
    pub history: Vec<TubeRecord>,
    /// The particle-free channel's inlet pressure at the unit flow.
    free_pressure: f64,
    /// Sees each kept state.
    pub progress: Option<Progress<'a>>,
    /// Centroid positions, increasing, at which the shape is kept as it passes them.
    pub snapshots_at: Vec<f64>,
    /// The shapes kept: the centroid's position and time, and the nodes (x, r).
    pub snapshots: Vec<Snapshot>,
    /// Centroid positions, increasing, at which the shape is kept as a frame of the motion.
    pub frames_at: Vec<f64>,
    /// The frames kept.
    pub frames: Vec<Snapshot>,
}

/// A shape kept along a motion.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Snapshot {
    /// Time (units R/V).
    pub time: f64,
    /// The centroid's axial position (units R).
    pub centroid: f64,
    /// The nodes' axial positions.
    pub x: Vec<f64>,
    /// Their radial positions.
    pub r: Vec<f64>,
}

impl<'a> TubeMotion<'a> {
    /// The motion of `problem`'s capsule in a straight tube, in the frame moving with it,
    /// steady below `steady_speed`, to `t_max`.
    pub fn new(problem: &'a CapsuleInTube, steady_speed: f64, t_max: f64) -> Self {
        TubeMotion::in_frame(problem, Frame::Capsule(steady_speed), t_max)
    }

    /// The motion of `problem`'s capsule in the channel's frame until its centroid reaches
    /// `end` (units R), or `t_max`.
    pub fn through(problem: &'a CapsuleInTube, end: f64, t_max: f64) -> Self {
        TubeMotion::in_frame(problem, Frame::Channel(end), t_max)
    }

    fn in_frame(problem: &'a CapsuleInTube, frame: Frame, t_max: f64) -> Self {
        TubeMotion {
            problem,
            frame,
            t_max,
            history: Vec::new(),
            free_pressure: problem.particle_free(&[], &[]).0,
            progress: None,
            snapshots_at: Vec::new(),
            snapshots: Vec::new(),
            frames_at: Vec::new(),
            frames: Vec::new(),
        }
    }

    fn keep(&mut self, t: f64, y: &[f64], s: &MotionSample) {
        let n = y.len() / 2;
        let (x, r) = (&y[..n], &y[n..]);
        let m = self.problem.measures(x, r);
        let (rear, front) = self.problem.axial_extent(x, r);
        let a = self.problem.rest_radius();
        let record = TubeRecord {
            time: t,
            velocity: s.velocity,
            speed: s.speed,
            volume: m.volume,
            centroid: m.centroid,
            front,
            rear,
            length: (front - rear) / (2.0 * a),
            max_tension: s.max_tension,
            extra_pressure_drop: s.inlet_pressure - self.free_pressure,
        };
        if let Some(progress) = self.progress.as_mut() {
            progress(&record);
        }
        let shape = || Snapshot {
            time: t,
            centroid: record.centroid,
            x: x.to_vec(),
            r: r.to_vec(),
        };
        if due(&self.snapshots_at, self.snapshots.len(), record.centroid) {
            self.snapshots.push(shape());
        }
        if due(&self.frames_at, self.frames.len(), record.centroid) {
            self.frames.push(shape());
        }
        self.history.push(record);
    }

    /// Integrates from the nodes `y0 = (x, r)`.
    pub fn run(&mut self, y0: Vec<f64>, options: &IntegratorOptions) -> Integration {
        integrate(self, y0, options)
    }

    /// The centroid of the nodes y.
    fn centroid(&self, y: &[f64]) -> f64 {
        let n = y.len() / 2;
        self.problem.measures(&y[..n], &y[n..]).centroid
    }
}

/// True when the next position of `at` after `kept` shapes is reached by the centroid.
fn due(at: &[f64], kept: usize, centroid: f64) -> bool {
    at.get(kept).is_some_and(|&p| centroid >= p)
}

impl Evolution for TubeMotion<'_> {
    type Sample = MotionSample;

    fn rate(&self, y: &[f64]) -> (Vec<f64>, MotionSample) {
        let n = y.len() / 2;
        let (x, r) = (&y[..n], &y[n..]);
        let positive = r.iter().all(|&v| v > 0.0);
        if !positive {
            let sample = MotionSample {
                velocity: f64::NAN,
                speed: f64::NAN,
                positive,
                inlet_pressure: f64::NAN,
                max_tension: f64::NAN,
            };
            return (vec![f64::NAN; y.len()], sample);
        }
        let flow = self.problem.velocity(x, r, 1.0);
        let uc = self.problem.centroid_velocity(x, r, &flow.velocity);
        let shift = match self.frame {
            Frame::Capsule(_) => uc,
            Frame::Channel(_) => 0.0,
        };
        let mut f = vec![0.0; 2 * n];
        let mut speed = 0.0f64;
        for j in 0..n {
            f[j] = flow.velocity[j][0] - shift;
            f[n + j] = flow.velocity[j][1];
            speed = speed.max(f[j].hypot(f[n + j]));
        }
        let membrane = &flow.membrane;
        let max_tension = membrane
            .tension_s
            .iter()
            .chain(&membrane.tension_phi)
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let sample = MotionSample {
            velocity: uc,
            speed,
            positive,
            inlet_pressure: flow.inlet_pressure,
            max_tension,
        };
        (f, sample)
    }

    fn stop(&self, t: f64, y: &[f64], s: &MotionSample) -> Option<Stop> {
        if !s.positive {
            return Some(Stop::failed(format!(
                "a node reached the axis at t = {t:.4}"
            )));
        }
        if !s.speed.is_finite() {
            return Some(Stop::failed(format!(
                "the membrane's velocity is not finite at t = {t:.4} (a degenerate shape, or \
                 the double layer's coupled solve at λ = {} did not converge)",
                self.problem.viscosity_ratio()
            )));
        }
        match self.frame {
            Frame::Capsule(steady) if s.speed < steady => {
                return Some(Stop::new(
                    Status::Steady,
                    format!("no node faster than {steady:.1e} in the moving frame"),
                ))
            }
            Frame::Channel(end) if self.centroid(y) >= end => {
                return Some(Stop::new(
                    Status::Passed,
                    format!("the centroid reached x = {end} R at t = {t:.4}"),
                ))
            }
            _ => {}
        }
        (t >= self.t_max).then(|| {
            Stop::new(
                Status::Unfinished,
                format!(
                    "t_max = {} reached, fastest node {:.2e}",
                    self.t_max, s.speed
                ),
            )
        })
    }

    fn start(&mut self, y: &[f64], s: &MotionSample) {
        self.keep(0.0, y, s);
    }

    fn record(&mut self, t: f64, _h: f64, y: &[f64], s: &MotionSample) {
        self.keep(t, y, s);
    }
}
