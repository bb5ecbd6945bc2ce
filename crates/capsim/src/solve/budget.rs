//! Budgets that bound a computation: a wall-clock deadline shared by every solver of one
//! computation (the transient's steps, Newton's iterations and Jacobian columns, the
//! continuation's points), checked between units of work. The transient's deterministic budgets
//! (steps, RKC stages) are in [`crate::solve::transient::TransientOptions`].

use crate::error::CapsimError;
use std::time::{Duration, Instant};

/// A wall-clock limit: none (the default), or an instant after which solvers stop with
/// [`CapsimError::BudgetExhausted`]. Copy it into every options struct of one computation so
/// they share one limit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Deadline {
    limit: Option<(Instant, Duration)>,
}

impl Deadline {
    /// No limit.
    pub fn none() -> Self {
        Deadline::default()
    }

    /// A limit `seconds` from now (finite and > 0; otherwise no limit).
    pub fn after_seconds(seconds: f64) -> Self {
        match Duration::try_from_secs_f64(seconds) {
            Ok(d) if seconds > 0.0 => Deadline {
                limit: Instant::now().checked_add(d).map(|at| (at, d)),
            },
            _ => Deadline::none(),
        }
    }

    /// True once the limit has passed.
    pub fn passed(&self) -> bool {
        self.limit.is_some_and(|(at, _)| Instant::now() >= at)
    }

    /// `Err(BudgetExhausted)` once the limit has passed, saying what was being done.
    pub fn check(&self, doing: &str) -> Result<(), CapsimError> {
        match self.limit {
            Some((at, d)) if Instant::now() >= at => Err(CapsimError::BudgetExhausted {
                budget: format!("the time limit of {} s (max_seconds)", d.as_secs_f64()),
                doing: doing.into(),
            }),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_passed_deadline_is_reported_and_none_never_is() {
        assert!(Deadline::none().check("x").is_ok());
        assert!(Deadline::after_seconds(f64::NAN).check("x").is_ok());
        assert!(Deadline::after_seconds(3600.0).check("x").is_ok());
        let d = Deadline::after_seconds(1e-9);
        std::thread::sleep(Duration::from_millis(2));
        assert!(d.passed());
        let e = d.check("Newton iterations").unwrap_err().to_string();
        assert!(
            e.contains("max_seconds") && e.contains("Newton iterations"),
            "{e}"
        );
    }
}
