//! The two deformation measures against their definitions: the paper's D (§5.1) is measured
//! from the reference semi-axes and vanishes at rest for every shape; Taylor's (L − B)/(L + B)
//! is that of the current shape alone. For a sphere they coincide.

use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::observables::Observables;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::{newton::NewtonOptions, workflow::solve_steady};

#[test]
fn at_rest_the_paper_d_vanishes_and_taylor_d_is_that_of_the_shape() {
    for aspect in [0.5, 2.0] {
        let shape = Shape::isovolumic(ShapeKind::Spheroid, aspect).unwrap();
        let problem = ProblemSpec::new(shape, LawSpec::NeoHookean, 0.05)
            .with_nodes(16)
            .build()
            .unwrap();
        let o = Observables::of(&problem, problem.reference_meridian());
        let taylor = (aspect - 1.0) / (aspect + 1.0);
        println!(
            "A/B = {aspect}: D = {:.2e}, Taylor D = {}",
            o.deformation, o.taylor_deformation
        );
        assert!(o.deformation.abs() < 1e-14);
        assert!((o.taylor_deformation - taylor).abs() < 1e-14);
    }
}

#[test]
fn for_a_sphere_the_two_measures_coincide() {
    let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
        .with_nodes(16)
        .build()
        .unwrap();
    let state = solve_steady(
        &problem,
        problem.reference_meridian(),
        &NewtonOptions::default(),
    )
    .unwrap();
    let o = Observables::of(&problem, state.meridian());
    println!("D = {}, Taylor D = {}", o.deformation, o.taylor_deformation);
    assert!(o.deformation > 0.4);
    assert!((o.deformation - o.taylor_deformation).abs() < 1e-14);
}
