//! Linear stability of a steady state: the eigenvalues of the linearised dynamics restricted
//! to volume-preserving perturbations (which removes the neutral mode of the inflated family).
//! For a capsule the velocity Jacobian ∂v/∂y, for a drop ∂(v·n)/∂ξ with ξ the normal
//! displacements; both read off the Newton Jacobian at the steady state. At λ ≠ 1 the velocity is
//! `A_λ⁻¹ b(y)` and `b = 0` at a capsule's steady state, so the Jacobian is `A_λ⁻¹ ∂b/∂y`: the
//! generalised eigenproblem `∂b/∂y x = μ A_λ x`, solved in this form.

use crate::error::CapsimError;
use crate::problem::Problem;
use crate::solve::equations::SteadyState;
use faer::prelude::*;
use faer::Mat;

/// Number of eigenvalues of the linearised dynamics with positive real part at a steady state
/// (0: stable; 1 past a fold).
pub fn unstable_modes(problem: &Problem, state: &SteadyState) -> Result<usize, CapsimError> {
    let eig = eigenvalues(problem, state)?;
    let scale = eig.iter().fold(0.0f64, |s, z| s.max(z.0.abs()));
    Ok(eig.iter().filter(|z| z.0 > 1e-9 * scale).count())
}

/// The eigenvalue of the linearised dynamics with the largest real part, (re, im) in units G:
/// for a stable state, the rate at which the transient approaches it (`e^{re·t}`).
pub fn leading_eigenvalue(
    problem: &Problem,
    state: &SteadyState,
) -> Result<(f64, f64), CapsimError> {
    let eig = eigenvalues(problem, state)?;
    eig.into_iter()
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .ok_or(CapsimError::EigenSolverFailed { size: 0 })
}

/// The slowest mode of a stable capsule's linearised dynamics: its real eigenvalue μ₁ (units G)
/// and eigenvector as node displacements `(δx₀..δx_{M−1}, δr₀..δr_{M−1})`, volume-preserving,
/// scaled to a max norm of 1. By inverse iteration on the reduced matrix with the shift
/// μ₁(1 + 1e-9). Capsules only (a drop's modes are normal displacements).
pub fn slowest_mode(
    problem: &Problem,
    state: &SteadyState,
) -> Result<(f64, Vec<f64>), CapsimError> {
    let (re, _) = leading_eigenvalue(problem, state)?;
    let (a, g, nu) = dynamics(problem, state);
    let (q, reduced) = reduced_matrix(&a, &g, &nu);
    let k = reduced.nrows();
    let shift = re * (1.0 + 1e-9);
    let shifted = Mat::<f64>::from_fn(k, k, |i, j| {
        reduced[(i, j)] - if i == j { shift } else { 0.0 }
    });
    let lu = shifted.partial_piv_lu();
    let mut x = Mat::<f64>::from_fn(k, 1, |i, _| 1.0 + 0.1 * i as f64);
    for _ in 0..4 {
        x = lu.solve(&x);
        let norm = (0..k).fold(0.0f64, |s, i| s.max(x[(i, 0)].abs()));
        if !norm.is_finite() || norm == 0.0 {
            return Err(CapsimError::EigenSolverFailed { size: k });
        }
        x = Mat::<f64>::from_fn(k, 1, |i, _| x[(i, 0)] / norm);
    }
    let u = &q * &x;
    let n = u.nrows();
    let norm = (0..n).fold(0.0f64, |s, i| s.max(u[(i, 0)].abs()));
    Ok((re, (0..n).map(|i| u[(i, 0)] / norm).collect()))
}

/// Eigenvalues (re, im) of the linearised dynamics on volume-preserving perturbations.
fn eigenvalues(problem: &Problem, state: &SteadyState) -> Result<Vec<(f64, f64)>, CapsimError> {
    let (a, g, nu) = dynamics(problem, state);
    reduced_eigenvalues(&a, &g, &nu)
}

/// The dynamics Jacobian A, the volume gradient g and the multiplier direction ν of a steady
/// state in its coordinates (positions for a capsule, normal displacements for a drop).
fn dynamics(problem: &Problem, state: &SteadyState) -> (Mat<f64>, Vec<f64>, Vec<f64>) {
    let m = problem.nodes();
    let j = &state.jacobian;
    let y = state.meridian();
    let geom = crate::geometry::Geometry::new(problem.discretization(), &y.x, &y.r);
    // Dynamics Jacobian A, volume gradient g and multiplier direction ν in the chosen coordinates.
    if problem.is_fluid() {
        // Normal displacements ξ_j: y = y₀ + ξ_j n_j.
        let a = Mat::<f64>::from_fn(m, m, |i, k| {
            j[(i, k)] * geom.normal[k].0 + j[(i, m + k)] * geom.normal[k].1
        });
        let g: Vec<f64> = (0..m)
            .map(|k| j[(2 * m, k)] * geom.normal[k].0 + j[(2 * m, m + k)] * geom.normal[k].1)
            .collect();
        (a, g, vec![1.0; m])
    } else {
        let a = Mat::<f64>::from_fn(2 * m, 2 * m, |i, k| j[(i, k)]);
        let g: Vec<f64> = (0..2 * m).map(|k| j[(2 * m, k)]).collect();
        let nu: Vec<f64> = (0..2 * m)
            .map(|k| {
                if k < m {
                    geom.normal[k].0
                } else {
                    geom.normal[k - m].1
                }
            })
            .collect();
        (a, g, nu)
    }
}

/// Eigenvalues (re, im) of `P A` on the subspace g·u = 0, P = I − ν gᵀ/(g·ν).
fn reduced_eigenvalues(
    a: &Mat<f64>,
    g: &[f64],
    nu: &[f64],
) -> Result<Vec<(f64, f64)>, CapsimError> {
    let (_, reduced) = reduced_matrix(a, g, nu);
    let n = reduced.nrows();
    let eig = reduced
        .eigenvalues()
        .map_err(|_| CapsimError::EigenSolverFailed { size: n })?;
    Ok(eig.iter().map(|z| (z.re, z.im)).collect())
}

/// A basis Q of g^⊥ and `Qᵀ P A Q`, the dynamics on it.
fn reduced_matrix(a: &Mat<f64>, g: &[f64], nu: &[f64]) -> (Mat<f64>, Mat<f64>) {
    let n = g.len();
    // Householder reflector H with H g ∝ e₀: its columns 1..n span g^⊥.
    let gn = g.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut v = g.to_vec();
    v[0] += gn.copysign(g[0]);
    let vn2: f64 = v.iter().map(|x| x * x).sum();
    let h = |i: usize, k: usize| (if i == k { 1.0 } else { 0.0 }) - 2.0 * v[i] * v[k] / vn2;
    let q = Mat::<f64>::from_fn(n, n - 1, |i, k| h(i, k + 1));
    let gnu: f64 = g.iter().zip(nu).map(|(a, b)| a * b).sum();
    let aq = a * &q;
    // P (A Q) = A Q − ν (gᵀ A Q)/(g·ν).
    let mut paq = aq.clone();
    for k in 0..n - 1 {
        let s: f64 = (0..n).map(|i| g[i] * aq[(i, k)]).sum::<f64>() / gnu;
        for i in 0..n {
            paq[(i, k)] -= nu[i] * s;
        }
    }
    let reduced = q.transpose() * &paq;
    (q, reduced)
}
