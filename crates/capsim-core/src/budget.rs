//! Budgets that bound a computation: a wall-clock deadline shared by every solver of one
//! computation (the transient's steps, Newton's iterations and Jacobian columns, the
//! continuation's points), checked between units of work. The transient's deterministic budgets
//! (steps, RKC stages) are the integrator's options.

use crate::error::CapsimError;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Interrupt requests of this process so far ([`interrupt_all`]).
static INTERRUPTS: AtomicU64 = AtomicU64::new(0);

/// Asks every computation of this process whose deadline is [`Deadline::interruptible`] to stop
/// at its next check, with [`CapsimError::Interrupted`] (a Ctrl-C in the Python module).
pub fn interrupt_all() {
    INTERRUPTS.fetch_add(1, Ordering::SeqCst);
}

/// A wall-clock limit: none (the default), or an instant after which solvers stop with
/// [`CapsimError::BudgetExhausted`]; optionally also an interrupt ([`interrupt_all`]). Copy it
/// into every options struct of one computation so they share one limit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Deadline {
    limit: Option<(Instant, Duration)>,
    /// The interrupt count when the computation started, if interruptible.
    interrupts_at_start: Option<u64>,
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
                interrupts_at_start: None,
            },
            _ => Deadline::none(),
        }
    }

    /// This limit, and also stop at the next [`interrupt_all`] of the process.
    pub fn interruptible(self) -> Self {
        Deadline {
            interrupts_at_start: Some(INTERRUPTS.load(Ordering::SeqCst)),
            ..self
        }
    }

    fn interrupted(&self) -> bool {
        self.interrupts_at_start
            .is_some_and(|n| INTERRUPTS.load(Ordering::SeqCst) != n)
    }

    /// True once the limit has passed (or the computation was interrupted).
    pub fn passed(&self) -> bool {
        self.interrupted() || self.limit.is_some_and(|(at, _)| Instant::now() >= at)
    }

    /// `Err(BudgetExhausted)` once the limit has passed, `Err(Interrupted)` after an
    /// interrupt, saying what was being done.
    pub fn check(&self, doing: &str) -> Result<(), CapsimError> {
        if self.interrupted() {
            return Err(CapsimError::Interrupted {
                doing: doing.into(),
            });
        }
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

    #[test]
    fn an_interrupt_stops_the_interruptible_deadlines_started_before_it() {
        let (plain, interruptible) = (Deadline::none(), Deadline::none().interruptible());
        assert!(interruptible.check("x").is_ok());
        interrupt_all();
        assert!(plain.check("x").is_ok() && !plain.passed());
        let e = interruptible.check("Newton iterations").unwrap_err();
        assert!(e.is_budget() && interruptible.passed(), "{e}");
        assert!(Deadline::none().interruptible().check("x").is_ok());
    }
}
