//! `capsim run3d --fold`: the steady branch in an extensional flow followed to its fold
//! (`capsim3d::fold`), written as branch.csv, branch.svg and the summary's `fold` block.

use super::run::csv_columns;
use anyhow::Result;
use capsim3d::fold::{BranchPoint, FoldOptions, FoldResult};
use capsim3d::fold_study::{degree_study, DegreeStudy};
use capsim3d::problem::Problem3d;
use capsim3d::surface::Surface;
use capsim_io::plot::{line_chart, Curve, Frame};
use indicatif::ProgressBar;
use serde_json::json;

/// The summary's `fold` block: Ω_c (and Ca_G = 3Ω_c) with its error bar at this resolution,
/// the best solved point, the search's settings.
pub fn fold_summary(result: &FoldResult, options: &FoldOptions) -> serde_json::Value {
    let best = result.best.and_then(|b| result.branch.get(b));
    let finite = |v: f64| v.is_finite().then_some(v);
    json!({
        "converged": result.converged,
        "reason": result.reason,
        "ca_critical": finite(result.capillary_number),
        "ca_g_critical": finite(3.0 * result.capillary_number),
        "ca_critical_error": finite(result.error),
        "best_solved": best.map(|b| json!({
            "ca": b.capillary_number, "half_length": b.half_length, "semi_axes": b.semi_axes,
            "deformation": b.deformation, "volume_multiplier": b.volume_multiplier,
        })),
        "points": result.branch.len(),
        "evaluations": result.evaluations,
        "method": "continuation in the half-length along the stretching axis (Ω an unknown), parabolic steps to the vertex of Ω(ℓ); each point a Newton–Krylov solve",
        "step": options.step, "tol": options.tol, "max_points": options.max_points,
        "newton_tol": options.steady.tol, "max_multiplier": options.steady.max_multiplier,
    })
}

/// The fold's study in p (`--fold-degrees`; `capsim3d::fold_study::degree_study`), its
/// progress on the bar.
pub fn fold_study(
    problem: &Problem3d,
    start: &Surface,
    options: &FoldOptions,
    degrees: &[usize],
    finest: &FoldResult,
    pb: &ProgressBar,
) -> Result<DegreeStudy> {
    degree_study(problem, start, options, degrees, finest, &mut |line| {
        pb.set_message(line);
        pb.tick();
    })
    .map_err(|e| anyhow::anyhow!("{e}"))
}

/// The summary's `fold_study` block.
pub fn study_summary(study: &DegreeStudy) -> serde_json::Value {
    let finite = |v: f64| v.is_finite().then_some(v);
    let e = study.estimate.as_ref();
    json!({
        "degrees": study.degrees,
        "ca_critical": study.capillary_numbers.iter().map(|&v| finite(v)).collect::<Vec<_>>(),
        "fold_converged": study.folds_converged,
        "reasons": study.reasons,
        "dealiasing_degrees": study.resolutions.iter().map(|r| r.dealiasing_degree).collect::<Vec<_>>(),
        "quadrature_degrees": study.resolutions.iter().map(|r| r.quadrature_degree).collect::<Vec<_>>(),
        "converged": study.converged(),
        "ca_critical_estimate": e.map(|e| e.value),
        "ca_critical_error": finite(study.error()),
        "rule_error": e.map(|e| e.error),
        "ca_critical_extrapolated": e.map(|e| e.richardson),
        "observed_order": e.and_then(|e| e.order),
        "quadrature_check": study.check.as_ref().map(|c| json!({
            "degree": c.resolution.degree, "quadrature_degree": c.resolution.quadrature_degree,
            "ca_critical": finite(c.capillary_number), "converged": c.converged,
            "reason": c.reason, "change": finite(c.change),
        })),
        "rule": "capsim's mesh-study rule (capsim_core::continuation::MeshEstimate) over the degrees, the quadrature degree in proportion; then the second-finest degree's fold with the quadrature degree raised by a third. The error is the larger of the rule's (its last change or the distance to the extrapolation) and the check's change; converged when every fold converged, the changes contract (observed order > 1) and the check's fold converged",
        "verdict": study.verdict(),
    })
}

/// branch.csv: one row per solved point in order of the half-length.
pub fn branch_table(result: &FoldResult, comments: &[String]) -> Vec<u8> {
    let b = &result.branch;
    let column = |name: &'static str, f: fn(&BranchPoint) -> f64| {
        (name, b.iter().map(f).collect::<Vec<_>>())
    };
    let columns = vec![
        column("half_length", |p| p.half_length),
        column("ca", |p| p.capillary_number),
        column("ca_g", |p| 3.0 * p.capillary_number),
        column("deformation", |p| p.deformation),
        column("semi_axis_1", |p| p.semi_axes[0]),
        column("semi_axis_2", |p| p.semi_axes[1]),
        column("semi_axis_3", |p| p.semi_axes[2]),
        column("newton_steps", |p| p.newton_steps as f64),
        column("volume_multiplier", |p| p.volume_multiplier),
    ];
    csv_columns(comments, &columns)
}

/// branch.svg: D against Ω along the branch, the fold's Ω_c as a vertical line.
pub fn branch_plot(result: &FoldResult) -> Result<String> {
    let points: Vec<(f64, f64)> = result
        .branch
        .iter()
        .map(|b| (b.capillary_number, b.deformation))
        .collect();
    let mut curves = vec![Curve::new("steady branch", points, 0).with_markers()];
    if result.capillary_number.is_finite() {
        let (low, high) = result
            .branch
            .iter()
            .map(|b| b.deformation)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), d| {
                (l.min(d), h.max(d))
            });
        let omega = result.capillary_number;
        curves.push(
            Curve::new(
                format!("fold Ω_c = {omega:.8}"),
                vec![(omega, low), (omega, high)],
                1,
            )
            .dashed(),
        );
    }
    let title = "The steady branch to its fold";
    line_chart(&Frame::fitted(title, "Ω", "D", &curves), &curves)
}
