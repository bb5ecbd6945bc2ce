//! `capsim validate`: the validation checks (problems with known answers) run on this build, as
//! a table.

use super::args::ValidateArgs;
use super::output::json_text;
use anyhow::Result;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::observables::{deformation, volume_drift};
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::continuation::ContinuationOptions;
use capsim::solve::critical::{critical_study, CRITICAL_NODES};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::{run_transient, Status, TransientOptions};
use capsim::solve::workflow::solve_steady;
use capsim::validation::checks::{
    double_layer_identity_error, max_speed, rigid_spheroid_residual, rigid_spheroid_traction_error,
    ring_stokeslet_error, small_deformation_limit, small_deformation_limit_at,
    translating_sphere_error,
};
use capsim::validation::exact::small_deformation_slope;
use serde::Serialize;
use std::time::Instant;

/// One row of the table.
#[derive(Debug, Serialize)]
struct Check {
    check: String,
    truth: String,
    value: Option<f64>,
    error: Option<f64>,
    tolerance: Option<f64>,
    result: &'static str,
}

fn check(name: &str, truth: &str, value: f64, error: f64, tolerance: f64) -> Check {
    Check {
        check: name.into(),
        truth: truth.into(),
        value: Some(value),
        error: Some(error),
        tolerance: Some(tolerance),
        result: if error.is_finite() && error <= tolerance {
            "pass"
        } else {
            "FAIL"
        },
    }
}

fn kernel_check() -> Check {
    let worst = ring_stokeslet_error(20);
    check(
        "ring Stokeslet, 20 point pairs",
        "3-D Stokeslet integrated over the azimuth (8000-point Gauss)",
        worst,
        worst,
        1e-11,
    )
}

fn translating_sphere_check() -> Check {
    let err = translating_sphere_error(16);
    check(
        "translating sphere, N = 16: max |v − U|/U",
        "Stokes: traction 3U/2a gives v = U",
        err,
        err,
        1e-12,
    )
}

fn rigid_spheroid_check() -> Result<Check> {
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 4.0)?;
    let v = rigid_spheroid_residual(&shape, 32).expect("prolate");
    let e = max_speed(&v);
    Ok(check(
        "rigid 4:1 spheroid held in the flow (Table 1), N = 32: max |v|/max |v∞|",
        "v = 0 with Jeffery's exact traction",
        e,
        e,
        1e-8,
    ))
}

fn traction_check() -> Result<Check> {
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 4.0)?;
    let e = rigid_spheroid_traction_error(&shape, 24).expect("prolate");
    Ok(check(
        "traction solved on the rigid 4:1 spheroid, N = 24: max |g − g*|/max |g*|",
        "Jeffery's traction −T·n up to a constant pressure",
        e,
        e,
        1e-8,
    ))
}

fn sphere(law: LawSpec, ca: f64) -> ProblemSpec {
    ProblemSpec::new(Shape::unit_sphere(), law, ca)
}

fn volume_check() -> Result<Check> {
    let p = sphere(LawSpec::NeoHookean, 0.05).build()?;
    let res = run_transient(&p, &TransientOptions::default(), &mut |_| {});
    let drift = volume_drift(&p, &res.meridian).abs();
    let ok = res.status == Status::Steady;
    Ok(check(
        "volume of a transient run (NH sphere, Ω = 0.05, N = 32): relative drift",
        "volume is invariant (zero net flux of the single layer)",
        drift,
        if ok { drift } else { f64::NAN },
        1e-6,
    ))
}

fn slope_check(name: &str, truth: &str, law: LawSpec, h: f64) -> Result<Check> {
    let v = small_deformation_limit(law, h, 16)?;
    let t = small_deformation_slope(&law);
    Ok(check(
        name,
        &format!("{truth} = {t:.5}"),
        v,
        (v - t).abs() / t,
        2e-3,
    ))
}

fn convergence_checks() -> Result<Vec<Check>> {
    let d = |n: usize| -> Result<f64> {
        let p = sphere(LawSpec::NeoHookean, 0.05).with_nodes(n).build()?;
        let st = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default())?;
        Ok(deformation(&p, st.meridian()))
    };
    let (d16, d32) = (d(16)?, d(32)?);
    let study = critical_study(
        &sphere(LawSpec::NeoHookean, 0.002),
        &CRITICAL_NODES,
        &ContinuationOptions::default(),
        &mut |_, _| {},
    )?;
    let (value, error) = match &study.estimate {
        Some(e) if e.converged => (e.value, e.error),
        Some(e) => (e.value, f64::NAN),
        None => (f64::NAN, f64::NAN),
    };
    Ok(vec![
        check(
            "mesh convergence of D (NH sphere, Ω = 0.05): |D(32) − D(16)|",
            "convergence study (stated error of D: 1e-6)",
            d32,
            (d32 - d16).abs(),
            1e-6,
        ),
        check(
            "mesh study of Ω_c (NH sphere, N = 16, 20, 24): error bar",
            "convergence study (stated error of Ω_c: 1e-4; NaN when not converged)",
            value,
            error,
            1e-4,
        ),
    ])
}

/// The checks of the double layer (λ ≠ 1).
fn viscosity_ratio_checks() -> Result<Vec<Check>> {
    let identity = double_layer_identity_error(&Shape::unit_sphere(), 16);
    let d = |lambda: f64| -> Result<f64> {
        let p = ProblemSpec {
            viscosity_ratio: lambda,
            ..sphere(LawSpec::NeoHookean, 0.05).with_nodes(12)
        }
        .build()?;
        let st = solve_steady(&p, p.reference_meridian(), &NewtonOptions::default())?;
        Ok(deformation(&p, st.meridian()))
    };
    let d1 = d(1.0)?;
    let spread = [0.1, 10.0]
        .iter()
        .map(|&l| d(l).map(|v| (v - d1).abs()))
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .fold(0.0, f64::max);
    let lambda = 5.0;
    let taylor = 3.0 * (19.0 * lambda + 16.0) / (16.0 * lambda + 16.0);
    let slope = small_deformation_limit_at(LawSpec::Drop, lambda, 1e-3, 12)?;
    Ok(vec![
        check(
            "double layer: (1/8π)PV∫Q·e_x·n dl on the sphere (N = 16), max error",
            "the identity ∫Q_αxγ n_γ dl = −4π δ_αx on the contour",
            identity,
            identity,
            1e-10,
        ),
        check(
            "capsule steady D at λ = 0.1, 10 against λ = 1 (NH sphere, Ω = 0.05)",
            "a capsule's steady shape does not depend on λ",
            d1,
            spread,
            1e-9,
        ),
        check(
            "small deformation, drop λ = 5: lim D/Ca",
            &format!("Taylor: 3(19λ+16)/(16λ+16) = {taylor:.5}"),
            slope,
            (slope - taylor).abs() / taylor,
            2e-4,
        ),
    ])
}

/// Runs the command.
pub fn validate(args: &ValidateArgs) -> Result<()> {
    let start = Instant::now();
    let mut rows = vec![
        kernel_check(),
        translating_sphere_check(),
        rigid_spheroid_check()?,
        traction_check()?,
        volume_check()?,
    ];
    rows.push(slope_check(
        "small deformation, NH sphere: lim D/Ω",
        "Barthès-Biesel & Rallison (1981): 75/4",
        LawSpec::NeoHookean,
        5e-4,
    )?);
    rows.push(slope_check(
        "small deformation, Mooney ψ' = 1: lim D/Ω",
        "Barthès-Biesel & Rallison (1981): 75/4 at any ψ'",
        LawSpec::Mooney { psi: 1.0 },
        5e-4,
    )?);
    rows.push(slope_check(
        "small deformation, Skalak C = 10: lim D/Ω",
        "Barthès-Biesel & Rallison (1981): (45/4)(2+3C)/(1+2C)",
        LawSpec::Skalak { c: 10.0 },
        1e-4,
    )?);
    rows.push(slope_check(
        "small deformation, drop λ = 1: lim D/Ca",
        "Taylor: 3(19λ+16)/(16λ+16) = 105/32",
        LawSpec::Drop,
        2.5e-3,
    )?);
    rows.extend(convergence_checks()?);
    rows.extend(viscosity_ratio_checks()?);
    let failed = rows.iter().filter(|r| r.result == "FAIL").count();
    if args.json {
        out!("{}", String::from_utf8(json_text(&rows)?)?);
    } else {
        outln!(
            "{:<72} {:>13} {:>9} {:>9}  result   truth",
            "check",
            "value",
            "error",
            "tol"
        );
        let f =
            |v: Option<f64>, p: usize| v.map(|x| format!("{x:.p$e}")).unwrap_or_else(|| "–".into());
        for r in &rows {
            outln!(
                "{:<72} {:>13} {:>9} {:>9}  {:<7}  {}",
                r.check,
                f(r.value, 6),
                f(r.error, 1),
                f(r.tolerance, 0),
                r.result,
                r.truth
            );
        }
        outln!(
            "{} checks, {} failed, {:.1} s",
            rows.len(),
            failed,
            start.elapsed().as_secs_f64()
        );
    }
    if failed > 0 {
        anyhow::bail!("{failed} validation check(s) failed");
    }
    Ok(())
}
