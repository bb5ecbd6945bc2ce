//! A uniformly inflated sphere (radius R = 1.1 times the reference): by symmetry and the
//! membrane equilibrium (Laplace's law), the stretches are uniform, the meridional load vanishes,
//! q_s = 0, the normal load is q_n = −2σ/R, and an isotropic normal load drives no flow
//! (∫ M·n dl = 0), so the surface velocity is zero with the fluid at rest. For every law.
//! Tolerances are round-off amplified by spectral differentiation and by 1/r near the axis.

use capsim::flow::Quiescent;
use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::Shape;

#[test]
fn inflated_sphere_loads_and_rest() {
    let scale = 1.1;
    for law in ["neo-hookean", "mooney", "skalak", "drop"] {
        let law = law_from_name(law, 0.5, 2.0).unwrap();
        let name = law.name();
        let p =
            Problem::with_flow(Shape::unit_sphere(), law, Box::new(Quiescent), 0.1, 24).unwrap();
        let (x0, r0) = p.reference_positions();
        let x: Vec<f64> = x0.iter().map(|v| v * scale).collect();
        let r: Vec<f64> = r0.iter().map(|v| v * scale).collect();
        let ev = p.evaluate(&x, &r);
        let sigma = ev.membrane.tension_s[0];
        for j in 0..p.nodes() {
            assert!(
                (ev.membrane.stretch_s[j] - scale).abs() < 1e-12,
                "{name}: λ_s"
            );
            assert!(
                (ev.membrane.stretch_phi[j] - scale).abs() < 1e-12,
                "{name}: λ_φ"
            );
            assert!(
                (ev.membrane.tension_phi[j] - sigma).abs() < 1e-12,
                "{name}: isotropy"
            );
            assert!(
                ev.membrane.load_s[j].abs() < 1e-10,
                "{name}: q_s = {}",
                ev.membrane.load_s[j]
            );
            assert!(
                (ev.membrane.load_n[j] + 2.0 * sigma / scale).abs() < 1e-10,
                "{name}: q_n"
            );
            let v = ev.velocity.0[j].hypot(ev.velocity.1[j]);
            assert!(v < 1e-12, "{name}: |v| = {v:.2e}");
        }
    }
}
