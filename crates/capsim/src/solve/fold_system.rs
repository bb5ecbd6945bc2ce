//! The fold as the solution of an extended system (Griewank & Reddien 1984, *SIAM J. Numer.
//! Anal.* 21, 176; the bordered form of Moore–Spence), polished by Newton from the
//! maximisation's best point ([`crate::solve::fold`]).
//!
//! At fixed Ω the steady equations `F(w; Ω) = 0`, w = (y, μ), are square (n = 2M + 1) with
//! Jacobian A = ∂F/∂w. With border vectors b, c (approximate left and right null vectors of A,
//! fixed during the iteration) the bordered systems
//!
//! ```text
//! [A  b] [φ]   [0]        [Aᵀ c] [ψ]   [0]
//! [cᵀ 0] [g] = [1] ,      [bᵀ 0] [h] = [1]
//! ```
//!
//! define the test function g(w, Ω), zero exactly where A is singular (φ its null vector), with
//! `∂g/∂w_k = −ψᵀ (∂A/∂w_k) φ` and `∂g/∂Ω = −ψᵀ (∂A/∂Ω) φ`. By the symmetry of second
//! derivatives `(∂A/∂w_k) φ` is the k-th column of the derivative of A along φ, and
//! `(∂A/∂Ω) φ` the derivative of `∂F/∂Ω` along φ: central differences of two Jacobians and two
//! Ω-derivatives at w ± εφ, accurate to ε² ≈ 1e-10 with the linearised-velocity Jacobian
//! ([`crate::solve::jacobian`]; with difference Jacobians the test function is biased, so the
//! system is refused there). Newton on `[F; g] = 0` in (w, Ω) converges quadratically to the
//! fold: Ω_c with a residual, not a bracket.

use crate::error::CapsimError;
use crate::problem::Problem;
use crate::solve::budget::Deadline;
use crate::solve::equations::{residual, SteadyUnknowns};
use crate::solve::jacobian::jacobian;
use crate::solve::jacobian::velocity_jacobian;
use faer::prelude::*;
use faer::Mat;

/// Step of the directional differences along φ (|c·φ| = 1, c a unit vector).
const DIRECTION_STEP: f64 = 1e-5;
/// Most Newton iterations on the extended system.
const MAX_ITERATIONS: usize = 12;
/// Converged when max |F| is below this (above the velocity evaluation's round-off floor:
/// docs/defaults.md) and the Newton step below [`STEP_TOLERANCE`].
pub const FOLD_TOLERANCE: f64 = 1e-9;
/// Largest last Newton step (node positions, and Ω relative to Ω) of a converged fold. At a
/// flat fold the test function pins the position along the branch only to the accuracy of the
/// Jacobian over the curvature, where the steps stagnate (docs/defaults.md), so D at the fold
/// carries about that, Ω_c (second order there) far less.
pub const STEP_TOLERANCE: f64 = 1e-7;

/// The fold from the extended system.
#[derive(Debug, Clone)]
pub struct FoldSolution {
    /// The steady state at the fold (its Ω is Ω_c).
    pub unknowns: SteadyUnknowns,
    /// The null vector φ of ∂F/∂w there, normalised to max |φ_k| = 1 over the positions.
    pub null_vector: Vec<f64>,
    /// Per iteration, the larger of max |F| and of the Newton step (positions, and Ω relative
    /// to Ω); the last has max |F| < [`FOLD_TOLERANCE`] and the step < [`STEP_TOLERANCE`].
    pub residuals: Vec<f64>,
}

/// The square Jacobian A = ∂F/∂w (n × n) and ∂F/∂Ω at the full unknowns `full` = (w, Ω).
fn jacobians(problem: &Problem, full: &[f64]) -> (Vec<f64>, Mat<f64>, Vec<f64>) {
    let n = full.len() - 1;
    let (res, dca) = residual(problem, full);
    let j = jacobian(problem, full, &res, &dca, &Deadline::none());
    (res, Mat::from_fn(n, n, |i, k| j[(i, k)]), dca)
}

/// The bordered matrix `[[A, b], [cᵀ, 0]]`.
fn bordered(a: &Mat<f64>, b: &[f64], c: &[f64]) -> Mat<f64> {
    let n = a.nrows();
    Mat::from_fn(n + 1, n + 1, |i, k| match (i < n, k < n) {
        (true, true) => a[(i, k)],
        (true, false) => b[i],
        (false, true) => c[k],
        (false, false) => 0.0,
    })
}

/// The last unit vector solve of a bordered matrix (or of its transpose): (vector, scalar).
fn last_column_solve(m: &Mat<f64>, transpose: bool) -> (Vec<f64>, f64) {
    let n = m.nrows() - 1;
    let rhs = Mat::from_fn(n + 1, 1, |i, _| if i == n { 1.0 } else { 0.0 });
    let lu = m.partial_piv_lu();
    let x = if transpose {
        lu.solve_transpose(&rhs)
    } else {
        lu.solve(&rhs)
    };
    ((0..n).map(|i| x[(i, 0)]).collect(), x[(n, 0)])
}

/// Unit approximate null vectors (right, left) of A by three steps of inverse iteration.
fn null_vectors(a: &Mat<f64>) -> (Vec<f64>, Vec<f64>) {
    let n = a.nrows();
    let lu = a.partial_piv_lu();
    let unit = |v: Mat<f64>| {
        let s = (0..n).map(|i| v[(i, 0)] * v[(i, 0)]).sum::<f64>().sqrt();
        Mat::from_fn(n, 1, |i, _| v[(i, 0)] / s)
    };
    let (mut r, mut l) = (
        Mat::from_fn(n, 1, |_, _| 1.0),
        Mat::from_fn(n, 1, |_, _| 1.0),
    );
    for _ in 0..3 {
        r = unit(lu.solve(&r));
        l = unit(lu.solve_transpose(&l));
    }
    (
        (0..n).map(|i| r[(i, 0)]).collect(),
        (0..n).map(|i| l[(i, 0)]).collect(),
    )
}

fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Newton on the extended system from `start` (a steady state near the fold). Fails when the
/// linearised-velocity Jacobian is not available, on a non-finite or growing residual, or when
/// the iterations run out.
pub fn solve_fold_system(
    problem: &Problem,
    start: &SteadyUnknowns,
) -> Result<FoldSolution, CapsimError> {
    let m = problem.nodes();
    let not_converged = |iterations: usize, residual: f64| CapsimError::NewtonNotConverged {
        iterations,
        residual,
        tolerance: FOLD_TOLERANCE,
    };
    if velocity_jacobian(problem, &start.meridian, start.capillary_number).is_none() {
        return Err(not_converged(0, f64::NAN));
    }
    let n = 2 * m + 1;
    let mut full = start.to_vector();
    let (_, a0, _) = jacobians(problem, &full);
    let (c, b) = null_vectors(&a0);
    let mut residuals = vec![];
    for iteration in 0..MAX_ITERATIONS {
        let (res, a, dca) = jacobians(problem, &full);
        let border = bordered(&a, &b, &c);
        let (phi, g) = last_column_solve(&border, false);
        let (psi, _) = last_column_solve(&border, true);
        // Derivatives of A and ∂F/∂Ω along φ, by central differences.
        let along = |d: f64| {
            let mut w = full.clone();
            for k in 0..n {
                w[k] += d * phi[k];
            }
            jacobians(problem, &w)
        };
        let h = DIRECTION_STEP;
        let ((_, ap, dp), (_, am, dm)) = (along(h), along(-h));
        let mut grad = vec![0.0; n + 1];
        for k in 0..n {
            grad[k] = -(0..n)
                .map(|i| psi[i] * (ap[(i, k)] - am[(i, k)]))
                .sum::<f64>()
                / (2.0 * h);
        }
        grad[n] = -(0..n).map(|i| psi[i] * (dp[i] - dm[i])).sum::<f64>() / (2.0 * h);
        let system = Mat::from_fn(n + 1, n + 1, |i, k| match (i < n, k < n) {
            (true, true) => a[(i, k)],
            (true, false) => dca[i],
            (false, _) => grad[k],
        });
        let rhs = Mat::from_fn(n + 1, 1, |i, _| if i < n { -res[i] } else { -g });
        let step = system.partial_piv_lu().solve(&rhs);
        // The residual of F and the Newton step in the positions and Ω (relative to Ω): the
        // test function g has no natural scale, its step does.
        let moved = max_abs((0..2 * m).map(|k| step[(k, 0)])).max((step[(n, 0)] / full[n]).abs());
        let defect = max_abs(res.iter().copied());
        let r = defect.max(moved);
        residuals.push(r);
        for k in 0..=n {
            full[k] += step[(k, 0)];
        }
        if defect < FOLD_TOLERANCE && moved < STEP_TOLERANCE {
            let positions = max_abs(phi[..2 * m].iter().copied());
            let sign = if phi[..2 * m].iter().sum::<f64>() < 0.0 {
                -1.0
            } else {
                1.0
            };
            return Ok(FoldSolution {
                unknowns: SteadyUnknowns::from_vector(&full, m),
                null_vector: phi.iter().map(|v| sign * v / positions).collect(),
                residuals,
            });
        }
        if !r.is_finite() || (iteration > 2 && r > 2.0 * residuals[iteration - 1]) {
            return Err(not_converged(iteration, r));
        }
    }
    Err(not_converged(
        MAX_ITERATIONS,
        *residuals.last().unwrap_or(&f64::NAN),
    ))
}
