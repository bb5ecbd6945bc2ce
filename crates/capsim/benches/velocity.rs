//! Benchmarks (divan): one boundary-integral velocity evaluation of a deformed neo-Hookean
//! capsule at N = 16 … 256 material points on the quarter meridian, its linearisation (Newton's
//! velocity Jacobian) at N = 16 … 64, the same evaluation at λ = 5 (double
//! layer assembled and solved) at N = 32 and 64, and one transient run to steady state
//! (neo-Hookean sphere, Ω = 0.05, tol 1e-6) at λ = 1 and λ = 5.
//!
//! Run: `cargo bench --bench velocity` (set `RAYON_NUM_THREADS=1` for one-core figures).

use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::problem::{LawSpec, Problem, ProblemSpec};
use capsim::solve::transient::{run_transient, TransientOptions};

fn main() {
    divan::main();
}

fn sphere_at(n: usize, lambda: f64) -> Problem {
    ProblemSpec {
        viscosity_ratio: lambda,
        ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05).with_nodes(n)
    }
    .build()
    .unwrap()
}

fn sphere(n: usize) -> Problem {
    sphere_at(n, 1.0)
}

/// A deformed state: the isovolumic 1.5 spheroid seen from the sphere's reference.
fn deformed_state_at(n: usize, lambda: f64) -> (Problem, Meridian) {
    let problem = sphere_at(n, lambda);
    let s = Shape::isovolumic(ShapeKind::Spheroid, 1.5).unwrap();
    let (x, r) = s.node_positions(problem.discretization().labels());
    (problem, Meridian::new(x, r))
}

fn deformed_state(n: usize) -> (Problem, Meridian) {
    deformed_state_at(n, 1.0)
}

#[divan::bench(args = [16, 32, 64, 128, 256], sample_count = 200)]
fn velocity_evaluation(bencher: divan::Bencher, n: usize) {
    let (problem, m) = deformed_state(n);
    bencher.bench(|| problem.evaluate(divan::black_box(&m)));
}

/// Newton's velocity Jacobian ∂v/∂y by the linearisation (to compare with the 2M evaluations
/// of a difference Jacobian).
#[divan::bench(args = [16, 32, 64], sample_count = 10)]
fn velocity_jacobian(bencher: divan::Bencher, n: usize) {
    let (problem, m) = deformed_state(n);
    bencher.bench(|| {
        capsim::solve::jacobian::velocity_jacobian(&problem, divan::black_box(&m), 0.05).unwrap()
    });
}

#[divan::bench(sample_count = 3)]
fn transient_to_steady_state(bencher: divan::Bencher) {
    let problem = sphere(32);
    bencher.bench(|| run_transient(&problem, &TransientOptions::default(), &mut |_| {}));
}

#[divan::bench(args = [32, 64], sample_count = 10)]
fn velocity_evaluation_at_lambda_5(bencher: divan::Bencher, n: usize) {
    let (problem, m) = deformed_state_at(n, 5.0);
    bencher.bench(|| problem.evaluate(divan::black_box(&m)));
}

#[divan::bench(sample_count = 2)]
fn transient_to_steady_state_at_lambda_5(bencher: divan::Bencher) {
    let problem = sphere_at(32, 5.0);
    bencher.bench(|| run_transient(&problem, &TransientOptions::default(), &mut |_| {}));
}
