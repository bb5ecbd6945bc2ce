//! A uniformly inflated sphere (radius R = 1.1 times the reference): by symmetry and the
//! membrane equilibrium (Laplace's law), the stretches are uniform, the meridional load vanishes,
//! q_s = 0, the normal load is q_n = −2σ/R, and an isotropic normal load drives no flow
//! (∫ M·n dl = 0), so the surface velocity is zero with the fluid at rest. For every law.
//! Tolerances: 10× the round-off reached (amplified by spectral differentiation and 1/r near
//! the axis).

use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::Shape;
use capsim::problem::{FlowSpec, LawSpec, ProblemSpec};

#[test]
fn inflated_sphere_loads_and_rest() {
    let scale = 1.1;
    let laws = [
        LawSpec::NeoHookean,
        LawSpec::Mooney { psi: 0.5 },
        LawSpec::Skalak { c: 2.0 },
        LawSpec::Drop,
    ];
    let mut worst = [0.0f64; 6];
    for law in laws {
        let spec = ProblemSpec {
            flow: FlowSpec::Quiescent,
            ..ProblemSpec::new(Shape::unit_sphere(), law, 0.1).with_nodes(24)
        };
        let p = spec.build().unwrap();
        let r0 = p.reference_meridian();
        let inflated = Meridian::new(
            r0.x.iter().map(|v| v * scale).collect(),
            r0.r.iter().map(|v| v * scale).collect(),
        );
        let ev = p.evaluate(&inflated);
        let m = &ev.membrane;
        let sigma = m.tension_s[0];
        for j in 0..p.nodes() {
            let errors = [
                (m.stretch_s[j] - scale).abs(),
                (m.stretch_phi[j] - scale).abs(),
                (m.tension_phi[j] - sigma).abs(),
                m.load_s[j].abs(),
                (m.load_n[j] + 2.0 * sigma / scale).abs(),
                ev.velocity_x[j].hypot(ev.velocity_r[j]),
            ];
            for (w, e) in worst.iter_mut().zip(errors) {
                *w = w.max(e);
            }
        }
    }
    println!("worst |λ_s − R|, |λ_φ − R|, |σ_φφ − σ_ss|, |q_s|, |q_n + 2σ/R|, |v|: {worst:?}");
    // Reached: 1.8e-15, 0, 4.5e-15, 4.0e-13, 3.4e-11, 6.9e-13.
    let tolerances = [2e-14, 2e-14, 5e-14, 4e-12, 3e-10, 7e-12];
    for (k, (w, t)) in worst.iter().zip(tolerances).enumerate() {
        assert!(w < &t, "quantity {k}: {w:.2e} ≥ {t:.0e}");
    }
}

/// A specification built by hand with an impossible shape is refused by `build`, naming it.
#[test]
fn hand_built_invalid_shapes_are_refused() {
    let mut spec = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05);
    spec.shape.b = 0.0;
    let e = spec.build().unwrap_err().to_string();
    assert!(e.starts_with("invalid semi_axes = 1,0"), "{e}");
    spec.shape.b = 1.0;
    spec.shape.clustering = 1.0;
    let e = spec.build().unwrap_err().to_string();
    assert!(e.starts_with("invalid clustering = 1"), "{e}");
}
