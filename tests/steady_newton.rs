//! Steady shapes by Newton's method against independent truths: the converged transient (the
//! physical relaxation, a different algorithm) gives the same shape; Newton converges
//! quadratically; the volume multiplier (zero for an exact steady state) is at round-off.

use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::{Shape, ShapeKind};
use capsim::steady::{solve_steady, SteadyOptions};
use capsim::transient::{run_transient, Status, TransientOptions};

#[test]
fn newton_equals_converged_transient() {
    for (shape, law, ca) in [
        (Shape::unit_sphere(), "neo-hookean", 0.05),
        (
            Shape::isovolumic(ShapeKind::Spheroid, 0.75).unwrap(),
            "mooney",
            0.03,
        ),
        (Shape::unit_sphere(), "drop", 0.04),
    ] {
        let p = Problem::new(shape, law_from_name(law, 0.5, 1.0).unwrap(), ca, 16).unwrap();
        let opts = TransientOptions {
            tol: 1e-9,
            rtol: 1e-10,
            atol: 1e-12,
            ..Default::default()
        };
        let tr = run_transient(&p, &opts, &mut |_| {});
        assert_eq!(tr.status, Status::Steady, "{law}: {}", tr.reason);
        let (x0, r0) = p.reference_positions();
        let st = solve_steady(&p, &x0, &r0, &SteadyOptions::default()).unwrap();
        let (dt, dn) = (p.deformation(&tr.x, &tr.r), p.deformation(&st.x, &st.r));
        println!(
            "{law} Ω = {ca}: D transient {dt:.10}, Newton {dn:.10}, μ = {:.1e}",
            st.multiplier
        );
        assert!((dt - dn).abs() < 1e-8, "{law}: {dt} vs {dn}");
        assert!(st.multiplier.abs() < 1e-8);
        if !p.law.is_fluid() {
            // Material points coincide (a drop's nodes differ by the tangential gauge).
            let dx = (0..16)
                .map(|j| (tr.x[j] - st.x[j]).hypot(tr.r[j] - st.r[j]))
                .fold(0.0, f64::max);
            assert!(dx < 1e-7, "{law}: nodes differ by {dx:.2e}");
        }
    }
}

#[test]
fn newton_converges_quadratically() {
    // From a nearby state (the steady shape at a slightly smaller Ω), residuals square.
    let p0 = Problem::new(
        Shape::unit_sphere(),
        law_from_name("neo-hookean", 0.0, 0.0).unwrap(),
        0.03,
        16,
    )
    .unwrap();
    let (x0, r0) = p0.reference_positions();
    let s0 = solve_steady(&p0, &x0, &r0, &SteadyOptions::default()).unwrap();
    let p = Problem::new(
        Shape::unit_sphere(),
        law_from_name("neo-hookean", 0.0, 0.0).unwrap(),
        0.031,
        16,
    )
    .unwrap();
    let s = solve_steady(
        &p,
        &s0.x,
        &s0.r,
        &SteadyOptions {
            tol: 1e-13,
            ..Default::default()
        },
    )
    .unwrap();
    println!("residuals: {:?}", s.residuals);
    let r = &s.residuals;
    assert!(r.len() >= 3);
    // Once in the basin, e_{k+1} ≤ C e_k² with a modest C: check the two first contractions.
    for k in 0..2.min(r.len() - 2) {
        if r[k + 1] > 1e-11 {
            assert!(
                r[k + 1] < 10.0 * r[k] * r[k] + 1e-12,
                "not quadratic: {} → {}",
                r[k],
                r[k + 1]
            );
        }
    }
}
