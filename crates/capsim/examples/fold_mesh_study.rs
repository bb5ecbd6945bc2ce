//! The critical capillary number Ω_c of the neo-Hookean sphere (the fold of its steady branch)
//! at N = 16, 20, 24 with the project's error-bar rule.
//!
//! Run: `cargo run --release --example fold_mesh_study`

use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::continuation::ContinuationOptions;
use capsim::solve::critical::{critical_study, CRITICAL_NODES};

fn main() -> Result<(), capsim::CapsimError> {
    let spec = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.002);
    let study = critical_study(
        &spec,
        &CRITICAL_NODES,
        &ContinuationOptions::default(),
        &mut |_, _| {},
    )?;
    for (n, c) in study.nodes.iter().zip(study.folds()) {
        match c {
            Some(c) => println!("N = {n}: Ω_c = {c:.10}"),
            None => println!("N = {n}: no fold"),
        }
    }
    match &study.estimate {
        Some(e) => println!(
            "Ω_c = {:.8} ± {:.1e} ({}; observed order {})",
            e.value,
            e.error,
            if e.converged {
                "converged"
            } else {
                "NOT converged"
            },
            e.order.map_or("none".to_string(), |p| format!("{p:.2}"))
        ),
        None => println!("no fold at some resolution"),
    }
    Ok(())
}
