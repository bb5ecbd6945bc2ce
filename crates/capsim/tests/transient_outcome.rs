//! What a transient's status says (truth: the steady branch of the neo-Hookean sphere, whose
//! fold is at Ω_c = 0.0819): a run stopped early below Ω_c, while a stable steady state exists,
//! is `unfinished`, not `burst` (nor resolution-limited when it stopped before relaxing); a run above Ω_c that is still growing at t_max, where no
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
fn a_run_stopped_before_it_relaxed_is_unfinished_not_resolution_limited() {
    // After a few steps the speed has not yet fallen: no evidence of a resolution limit.
    for t_max in [1e-9, 1e-6] {
        let (s, reason) = status(0.05, t_max);
        assert_eq!(s, Status::Unfinished, "{reason}");
        assert!(
            reason.contains("raise t_max") || reason.contains("raise the final time"),
            "{reason}"
        );
    }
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

#[test]
fn frames_are_kept_at_the_interval_from_the_start_to_the_end() {
    // Truth: the frames are the run's own states — the reference shape at t = 0, history
    // instants at least one interval apart, the final shape last.
    let p = common::sphere(LawSpec::NeoHookean, 0.05, 12);
    let opts = TransientOptions {
        t_max: 1.0,
        frame_interval: Some(0.25),
        ..Default::default()
    };
    let r = run_transient(&p, &opts, &mut |_| {});
    let times: Vec<f64> = r.frames.iter().map(|f| f.0).collect();
    assert_eq!(times.len(), 5, "{times:?}");
    assert_eq!(r.frames[0].1.x, p.reference_meridian().x);
    assert_eq!(r.frames.last().unwrap().1.x, r.meridian.x);
    assert_eq!(*times.last().unwrap(), r.time);
    for (k, w) in times.windows(2).enumerate() {
        assert!(w[1] >= 0.25 * (k + 1) as f64 && w[1] > w[0], "{times:?}");
        assert!(r.history.iter().any(|h| h.t == w[1]), "{times:?}");
    }
    let none = run_transient(
        &p,
        &TransientOptions {
            t_max: 0.1,
            ..Default::default()
        },
        &mut |_| {},
    );
    assert!(none.frames.is_empty());
}
