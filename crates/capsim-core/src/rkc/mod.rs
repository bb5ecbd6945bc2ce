//! Time integration by the second-order Runge–Kutta–Chebyshev method: the step and its error
//! estimate ([`step`]).

pub mod step;

pub use step::{local_error, rkc_step, spectral_radius, stages_for, step_factor, MAX_STAGES};
