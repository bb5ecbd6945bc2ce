//! The boundary velocity at a viscosity ratio λ ≠ 1 (the second-kind equation with the double
//! layer) against independent truths:
//! - at λ = 1 the operator is the identity: the solve returns its right-hand side;
//! - drop small deformation: Taylor's `D = 3(19λ+16)/(16λ+16) · Ca` (physics.md §3.1 in the
//!   project's flow), from steady drops at two small Ca extrapolated to Ca → 0;
//! - relaxation of a slightly deformed drop at rest: Cox's time constant
//!   `τ = (2λ+3)(19λ+16)/(40(λ+1))` (units μa/γ);
//! - a capsule's steady shape does not depend on λ (at rest the membrane load balances the
//!   flow whatever the viscosities), while its relaxation does: the transient's approach rate
//!   equals the slowest eigenvalue of the linearised dynamics at the same λ.

mod common;

use capsim::bim::double_layer::viscosity_ratio_solve;
use capsim::geometry::meridian::Geometry;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::observables::Observables;
use capsim::problem::{FlowSpec, LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::{run_transient, TransientOptions};
use capsim::solve::workflow::solve_steady;
use capsim::validation::checks::small_deformation_limit_at;

#[test]
fn at_lambda_one_the_solve_returns_its_right_hand_side() {
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 1.5).unwrap();
    let p = ProblemSpec::new(shape, LawSpec::NeoHookean, 0.05)
        .with_nodes(12)
        .build()
        .unwrap();
    let m = p.reference_meridian();
    let g = Geometry::new(p.discretization(), &m.x, &m.r);
    let b: Vec<f64> = (0..24).map(|i| (i as f64 * 0.37).sin()).collect();
    let u = viscosity_ratio_solve(
        p.discretization(),
        &m.x,
        &m.r,
        g.frame(),
        1.0,
        std::slice::from_ref(&b),
    );
    let worst = u[0]
        .iter()
        .zip(&b)
        .fold(0.0f64, |e, (a, b)| e.max((a - b).abs()));
    assert!(worst < 1e-15, "{worst:e}");
}

#[test]
fn a_drop_deforms_as_taylor_says_at_every_viscosity_ratio() {
    for lambda in [0.0, 0.1, 1.0, 10.0] {
        // D/Ca at Ca = h, 2h, 4h extrapolated quadratically to Ca → 0.
        let slope = small_deformation_limit_at(LawSpec::Drop, lambda, 0.001, 12).unwrap();
        let taylor = 3.0 * (19.0 * lambda + 16.0) / (16.0 * lambda + 16.0);
        let e = (slope - taylor).abs() / taylor;
        println!(
            "λ = {lambda}: D/Ca → {slope:.7}, Taylor {taylor:.7}, relative difference {e:.1e}"
        );
        // Reached: 4e-7 (λ = 0) to 6e-6 (λ = 10).
        assert!(e < 6e-5, "λ = {lambda}");
    }
}

#[test]
fn a_capsule_steady_shape_does_not_depend_on_lambda() {
    let d = |lambda: f64| {
        let spec = ProblemSpec {
            viscosity_ratio: lambda,
            ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05).with_nodes(12)
        };
        let p = spec.build().unwrap();
        let s = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap();
        Observables::of(&p, s.meridian()).deformation
    };
    let reference = d(1.0);
    for lambda in [0.1, 10.0] {
        let e = (d(lambda) - reference).abs();
        println!("λ = {lambda}: |D − D(λ = 1)| = {e:.1e}");
        assert!(e < 1e-9);
    }
}

#[test]
fn a_deformed_drop_relaxes_with_cox_time_constant() {
    for lambda in [0.0, 0.1, 1.0, 10.0] {
        let shape = Shape::isovolumic(ShapeKind::Spheroid, 1.02).unwrap();
        let spec = ProblemSpec {
            viscosity_ratio: lambda,
            flow: FlowSpec::Quiescent,
            ..ProblemSpec::new(shape, LawSpec::Drop, 1.0).with_nodes(10)
        };
        let p = spec.build().unwrap();
        let cox = (2.0 * lambda + 3.0) * (19.0 * lambda + 16.0) / (40.0 * (lambda + 1.0));
        let opts = TransientOptions {
            t_max: 5.05 * cox,
            tol: 1e-14,
            ..Default::default()
        };
        let r = run_transient(&p, &opts, &mut |_| {});
        // D (measured from the initial semi-axes A, B) tends to (B − A)/(B + A), the sphere's,
        // like exp(−t/τ) once the faster modes are gone: the rate between 2τ and 5τ.
        let d_sphere = (shape.b - shape.a) / (shape.b + shape.a);
        let at = |t: f64| {
            r.history
                .iter()
                .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
                .map(|h| (h.t, h.deformation - d_sphere))
                .unwrap()
        };
        let ((t1, d1), (t2, d2)) = (at(2.0 * cox), at(5.0 * cox));
        let tau = (t2 - t1) / (d1 / d2).ln();
        let e = (tau - cox).abs() / cox;
        println!(
            "λ = {lambda}: τ = {tau:.5}, Cox {cox:.5}, relative difference {e:.1e} ({:?})",
            r.status
        );
        // Reached: 6e-4 to 7e-4 (the 2 % amplitude's nonlinearity and the faster modes).
        assert!(e < 5e-3, "λ = {lambda}");
    }
}

/// Two independent routes to the capsule's relaxation at λ: the transient's approach rate to
/// the steady state, and the slowest eigenvalue of the linearised dynamics at that steady state.
/// The transient starts from the steady state displaced by 1e-4 along the slowest mode's
/// eigenvector (inverse iteration), so that the faster modes are not excited (started from rest
/// they contaminated a two-point rate by 5e-4…2e-3).
#[test]
fn a_capsule_approaches_its_steady_state_at_the_slowest_eigenvalue() {
    use capsim::geometry::meridian::Meridian;
    use capsim::solve::stability::slowest_mode;
    use capsim::solve::transient::run_transient_from;
    let mut rates = Vec::new();
    for lambda in [0.2, 1.0, 5.0] {
        let spec = ProblemSpec {
            viscosity_ratio: lambda,
            ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.03).with_nodes(8)
        };
        let p = spec.build().unwrap();
        let s = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap();
        let (re, mode) = slowest_mode(&p, &s).unwrap();
        let m = p.nodes();
        let w: Vec<f64> = s
            .meridian()
            .to_vector()
            .iter()
            .zip(&mode)
            .map(|(y, u)| y + 1e-4 * u)
            .collect();
        let start = Meridian::from_vector(&w, m);
        // Tight integrator tolerances, so that the integration error does not feed the neutral
        // (volume) mode and floor the speed before the slowest mode has the last word.
        let opts = TransientOptions {
            tol: 1e-9,
            t_max: 100.0,
            rtol: 1e-11,
            atol: 1e-13,
            ..Default::default()
        };
        let r = run_transient_from(&p, &start, &opts, &mut |_| {});
        let first_below = |level: f64| {
            r.history
                .iter()
                .find(|h| h.max_speed < level)
                .map(|h| (h.t, h.max_speed))
                .unwrap()
        };
        assert!(
            r.history.last().unwrap().max_speed < 1e-8,
            "{:?}: {}",
            r.status,
            r.reason
        );
        // The rate of the surface speed ∝ e^{re·t} over the decade below half the initial speed.
        // Amplitude 1e-4: at 1e-3 the nonlinearity shifts the rate by 3e-4 (λ = 5); at 1e-5 the
        // speed nears its floor (the discrete flux of the single layer: the steady state's
        // multiplier), which slows the rate by 1e-4 per decade and more.
        let v0 = r.history[0].max_speed;
        let ((t1, e1), (t2, e2)) = (first_below(0.5 * v0), first_below(0.05 * v0));
        let rate = (e2 / e1).ln() / (t2 - t1);
        let diff = (rate - re).abs() / re.abs();
        println!(
            "λ = {lambda}: initial speed {v0:.1e}, transient rate {rate:.7}, slowest \
             eigenvalue {re:.7}: relative difference {diff:.1e}"
        );
        // Reached: 2.6e-5 (λ = 0.2), 3.0e-5 (1), 6.5e-5 (5); the issue asks 1e-4.
        assert!(diff < 1e-4, "λ = {lambda}");
        rates.push(re);
    }
    assert!(
        rates[0] < rates[1] && rates[1] < rates[2],
        "slower relaxation at larger λ: {rates:?}"
    );
}
