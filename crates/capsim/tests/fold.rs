//! The fold of the steady branch (the critical capillary number): along the pseudo-arclength
//! branch dΩ/ds changes sign at the fold and exactly one eigenvalue of the linearised dynamics
//! crosses zero there; Ω_c does not depend on the continuation step; the mesh study's error
//! bar covers the converged value (truth: a convergence study at N = 32, 40, 48, typed here);
//! the drop branch starts on Taylor's slope 105/32; and transient runs (the paper's procedure,
//! an independent algorithm) are steady just below Ω_c and burst just above.

mod common;

use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::continuation::{trace_branch, ContinuationOptions};
use capsim::solve::critical::{critical_study, MeshEstimate, CRITICAL_NODES};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::steady::{newton, SteadyUnknowns};
use capsim::solve::transient::{run_transient, Status, TransientOptions};

fn fold_of(law: LawSpec, n: usize, opts: &ContinuationOptions) -> f64 {
    let p = common::sphere(law, opts.ca_start, n);
    trace_branch(&p, opts, &mut |_| {})
        .unwrap()
        .fold
        .expect("a fold")
        .ca
}

#[test]
fn fold_slope_sign_change_and_one_eigenvalue_crosses() {
    let p = common::sphere(LawSpec::NeoHookean, 0.01, 16);
    let b = trace_branch(&p, &ContinuationOptions::default(), &mut |_| {}).unwrap();
    let fold = b.fold.expect("a fold");
    println!(
        "Ω_c = {:.8}, D = {:.5}, λ_s = {:.4}, refined: {}",
        fold.ca,
        fold.deformation,
        fold.max_stretch,
        fold.refined()
    );
    // Before and after the fold along the branch (by the pole half-length: the secant slope of
    // the first point past the fold can still be positive).
    let pole = |q: &&capsim::solve::continuation::BranchPoint| p.semi_axes(&q.meridian).0;
    let before: Vec<_> = b.points.iter().filter(|q| pole(q) < fold.pole).collect();
    let after: Vec<_> = b.points.iter().filter(|q| pole(q) > fold.pole).collect();
    assert!(after.iter().any(|q| q.ca_slope < 0.0), "dΩ/ds changes sign");
    assert!(!before.is_empty() && !after.is_empty());
    assert!(
        before.iter().all(|p| p.unstable_modes == Some(0)),
        "stable branch before the fold"
    );
    assert!(
        after.iter().all(|p| p.unstable_modes == Some(1)),
        "one unstable mode after the fold"
    );
    assert!(
        b.points.iter().all(|p| p.ca <= fold.ca + 1e-9),
        "Ω_c is the largest Ω on the branch"
    );
}

/// The fold is the largest Ω of the branch: along the branch parametrised by the pole
/// half-length a (Newton with `x_pole = a`, an independent solve), Ω(a_c ± δ) lies below Ω_c
/// by about |Ω''| δ²/2 for δ = 1e-3 and 1e-2, and no branch point lies above it. For the drop,
/// Newton at a fixed Ω from the last point before the fold converges at Ω_c − 1e-9 and not at
/// Ω_c + 1e-9 (for a capsule the fold is too flat for a fixed-Ω Newton to tell: |Ω''| ≈ 4e-3
/// against 0.1 for the drop). The parabolic refinement that the extended system replaced
/// stopped on a clamped vertex and put the drop's fold 3e-7 below steady states Newton finds.
#[test]
fn no_steady_state_beyond_the_reported_fold() {
    for law in [LawSpec::Drop, LawSpec::NeoHookean] {
        let p = common::sphere(law, 0.002, 16);
        let b = trace_branch(&p, &ContinuationOptions::default(), &mut |_| {}).unwrap();
        let fold = b.fold.expect("a fold");
        assert!(fold.refined(), "{fold:?}");
        assert!(b.points.iter().all(|q| q.ca <= fold.ca + 1e-12));
        let nearest = b
            .points
            .iter()
            .min_by(|q, r| {
                let d = |q: &&capsim::solve::continuation::BranchPoint| {
                    (p.semi_axes(&q.meridian).0 - fold.pole).abs()
                };
                d(q).total_cmp(&d(r))
            })
            .expect("points");
        let (m, disc) = (p.nodes(), p.discretization());
        let at_pole = |a: f64| {
            let pole = move |w: &[f64]| disc.semi_axes(&w[..m], &w[m..2 * m]).0 - a;
            newton(
                &p,
                &nearest.unknowns(),
                Some(&pole),
                &NewtonOptions::default(),
            )
            .expect("a steady state at the pole position")
            .capillary_number()
        };
        let below: Vec<f64> = [-1e-2, -1e-3, 1e-3, 1e-2]
            .iter()
            .map(|d| fold.ca - at_pole(fold.pole + d))
            .collect();
        println!(
            "{}: Ω_c = {:.12} at a = {:.6} (bracket {:.1e}); Ω_c − Ω(a_c ± δ) for δ = \
             −1e-2, −1e-3, 1e-3, 1e-2: {:?}",
            law.name(),
            fold.ca,
            fold.pole,
            fold.bracket,
            below,
        );
        // Ω_c − Ω(a_c ± δ) = κ (δ ∓ ε)²/2 with κ = |Ω''| and ε the offset of the true vertex
        // from a_c: positive on both sides, and the offset measured at δ = 1e-3 costs less than
        // 3e-12 in Ω (reached: ε = 1.3e-6 for the drop, 1.3e-5 for the capsule; Ω error 1e-13,
        // 3e-13; the tangent-based extended system it replaced left 1.7e-11 on the capsule at
        // N = 16 and 4e-6 at N = 48).
        assert!(below.iter().all(|&d| d > 0.0), "{below:?}");
        let (fm, fp, delta) = (below[1], below[2], 1e-3);
        let kappa = (fm + fp) / (delta * delta);
        let offset = delta * (fm - fp) / (2.0 * (fm + fp));
        let omega_error = 0.5 * kappa * offset * offset;
        println!("κ = {kappa:.2e}, vertex offset {offset:.1e}, Ω error {omega_error:.1e}");
        assert!(omega_error < 3e-12, "{omega_error:e}");
        if law.is_fluid() {
            let before = b
                .points
                .iter()
                .rfind(|q| q.ca_slope > 0.0)
                .expect("points before the fold");
            let fixed = |ca: f64| {
                let start = SteadyUnknowns {
                    capillary_number: ca,
                    ..before.unknowns()
                };
                newton(
                    &p.with_capillary_number(ca),
                    &start,
                    None,
                    &NewtonOptions::default(),
                )
            };
            assert!(fixed(fold.ca - 1e-9).is_ok());
            assert!(fixed(fold.ca + 1e-9).is_err());
        }
    }
}

#[test]
fn critical_ca_does_not_depend_on_the_step() {
    let base = ContinuationOptions::default();
    let a = fold_of(LawSpec::NeoHookean, 12, &base);
    let finer = ContinuationOptions {
        max_step: 0.03,
        ..base
    };
    let b = fold_of(LawSpec::NeoHookean, 12, &finer);
    println!(
        "Ω_c = {a:.12} (max step 0.08), {b:.12} (max step 0.03): |Δ| = {:.1e}",
        (a - b).abs()
    );
    assert!((a - b).abs() < 1e-9);
}

/// Ω_c of the neo-Hookean sphere from the convergence study at N = 32, 40, 48 (run with
/// `cargo test --release -- --ignored converged_critical`): 0.0818911297, 0.0818907496,
/// 0.0818907526, error bar 3.0e-9.
const NEO_HOOKEAN_CRITICAL: f64 = 0.081_890_75;

/// The mesh study of the neo-Hookean sphere's fold at the resolutions `nodes`.
fn neo_hookean_study(nodes: &[usize]) -> MeshEstimate {
    let spec = ProblemSpec::new(
        capsim::geometry::shape::Shape::unit_sphere(),
        LawSpec::NeoHookean,
        0.05,
    );
    let study = critical_study(
        &spec,
        nodes,
        &ContinuationOptions::default(),
        &mut |_, _| {},
    )
    .unwrap();
    let e = study.estimate.clone().expect("folds at every resolution");
    println!(
        "Ω_c by N {:?}: {:?}; estimate {e:?}",
        study.nodes,
        study.folds()
    );
    e
}

#[test]
fn mesh_study_error_bar_covers_the_converged_critical_ca() {
    let e = neo_hookean_study(&CRITICAL_NODES);
    assert!(e.converged, "{e:?}");
    let off = (e.value - NEO_HOOKEAN_CRITICAL).abs();
    println!(
        "|Ω_c(24) − converged| = {off:.1e}, error bar {:.1e}",
        e.error
    );
    assert!(
        off <= e.error,
        "error bar {:.1e} < actual error {off:.1e}",
        e.error
    );
    // Reached: |Ω_c(24) − converged| = 1.2e-6 under an error bar of 2.2e-6 (the same as before
    // Brent: the capsule's parabolic refinement happened to converge).
    assert!(e.error < 1e-5, "error bar {:.1e}", e.error);
}

#[test]
#[ignore = "convergence study, about a minute: cargo test --release -- --ignored converged_critical"]
fn converged_critical_ca_of_the_neo_hookean_sphere() {
    let e = neo_hookean_study(&[32, 40, 48]);
    assert!(e.converged);
    assert!((e.value - NEO_HOOKEAN_CRITICAL).abs() < e.error.max(1e-8));
}

#[test]
fn drop_branch_starts_on_taylors_slope() {
    let opts = ContinuationOptions {
        ca_start: 0.001,
        ..Default::default()
    };
    let p = common::sphere(LawSpec::Drop, 0.001, 16);
    let b = trace_branch(&p, &opts, &mut |_| {}).unwrap();
    let first = &b.points[0];
    let slope = first.deformation / first.ca;
    // At Ca = 0.001 the O(Ca) correction to D/Ca is about 0.3 %.
    let err = (slope / (105.0 / 32.0) - 1.0).abs();
    println!(
        "D/Ca at Ca = {}: {slope:.6} (Taylor 3.28125), rel. {err:.1e}",
        first.ca
    );
    assert!(err < 0.01);
}

#[test]
fn transients_bracket_the_fold() {
    let fold = fold_of(LawSpec::NeoHookean, 16, &ContinuationOptions::default());
    let opts = TransientOptions::default();
    // N = 24 for the transients: at N = 16 the discrete steady state near the fold is
    // resolution-limited at a speed ~1e-6 (the default tolerance).
    let below = run_transient(
        &common::sphere(LawSpec::NeoHookean, fold - 0.002, 24),
        &opts,
        &mut |_| {},
    );
    let above = run_transient(
        &common::sphere(LawSpec::NeoHookean, fold + 0.002, 24),
        &opts,
        &mut |_| {},
    );
    println!(
        "Ω_c = {fold:.6}: at −0.002 {:?}, at +0.002 {:?} ({})",
        below.status, above.status, above.reason
    );
    assert_eq!(below.status, Status::Steady);
    assert_eq!(above.status, Status::Burst);
}

/// The paper's (3.10a) as printed, q_s/λ_s², is a misprint: with it the sphere's branch folds
/// far below the paper's own bounds 0.083 < Ω_c < 0.086 (Table 2), without it just below them.
#[test]
fn printed_tangential_load_contradicts_table_2() {
    let opts = ContinuationOptions::default();
    let fold = |paper: bool| {
        let spec = ProblemSpec {
            paper_qs_factor: paper,
            ..ProblemSpec::new(
                capsim::geometry::shape::Shape::unit_sphere(),
                LawSpec::NeoHookean,
                0.01,
            )
            .with_nodes(12)
        };
        let p = spec.build().unwrap();
        trace_branch(&p, &opts, &mut |_| {})
            .unwrap()
            .fold
            .expect("a fold")
            .ca
    };
    let (printed, ours) = (fold(true), fold(false));
    println!("Ω_c with q_s/λ_s²: {printed:.5}; with q_s: {ours:.5}");
    assert!(printed < 0.05, "{printed}");
    assert!((0.080..0.083).contains(&ours), "{ours}");
}

/// Mesh convergence of the drop's critical capillary number at λ = 0.1, 1, 10 (a convergence
/// study: the changes between N = 16, 20, 24 shrink with an observed order above 1). Reached:
/// 0.086890062 ± 2.0e-10, 0.060154697 ± 6.3e-11, 0.050986948 ± 5.1e-10 (the parabolic
/// refinement before Brent's maximisation gave 0.086890025, 0.060154372, 0.050986303: below
/// the maximum).
#[test]
#[ignore = "convergence study, about a minute: cargo test --release -- --ignored drop_critical"]
fn drop_critical_ca_converges_at_every_viscosity_ratio() {
    for lambda in [0.1, 1.0, 10.0] {
        let spec = ProblemSpec {
            viscosity_ratio: lambda,
            ..ProblemSpec::new(
                capsim::geometry::shape::Shape::unit_sphere(),
                LawSpec::Drop,
                0.05,
            )
        };
        let study = critical_study(
            &spec,
            &CRITICAL_NODES,
            &ContinuationOptions::default(),
            &mut |_, _| {},
        )
        .unwrap();
        let e = study.estimate.clone().expect("a fold at every resolution");
        println!(
            "λ = {lambda}: Ca_c = {:.9} ± {:.1e} (order {:?}, by N: {:?})",
            e.value,
            e.error,
            e.order,
            study.folds()
        );
        assert!(e.converged, "λ = {lambda}");
        assert!(e.order.is_some_and(|p| p > 1.0));
    }
}
