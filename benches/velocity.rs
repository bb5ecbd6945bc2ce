//! Benchmarks (divan): one boundary-integral velocity evaluation of a deformed neo-Hookean
//! capsule at N = 16 … 256 material points on the quarter meridian, and one transient run to
//! steady state (neo-Hookean sphere, Ω = 0.05, tol 1e-6).
//!
//! Run: `cargo bench --bench velocity` (set `RAYON_NUM_THREADS=1` for one-core figures).

use capsim::membrane::Mooney;
use capsim::model::Problem;
use capsim::shape::{Shape, ShapeKind};
use capsim::transient::{run_transient, TransientOptions};

fn main() {
    divan::main();
}

/// A deformed state: the isovolumic 1.5 spheroid seen from the sphere's reference.
fn deformed_state(n: usize) -> (Problem, Vec<f64>, Vec<f64>) {
    let problem = Problem::new(
        Shape::unit_sphere(),
        Box::new(Mooney::new(0.0).unwrap()),
        0.05,
        n,
    )
    .unwrap();
    let s = Shape::isovolumic(ShapeKind::Spheroid, 1.5).unwrap();
    let (x, r) = s.node_positions(&problem.disc.labels);
    (problem, x, r)
}

#[divan::bench(args = [16, 32, 64, 128, 256], sample_count = 20)]
fn velocity_evaluation(bencher: divan::Bencher, n: usize) {
    let (problem, x, r) = deformed_state(n);
    bencher.bench(|| problem.evaluate(divan::black_box(&x), divan::black_box(&r)));
}

#[divan::bench(sample_count = 3)]
fn transient_to_steady_state(bencher: divan::Bencher) {
    let problem = Problem::new(
        Shape::unit_sphere(),
        Box::new(Mooney::new(0.0).unwrap()),
        0.05,
        32,
    )
    .unwrap();
    bencher.bench(|| run_transient(&problem, &TransientOptions::default(), &mut |_| {}));
}
