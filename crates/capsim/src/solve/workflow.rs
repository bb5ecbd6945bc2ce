//! Chains of solvers, above each of them: a steady solve that falls back on the transient
//! when Newton and natural continuation fail. The solvers themselves never call each other's
//! fallbacks (the transient asks the steady solver only for its verdict at t_max, through
//! [`crate::solve::steady::steady_without_transient`]).

use crate::error::CapsimError;
use crate::geometry::meridian::Meridian;
use crate::problem::Problem;
use crate::solve::newton::NewtonOptions;
use crate::solve::steady::{at, newton, steady_without_transient, SteadyState};
use crate::solve::transient::{run_transient, Status, TransientOptions};

/// Steady state at the problem's capillary number from the start `start`. When Newton fails
/// from there, the capillary number is raised from a small value by natural continuation
/// with a secant predictor (halving the increment after a failure); failing that, the
/// transient (from the reference shape) is run to a coarse tolerance and Newton restarted from
/// there. The residual history returned is that of the last solve.
pub fn solve_steady(
    problem: &Problem,
    start: &Meridian,
    opts: &NewtonOptions,
) -> Result<SteadyState, CapsimError> {
    let target = problem.capillary_number();
    steady_without_transient(problem, start, opts).or_else(|e| {
        if e.is_budget() {
            return Err(e);
        }
        // Hybrid fallback: relax by the transient to a coarse tolerance, then Newton.
        let coarse = TransientOptions {
            tol: 1e-3,
            t_max: 20.0,
            deadline: opts.deadline,
            ..Default::default()
        };
        let relaxed = run_transient(problem, &coarse, &mut |_| {});
        if relaxed.status == Status::Steady {
            if let Ok(s) = newton(problem, &at(&relaxed.meridian, target), None, opts) {
                return Ok(s);
            }
        }
        Err(e)
    })
}
