//! The steady branch by pseudo-arclength continuation in Ω, with the stability of every point
//! and the fold (the critical capillary number Ω_c beyond which no steady shape exists: the
//! paper's burst), refined by [`crate::solve::fold`] (the maximum of Ω over the pole position).
//!
//! Unknowns `w = (y, μ, Ω)` ([`SteadyUnknowns`]); the corrector adds the arclength equation
//! `⟨w − w_pred, τ⟩ = 0` with the secant tangent τ in the metric
//! `⟨a, b⟩ = Σ_y a b / (2M) + θ² a_Ω b_Ω` (θ = 10). The fold is detected when the Ω component of
//! the tangent changes sign.

use crate::error::CapsimError;
use crate::observables::Observables;
use crate::problem::Problem;
pub use crate::solve::branch::{Branch, BranchEnd, BranchPoint};
use crate::solve::fold::refine_fold;
use crate::solve::newton::NewtonOptions;
use crate::solve::stability::unstable_modes;
use crate::solve::steady::{newton_near, FinalJacobian, SteadyState, SteadyUnknowns};
use crate::solve::workflow::solve_steady;
use faer::Mat;

/// Settings of the continuation.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContinuationOptions {
    /// First capillary number of the branch (default 0.002; the second point is at twice it).
    pub ca_start: f64,
    /// Give up looking for a fold beyond this Ω (default 0.5).
    pub ca_max: f64,
    /// Stop once the max stretch ([`crate::observables::max_stretch`]) passes this (default 4).
    pub stretch_limit: f64,
    /// Points to follow on the unstable branch after the fold (default 4).
    pub points_after_fold: usize,
    /// Largest arclength step (default 0.08).
    pub max_step: f64,
    /// Most points on the branch (default 400).
    pub max_points: usize,
    /// Compute the stability (number of unstable modes) of every point (default true). It
    /// costs a finite-difference Jacobian per point; without it the correctors carry their
    /// Broyden-updated Jacobians and `unstable_modes` is `None` (the fold needs only the sign
    /// of dΩ/ds).
    pub stability: bool,
    /// Newton settings of the corrector.
    pub newton: NewtonOptions,
}

impl ContinuationOptions {
    /// The default options searching up to `ca_max`, every Newton solve under `deadline`.
    pub fn bounded(ca_max: f64, deadline: crate::solve::budget::Deadline) -> Self {
        ContinuationOptions {
            ca_max,
            newton: NewtonOptions {
                deadline,
                ..Default::default()
            },
            ..Default::default()
        }
    }
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        ContinuationOptions {
            ca_start: 0.002,
            ca_max: 0.5,
            stretch_limit: 4.0,
            points_after_fold: 4,
            max_step: 0.08,
            max_points: 400,
            stability: true,
            newton: NewtonOptions::default(),
        }
    }
}

const THETA: f64 = 10.0;

fn metric_dot(a: &[f64], b: &[f64], m: usize) -> f64 {
    let ys: f64 = (0..2 * m).map(|k| a[k] * b[k]).sum::<f64>() / (2 * m) as f64;
    ys + THETA * THETA * a[2 * m + 1] * b[2 * m + 1]
}

fn secant(w1: &[f64], w0: &[f64], m: usize) -> (Vec<f64>, f64) {
    let mut d: Vec<f64> = w1.iter().zip(w0).map(|(a, b)| a - b).collect();
    d[2 * m] = 0.0;
    let n = metric_dot(&d, &d, m).sqrt();
    (d.iter().map(|v| v / n).collect(), n)
}

fn point_from(problem: &Problem, state: &SteadyState, slope: f64, stability: bool) -> BranchPoint {
    let u = &state.unknowns;
    let o = Observables::of(problem, &u.meridian);
    BranchPoint {
        ca: u.capillary_number,
        deformation: o.deformation,
        max_stretch: o.max_stretch,
        equator_tension: o.equator_tension,
        unstable_modes: if stability {
            unstable_modes(problem, state).ok()
        } else {
            None
        },
        multiplier: u.multiplier,
        ca_slope: slope,
        meridian: u.meridian.clone(),
    }
}

/// The first two points of the branch, at Ω = `ca_start` and twice that: the first by the
/// robust steady solver (it falls back on natural continuation when Newton from the reference
/// shape fails, e.g. for disks), the second from the first, with its Jacobian as the Broyden
/// seed (the robust solver if that fails).
fn first_two(
    problem: &Problem,
    opts: &ContinuationOptions,
) -> Result<(SteadyState, SteadyState), CapsimError> {
    let reference = problem.reference_meridian();
    let first = solve_steady(
        &problem.with_capillary_number(opts.ca_start),
        reference,
        &opts.newton,
    )?;
    let second_problem = problem.with_capillary_number(2.0 * opts.ca_start);
    let from_first = SteadyUnknowns {
        capillary_number: 2.0 * opts.ca_start,
        ..first.unknowns.clone()
    };
    let second = match newton_near(
        &second_problem,
        &from_first,
        None,
        Some(&first.jacobian),
        FinalJacobian::Exact,
        &opts.newton,
    ) {
        Ok(s) => s,
        Err(e) if e.is_budget() => return Err(e),
        Err(_) => solve_steady(&second_problem, first.meridian(), &opts.newton)?,
    };
    Ok((first, second))
}

/// The pseudo-arclength step `step` along `tangent` from `current`, corrected by Newton with
/// the arclength condition from the Jacobian `near`; `Ok(None)` when the corrector fails (the
/// step is then halved).
fn corrected(
    problem: &Problem,
    (current, tangent): (&[f64], &[f64]),
    step: f64,
    near: &Mat<f64>,
    opts: &ContinuationOptions,
) -> Result<Option<SteadyState>, CapsimError> {
    let m = problem.nodes();
    let predicted: Vec<f64> = current
        .iter()
        .zip(tangent)
        .map(|(c, t)| c + step * t)
        .collect();
    let t_fixed = tangent.to_vec();
    let p_fixed = predicted.clone();
    let arclength = move |w: &[f64]| {
        let d: Vec<f64> = w.iter().zip(&p_fixed).map(|(a, b)| a - b).collect();
        metric_dot(&d, &t_fixed, w.len() / 2 - 1)
    };
    let start = SteadyUnknowns::from_vector(&predicted, m);
    let last = if opts.stability {
        FinalJacobian::Exact
    } else {
        FinalJacobian::Updated
    };
    match newton_near(
        problem,
        &start,
        Some(&arclength),
        Some(near),
        last,
        &opts.newton,
    ) {
        Ok(state) => Ok(Some(state)),
        Err(e) if e.is_budget() => Err(e),
        Err(_) => Ok(None),
    }
}

/// The stopping rule of the continuation after each new point, if one applies.
fn stop(
    points: &[BranchPoint],
    fold_index: Option<usize>,
    opts: &ContinuationOptions,
) -> Option<BranchEnd> {
    let last = points.last().expect("non-empty");
    if let Some(f) = fold_index {
        if points.len() - f >= opts.points_after_fold {
            return Some(BranchEnd::PastFold(opts.points_after_fold));
        }
    }
    if last.max_stretch > opts.stretch_limit {
        return Some(BranchEnd::StretchLimit {
            stretch: last.max_stretch,
            limit: opts.stretch_limit,
        });
    }
    if last.ca > opts.ca_max {
        return Some(BranchEnd::CaMax(opts.ca_max));
    }
    if points.len() > opts.max_points {
        return Some(BranchEnd::TooManyPoints(opts.max_points));
    }
    None
}

/// Traces the steady branch from Ω = `ca_start` through the fold. `observe` sees every point.
pub fn trace_branch(
    problem: &Problem,
    opts: &ContinuationOptions,
    observe: &mut dyn FnMut(&BranchPoint),
) -> Result<Branch, CapsimError> {
    let m = problem.nodes();
    let (first, second) = first_two(problem, opts)?;
    let wa = first.unknowns.to_vector();
    let wb = second.unknowns.to_vector();
    let (mut tangent, mut step) = secant(&wb, &wa, m);
    let mut points = vec![point_from(
        problem,
        &first,
        tangent[2 * m + 1],
        opts.stability,
    )];
    observe(&points[0]);
    let mut current = wa;
    // The Jacobian of the last converged point: the corrector's first, Broyden-updated one.
    let mut near = second.jacobian.clone();
    let mut fold_index: Option<usize> = None;
    let end = loop {
        let Some(state) = corrected(problem, (&current, &tangent), step, &near, opts)? else {
            step *= 0.5;
            if step < 1e-6 {
                break BranchEnd::StepCollapsed;
            }
            continue;
        };
        let w = state.unknowns.to_vector();
        let (new_tangent, _) = secant(&w, &current, m);
        let point = point_from(problem, &state, new_tangent[2 * m + 1], opts.stability);
        observe(&point);
        let passed_fold =
            fold_index.is_none() && new_tangent[2 * m + 1] < 0.0 && tangent[2 * m + 1] > 0.0;
        points.push(point);
        if passed_fold {
            fold_index = Some(points.len() - 1);
        }
        current = w;
        tangent = new_tangent;
        near = state.jacobian;
        if state.residuals.len() <= 4 {
            step = (step * 1.5).min(opts.max_step);
        }
        if let Some(end) = stop(&points, fold_index, opts) {
            break end;
        }
    };
    let fold = match fold_index {
        Some(f) => Some(refine_fold(problem, &points, f, &opts.newton)?),
        None => None,
    };
    Ok(Branch { points, fold, end })
}
