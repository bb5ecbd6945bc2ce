//! Beyond the paper: the viscosity ratio λ. A drop's critical capillary number and its shape at
//! the fold against λ (mesh studies), and a capsule's approach to its (λ-independent) steady
//! state: the time to reach it and the slowest relaxation rate of the linearised dynamics.
//! Plumbing over the library; no file I/O.

use crate::compute::Resolution;
use crate::plot::{line_chart, Curve, Frame};
use anyhow::Result;
use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::continuation::ContinuationOptions;
use capsim::solve::critical::critical_study;
use capsim::solve::newton::NewtonOptions;
use capsim::solve::stability::leading_eigenvalue;
use capsim::solve::transient::{run_transient, Status, TransientOptions};
use capsim::solve::workflow::solve_steady;
use serde::Serialize;

/// The drop's λ values (quick: three).
pub fn drop_lambdas(res: &Resolution) -> Vec<f64> {
    if res.quick {
        vec![0.1, 1.0, 10.0]
    } else {
        vec![0.01, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0]
    }
}

/// The capsule's λ values (quick: the three of the D(t) figure).
pub fn capsule_lambdas(res: &Resolution) -> Vec<f64> {
    if res.quick {
        CURVE_LAMBDAS.to_vec()
    } else {
        vec![0.01, 0.1, 0.2, 1.0, 5.0, 10.0, 100.0]
    }
}

/// The λ of the D(t) figure.
pub const CURVE_LAMBDAS: [f64; 3] = [0.2, 1.0, 5.0];

/// The capsule's capillary number (neo-Hookean sphere).
pub const CAPSULE_CA: f64 = 0.05;

/// One row of the drop's table: the fold at λ.
#[derive(Debug, Clone, Serialize)]
pub struct DropRow {
    /// Viscosity ratio.
    pub lambda: f64,
    /// Ca_c at the finest resolution.
    pub ca_critical: Option<f64>,
    /// Its error bar.
    pub ca_critical_error: Option<f64>,
    /// Whether the mesh study converged.
    pub converged: bool,
    /// D at the fold (finest resolution).
    pub deformation_at_critical: Option<f64>,
    /// a/A at the fold.
    pub pole_stretch_at_critical: Option<f64>,
    /// Why the study gave no fold (empty when it did).
    pub failure: String,
}

/// The drop's fold at λ by the mesh study of the report's resolutions.
pub fn drop_row(lambda: f64, res: &Resolution) -> Result<DropRow> {
    let spec = ProblemSpec {
        viscosity_ratio: lambda,
        ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::Drop, 0.002)
    };
    // The table needs the folds, not the stability of the branch points.
    let opts = ContinuationOptions {
        stability: false,
        ..Default::default()
    };
    // A failed study is a row of the table (with its reason), not the end of the report.
    let study = match critical_study(&spec, &res.study_nodes, &opts, &mut |_, _| {}) {
        Ok(study) => study,
        Err(e) if e.is_budget() => return Err(e.into()),
        Err(e) => {
            return Ok(DropRow {
                lambda,
                ca_critical: None,
                ca_critical_error: None,
                converged: false,
                deformation_at_critical: None,
                pole_stretch_at_critical: None,
                failure: e.to_string(),
            })
        }
    };
    let fold = study.finest_fold();
    let e = study.estimate.as_ref();
    Ok(DropRow {
        lambda,
        ca_critical: e.map(|e| e.value),
        ca_critical_error: e.map(|e| e.error),
        converged: e.is_some_and(|e| e.converged),
        deformation_at_critical: fold.map(|f| f.deformation),
        pole_stretch_at_critical: fold.map(|f| f.max_stretch),
        failure: if e.is_none() {
            "no fold at some resolution".into()
        } else {
            String::new()
        },
    })
}

/// One row of the capsule's table, with the D(t) history.
#[derive(Debug, Clone, Serialize)]
pub struct CapsuleRow {
    /// Viscosity ratio.
    pub lambda: f64,
    /// Status of the transient from rest.
    pub status: String,
    /// Time at which max |v| fell below the report's strict tolerance (units 1/G).
    pub time_to_steady: f64,
    /// D of the transient's last shape.
    pub transient_deformation: f64,
    /// D of the steady state by Newton (independent of λ).
    pub steady_deformation: f64,
    /// Slowest decay rate −Re μ₁ of the linearised dynamics at the steady state (units G).
    pub slowest_rate: f64,
    /// `time_to_steady × slowest_rate` (≈ ln(v₀/tol) when one mode dominates the approach, v₀
    /// the initial speed, which falls like 2/(1 + λ) at large λ).
    pub rate_times_time: f64,
    /// (t, D) of the transient.
    #[serde(skip)]
    pub history: Vec<(f64, f64)>,
}

/// The neo-Hookean sphere at Ω = [`CAPSULE_CA`] and λ: the transient from rest (t_max ten times
/// the report's, since relaxation slows down like λ) and the Newton steady state's eigenvalue.
pub fn capsule_row(lambda: f64, res: &Resolution) -> Result<CapsuleRow> {
    let problem = ProblemSpec {
        viscosity_ratio: lambda,
        ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, CAPSULE_CA)
    }
    .with_nodes(res.nodes)
    .build()?;
    let opts = TransientOptions {
        tol: res.strict_tol,
        t_max: 10.0 * res.t_max,
        ..Default::default()
    };
    let run = run_transient(&problem, &opts, &mut |_| {});
    let steady = solve_steady(
        &problem,
        problem.reference_meridian(),
        &NewtonOptions::default(),
    )?;
    let (re, _) = leading_eigenvalue(&problem, &steady)?;
    let steady_deformation =
        capsim::observables::Observables::of(&problem, steady.meridian()).deformation;
    let time = if run.status == Status::Steady {
        run.time
    } else {
        f64::NAN
    };
    Ok(CapsuleRow {
        lambda,
        status: run.status.name().into(),
        time_to_steady: time,
        transient_deformation: run.history.last().map_or(f64::NAN, |h| h.deformation),
        steady_deformation,
        slowest_rate: -re,
        rate_times_time: -re * time,
        history: run.history.iter().map(|h| (h.t, h.deformation)).collect(),
    })
}

/// Figure 14: Ca_c and D at the fold against log₁₀ λ.
pub fn fold_figure(rows: &[DropRow]) -> Result<String> {
    let pts = |pick: fn(&DropRow) -> Option<f64>| -> Vec<(f64, f64)> {
        rows.iter()
            .filter_map(|r| pick(r).map(|v| (r.lambda.log10(), v)))
            .collect()
    };
    let curves = [
        Curve::new("Ca_c × 10", pts(|r| r.ca_critical.map(|c| 10.0 * c)), 0).with_markers(),
        Curve::new("D at the fold", pts(|r| r.deformation_at_critical), 1).with_markers(),
    ];
    let frame = Frame::fitted(
        "Drop: critical capillary number and deformation at the fold against λ",
        "log₁₀ λ (viscosity ratio, inner/outer)",
        "Ca_c × 10 (Ca = μGd/γ);  D = (L − B)/(L + B)",
        &curves,
    );
    line_chart(&frame, &curves)
}

/// Figure 15: D(t) of the neo-Hookean sphere at Ω = 0.05 for the λ of [`CURVE_LAMBDAS`].
pub fn history_figure(rows: &[CapsuleRow]) -> Result<String> {
    let curves: Vec<Curve> = rows
        .iter()
        .filter(|r| CURVE_LAMBDAS.contains(&r.lambda))
        .enumerate()
        .map(|(i, r)| Curve::new(format!("λ = {}", r.lambda), r.history.clone(), i))
        .collect();
    let frame = Frame::fitted(
        "Neo-Hookean sphere, Ω = 0.05: D(t) from rest",
        "time t G",
        "deformation D",
        &curves,
    );
    line_chart(&frame, &curves)
}
