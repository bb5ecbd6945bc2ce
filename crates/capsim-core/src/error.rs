//! Typed errors of the library: every variant carries the quantities that explain it.

use thiserror::Error;

/// Errors raised by the library.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CapsimError {
    /// A parameter is outside its accepted range.
    #[error("invalid {field} = {value}: expected {expected}")]
    InvalidParameter {
        /// Name of the quantity (as the specification's fields and the config keys spell it).
        field: String,
        /// Offending value, printed.
        value: String,
        /// Accepted range, in words.
        expected: String,
    },
    /// A value refused for a reason other than its range (a missing or conflicting keyword,
    /// a parameter of another law, a folder holding another problem's results). Printed
    /// `invalid field = value: reason`, or `invalid field: reason` when `value` is empty.
    #[error("invalid {field}{}: {reason}", equals(.value))]
    Refused {
        /// Name of the keyword.
        field: String,
        /// The value given, printed (`(missing)` when absent).
        value: String,
        /// Why, in words.
        reason: String,
    },
    /// Newton's method stopped without reaching the tolerance.
    #[error("Newton did not converge in {iterations} iterations (residual {residual:.3e}, tolerance {tolerance:.1e})")]
    NewtonNotConverged {
        /// Iterations made.
        iterations: usize,
        /// Last max-norm residual.
        residual: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// The damped Newton step found no decrease of the residual.
    #[error("Newton line search failed at residual {residual:.3e}")]
    LineSearchFailed {
        /// Residual at the failing iterate.
        residual: f64,
    },
    /// Newton converged to a root of the steady equations whose volume multiplier is not
    /// zero: the nodes move along the normal at the speed μ, which is not a steady state (a
    /// spurious root of the coarse discrete system).
    #[error("Newton converged to a spurious root (volume multiplier {multiplier:.2e}, not a steady state)")]
    SpuriousRoot {
        /// The multiplier μ at the root.
        multiplier: f64,
    },
    /// No steady state was reached at the requested capillary number.
    #[error("no steady state reached at {parameter} = {target} (continuation stalled at {parameter} = {reached:.6}: {cause})")]
    NoSteadyState {
        /// The continued parameter's name: Ω in a linear flow, Ca in a tube, α for a prestress,
        /// a/R for a confinement.
        parameter: &'static str,
        /// The requested Ω.
        target: f64,
        /// The largest Ω where a steady state was found.
        reached: f64,
        /// Why the last solve failed.
        cause: String,
    },
    /// A budget of the computation (time limit, steps, stages) ran out.
    #[error("stopped: {budget} was reached ({doing})")]
    BudgetExhausted {
        /// The budget, with its setting, e.g. `the time limit of 900 s (max_seconds)`.
        budget: String,
        /// What was being computed.
        doing: String,
    },
    /// The computation was interrupted ([`crate::budget::interrupt_all`]; Ctrl-C).
    #[error("interrupted ({doing})")]
    Interrupted {
        /// What was being computed.
        doing: String,
    },
    /// The eigenvalue solver of the stability analysis failed.
    #[error("eigenvalue solver failed on the {size}×{size} linearised dynamics")]
    EigenSolverFailed {
        /// Size of the matrix.
        size: usize,
    },
}

/// ` = value`, or nothing for an empty value.
fn equals(value: &str) -> String {
    if value.is_empty() {
        String::new()
    } else {
        format!(" = {value}")
    }
}

impl CapsimError {
    /// Builds a [`CapsimError::InvalidParameter`].
    /// A number is shown in its shortest form (`1e308`, not 309 digits).
    pub fn invalid(
        field: &str,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        let text = value.to_string();
        let value = match text.parse::<f64>() {
            Ok(v) if text.len() > 16 => format!("{v:?}"),
            _ => text,
        };
        CapsimError::InvalidParameter {
            field: field.to_string(),
            value,
            expected: expected.into(),
        }
    }

    /// A [`CapsimError::Refused`] without a value: `invalid field: reason`.
    pub fn refused_setting(field: &str, reason: impl Into<String>) -> Self {
        Self::refused(field, "", reason)
    }

    /// Builds a [`CapsimError::Refused`].
    pub fn refused(field: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        CapsimError::Refused {
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

impl CapsimError {
    /// True for [`CapsimError::BudgetExhausted`] and [`CapsimError::Interrupted`]: the
    /// computation was stopped, not answered.
    pub fn is_budget(&self) -> bool {
        matches!(
            self,
            CapsimError::BudgetExhausted { .. } | CapsimError::Interrupted { .. }
        )
    }
}
