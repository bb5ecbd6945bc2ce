//! Steady shapes by Newton's method (SPEC §4).
//!
//! Capsule: every material point at rest, `v(x_j) = 0`, with the volume imposed. The single
//! layer has zero net flux for any load, so the 2M velocity equations hold one redundancy
//! (inflated capsules are also at rest): a multiplier μ along the normal is added,
//! `v_j + μ n_j = 0`, with `V(y) = V₀`; at an exact steady state μ = 0, so |μ| is reported as an
//! error indicator. Drop: `v·n = 0` at the nodes with the tangential gauge of
//! [`crate::geometry::redistribute`] (nodes at the reference arclength fractions),
//! `v_j·n_j + μ = 0`.
//!
//! Unknowns [`SteadyUnknowns`] `(y, μ, Ω)`. At fixed Ω the system is square; for continuation
//! one more equation (pseudo-arclength, or a fixed pole position) makes Ω an unknown. The
//! Jacobian in the positions comes from the linearised velocity ([`crate::solve::jacobian`],
//! λ = 1) or by forward differences (one velocity evaluation per column, columns in parallel);
//! it is exact in μ and in Ω (`∂v/∂Ω = −S[q]/Ω²`, `S[q]` the single layer of the load at Ω = 1).

use crate::error::CapsimError;
use crate::geometry::meridian::Meridian;
use crate::problem::Problem;
use crate::solve::budget::Deadline;
pub use crate::solve::equations::{residual, SteadyState, SteadyUnknowns};
use crate::solve::jacobian::jacobian;
use crate::solve::newton::{broyden_newton, damped_newton, Broyden, NewtonOptions, NewtonReport};
use faer::prelude::*;
use faer::Mat;

/// Largest volume multiplier |μ| of an accepted steady state. At an exact steady state μ = 0;
/// the discrete flux of the single layer leaves far less on smooth shapes. A converged root
/// with a larger μ is spurious (an example: docs/defaults.md).
pub const MAX_MULTIPLIER: f64 = 1e-3;

/// An extra scalar equation `e(w) = 0` that frees Ω (continuation).
pub type Extra<'a> = &'a (dyn Fn(&[f64]) -> f64 + Sync);

/// Newton's method on the steady equations from `start`; Ω fixed unless `extra` is given.
pub fn newton(
    problem: &Problem,
    start: &SteadyUnknowns,
    extra: Option<Extra>,
    opts: &NewtonOptions,
) -> Result<SteadyState, CapsimError> {
    newton_near(problem, start, extra, None, FinalJacobian::Exact, opts)
}

/// Which Jacobian a steady state carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FinalJacobian {
    /// Finite differences at the solution (2M residuals): for its stability.
    Exact,
    /// The Broyden-updated one of the last step when the solve had one (its Ω column, at
    /// fixed Ω, the residual's exact Ω-derivative); exact otherwise: a predictor and the next
    /// solve's seed.
    Updated,
}

/// [`newton`] with the Jacobian `near` of a neighbouring steady state (its
/// [`SteadyState::jacobian`]) as the first, Broyden-updated Jacobian
/// ([`crate::solve::newton::broyden_newton`]): a continuation step then costs a few residuals
/// instead of a finite-difference Jacobian per iteration. `last` says whether the state's
/// Jacobian is computed afresh or is the updated one.
pub fn newton_near(
    problem: &Problem,
    start: &SteadyUnknowns,
    extra: Option<Extra>,
    near: Option<&Mat<f64>>,
    last: FinalJacobian,
    opts: &NewtonOptions,
) -> Result<SteadyState, CapsimError> {
    let m = problem.nodes();
    let n = 2 * m + 1;
    let size = if extra.is_some() { n + 1 } else { n };
    // Newton's variables are the first `size` unknowns; without `extra`, Ω stays fixed.
    let fixed_ca = start.capillary_number;
    let expand = |v: &[f64]| -> Vec<f64> {
        let mut w = v.to_vec();
        if w.len() == n {
            w.push(fixed_ca);
        }
        w
    };
    let cache = Cached::default();
    let full = |w: &[f64]| cache.full(problem, extra, w);
    let value = |v: &[f64]| -> Vec<f64> {
        let mut r = full(&expand(v));
        r.truncate(size);
        r
    };
    let square = |w: &[f64], r: &[f64], jw: &Mat<f64>| square(jw, w, r, extra, (n, size));
    let square_jacobian = |v: &[f64], _res: &[f64]| -> Mat<f64> {
        let w = expand(v);
        let r = full(&w);
        let jw = jacobian(problem, &w, &r[..n], &r[size..], &opts.deadline);
        square(&w, &r, &jw)
    };
    let admissible = |v: &[f64]| {
        v[..2 * m].iter().all(|x| x.is_finite())
            && v[m..2 * m].iter().all(|&x| x > 0.0)
            && (extra.is_none() || v[2 * m + 1] > 0.0)
    };
    let w0 = start.to_vector();
    let report: NewtonReport = match near {
        Some(jw) => {
            let first = Broyden::halving(square(&w0, &full(&w0), jw));
            broyden_newton(
                &value,
                &square_jacobian,
                &admissible,
                &w0[..size],
                first,
                opts,
            )?
        }
        None => damped_newton(&value, &square_jacobian, &admissible, &w0[..size], opts)?,
    };
    let w = expand(&report.solution);
    let r = full(&w);
    let jw = state_jacobian(problem, (last, report.updated_jacobian), &w, &r, (n, size));
    if w[2 * m].abs() > MAX_MULTIPLIER {
        return Err(CapsimError::SpuriousRoot {
            multiplier: w[2 * m],
        });
    }
    Ok(SteadyState {
        unknowns: SteadyUnknowns::from_vector(&w, m),
        residuals: report.residuals,
        jacobian: jw,
    })
}

/// The residual with its Ω-derivative, cached for the Jacobian of the same iterate.
#[derive(Default)]
struct Cached(std::sync::Mutex<Option<(Vec<f64>, Vec<f64>)>>);

impl Cached {
    /// The steady residual at `w`, the extra equation's value, then the residual's
    /// Ω-derivative.
    fn full(&self, problem: &Problem, extra: Option<Extra>, w: &[f64]) -> Vec<f64> {
        if let Ok(guard) = self.0.lock() {
            if let Some((cw, cr)) = guard.as_ref() {
                if cw.as_slice() == w {
                    return cr.clone();
                }
            }
        }
        let (mut res, dca) = residual(problem, w);
        if let Some(e) = extra {
            res.push(e(w));
        }
        res.extend(dca);
        if let Ok(mut guard) = self.0.lock() {
            *guard = Some((w.to_vec(), res.clone()));
        }
        res
    }
}

/// The square Jacobian of Newton's `size` variables from the (2M+1)×(2M+2) Jacobian `jw` of
/// the steady equations (n = 2M + 1 rows) at `w` with residual `r`, with the extra equation's
/// row by differences (it is cheap).
fn square(
    jw: &Mat<f64>,
    w: &[f64],
    r: &[f64],
    extra: Option<Extra>,
    (n, size): (usize, usize),
) -> Mat<f64> {
    let mut a = Mat::<f64>::zeros(size, size);
    for i in 0..n {
        for k in 0..size {
            a[(i, k)] = jw[(i, k)];
        }
    }
    if let Some(e) = extra {
        let e0 = r[n];
        for k in 0..size {
            let h = 1e-7 * w[k].abs().max(1e-3);
            let mut wp = w.to_vec();
            wp[k] += h;
            a[(n, k)] = (e(&wp) - e0) / h;
        }
    }
    a
}

/// The converged state's (2M+1)×(2M+2) Jacobian: Broyden's updated one when `last` asks for it
/// (at fixed Ω the Ω column is the residual's exact Ω-derivative, the tail of `r`), else
/// computed afresh (for the state's stability: completed whatever the deadline).
fn state_jacobian(
    problem: &Problem,
    (last, updated): (FinalJacobian, Option<Mat<f64>>),
    w: &[f64],
    r: &[f64],
    (n, size): (usize, usize),
) -> Mat<f64> {
    match (last, updated) {
        (FinalJacobian::Updated, Some(a)) => {
            Mat::<f64>::from_fn(
                n,
                n + 1,
                |i, k| {
                    if k < size {
                        a[(i, k)]
                    } else {
                        r[size + i]
                    }
                },
            )
        }
        _ => jacobian(problem, w, &r[..n], &r[size..], &Deadline::none()),
    }
}

/// The unknowns at rest: positions `start`, μ = 0, Ω = `ca`.
pub fn at(start: &Meridian, ca: f64) -> SteadyUnknowns {
    SteadyUnknowns {
        meridian: start.clone(),
        multiplier: 0.0,
        capillary_number: ca,
    }
}

/// Newton from `start`, then natural continuation in Ω from `start` (the first two stages of
/// [`crate::solve::workflow::solve_steady`], without its transient fallback: safe to call from
/// within a transient).
pub fn steady_without_transient(
    problem: &Problem,
    start: &Meridian,
    opts: &NewtonOptions,
) -> Result<SteadyState, CapsimError> {
    let target = problem.capillary_number();
    // Far from the branch the line search damps to nothing: give that up early.
    let direct = NewtonOptions {
        min_damping: opts.min_damping.max(DIRECT_MIN_DAMPING),
        ..*opts
    };
    match newton(problem, &at(start, target), None, &direct) {
        Ok(s) => Ok(s),
        Err(e) if e.is_budget() => Err(e),
        Err(_) => natural_continuation(problem, start, opts),
    }
}

/// Smallest damping of the first, direct Newton solve of [`steady_without_transient`] (from
/// the reference sphere at Ω = 0.05 its first step is damped to 1/256 and it then stalls).
const DIRECT_MIN_DAMPING: f64 = 1.0 / 16.0;

/// Natural continuation in Ω from a small value up to the problem's Ω: each step predicts
/// along the branch's tangent `dw/dΩ = −J_w⁻¹ ∂F/∂Ω` (from the last state's Jacobian) and
/// corrects by Newton started from that Jacobian with Broyden updates; the increment grows by
/// [`CONTINUATION_GROWTH`] after a step and halves after a failure.
fn natural_continuation(
    problem: &Problem,
    start: &Meridian,
    opts: &NewtonOptions,
) -> Result<SteadyState, CapsimError> {
    let target = problem.capillary_number();
    let mut ca = (0.1 * target).min(0.005);
    let first = at(start, ca);
    let w = first.to_vector();
    let (res, dca) = residual(problem, &w);
    let j = jacobian(problem, &w, &res, &dca, &opts.deadline);
    let mut state = newton_near(problem, &first, None, Some(&j), FinalJacobian::Exact, opts)?;
    let mut step = ca * CONTINUATION_GROWTH;
    loop {
        let mut next_ca = ca + step;
        if next_ca > target * (1.0 - 1e-9) {
            next_ca = target;
        }
        // Near the fold the tangent grows without bound: keep the predicted displacement
        // small, or the corrector may land on the other branch or on a spurious root.
        let (guess, next_ca) = tangent_predictor(&state, next_ca);
        match newton_near(
            problem,
            &guess,
            None,
            Some(&state.jacobian),
            FinalJacobian::Exact,
            opts,
        ) {
            Ok(s) => {
                if next_ca == target {
                    return Ok(s);
                }
                state = s;
                ca = next_ca;
                step *= CONTINUATION_GROWTH;
            }
            Err(e) if e.is_budget() => return Err(e),
            Err(e) => {
                step *= 0.5;
                if step < 1e-6 * target {
                    return Err(CapsimError::NoSteadyState {
                        parameter: "Ω",
                        target,
                        reached: ca,
                        cause: e.to_string(),
                    });
                }
            }
        }
    }
}

/// Factor of the continuation's increment in Ω after a successful step.
const CONTINUATION_GROWTH: f64 = 4.0;

/// Largest node displacement (units d) that one step of [`natural_continuation`] predicts:
/// without a bound a long step can predict a shape beyond the fold, whose corrector then
/// converges to a spurious root (the case and the choice of 0.3 d: docs/defaults.md).
const MAX_PREDICTED_DISPLACEMENT: f64 = 0.3;

/// The state predicted at `to_ca` along the tangent of the branch at `state` (from its
/// Jacobian; the state itself where that system is singular), the increment shortened so that
/// no node moves by more than [`MAX_PREDICTED_DISPLACEMENT`]; returns it with its Ω.
fn tangent_predictor(state: &SteadyState, to_ca: f64) -> (SteadyUnknowns, f64) {
    let j = &state.jacobian;
    let n = j.nrows();
    let a = Mat::<f64>::from_fn(n, n, |i, k| j[(i, k)]);
    let b = Mat::<f64>::from_fn(n, 1, |i, _| -j[(i, n)]);
    let t = a.partial_piv_lu().solve(&b);
    let mut w = state.unknowns.to_vector();
    let (from_ca, mut to_ca) = (w[n], to_ca);
    if (0..n).all(|k| t[(k, 0)].is_finite()) {
        let m = state.unknowns.meridian.len();
        let largest = (0..2 * m).map(|k| t[(k, 0)].abs()).fold(0.0, f64::max);
        let most = MAX_PREDICTED_DISPLACEMENT / largest.max(f64::MIN_POSITIVE);
        if to_ca - from_ca > most {
            to_ca = from_ca + most;
        }
        for (k, wk) in w.iter_mut().take(n).enumerate() {
            *wk += (to_ca - from_ca) * t[(k, 0)];
        }
    }
    w[n] = to_ca;
    (
        SteadyUnknowns::from_vector(&w, state.unknowns.meridian.len()),
        to_ca,
    )
}
