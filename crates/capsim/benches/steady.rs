//! Benchmarks (divan) of the steady solvers: one Newton steady state (neo-Hookean sphere,
//! Ω = 0.05, from the reference shape), the whole branch to the refined fold, and the mesh study
//! of `capsim critical` (branches at N = 16, 20, 24).
//!
//! Run: `cargo bench --bench steady`.

use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, Problem, ProblemSpec};
use capsim::solve::continuation::{trace_branch, ContinuationOptions};
use capsim::solve::fold::{critical_study, CRITICAL_NODES};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::steady::solve_steady;

fn main() {
    divan::main();
}

fn spec(ca: f64) -> ProblemSpec {
    ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, ca)
}

fn sphere(ca: f64, n: usize) -> Problem {
    spec(ca).with_nodes(n).build().unwrap()
}

#[divan::bench(args = [16, 32], sample_count = 5)]
fn newton_steady_state(bencher: divan::Bencher, n: usize) {
    let p = sphere(0.05, n);
    bencher.bench(|| solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap());
}

#[divan::bench(args = [16, 24], sample_count = 3)]
fn branch_to_refined_fold(bencher: divan::Bencher, n: usize) {
    let p = sphere(0.01, n);
    bencher.bench(|| trace_branch(&p, &ContinuationOptions::default(), &mut |_| {}).unwrap());
}

#[divan::bench(sample_count = 2)]
fn critical_mesh_study(bencher: divan::Bencher) {
    bencher.bench(|| {
        critical_study(
            &spec(0.01),
            &CRITICAL_NODES,
            &ContinuationOptions::default(),
            &mut |_, _| {},
        )
        .unwrap()
    });
}
