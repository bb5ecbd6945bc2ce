//! Transient response to the sudden start of the flow (the paper's §4 procedure), with an
//! adaptive embedded Runge–Kutta scheme instead of explicit Euler.
//!
//! Capsule nodes are material points: `dx_j/dt = v(x_j)`. Drop nodes move with the normal
//! velocity, `dx_j/dt = (v·n) n`, and are redistributed along the meridian after every accepted
//! step.
//!
//! The problem is stiff (the membrane modes of wavenumber k relax at a rate ≈ k/(4Ω), whence
//! the paper's explicit bound Δt < Ω Δs) with an essentially real spectrum (single layer ∘
//! elastic stiffness). It is integrated with the second-order Runge–Kutta–Chebyshev method
//! (RKC, Sommeijer, Shampine & Verwer 1998, *J. Comput. Appl. Math.* 88, 315–326), whose
//! s-stage stability interval grows like 0.65 s²: the number of stages follows the spectral
//! radius, estimated by a nonlinear power iteration, and the step follows the local error
//! estimate. An error-controlled scheme without this knowledge parks a stiff mode at the edge
//! of stability near the steady state (the speed then never falls below ~1e-5); RKC does not.

use crate::geometry::meridian::Meridian;
use crate::geometry::redistribute::redistribute;
use crate::observables::{deformation, equator_tension, max_stretch, volume_drift};
use crate::problem::Problem;
use crate::solve::budget::Deadline;
use crate::solve::wrinkles::{PositionFilter, Roughness};
use capsim_core::rkc::{integrate, Evolution, IntegratorOptions, Stop};

pub use capsim_core::outcome::Status;

/// Settings of a transient run.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TransientOptions {
    /// Final time (units 1/G).
    pub t_max: f64,
    /// Steady when max |v| (capsule) or max |v·n| (drop) is below this (units Gd).
    pub tol: f64,
    /// Burst when max λ_s (capsule) or a/A (drop) exceeds this.
    pub burst_stretch: f64,
    /// Relative local error tolerance of the integrator.
    pub rtol: f64,
    /// Absolute local error tolerance of the integrator (units d).
    pub atol: f64,
    /// Most accepted time steps (default [`MAX_STEPS`]); the run fails with its reason beyond.
    pub max_steps: usize,
    /// The run fails when the relative volume change |V − V₀|/V₀ exceeds this (default
    /// [`MAX_VOLUME_DRIFT`]).
    pub max_volume_drift: f64,
    /// The run fails as wrinkled when the positions' [`HistoryPoint::roughness`] exceeds this
    /// (or ten times its start's) while the spectrum has turned up
    /// ([`HistoryPoint::roughness_ratio`] above [`WRINKLED_RATIO`]; default [`MAX_ROUGHNESS`]).
    #[cfg_attr(feature = "serde", serde(default = "default_max_roughness"))]
    pub max_roughness: f64,
    /// Wall-clock limit, checked every step (default none).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub deadline: Deadline,
    /// Keep the shape every this much time (units 1/G) in [`TransientResult::frames`]: the
    /// start, the first accepted step past each multiple, and the end (default none).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub frame_interval: Option<f64>,
    /// Spectral filter of the node positions after every accepted step (capsules; see
    /// [`SpectralFilter`]); default [`SpectralFilter::Auto`].
    #[cfg_attr(feature = "serde", serde(default))]
    pub spectral_filter: SpectralFilter,
}

#[cfg(feature = "serde")]
fn default_max_roughness() -> f64 {
    MAX_ROUGHNESS
}

/// The regularisation of a transient at fine resolution. A membrane without bending stiffness
/// wrinkles under compression at a rate growing with the wavenumber (see [`MAX_VOLUME_DRIFT`]).
/// The filter damps the modes η = k/M of the positions' trigonometric series above a cut η_c by
/// exp(−36 ((η − η_c)/(1 − η_c))²) (to round-off at the last mode) after every accepted step,
/// so that the unresolved modes stay at round-off. It is not physics: it removes what a
/// bending modulus would (the well-posed problem), at wavenumbers the resolution does not
/// claim to resolve. Its measurements: docs/defaults.md.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum SpectralFilter {
    /// The filter that keeps the first [`FILTER_KEPT_MODES`] modes whole, from
    /// [`FILTER_FROM_NODES`] nodes on (none below, where the wrinkles stay below the
    /// resolution's accuracy): the cut η_c = 32/M is a fixed wavenumber, as a bending modulus
    /// would damp the waves below a fixed length whatever the resolution, so that the runs
    /// converge in N to one regularised problem (docs/defaults.md: a fixed fraction of the
    /// modes lets the wrinkles in at N = 128).
    #[default]
    Auto,
    /// No filter.
    Off,
    /// The filter with this cut η_c in (0, 1).
    Cut(f64),
}

/// The modes that [`SpectralFilter::Auto`] keeps whole: the upper half at N = 64.
pub const FILTER_KEPT_MODES: usize = 32;
/// The resolution from which [`SpectralFilter::Auto`] filters.
pub const FILTER_FROM_NODES: usize = 64;

impl SpectralFilter {
    /// The cut applied at `nodes` material points, if any.
    pub fn cut_at(self, nodes: usize) -> Option<f64> {
        match self {
            SpectralFilter::Auto => {
                (nodes >= FILTER_FROM_NODES).then(|| FILTER_KEPT_MODES as f64 / nodes as f64)
            }
            SpectralFilter::Off => None,
            SpectralFilter::Cut(c) => Some(c),
        }
    }

    /// Parses `auto`, `off` or a cut in (0, 1).
    pub fn parse(text: &str) -> Result<Self, crate::error::CapsimError> {
        match text.trim() {
            "auto" => Ok(SpectralFilter::Auto),
            "off" => Ok(SpectralFilter::Off),
            other => match other.parse::<f64>() {
                Ok(c) if c > 0.0 && c < 1.0 => Ok(SpectralFilter::Cut(c)),
                _ => Err(crate::error::CapsimError::invalid(
                    "spectral_filter",
                    other,
                    "auto, off, or a cut η_c in (0, 1) (the fraction of modes kept whole)",
                )),
            },
        }
    }
}

/// Default budget of accepted time steps: the default problems take a few hundred; a run that
/// needs more is too stiff for explicit stepping at this resolution and Ω.
pub const MAX_STEPS: usize = 100_000;

/// Default limit of the relative volume drift |V − V₀|/V₀ of a transient. The boundary velocity
/// has zero flux, so volume changes only through the discretisation and the time integration;
/// beyond the limit the usual cause is wrinkling: a membrane without bending stiffness under
/// compression (σ < 0) is unstable to short waves, the normal displacement of wavenumber k
/// growing at the rate `|σ| k / (4Ω)` (a planar membrane between two fluids of equal
/// viscosity). The roughness ([`MAX_ROUGHNESS`]) flags them earlier, and [`SpectralFilter`]
/// keeps them out. The drifts measured and the wrinkles' growth: docs/defaults.md.
pub const MAX_VOLUME_DRIFT: f64 = 5e-3;

/// Default limit of [`HistoryPoint::roughness`], the amplitude of the upper half of the
/// positions' spectrum, in units of the length scale; the run fails as wrinkled beyond it (or
/// beyond ten times the start's, for the C¹ shapes) only where the spectrum has turned up
/// ([`HistoryPoint::roughness_ratio`] > [`WRINKLED_RATIO`]). The roughness of smooth, C¹ and
/// wrinkled runs, against which the limit was set: docs/defaults.md.
pub const MAX_ROUGHNESS: f64 = 1e-6;

/// The [`HistoryPoint::roughness_ratio`] above which the spectrum has turned up: wrinkles spread
/// over the compressed region, not a smooth tail (below 0.5) or a flat spectrum (1, a spike at
/// one node; docs/defaults.md).
pub const WRINKLED_RATIO: f64 = 1.25;

pub use capsim_core::rkc::MIN_STABLE_STEP;

impl Default for TransientOptions {
    fn default() -> Self {
        TransientOptions {
            t_max: 50.0,
            tol: 1e-6,
            burst_stretch: 4.0,
            rtol: 1e-8,
            atol: 1e-10,
            max_steps: MAX_STEPS,
            max_volume_drift: MAX_VOLUME_DRIFT,
            max_roughness: MAX_ROUGHNESS,
            deadline: Deadline::none(),
            frame_interval: None,
            spectral_filter: SpectralFilter::Auto,
        }
    }
}

/// One recorded instant.
#[derive(Debug, Clone, Copy)]
pub struct HistoryPoint {
    /// Time.
    pub t: f64,
    /// Deformation D.
    pub deformation: f64,
    /// σ_ss at the equator.
    pub equator_tension: f64,
    /// Max surface speed (normal speed for a drop).
    pub max_speed: f64,
    /// Largest meridional stretch.
    pub max_stretch: f64,
    /// The smallest principal tension min(σ_ss, σ_φφ) over the nodes (capsules; NaN for a drop).
    /// Negative: the membrane is compressed there, and without bending stiffness a compressed
    /// membrane wrinkles (see [`MAX_VOLUME_DRIFT`]).
    pub min_tension: f64,
    /// The amplitude of the upper half of the node positions' spectrum (units d; see
    /// [`crate::solve::wrinkles`]): the wrinkles' measure, and a smooth shape's truncation.
    pub roughness: f64,
    /// The roughness per mode over the band of modes below it (see
    /// [`crate::solve::wrinkles`]): below 0.5 for a smooth shape, 1 for a flat spectrum, above
    /// [`WRINKLED_RATIO`] when wrinkles have turned the spectrum up.
    pub roughness_ratio: f64,
    /// The paper's convergence measure (§4): max over the nodes of |v| / |v∞| (the node speed
    /// relative to the local undisturbed velocity; normal speeds for a drop). The paper calls
    /// a shape steady when it falls below 2.5 %.
    pub max_relative_speed: f64,
}

/// Outcome of a transient run.
#[derive(Debug, Clone)]
pub struct TransientResult {
    /// Why it stopped.
    pub status: Status,
    /// The reason, in words.
    pub reason: String,
    /// Final node positions.
    pub meridian: Meridian,
    /// History, one point per accepted step.
    pub history: Vec<HistoryPoint>,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Velocity evaluations.
    pub evaluations: usize,
    /// Simulated time.
    pub time: f64,
    /// The shapes kept at [`TransientOptions::frame_interval`]: (t, node positions), in time
    /// order, the last one the final shape (empty without an interval).
    pub frames: Vec<(f64, Meridian)>,
}

/// Node velocity for the integrator and the speed used by the steady test.
fn rate(problem: &Problem, y: &[f64]) -> (Vec<f64>, f64, HistoryPoint) {
    let m = problem.nodes();
    let meridian = Meridian::from_vector(y, m);
    let ev = problem.evaluate(&meridian);
    let (vx, vr) = (&ev.velocity_x, &ev.velocity_r);
    let (x, r) = (&meridian.x, &meridian.r);
    let mut dy = vec![0.0; 2 * m];
    let mut speed: f64 = 0.0;
    let mut relative: f64 = 0.0;
    for j in 0..m {
        let (ux, ur) = problem.flow().velocity(x[j], r[j]);
        let node_speed = if problem.is_fluid() {
            let (nx, nr) = ev.geometry.normal[j];
            let vn = vx[j] * nx + vr[j] * nr;
            dy[j] = vn * nx;
            dy[m + j] = vn * nr;
            vn.abs()
        } else {
            dy[j] = vx[j];
            dy[m + j] = vr[j];
            vx[j].hypot(vr[j])
        };
        // f64::max drops a NaN: a non-finite node speed makes the speed NaN explicitly.
        speed = if node_speed.is_finite() && !speed.is_nan() {
            speed.max(node_speed)
        } else {
            f64::NAN
        };
        relative = relative.max(node_speed / ux.hypot(ur).max(f64::MIN_POSITIVE));
    }
    let point = HistoryPoint {
        t: 0.0,
        deformation: deformation(problem, &meridian),
        equator_tension: equator_tension(problem, &ev.membrane),
        max_speed: speed,
        max_stretch: max_stretch(problem, &meridian, &ev.membrane),
        max_relative_speed: relative,
        min_tension: if problem.is_fluid() {
            f64::NAN
        } else {
            ev.membrane
                .tension_s
                .iter()
                .chain(&ev.membrane.tension_phi)
                .fold(f64::INFINITY, |a, &b| a.min(b))
        },
        roughness: f64::NAN,
        roughness_ratio: f64::NAN,
    };
    (dy, speed, point)
}

/// A failure of the meridian, if any: NaN, a node off the quarter plane, or crossed segments.
pub fn meridian_defect(x: &[f64], r: &[f64]) -> Option<String> {
    if x.iter().chain(r).any(|v| !v.is_finite()) {
        return Some("non-finite node position (NaN or inf)".into());
    }
    if let Some(j) = (0..x.len()).find(|&j| x[j] <= 0.0 || r[j] <= 0.0) {
        return Some(format!(
            "node {j} left the quarter plane (x = {:.3e}, r = {:.3e})",
            x[j], r[j]
        ));
    }
    let n = x.len();
    for i in 0..n.saturating_sub(1) {
        for j in i + 2..n - 1 {
            if segments_cross(
                (x[i], r[i]),
                (x[i + 1], r[i + 1]),
                (x[j], r[j]),
                (x[j + 1], r[j + 1]),
            ) {
                return Some(format!("self-crossing meridian (segments {i} and {j})"));
            }
        }
    }
    None
}

fn segments_cross(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
    let orient = |p: (f64, f64), q: (f64, f64), s: (f64, f64)| {
        (q.0 - p.0) * (s.1 - p.1) - (q.1 - p.1) * (s.0 - p.0)
    };
    let (d1, d2) = (orient(a, b, c), orient(a, b, d));
    let (d3, d4) = (orient(c, d, a), orient(c, d, b));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// Runs the transient from the reference shape until steady, burst, failure or t-max.
/// `observe` is called after every accepted step (for progress display).
pub fn run_transient(
    problem: &Problem,
    opts: &TransientOptions,
    observe: &mut dyn FnMut(&HistoryPoint),
) -> TransientResult {
    run_transient_from(problem, problem.reference_meridian(), opts, observe)
}

/// [`run_transient`] from the node positions `start` instead of the reference shape (the
/// membrane's reference state stays the problem's): e.g. a steady state displaced along an
/// eigenvector, to watch one mode relax.
pub fn run_transient_from(
    problem: &Problem,
    start: &Meridian,
    opts: &TransientOptions,
    observe: &mut dyn FnMut(&HistoryPoint),
) -> TransientResult {
    let m = problem.nodes();
    let filter = opts
        .spectral_filter
        .cut_at(m)
        .filter(|_| !problem.is_fluid())
        .map(|cut| PositionFilter::new(problem.discretization().labels(), cut));
    let mut transient = Transient {
        problem,
        opts,
        roughness: Roughness::new(m),
        filter,
        history: Vec::new(),
        frames: Frames::new(opts.frame_interval, start),
        observe,
    };
    let integrator = IntegratorOptions {
        t_max: opts.t_max,
        atol: opts.atol,
        rtol: opts.rtol,
        max_steps: opts.max_steps,
        initial_step: 1e-3 * problem.capillary_number().min(1.0),
        deadline: opts.deadline,
    };
    let end = integrate(&mut transient, start.to_vector(), &integrator);
    let meridian = Meridian::from_vector(&end.y, m);
    TransientResult {
        status: end.stop.status,
        reason: end.stop.reason,
        frames: transient.frames.finish(end.t, &meridian),
        meridian,
        history: transient.history,
        steps: end.statistics.steps,
        rejected: end.statistics.rejected,
        evaluations: end.statistics.evaluations,
        time: end.t,
    }
}

/// The transient as the engine's integrator sees it: material points (capsule) or normal
/// motion with redistribution (drop), the positions' filter, the history and the frames.
struct Transient<'a> {
    problem: &'a Problem,
    opts: &'a TransientOptions,
    roughness: Roughness,
    filter: Option<PositionFilter>,
    history: Vec<HistoryPoint>,
    frames: Frames,
    observe: &'a mut dyn FnMut(&HistoryPoint),
}

/// What one evaluation yields besides the rate: the max surface speed (of v, or of v·n for a
/// drop) and the observables.
struct Sample {
    speed: f64,
    point: HistoryPoint,
}

impl Transient<'_> {
    fn last(&self) -> &HistoryPoint {
        self.history
            .last()
            .expect("the history starts with the initial state")
    }
}

impl Evolution for Transient<'_> {
    type Sample = Sample;

    fn rate(&self, y: &[f64]) -> (Vec<f64>, Sample) {
        let (dy, speed, point) = rate(self.problem, y);
        (dy, Sample { speed, point })
    }

    fn stop(&self, t: f64, y: &[f64], sample: &Sample) -> Option<Stop> {
        let point = self.last();
        stopping(
            self.problem,
            y,
            self.opts,
            sample.speed,
            point,
            t,
            &self.history,
        )
        .map(|(status, reason)| Stop::new(status, reason))
    }

    /// A drop's nodes are redistributed along the meridian, a capsule's positions filtered
    /// ([`SpectralFilter`]) — on the accepted state, after the error estimate: the filter's
    /// change is not an error of the step (inside the estimate it collapses the step size).
    fn accept(&mut self, _t: f64, y: &mut Vec<f64>, f: &mut Vec<f64>, s: &mut Sample) -> usize {
        if self.problem.is_fluid() {
            let m = self.problem.nodes();
            let (disc, clustering) = (
                self.problem.discretization(),
                self.problem.shape().clustering,
            );
            *y = redistribute(disc, clustering, &Meridian::from_vector(y, m)).to_vector();
        } else if let Some(filter) = &self.filter {
            filter.apply(y);
        } else {
            return 0;
        }
        (*f, *s) = self.rate(y);
        1
    }

    fn defect(&self, t: f64, y: &[f64]) -> Option<Stop> {
        let m = self.problem.nodes();
        meridian_defect(&y[..m], &y[m..]).map(|d| Stop::failed(format!("{d} at t = {t:.4}")))
    }

    fn start(&mut self, y: &[f64], sample: &Sample) {
        let (roughness, roughness_ratio) = self.roughness.of(y);
        self.history.push(HistoryPoint {
            roughness,
            roughness_ratio,
            ..sample.point
        });
    }

    fn record(&mut self, t: f64, _h: f64, y: &[f64], sample: &Sample) {
        let (roughness, roughness_ratio) = self.roughness.of(y);
        let point = HistoryPoint {
            t,
            roughness,
            roughness_ratio,
            ..sample.point
        };
        self.history.push(point);
        self.frames.after_step(t, y, self.problem.nodes());
        (self.observe)(&point);
    }
}

/// The shapes kept along a run ([`TransientOptions::frame_interval`]).
struct Frames {
    interval: Option<f64>,
    next: f64,
    kept: Vec<(f64, Meridian)>,
}

impl Frames {
    fn new(interval: Option<f64>, start: &Meridian) -> Self {
        let interval = interval.filter(|dt| dt.is_finite() && *dt > 0.0);
        Frames {
            interval,
            next: interval.unwrap_or(f64::INFINITY),
            kept: interval.map_or(vec![], |_| vec![(0.0, start.clone())]),
        }
    }

    /// Keeps the shape after an accepted step at time t when it passed the next multiple.
    fn after_step(&mut self, t: f64, y: &[f64], m: usize) {
        let Some(dt) = self.interval else { return };
        if t >= self.next {
            self.kept.push((t, Meridian::from_vector(y, m)));
            self.next = ((t / dt).floor() + 1.0) * dt;
        }
    }

    /// The frames, the final shape last.
    fn finish(mut self, t: f64, last: &Meridian) -> Vec<(f64, Meridian)> {
        if self.interval.is_some() && self.kept.last().is_none_or(|(tk, _)| *tk < t) {
            self.kept.push((t, last.clone()));
        }
        self.kept
    }
}

/// Why the run stops before the next step, if it does: a non-finite speed, the volume drift,
/// wrinkles, steady, burst or t-max (the integrator adds a collapsed step size and its budgets).
fn stopping(
    problem: &Problem,
    y: &[f64],
    opts: &TransientOptions,
    speed: f64,
    point: &HistoryPoint,
    t: f64,
    history: &[HistoryPoint],
) -> Option<(Status, String)> {
    if !speed.is_finite() {
        let reason = format!("non-finite surface velocity (NaN or inf) at t = {t:.4}");
        return Some((Status::Failed, reason));
    }
    let drift = volume_drift(problem, &Meridian::from_vector(y, problem.nodes()));
    if drift.is_nan() || drift.abs() > opts.max_volume_drift {
        let reason = format!(
            "volume drift {drift:.2e} passed the limit {:.0e} at t = {t:.4}: the time \
             integration does not conserve volume at N = {} (`steady` imposes it){}",
            opts.max_volume_drift,
            problem.nodes(),
            compression_note(history)
        );
        return Some((Status::Failed, reason));
    }
    // A smooth shape too elongated for N (a capsule past the fold on its way to burst, a C¹
    // reference shape) has a large but decaying tail; wrinkles turn the spectrum up.
    let limit = opts.max_roughness.max(10.0 * history[0].roughness);
    let wrinkled = point.roughness > limit && point.roughness_ratio > WRINKLED_RATIO;
    if point.roughness.is_nan() || wrinkled {
        let reason = format!(
            "the shape wrinkled: the upper half of its spectrum reached {:.2e} (limit {:.0e}), \
             {:.1} times the band below, at t = {t:.4}: the shape is no longer resolved at \
             N = {}{}",
            point.roughness,
            limit,
            point.roughness_ratio,
            problem.nodes(),
            compression_note(history)
        );
        return Some((Status::Failed, reason));
    }
    if speed < opts.tol {
        let reason = format!("max surface speed {speed:.2e} below tol {:.1e}", opts.tol);
        return Some((Status::Steady, reason));
    }
    if point.max_stretch > opts.burst_stretch {
        let reason = format!(
            "stretch {:.3} passed the burst threshold {}",
            point.max_stretch, opts.burst_stretch
        );
        return Some((Status::Burst, reason));
    }
    if t >= opts.t_max {
        return Some(verdict_at_t_max(problem, y, history, opts));
    }
    None
}

/// Why a run may have lost volume, from its history: the most compressive tension met, if any
/// (see [`MAX_VOLUME_DRIFT`]).
fn compression_note(history: &[HistoryPoint]) -> String {
    let worst = history
        .iter()
        .filter(|p| p.min_tension < 0.0)
        .min_by(|a, b| a.min_tension.total_cmp(&b.min_tension));
    match worst {
        Some(p) => format!(
            "; the membrane was compressed (min tension {:.3} at t = {:.3}), and without \
             bending stiffness it wrinkles there at a rate that grows with N: filter the shape \
             (spectral_filter auto or a cut) or use fewer nodes",
            p.min_tension, p.t
        ),
        None => String::new(),
    }
}

/// The fraction of its largest value below which the surface speed shows that a transient has
/// relaxed (a speed that levels off above it is not yet evidence of a resolution limit).
const RELAXED_SPEED_RATIO: f64 = 1e-2;

/// At t_max: when the deformation still grows over the last tenth of the run, burst unless
/// the steady solver from the current shape finds a stable steady state at this Ω (then the run
/// is unfinished); otherwise unfinished while still relaxing, failed when the speed, fallen
/// below [`RELAXED_SPEED_RATIO`] of its largest value, has levelled off above the tolerance (a
/// resolution-limited steady state).
fn verdict_at_t_max(
    problem: &Problem,
    y: &[f64],
    history: &[HistoryPoint],
    opts: &TransientOptions,
) -> (Status, String) {
    let t_max = opts.t_max;
    let last = history
        .last()
        .copied()
        .expect("history has the initial point");
    let earlier = history
        .iter()
        .rev()
        .find(|p| p.t <= 0.9 * t_max)
        .copied()
        .unwrap_or(history[0]);
    let growth = last.deformation - earlier.deformation;
    if growth > 1e-3 * last.deformation.abs().max(1e-3) {
        let growing = format!(
            "deformation still growing at t_max = {t_max} (D from {:.4} to {:.4} over the last 10%)",
            earlier.deformation, last.deformation
        );
        match stable_steady_state_from(problem, y, opts.deadline) {
            Err(e) => (Status::Failed, format!("{growing}; {e}")),
            Ok(Some(d)) => (
                Status::Unfinished,
                format!(
                    "{growing}; a stable steady state exists at this Ω (D = {d:.4}): raise t_max"
                ),
            ),
            Ok(None) => (
                Status::Burst,
                format!("{growing}, and no stable steady state is found from the current shape"),
            ),
        }
    } else {
        // A levelled-off speed is evidence of a resolution-limited state only once the run
        // has relaxed: the speed fallen well below its largest value.
        let peak = history.iter().map(|p| p.max_speed).fold(0.0, f64::max);
        let relaxed = last.max_speed < RELAXED_SPEED_RATIO * peak;
        let (status, hint) = if relaxed && last.max_speed > 0.5 * earlier.max_speed {
            (Status::Failed, "; the speed has levelled off, so the discrete steady state is resolution-limited: raise the resolution (nodes) or the steady tolerance (tol)")
        } else {
            (
                Status::Unfinished,
                "; still relaxing: raise the final time (t_max)",
            )
        };
        (
            status,
            format!(
                "no steady state by t_max = {t_max} (max speed {:.2e}){hint}",
                last.max_speed
            ),
        )
    }
}

/// D of the stable steady state that Newton's method reaches from the node positions `y` at the
/// problem's Ω (directly, or by natural continuation in Ω from that shape), if it reaches one;
/// without the steady solver's transient fallback, since this is called from a transient.
/// `Err` only when the deadline stopped the search (then nothing is known).
fn stable_steady_state_from(
    problem: &Problem,
    y: &[f64],
    deadline: Deadline,
) -> Result<Option<f64>, crate::error::CapsimError> {
    use crate::solve::newton::NewtonOptions;
    use crate::solve::stability::unstable_modes;
    use crate::solve::steady::steady_without_transient;
    let start = Meridian::from_vector(y, problem.nodes());
    let opts = NewtonOptions {
        deadline,
        ..Default::default()
    };
    let state = match steady_without_transient(problem, &start, &opts) {
        Ok(state) => state,
        Err(e) if e.is_budget() => return Err(e),
        Err(_) => return Ok(None),
    };
    let stable = unstable_modes(problem, &state).is_ok_and(|n| n == 0);
    Ok(stable.then(|| deformation(problem, state.meridian())))
}
