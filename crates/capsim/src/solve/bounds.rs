//! Bounds on Ω_c by the paper's procedure (§4): transient runs from rest on a grid of Ω, each
//! judged by two tests — the paper's (node speed below 2.5 % of the local undisturbed speed at
//! some instant) and a strict one (the run's own steady tolerance) — the bounds being the last
//! accepted and the first rejected Ω.

use crate::error::CapsimError;
use crate::problem::Problem;
use crate::solve::transient::{run_transient, HistoryPoint, Status, TransientOptions};

/// The paper's convergence test (§4): node speed below 2.5 % of the local undisturbed one.
pub const PAPER_CRITERION: f64 = 0.025;

/// One transient run judged by both tests.
#[derive(Debug, Clone)]
pub struct Judged {
    /// Capillary number.
    pub ca: f64,
    /// Steady by the strict test (the run's own status).
    pub strict_steady: bool,
    /// The run's status.
    pub status: Status,
    /// The paper's test met at some instant t > 0: (t, max stretch then).
    pub paper_steady: Option<(f64, f64)>,
    /// History.
    pub history: Vec<HistoryPoint>,
}

/// A transient run of `problem` from rest, judged by both tests.
pub fn judged_transient(problem: &Problem, opts: &TransientOptions) -> Judged {
    let mut paper = None;
    let out = run_transient(problem, opts, &mut |h| {
        if paper.is_none() && h.t > 0.0 && h.max_relative_speed < PAPER_CRITERION {
            paper = Some((h.t, h.max_stretch));
        }
    });
    Judged {
        ca: problem.capillary_number(),
        strict_steady: out.status == Status::Steady,
        status: out.status,
        paper_steady: paper,
        history: out.history,
    }
}

/// Transient runs on the grid `lower + kΔ` around a fold.
#[derive(Debug, Clone)]
pub struct TransientBounds {
    /// Runs made, in increasing Ω.
    pub runs: Vec<Judged>,
}

/// Ω and the stretch of the last accepted run, and Ω of the first rejected one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// Largest Ω accepted before the first rejection.
    pub lower: Option<f64>,
    /// First Ω rejected.
    pub upper: Option<f64>,
    /// Max stretch of the last accepted run when the test met (paper's test only).
    pub stretch: Option<f64>,
}

impl TransientBounds {
    /// Runs `problem` (at each Ω of the grid `lower + kΔ`, Δ = `step`) from the grid point
    /// below `guess` (the fold) down until a strictly steady run (at most 3 steps down), then up
    /// until neither test accepts a shape (at most 5 steps up).
    pub fn new(
        problem: &Problem,
        lower: f64,
        step: f64,
        guess: f64,
        opts: &TransientOptions,
    ) -> Result<Self, CapsimError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(CapsimError::invalid(
                "bounds",
                step,
                "a finite step > 0 in Ω",
            ));
        }
        let run = |ca: f64| judged_transient(&problem.with_capillary_number(ca), opts);
        let mut k = ((guess - lower) / step).floor() as i64;
        let at = |k: i64| lower + k as f64 * step;
        while at(k) <= 0.0 {
            k += 1;
        }
        let mut runs: Vec<Judged> = Vec::new();
        for _ in 0..4 {
            let j = run(at(k));
            let ok = j.strict_steady;
            runs.push(j);
            if ok || at(k - 1) <= 0.0 {
                break;
            }
            k -= 1;
        }
        let mut ca = runs.iter().map(|j| j.ca).fold(f64::MIN, f64::max);
        for _ in 0..5 {
            let last = runs
                .iter()
                .max_by(|a, b| a.ca.total_cmp(&b.ca))
                .expect("one run");
            if last.paper_steady.is_none() && !last.strict_steady {
                break;
            }
            ca += step;
            runs.push(run(ca));
        }
        runs.sort_by(|a, b| a.ca.total_cmp(&b.ca));
        Ok(TransientBounds { runs })
    }

    /// The bracket by the paper's test, with the stretch of the last accepted run.
    pub fn paper(&self) -> Bracket {
        self.bracket(
            |j| j.paper_steady.is_some(),
            |j| j.paper_steady.map(|p| p.1),
        )
    }

    /// The bracket by the strict test.
    pub fn strict(&self) -> Bracket {
        self.bracket(|j| j.strict_steady, |_| None)
    }

    fn bracket(
        &self,
        accepted: fn(&Judged) -> bool,
        stretch: fn(&Judged) -> Option<f64>,
    ) -> Bracket {
        let first_rejected = self.runs.iter().position(|j| !accepted(j));
        let last_ok = match first_rejected {
            Some(0) => None,
            Some(i) => Some(&self.runs[i - 1]),
            None => self.runs.last(),
        };
        Bracket {
            lower: last_ok.map(|j| j.ca),
            upper: first_rejected.map(|i| self.runs[i].ca),
            stretch: last_ok.and_then(stretch),
        }
    }
}
