//! The steady shape of a neo-Hookean sphere in the elongational flow at Ω = 0.05 by Newton's
//! method, with its observables and stability.
//!
//! Run: `cargo run --release --example steady_sphere`

use capsim::geometry::shape::Shape;
use capsim::observables::Observables;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::unstable_modes;
use capsim::solve::workflow::solve_steady;

fn main() -> Result<(), capsim::CapsimError> {
    let spec = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05);
    let problem = spec.build()?;
    let state = solve_steady(
        &problem,
        problem.reference_meridian(),
        &NewtonOptions::default(),
    )?;
    let o = Observables::of(&problem, state.meridian());
    println!("neo-Hookean sphere, Ω = 0.05, N = {}", problem.nodes());
    let residuals: Vec<String> = state.residuals.iter().map(|r| format!("{r:.1e}")).collect();
    println!("  Newton residuals     {}", residuals.join(" → "));
    println!("  deformation D        {:.8}", o.deformation);
    println!("  max stretch λ_s      {:.8}", o.max_stretch);
    println!("  σ_ss at the equator  {:.8}", o.equator_tension);
    println!(
        "  unstable modes       {}",
        unstable_modes(&problem, &state)?
    );
    Ok(())
}
