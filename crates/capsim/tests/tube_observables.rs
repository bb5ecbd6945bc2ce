//! Validation: the observables of a capsule in a tube, on shapes with closed forms.
//!
//! - The pole curvatures of the spheroid x = p cos τ, r = q sin τ are p/q² at both poles
//!   (the ellipse's curvature at the ends of its axis p), 1/a on a sphere.
//! - The convex silhouette of the spheroid is its ellipse: area πpq and perimeter
//!   4p E(1 − q²/p²) (the complete elliptic integral of the second kind, here by the
//!   arithmetic–geometric mean), so 1 − circularity is 1 − 2√(π·πpq)/P.
//! - A concave rear (a parachute) has a negative rear curvature and its silhouette is the
//!   convex hull, larger than the meridian's own area.
//! - The elongation L₁/a of the second moments is 1 at rest and p/a on the spheroid.
//! - The distance to the nearer end section of a convex capsule in the default truncation
//!   ±(2a + 5)R is that of its nearer pole, about a + 5 (R) when it is nearly round.
//!
//! The silhouette is a polygon through 128 points per node: its area falls short of the
//! smooth contour's by about 1e-7 (relative) at N = 32, its 1 − circularity by 3e-8.

use capsim::problem::LawSpec;
use capsim::tube::steady::capsule_in_straight_tube;
use capsim::tube::TubeResolution;
use std::f64::consts::PI;

/// The perimeter of the ellipse of semi-axes p ≥ q, 2π · the AGM series (Gauss–Kummer's
/// sum by the arithmetic–geometric mean: P = 2πp/M(1, q/p)·(1 − Σ 2^(n−1) c_n²)).
fn ellipse_perimeter(p: f64, q: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, q / p);
    let mut c2 = 1.0 - b * b;
    let mut sum = 0.5 * c2;
    let mut power = 0.5;
    for _ in 0..8 {
        let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
        let cn = 0.5 * (a - b);
        power *= 2.0;
        c2 = cn * cn;
        sum += power * c2;
        (a, b) = (an, bn);
    }
    2.0 * PI * p * (1.0 - sum) / a
}

#[test]
fn the_perimeter_formula_gives_the_circle_and_a_known_ellipse() {
    assert!((ellipse_perimeter(1.0, 1.0) - 2.0 * PI).abs() < 1e-14);
    // p = 2, q = 1: 9.688448220547676 (Abramowitz & Stegun's E(3/4) = 1.2110560275684595).
    assert!((ellipse_perimeter(2.0, 1.0) - 8.0 * 1.2110560275684595).abs() < 1e-13);
}

#[test]
fn the_spheroid_has_its_closed_form_curvatures_silhouette_and_elongation() {
    let law = LawSpec::NeoHookean.law_with_prestress(0.05).unwrap();
    let (p, x, r) =
        capsule_in_straight_tube(0.6, law, 0.01, 32, &TubeResolution::default()).unwrap();
    let a = 0.6;
    let k = p.pole_curvatures(&x, &r);
    let side = p.silhouette(&x, &r);
    println!(
        "sphere: curvatures {k:?}, area {}, deformation {:.2e}",
        side.area, side.deformation
    );
    assert!((k[0] * a - 1.0).abs() < 1e-11 && (k[1] * a - 1.0).abs() < 1e-11);
    assert!((side.area / (PI * a * a) - 1.0).abs() < 1e-6);
    assert!(side.deformation.abs() < 3e-7);
    assert!((p.elongation(&x, &r) - 1.0).abs() < 1e-13);
    // The spheroid of semi-axes (p, q) through the same labels.
    let (pa, qa) = (0.8, 0.5);
    let xs: Vec<f64> = x.iter().map(|v| v * pa / a).collect();
    let rs: Vec<f64> = r.iter().map(|v| v * qa / a).collect();
    let k = p.pole_curvatures(&xs, &rs);
    let side = p.silhouette(&xs, &rs);
    let perimeter = ellipse_perimeter(pa, qa);
    let deformation = 1.0 - 2.0 * (PI * PI * pa * qa).sqrt() / perimeter;
    println!(
        "spheroid: curvatures {k:?} ({}), area {} ({}), perimeter {} ({perimeter}), 1 − c {} ({deformation})",
        pa / (qa * qa),
        side.area,
        PI * pa * qa,
        side.perimeter,
        side.deformation
    );
    assert!((k[0] - pa / (qa * qa)).abs() < 1e-10 && (k[1] - pa / (qa * qa)).abs() < 1e-10);
    assert!((side.area / (PI * pa * qa) - 1.0).abs() < 1e-6);
    assert!((side.perimeter / perimeter - 1.0).abs() < 3e-7);
    assert!((side.deformation - deformation).abs() < 3e-7);
    assert!((p.elongation(&xs, &rs) - pa / a).abs() < 1e-12);
}

#[test]
fn a_concave_rear_is_a_parachute_whose_silhouette_is_its_convex_hull() {
    let law = LawSpec::NeoHookean.law_with_prestress(0.05).unwrap();
    let (p, x, r) =
        capsule_in_straight_tube(0.6, law, 0.01, 32, &TubeResolution::default()).unwrap();
    // The rear cap pushed in: x → x + d sin²... a dimple of depth d at τ = π, r unchanged.
    let labels = p.disc.labels().to_vec();
    let d = 0.3;
    let xd: Vec<f64> = x
        .iter()
        .zip(&labels)
        .map(|(v, t)| v + d * (0.5 * (1.0 - t.cos())).powi(8))
        .collect();
    let k = p.pole_curvatures(&xd, &r);
    let side = p.silhouette(&xd, &r);
    let meridian_area = {
        // The area inside the meridian and its mirror: 2∫ r dx over the closed curve.
        let (a, b) = (p.disc.cos_series(&xd), p.disc.sin_series(&r));
        let m = 20_000;
        (0..m)
            .map(|i| {
                let t = PI * (i as f64 + 0.5) / m as f64;
                let (_, xt) = capsim::bim::full_meridian::cos_sum(&a, t);
                let (rv, _) = capsim::bim::full_meridian::sin_sum(&b, t);
                -2.0 * rv * xt * PI / m as f64
            })
            .sum::<f64>()
    };
    println!(
        "dimpled: curvatures {k:?}, hull area {}, meridian area {meridian_area}",
        side.area
    );
    assert!(k[1] < 0.0, "the rear is concave");
    assert!(
        (k[0] * 0.6 - 1.0).abs() < 1e-3,
        "the front stays a sphere's"
    );
    assert!(side.area > meridian_area + 1e-3);
}

#[test]
fn a_nearly_round_capsule_lies_a_plus_five_radii_from_the_ends() {
    use capsim::solve::newton::NewtonOptions;
    use capsim::tube::spec::TubeSpec;
    let spec = TubeSpec {
        confinement: 0.6,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca: 1e-3,
        nodes: 16,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    let b = spec
        .steady_branch(&NewtonOptions::default(), &mut |_| {})
        .unwrap();
    let p = b.points.last().unwrap();
    let [front, rear] = p.poles;
    let reach = 2.0 * 0.6 + 5.0;
    let by_poles = (rear + reach).min(reach - front);
    println!(
        "end distance {} (poles: {by_poles}; a + 5 = 5.6)",
        p.end_distance
    );
    assert!((p.end_distance - by_poles).abs() < 1e-12);
    assert!((p.end_distance - 5.6).abs() < 1e-2);
}
