//! Benchmarks (divan) of the steady solvers: one Newton steady state (neo-Hookean sphere,
//! Ω = 0.05, from the reference shape), the whole branch to the refined fold, and the mesh study
//! of `capsim critical` (branches at N = 16, 20, 24).
//!
//! Run: `cargo bench --bench steady`.

use capsim::continuation::{trace_branch, ContinuationOptions};
use capsim::membrane::Mooney;
use capsim::model::Problem;
use capsim::shape::Shape;
use capsim::steady::{solve_steady, SteadyOptions};

fn main() {
    divan::main();
}

fn sphere(ca: f64, n: usize) -> Problem {
    Problem::new(
        Shape::unit_sphere(),
        Box::new(Mooney::new(0.0).unwrap()),
        ca,
        n,
    )
    .unwrap()
}

#[divan::bench(args = [16, 32], sample_count = 5)]
fn newton_steady_state(bencher: divan::Bencher, n: usize) {
    let p = sphere(0.05, n);
    let (x0, r0) = p.reference_positions();
    bencher.bench(|| solve_steady(&p, &x0, &r0, &SteadyOptions::default()).unwrap());
}

#[divan::bench(args = [16, 24], sample_count = 3)]
fn branch_to_refined_fold(bencher: divan::Bencher, n: usize) {
    let p = sphere(0.01, n);
    bencher.bench(|| trace_branch(&p, &ContinuationOptions::default(), &mut |_| {}).unwrap());
}

#[divan::bench(sample_count = 2)]
fn critical_mesh_study(bencher: divan::Bencher) {
    bencher.bench(|| {
        for n in [16, 20, 24] {
            trace_branch(
                &sphere(0.01, n),
                &ContinuationOptions::default(),
                &mut |_| {},
            )
            .unwrap();
        }
    });
}
