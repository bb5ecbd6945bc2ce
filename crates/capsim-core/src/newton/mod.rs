//! The one damped Newton method of capsim, over a system that a discretisation implements
//! ([`NewtonSystem`]: the residual F(w) with its measure of convergence, the admissible set, the
//! linear solve of the Jacobian at w behind [`LinearSolve`]: a dense LU of an assembled
//! Jacobian or GMRES over its products; cf. diffsol-nl's `newton.rs`). The solver knows
//! nothing of capsules.
//!
//! Step: `J(w) δ = −F(w)`, then `w ← w + α δ` with α halved from 1 until the residual's 2-norm
//! decreases (or, for a full step while far from the solution, the measure grows less than
//! [`NewtonSystem::full_step_growth`]), down to `min_damping`; converged when the measure of
//! F (its max norm unless the system says otherwise) is below `tol`.
//!
//! [`broyden_newton`] starts instead from a Jacobian computed elsewhere (a neighbouring point
//! of a branch) and updates it after every step by Broyden's rank-one formula
//! `J ← J + (ΔF − J Δw) Δwᵀ / (Δwᵀ Δw)`; a fresh Jacobian replaces it whenever a step with the
//! updated one fails to halve the residual. The solution satisfies the same test.

pub mod gmres;
pub mod linear;

use crate::budget::Deadline;
use crate::error::CapsimError;
use faer::Mat;
pub use linear::{DenseLu, Gmres, LinearSolution, LinearSolve};

/// Settings of Newton's method.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NewtonOptions {
    /// Converged when the residual's measure (its max norm by default) is below this
    /// (default 1e-10).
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

/// The work of a Newton solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NewtonStatistics {
    /// Evaluations of the residual by Newton itself (the start and the line search's trials).
    pub residual_evaluations: usize,
    /// Jacobians linearised (assembled, or set up as products).
    pub jacobians: usize,
    /// Jacobian–vector products of the iterative linear solves.
    pub linear_products: usize,
}

/// A Newton solve: the last iterate (the solution when converged) and its history.
#[derive(Debug, Clone)]
pub struct NewtonReport {
    /// The last iterate w (the solution w* when converged).
    pub solution: Vec<f64>,
    /// The residual's measure before the first and after every iteration.
    pub residuals: Vec<f64>,
    /// Damped (α < 1) steps taken.
    pub damped_steps: usize,
    /// The last Jacobian used, Broyden-updated through the last step ([`broyden_newton`]
    /// only): an approximation of the Jacobian at the solution.
    pub updated_jacobian: Option<Mat<f64>>,
    /// F at the last iterate.
    pub residual: Vec<f64>,
    /// The last linear solve's relative residual (0 for a direct solve).
    pub linear_residual: f64,
    /// The work done.
    pub statistics: NewtonStatistics,
}

impl NewtonReport {
    /// Newton iterations made.
    pub fn iterations(&self) -> usize {
        self.residuals.len().saturating_sub(1)
    }
}

/// A Newton solve that did not converge: why, and where it stopped.
#[derive(Debug, Clone)]
pub struct NewtonFailure {
    /// Why: not converged in the iterations, the line search, or a budget.
    pub error: CapsimError,
    /// The iterate where it stopped, with its history.
    pub last: Box<NewtonReport>,
}

/// F(w) with its measure of convergence.
#[derive(Debug, Clone)]
pub struct Residual {
    /// F(w).
    pub values: Vec<f64>,
    /// The measure compared with the tolerance (the max norm of `values` by default).
    pub measure: f64,
}

impl Residual {
    /// F with its max norm as the measure.
    pub fn max_norm(values: Vec<f64>) -> Self {
        let measure = max_norm(&values);
        Residual { values, measure }
    }
}

/// A system `F(w) = 0` as a discretisation gives it to [`solve`].
pub trait NewtonSystem {
    /// F(w) with its measure.
    fn residual(&self, w: &[f64]) -> Residual;

    /// False for iterates the residual cannot take (the line search then halves the step).
    fn admissible(&self, _w: &[f64]) -> bool {
        true
    }

    /// The solver of `J(w) δ = b`, given w and F(w).
    fn linearise<'s>(&'s self, w: &[f64], f: &Residual) -> Box<dyn LinearSolve + 's>;

    /// A full step is accepted, though the 2-norm grows, while the measure grows by less than
    /// this factor (far from the solution); `None`: only decrease is accepted (default 2).
    fn full_step_growth(&self) -> Option<f64> {
        Some(2.0)
    }

    /// Whether F(w) solves the system to `tol` (default: its measure is below `tol`).
    fn converged(&self, f: &Residual, tol: f64) -> bool {
        f.measure < tol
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
pub type ResidualFn<'a> = &'a (dyn Fn(&[f64]) -> Vec<f64> + Sync);
/// The square Jacobian J(w), given w and F(w).
pub type JacobianFn<'a> = &'a (dyn Fn(&[f64], &[f64]) -> Mat<f64> + Sync);

/// A dense system given by closures: its measure the max norm, its Jacobian assembled.
struct Closures<'a> {
    residual: ResidualFn<'a>,
    jacobian: JacobianFn<'a>,
    admissible: &'a dyn Fn(&[f64]) -> bool,
}

impl NewtonSystem for Closures<'_> {
    fn residual(&self, w: &[f64]) -> Residual {
        Residual::max_norm((self.residual)(w))
    }

    fn admissible(&self, w: &[f64]) -> bool {
        (self.admissible)(w)
    }

    fn linearise<'s>(&'s self, w: &[f64], f: &Residual) -> Box<dyn LinearSolve + 's> {
        Box::new(DenseLu::new((self.jacobian)(w, &f.values)))
    }
}

/// Solves `F(w) = 0` from `w0` by damped Newton: `residual(w)` is F, `jacobian(w, F(w))` the
/// square Jacobian, `admissible(w)` false for iterates the residual cannot take (the line
/// search then halves the step).
pub fn damped_newton(
    residual: ResidualFn,
    jacobian: JacobianFn,
    admissible: &dyn Fn(&[f64]) -> bool,
    w0: &[f64],
    opts: &NewtonOptions,
) -> Result<NewtonReport, CapsimError> {
    let system = Closures {
        residual,
        jacobian,
        admissible,
    };
    solve(&system, w0, None, opts).map_err(|f| f.error)
}

/// The start of Broyden's method: an approximate Jacobian (of a nearby point) and the decrease
/// of the residual's measure a Broyden step must reach to be kept.
#[derive(Debug, Clone)]
pub struct Broyden {
    /// The approximate Jacobian.
    pub jacobian: Mat<f64>,
    /// A step is kept when the residual's measure falls below this fraction of the last
    /// (in (0, 1); past it a fresh Jacobian is taken).
    pub decrease: f64,
}

impl Broyden {
    /// A start whose steps must halve the residual.
    pub fn halving(jacobian: Mat<f64>) -> Self {
        Broyden {
            jacobian,
            decrease: 0.5,
        }
    }
}

/// Solves `F(w) = 0` from `w0` starting from `first`'s approximate Jacobian with Broyden
/// updates (see the module docs); `jacobian` supplies a fresh one when the updated Jacobian
/// stops reducing the residual by `first.decrease`.
pub fn broyden_newton(
    residual: ResidualFn,
    jacobian: JacobianFn,
    admissible: &dyn Fn(&[f64]) -> bool,
    w0: &[f64],
    first: Broyden,
    opts: &NewtonOptions,
) -> Result<NewtonReport, CapsimError> {
    let system = Closures {
        residual,
        jacobian,
        admissible,
    };
    solve(&system, w0, Some(first), opts).map_err(|f| f.error)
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

/// The state of a solve between iterations.
struct Iterate {
    w: Vec<f64>,
    res: Residual,
    report: NewtonReport,
}

impl Iterate {
    /// The start w0 with its residual (one evaluation).
    fn start(w0: &[f64], res: Residual) -> Self {
        Iterate {
            report: NewtonReport {
                solution: Vec::new(),
                residuals: vec![res.measure],
                damped_steps: 0,
                updated_jacobian: None,
                residual: Vec::new(),
                linear_residual: 0.0,
                statistics: NewtonStatistics {
                    residual_evaluations: 1,
                    ..Default::default()
                },
            },
            w: w0.to_vec(),
            res,
        }
    }

    fn take(&mut self, w: Vec<f64>, res: Residual) {
        self.report.residuals.push(res.measure);
        (self.w, self.res) = (w, res);
    }

    fn finish(mut self) -> NewtonReport {
        self.report.solution = self.w;
        self.report.residual = self.res.values;
        self.report
    }

    fn fail(self, error: CapsimError) -> NewtonFailure {
        NewtonFailure {
            error,
            last: Box::new(self.finish()),
        }
    }
}

/// Newton on `system` from `w0` (`approximate` = None) or Broyden from `approximate` (the
/// system's linear solve must then be dense).
pub fn solve(
    system: &dyn NewtonSystem,
    w0: &[f64],
    approximate: Option<Broyden>,
    opts: &NewtonOptions,
) -> Result<NewtonReport, NewtonFailure> {
    let broyden = approximate.is_some();
    let decrease = approximate.as_ref().map_or(0.5, |b| b.decrease);
    let mut approximate = approximate.map(|b| b.jacobian);
    let mut it = Iterate::start(w0, system.residual(w0));
    for _ in 0..opts.max_iterations {
        let r0 = it.res.measure;
        if !r0.is_finite() || system.converged(&it.res, opts.tol) {
            break;
        }
        if let Err(e) = opts.deadline.check("Newton's method") {
            return Err(it.fail(e));
        }
        let minus: Vec<f64> = it.res.values.iter().map(|v| -v).collect();
        if let Some(a) = approximate.as_mut() {
            if broyden_step(system, (a, decrease), &minus, &mut it) {
                continue;
            }
        }
        let mut linear = system.linearise(&it.w, &it.res);
        it.report.statistics.jacobians += 1;
        if let Err(e) = opts.deadline.check("Newton's method") {
            return Err(it.fail(e));
        }
        let step = linear.solve(&minus);
        it.report.statistics.linear_products += step.products;
        it.report.linear_residual = step.relative_residual;
        let delta = step.solution;
        let Some((alpha, trial, rt)) = line_search(system, &mut it, &delta, opts.min_damping)
        else {
            return Err(it.fail(CapsimError::LineSearchFailed { residual: r0 }));
        };
        if alpha < 1.0 {
            it.report.damped_steps += 1;
        }
        if broyden {
            approximate = linear.into_matrix().map(|mut fresh| {
                let dw: Vec<f64> = delta.iter().map(|d| alpha * d).collect();
                let df: Vec<f64> = rt
                    .values
                    .iter()
                    .zip(&it.res.values)
                    .map(|(a, b)| a - b)
                    .collect();
                broyden_update(&mut fresh, &dw, &df);
                fresh
            });
        }
        it.take(trial, rt);
    }
    it.report.updated_jacobian = approximate;
    let last = it.res.measure;
    if system.converged(&it.res, opts.tol) {
        return Ok(it.finish());
    }
    let error = CapsimError::NewtonNotConverged {
        iterations: it.report.iterations(),
        residual: last,
        tolerance: opts.tol,
    };
    Err(it.fail(error))
}

/// The damped step along δ from the iterate: α halved from 1 until the residual's 2-norm
/// decreases (the max norm is too spiky at C¹ joints), or, for the full step while far from the
/// solution, its measure grows by less than [`NewtonSystem::full_step_growth`]; the accepted
/// (α, w + αδ, F), or None once α falls below `min_damping`.
fn line_search(
    system: &dyn NewtonSystem,
    it: &mut Iterate,
    delta: &[f64],
    min_damping: f64,
) -> Option<(f64, Vec<f64>, Residual)> {
    let r0 = it.res.measure;
    let mut alpha = 1.0;
    loop {
        let trial: Vec<f64> = (0..delta.len())
            .map(|k| it.w[k] + alpha * delta[k])
            .collect();
        if system.admissible(&trial) {
            let rt = system.residual(&trial);
            it.report.statistics.residual_evaluations += 1;
            let rn = rt.measure;
            let far = alpha == 1.0 && system.full_step_growth().is_some_and(|g| rn < g * r0);
            if rn.is_finite() && (two_norm(&rt.values) < two_norm(&it.res.values) || far) {
                return Some((alpha, trial, rt));
            }
        }
        alpha *= 0.5;
        if alpha < min_damping {
            return None;
        }
    }
}

/// A full step with the Broyden-updated Jacobian `a`, kept (and `a` updated) when it reduces
/// the residual's measure below `decrease` times the last.
fn broyden_step(
    system: &dyn NewtonSystem,
    (a, decrease): (&mut Mat<f64>, f64),
    minus: &[f64],
    it: &mut Iterate,
) -> bool {
    let dw = DenseLu::solve_with(a, minus);
    let trial: Vec<f64> = it.w.iter().zip(&dw).map(|(w, d)| w + d).collect();
    if !system.admissible(&trial) {
        return false;
    }
    let rt = system.residual(&trial);
    it.report.statistics.residual_evaluations += 1;
    if !(rt.measure.is_finite() && rt.measure < decrease * it.res.measure) {
        return false;
    }
    let df: Vec<f64> = rt
        .values
        .iter()
        .zip(&it.res.values)
        .map(|(a, b)| a - b)
        .collect();
    broyden_update(a, &dw, &df);
    it.take(trial, rt);
    true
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
        let seed = Broyden::halving(seed);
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
