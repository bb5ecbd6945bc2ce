//! Diagnostic: eigenvalues of the semi-discrete dynamics dy/dt = v(y) of a capsule along its
//! transient (the default problem), from the linearised velocity: the unstable ones with the
//! node where their eigenvector peaks.
//!
//! Run: `cargo run --release --example transient_spectrum -- N T`
use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::jacobian::velocity_jacobian;
use capsim::solve::transient::{run_transient, TransientOptions};

fn main() -> Result<(), capsim::CapsimError> {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(64);
    let t_max: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(0.1);
    let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
        .with_nodes(n)
        .build()?;
    let opts = TransientOptions {
        t_max,
        ..TransientOptions::default()
    };
    let run = run_transient(&problem, &opts, &mut |_| {});
    let m = problem.nodes();
    let Some(jac) = velocity_jacobian(&problem, &run.meridian, problem.capillary_number()) else {
        eprintln!("no linearised velocity above N = 256");
        return Ok(());
    };
    let Ok(eig) = jac.eigen() else {
        eprintln!("the eigensolver failed on the {0}×{0} Jacobian", 2 * m);
        return Ok(());
    };
    let (vals, vecs) = (eig.S(), eig.U());
    let mut unstable: Vec<(f64, f64, usize)> = (0..2 * m)
        .filter(|&k| vals[k].re > 1e-6)
        .map(|k| {
            let peak = (0..2 * m)
                .max_by(|&a, &b| vecs[(a, k)].norm().total_cmp(&vecs[(b, k)].norm()))
                .unwrap();
            (vals[k].re, vals[k].im, peak)
        })
        .collect();
    unstable.sort_by(|a, b| b.0.total_cmp(&a.0));
    let most_stable = (0..2 * m).map(|k| vals[k].re).fold(0.0, f64::min);
    println!(
        "N = {n}, t = {:.4}: {} eigenvalues with Re > 0 (most negative Re {most_stable:.3e})",
        run.time,
        unstable.len()
    );
    for (re, im, peak) in unstable.iter().take(12) {
        let (class, j) = if *peak < m {
            ("x", *peak)
        } else {
            ("r", peak - m)
        };
        println!("  {re:10.3e} {im:+10.3e}i  peak at {class}[{j}] (node 0 at the pole)");
    }
    Ok(())
}
