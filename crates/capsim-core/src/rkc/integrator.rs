//! The one adaptive time integrator of capsim: the RKC step ([`super::step`]) with its stages
//! chosen from the spectral radius of the rate's Jacobian and its size from the local error
//! estimate, over a system that a discretisation implements ([`Evolution`]: rate, stop,
//! accept, record — the shape of diffsol's `OdeEquations`), with the statistics of the work
//! done ([`Statistics`]).
//!
//! The problem is stiff with an essentially real spectrum (single layer ∘ elastic stiffness):
//! the s-stage RKC step is stable for hρ ≤ 0.653 s², so the stages follow the spectral radius
//! ρ, estimated by a nonlinear power iteration from an alternating pattern (which excites the
//! shortest modes) and refreshed every [`REFRESH_EVERY`] accepted steps and after every
//! rejection. An error-controlled scheme without this knowledge parks a stiff mode at the edge
//! of stability near a steady state; RKC does not.

use super::step::{local_error, rkc_step, spectral_radius, stages_for, step_factor, MAX_STAGES};
use crate::budget::Deadline;
use crate::outcome::Status;

/// Accepted steps between two estimates of the spectral radius.
pub const REFRESH_EVERY: usize = 20;

/// Smallest time step that the RKC stability bound (with [`MAX_STAGES`] stages) may impose
/// before the run is refused as too stiff for explicit time stepping (units of the system's
/// time, 1/G in capsim).
pub const MIN_STABLE_STEP: f64 = 1e-12;

/// Why a run stops: its outcome and the reason, in words.
#[derive(Debug, Clone, PartialEq)]
pub struct Stop {
    /// The outcome.
    pub status: Status,
    /// Why, with the quantities that explain it.
    pub reason: String,
}

impl Stop {
    /// A stop with this outcome and reason.
    pub fn new(status: Status, reason: impl Into<String>) -> Self {
        Stop {
            status,
            reason: reason.into(),
        }
    }

    /// A numerical failure.
    pub fn failed(reason: impl Into<String>) -> Self {
        Stop::new(Status::Failed, reason)
    }
}

/// A system `dy/dt = f(y)` as a discretisation gives it to [`integrate`].
pub trait Evolution {
    /// What one evaluation yields besides the rate (speeds, observables).
    type Sample;

    /// The rate f(y) and the sample of the state y.
    fn rate(&self, y: &[f64]) -> (Vec<f64>, Self::Sample);

    /// Why the run stops before the next step from the kept state (t, y) with its sample, if
    /// it does (steady, burst, t_max, a failure of the physics).
    fn stop(&self, t: f64, y: &[f64], sample: &Self::Sample) -> Option<Stop>;

    /// An accepted state at time t, before it is kept: the discretisation may change it
    /// (redistribute, filter), then renews `f` and `sample` and returns the evaluations of the
    /// rate it used (none by default).
    fn accept(
        &mut self,
        _t: f64,
        _y: &mut Vec<f64>,
        _f: &mut Vec<f64>,
        _sample: &mut Self::Sample,
    ) -> usize {
        0
    }

    /// Why the accepted state at time t cannot be kept (a tangled mesh), if it cannot: the run
    /// stops there (none by default).
    fn defect(&self, _t: f64, _y: &[f64]) -> Option<Stop> {
        None
    }

    /// The starting state with its sample, before the first step.
    fn start(&mut self, y: &[f64], sample: &Self::Sample);

    /// A kept state: time t after a step of size h.
    fn record(&mut self, t: f64, h: f64, y: &[f64], sample: &Self::Sample);
}

/// Settings of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorOptions {
    /// Final time.
    pub t_max: f64,
    /// Absolute local error tolerance.
    pub atol: f64,
    /// Relative local error tolerance (of max(|yₙ|, |yₙ₊₁|), componentwise).
    pub rtol: f64,
    /// Most accepted steps: the run fails beyond.
    pub max_steps: usize,
    /// The first trial step.
    pub initial_step: f64,
    /// Wall-clock limit and interrupts, checked before every step.
    pub deadline: Deadline,
}

/// The work done by [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Statistics {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of the rate (stages, error estimates, spectral radius, renewals).
    pub evaluations: usize,
}

/// The end of [`integrate`].
#[derive(Debug, Clone)]
pub struct Integration {
    /// Why it stopped.
    pub stop: Stop,
    /// The last kept state.
    pub y: Vec<f64>,
    /// Its time.
    pub t: f64,
    /// The work done.
    pub statistics: Statistics,
}

/// The largest step that RKC with [`MAX_STAGES`] stages keeps stable at spectral radius ρ.
fn largest_stable_step(rho: f64) -> f64 {
    0.653 * (MAX_STAGES * MAX_STAGES) as f64 / rho
}

/// Integrates `system` from `y0` at t = 0 until it stops (its [`Evolution::stop`], a failure
/// of a step, or a budget of `options`).
pub fn integrate<E: Evolution>(
    system: &mut E,
    y0: Vec<f64>,
    options: &IntegratorOptions,
) -> Integration {
    let mut stats = Statistics::default();
    let mut y = y0;
    let (mut f0, mut sample) = system.rate(&y);
    stats.evaluations += 1;
    system.start(&y, &sample);
    let pattern: Vec<f64> = (0..y.len())
        .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let (mut rho, mut direction, used) = spectral_radius(&|v| system.rate(v).0, &y, &f0, &pattern);
    stats.evaluations += used;
    let mut h = options.initial_step;
    let (mut t, mut since_rho) = (0.0, 0);
    let stop = loop {
        if let Some(stop) = system.stop(t, &y, &sample) {
            break stop;
        }
        if h < 1e-12 {
            break Stop::failed(format!("step size collapsed to {h:.1e} at t = {t:.4}"));
        }
        if since_rho >= REFRESH_EVERY {
            let (r, d, used) = spectral_radius(&|v| system.rate(v).0, &y, &f0, &direction);
            (rho, direction) = (r, d);
            stats.evaluations += used;
            since_rho = 0;
        }
        let h_max_stable = largest_stable_step(rho);
        if let Some(stop) = budget_stop(options, stats.steps, t, rho, h_max_stable) {
            break stop;
        }
        h = h.min(options.t_max - t).min(h_max_stable).max(1e-14);
        let s = stages_for(h, rho).clamp(2, MAX_STAGES);
        let mut yn = rkc_step(&|v| system.rate(v).0, &y, &f0, h, s);
        let (mut fn_, mut sn) = system.rate(&yn);
        stats.evaluations += s;
        let err = local_error(&y, &yn, &f0, &fn_, h, |i| {
            options.atol + options.rtol * y[i].abs().max(yn[i].abs())
        });
        if !err.is_finite() || err > 1.0 {
            stats.rejected += 1;
            h *= step_factor(err);
            // A rejected step may mean the spectral radius grew: refresh it.
            since_rho = REFRESH_EVERY;
            continue;
        }
        stats.evaluations += system.accept(t + h, &mut yn, &mut fn_, &mut sn);
        if let Some(stop) = system.defect(t + h, &yn) {
            break stop;
        }
        t += h;
        stats.steps += 1;
        since_rho += 1;
        (y, f0, sample) = (yn, fn_, sn);
        system.record(t, h, &y, &sample);
        h *= step_factor(err);
    };
    Integration {
        stop,
        y,
        t,
        statistics: stats,
    }
}

/// A budget that stops the run before the next step, if one does: the stability bound of RKC
/// with [`MAX_STAGES`] stages below [`MIN_STABLE_STEP`] (too stiff for explicit stepping), the
/// step budget, or the deadline.
fn budget_stop(
    options: &IntegratorOptions,
    steps: usize,
    t: f64,
    rho: f64,
    h_max_stable: f64,
) -> Option<Stop> {
    if h_max_stable.is_nan() || h_max_stable < MIN_STABLE_STEP {
        return Some(Stop::failed(format!(
            "too stiff for explicit time stepping: the spectral radius {rho:.1e} allows steps of \
             {h_max_stable:.1e} only with {MAX_STAGES} RKC stages (lower C or raise Ω; the steady \
             solver does not have this limit)"
        )));
    }
    if steps >= options.max_steps {
        return Some(Stop::failed(format!(
            "step budget of {} steps (max_steps) used up at t = {t:.4}",
            options.max_steps
        )));
    }
    options
        .deadline
        .check(&format!("transient at t = {t:.4}"))
        .err()
        .map(|e| Stop::failed(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `dy/dt = −Λ y` with Λ = diag(1, 10⁴): stiff, exact solution `y_k(t) = e^{−λ_k t}`.
    struct Decay {
        rates: Vec<f64>,
        recorded: usize,
    }

    impl Evolution for Decay {
        type Sample = ();
        fn rate(&self, y: &[f64]) -> (Vec<f64>, ()) {
            (y.iter().zip(&self.rates).map(|(y, l)| -l * y).collect(), ())
        }
        fn stop(&self, t: f64, _: &[f64], _: &()) -> Option<Stop> {
            (t >= 1.0).then(|| Stop::new(Status::Unfinished, "t_max"))
        }
        fn start(&mut self, _: &[f64], _: &()) {}
        fn record(&mut self, _: f64, _: f64, _: &[f64], _: &()) {
            self.recorded += 1;
        }
    }

    fn options(max_steps: usize) -> IntegratorOptions {
        IntegratorOptions {
            t_max: 1.0,
            atol: 1e-8,
            rtol: 1e-6,
            max_steps,
            initial_step: 1e-4,
            deadline: Deadline::none(),
        }
    }

    #[test]
    fn a_stiff_linear_decay_reaches_the_exact_solution_with_few_steps() {
        let mut system = Decay {
            rates: vec![1.0, 1e4],
            recorded: 0,
        };
        let end = integrate(&mut system, vec![1.0, 1.0], &options(100_000));
        assert_eq!(end.stop.status, Status::Unfinished);
        assert_eq!(end.t, 1.0);
        println!(
            "{:?}, y − exact = {:e}",
            end.statistics,
            end.y[0] - (-1.0f64).exp()
        );
        // Local tolerance 1e-6 relative: the global error is of its order (6.4e-6 measured).
        assert!((end.y[0] - (-1.0f64).exp()).abs() < 5e-5, "{:?}", end.y);
        assert!(end.y[1].abs() < 1e-8, "{:?}", end.y);
        assert_eq!(system.recorded, end.statistics.steps);
        // Explicit Euler would need 5000 steps for stability alone: RKC's steps follow the
        // accuracy of the slow mode.
        assert!(end.statistics.steps < 1000, "{:?}", end.statistics);
    }

    #[test]
    fn the_step_budget_stops_the_run_as_failed_naming_it() {
        let mut system = Decay {
            rates: vec![1.0, 1e4],
            recorded: 0,
        };
        let end = integrate(&mut system, vec![1.0, 1.0], &options(3));
        assert_eq!(end.stop.status, Status::Failed);
        assert!(end.stop.reason.contains("max_steps"), "{}", end.stop.reason);
        assert_eq!(end.statistics.steps, 3);
    }
}
