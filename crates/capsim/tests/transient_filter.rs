//! The spectral filter of the transient (`SpectralFilter`, a stated regularisation of the
//! bending-free membrane's compressive wrinkling; see `transient_wrinkling.rs` for the
//! instability). Truth: convergence in N — at N = 32 the wrinkles stay at round-off and the run
//! is unfiltered (`Auto` filters from N = 64 on); the filtered N = 64 (and N = 96) runs must agree
//! with it, while the unfiltered N = 64 run carries the wrinkles' trace and N = 96 fails on
//! its volume. Default problem (neo-Hookean sphere, Ω = 0.05) to t = 0.5.

use capsim::geometry::shape::Shape;
use capsim::observables::Observables;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::transient::{run_transient, SpectralFilter, Status, TransientOptions};

/// (status, D, volume drift) at t = 0.5.
fn run(nodes: usize, filter: SpectralFilter) -> (Status, f64, f64) {
    let p = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
        .with_nodes(nodes)
        .build()
        .unwrap();
    let opts = TransientOptions {
        t_max: 0.5,
        spectral_filter: filter,
        ..Default::default()
    };
    let r = run_transient(&p, &opts, &mut |_| {});
    let o = Observables::of(&p, &r.meridian);
    println!(
        "N = {nodes} {filter:?}: {:?} D = {} drift {:.2e}",
        r.status, o.deformation, o.volume_drift
    );
    (r.status, o.deformation, o.volume_drift)
}

#[test]
fn the_filtered_run_at_n_64_agrees_with_n_32_and_the_unfiltered_one_does_not() {
    let (_, d32, drift32) = run(32, SpectralFilter::Auto);
    assert!(drift32.abs() < 3e-6);
    let (_, filtered, drift) = run(64, SpectralFilter::Auto);
    // Measured: |ΔD| 1.7e-8, drift 6.9e-7.
    assert!((filtered - d32).abs() < 2e-7, "{filtered} against {d32}");
    assert!(drift.abs() < 7e-6, "{drift:e}");
    // Without the filter: ΔD 5.3e-6, drift 1.6e-5 (the wrinkles grown from round-off).
    let (_, unfiltered, drift_off) = run(64, SpectralFilter::Off);
    assert!((unfiltered - d32).abs() > 1e-6 && drift_off.abs() > 1e-5);
}

#[test]
#[ignore = "about 40 s: cargo test --release --test transient_filter -- --ignored"]
fn at_n_96_the_filtered_run_converges_and_the_unfiltered_one_fails() {
    let (_, d64, _) = run(64, SpectralFilter::Auto);
    let (status, d96, drift) = run(96, SpectralFilter::Auto);
    // Measured: |ΔD| 3.2e-7, drift −1.9e-6.
    assert_eq!(status, Status::Unfinished);
    assert!(
        (d96 - d64).abs() < 3e-6 && drift.abs() < 2e-5,
        "{d96} {drift:e}"
    );
    let (status, _, _) = run(96, SpectralFilter::Off);
    assert_eq!(status, Status::Failed);
}
