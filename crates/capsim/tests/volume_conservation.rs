//! Volume conservation: the single-layer velocity of any load has zero net flux through the
//! surface, so the enclosed volume is an invariant of the transient (exact for the continuous
//! problem). At default settings the relative drift over a whole run must stay at the level
//! reached, for a capsule and for a drop (whose nodes are also redistributed along the
//! meridian).

mod common;

use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::observables::{deformation, volume_drift};
use capsim::problem::LawSpec;
use capsim::solve::transient::{run_transient, Status, TransientOptions};

fn drift(shape: Shape, law: LawSpec, ca: f64) -> f64 {
    let p = common::problem(shape, law, ca, 32);
    let res = run_transient(&p, &TransientOptions::default(), &mut |_| {});
    assert_eq!(res.status, Status::Steady, "{}", res.reason);
    let d = volume_drift(&p, &res.meridian);
    println!(
        "{law:?} {:?} Ω = {ca}: D = {:.6}, volume drift {d:.2e}",
        shape.kind,
        deformation(&p, &res.meridian)
    );
    d
}

#[test]
fn capsule_volume_is_conserved() {
    assert!(drift(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05).abs() < CAPSULE);
}

#[test]
fn oblate_capsule_volume_is_conserved() {
    let s = Shape::isovolumic(ShapeKind::Spheroid, 0.75).unwrap();
    assert!(drift(s, LawSpec::NeoHookean, 0.04).abs() < OBLATE);
}

#[test]
fn drop_volume_is_conserved() {
    assert!(drift(Shape::unit_sphere(), LawSpec::Drop, 0.05).abs() < DROP);
}

/// Bounds 10× the drift reached.
const CAPSULE: f64 = 1e-6;
const OBLATE: f64 = 1e-6;
const DROP: f64 = 1e-6;

/// A run whose volume drifts past `max_volume_drift` fails at once and says why (the default
/// limit, 5e-3, sits far above the drift of these runs and caught a run at N = 128 that lost
/// 1.7 % while reporting steady).
#[test]
fn a_volume_drift_past_the_limit_fails_the_run() {
    let p = common::sphere(LawSpec::NeoHookean, 0.05, 12);
    let opts = TransientOptions {
        max_volume_drift: 1e-14,
        ..Default::default()
    };
    let res = run_transient(&p, &opts, &mut |_| {});
    println!("{:?}: {}", res.status, res.reason);
    assert_eq!(res.status, Status::Failed);
    assert!(res.reason.contains("volume drift"), "{}", res.reason);
    assert!(res.steps < 10, "{} steps", res.steps);
}
