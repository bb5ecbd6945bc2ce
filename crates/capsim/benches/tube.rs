//! Benchmarks (divan) of a capsule in a tube: one velocity evaluation of the membrane (the
//! wall's equations solved with its load as a source) at N = 32 and 64 with the default wall
//! (352 nodes), the same at the viscosity ratio λ = 5 (the membrane's double layer coupled to
//! the wall), and the steady state at a/R = 0.9, Ca_G = 0.05 (neo-Hookean, α = 0.05, N = 32)
//! by the continuation in Ca from 10⁻³; the target for the steady state is 1 s on 2 cores.
//!
//! Run: `cargo bench --bench tube`.

use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::spec::TubeSpec;
use capsim::tube::TubeResolution;

fn main() {
    divan::main();
}

fn spec(nodes: usize) -> TubeSpec {
    TubeSpec {
        confinement: 0.9,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca: 0.05 / 3.0,
        nodes,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    }
}

#[divan::bench(args = [32, 64], sample_count = 20)]
fn membrane_velocity(bencher: divan::Bencher, n: usize) {
    let (problem, x, r) = spec(n).build().unwrap();
    // A deformed shape: the rest sphere stretched 2 % along the axis.
    let x: Vec<f64> = x.iter().map(|v| 1.02 * v).collect();
    bencher.bench(|| problem.velocity(divan::black_box(&x), &r, 1.0));
}

#[divan::bench(args = [32], sample_count = 20)]
fn membrane_velocity_at_viscosity_ratio_5(bencher: divan::Bencher, n: usize) {
    let (mut problem, x, r) = spec(n).build().unwrap();
    problem.set_viscosity_ratio(5.0);
    let x: Vec<f64> = x.iter().map(|v| 1.02 * v).collect();
    bencher.bench(|| problem.velocity(divan::black_box(&x), &r, 1.0));
}

#[divan::bench(sample_count = 3)]
fn steady_state_at_confinement_0_9() {
    let s = spec(32);
    let points = s
        .steady_branch(&NewtonOptions::default(), &mut |_| {})
        .unwrap()
        .points;
    divan::black_box(points);
}
