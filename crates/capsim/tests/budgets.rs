//! Budgets end extreme but valid problems in bounded time with a failure that says which
//! budget ran out, never with a result: an area modulus so large that explicit stepping would
//! need steps below 1e-12 (truth: the RKC stability bound 0.653 s²/ρ with s ≤ 200 stages and
//! ρ ∝ C), the step budget, and a wall-clock deadline shared by the transient and Newton.

mod common;

use capsim::problem::LawSpec;
use capsim::solve::budget::Deadline;
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::{run_transient, Status, TransientOptions};
use capsim::solve::workflow::solve_steady;
use std::time::Instant;

fn failed_quickly(law: LawSpec, opts: &TransientOptions, says: &str) {
    let p = common::sphere(law, 0.05, 12);
    let start = Instant::now();
    let r = run_transient(&p, opts, &mut |_| {});
    println!(
        "{:?}: {} ({:.2} s)",
        r.status,
        r.reason,
        start.elapsed().as_secs_f64()
    );
    assert_eq!(r.status, Status::Failed, "{}", r.reason);
    assert!(r.reason.contains(says), "{}", r.reason);
}

#[test]
fn a_huge_area_modulus_is_refused_as_too_stiff() {
    let law = LawSpec::Skalak { c: 1e30 };
    failed_quickly(law, &TransientOptions::default(), "too stiff");
}

#[test]
fn the_step_budget_stops_a_run() {
    let opts = TransientOptions {
        max_steps: 5,
        ..Default::default()
    };
    failed_quickly(LawSpec::NeoHookean, &opts, "max_steps");
}

#[test]
fn a_passed_deadline_stops_the_transient_and_newton() {
    let opts = TransientOptions {
        deadline: Deadline::after_seconds(1e-6),
        ..Default::default()
    };
    failed_quickly(LawSpec::NeoHookean, &opts, "max_seconds");
    let p = common::sphere(LawSpec::NeoHookean, 0.05, 12);
    let newton = NewtonOptions {
        deadline: Deadline::after_seconds(1e-6),
        ..Default::default()
    };
    let e = solve_steady(&p, p.reference_meridian(), &newton).unwrap_err();
    println!("{e}");
    assert!(e.is_budget(), "{e}");
}
