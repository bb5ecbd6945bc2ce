//! Validation: the small capsule's first shape change in a tube, the fore–aft asymmetric
//! "bullet" mode (docs/guide/tubes.md, "The small capsule's bullet mode", derives it).
//!
//! In the frame of a capsule of radius a ≪ R on the axis, Poiseuille's flow is a translation
//! plus `−(2V/R²) ρ² e_x`, whose part of degree 3 on the sphere is `V κ² (4/5 P₃ n + 4/15 ∇P₃)`
//! (κ = a/R). The membrane at rest cancels it through the sphere's single layer of degree 3,
//! `(a/μ) [[8/105, 4/35], [1/105, 3/35]]` in the basis (P₃ n, ∇P₃) (Lamb's solution; at degree 2
//! the same derivation gives the known [[4/35, 6/35], [1/35, 1/7]]), with the load of the
//! displacement `u = w P₃ n + v ∇P₃` of a membrane with the incremental moduli K′, G′ and the
//! rest tension T₀:
//!
//! ```text
//! q_n = −(10 T₀ + 4K′) w + 24 K′ v,   q_t = 2K′ w − (12 K′ + 10 G′) v.
//! ```
//!
//! So `r = a(1 + w P₃(cos θ) + …)` with `w = c_b Ca κ²`, c_b = 49/4 for the neo-Hookean law at
//! α = 0 and 6.281972 at α = 0.05; the shape has no P₂ part at that order (the flow is odd under
//! the mirror x → −x; it enters at Ca κ⁴), and the walls correct c_b by a relative O(κ⁵),
//! the order of their correction to a free sphere's velocity (`tube_rigid_sphere.rs`).

use capsim::bim::full_meridian::{cos_sum, sin_sum};
use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::steady::capsule_in_straight_tube;
use capsim::tube::TubeResolution;
use capsim_core::quadrature::GaussRule;
use std::f64::consts::PI;

/// c_b of the neo-Hookean capsule inflated by α (module docs): K′ = Λ⁻⁶, G′ = 1/3,
/// T₀ = (1 − Λ⁻⁶)/3 in units E_s, Λ = 1 + α.
fn bullet_coefficient(alpha: f64) -> f64 {
    let l6 = (1.0 + alpha).powi(-6);
    let (k, g, t0) = (l6, 1.0 / 3.0, (1.0 - l6) / 3.0);
    // q = −S⁻¹ b with S = [[8/105, 4/35], [1/105, 3/35]], b = (4/5, 4/15).
    let s = [[8.0 / 105.0, 4.0 / 35.0], [1.0 / 105.0, 3.0 / 35.0]];
    let b = [4.0 / 5.0, 4.0 / 15.0];
    let q = solve2(s, b).map(|v| -v);
    let m = [
        [-(10.0 * t0 + 4.0 * k), 24.0 * k],
        [2.0 * k, -(12.0 * k + 10.0 * g)],
    ];
    solve2(m, q)[0]
}

fn solve2(m: [[f64; 2]; 2], b: [f64; 2]) -> [f64; 2] {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    [
        (m[1][1] * b[0] - m[0][1] * b[1]) / det,
        (m[0][0] * b[1] - m[1][0] * b[0]) / det,
    ]
}

fn legendre(l: usize, c: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, c);
    if l == 0 {
        return p0;
    }
    for k in 1..l {
        let p2 = ((2 * k + 1) as f64 * c * p1 - k as f64 * p0) / (k + 1) as f64;
        (p0, p1) = (p1, p2);
    }
    p1
}

/// The Legendre coefficients c₀…c₃ of the steady shape's radius R(θ)/a about its centroid
/// (θ from the downstream axis), at κ = a/R and Ca, α = 0.05, N = 16.
fn shape_modes(kappa: f64, ca: f64) -> [f64; 4] {
    let n = 16;
    let law = LawSpec::NeoHookean.law_with_prestress(0.05).unwrap();
    let resolution = TubeResolution::default();
    let (mut p, x, r) = capsule_in_straight_tube(kappa, law, ca, n, &resolution).unwrap();
    let options = NewtonOptions::default();
    let branch = p
        .steady_by_continuation((&x, &r), &options, &mut |_, _, _| {})
        .unwrap();
    let s = branch.into_iter().last().unwrap().1;
    let xc = p.measures(&s.x, &s.r).centroid;
    let (a, b) = (p.disc.cos_series(&s.x), p.disc.sin_series(&s.r));
    let rule = GaussRule::new(8 * n);
    let mut c = [0.0; 4];
    for (&v, &w) in rule.nodes.iter().zip(&rule.weights) {
        let tau = PI * v;
        let ((xv, xt), (rv, rt)) = (cos_sum(&a, tau), sin_sum(&b, tau));
        let (dx, radius) = (xv - xc, (xv - xc).hypot(rv));
        let theta = rv.atan2(dx);
        let dtheta = (dx * rt - rv * xt) / (radius * radius);
        for (l, cl) in c.iter_mut().enumerate() {
            let weight = (2 * l + 1) as f64 / 2.0 * theta.sin() * dtheta;
            *cl += PI * w * radius / kappa * legendre(l, theta.cos()) * weight;
        }
    }
    c
}

#[test]
fn the_closed_form_gives_49_over_4_without_prestress() {
    assert!((bullet_coefficient(0.0) - 12.25).abs() < 1e-12);
}

#[test]
fn a_small_capsule_turns_into_a_bullet_at_the_theory_s_rate() {
    let (ca, theory) = (1e-3, bullet_coefficient(0.05));
    let (mut errors, mut p2s) = (Vec::new(), Vec::new());
    for kappa in [0.05, 0.1] {
        let c = shape_modes(kappa, ca);
        let (p2, p3) = (c[2] / (ca * kappa * kappa), c[3] / (ca * kappa * kappa));
        println!("κ = {kappa}: c₃/(Ca κ²) {p3:.8} (theory {theory:.8}), c₂/(Ca κ²) {p2:.1e}");
        errors.push((p3 - theory).abs() / theory);
        p2s.push(p2);
    }
    // Measured: 1.2e-6 at κ = 0.05 and 3.9e-5 at 0.1, the walls' O(κ⁵).
    let order = (errors[1] / errors[0]).log2();
    println!("relative errors {errors:?}, order {order:.2}");
    assert!(errors[0] < 1e-5 && (order - 5.0).abs() < 0.2, "{errors:?}");
    // No P₂ at order Ca κ²: c₂/(Ca κ²) falls like κ².
    let p2_order = (p2s[1] / p2s[0]).log2();
    println!("c₂/(Ca κ²) {p2s:?}, order {p2_order:.2}");
    assert!(
        p2s[0].abs() < 1e-3 && (p2_order - 2.0).abs() < 0.2,
        "{p2s:?}"
    );
}
