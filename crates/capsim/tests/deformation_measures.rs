//! The deformation measures against their definitions: the paper's D (§5.1) is measured
//! from the reference semi-axes and vanishes at rest for every shape; Taylor's (L − B)/(L + B)
//! is that of the current shape alone. For a sphere they coincide. On a spheroid (a, b, b) the
//! ellipsoid of second moments is the spheroid itself, so D12 = (a − b)/(a + b); its profile is
//! the ellipse of area πab and perimeter π(a + b) Σₙ C(½, n)² hⁿ, h = ((a − b)/(a + b))² (the
//! Gauss–Kummer series), which gives 1 − circularity; its length L/2a, over the diameter of the
//! sphere of equal volume (radius 1), is A.

use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::observables::{DeformationMeasure, Observables};
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::{newton::NewtonOptions, workflow::solve_steady};

#[test]
fn at_rest_the_paper_d_vanishes_and_taylor_d_is_that_of_the_shape() {
    for aspect in [0.5, 2.0] {
        let shape = Shape::isovolumic(ShapeKind::Spheroid, aspect).unwrap();
        let problem = ProblemSpec::new(shape, LawSpec::NeoHookean, 0.05)
            .with_nodes(16)
            .build()
            .unwrap();
        let o = Observables::of(&problem, problem.reference_meridian());
        let taylor = (aspect - 1.0) / (aspect + 1.0);
        println!(
            "A/B = {aspect}: D = {:.2e}, Taylor D = {}",
            o.deformation, o.taylor_deformation
        );
        assert!(o.deformation.abs() < 1e-14);
        assert!((o.taylor_deformation - taylor).abs() < 1e-14);
    }
}

#[test]
fn for_a_sphere_the_two_measures_coincide() {
    let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
        .with_nodes(16)
        .build()
        .unwrap();
    let state = solve_steady(
        &problem,
        problem.reference_meridian(),
        &NewtonOptions::default(),
    )
    .unwrap();
    let o = Observables::of(&problem, state.meridian());
    println!("D = {}, Taylor D = {}", o.deformation, o.taylor_deformation);
    assert!(o.deformation > 0.4);
    assert!((o.deformation - o.taylor_deformation).abs() < 1e-14);
}

/// The ellipse's perimeter by the Gauss–Kummer series (to 1e-16 for h < 0.2: 60 terms).
fn ellipse_perimeter(a: f64, b: f64) -> f64 {
    let h = ((a - b) / (a + b)).powi(2);
    let (mut sum, mut c) = (1.0, 1.0);
    for n in 1..60 {
        // C(½, n) = C(½, n − 1) · (½ − n + 1)/n.
        c *= (0.5 - (n - 1) as f64) / n as f64;
        sum += c * c * h.powi(n);
    }
    std::f64::consts::PI * (a + b) * sum
}

#[test]
fn on_a_spheroid_d12_is_taylors_and_the_circularity_is_the_ellipses() {
    for aspect in [0.5, 1.0, 1.6, 2.5] {
        let shape = Shape::isovolumic(ShapeKind::Spheroid, aspect).unwrap();
        let (a, b) = (shape.a, shape.b);
        let problem = ProblemSpec::new(shape, LawSpec::NeoHookean, 0.05)
            .with_nodes(16)
            .build()
            .unwrap();
        let m = problem.reference_meridian();
        let d12 = DeformationMeasure::Ellipsoid.of(&problem, m);
        let circularity = DeformationMeasure::Circularity.of(&problem, m);
        // Isovolumic with the unit sphere (a = 1): the length L/2a is the semi-axis A itself.
        let length = DeformationMeasure::Length.of(&problem, m);
        assert!(
            (length - a).abs() < 1e-12,
            "L/2a = {length} against A = {a}"
        );
        let truth = 1.0 - 2.0 * std::f64::consts::PI * (a * b).sqrt() / ellipse_perimeter(a, b);
        println!("A/B = {aspect}: D12 = {d12}, 1 − c = {circularity:e} (truth {truth:e})");
        assert!((d12 - (a - b) / (a + b)).abs() < 1e-14, "{d12}");
        assert!(
            (circularity - truth).abs() < 1e-14,
            "{circularity} against {truth}"
        );
    }
}

/// The steady curve in each measure at small Ω: to first order the shape is a spheroid
/// (Barthès-Biesel & Rallison 1981), so D12 = D + O(Ω²) and, the ellipse's circularity being
/// √(1 − D²)/(1 + D²/4) + O(D⁴) for a = 1 + D, b = 1 − D, 1 − c = (3/4)D² (1 + O(D)).
#[test]
fn the_curves_in_each_measure_agree_at_small_deformation() {
    use capsim::fit::curve::SteadyCurve;
    use capsim::solve::continuation::ContinuationOptions;
    let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.002)
        .with_nodes(16)
        .build()
        .unwrap();
    let opts = ContinuationOptions::bounded(0.5, capsim::solve::budget::Deadline::none());
    let curve = |m| SteadyCurve::of(&problem, &opts, m).unwrap();
    let (taylor, d12, circ) = (
        curve(DeformationMeasure::Taylor),
        curve(DeformationMeasure::Ellipsoid),
        curve(DeformationMeasure::Circularity),
    );
    // Measured (N = 16): (D12 − D)/D² = −0.089, −0.075, −0.057 and (1 − c)/(¾D²) − 1 =
    // 1.9e-4, 6.1e-4, 1.5e-3 at D = 0.035, 0.066, 0.119: both differences are O(D²) as the
    // theory says; the bounds are twice the largest coefficient seen.
    for ca in [0.002, 0.004, 0.008] {
        let d = taylor.deformation(ca).unwrap().0;
        let e = d12.deformation(ca).unwrap().0;
        let c = circ.deformation(ca).unwrap().0;
        let (second, fourth) = ((e - d) / (d * d), (c / (0.75 * d * d) - 1.0) / (d * d));
        println!("Ω = {ca}: D = {d:.6}, (D12 − D)/D² = {second:.3}, ((1 − c)/(¾D²) − 1)/D² = {fourth:.3}");
        assert!(second.abs() < 0.2, "{second}");
        assert!(fourth.abs() < 0.3, "{fourth}");
    }
}
