//! What a transient's status says (truth: the steady branch of the neo-Hookean sphere, whose
//! fold is at Ω_c = 0.0819): a run stopped early below Ω_c, while a stable steady state exists,
//! is `unfinished`, not `burst`; a run above Ω_c that is still growing at t_max, where no
//! steady state exists, is `burst`; a run that reaches the tolerance is `steady`.

mod common;

use capsim::problem::LawSpec;
use capsim::solve::transient::{run_transient, Status, TransientOptions};

fn status(ca: f64, t_max: f64) -> (Status, String) {
    let p = common::sphere(LawSpec::NeoHookean, ca, 12);
    let opts = TransientOptions {
        t_max,
        ..Default::default()
    };
    let r = run_transient(&p, &opts, &mut |_| {});
    println!("Ω = {ca}, t_max = {t_max}: {:?} ({})", r.status, r.reason);
    (r.status, r.reason)
}

#[test]
fn a_run_only_too_short_is_unfinished() {
    let (s, reason) = status(0.05, 0.5);
    assert_eq!(s, Status::Unfinished, "{reason}");
}

#[test]
fn a_run_above_the_fold_still_growing_is_burst() {
    let (s, reason) = status(0.12, 0.5);
    assert!(reason.contains("no stable steady state"), "{reason}");
    assert_eq!(s, Status::Burst, "{reason}");
}

#[test]
fn a_long_enough_run_is_steady() {
    let (s, reason) = status(0.05, 50.0);
    assert_eq!(s, Status::Steady, "{reason}");
}
