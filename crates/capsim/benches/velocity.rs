//! Benchmarks (divan): one boundary-integral velocity evaluation of a deformed neo-Hookean
//! capsule at N = 16 … 256 material points on the quarter meridian, and one transient run to
//! steady state (neo-Hookean sphere, Ω = 0.05, tol 1e-6).
//!
//! Run: `cargo bench --bench velocity` (set `RAYON_NUM_THREADS=1` for one-core figures).

use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::problem::{LawSpec, Problem, ProblemSpec};
use capsim::solve::transient::{run_transient, TransientOptions};

fn main() {
    divan::main();
}

fn sphere(n: usize) -> Problem {
    ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
        .with_nodes(n)
        .build()
        .unwrap()
}

/// A deformed state: the isovolumic 1.5 spheroid seen from the sphere's reference.
fn deformed_state(n: usize) -> (Problem, Meridian) {
    let problem = sphere(n);
    let s = Shape::isovolumic(ShapeKind::Spheroid, 1.5).unwrap();
    let (x, r) = s.node_positions(problem.discretization().labels());
    (problem, Meridian::new(x, r))
}

#[divan::bench(args = [16, 32, 64, 128, 256], sample_count = 20)]
fn velocity_evaluation(bencher: divan::Bencher, n: usize) {
    let (problem, m) = deformed_state(n);
    bencher.bench(|| problem.evaluate(divan::black_box(&m)));
}

#[divan::bench(sample_count = 3)]
fn transient_to_steady_state(bencher: divan::Bencher) {
    let problem = sphere(32);
    bencher.bench(|| run_transient(&problem, &TransientOptions::default(), &mut |_| {}));
}
