//! Fitting the membrane modulus to measurements (truths: steady states solved by Newton at
//! each Ω, independently of the interpolated curve the fit uses; a known modulus behind
//! synthetic data with Gaussian noise): the curve carries D(Ω) to the solver's accuracy up to
//! the fold, noise-free data give the modulus back, and the 95 % interval covers the true
//! modulus in about 95 % of noisy data sets.

mod common;

use capsim::fit::curve::SteadyCurve;
use capsim::fit::{fit_modulus, t_quantile_975, Experiment, Measurement};
use capsim::observables::DeformationMeasure;
use capsim::problem::LawSpec;
use capsim::solve::continuation::ContinuationOptions;
use capsim::solve::newton::NewtonOptions;
use capsim::solve::workflow::solve_steady;

const NODES: usize = 16;

fn newton_deformation(ca: f64) -> f64 {
    let p = common::sphere(LawSpec::NeoHookean, ca, NODES);
    let s = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap();
    capsim::observables::deformation(&p, s.meridian())
}

fn curve() -> SteadyCurve {
    let p = common::sphere(LawSpec::NeoHookean, 0.002, NODES);
    SteadyCurve::of(
        &p,
        &ContinuationOptions::default(),
        DeformationMeasure::Taylor,
    )
    .unwrap()
}

#[test]
fn the_curve_is_the_steady_branch_up_to_the_fold() {
    let c = curve();
    // The neo-Hookean sphere's fold at N = 16: Ω_c = 0.08189 (README, Table 2).
    assert!((c.ca_max() - 0.0819).abs() < 5e-4, "{}", c.ca_max());
    assert!(c.deformation(c.ca_max() * 1.001).is_none());
    let mut worst: f64 = 0.0;
    for ca in [0.001, 0.005, 0.0231, 0.047, 0.0712, 0.079] {
        let (d, _) = c.deformation(ca).unwrap();
        let truth = newton_deformation(ca);
        worst = worst.max((d - truth).abs());
    }
    println!("largest |D_curve − D_Newton| = {worst:.2e}");
    // Reached 1.2e-8 (the cubic in chord length; the index-parametrised Fritsch–Carlson
    // curve gave 2.8e-8 or 6.9e-7 for two step sequences of the same branch).
    assert!(worst < 1.5e-7, "{worst:e}");
}

#[test]
fn a_known_modulus_is_recovered_within_its_interval() {
    // Glycerol-like μ = 0.1 Pa·s, d = 50 µm, E_s = 0.05 N/m: Ω = 1e-4 · G.
    let experiment = Experiment {
        viscosity: 0.1,
        radius: 50e-6,
    };
    let truth = 0.05;
    let rates = [50.0, 120.0, 200.0, 300.0, 400.0, 500.0, 600.0, 700.0];
    let exact: Vec<f64> = rates
        .iter()
        .map(|g| newton_deformation(0.1 * g * 50e-6 / truth))
        .collect();
    let c = curve();
    let points = |noise: &[f64], sigma: Option<f64>| -> Vec<Measurement> {
        rates
            .iter()
            .zip(&exact)
            .zip(noise)
            .map(|((&g, &d), &n)| Measurement {
                shear_rate: g,
                deformation: d + n,
                uncertainty: sigma,
            })
            .collect()
    };
    let clean = fit_modulus(&c, &points(&[0.0; 8], None), &experiment).unwrap();
    println!(
        "noise-free: E_s = {} (error {:.1e})",
        clean.modulus,
        clean.modulus / truth - 1.0
    );
    assert!((clean.modulus / truth - 1.0).abs() < 3e-7);
    // Noisy data sets, σ = 0.004 in D: the interval covers the truth in about 95 % of them,
    // with and without the uncertainties given.
    let (sets, sigma) = (40, 0.004);
    let mut covered = [0usize; 2];
    let mut normal = common::Normal(2026);
    for _ in 0..sets {
        let noise: Vec<f64> = (0..8).map(|_| sigma * normal.next()).collect();
        for (k, given) in [None, Some(sigma)].into_iter().enumerate() {
            let fit = fit_modulus(&c, &points(&noise, given), &experiment).unwrap();
            assert!(fit.interval.0 < fit.modulus && fit.modulus < fit.interval.1);
            assert!(fit.standard_error / truth < 0.05, "{fit:?}");
            if fit.interval.0 <= truth && truth <= fit.interval.1 {
                covered[k] += 1;
            }
        }
    }
    println!("covered: {covered:?} of {sets}");
    // Binomial(40, 0.95): 34 or fewer with probability 1.4e-2 each.
    assert!(covered.iter().all(|&n| n >= 34), "{covered:?}");
}

#[test]
fn student_quantiles_are_the_tables() {
    assert_eq!(t_quantile_975(1), 12.706);
    assert_eq!(t_quantile_975(7), 2.365);
    // ν = 40: 2.021, ν = 120: 1.980 (Abramowitz & Stegun, Table 26.10).
    assert!((t_quantile_975(40) - 2.021).abs() < 5e-4);
    assert!((t_quantile_975(120) - 1.980).abs() < 5e-4);
}

#[test]
fn the_mooney_parameter_is_recovered_with_the_modulus() {
    // Truth: steady states of the Mooney law with ψ' = 0.6 at Ω = 1e-4 G (E_s = 0.05 N/m).
    use capsim::fit::law_parameter::fit_modulus_and_parameter;
    let nodes = 12;
    let mooney = |psi: f64, ca: f64| common::sphere(LawSpec::Mooney { psi }, ca, nodes);
    let experiment = Experiment {
        viscosity: 0.1,
        radius: 50e-6,
    };
    let rates = [30.0, 80.0, 130.0, 180.0, 230.0, 280.0, 330.0, 360.0];
    let exact: Vec<f64> = rates
        .iter()
        .map(|g| {
            let p = mooney(0.6, 1e-4 * g);
            let s = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default()).unwrap();
            capsim::observables::deformation(&p, s.meridian())
        })
        .collect();
    let curve_at = |psi: f64| {
        SteadyCurve::of(
            &mooney(psi, 0.002),
            &ContinuationOptions::default(),
            DeformationMeasure::Taylor,
        )
    };
    let data = |noise: &dyn Fn(usize) -> f64| -> Vec<Measurement> {
        rates
            .iter()
            .zip(&exact)
            .enumerate()
            .map(|(i, (&g, &d))| Measurement {
                shear_rate: g,
                deformation: d + noise(i),
                uncertainty: None,
            })
            .collect()
    };
    let (e, psi) = fit_modulus_and_parameter(
        &curve_at,
        ("psi", "fit_psi", (0.0, 1.0)),
        &data(&|_| 0.0),
        &experiment,
    )
    .unwrap();
    println!("noise-free: E_s = {}, ψ' = {}", e.modulus, psi.value);
    assert!((e.modulus / 0.05 - 1.0).abs() < 7e-5 && (psi.value - 0.6).abs() < 4e-4);
    let mut normal = common::Normal(7);
    let noise: Vec<f64> = (0..rates.len()).map(|_| 0.003 * normal.next()).collect();
    let (e, psi) = fit_modulus_and_parameter(
        &curve_at,
        ("psi", "fit_psi", (0.0, 1.0)),
        &data(&|i| noise[i]),
        &experiment,
    )
    .unwrap();
    println!(
        "noisy: E_s = {} {:?}, ψ' = {:?}",
        e.modulus, e.interval, psi
    );
    assert!(e.interval.0 < 0.05 && 0.05 < e.interval.1);
    assert!(psi.interval.0 < 0.6 && 0.6 < psi.interval.1 && !psi.at_bound);
    assert_eq!(e.degrees_of_freedom, rates.len() - 2);
}
