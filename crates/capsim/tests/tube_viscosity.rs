//! Validation: a capsule in a straight tube at a viscosity ratio λ ≠ 1 (the membrane's double
//! layer coupled to the wall).
//!
//! - A spherical membrane with a uniform tension (the inflated rest shape, whose load is a
//!   uniform pressure jump) moves at that instant as a spherical drop: the Faxén law of a
//!   viscous sphere (Hetsroni & Haber 1970), `U = u∞(0) + λa²/(2(3λ + 2)) ∇²u∞(0)`, gives in
//!   Poiseuille's flow `u∞ = 2V(1 − r²/R²)` the velocity `U/V = 2 − 4λ/(3λ + 2) (a/R)²`
//!   (the rigid sphere's `2 − (4/3)(a/R)²` as λ → ∞, the volume average at λ = 1, exact there);
//!   the wall's reflection of the sphere's disturbance adds a term of order (a/R)⁵, as for the
//!   rigid sphere (its c₅ = 0.318513, `tube_rigid_sphere.rs`), checked by its rate between
//!   a/R = 0.1 and 0.2.
//! - A steady membrane moves rigidly, `u = U e_x`, whatever λ: the velocity at λ of the Newton
//!   steady shape (solved at λ = 1) is U e_x (the double layer of a translation is −½ of it
//!   on the membrane and vanishes off it).
//! - The extra pressure drop from the end pressures equals the reciprocal theorem's at any
//!   shape: `Δp⁺ Q′ = −∫ u′·q dA/Ca − (1 − λ) ∫ u·σ′·n dA`, σ′ the stress of the unit
//!   Poiseuille flow `σ′·n = (8x n_x − 4r n_r, −4r n_x + 8x n_r)` (up to a uniform pressure,
//!   which the flux-free u does no work against; docs/guide/tubes.md derives the identity).

use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::capsule::CapsuleInTube;
use capsim::tube::steady::capsule_in_straight_tube;
use capsim::tube::TubeResolution;
use std::f64::consts::PI;

fn capsule(k: f64, ca: f64, n: usize) -> (CapsuleInTube, Vec<f64>, Vec<f64>) {
    let law = LawSpec::NeoHookean.law_with_prestress(0.05).unwrap();
    capsule_in_straight_tube(k, law, ca, n, &TubeResolution::default()).unwrap()
}

#[test]
fn a_tense_sphere_moves_as_a_drop_by_the_faxen_law() {
    for lambda in [0.0, 0.2, 1.0, 5.0, 1e3] {
        let mut deviations = Vec::new();
        for k in [0.1, 0.2] {
            let (mut p, x, r) = capsule(k, 0.05, 16);
            p.set_viscosity_ratio(lambda);
            let flow = p.velocity(&x, &r, 1.0);
            let u = p.centroid_velocity(&x, &r, &flow.velocity);
            let faxen = 2.0 - 4.0 * lambda / (3.0 * lambda + 2.0) * k * k;
            println!("λ = {lambda}, a/R = {k}: U/V {u:.10}, Faxén {faxen:.10}");
            deviations.push((u - faxen).abs());
        }
        if lambda == 1.0 {
            // The load-free sphere moves with the flow: the law is exact.
            assert!(deviations.iter().all(|d| *d < 1e-11), "{deviations:?}");
            continue;
        }
        // The walls' correction is of order (a/R)⁵, as the rigid sphere's: measured
        // coefficients −1.01, −0.573, 0.277, 0.326 at λ = 0, 0.2, 5, 1e3 (a/R = 0.1).
        let order = (deviations[1] / deviations[0]).log2();
        assert!(
            deviations[0] < 1.2e-5 && (order - 5.0).abs() < 0.15,
            "{deviations:?}"
        );
    }
}

#[test]
fn a_steady_membrane_moves_rigidly_at_any_viscosity_ratio() {
    let (mut p, x, r) = capsule(0.9, 0.05 / 3.0, 24);
    let options = NewtonOptions::default();
    let branch = p
        .steady_by_continuation((&x, &r), &options, &mut |_, _, _| {})
        .unwrap();
    let s = branch.into_iter().last().unwrap().1;
    for lambda in [0.0, 0.2, 1.0, 5.0, 1e3] {
        p.set_viscosity_ratio(lambda);
        let flow = p.velocity(&s.x, &s.r, 1.0);
        let deviation = flow
            .velocity
            .iter()
            .map(|v| (v[0] - s.velocity).abs().max(v[1].abs()))
            .fold(0.0, f64::max);
        println!("λ = {lambda}: largest |u − U e_x| {deviation:.2e}");
        assert!(deviation < 5e-8, "λ = {lambda}: {deviation:.2e}");
    }
}

#[test]
fn the_two_extra_pressure_drops_agree_at_any_viscosity_ratio() {
    // The rest sphere stretched by 2 % along the axis: a shape off the steady branch, its
    // membrane in motion.
    let (mut p, x, r) = capsule(0.9, 0.05 / 3.0, 24);
    let x: Vec<f64> = x.iter().map(|v| 1.02 * v).collect();
    for lambda in [0.2, 5.0] {
        p.set_viscosity_ratio(lambda);
        let flow = p.velocity(&x, &r, 1.0);
        let (ends, reciprocal) = p.extra_pressure_drop(&x, &r, &flow, 1.0);
        let work: Vec<f64> = (0..x.len())
            .map(|j| {
                let (nx, nr) = flow.geometry.normal[j];
                let t = [
                    8.0 * x[j] * nx - 4.0 * r[j] * nr,
                    -4.0 * r[j] * nx + 8.0 * x[j] * nr,
                ];
                flow.velocity[j][0] * t[0] + flow.velocity[j][1] * t[1]
            })
            .collect();
        // Q′ = π: the unit flow's rate.
        let viscous = -(1.0 - lambda) * p.surface_integral(&x, &r, &work) / PI;
        let total = reciprocal + viscous;
        println!("λ = {lambda}: ends {ends:.10}, reciprocal {reciprocal:.10} + {viscous:.10}");
        assert!(viscous.abs() > 1.0, "the viscous term matters here");
        assert!(
            (ends - total).abs() < 1e-7 * total.abs(),
            "{ends} vs {total}"
        );
    }
}
