//! Why a transient at high resolution loses volume: the compressed poles of a sphere starting in
//! elongational flow wrinkle (see `MAX_VOLUME_DRIFT` in `solve/transient.rs`).
//!
//! Truth: a planar membrane under tension σ between two fluids of equal viscosity, displaced
//! normally as w = ε cos(ks), relaxes at the rate σk/(4μ) — in the project's units (tensions E_s,
//! time 1/G) `σ k / (4Ω)` — and grows at that rate when σ < 0. A bending-free membrane under
//! compression is therefore unstable with a rate that grows without bound with k; on the grid
//! the fastest wave is the shortest, k ≈ π/Δs. The semi-discrete dynamics dy/dt = v(y) of the
//! sphere at t = 0.1 (poles compressed, σ ≈ −0.07) must show real positive eigenvalues at that
//! rate, peaked at the polar nodes, doubling when N doubles.

use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::transient::{run_transient, TransientOptions};
use faer::Mat;

/// (leading eigenvalue, its node index in y = [x; r], the estimate |σ_pole| π/(Δs · 4Ω)).
fn leading_polar_mode(nodes: usize) -> (f64, usize, f64) {
    let ca = 0.05;
    let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, ca)
        .with_nodes(nodes)
        .build()
        .unwrap();
    let opts = TransientOptions {
        t_max: 0.1,
        ..TransientOptions::default()
    };
    let run = run_transient(&problem, &opts, &mut |_| {});
    let m = problem.nodes();
    let y = run.meridian.to_vector();
    let v = |y: &[f64]| {
        let ev = problem.evaluate(&Meridian::from_vector(y, m));
        (
            ev.velocity_x
                .into_iter()
                .chain(ev.velocity_r)
                .collect::<Vec<f64>>(),
            ev.membrane,
        )
    };
    let (v0, membrane) = v(&y);
    let eps = 1e-7;
    let mut jac = Mat::<f64>::zeros(2 * m, 2 * m);
    for k in 0..2 * m {
        let mut yp = y.clone();
        yp[k] += eps;
        let vp = v(&yp).0;
        for i in 0..2 * m {
            jac[(i, k)] = (vp[i] - v0[i]) / eps;
        }
    }
    let eig = jac.eigen().unwrap();
    let (values, vectors) = (eig.S(), eig.U());
    let lead = (0..2 * m)
        .max_by(|&a, &b| values[a].re.total_cmp(&values[b].re))
        .unwrap();
    assert!(
        values[lead].im.abs() < 1e-6 * values[lead].re,
        "real: {:?}",
        values[lead]
    );
    let peak = (0..2 * m)
        .max_by(|&a, &b| {
            vectors[(a, lead)]
                .norm()
                .total_cmp(&vectors[(b, lead)].norm())
        })
        .unwrap();
    // Node 0 is the one nearest the pole.
    let sigma_pole = membrane.tension_s[0];
    assert!(
        sigma_pole < -0.05,
        "the pole is compressed at t = 0.1: σ = {sigma_pole}"
    );
    let (x, r) = (&run.meridian.x, &run.meridian.r);
    let ds = (x[1] - x[0]).hypot(r[1] - r[0]);
    let estimate = sigma_pole.abs() * std::f64::consts::PI / ds / (4.0 * ca);
    (values[lead].re, peak, estimate)
}

#[test]
fn compressed_poles_wrinkle_at_the_planar_rate() {
    let (coarse, peak, estimate) = leading_polar_mode(48);
    println!("N = 48: leading eigenvalue {coarse:.1}, estimate {estimate:.1}, peak at {peak}");
    // The planar estimate ignores the curvature and the variation of σ and Δs near the pole:
    // measured 0.88 of it at N = 48, 0.92 at N = 96.
    assert!(
        (coarse / estimate - 1.0).abs() < 0.2,
        "{coarse} vs {estimate}"
    );
    assert!(peak < 3, "axial displacement of a polar node: {peak}");
    let (fine, peak, estimate) = leading_polar_mode(96);
    println!("N = 96: leading eigenvalue {fine:.1}, estimate {estimate:.1}, peak at {peak}");
    assert!((fine / estimate - 1.0).abs() < 0.2, "{fine} vs {estimate}");
    assert!(peak < 3, "axial displacement of a polar node: {peak}");
    // The rate grows like k ∝ N: the transient is ill-posed under compression.
    assert!((fine / coarse - 2.0).abs() < 0.25, "{fine} / {coarse}");
}
