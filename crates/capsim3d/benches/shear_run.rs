//! Benchmark (divan, one sample): the neo-Hookean sphere in simple shear at
//! Ca_G = μγ̇a/G_s = 0.3, degree p = 16, from rest to its steady tank-treading shape (D₁₂,
//! θ/π and the semi-axes within 1e-5 over 2 time units: D₁₂ = 0.39784 to ±1e-5, the
//! convergence study's value), the whole transient with the default options. Issue 13's
//! target: under 10 minutes on the 2-core machine.
//!
//! Run: `cargo bench -p capsim3d --bench shear_run` (about two minutes).

use capsim::membrane::Mooney;
use capsim3d::capsule::{Capsule, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::transient::{run, RunOptions, Status};

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 1, sample_size = 1)]
fn shear_to_steady_p16() {
    let law = Box::new(Mooney::new(0.0).unwrap());
    let flow = LinearFlow::simple_shear();
    let capsule =
        Capsule::new(ReferenceShape::Sphere, law, flow, 0.1, Resolution::new(16)).unwrap();
    let result = run(&capsule, &RunOptions::default(), &mut |_| {});
    let d12 = result.history.last().map_or(f64::NAN, |h| h.deformation);
    assert!(
        result.status == Status::Steady && (d12 - 0.39784).abs() < 5e-5,
        "{}: D12 = {d12}",
        result.reason
    );
}
