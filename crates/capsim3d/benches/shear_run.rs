//! Benchmark (divan, one sample): the shear benchmark of `capsim3d::validation` (the
//! neo-Hookean sphere in simple shear at Ca_G = μγ̇a/G_s = 0.3, degree p = 16) from rest to its
//! steady tank-treading shape (D₁₂, θ/π and the semi-axes within 1e-5 over 2 time units), the
//! whole transient with the default options, its D₁₂ checked against the problem's reference
//! (0.39784, the convergence study's value). Target: under 10 minutes on 2 cores.
//!
//! Run: `cargo bench -p capsim3d --bench shear_run` (about two minutes).

use capsim3d::transient::{run_transient, Status, TransientOptions};
use capsim3d::validation::shear_benchmark;

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 1, sample_size = 1)]
fn shear_to_steady_p16() {
    let v = shear_benchmark();
    let capsule = v.problem.build().unwrap();
    let result = run_transient(&capsule, &TransientOptions::default(), &mut |_| {});
    let d12 = result.history.last().map_or(f64::NAN, |h| h.deformation);
    let off = (d12 - v.reference.value).abs();
    assert!(
        result.status == Status::Steady && off < 5.0 * v.reference.uncertainty,
        "{}: D12 = {d12} ({})",
        result.reason,
        v.reference.source
    );
}
