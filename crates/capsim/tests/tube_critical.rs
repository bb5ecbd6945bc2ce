//! Validation: the loss of a capsule's steady motion in a tube (the walk in the elongation
//! and Brent's maximisation of Ca, `capsim::tube::critical`).
//!
//! Truths independent of the search:
//! - at a fold the Jacobian of the ordinary steady equations (Ca fixed) is singular: its
//!   smallest singular value, relative to the largest, falls by orders from a regular point of
//!   the branch to the fold;
//! - no steady state lies just beyond the fold: Newton at fixed Ca from the fold's own state
//!   converges at 0.999 Ca_c and fails at 1.001 Ca_c;
//! - the walk's first point is the steady state it starts from (its elongation and Ca).
//!
//! Also: the uninflated capsule reached from an inflated one (the route in α) is the steady
//! state that a continuation in Ca reaches directly where that one exists (α = 0.03).

use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::critical::LossKind;
use capsim::tube::spec::{TubeSpec, PATH_PRESTRESS};
use capsim::tube::steady::{capsule_in_straight_tube, difference_jacobian};
use capsim::tube::TubeResolution;
use faer::Mat;

fn spec(alpha: f64, nodes: usize) -> TubeSpec {
    TubeSpec {
        confinement: 0.9,
        law: LawSpec::NeoHookean,
        prestress: alpha,
        ca: 0.05 / 3.0,
        nodes,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    }
}

/// σ_min/σ_max of the steady equations' Jacobian at (x, r, U, μ) and Ca.
fn conditioning(problem: &capsim::tube::capsule::CapsuleInTube, w: &[f64], ca: f64) -> f64 {
    let volume = problem.reference_volume();
    let residual = |v: &[f64]| problem.steady_residual(v, volume, ca);
    let j: Mat<f64> = difference_jacobian(&residual, w, &residual(w));
    let s = j.singular_values().unwrap();
    s[s.len() - 1] / s[0]
}

#[test]
fn the_fold_is_where_the_steady_jacobian_is_singular_and_no_state_lies_beyond() {
    let s = spec(0.05, 24);
    let options = NewtonOptions::default();
    let (branch, loss) = s.steady_loss(&options, &mut |_| {}).unwrap();
    println!(
        "{:?}: Ca_c {:.10e} (Ca_G {:.8e}), L₁/a {:.6}, bracket {:.1e}, gap {:.1e}, {} points",
        loss.kind,
        loss.ca,
        3.0 * loss.ca,
        loss.length,
        loss.bracket,
        loss.ca_gap,
        loss.walk.len()
    );
    assert_eq!(loss.kind, LossKind::Fold);
    assert!(loss.refined && loss.ca_gap < 1e-9 * loss.ca);
    let first = loss.walk[0];
    let start = &branch.last;
    assert!((first[0] - branch.problem.elongation(&start.x, &start.r)).abs() < 1e-14);
    assert!((first[1] - s.ca).abs() < 1e-12 * s.ca);

    let unknowns = |st: &capsim::tube::steady::TubeSteady| {
        let mut w: Vec<f64> = st.x.iter().chain(&st.r).copied().collect();
        w.extend([st.velocity, st.multiplier]);
        w
    };
    let regular = conditioning(&branch.problem, &unknowns(start), s.ca);
    let at_fold = conditioning(&branch.problem, &unknowns(&loss.state), loss.ca);
    println!("σ_min/σ_max: {regular:.2e} at Ca_G = 0.05, {at_fold:.2e} at the fold");
    assert!(at_fold < 1e-3 * regular);

    let mut problem = branch.problem;
    let fold = &loss.state;
    for (factor, exists) in [(0.999, true), (1.001, false)] {
        problem.ca = factor * loss.ca;
        let solved = problem.steady((&fold.x, &fold.r), fold.velocity, None, &options);
        println!(
            "Ca = {factor} Ca_c: {}",
            solved
                .as_ref()
                .map_or_else(|e| e.to_string(), |_| "steady".into())
        );
        assert_eq!(solved.is_ok(), exists, "Ca = {factor} Ca_c");
    }
}

#[test]
fn the_route_from_an_inflated_capsule_reaches_the_direct_continuations_state() {
    let alpha = 0.03;
    let s = spec(alpha, 24);
    let options = NewtonOptions::default();
    // Directly, in Ca at α = 0.03.
    let law = LawSpec::NeoHookean.law_with_prestress(alpha).unwrap();
    let (mut direct, x, r) =
        capsule_in_straight_tube(0.9, law, s.ca, 24, &TubeResolution::default()).unwrap();
    let by_ca = direct
        .steady_by_continuation((&x, &r), &options, &mut |_, _, _| {})
        .unwrap();
    let a = &by_ca[by_ca.len() - 1].1;
    // The route: at α = PATH_PRESTRESS in Ca, then in α (what the specification does below
    // PATH_PRESTRESS).
    let routed = s.steady_branch(&options, &mut |_| {}).unwrap();
    let b = &routed.last;
    let worst =
        a.x.iter()
            .zip(&b.x)
            .chain(a.r.iter().zip(&b.r))
            .map(|(p, q)| (p - q).abs())
            .fold(0.0f64, f64::max);
    println!(
        "α = {alpha} (route from {PATH_PRESTRESS}): U/V {:.12} and {:.12}, nodes within {worst:.1e}; {}",
        a.velocity,
        b.velocity,
        routed.route.describe()
    );
    assert!(worst < 1e-9 && (a.velocity - b.velocity).abs() < 1e-10);
}
