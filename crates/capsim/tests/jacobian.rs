//! Newton's Jacobian from the linearised velocity (`solve::jacobian`), for capsules and drops at
//! λ = 1 and λ ≠ 1, against fourth-order central differences of the velocity evaluation (the truth: the same discrete operator, differenced
//! with a step where truncation and round-off are both below 1e-9), and the quadratic
//! convergence it gives Newton; the membrane load's exact linearisation against differences of
//! the load.

mod common;

use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::geometry::Geometry;
use capsim::load_jacobian::normal_jacobian;
use capsim::problem::{LawSpec, Problem, ProblemSpec};
use capsim::solve::jacobian::velocity_jacobian;
use capsim::solve::newton::NewtonOptions;
use capsim::solve::steady::{newton, steady_without_transient, SteadyUnknowns};

/// Step of the differences, relative to max(|y_k|, 0.1): fourth-order central differences at
/// 1e-5 agree with those at 3e-5 to 3e-9 (at 1e-3 truncation dominates: 3e-4).
const STEP: f64 = 1e-5;

/// max |J − J_fd| / max |J_fd| at the nodes of a 1.4:1 prolate spheroid (the problem's own
/// reference shape stays its own, so the membrane is loaded).
fn jacobian_error(problem: &Problem) -> f64 {
    let ca = problem.capillary_number();
    let y = spheroid_nodes(problem);
    let analytic = velocity_jacobian(problem, &y, ca).expect("λ = 1");
    difference_error(&y, &analytic, STEP, |z| {
        let ev = problem.evaluate_at(z, ca);
        ev.velocity_x.into_iter().chain(ev.velocity_r).collect()
    })
}

#[test]
fn the_linearised_velocity_is_the_derivative_of_the_evaluation() {
    for (law, nodes) in [
        (LawSpec::NeoHookean, 16),
        (LawSpec::NeoHookean, 32),
        (LawSpec::Mooney { psi: 1.0 }, 24),
        (LawSpec::Skalak { c: 10.0 }, 24),
        (LawSpec::Drop, 24),
    ] {
        let e = jacobian_error(&common::sphere(law, 0.05, nodes));
        println!("{} N = {nodes}: relative error {e:.1e}", law.name());
        // Reached: 2.3e-11 … 7.9e-11 (near the differences' own accuracy: their stencils
        // cross the kernels' branch switches, the linearisation's do not).
        assert!(e < 3e-9, "{} N = {nodes}: {e:e}", law.name());
    }
}

#[test]
fn at_any_viscosity_ratio_too() {
    for (law, lambda) in [
        (LawSpec::Drop, 5.0),
        (LawSpec::Drop, 0.0),
        (LawSpec::NeoHookean, 0.2),
        (LawSpec::NeoHookean, 100.0),
    ] {
        let p = ProblemSpec {
            viscosity_ratio: lambda,
            ..ProblemSpec::new(Shape::unit_sphere(), law, 0.05)
        }
        .with_nodes(20)
        .build()
        .unwrap();
        let e = jacobian_error(&p);
        println!("{} λ = {lambda}: relative error {e:.1e}", law.name());
        // Reached: 1.3e-10 … 3.7e-9.
        assert!(e < 1e-8, "{} λ = {lambda}: {e:e}", law.name());
    }
}

#[test]
fn newton_converges_quadratically_with_it() {
    // From the steady state at Ω = 0.04 to the one at Ω = 0.05 (N = 32).
    let p = common::sphere(LawSpec::NeoHookean, 0.04, 32);
    let opts = NewtonOptions::default();
    let first = steady_without_transient(&p, p.reference_meridian(), &opts).unwrap();
    let start = SteadyUnknowns {
        capillary_number: 0.05,
        ..first.unknowns.clone()
    };
    let s = newton(&p.with_capillary_number(0.05), &start, None, &opts).unwrap();
    let r = &s.residuals;
    println!("residuals {r:?}");
    // Quadratic: r_{k+1} ≤ C r_k² with one C from the first full step to round-off.
    for k in 1..r.len() - 1 {
        if r[k + 1] > 1e-12 {
            assert!(r[k + 1] < 20.0 * r[k] * r[k], "{r:?}");
        }
    }
    assert!(r.len() <= 6, "{r:?}");
}

/// max |J − J_fd| / max |J_fd| of `exact` against fourth-order central differences of `f` in
/// the node positions y, with the step `relative_step` · max(|y_k|, 0.1).
fn difference_error(
    y: &Meridian,
    exact: &faer::Mat<f64>,
    relative_step: f64,
    f: impl Fn(&Meridian) -> Vec<f64>,
) -> f64 {
    let m = y.len();
    let base = y.to_vector();
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for k in 0..2 * m {
        let h = relative_step * base[k].abs().max(0.1);
        let at = |d: f64| {
            let mut w = base.clone();
            w[k] += d;
            f(&Meridian::from_vector(&w, m))
        };
        let (p1, n1, p2, n2) = (at(h), at(-h), at(2.0 * h), at(-2.0 * h));
        for i in 0..2 * m {
            let fd = (8.0 * (p1[i] - n1[i]) - (p2[i] - n2[i])) / (12.0 * h);
            worst = worst.max((exact[(i, k)] - fd).abs());
            scale = scale.max(fd.abs());
        }
    }
    worst / scale
}

/// The 1.4:1 spheroid's nodes for `problem` (its own reference shape stays its own).
fn spheroid_nodes(problem: &Problem) -> Meridian {
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 1.4).unwrap();
    let (x, r) = shape.node_positions(problem.discretization().labels());
    Meridian::new(x, r)
}

/// The exact linearisation of the membrane load (`Problem::load_jacobian`) against
/// fourth-order central differences of the load itself (`Problem::mechanics`), on the 1.4:1
/// spheroid's nodes for every law; and of the outward normal (`load_jacobian::normal_jacobian`,
/// a capsule's steady equations) against differences of `Geometry::new`.
#[test]
fn the_load_jacobian_is_the_derivative_of_the_load() {
    for (law, nodes) in [
        (LawSpec::NeoHookean, 16),
        (LawSpec::NeoHookean, 48),
        (LawSpec::Mooney { psi: 1.0 }, 24),
        (LawSpec::Mooney { psi: 0.2 }, 24),
        (LawSpec::Skalak { c: 10.0 }, 24),
        (LawSpec::Drop, 24),
    ] {
        let problem = common::sphere(law, 0.05, nodes);
        let y = spheroid_nodes(&problem);
        let (geometry, membrane) = problem.mechanics(&y);
        let exact = problem.load_jacobian(&geometry, &membrane).unwrap();
        let e = difference_error(&y, &exact, 1e-4 / nodes as f64, |z| {
            let (_, q) = problem.mechanics(z);
            q.load_x.into_iter().chain(q.load_r).collect()
        });
        println!("{} N = {nodes}: relative error {e:.1e}", law.name());
        // Reached: 5.6e-12 … 2.8e-11 (the differences' own accuracy).
        assert!(e < 3e-10, "{} N = {nodes}: {e:e}", law.name());
    }
    let problem = common::sphere(LawSpec::NeoHookean, 0.05, 32);
    let disc = problem.discretization();
    let y = spheroid_nodes(&problem);
    let exact = normal_jacobian(disc, &Geometry::new(disc, &y.x, &y.r));
    let e = difference_error(&y, &exact, 1e-4 / 32.0, |z| {
        let n = Geometry::new(disc, &z.x, &z.r).normal;
        n.iter().map(|n| n.0).chain(n.iter().map(|n| n.1)).collect()
    });
    println!("the normal, N = 32: relative error {e:.1e}");
    // Reached: 1.0e-10.
    assert!(e < 1e-9, "the normal: {e:e}");
}
