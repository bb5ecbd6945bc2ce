//! The tank-treading period of a material point against the rigid sphere's: as Ca → 0 the
//! capsule turns as a sphere in simple shear, at the angular velocity γ̇/2 of the vorticity,
//! so a point of the shear plane returns after 4π/γ̇. The deviation is even in Ca (measured
//! 8.2e-5 at Ω = 0.001 and 1.8e-5 at Ω = 0.0005, ratio 4.5): extrapolated in Ω².

use capsim::membrane::Mooney;
use capsim3d::capsule::{Capsule, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::transient::{run, RunOptions};
use std::f64::consts::PI;

fn relative_period_gap(omega: f64) -> f64 {
    let law = Box::new(Mooney::new(0.0).unwrap());
    let capsule = Capsule::new(
        ReferenceShape::Sphere,
        law,
        LinearFlow::simple_shear(),
        omega,
        Resolution::new(4),
    )
    .unwrap();
    let options = RunOptions {
        t_max: 14.0,
        tol: 1e-14,
        shape_tol: 1e-14,
        ..RunOptions::default()
    };
    let result = run(&capsule, &options, &mut |_| {});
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
