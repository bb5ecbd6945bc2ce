//! The fit of E_s to shear and planar data through the 3D solver, against the first-order
//! small-deformation theory of a capsule in a linear flow (Barthès-Biesel & Rallison 1981;
//! `reference/physics.md` §1): the ellipsoid's deformation is proportional to the rate of
//! strain, D₁₂ = (25/6) μ e a/G_s for the neo-Hookean law, e the principal rate of strain
//! (γ̇/2 in simple shear v∞ = (γ̇y, 0, 0), G in planar extension v∞ = G(x, −y, 0)). With
//! E_s = 3G_s and Ω = μGd/E_s: D₁₂ = (25/4) Ω in shear, (25/2) Ω in planar extension.
//!
//! Data made from the theory at a modulus E_true are fitted at two scales of deformation; the
//! fitted modulus differs from E_true by the theory's error, which is O(Ω²): D₁₂ has no
//! second-order term in either flow (reversing the flow, G → −G, reflects simple shear's
//! shape and turns planar extension's by 90° about z, which leaves D₁₂ unchanged: D₁₂ is odd
//! in G). The extrapolation (4E(s/2) − E(s))/3 must recover E_true to O(s⁴).

use capsim::fit::{Experiment, Measurement};
use capsim::CapsimError;
use capsim_core::budget::Deadline;
use capsim_front::keys::fit::FitKeys;
use capsim_front::keys::problem2d::ProblemKeywords;
use capsim_front::workflow::fit::{fit, FitModel, FitPlan};

/// The spherical-harmonic degree of the model.
const DEGREE: usize = 8;
/// The data's largest Ω at the coarser scale.
const TOP: f64 = 0.002;

/// E/E_true of the data made from D = slope·Ω (Ω = μGd/E_true) at 4 shear rates up to the
/// largest Ω `top`, at degree 6 with the model's curve to `ca_max`.
fn fitted_modulus(flow: &str, slope: f64, (top, ca_max): (f64, f64)) -> Result<f64, CapsimError> {
    let (viscosity, radius, e_true) = (0.1, 1e-5, 0.05);
    let experiment = Experiment { viscosity, radius };
    let data: Vec<Measurement> = (1..=4)
        .map(|k| {
            let ca = top * k as f64 / 4.0;
            Measurement {
                shear_rate: ca * e_true / (viscosity * radius),
                deformation: slope * ca,
                uncertainty: None,
            }
        })
        .collect();
    let what = FitKeys {
        flow: Some(flow.into()),
        measure: Some("d12".into()),
        degree: Some(DEGREE.to_string().parse().unwrap()),
        ca_max: Some(ca_max.to_string().parse().unwrap()),
        ..FitKeys::default()
    }
    .resolve()?;
    let model = FitModel::resolve(&what, ProblemKeywords::default(), None, radius)?;
    let plan = FitPlan::new(
        (data, Vec::new()),
        (&what, model),
        experiment,
        (None, 600.0),
    )?;
    let fitted = fit(&plan, Deadline::none(), &mut |_| {})?;
    assert_eq!(fitted.record.flow, flow);
    assert!(
        fitted.record.ca_critical.is_none(),
        "no fold in the 3D curve"
    );
    Ok(fitted.modulus.modulus / e_true)
}

/// E(s)/E_true, E(s/2)/E_true and their extrapolation to s → 0.
fn extrapolated(flow: &str, slope: f64, top: f64) -> (f64, f64, f64) {
    let coarse = fitted_modulus(flow, slope, (top, 1.25 * top)).unwrap();
    let fine = fitted_modulus(flow, slope, (0.5 * top, 0.625 * top)).unwrap();
    (coarse, fine, (4.0 * fine - coarse) / 3.0)
}

#[test]
fn shear_data_give_the_modulus_of_the_first_order_theory() {
    let (coarse, fine, limit) = extrapolated("shear", 25.0 / 4.0, TOP);
    println!(
        "shear: E/E_true {coarse:.8}, {fine:.8} (Ω ≤ {TOP}, {}), limit {limit:.8}",
        TOP / 2.0
    );
    // Measured: 1.00007923, 1.00000871, limit 1 − 1.5e-5 (the transient's stopping rule, not
    // O(s⁴): the two scales are not in the ratio 4).
    assert!((limit - 1.0).abs() < 1.5e-4, "{limit}");
}

#[test]
fn planar_data_give_the_modulus_of_the_first_order_theory() {
    let (coarse, fine, limit) = extrapolated("planar", 25.0 / 2.0, TOP);
    println!(
        "planar: E/E_true {coarse:.8}, {fine:.8} (Ω ≤ {TOP}, {}), limit {limit:.8}",
        TOP / 2.0
    );
    // Measured: 1.00123498, 1.00031154 (ratio 3.96), limit 1 + 3.7e-6.
    assert!((limit - 1.0).abs() < 4e-5, "{limit}");
}

#[test]
fn data_beyond_the_curve_are_refused_naming_ca_max() {
    // The data reach Ω = 0.004 at E_true, a curve to 0.002 would fit them only clipped.
    let message = fitted_modulus("shear", 25.0 / 4.0, (0.004, 0.002))
        .unwrap_err()
        .to_string();
    assert!(message.starts_with("invalid ca_max = 0.002"), "{message}");
}

/// The interpolation error of a fit's model curve at the default degree and ca_max: the
/// curve of 8 points against the steady states at the midpoints of its grid (the odd points
/// of the curve of 16); the largest error below and above `smooth_from`. Run with `cargo test
/// --release -p capsim-front --test fit_3d -- --ignored`; about 8 min in planar extension, 21
/// in shear (2 cores).
fn interpolation_error(flow: &str, ca_max: f64, smooth_from: f64) -> (f64, f64) {
    use capsim::observables::DeformationMeasure;
    use capsim_front::workflow::curve3d::{curve3d, CURVE_POINTS};
    let what = FitKeys {
        flow: Some(flow.into()),
        measure: Some("d12".into()),
        ..FitKeys::default()
    }
    .resolve()
    .unwrap();
    let Ok(FitModel::ThreeD { spec, .. }) =
        FitModel::resolve(&what, ProblemKeywords::default(), None, 1e-5)
    else {
        panic!("a 3D model")
    };
    let measure = DeformationMeasure::Ellipsoid;
    let curve = |n| curve3d(&spec, measure, (n, ca_max), Deadline::none(), &mut |_| {}).unwrap();
    let (coarse, fine) = (curve(CURVE_POINTS), curve(2 * CURVE_POINTS));
    let (mut below, mut above) = (0.0_f64, 0.0_f64);
    for p in fine.points.iter().step_by(2) {
        let (d, _) = coarse.curve.deformation(p.ca).unwrap();
        println!(
            "{flow}: Ω = {:.5}: solved {:.6}, interpolated {d:.6}, compressed {}",
            p.ca, p.deformation, p.compressed
        );
        let error = (d - p.deformation).abs();
        if p.ca < smooth_from {
            below = below.max(error);
        } else {
            above = above.max(error);
        }
    }
    println!("{flow}: largest interpolation error {below:.2e} below Ω = {smooth_from}, {above:.2e} above");
    (below, above)
}

#[test]
#[ignore = "a study: about 8 min"]
fn the_planar_curve_interpolates_its_midpoints() {
    // Measured: 4.1e-3 below Ω = 0.02 (at 0.0094: the compressed membrane's steady states are
    // not unique there, the points from rest not a smooth function of Ω), 2.1e-4 above
    // (1.4e-5 above Ω = 0.025).
    let (below, above) = interpolation_error("planar", 0.05, 0.02);
    assert!(below < 1e-2 && above < 1e-3, "{below:.2e}, {above:.2e}");
}

#[test]
#[ignore = "a study: about 21 min"]
fn the_shear_curve_interpolates_its_midpoints() {
    // Measured: 1.8e-3 below Ω = 0.02 (the first interval, below the first point the quadratic
    // through the origin), 7.3e-4 above (at 0.039; 9e-5 above Ω = 0.05).
    let (below, above) = interpolation_error("shear", 0.125, 0.02);
    assert!(below < 1e-2 && above < 1e-3, "{below:.2e}, {above:.2e}");
}
