//! Benchmarks (divan) of the steady solvers: one Newton steady state (neo-Hookean sphere,
//! Ω = 0.05, from the reference shape), the whole branch to the refined fold, the mesh study
//! of `capsim critical` (branches at N = 16, 20, 24, without the points' stability as the
//! command does), and at the viscosity ratio λ = 5: the drop's fold with its mesh study and the
//! capsule's transient from rest to steady state (N = 16, tolerance 1e-6).
//!
//! Run: `cargo bench --bench steady`.

use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, Problem, ProblemSpec};
use capsim::solve::continuation::{trace_branch, ContinuationOptions};
use capsim::solve::critical::{critical_study, CRITICAL_NODES};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::{run_transient, Status, TransientOptions};
use capsim::solve::workflow::solve_steady;
use capsim::validation::problems::default_sphere;

fn main() {
    divan::main();
}

fn spec(ca: f64) -> ProblemSpec {
    ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, ca)
}

fn sphere(ca: f64, n: usize) -> Problem {
    spec(ca).with_nodes(n).build().unwrap()
}

/// The validation problem `default_sphere` (the neo-Hookean sphere at Ω = 0.05).
#[divan::bench(args = [16, 32], sample_count = 5)]
fn newton_steady_state(bencher: divan::Bencher, n: usize) {
    let p = default_sphere(n).problem.build().unwrap();
    bencher.bench(|| solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap());
}

#[divan::bench(args = [16, 24], sample_count = 3)]
fn branch_to_refined_fold(bencher: divan::Bencher, n: usize) {
    let p = sphere(0.01, n);
    bencher.bench(|| trace_branch(&p, &ContinuationOptions::default(), &mut |_| {}).unwrap());
}

/// The continuation settings of `capsim critical`.
fn critical_options() -> ContinuationOptions {
    ContinuationOptions {
        stability: false,
        ..Default::default()
    }
}

#[divan::bench(sample_count = 2)]
fn critical_mesh_study(bencher: divan::Bencher) {
    bencher.bench(|| {
        critical_study(
            &spec(0.01),
            &CRITICAL_NODES,
            &critical_options(),
            &mut |_, _| {},
        )
        .unwrap()
    });
}

#[divan::bench(sample_count = 2)]
fn drop_critical_mesh_study_at_lambda_5(bencher: divan::Bencher) {
    let drop = ProblemSpec {
        viscosity_ratio: 5.0,
        ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::Drop, 0.002)
    };
    bencher.bench(|| {
        critical_study(&drop, &CRITICAL_NODES, &critical_options(), &mut |_, _| {}).unwrap()
    });
}

#[divan::bench(sample_count = 3)]
fn capsule_transient_at_lambda_5(bencher: divan::Bencher) {
    let p = ProblemSpec {
        viscosity_ratio: 5.0,
        ..spec(0.05)
    }
    .with_nodes(16)
    .build()
    .unwrap();
    let opts = TransientOptions {
        tol: 1e-6,
        ..Default::default()
    };
    bencher.bench(|| {
        let run = run_transient(&p, &opts, &mut |_| {});
        assert_eq!(run.status, Status::Steady);
    });
}
