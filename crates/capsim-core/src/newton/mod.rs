//! Damped Newton's method over closures: the residual F(w), its Jacobian J(w) and the
//! admissible set are the caller's; the solver knows nothing of capsules.
//!
//! Step: `J(w) δ = −F(w)` by LU with partial pivoting (faer), then `w ← w + α δ` with α halved
//! from 1 until the residual's 2-norm decreases (or, for a full step while far from the
//! solution, the max norm less than doubles); converged when `‖F‖_∞ < tol`.
//!
//! [`broyden_newton`] starts instead from a Jacobian computed elsewhere (a neighbouring point
//! of a branch) and updates it after every step by Broyden's rank-one formula
//! `J ← J + (ΔF − J Δw) Δwᵀ / (Δwᵀ Δw)`; a fresh Jacobian replaces it whenever a step with the
//! updated one fails to halve the residual. The solution satisfies the same `‖F‖_∞ < tol`.

use crate::error::CapsimError;
use crate::solve::budget::Deadline;
use faer::prelude::*;
use faer::Mat;

/// Settings of Newton's method.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NewtonOptions {
    /// Converged when the max-norm residual is below this (default 1e-10).
    pub tol: f64,
    /// Most iterations (default 40).
    pub max_iterations: usize,
    /// Smallest damping factor α of the line search before giving up (default 1e-3).
    pub min_damping: f64,
    /// Wall-clock limit, checked before and after every Jacobian (default none).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub deadline: Deadline,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tol: 1e-10,
            max_iterations: 40,
            min_damping: 1e-3,
            deadline: Deadline::none(),
        }
    }
}

/// A converged Newton solve.
#[derive(Debug, Clone)]
pub struct NewtonReport {
    /// The solution w*.
    pub solution: Vec<f64>,
    /// Max-norm residual before the first and after every iteration.
    pub residuals: Vec<f64>,
    /// Damped (α < 1) steps taken.
    pub damped_steps: usize,
    /// The last Jacobian used, Broyden-updated through the last step ([`broyden_newton`]
    /// only): an approximation of the Jacobian at the solution.
    pub updated_jacobian: Option<Mat<f64>>,
}

impl NewtonReport {
    /// Newton iterations made.
    pub fn iterations(&self) -> usize {
        self.residuals.len().saturating_sub(1)
    }
}

fn two_norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Max norm.
pub fn max_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, b| a.max(b.abs()))
}

/// The residual F(w) of a Newton system.
pub type Residual<'a> = &'a (dyn Fn(&[f64]) -> Vec<f64> + Sync);
/// The square Jacobian J(w), given w and F(w).
pub type Jacobian<'a> = &'a (dyn Fn(&[f64], &[f64]) -> Mat<f64> + Sync);

/// Solves `F(w) = 0` from `w0` by damped Newton: `residual(w)` is F, `jacobian(w, F(w))` the
/// square Jacobian, `admissible(w)` false for iterates the residual cannot take (the line
/// search then halves the step).
pub fn damped_newton(
    residual: Residual,
    jacobian: Jacobian,
    admissible: &dyn Fn(&[f64]) -> bool,
    w0: &[f64],
    opts: &NewtonOptions,
) -> Result<NewtonReport, CapsimError> {
    solve(residual, jacobian, admissible, w0, None, opts)
}

/// Solves `F(w) = 0` from `w0` starting from the approximate Jacobian `first` (of a nearby
/// point) with Broyden updates (see the module docs); `jacobian` supplies a fresh one when the
/// updated Jacobian stops halving the residual.
pub fn broyden_newton(
    residual: Residual,
    jacobian: Jacobian,
    admissible: &dyn Fn(&[f64]) -> bool,
    w0: &[f64],
    first: Mat<f64>,
    opts: &NewtonOptions,
) -> Result<NewtonReport, CapsimError> {
    solve(residual, jacobian, admissible, w0, Some(first), opts)
}

/// Broyden's rank-one update of `a` after the step `dw` changed the residual by `df`.
fn broyden_update(a: &mut Mat<f64>, dw: &[f64], df: &[f64]) {
    let n = dw.len();
    let dw2: f64 = dw.iter().map(|v| v * v).sum();
    if dw2 == 0.0 {
        return;
    }
    let defect: Vec<f64> = (0..n)
        .map(|i| df[i] - (0..n).map(|k| a[(i, k)] * dw[k]).sum::<f64>())
        .collect();
    for i in 0..n {
        for k in 0..n {
            a[(i, k)] += defect[i] * dw[k] / dw2;
        }
    }
}

/// Newton (`approximate` = None) or Broyden from `approximate`.
fn solve(
    residual: Residual,
    jacobian: Jacobian,
    admissible: &dyn Fn(&[f64]) -> bool,
    w0: &[f64],
    mut approximate: Option<Mat<f64>>,
    opts: &NewtonOptions,
) -> Result<NewtonReport, CapsimError> {
    let broyden = approximate.is_some();
    let mut w = w0.to_vec();
    let mut res = residual(&w);
    let mut history = vec![max_norm(&res)];
    let mut damped_steps = 0;
    for _ in 0..opts.max_iterations {
        let r0 = *history.last().expect("non-empty");
        if !r0.is_finite() {
            break;
        }
        if r0 < opts.tol {
            break;
        }
        opts.deadline.check("Newton's method")?;
        let size = w.len();
        let b = Mat::<f64>::from_fn(size, 1, |i, _| -res[i]);
        if let Some(a) = approximate.as_mut() {
            // A full step with the updated Jacobian, kept when it halves the residual.
            let delta = a.partial_piv_lu().solve(&b);
            let dw: Vec<f64> = (0..size).map(|k| delta[(k, 0)]).collect();
            let trial: Vec<f64> = (0..size).map(|k| w[k] + dw[k]).collect();
            if admissible(&trial) {
                let rt = residual(&trial);
                let rn = max_norm(&rt);
                if rn.is_finite() && rn < 0.5 * r0 {
                    let df: Vec<f64> = rt.iter().zip(&res).map(|(a, b)| a - b).collect();
                    broyden_update(a, &dw, &df);
                    w = trial;
                    res = rt;
                    history.push(rn);
                    continue;
                }
            }
        }
        let a = jacobian(&w, &res);
        opts.deadline.check("Newton's method")?;
        let delta = a.partial_piv_lu().solve(&b);
        let mut alpha = 1.0;
        loop {
            let trial: Vec<f64> = (0..size).map(|k| w[k] + alpha * delta[(k, 0)]).collect();
            if admissible(&trial) {
                let rt = residual(&trial);
                let rn = max_norm(&rt);
                // Sufficient decrease in the 2-norm (the max norm is too spiky at C¹ joints),
                // or any finite full step while far from the solution.
                let accept = rn.is_finite()
                    && (two_norm(&rt) < two_norm(&res) || (alpha == 1.0 && rn < 2.0 * r0));
                if accept {
                    if alpha < 1.0 {
                        damped_steps += 1;
                    }
                    if broyden {
                        let mut fresh = a;
                        let dw: Vec<f64> = (0..size).map(|k| alpha * delta[(k, 0)]).collect();
                        let df: Vec<f64> = rt.iter().zip(&res).map(|(a, b)| a - b).collect();
                        broyden_update(&mut fresh, &dw, &df);
                        approximate = Some(fresh);
                    }
                    w = trial;
                    res = rt;
                    history.push(rn);
                    break;
                }
            }
            alpha *= 0.5;
            if alpha < opts.min_damping {
                return Err(CapsimError::LineSearchFailed { residual: r0 });
            }
        }
    }
    let last = *history.last().expect("non-empty");
    if last < opts.tol {
        return Ok(NewtonReport {
            solution: w,
            residuals: history,
            damped_steps,
            updated_jacobian: approximate,
        });
    }
    Err(CapsimError::NewtonNotConverged {
        iterations: history.len() - 1,
        residual: last,
        tolerance: opts.tol,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// F(w) = (w₀² + w₁ − 2, w₀ − w₁²), root (1, 1), Jacobian [[2w₀, 1], [1, −2w₁]].
    fn residual(w: &[f64]) -> Vec<f64> {
        vec![w[0] * w[0] + w[1] - 2.0, w[0] - w[1] * w[1]]
    }

    fn exact(w: &[f64]) -> Mat<f64> {
        Mat::from_fn(2, 2, |i, k| match (i, k) {
            (0, 0) => 2.0 * w[0],
            (0, 1) | (1, 0) => 1.0,
            _ => -2.0 * w[1],
        })
    }

    #[test]
    fn broyden_from_a_nearby_jacobian_reaches_the_root_with_fewer_jacobians() {
        let calls = AtomicUsize::new(0);
        let jacobian = |w: &[f64], _: &[f64]| {
            calls.fetch_add(1, Ordering::Relaxed);
            exact(w)
        };
        let opts = NewtonOptions {
            tol: 1e-13,
            ..Default::default()
        };
        let start = [1.1, 0.95];
        let newton = damped_newton(&residual, &jacobian, &|_| true, &start, &opts).unwrap();
        let newton_calls = calls.swap(0, Ordering::Relaxed);
        // The Jacobian of a neighbouring point, (1.2, 0.9), as the seed.
        let seed = exact(&[1.2, 0.9]);
        let broyden = broyden_newton(&residual, &jacobian, &|_| true, &start, seed, &opts).unwrap();
        let broyden_calls = calls.load(Ordering::Relaxed);
        println!(
            "Newton: {newton_calls} Jacobians, residuals {:?}; Broyden: {broyden_calls}, {:?}",
            newton.residuals, broyden.residuals
        );
        for r in [&newton.solution, &broyden.solution] {
            assert!(
                (r[0] - 1.0).abs() < 1e-13 && (r[1] - 1.0).abs() < 1e-13,
                "{r:?}"
            );
        }
        assert!(broyden_calls < newton_calls);
        assert!(broyden.updated_jacobian.is_some() && newton.updated_jacobian.is_none());
    }
}
