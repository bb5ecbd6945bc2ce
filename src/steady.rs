//! Steady shapes by Newton's method (SPEC §4).
//!
//! Capsule: every material point at rest, `v(x_j) = 0`, with the volume imposed. The single
//! layer has zero net flux for any load, so the 2M velocity equations hold one redundancy
//! (inflated capsules are also at rest): a multiplier μ along the normal is added,
//! `v_j + μ n_j = 0`, with `V(y) = V₀`; at an exact steady state μ = 0, so |μ| is reported as an
//! error indicator. Drop: `v·n = 0` at the nodes with the tangential gauge of
//! [`crate::redistribute`] (nodes at the reference arclength fractions), `v_j·n_j + μ = 0`.
//!
//! Unknowns `w = (x_0..x_{M−1}, r_0..r_{M−1}, μ, Ω)`. At fixed Ω the system is square; for
//! continuation one more equation (pseudo-arclength, or a fixed pole position) makes Ω an
//! unknown. The Jacobian is built by forward differences in the positions (one velocity
//! evaluation per column, columns in parallel), exactly in μ, and exactly in Ω
//! (`∂v/∂Ω = −S[q]/Ω²`, S[q] the single layer of the load at Ω = 1).

use crate::error::CapsimError;
use crate::model::Problem;
use crate::redistribute::arclength_fractions;
use faer::prelude::*;
use faer::Mat;
use rayon::prelude::*;

/// Settings of the Newton solver.
#[derive(Debug, Clone, Copy)]
pub struct SteadyOptions {
    /// Converged when the max-norm residual is below this.
    pub tol: f64,
    /// Most iterations.
    pub max_iterations: usize,
}

impl Default for SteadyOptions {
    fn default() -> Self {
        SteadyOptions {
            tol: 1e-10,
            max_iterations: 40,
        }
    }
}

/// A converged steady state.
#[derive(Debug, Clone)]
pub struct SteadyState {
    /// Node positions.
    pub x: Vec<f64>,
    /// Node radii.
    pub r: Vec<f64>,
    /// Capillary number.
    pub ca: f64,
    /// Volume multiplier μ (0 at an exact steady state): error indicator.
    pub multiplier: f64,
    /// Max-norm residual after each iteration (the first entry is the initial residual).
    pub residuals: Vec<f64>,
    /// Newton Jacobian at the solution, (2M+1)×(2M+2), columns (x₀..x_{M−1}, r₀..r_{M−1}, μ, Ω)
    /// (for the stability analysis, [`crate::continuation::unstable_modes`]).
    pub jacobian: Mat<f64>,
}

/// The residual and its Ω-derivative at w = (y, μ, Ω).
pub fn residual(problem: &Problem, w: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let m = problem.nodes();
    let (x, r) = (&w[..m], &w[m..2 * m]);
    let (mu, ca) = (w[2 * m], w[2 * m + 1]);
    let (ev, (sx, sr)) = problem.velocity_at_ca(x, r, ca);
    let (vx, vr) = &ev.velocity;
    let mut res = vec![0.0; 2 * m + 1];
    let mut dca = vec![0.0; 2 * m + 1];
    let c2 = -1.0 / (ca * ca);
    if problem.law.is_fluid() {
        let (frac, target) = arclength_fractions(problem, x, r);
        for j in 0..m {
            let (nx, nr) = ev.geometry.normal[j];
            res[j] = vx[j] * nx + vr[j] * nr + mu;
            dca[j] = c2 * (sx[j] * nx + sr[j] * nr);
            res[m + j] = frac[j] - target[j];
        }
    } else {
        for j in 0..m {
            let (nx, nr) = ev.geometry.normal[j];
            res[j] = vx[j] + mu * nx;
            res[m + j] = vr[j] + mu * nr;
            dca[j] = c2 * sx[j];
            dca[m + j] = c2 * sr[j];
        }
    }
    let v0 = problem.reference_volume();
    res[2 * m] = (problem.volume(x, r) - v0) / v0;
    (res, dca)
}

fn two_norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

fn max_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, b| a.max(b.abs()))
}

/// Jacobian of the residual w.r.t. (y, μ, Ω): (2M+1) × (2M+2).
fn jacobian(problem: &Problem, w: &[f64], res: &[f64], dca: &[f64]) -> Mat<f64> {
    let m = problem.nodes();
    let n = 2 * m + 1;
    let columns: Vec<Vec<f64>> = (0..2 * m)
        .into_par_iter()
        .map(|k| {
            let h = 1e-7 * w[k].abs().max(0.1);
            let mut wp = w.to_vec();
            wp[k] += h;
            let (rp, _) = residual(problem, &wp);
            rp.iter().zip(res).map(|(a, b)| (a - b) / h).collect()
        })
        .collect();
    // μ column: exact.
    let x = &w[..m];
    let r = &w[m..2 * m];
    let geom = crate::geometry::Geometry::new(&problem.disc, x, r);
    let mut j = Mat::<f64>::zeros(n, n + 1);
    for (k, col) in columns.iter().enumerate() {
        for i in 0..n {
            j[(i, k)] = col[i];
        }
    }
    for i in 0..m {
        if problem.law.is_fluid() {
            j[(i, 2 * m)] = 1.0;
        } else {
            j[(i, 2 * m)] = geom.normal[i].0;
            j[(m + i, 2 * m)] = geom.normal[i].1;
        }
    }
    for i in 0..n {
        j[(i, 2 * m + 1)] = dca[i];
    }
    j
}

/// Solution, residual history and Jacobian of a Newton solve.
pub type NewtonSolution = (Vec<f64>, Vec<f64>, Mat<f64>);

/// An extra scalar equation `e(w) = 0` that frees Ω (continuation).
pub type Extra<'a> = &'a (dyn Fn(&[f64]) -> f64 + Sync);

/// Newton iteration on w = (y, μ, Ω) from `w0`; Ω fixed unless `extra` is given. Returns the
/// solution, the residual history and the last Jacobian.
pub fn newton(
    problem: &Problem,
    w0: &[f64],
    extra: Option<Extra>,
    opts: &SteadyOptions,
) -> Result<NewtonSolution, CapsimError> {
    let m = problem.nodes();
    let n = 2 * m + 1;
    let size = if extra.is_some() { n + 1 } else { n };
    let mut w = w0.to_vec();
    let full = |w: &[f64]| -> (Vec<f64>, Vec<f64>) {
        let (mut res, dca) = residual(problem, w);
        if let Some(e) = extra {
            res.push(e(w));
        }
        (res, dca)
    };
    let (mut res, mut dca) = full(&w);
    let mut history = vec![max_norm(&res)];
    for _ in 0..opts.max_iterations {
        if !history.last().is_some_and(|r| r.is_finite()) {
            break;
        }
        let jw = jacobian(problem, &w, &res[..n], &dca);
        if *history.last().unwrap() < opts.tol {
            return Ok((w, history, jw));
        }
        let mut a = Mat::<f64>::zeros(size, size);
        for i in 0..n {
            for k in 0..size {
                a[(i, k)] = jw[(i, k)];
            }
        }
        if let Some(e) = extra {
            let e0 = res[n];
            for k in 0..size {
                let h = 1e-7 * w[k].abs().max(1e-3);
                let mut wp = w.clone();
                wp[k] += h;
                a[(n, k)] = (e(&wp) - e0) / h;
            }
        }
        let b = Mat::<f64>::from_fn(size, 1, |i, _| -res[i]);
        let delta = a.partial_piv_lu().solve(&b);
        // Damped step: halve until the residual decreases.
        let r0 = *history.last().unwrap();
        let mut alpha = 1.0;
        loop {
            let mut trial = w.clone();
            for k in 0..size {
                trial[k] += alpha * delta[(k, 0)];
            }
            let ok = trial[..2 * m].iter().all(|v| v.is_finite())
                && trial[m..2 * m].iter().all(|&v| v > 0.0)
                && (extra.is_none() || trial[2 * m + 1] > 0.0);
            if ok {
                let (rt, dt) = full(&trial);
                let rn = max_norm(&rt);
                // Sufficient decrease in the 2-norm (the max norm is too spiky at C¹ joints),
                // or any finite full step while far from the solution.
                let accept = rn.is_finite()
                    && (two_norm(&rt) < two_norm(&res) || (alpha == 1.0 && rn < 2.0 * r0));
                if accept {
                    w = trial;
                    res = rt;
                    dca = dt;
                    history.push(rn);
                    break;
                }
            }
            alpha *= 0.5;
            if alpha < 1e-3 {
                return Err(CapsimError::Numerical(format!(
                    "Newton line search failed at residual {r0:.3e}"
                )));
            }
        }
    }
    if history.last().is_some_and(|&r| r < opts.tol) {
        let jw = jacobian(problem, &w, &res[..n], &dca);
        return Ok((w, history, jw));
    }
    Err(CapsimError::Numerical(format!(
        "Newton did not converge in {} iterations (residual {:.3e})",
        opts.max_iterations,
        history.last().copied().unwrap_or(f64::NAN)
    )))
}

/// The packed unknowns of a state.
pub fn pack(x: &[f64], r: &[f64], mu: f64, ca: f64) -> Vec<f64> {
    let mut w: Vec<f64> = x.iter().chain(r).copied().collect();
    w.push(mu);
    w.push(ca);
    w
}

/// Steady state at the problem's capillary number from the start (x, r). When Newton fails
/// from that start, the capillary number is raised from a small value by natural continuation
/// with a secant predictor (halving the increment after a failure); failing that, the transient
/// (from the reference shape) is run to a coarse tolerance and Newton restarted from there. The residual history returned is that of the last solve.
pub fn solve_steady(
    problem: &Problem,
    x0: &[f64],
    r0: &[f64],
    opts: &SteadyOptions,
) -> Result<SteadyState, CapsimError> {
    let m = problem.nodes();
    let target = problem.capillary_number;
    let w0 = pack(x0, r0, 0.0, target);
    if let Ok((w, residuals, j)) = newton(problem, &w0, None, opts) {
        return Ok(state_from(m, &w, residuals, &j));
    }
    natural_continuation(problem, x0, r0, opts).or_else(|e| {
        // Hybrid fallback: relax by the transient to a coarse tolerance, then Newton.
        let coarse = crate::transient::TransientOptions {
            tol: 1e-3,
            t_max: 20.0,
            ..Default::default()
        };
        let relaxed = crate::transient::run_transient(problem, &coarse, &mut |_| {});
        if relaxed.status == crate::transient::Status::Steady {
            let w1 = pack(&relaxed.x, &relaxed.r, 0.0, target);
            if let Ok((w, residuals, j)) = newton(problem, &w1, None, opts) {
                return Ok(state_from(m, &w, residuals, &j));
            }
        }
        Err(e)
    })
}

/// Natural continuation in Ω from a small value up to the problem's Ω.
fn natural_continuation(
    problem: &Problem,
    x0: &[f64],
    r0: &[f64],
    opts: &SteadyOptions,
) -> Result<SteadyState, CapsimError> {
    let m = problem.nodes();
    let target = problem.capillary_number;
    let mut ca = (0.1 * target).min(0.005);
    let mut prev: Option<Vec<f64>> = None;
    let mut current = newton(problem, &pack(x0, r0, 0.0, ca), None, opts)?.0;
    let mut step = ca;
    loop {
        let next_ca = (ca + step).min(target);
        // Secant predictor in Ω.
        let guess: Vec<f64> = match &prev {
            Some(p) if p[2 * m + 1] < ca => {
                let f = (next_ca - ca) / (ca - p[2 * m + 1]);
                current
                    .iter()
                    .zip(p)
                    .map(|(c, q)| c + f * (c - q))
                    .collect()
            }
            _ => current.clone(),
        };
        let mut guess = guess;
        guess[2 * m + 1] = next_ca;
        match newton(problem, &guess, None, opts) {
            Ok((w, residuals, j)) => {
                if next_ca >= target {
                    return Ok(state_from(m, &w, residuals, &j));
                }
                prev = Some(std::mem::replace(&mut current, w));
                ca = next_ca;
                step *= 1.5;
            }
            Err(e) => {
                step *= 0.5;
                if step < 1e-6 * target {
                    return Err(CapsimError::Numerical(format!(
                        "no steady state reached at Ω = {target} (continuation stalled at Ω = {ca:.6}: {e})"
                    )));
                }
            }
        }
    }
}

impl SteadyState {
    /// The packed unknowns (y, μ, Ω).
    pub fn packed(&self) -> Vec<f64> {
        pack(&self.x, &self.r, self.multiplier, self.ca)
    }
}

/// A [`SteadyState`] from a packed solution.
pub fn state_from(m: usize, w: &[f64], residuals: Vec<f64>, j: &Mat<f64>) -> SteadyState {
    SteadyState {
        x: w[..m].to_vec(),
        r: w[m..2 * m].to_vec(),
        multiplier: w[2 * m],
        ca: w[2 * m + 1],
        residuals,
        jacobian: j.clone(),
    }
}
