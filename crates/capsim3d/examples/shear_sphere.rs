//! A neo-Hookean sphere in simple shear in 3D, from rest over a short time at a coarse degree:
//! the transient's history of D₁₂ and the inclination θ/π, and where the shape stands.
//! (The converged tank-treading state needs p ≈ 16 and t ≈ 10: `capsim run3d`.)
//!
//! Run: `cargo run --release -p capsim3d --example shear_sphere -- [P] [T]` (defaults 8, 1).

use capsim3d::transient::{run_transient, TransientOptions};
use capsim3d::validation::shear_benchmark;

fn main() -> Result<(), capsim3d::error::CapsimError> {
    let args: Vec<String> = std::env::args().collect();
    let degree: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(8);
    let t_max: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1.0);
    let mut spec = shear_benchmark().problem;
    spec.resolution = capsim3d::capsule::Resolution::new(degree);
    let capsule = spec.build()?;
    let options = TransientOptions {
        t_max,
        ..TransientOptions::default()
    };
    let result = run_transient(&capsule, &options, &mut |_| {});
    println!(
        "Ca_G = 0.3, p = {degree}: {} ({})",
        result.status.name(),
        result.reason
    );
    for h in result.history.iter().step_by(10) {
        let angle = h
            .inclination_over_pi()
            .map_or("— (round)".to_string(), |a| format!("{a:+.6}"));
        println!("t = {:7.4}  D12 = {:.6}  θ/π = {angle}", h.t, h.deformation);
    }
    Ok(())
}
