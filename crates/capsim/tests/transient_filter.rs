//! The spectral filter of the transient (`SpectralFilter`, a stated regularisation of the
//! bending-free membrane's compressive wrinkling; see `transient_wrinkling.rs` for the
//! instability) and the wrinkles' detection by the roughness of the shape (the upper half of
//! its spectrum). Truths: convergence in N — at N = 32 the wrinkles stay at round-off and the
//! run is unfiltered (`Auto` filters from N = 64 on, keeping a fixed number of modes); the
//! filtered runs at N = 64 and 128 must agree with it and, run to steady, with Newton's steady
//! state; the unfiltered N = 64 run wrinkles: it fails, and with the check off its D is off.
//! Default problem (neo-Hookean sphere, Ω = 0.05).

use capsim::geometry::shape::Shape;
use capsim::observables::Observables;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::{
    run_transient, SpectralFilter, Status, TransientOptions, TransientResult,
};
use capsim::solve::workflow::solve_steady;

fn problem(nodes: usize) -> capsim::problem::Problem {
    ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
        .with_nodes(nodes)
        .build()
        .unwrap()
}

/// The run, its D and volume drift at the end, and the largest roughness met.
fn run(nodes: usize, opts: TransientOptions) -> (TransientResult, f64, f64, f64) {
    let p = problem(nodes);
    let r = run_transient(&p, &opts, &mut |_| {});
    let o = Observables::of(&p, &r.meridian);
    let rough = r.history.iter().map(|h| h.roughness).fold(0.0, f64::max);
    println!(
        "N = {nodes} {:?}: {:?} at t = {:.4} in {} steps, D = {}, drift {:.2e}, roughness {rough:.1e} ({})",
        opts.spectral_filter, r.status, r.time, r.steps, o.deformation, o.volume_drift, r.reason
    );
    (r, o.deformation, o.volume_drift, rough)
}

fn to(t_max: f64, spectral_filter: SpectralFilter) -> TransientOptions {
    TransientOptions {
        t_max,
        spectral_filter,
        ..Default::default()
    }
}

#[test]
fn the_filtered_run_at_n_64_agrees_with_n_32_and_the_unfiltered_one_wrinkles() {
    let (_, d32, drift32, rough32) = run(32, to(0.5, SpectralFilter::Auto));
    // Measured: drift 7.2e-7, roughness 3.0e-10 (the smooth shape's spectral tail).
    assert!(
        drift32.abs() < 3e-6 && rough32 < 3e-9,
        "{drift32:e} {rough32:e}"
    );
    let (_, filtered, drift, rough) = run(64, to(0.5, SpectralFilter::Auto));
    // Measured: |ΔD| 1.7e-8, drift 6.9e-7, roughness 1.9e-10.
    assert!((filtered - d32).abs() < 2e-7, "{filtered} against {d32}");
    assert!(drift.abs() < 7e-6 && rough < 3e-9, "{drift:e} {rough:e}");
    // Without the filter the wrinkles grow from round-off: the roughness passes 1e-6 at
    // t = 0.191 with the spectrum turned up (1.4 times the band below), and the run fails
    // there. When they pass it depends on the round-off that seeds them: with the kernel
    // evaluated pair by pair (ellipke's piecewise polynomials) it was t = 0.158.
    let (r, _, _, _) = run(64, to(0.5, SpectralFilter::Off));
    assert_eq!(r.status, Status::Failed);
    assert!(
        r.reason.contains("wrinkled") && r.time < 0.3,
        "{}",
        r.reason
    );
    // With the check off it runs on and the wrinkles keep growing: the roughness reaches
    // 4.3e-6 at t = 0.5, 2e4 times the filtered run's (D is then 7e-8 off; 8.3e-6 off, with
    // the roughness at 7e-5, from the pairwise kernel's larger seed).
    let unchecked = TransientOptions {
        max_roughness: f64::INFINITY,
        ..to(0.5, SpectralFilter::Off)
    };
    let (_, unfiltered, _, rough_off) = run(64, unchecked);
    println!("unchecked: D {:.1e} off", (unfiltered - d32).abs());
    assert!(rough_off > 1e-6 && rough_off > 1e3 * rough, "{rough_off:e}");
}

/// The transient that once lost volume at N = 128: to steady, D converges in N and agrees
/// with Newton's steady state (the transient stops at the speed 1e-6: D within ~2e-7).
#[test]
fn the_run_to_steady_converges_up_to_n_128() {
    let p = problem(64);
    let newton = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap();
    let truth = Observables::of(&p, newton.meridian()).deformation;
    println!("Newton at N = 64: D = {truth}");
    let mut last: Option<f64> = None;
    for n in [32, 64, 128] {
        let (r, d, drift, _) = run(n, to(50.0, SpectralFilter::Auto));
        assert_eq!(r.status, Status::Steady, "N = {n}: {}", r.reason);
        // Measured: D − Newton (0.46508346) −1.5e-7 / −1.6e-7 / −1.7e-7 (N = 32 / 64 / 128), drift
        // 8.4e-7 / 7.9e-7 / 7.6e-7, in 884 / 869 / 914 steps.
        assert!((d - truth).abs() < 1e-6, "N = {n}: {d} against {truth}");
        assert!(drift.abs() < 3e-6, "N = {n}: drift {drift:e}");
        assert!(r.steps < 2000, "N = {n}: {} steps", r.steps);
        if let Some(prev) = last {
            assert!((d - prev).abs() < 2e-7, "N = {n}: {d} against {prev}");
        }
        last = Some(d);
    }
}

#[test]
#[ignore = "about 20 s: cargo test --release --test transient_filter -- --ignored"]
fn at_n_96_the_filtered_run_converges_and_the_unfiltered_one_fails() {
    let (_, d64, _, _) = run(64, to(0.5, SpectralFilter::Auto));
    let (r, d96, drift, _) = run(96, to(0.5, SpectralFilter::Auto));
    // Measured: |ΔD| 1e-9, drift 6.8e-7.
    assert_eq!(r.status, Status::Unfinished);
    assert!(
        (d96 - d64).abs() < 1e-8 && drift.abs() < 7e-6,
        "{d96} {drift:e}"
    );
    // Without the filter the roughness passes its limit at t = 0.10.
    let (r, _, _, _) = run(96, to(0.5, SpectralFilter::Off));
    assert_eq!(r.status, Status::Failed);
    assert!(r.reason.contains("wrinkled"), "{}", r.reason);
}
