//! Time stepping of the material points from the reference shape, by capsim's
//! Runge–Kutta–Chebyshev method (explicit, its stages chosen for the membrane's stiffness),
//! with the RKC error estimate controlling the step, to a steady shape — at rest in an
//! extensional flow, tank-treading in shear: in both the normal velocity vanishes — or to
//! burst.

use crate::capsule::{Problem, Velocity};
use crate::geometry::surface::Surface;
use crate::geometry::vector::{dot, norm, Vec3};
use crate::observables::EquivalentEllipsoid;
use capsim_core::budget::Deadline;
pub use capsim_core::outcome::Status;
use capsim_core::rkc::{integrate, Evolution, IntegratorOptions, Stop};

/// Options of a 3D run (defaults in [`TransientOptions::default`]).
#[derive(Debug, Clone, Copy)]
pub struct TransientOptions {
    /// Final time, units 1/G (default 30).
    pub t_max: f64,
    /// Steady when the largest normal speed |v·n| falls below this, units Gd (default 1e-5).
    pub tol: f64,
    /// Also steady when, over the last `window` of time, the equivalent ellipsoid's D₁₂, its
    /// inclination θ/π and its semi-axes each vary by less than this (default 1e-5): a
    /// tank-treading capsule keeps a small normal speed from its discretisation, which turns
    /// with the material.
    pub shape_tol: f64,
    /// The time window of `shape_tol`, units 1/G (default 2).
    pub window: f64,
    /// Burst when the largest principal stretch exceeds this (default 4).
    pub burst_stretch: f64,
    /// Absolute local error tolerance of a step, units d (default 1e-8; the volume drift it
    /// gives: docs/defaults.md).
    pub atol: f64,
    /// The run fails when |V − V₀|/V₀ exceeds this, or the volume removed by the correction
    /// does ([`HistoryPoint::removed_volume`]; default 1e-3).
    pub max_volume_drift: f64,
    /// Most accepted steps (default 200 000).
    pub max_steps: usize,
    /// Wall-clock limit and interrupts.
    pub deadline: Deadline,
    /// Keep the surface every this much time (units 1/G) in [`TransientResult::frames`].
    pub frame_interval: Option<f64>,
    /// Remove the velocity's discretisation flux from the rate
    /// ([`Problem::volume_preserving_rate`], default true): the volume is then conserved to
    /// the time integration's accuracy instead of drifting with the truncation of the
    /// velocity to degree p.
    pub volume_correction: bool,
    /// Declare a steady state only after the tracer has made one full turn about the
    /// vorticity axis (default false), so that [`TransientResult::tank_treading_period`] is measured
    /// for a capsule that settles before one turn. A flow without rotation never turns it:
    /// leave this off there.
    pub full_turn: bool,
}

impl Default for TransientOptions {
    fn default() -> Self {
        TransientOptions {
            t_max: 30.0,
            tol: 1e-5,
            shape_tol: 1e-5,
            window: 2.0,
            burst_stretch: 4.0,
            atol: 1e-8,
            max_volume_drift: 1e-3,
            max_steps: 200_000,
            deadline: Deadline::none(),
            frame_interval: None,
            volume_correction: true,
            full_turn: false,
        }
    }
}

/// One line of the history.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HistoryPoint {
    /// Time, units 1/G.
    pub t: f64,
    /// Taylor's D₁₂ of the equivalent ellipsoid in the x–y plane.
    pub deformation: f64,
    /// Inclination of its major axis to x, radians.
    pub inclination: f64,
    /// The equivalent ellipsoid's semi-axes, largest first.
    pub semi_axes: [f64; 3],
    /// The largest principal tension at the material points (units E_s).
    pub max_tension: f64,
    /// Where it acts.
    pub max_tension_at: Vec3,
    /// The smallest principal tension (negative: the membrane is compressed there, where a
    /// membrane without bending stiffness wrinkles).
    pub min_tension: f64,
    /// The largest principal stretch.
    pub max_stretch: f64,
    /// Relative area change A/A₀ − 1.
    pub area_change: f64,
    /// Relative volume change V/V₀ − 1.
    pub volume_drift: f64,
    /// The volume the correction removed so far, relative to V₀ (`∫ c A dt / V₀`, c the
    /// discretisation's flux per area that [`Problem::volume_preserving_rate`] takes out):
    /// what the drift would have been without it, the resolution's measure (0 without the
    /// correction). The run fails when it passes `max_volume_drift` as the drift would have.
    pub removed_volume: f64,
    /// Largest |v·n| (the shape's speed), units Gd.
    pub normal_speed: f64,
    /// Largest |v|, units Gd.
    pub speed: f64,
    /// Angle in the x–y plane of the material point labelled (θ, φ) = (π/2, 0), unwrapped
    /// (its turns measure the tank-treading).
    pub tracer_angle: f64,
}

/// Below this D₁₂ the shape is round to the accuracy of its second moments: its inclination
/// is undefined (reported as none).
pub const ROUND_DEFORMATION: f64 = 1e-9;

impl HistoryPoint {
    /// θ/π, the inclination of the major axis over π; None for a round shape (D₁₂ below
    /// [`ROUND_DEFORMATION`]), whose inclination is undefined.
    pub fn inclination_over_pi(&self) -> Option<f64> {
        (self.deformation >= ROUND_DEFORMATION).then(|| self.inclination / std::f64::consts::PI)
    }
}

/// The outcome of a run.
#[derive(Debug, Clone)]
pub struct TransientResult {
    /// Steady, burst, unfinished (t_max) or failed.
    pub status: Status,
    /// Why it stopped.
    pub reason: String,
    /// The final surface.
    pub surface: Surface,
    /// One point per accepted step (and the start).
    pub history: Vec<HistoryPoint>,
    /// Accepted and rejected steps, velocity evaluations.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Velocity evaluations.
    pub evaluations: usize,
    /// The surfaces at the frame times `(t, surface)`.
    pub frames: Vec<(f64, Surface)>,
    /// The spread of D₁₂, θ/π and the semi-axes over the stopping rule's last window
    /// ([`shape_spread`]; the window stretched to the tracer's last turn with `full_turn`),
    /// when the run covered it: the error bar of the final shape from its remaining motion.
    /// Above `shape_tol` when the run ended unfinished with the shape still breathing.
    pub shape_spread: Option<f64>,
}

impl TransientResult {
    /// The tank-treading period: the time of the tracer's last full turn, if it made one. The
    /// time at which the tracer's unwrapped angle was one turn short of its last value is the
    /// cubic through the four history points around that crossing, as a function of the
    /// angle (the angle advances monotonically; linear interpolation between the accepted
    /// steps erred by 5e-4 of the period at the default tolerances).
    pub fn tank_treading_period(&self) -> Option<f64> {
        last_turn(&self.history)
    }
}

/// [`TransientResult::tank_treading_period`] of a history.
pub fn last_turn(h: &[HistoryPoint]) -> Option<f64> {
    let last = h.last()?;
    let turned = last.tracer_angle - h[0].tracer_angle;
    if turned.abs() < 2.0 * std::f64::consts::PI {
        return None;
    }
    let back = last.tracer_angle - 2.0 * std::f64::consts::PI * turned.signum();
    let k = (0..h.len() - 1)
        .rev()
        .find(|&k| (h[k].tracer_angle - back) * (h[k + 1].tracer_angle - back) <= 0.0)?;
    let first = k.saturating_sub(1).min(h.len().saturating_sub(4));
    let points = &h[first..(first + 4).min(h.len())];
    let crossing = if points.len() == 4 {
        inverse_cubic(points, back)
    } else {
        None
    };
    let crossing = crossing.unwrap_or_else(|| {
        let (a, b) = (&h[k], &h[k + 1]);
        let f = (back - a.tracer_angle) / (b.tracer_angle - a.tracer_angle);
        a.t + f * (b.t - a.t)
    });
    Some(last.t - crossing)
}

/// The time at which the tracer's angle is `angle`, by the Lagrange cubic of t in the angle
/// through four history points (None when two of their angles coincide).
fn inverse_cubic(points: &[HistoryPoint], angle: f64) -> Option<f64> {
    let mut t = 0.0;
    for (j, pj) in points.iter().enumerate() {
        let mut basis = 1.0;
        for (m, pm) in points.iter().enumerate().filter(|&(m, _)| m != j) {
            let gap = pj.tracer_angle - pm.tracer_angle;
            if gap == 0.0 || m == j {
                return None;
            }
            basis *= (angle - pm.tracer_angle) / gap;
        }
        t += pj.t * basis;
    }
    t.is_finite().then_some(t)
}

/// The observables of a surface with its velocity.
fn observe(
    capsule: &Problem,
    surface: &Surface,
    v: &Velocity,
    t: f64,
    reference: (f64, f64),
    previous_angle: f64,
) -> HistoryPoint {
    let geometry = surface.geometry(capsule.transform());
    let ellipsoid = EquivalentEllipsoid::of(&geometry);
    let plane = ellipsoid.shear_plane();
    let (mut max_tension, mut max_tension_at, mut max_stretch) =
        (f64::NEG_INFINITY, [0.0; 3], 0.0f64);
    let mut normal_speed = 0.0f64;
    let mut min_tension = f64::INFINITY;
    let mut speed = 0.0f64;
    for (k, point) in geometry.points.iter().enumerate() {
        let (t1, t2) = v.membrane.tensions[k];
        min_tension = min_tension.min(t1.min(t2));
        if t1 > max_tension {
            max_tension = t1;
            max_tension_at = point.position;
        }
        max_stretch = max_stretch.max(v.membrane.stretches[k].0);
        normal_speed = normal_speed.max(dot(v.velocity[k], point.normal).abs());
        speed = speed.max(norm(v.velocity[k]));
    }
    let tracer = [0, 1, 2].map(|c| surface.position[c].evaluate(std::f64::consts::FRAC_PI_2, 0.0));
    let mut angle = tracer[1].atan2(tracer[0]);
    let turn = 2.0 * std::f64::consts::PI;
    angle += turn * ((previous_angle - angle) / turn).round();
    HistoryPoint {
        t,
        deformation: plane.deformation,
        inclination: plane.inclination,
        semi_axes: ellipsoid.semi_axes(),
        max_tension,
        max_tension_at,
        min_tension,
        max_stretch,
        area_change: geometry.area() / reference.1 - 1.0,
        volume_drift: ellipsoid.volume / reference.0 - 1.0,
        removed_volume: 0.0,
        normal_speed,
        speed,
        tracer_angle: angle,
    }
}

/// The observables of `surface` at time `t` (the history's line of a state computed
/// elsewhere, e.g. by Newton's method); the tracer angle in (−π, π].
pub fn observe_state(capsule: &Problem, surface: &Surface, t: f64) -> HistoryPoint {
    let reference_geometry = capsule.reference().geometry(capsule.transform());
    let reference = (reference_geometry.volume(), reference_geometry.area());
    observe(
        capsule,
        surface,
        &capsule.velocity(surface),
        t,
        reference,
        0.0,
    )
}

/// Runs the capsule from its reference shape; `progress` sees every accepted step.
pub fn run_transient(
    capsule: &Problem,
    options: &TransientOptions,
    progress: &mut dyn FnMut(&HistoryPoint),
) -> TransientResult {
    let reference_geometry = capsule.reference().geometry(capsule.transform());
    let start = capsule.start();
    let y0 = start.to_vector();
    let mut evolution = Run {
        capsule,
        options,
        reference: (reference_geometry.volume(), reference_geometry.area()),
        history: Vec::new(),
        removed: 0.0,
        last_flux: 0.0,
        frames: vec![(0.0, start.clone())],
        next_frame: options.frame_interval,
        surface: start,
        progress,
    };
    let integrator = IntegratorOptions {
        t_max: options.t_max,
        atol: options.atol,
        rtol: 0.0,
        max_steps: options.max_steps,
        initial_step: 1e-3 * capsule.capillary_number().min(1.0),
        deadline: options.deadline,
    };
    let end = integrate(&mut evolution, y0, &integrator);
    let (t, surface) = (end.t, evolution.surface);
    let mut frames = evolution.frames;
    if frames.last().is_none_or(|(ft, _)| *ft < t) && options.frame_interval.is_some() {
        frames.push((t, surface.clone()));
    }
    let history = evolution.history;
    let shape_spread = shape_spread(&history, spread_window(&history, options).1);
    TransientResult {
        status: end.stop.status,
        reason: end.stop.reason,
        surface,
        history,
        steps: end.statistics.steps,
        rejected: end.statistics.rejected,
        evaluations: end.statistics.evaluations,
        frames,
        shape_spread,
    }
}

/// A run as the engine's integrator sees it: the material points' rate (with the volume
/// correction), the history with the volume the correction removed, the frames.
struct Run<'a> {
    capsule: &'a Problem,
    options: &'a TransientOptions,
    /// Volume and area of the reference shape.
    reference: (f64, f64),
    history: Vec<HistoryPoint>,
    /// The volume removed by the correction so far, relative to the reference's.
    removed: f64,
    /// The flux per area removed at the last kept state.
    last_flux: f64,
    frames: Vec<(f64, Surface)>,
    next_frame: Option<f64>,
    /// The last kept surface.
    surface: Surface,
    progress: &'a mut dyn FnMut(&HistoryPoint),
}

/// What one evaluation yields besides the rate: the velocity with the membrane's state, and
/// the flux per area that the volume correction removed.
struct Sample {
    velocity: Velocity,
    flux: f64,
}

impl Evolution for Run<'_> {
    type Sample = Sample;

    fn rate(&self, y: &[f64]) -> (Vec<f64>, Sample) {
        let surface = Surface::from_vector(self.capsule.transform().degree(), y);
        let (dx, velocity, flux) = if self.options.volume_correction {
            self.capsule.volume_preserving_rate(&surface)
        } else {
            let (dx, v) = self.capsule.rate(&surface);
            (dx, v, 0.0)
        };
        (dx.to_vector(), Sample { velocity, flux })
    }

    fn stop(&self, _t: f64, _y: &[f64], _sample: &Sample) -> Option<Stop> {
        stopping(&self.history, self.options)
    }

    fn start(&mut self, _y: &[f64], sample: &Sample) {
        let point = observe(
            self.capsule,
            &self.surface,
            &sample.velocity,
            0.0,
            self.reference,
            0.0,
        );
        self.history.push(point);
        self.last_flux = sample.flux;
    }

    fn record(&mut self, t: f64, h: f64, y: &[f64], sample: &Sample) {
        let previous = *self.history.last().expect("the history has the start");
        let area = self.reference.1 * (1.0 + previous.area_change);
        self.removed += 0.5 * h * (self.last_flux + sample.flux) * area / self.reference.0;
        self.last_flux = sample.flux;
        self.surface = Surface::from_vector(self.capsule.transform().degree(), y);
        let mut point = observe(
            self.capsule,
            &self.surface,
            &sample.velocity,
            t,
            self.reference,
            previous.tracer_angle,
        );
        point.removed_volume = self.removed;
        self.history.push(point);
        (self.progress)(&point);
        if let Some(at) = self.next_frame.filter(|&at| t >= at) {
            self.frames.push((t, self.surface.clone()));
            self.next_frame = Some(at + self.options.frame_interval.unwrap_or(f64::INFINITY));
        }
    }
}

/// The largest spread over the last `window` of D₁₂, θ/π and the semi-axes, if the history
/// covers the window.
pub fn shape_spread(history: &[HistoryPoint], window: f64) -> Option<f64> {
    let last = history.last()?;
    let start = history.iter().position(|h| h.t >= last.t - window)?;
    if start == 0 && history[0].t > last.t - window || last.t < window {
        return None;
    }
    let recent = &history[start..];
    let spread = |f: &dyn Fn(&HistoryPoint) -> f64| {
        let (lo, hi) = recent
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        hi - lo
    };
    let mut worst =
        spread(&|h| h.deformation).max(spread(&|h| h.inclination / std::f64::consts::PI));
    for k in 0..3 {
        worst = worst.max(spread(&|h| h.semi_axes[k]));
    }
    Some(worst)
}

/// The stop at t_max: unfinished, with the shape's spread over the last `window` and whether
/// the normal speed grows.
fn at_t_max(history: &[HistoryPoint], window: f64, options: &TransientOptions) -> Stop {
    let point = history
        .last()
        .expect("the history starts with the reference state");
    let growing = if speed_growing(history, window) {
        format!(
            "; the max normal speed grew more than {SPEED_GROWTH}× over the last {window:.3} time units: the shape is leaving its state (a compressed membrane buckling?)"
        )
    } else {
        String::new()
    };
    let still_moving = match shape_spread(history, window) {
        Some(spread) => format!(
            "; the shape (D12, θ/π, semi-axes) still varied by {spread:.1e} over the last {window:.3} time units (shape_tol {:.1e}): the final values carry that spread",
            options.shape_tol
        ),
        None => String::new(),
    };
    Stop::new(
        Status::Unfinished,
        format!(
            "t_max = {} reached, max normal speed {:.2e}{still_moving}{growing}",
            options.t_max, point.normal_speed
        ),
    )
}

/// Factor by which the largest normal speed grows over the stopping window that forbids
/// calling the shape steady: a still shape whose normal speed grows is leaving its state (the
/// onset of buckling of a compressed membrane), not settling.
pub const SPEED_GROWTH: f64 = 2.0;

/// True when the largest normal speed at the end exceeds [`SPEED_GROWTH`] times its smallest
/// value over the last `window` time units.
fn speed_growing(history: &[HistoryPoint], window: f64) -> bool {
    let Some(last) = history.last() else {
        return false;
    };
    // From the end back over the window only: this runs after every step.
    let least = history
        .iter()
        .rev()
        .take_while(|h| h.t >= last.t - window)
        .map(|h| h.normal_speed)
        .fold(f64::INFINITY, f64::min);
    last.normal_speed > SPEED_GROWTH * least
}

/// Whether the run may stop as steady, and the window of its shape spread: with `full_turn`,
/// only once the shape has held still over a whole turn of the tracer (the window stretched to
/// the last turn), so that the period is the steady one.
fn spread_window(history: &[HistoryPoint], options: &TransientOptions) -> (bool, f64) {
    if !options.full_turn {
        return (true, options.window);
    }
    match last_turn(history) {
        Some(turn) => {
            let window = options.window.max(turn);
            let still = shape_spread(history, window).is_some_and(|s| s < options.shape_tol);
            (still, window)
        }
        None => (false, options.window),
    }
}

/// Why the run stops before the next step, if it does: a non-finite shape, the volume drift or
/// the volume removed, steady, burst or t_max (the integrator adds its budgets: steps, the
/// deadline, the stiffness).
fn stopping(history: &[HistoryPoint], options: &TransientOptions) -> Option<Stop> {
    let point = history
        .last()
        .expect("the history starts with the reference state");
    if ![point.deformation, point.normal_speed, point.volume_drift]
        .iter()
        .all(|v| v.is_finite())
    {
        return Some(Stop::new(
            Status::Failed,
            format!("non-finite shape at t = {:.4}", point.t),
        ));
    }
    if point.volume_drift.abs() > options.max_volume_drift {
        return Some(Stop::new(
            Status::Failed,
            format!(
                "volume drift {:.2e} beyond {:.1e} at t = {:.4}",
                point.volume_drift, options.max_volume_drift, point.t
            ),
        ));
    }
    if point.removed_volume.abs() > options.max_volume_drift {
        return Some(Stop::new(
            Status::Failed,
            format!(
                "the discretisation's flux removed {:.2e} of the volume, beyond {:.1e}, by t = {:.4}: the resolution is too coarse for this flow (raise the degree, --degree; in an extensional flow the steady shape by Newton–Krylov, --steady, needs no long transient)",
                point.removed_volume, options.max_volume_drift, point.t
            ),
        ));
    }
    let (may_stop, window) = spread_window(history, options);
    if may_stop && point.normal_speed < options.tol {
        return Some(Stop::new(
            Status::Steady,
            format!(
                "max normal speed {:.2e} below tol {:.1e}",
                point.normal_speed, options.tol
            ),
        ));
    }
    if let Some(spread) = shape_spread(history, window)
        .filter(|&s| may_stop && s < options.shape_tol && !speed_growing(history, window))
    {
        return Some(Stop::new(
            Status::Steady,
            format!("the shape (D12, θ/π, semi-axes) varied by {spread:.1e} < shape_tol {:.1e} over the last {window:.3} time units", options.shape_tol),
        ));
    }
    if point.max_stretch > options.burst_stretch {
        return Some(Stop::new(
            Status::Burst,
            format!(
                "max stretch {:.3} beyond {:.3} at t = {:.4}",
                point.max_stretch, options.burst_stretch, point.t
            ),
        ));
    }
    if point.t >= options.t_max {
        return Some(at_t_max(history, window, options));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A history of a still shape whose normal speed follows `speed(t)`.
    fn history(speed: impl Fn(f64) -> f64) -> Vec<HistoryPoint> {
        (0..=40)
            .map(|k| {
                let t = 0.1 * k as f64;
                HistoryPoint {
                    t,
                    deformation: 0.1,
                    inclination: 0.7,
                    semi_axes: [1.1, 1.0, 0.9],
                    max_tension: 0.05,
                    max_tension_at: [1.0, 0.0, 0.0],
                    min_tension: -0.03,
                    max_stretch: 1.1,
                    area_change: 0.0,
                    volume_drift: 0.0,
                    removed_volume: 0.0,
                    normal_speed: speed(t),
                    speed: 0.1,
                    tracer_angle: 0.0,
                }
            })
            .collect()
    }

    #[test]
    fn a_still_shape_whose_normal_speed_grows_is_not_steady() {
        let options = TransientOptions {
            t_max: 100.0,
            ..TransientOptions::default()
        };
        // Growing threefold over the window: the onset of buckling, the run goes on.
        let growing = history(|t| 1e-4 * (0.55 * t).exp());
        assert!(speed_growing(&growing, options.window));
        assert!(stopping(&growing, &options).is_none());
        // Constant: the still shape is steady.
        let settled = history(|_| 1e-4);
        assert!(!speed_growing(&settled, options.window));
        let stop = stopping(&settled, &options).expect("steady");
        assert_eq!(stop.status, Status::Steady);
    }
}
