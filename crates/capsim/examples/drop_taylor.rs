//! A drop at λ = 1 against Taylor's small-deformation theory: D/Ca → 105/32 as Ca → 0.
//!
//! Run: `cargo run --release --example drop_taylor`

use capsim::geometry::shape::Shape;
use capsim::observables::deformation;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::workflow::solve_steady;

fn main() -> Result<(), capsim::CapsimError> {
    let taylor = 105.0 / 32.0;
    println!("{:>8} {:>12} {:>12}", "Ca", "D/Ca", "Taylor");
    for ca in [0.0025, 0.005, 0.01, 0.02, 0.04] {
        let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::Drop, ca)
            .with_nodes(16)
            .build()?;
        let s = solve_steady(
            &problem,
            problem.reference_meridian(),
            &NewtonOptions::default(),
        )?;
        let d = deformation(&problem, s.meridian());
        println!("{ca:>8} {:>12.6} {taylor:>12.6}", d / ca);
    }
    Ok(())
}
