//! Continuations of a capsule's steady motion in a tube: in Ca from a small one, in the
//! confinement a/R (past 1, where no rest shape fits the tube), and in the prestress α (an
//! uninflated capsule reached from an inflated one).

use super::capsule::CapsuleInTube;
use super::steady::{rest_sphere, TubeSteady};
use crate::CapsimError;
use capsim_core::membrane::LawSpec;
use capsim_core::newton::NewtonOptions;

/// The smallest capillary number of a continuation, where Newton from the rest sphere
/// converges.
pub const CONTINUATION_START: f64 = 1e-3;

impl CapsuleInTube {
    /// The steady state at the problem's Ca by natural continuation in Ca from
    /// [`CONTINUATION_START`]: a factor 1.5 per step, squared (up to [`MAX_FACTOR`]) after a
    /// step that Newton solved in at most [`QUICK_ITERATIONS`], halved toward 1 on a failure
    /// down to a factor 1.01; each step started along the secant in ln Ca of the last two
    /// states. The branch's states in order.
    pub fn steady_by_continuation(
        &mut self,
        rest: (&[f64], &[f64]),
        options: &NewtonOptions,
        progress: &mut dyn FnMut(f64, &TubeSteady, &CapsuleInTube),
    ) -> Result<Vec<(f64, TubeSteady)>, CapsimError> {
        let target = self.ca;
        let mut ca = target.min(CONTINUATION_START);
        self.ca = ca;
        let u0 = {
            let f = self.velocity_at(rest.0, rest.1, 1.0, ca);
            self.centroid_velocity(rest.0, rest.1, &f.velocity)
        };
        let first = self.steady(rest, u0, None, options);
        let first = first.inspect_err(|_| self.ca = target)?;
        progress(ca, &first, self);
        let mut branch = vec![(ca, first)];
        let mut factor: f64 = 1.5;
        while ca < target {
            let next = (ca * factor).min(target);
            self.ca = next;
            let (x, r, u) = secant(&branch, next);
            let start = branch[branch.len() - 1].1.jacobian.clone();
            match self.steady((&x, &r), u, start, options) {
                Ok(s) => {
                    if s.iterations <= QUICK_ITERATIONS {
                        factor = (factor * factor).min(MAX_FACTOR);
                    }
                    progress(next, &s, self);
                    branch.push((next, s));
                    ca = next;
                }
                Err(e) if e.is_budget() => {
                    self.ca = target;
                    return Err(e);
                }
                Err(_) if factor > 1.01 => factor = 1.0 + 0.5 * (factor - 1.0),
                Err(e) => {
                    self.ca = target;
                    return Err(CapsimError::NoSteadyState {
                        parameter: "Ca",
                        target,
                        reached: ca,
                        cause: e.to_string(),
                    });
                }
            }
        }
        self.ca = target;
        Ok(branch)
    }
}

/// Newton's iterations of a step short enough to lengthen the next.
pub const QUICK_ITERATIONS: usize = 8;
/// The largest factor in Ca of one step.
pub const MAX_FACTOR: f64 = 3.0;

/// The start at `ca` along the secant in ln Ca through the branch's last two states (the last
/// state alone at the branch's start): nodes and velocity.
fn secant(branch: &[(f64, TubeSteady)], ca: f64) -> (Vec<f64>, Vec<f64>, f64) {
    let (c1, last) = &branch[branch.len() - 1];
    if branch.len() < 2 {
        return (last.x.clone(), last.r.clone(), last.velocity);
    }
    let (c0, prev) = &branch[branch.len() - 2];
    let t = (ca / c1).ln() / (c1 / c0).ln();
    let along = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| p + t * (p - q)).collect();
    (
        along(&last.x, &prev.x),
        along(&last.r, &prev.r),
        last.velocity + t * (last.velocity - prev.velocity),
    )
}

/// The first step of a continuation in the confinement a/R.
pub const CONFINEMENT_STEP: f64 = 0.02;

/// The first step of a continuation in the prestress α.
pub const PRESTRESS_STEP: f64 = 0.01;

/// The smallest step of a natural continuation, relative to its first.
const MIN_STEP_RATIO: f64 = 0.01;

/// A branch's (parameter, steady state) in order.
pub type Branch = Vec<(f64, TubeSteady)>;

/// The nodes' (x, r) to start from.
type Nodes = (Vec<f64>, Vec<f64>);

/// How a natural continuation moves the problem to a parameter's new value: `set` puts it
/// there, `guess` maps the last state (at `from`) to the first iterate at `to`, `stop` ends
/// the continuation before a state it refuses (with the reason).
#[derive(Clone, Copy)]
struct Parameter<'a> {
    set: &'a dyn Fn(&mut CapsuleInTube, f64) -> Result<(), CapsimError>,
    guess: &'a dyn Fn(&TubeSteady, f64, f64) -> Nodes,
    stop: &'a dyn Fn(&TubeSteady) -> Option<String>,
}

/// Why a natural continuation stopped short of its target.
enum Halt {
    /// A solve failed (or the budget ran out).
    Failed(CapsimError),
    /// A state was refused (the reason).
    Refused(String),
}

impl Halt {
    /// The error of a failed solve (a refusal as a refused Ca).
    fn into_error(self) -> CapsimError {
        match self {
            Halt::Failed(e) => e,
            Halt::Refused(why) => CapsimError::refused_setting("ca", why),
        }
    }
}

impl std::fmt::Display for Halt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Halt::Failed(e) => e.fmt(f),
            Halt::Refused(why) => f.write_str(why),
        }
    }
}

/// The parameter ln Ca, each step started from the last state, ended by `stop`.
fn log_ca(stop: &dyn Fn(&TubeSteady) -> Option<String>) -> Parameter<'_> {
    Parameter {
        set: &|p, v| {
            p.ca = v.exp();
            Ok(())
        },
        guess: &|last, _, _| (last.x.clone(), last.r.clone()),
        stop,
    }
}

/// A continuation that goes wherever Newton converges.
fn never(_: &TubeSteady) -> Option<String> {
    None
}

/// The refusal of a state whose meridional tension is negative somewhere: there a membrane
/// without bending stiffness is ill-posed, its shape set by the resolution.
fn meridian_compressed(s: &TubeSteady) -> Option<String> {
    let least = s
        .flow
        .membrane
        .tension_s
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    (least < 0.0).then(|| {
        format!(
            "below, the meridional tension turns negative ({least:.2e} E_s), where a membrane \
             without bending stiffness has no well-posed steady state"
        )
    })
}

impl CapsuleInTube {
    /// Sets the rest shape to the sphere of radius `a` (units R) centred at 0.
    pub fn set_rest_radius(&mut self, a: f64) {
        self.reference = rest_sphere(&self.disc, a).2;
    }

    /// The natural continuation of the steady state `from` = (p, state) in the parameter p
    /// toward `target`, in steps of `step` halved on a failure down to [`MIN_STEP_RATIO`] ×
    /// `step`, `progress` seeing each state solved: the branch's (p, state) in order, and the
    /// failure that stopped it short of `target` (none when it got there). The problem is left
    /// at the last value solved.
    fn natural_continuation(
        &mut self,
        parameter: Parameter,
        from: (f64, TubeSteady),
        (target, step): (f64, f64),
        options: &NewtonOptions,
        progress: &mut dyn FnMut(f64, &TubeSteady, &CapsuleInTube),
    ) -> (Vec<(f64, TubeSteady)>, Option<Halt>) {
        let mut p = from.0;
        let mut step = step.abs() * (target - p).signum();
        let smallest = MIN_STEP_RATIO * step.abs();
        let mut branch = vec![from];
        while (target - p).abs() > 1e-14 {
            let next = if (target - p).abs() <= step.abs() {
                target
            } else {
                p + step
            };
            let last = &branch[branch.len() - 1].1;
            let (x, r) = (parameter.guess)(last, p, next);
            let (u, start) = (last.velocity, last.jacobian.clone());
            let solved =
                (parameter.set)(self, next).and_then(|()| self.steady((&x, &r), u, start, options));
            if let Some(why) = solved.as_ref().ok().and_then(|s| (parameter.stop)(s)) {
                if let Err(e) = (parameter.set)(self, p) {
                    return (branch, Some(Halt::Failed(e)));
                }
                return (branch, Some(Halt::Refused(why)));
            }
            match solved {
                Ok(s) => {
                    progress(next, &s, self);
                    branch.push((next, s));
                    p = next;
                }
                Err(e) => {
                    if let Err(e) = (parameter.set)(self, p) {
                        return (branch, Some(Halt::Failed(e)));
                    }
                    if e.is_budget() || step.abs() <= smallest {
                        return (branch, Some(Halt::Failed(e)));
                    }
                    step *= 0.5;
                }
            }
        }
        (branch, None)
    }

    /// The branch from the steady state `from` at the problem's Ca down in Ca toward
    /// [`CONTINUATION_START`] (steps of a factor 1.5, shortened on a failure), as far as it
    /// goes and no further than where the meridional tension turns negative: its states in
    /// increasing Ca (`from`'s last), and why it stopped short, if it did. The problem is left
    /// at its Ca. Errors on the time budget only.
    pub fn steady_down_in_ca(
        &mut self,
        from: TubeSteady,
        options: &NewtonOptions,
        progress: &mut dyn FnMut(f64, &TubeSteady, &CapsuleInTube),
    ) -> Result<(Branch, Option<String>), CapsimError> {
        let ca = self.ca;
        let parameter = log_ca(&meridian_compressed);
        let range = (CONTINUATION_START.ln(), 1.5f64.ln());
        let (branch, failure) =
            self.natural_continuation(parameter, (ca.ln(), from), range, options, progress);
        self.ca = ca;
        let mut branch: Vec<(f64, TubeSteady)> =
            branch.into_iter().map(|(v, s)| (v.exp(), s)).collect();
        branch.reverse();
        if let Some(last) = branch.last_mut() {
            last.0 = ca;
        }
        match failure {
            Some(Halt::Failed(e)) if e.is_budget() => Err(e),
            halt => Ok((branch, halt.map(|h| h.to_string()))),
        }
    }

    /// The steady states at each of the increasing capillary numbers `targets`, by natural
    /// continuation in ln Ca (steps of a factor 1.5 at most, shortened on a failure) from the
    /// steady state `from` = (Ca, state), each target's state the start of the next: the
    /// states reached, at their targets, and why the continuation stopped short, if it did.
    /// The problem is left at its Ca. Errors on the time budget only.
    pub fn steady_at_each_ca(
        &mut self,
        from: (f64, TubeSteady),
        targets: &[f64],
        options: &NewtonOptions,
    ) -> Result<(Branch, Option<String>), CapsimError> {
        let ca = self.ca;
        let parameter = log_ca(&never);
        let (mut at, mut reached) = ((from.0.ln(), from.1), Vec::new());
        let mut stopped = None;
        for &target in targets {
            let range = (target.ln(), 1.5f64.ln());
            let (mut branch, failure) =
                self.natural_continuation(parameter, at, range, options, &mut |_, _, _| {});
            if let Some(halt) = failure {
                if let Halt::Failed(e) = &halt {
                    if e.is_budget() {
                        self.ca = ca;
                        return Err(halt.into_error());
                    }
                }
                stopped = Some(halt.to_string());
                break;
            }
            let last = branch.pop().expect("the continuation's start").1;
            reached.push((target, last.clone()));
            at = (target.ln(), last);
        }
        self.ca = ca;
        Ok((reached, stopped))
    }

    /// The steady state at the rest radius `target` (units R) by natural continuation in a/R
    /// from the steady state `from` at the current rest radius, at the problem's Ca: each step
    /// stretches the last shape along the axis to the new volume and solves, from
    /// [`CONFINEMENT_STEP`]. This reaches a/R ≥ 1, where no rest shape fits the tube. The
    /// branch's (a, state) in order; a continuation that stalls is no steady state (in a/R).
    pub fn steady_in_confinement(
        &mut self,
        from: TubeSteady,
        target: f64,
        options: &NewtonOptions,
    ) -> Result<Vec<(f64, TubeSteady)>, CapsimError> {
        let a = self.rest_radius();
        let parameter = Parameter {
            set: &|p, a| {
                p.set_rest_radius(a);
                Ok(())
            },
            guess: &|last, a, next| {
                let stretch = (next / a).powi(3);
                (last.x.iter().map(|v| stretch * v).collect(), last.r.clone())
            },
            stop: &never,
        };
        let range = (target, CONFINEMENT_STEP);
        match self.natural_continuation(parameter, (a, from), range, options, &mut |_, _, _| {}) {
            (branch, None) => Ok(branch),
            (_, Some(Halt::Failed(e))) if e.is_budget() => Err(e),
            (branch, Some(e)) => Err(CapsimError::NoSteadyState {
                parameter: "a/R",
                target,
                reached: branch[branch.len() - 1].0,
                cause: e.to_string(),
            }),
        }
    }

    /// The steady state at the prestress `target` by natural continuation in α from the
    /// steady state `from` = (α, state) of the law `law` (its α in turn), at the problem's Ca
    /// and rest radius, from [`PRESTRESS_STEP`]: an uninflated capsule whose membrane is
    /// compressed at small Ca is reached from an inflated one at its own Ca. The branch's
    /// (α, state) in order; a continuation that stalls is no steady state (in α).
    pub fn steady_in_prestress(
        &mut self,
        law: &LawSpec,
        from: (f64, TubeSteady),
        target: f64,
        options: &NewtonOptions,
    ) -> Result<Vec<(f64, TubeSteady)>, CapsimError> {
        let parameter = Parameter {
            set: &|p, alpha| {
                p.set_law(law.law_with_prestress(alpha)?);
                Ok(())
            },
            guess: &|last, _, _| (last.x.clone(), last.r.clone()),
            stop: &never,
        };
        let range = (target, PRESTRESS_STEP);
        match self.natural_continuation(parameter, from, range, options, &mut |_, _, _| {}) {
            (branch, None) => Ok(branch),
            (_, Some(Halt::Failed(e))) if e.is_budget() => Err(e),
            (_, Some(Halt::Refused(why))) => Err(CapsimError::refused("prestress", target, why)),
            (branch, Some(e)) => Err(CapsimError::NoSteadyState {
                parameter: "α",
                target,
                reached: branch[branch.len() - 1].0,
                cause: format!("the continuation in α from an inflated capsule stalled: {e}"),
            }),
        }
    }
}
