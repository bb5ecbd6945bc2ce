//! The steady equations (SPEC §4) and their unknowns: what Newton solves in
//! [`crate::solve::steady`], continuation and the fold, and what the linearisation
//! ([`crate::solve::jacobian`]) differentiates.
//!
//! Capsule: every material point at rest, `v(x_j) = 0`, with the volume imposed and a
//! multiplier μ along the normal, `v_j + μ n_j = 0` (the single layer has zero net flux, so the
//! 2M velocity equations hold one redundancy). Drop: `v·n = 0` at the nodes with the tangential
//! gauge of [`crate::geometry::redistribute`], `v_j·n_j + μ = 0`. Unknowns [`SteadyUnknowns`]
//! `(y, μ, Ω)`; the Jacobian is exact in μ and in Ω (`∂v/∂Ω = −S[q]/Ω²`).

use crate::geometry::meridian::Meridian;
use crate::geometry::redistribute::arclength_fractions;
use crate::problem::Problem;
use crate::solve::budget::Deadline;
use faer::Mat;
use rayon::prelude::*;

/// The unknowns of a steady state: node positions, volume multiplier and capillary number.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyUnknowns {
    /// Node positions y.
    pub meridian: Meridian,
    /// Volume multiplier μ (0 at an exact steady state).
    pub multiplier: f64,
    /// Capillary number Ω.
    pub capillary_number: f64,
}

impl SteadyUnknowns {
    /// The unknowns as one vector `(x_0..x_{M−1}, r_0..r_{M−1}, μ, Ω)` for [`crate::solve::newton::damped_newton`].
    pub fn to_vector(&self) -> Vec<f64> {
        let mut w = self.meridian.to_vector();
        w.push(self.multiplier);
        w.push(self.capillary_number);
        w
    }

    /// The unknowns from a vector laid out as [`SteadyUnknowns::to_vector`] for M nodes.
    pub fn from_vector(w: &[f64], m: usize) -> Self {
        SteadyUnknowns {
            meridian: Meridian::from_vector(w, m),
            multiplier: w[2 * m],
            capillary_number: w[2 * m + 1],
        }
    }
}

/// A converged steady state.
#[derive(Debug, Clone)]
pub struct SteadyState {
    /// The solution.
    pub unknowns: SteadyUnknowns,
    /// Max-norm residual before the first and after every Newton iteration.
    pub residuals: Vec<f64>,
    /// Jacobian of the steady equations at the solution, (2M+1)×(2M+2), columns
    /// (x₀..x_{M−1}, r₀..r_{M−1}, μ, Ω): the linearised dynamics of
    /// [`crate::solve::stability`].
    pub jacobian: Mat<f64>,
}

impl SteadyState {
    /// Node positions.
    pub fn meridian(&self) -> &Meridian {
        &self.unknowns.meridian
    }

    /// Capillary number.
    pub fn capillary_number(&self) -> f64 {
        self.unknowns.capillary_number
    }
}

/// The steady equations and their Ω-derivative at w = (y, μ, Ω): 2M + 1 rows (velocity or
/// normal velocity and gauge, then volume).
pub fn residual(problem: &Problem, w: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let m = problem.nodes();
    let u = SteadyUnknowns::from_vector(w, m);
    let ev = problem.evaluate_at(&u.meridian, u.capillary_number);
    let velocity = ev.velocity();
    let c2 = -1.0 / (u.capillary_number * u.capillary_number);
    let (sx, sr) = &ev.membrane_velocity;
    let dv_dca: Vec<f64> = sx.iter().chain(sr).map(|v| c2 * v).collect();
    let geometry = &ev.geometry;
    let mut res = equations(problem, &u.meridian, geometry, u.multiplier, &velocity);
    res[2 * m] = relative_volume_change(problem, &u.meridian);
    let dca = equations_velocity_part(problem, geometry, &dv_dca);
    (res, dca)
}

/// The relative volume change `(V(y) − V₀)/V₀`, the last steady equation.
pub(crate) fn relative_volume_change(problem: &Problem, y: &Meridian) -> f64 {
    let v0 = problem.reference_volume();
    (problem.volume(y) - v0) / v0
}

/// The steady equations but the volume (left 0) at the nodes y with multiplier μ, given the
/// nodal velocity `[v_x; v_r]` (the cheap, local part of the residual: normals and gauge).
pub(crate) fn equations(
    problem: &Problem,
    y: &Meridian,
    geometry: &crate::geometry::Geometry,
    mu: f64,
    velocity: &[f64],
) -> Vec<f64> {
    let m = problem.nodes();
    let mut res = equations_velocity_part(problem, geometry, velocity);
    if problem.is_fluid() {
        let (frac, target) =
            arclength_fractions(problem.discretization(), problem.shape().clustering, y);
        for j in 0..m {
            res[j] += mu;
            res[m + j] = frac[j] - target[j];
        }
    } else {
        for j in 0..m {
            let (nx, nr) = geometry.normal[j];
            res[j] += mu * nx;
            res[m + j] += mu * nr;
        }
    }
    res
}

/// The rows of the steady equations that are linear in the velocity, applied to a nodal
/// velocity field `[v_x; v_r]`: v itself (capsule) or v·n (drop), zero elsewhere.
pub(crate) fn equations_velocity_part(
    problem: &Problem,
    geometry: &crate::geometry::Geometry,
    velocity: &[f64],
) -> Vec<f64> {
    let m = problem.nodes();
    let mut rows = vec![0.0; 2 * m + 1];
    if problem.is_fluid() {
        for j in 0..m {
            let (nx, nr) = geometry.normal[j];
            rows[j] = velocity[j] * nx + velocity[m + j] * nr;
        }
    } else {
        rows[..2 * m].copy_from_slice(velocity);
    }
    rows
}

/// The steady Jacobian ([`crate::solve::jacobian::jacobian`]) by forward differences of the residual in the positions (one velocity
/// evaluation per column, columns in parallel), exact in μ and Ω.
pub(crate) fn difference_jacobian(
    problem: &Problem,
    w: &[f64],
    res: &[f64],
    dca: &[f64],
    deadline: &Deadline,
) -> Mat<f64> {
    let m = problem.nodes();
    let n = 2 * m + 1;
    let columns: Vec<Vec<f64>> = (0..2 * m)
        .into_par_iter()
        .map(|k| {
            if deadline.passed() {
                return vec![f64::NAN; n];
            }
            let h = 1e-7 * w[k].abs().max(0.1);
            let mut wp = w.to_vec();
            wp[k] += h;
            let (rp, _) = residual(problem, &wp);
            rp.iter().zip(res).map(|(a, b)| (a - b) / h).collect()
        })
        .collect();
    let mut j = Mat::<f64>::zeros(n, n + 1);
    for (k, col) in columns.iter().enumerate() {
        for i in 0..n {
            j[(i, k)] = col[i];
        }
    }
    multiplier_and_ca_columns(problem, w, dca, &mut j);
    j
}

/// The exact μ and Ω columns of the steady Jacobian (the last two).
pub(crate) fn multiplier_and_ca_columns(
    problem: &Problem,
    w: &[f64],
    dca: &[f64],
    j: &mut Mat<f64>,
) {
    let m = problem.nodes();
    let geom = crate::geometry::Geometry::new(problem.discretization(), &w[..m], &w[m..2 * m]);
    for i in 0..m {
        if problem.is_fluid() {
            j[(i, 2 * m)] = 1.0;
        } else {
            j[(i, 2 * m)] = geom.normal[i].0;
            j[(m + i, 2 * m)] = geom.normal[i].1;
        }
    }
    for (i, d) in dca.iter().enumerate() {
        j[(i, 2 * m + 1)] = *d;
    }
}
