//! Linear stability of a steady state: the eigenvalues of the linearised dynamics restricted
//! to volume-preserving perturbations (which removes the neutral mode of the inflated family).
//! For a capsule the velocity Jacobian ∂v/∂y, for a drop ∂(v·n)/∂ξ with ξ the normal
//! displacements; both read off the Newton Jacobian at the steady state. At λ ≠ 1 the velocity is
//! `A_λ⁻¹ b(y)` and `b = 0` at a capsule's steady state, so the Jacobian is `A_λ⁻¹ ∂b/∂y`: the
//! generalised eigenproblem `∂b/∂y x = μ A_λ x`, solved in this form.

use crate::error::CapsimError;
use crate::problem::Problem;
use crate::solve::steady::SteadyState;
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

/// Eigenvalues (re, im) of the linearised dynamics on volume-preserving perturbations.
fn eigenvalues(problem: &Problem, state: &SteadyState) -> Result<Vec<(f64, f64)>, CapsimError> {
    let m = problem.nodes();
    let j = &state.jacobian;
    let y = state.meridian();
    let geom = crate::geometry::Geometry::new(problem.discretization(), &y.x, &y.r);
    // Dynamics Jacobian A, volume gradient g and multiplier direction ν in the chosen coordinates.
    let (a, g, nu) = if problem.is_fluid() {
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
    };
    reduced_eigenvalues(&a, &g, &nu)
}

/// Eigenvalues (re, im) of `P A` on the subspace g·u = 0, P = I − ν gᵀ/(g·ν).
fn reduced_eigenvalues(
    a: &Mat<f64>,
    g: &[f64],
    nu: &[f64],
) -> Result<Vec<(f64, f64)>, CapsimError> {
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
    let eig = reduced
        .eigenvalues()
        .map_err(|_| CapsimError::EigenSolverFailed { size: n - 1 })?;
    Ok(eig.iter().map(|z| (z.re, z.im)).collect())
}
