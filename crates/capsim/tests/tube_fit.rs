//! Validation: the membrane modulus measured from capsules in a tube (the curve of a measure
//! over Ca, `capsim::tube::curve`, fitted by `capsim::fit::fit_modulus`).
//!
//! Truths independent of the interpolated curve the fit uses:
//! - the steady state solved by Newton at each Ca (its own continuation from Ca = 10⁻³):
//!   the curve carries L/2a, Taylor's D and 1 − circularity to about 1e-6 between its points
//!   (each even in Ca: below its first point the curve is D₀ + bCa² + cCa⁴);
//! - a known modulus behind synthetic data (those Newton states at eight flow rates, in
//!   laboratory units) with Gaussian noise: noise-free data give the modulus back, and over
//!   400 noise seeds the 95 % interval covers the true modulus about 95 % of the time.

mod common;

use capsim::fit::{fit_modulus, Experiment, Measurement};
use capsim::observables::DeformationMeasure;
use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::curve::{tube_measure, tube_rate, TubeCurve};
use capsim::tube::spec::{TubePoint, TubeSpec};
use capsim::tube::TubeResolution;

const NODES: usize = 24;
/// The curve's largest Ca (Ca_G = 0.09).
const CA_MAX: f64 = 0.03;

fn spec(ca: f64) -> TubeSpec {
    TubeSpec {
        confinement: 0.9,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca,
        nodes: NODES,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    }
}

/// The Newton steady state at `ca`, by its own continuation.
fn newton(ca: f64) -> TubePoint {
    let branch = spec(ca)
        .steady_branch(&NewtonOptions::default(), &mut |_| {})
        .unwrap();
    *branch.points.last().unwrap()
}

fn curve(measure: DeformationMeasure) -> TubeCurve {
    spec(CA_MAX)
        .steady_curve(measure, CA_MAX, &NewtonOptions::default(), &mut |_| {})
        .unwrap()
}

#[test]
fn the_curve_is_the_steady_branch_between_its_points() {
    let measures = [
        DeformationMeasure::Length,
        DeformationMeasure::Taylor,
        DeformationMeasure::Circularity,
    ];
    let curves: Vec<TubeCurve> = measures.iter().map(|&m| curve(m)).collect();
    for c in &curves {
        assert!(c.stopped.is_none(), "{:?}", c.stopped);
        assert_eq!(c.points.len(), 48);
        assert!(c.curve.deformation(CA_MAX * 1.0001).is_none());
    }
    // Off the curve's points: below its first (the quadratic from the rest sphere), between.
    // Measured (N = 24, 40 points): largest differences 1.6e-6 just past the parachute's
    // onset (the length's extent moves off the axis there), 1.2e-6 at small Ca, 5e-7 elsewhere.
    for ca in [0.00112, 0.00338, 0.0152, 0.01762, 0.0296] {
        let truth = newton(ca);
        for (c, &m) in curves.iter().zip(&measures) {
            let (value, _) = c.curve.deformation(ca).unwrap();
            let exact = tube_measure(m, &truth).unwrap();
            println!(
                "Ca = {ca}: {} curve {value:.9}, Newton {exact:.9}, difference {:.1e}",
                m.name(),
                value - exact
            );
            assert!((value - exact).abs() < 1e-5, "{} at {ca}", m.name());
        }
    }
    let d12 = spec(CA_MAX).steady_curve(
        DeformationMeasure::Ellipsoid,
        CA_MAX,
        &NewtonOptions::default(),
        &mut |_| {},
    );
    assert!(d12.unwrap_err().to_string().contains("measure"));
}

#[test]
fn a_known_modulus_is_recovered_from_a_tube_within_its_interval() {
    // Deformability cytometry's conditions: μ = 15 mPa·s, R = 10 µm, a = 9 µm, E_s = 0.05 N/m;
    // the flow rates put Ca = μQ/(πR²E_s) from 0.003 to 0.027.
    let (viscosity, tube, radius, truth) = (0.015, 10e-6, 9e-6, 0.05);
    let area = std::f64::consts::PI * tube * tube;
    let flow_rates: Vec<f64> = (1..=8)
        .map(|k| (0.003 * k as f64 + 0.0) * truth * area / viscosity)
        .collect();
    let exact: Vec<f64> = flow_rates
        .iter()
        .map(|q| newton(viscosity * q / (area * truth)).length)
        .collect();
    let experiment = Experiment { viscosity, radius };
    let c = curve(DeformationMeasure::Length).curve;
    let points = |noise: &[f64], sigma: Option<f64>| -> Vec<Measurement> {
        flow_rates
            .iter()
            .zip(&exact)
            .zip(noise)
            .map(|((&q, &d), &n)| Measurement {
                shear_rate: tube_rate(q, tube, radius),
                deformation: d + n,
                uncertainty: sigma,
            })
            .collect()
    };
    let clean = fit_modulus(&c, &points(&[0.0; 8], None), &experiment).unwrap();
    let error = clean.modulus / truth - 1.0;
    println!("noise-free: E_s = {} (error {error:.1e})", clean.modulus);
    assert!(error.abs() < 1e-5, "{error:e}");
    // σ = 0.002 in L/2a: the interval covers the truth in about 95 % of the sets, with and
    // without the uncertainties given.
    let (sets, sigma) = (400, 0.002);
    let mut covered = [0usize; 2];
    let mut normal = common::Normal(29);
    for _ in 0..sets {
        let noise: Vec<f64> = (0..8).map(|_| sigma * normal.next()).collect();
        for (k, given) in [None, Some(sigma)].into_iter().enumerate() {
            let fit = fit_modulus(&c, &points(&noise, given), &experiment).unwrap();
            assert!(fit.interval.0 < fit.modulus && fit.modulus < fit.interval.1);
            if fit.interval.0 <= truth && truth <= fit.interval.1 {
                covered[k] += 1;
            }
        }
    }
    println!("covered: {covered:?} of {sets}");
    // Binomial(400, 0.95): mean 380, standard deviation 4.36; 366..=394 is ±3.2 of it.
    assert!(
        covered.iter().all(|&n| (366..=394).contains(&n)),
        "{covered:?}"
    );
}

/// E_s and the prestress α from one curve: to first order about the inflated sphere the steady
/// shapes depend on E_s and α only through the incremental moduli (docs/guide/numerics.md, the
/// inflated sphere's dD/dΩ), one combination for a single curve, so the two estimates are
/// correlated at |ρ| close to 1 and the fit is refused, naming `fit_prestress` and ρ.
/// Measured (N = 16, six flow rates, Ca = 0.003–0.018): ρ = −0.99939, 29 times E_s's error bar
/// with α known.
#[test]
fn the_modulus_and_the_prestress_from_one_curve_are_refused() {
    use capsim::fit::law_parameter::fit_modulus_and_parameter;
    let at = |alpha: f64, ca: f64| TubeSpec {
        prestress: alpha,
        nodes: 16,
        ..spec(ca)
    };
    let (viscosity, tube, radius, truth) = (0.015, 10e-6, 9e-6, 0.05);
    let area = std::f64::consts::PI * tube * tube;
    let offsets = [3e-4, -2e-4, 4e-4, -3e-4, 1e-4, -4e-4];
    let data: Vec<Measurement> = (1..=6)
        .map(|k| {
            let ca = 0.003 * k as f64;
            let branch = at(0.05, ca)
                .steady_branch(&NewtonOptions::default(), &mut |_| {})
                .unwrap();
            let q = ca * truth * area / viscosity;
            Measurement {
                shear_rate: tube_rate(q, tube, radius),
                deformation: branch.points.last().unwrap().deform + offsets[k - 1],
                uncertainty: None,
            }
        })
        .collect();
    let curve_at = |alpha: f64| {
        at(alpha, 0.02)
            .steady_curve(
                DeformationMeasure::Circularity,
                0.02,
                &NewtonOptions::default(),
                &mut |_| {},
            )
            .map(|c| c.curve)
    };
    let experiment = Experiment { viscosity, radius };
    let refused = fit_modulus_and_parameter(
        &curve_at,
        ("α", "fit_prestress", (0.0, 0.25)),
        &data,
        &experiment,
    )
    .unwrap_err();
    println!("{refused}");
    match refused {
        capsim::CapsimError::Refused { field, reason, .. } => {
            assert_eq!(field, "fit_prestress");
            assert!(reason.contains("cannot tell E_s and α apart"), "{reason}");
        }
        other => panic!("{other}"),
    }
}
