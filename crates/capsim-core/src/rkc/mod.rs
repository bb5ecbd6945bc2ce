//! Time integration by the second-order Runge–Kutta–Chebyshev method: the step and its error
//! estimate ([`step`]), the one adaptive integrator over a discretisation's [`Evolution`]
//! ([`integrator`]).

pub mod integrator;
pub mod step;

pub use integrator::{
    integrate, Evolution, Integration, IntegratorOptions, Statistics, Stop, MIN_STABLE_STEP,
};
pub use step::{local_error, rkc_step, spectral_radius, stages_for, step_factor, MAX_STAGES};
