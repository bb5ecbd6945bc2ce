//! The axisymmetric steady state: Newton from the reference shape (the transient first when
//! Newton alone does not reach it, [`capsim::solve::workflow::solve_steady`]), then the
//! stability of the state found.

use crate::CapsimError;
use capsim::problem::Problem;
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::unstable_modes;
use capsim::solve::steady::SteadyState;
use capsim::solve::workflow::solve_steady;

/// A steady state with its stability.
pub struct Steady2d {
    /// The state (shape, multiplier, Newton's residuals).
    pub state: SteadyState,
    /// Unstable eigenmodes of the linearised dynamics, or why the eigenvalues are unknown.
    pub unstable_modes: Result<usize, String>,
}

impl Steady2d {
    /// The reason recorded with the state: the Newton residual, the volume multiplier and the
    /// stability.
    pub fn reason(&self) -> String {
        let modes = match &self.unstable_modes {
            Ok(n) => format!("{n} unstable mode(s)"),
            Err(e) => format!("stability unknown ({e})"),
        };
        format!(
            "Newton residual {:.1e}, volume multiplier {:.1e}, {modes}",
            self.state.residuals.last().copied().unwrap_or(f64::NAN),
            self.state.unknowns.multiplier,
        )
    }
}

/// The steady state of `problem` from its reference shape, with its stability.
pub fn steady(problem: &Problem, opts: &NewtonOptions) -> Result<Steady2d, CapsimError> {
    let state = solve_steady(problem, problem.reference_meridian(), opts)?;
    let unstable_modes = unstable_modes(problem, &state).map_err(|e| e.to_string());
    Ok(Steady2d {
        state,
        unstable_modes,
    })
}
