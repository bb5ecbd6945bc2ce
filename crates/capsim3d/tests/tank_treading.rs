//! The tank-treading period of a material point against the rigid sphere's: as Ca → 0 the
//! capsule turns as a sphere in simple shear, at the angular velocity γ̇/2 of the vorticity,
//! so a point of the shear plane returns after 4π/γ̇. The deviation is even in Ca (measured
//! 8.2e-5 at Ω = 0.001 and 1.8e-5 at Ω = 0.0005, ratio 4.5): extrapolated in Ω².

use capsim::membrane::Mooney;
use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::transient::{run_transient, TransientOptions};
use std::f64::consts::PI;

fn relative_period_gap(omega: f64) -> f64 {
    let law = Box::new(Mooney::new(0.0).unwrap());
    let capsule = Problem::new(
        ReferenceShape::Sphere,
        law,
        LinearFlow::simple_shear(),
        omega,
        Resolution::new(4),
    )
    .unwrap();
    let options = TransientOptions {
        t_max: 14.0,
        tol: 1e-14,
        shape_tol: 1e-14,
        ..TransientOptions::default()
    };
    let result = run_transient(&capsule, &options, &mut |_| {});
    let period = result
        .tank_treading_period()
        .expect("one full turn by t = 14");
    period / (4.0 * PI) - 1.0
}

#[test]
fn the_period_tends_to_the_rigid_spheres_4_pi() {
    let (coarse, fine) = (relative_period_gap(0.001), relative_period_gap(0.0005));
    assert!(
        coarse.abs() < 1e-3 && fine.abs() < coarse.abs(),
        "{coarse:e}, {fine:e}"
    );
    let limit = (4.0 * fine - coarse) / 3.0;
    assert!(
        limit.abs() < 3e-5,
        "extrapolated relative gap {limit:e} ({coarse:e}, {fine:e})"
    );
}

/// A capsule that settles before one turn: with the default tolerances the run is steady
/// before the tracer has come back (no period); with `full_turn` it runs on until it has, and
/// the shape has held still over the whole last turn, and the period is the strict run's (the
/// rigid sphere's 4π/γ̇ to the gap above, 8.2e-5 at Ω = 0.001).
#[test]
fn a_full_turn_is_awaited_when_asked() {
    let capsule = |omega| {
        Problem::new(
            ReferenceShape::Sphere,
            Box::new(Mooney::new(0.0).unwrap()),
            LinearFlow::simple_shear(),
            omega,
            Resolution::new(4),
        )
        .unwrap()
    };
    let early = run_transient(&capsule(0.001), &TransientOptions::default(), &mut |_| {});
    assert_eq!(early.status.name(), "steady");
    assert!(early.tank_treading_period().is_none(), "{}", early.reason);
    let options = TransientOptions {
        full_turn: true,
        ..TransientOptions::default()
    };
    let turned = run_transient(&capsule(0.001), &options, &mut |_| {});
    assert_eq!(turned.status.name(), "steady", "{}", turned.reason);
    let period = turned.tank_treading_period().expect("one full turn");
    println!(
        "period / 4π − 1 = {:.2e}, {}",
        period / (4.0 * PI) - 1.0,
        turned.reason
    );
    // The strict run's gap at Ω = 0.001 (tolerances 1e-14, t = 14): 8.2e-5; reached 8.6e-5.
    assert!(
        (period / (4.0 * PI) - 1.0 - 8.2e-5).abs() < 2e-5,
        "{period}"
    );
}
