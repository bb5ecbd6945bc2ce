//! `capsim validate`: the validation checks of SPEC §7 run on this build, as a table.

use super::args::ValidateArgs;
use super::output::json_text;
use anyhow::Result;
use capsim::checks::{max_speed, rigid_spheroid_residual, rigid_spheroid_traction_error};
use capsim::continuation::{trace_branch, ContinuationOptions};
use capsim::discretization::{Discretization, LoadSymmetry, DEFAULT_GAUSS_POINTS};
use capsim::exact::{ring_stokeslet_by_quadrature, translating_sphere_load};
use capsim::kernel::ring_stokeslet;
use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::{Shape, ShapeKind};
use capsim::single_layer::single_layer_velocity_with_symmetry;
use capsim::steady::{solve_steady, SteadyOptions};
use capsim::transient::{run_transient, Status, TransientOptions};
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
    let mut seed: u64 = 2026;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let (x0, s0, x, s) = (
            2.0 * rnd() - 1.0,
            1.5 * rnd() + 0.01,
            2.0 * rnd() - 1.0,
            1.5 * rnd() + 0.01,
        );
        if (x - x0).hypot(s - s0) < 0.05 {
            continue;
        }
        let (k, b) = (
            ring_stokeslet(x0, s0, x, s),
            ring_stokeslet_by_quadrature(x0, s0, x, s),
        );
        for a in 0..2 {
            for c in 0..2 {
                worst = worst.max((k[a][c] - b[a][c]).abs() / (1.0 + b[a][c].abs()));
            }
        }
    }
    check(
        "ring Stokeslet, 20 point pairs",
        "3-D Stokeslet integrated over the azimuth (8000-point Gauss)",
        worst,
        worst,
        1e-11,
    )
}

fn translating_sphere_check() -> Check {
    let (u, m) = (1.0, 16);
    let disc = Discretization::new(m, DEFAULT_GAUSS_POINTS);
    let (x, r) = Shape::unit_sphere().node_positions(&disc.labels);
    let gx = vec![translating_sphere_load(u, 1.0); m];
    let (vx, vr) = single_layer_velocity_with_symmetry(
        &disc,
        &x,
        &r,
        &gx,
        &vec![0.0; m],
        LoadSymmetry::Antisymmetric,
    );
    let err = (0..m).map(|j| (vx[j] - u).hypot(vr[j])).fold(0.0, f64::max);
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

fn volume_check() -> Result<Check> {
    let p = Problem::new(
        Shape::unit_sphere(),
        law_from_name("neo-hookean", 0.0, 0.0)?,
        0.05,
        32,
    )?;
    let res = run_transient(&p, &TransientOptions::default(), &mut |_| {});
    let v0 = p.shape.volume();
    let drift = ((p.volume(&res.x, &res.r) - v0) / v0).abs();
    let ok = res.status == Status::Steady;
    Ok(check(
        "volume of a transient run (NH sphere, Ω = 0.05, N = 32): relative drift",
        "volume is invariant (zero net flux of the single layer)",
        drift,
        if ok { drift } else { f64::NAN },
        1e-6,
    ))
}

/// D/Ω extrapolated to Ω → 0 from Newton steady states at h, 2h, 4h.
fn slope(law: &str, psi: f64, c: f64, h: f64) -> Result<(f64, f64)> {
    let mut s = vec![];
    let mut theory = 0.0;
    for k in [1.0, 2.0, 4.0] {
        let p = Problem::new(Shape::unit_sphere(), law_from_name(law, psi, c)?, k * h, 16)?;
        theory = p.law.small_deformation_slope();
        let (x0, r0) = p.reference_positions();
        let st = solve_steady(&p, &x0, &r0, &SteadyOptions::default())?;
        s.push(p.deformation(&st.x, &st.r) / (k * h));
    }
    Ok(((8.0 * s[0] - 6.0 * s[1] + s[2]) / 3.0, theory))
}

fn slope_check(name: &str, truth: &str, law: &str, psi: f64, c: f64, h: f64) -> Result<Check> {
    let (v, t) = slope(law, psi, c, h)?;
    Ok(check(
        name,
        &format!("{truth} = {t:.5}"),
        v,
        (v - t).abs() / t,
        2e-3,
    ))
}

fn convergence_checks() -> Result<Vec<Check>> {
    let law = || law_from_name("neo-hookean", 0.0, 0.0);
    let d = |n: usize| -> Result<f64> {
        let p = Problem::new(Shape::unit_sphere(), law()?, 0.05, n)?;
        let (x0, r0) = p.reference_positions();
        let st = solve_steady(&p, &x0, &r0, &SteadyOptions::default())?;
        Ok(p.deformation(&st.x, &st.r))
    };
    let (d16, d32) = (d(16)?, d(32)?);
    let fold = |n: usize| -> Result<f64> {
        let p = Problem::new(Shape::unit_sphere(), law()?, 0.002, n)?;
        let b = trace_branch(&p, &ContinuationOptions::default(), &mut |_| {})?;
        Ok(b.fold.map(|f| f.ca).unwrap_or(f64::NAN))
    };
    let (c16, c24) = (fold(16)?, fold(24)?);
    Ok(vec![
        check(
            "mesh convergence of D (NH sphere, Ω = 0.05): |D(32) − D(16)|",
            "convergence study (stated error of D: 1e-6)",
            d32,
            (d32 - d16).abs(),
            1e-6,
        ),
        check(
            "mesh convergence of Ω_c (NH sphere): |Ω_c(24) − Ω_c(16)|",
            "convergence study (stated error of Ω_c: 1e-4)",
            c24,
            (c24 - c16).abs(),
            1e-4,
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
        "neo-hookean",
        0.0,
        0.0,
        5e-4,
    )?);
    rows.push(slope_check(
        "small deformation, Mooney ψ' = 1: lim D/Ω",
        "Barthès-Biesel & Rallison (1981): 75/4 at any ψ'",
        "mooney",
        1.0,
        0.0,
        5e-4,
    )?);
    rows.push(slope_check(
        "small deformation, Skalak C = 10: lim D/Ω",
        "(15/4)(2+3C)/(1+2C)",
        "skalak",
        0.0,
        10.0,
        1e-4,
    )?);
    rows.push(slope_check(
        "small deformation, drop λ = 1: lim D/Ca",
        "Taylor: 3(19λ+16)/(16λ+16) = 105/32",
        "drop",
        0.0,
        0.0,
        2.5e-3,
    )?);
    rows.extend(convergence_checks()?);
    rows.push(Check {
        check: "steady shapes identical for λ = 0.1, 1, 10".into(),
        truth: "a capsule's steady shape does not depend on λ".into(),
        value: None,
        error: None,
        tolerance: None,
        result: "n/a (λ ≠ 1 not implemented)",
    });
    let failed = rows.iter().filter(|r| r.result == "FAIL").count();
    if args.json {
        print!("{}", String::from_utf8(json_text(&rows)?)?);
    } else {
        println!(
            "{:<72} {:>13} {:>9} {:>9}  result   truth",
            "check", "value", "error", "tol"
        );
        let f =
            |v: Option<f64>, p: usize| v.map(|x| format!("{x:.p$e}")).unwrap_or_else(|| "–".into());
        for r in &rows {
            println!(
                "{:<72} {:>13} {:>9} {:>9}  {:<7}  {}",
                r.check,
                f(r.value, 6),
                f(r.error, 1),
                f(r.tolerance, 0),
                r.result,
                r.truth
            );
        }
        println!(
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
