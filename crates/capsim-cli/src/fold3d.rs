//! `capsim run3d --fold`: the steady branch in an extensional flow followed to its fold
//! (`capsim3d::fold`), written as branch.csv, branch.svg and the summary's `fold` block.

use super::run::csv_columns;
use anyhow::Result;
use capsim::solve::fold::MeshEstimate;
use capsim3d::fold::{BranchPoint, FoldOptions, FoldResult};
use capsim3d::fold_study::{at_degree, degree_estimate, fold_at_degree};
use capsim3d::problem::Problem3d;
use capsim3d::surface::Surface;
use capsim_report::plot::{line_chart, Curve, Frame};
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

/// The fold's study in p (`--fold-degrees`): Ω_c at each degree and the estimate.
pub struct FoldStudy {
    degrees: Vec<usize>,
    /// (Ω_c, converged, the search's reason, dealiasing and quadrature degrees) per degree.
    folds: Vec<(f64, bool, String, usize, usize)>,
    estimate: Option<MeshEstimate>,
}

/// The folds at the lower `degrees` (the last is the finest, `finest`'s), each from `start`
/// resized, then the estimate.
pub fn fold_study(
    problem: &Problem3d,
    start: &Surface,
    options: &FoldOptions,
    degrees: &[usize],
    finest: &FoldResult,
    pb: &ProgressBar,
) -> Result<FoldStudy> {
    let (lower, _) = degrees.split_at(degrees.len() - 1);
    let mut results = Vec::with_capacity(lower.len());
    for &degree in lower {
        pb.set_message(format!("the fold's study in p: the fold at p = {degree}"));
        pb.tick();
        results.push(
            fold_at_degree(problem, degree, start, options).map_err(|e| anyhow::anyhow!("{e}"))?,
        );
    }
    let all: Vec<&FoldResult> = results.iter().chain([finest]).collect();
    let estimate = degree_estimate(degrees, &all);
    let folds = degrees
        .iter()
        .zip(&all)
        .map(|(&d, f)| {
            let r = at_degree(&problem.resolution, d);
            let reason = f.reason.clone();
            (
                f.capillary_number,
                f.converged,
                reason,
                r.dealiasing_degree,
                r.quadrature_degree,
            )
        })
        .collect();
    Ok(FoldStudy {
        degrees: degrees.to_vec(),
        folds,
        estimate,
    })
}

impl FoldStudy {
    /// True when every fold and the estimate converged.
    pub fn converged(&self) -> bool {
        self.estimate.as_ref().is_some_and(|e| e.converged)
    }

    /// One line for the run's reason.
    pub fn verdict(&self) -> String {
        let values: Vec<String> = self.folds.iter().map(|f| format!("{:.8}", f.0)).collect();
        let what = if self.folds.iter().all(|f| f.1) {
            "the changes do not contract"
        } else {
            "a fold did not converge"
        };
        let verdict = if self.converged() { "converged" } else { what };
        format!(
            "the study in p = {:?} ({}): {verdict}",
            self.degrees,
            values.join(", ")
        )
    }

    /// The summary's `fold_study` block.
    pub fn summary(&self) -> serde_json::Value {
        let finite = |v: f64| v.is_finite().then_some(v);
        let e = self.estimate.as_ref();
        json!({
            "degrees": self.degrees,
            "ca_critical": self.folds.iter().map(|f| finite(f.0)).collect::<Vec<_>>(),
            "fold_converged": self.folds.iter().map(|f| f.1).collect::<Vec<_>>(),
            "reasons": self.folds.iter().map(|f| f.2.clone()).collect::<Vec<_>>(),
            "dealiasing_degrees": self.folds.iter().map(|f| f.3).collect::<Vec<_>>(),
            "quadrature_degrees": self.folds.iter().map(|f| f.4).collect::<Vec<_>>(),
            "converged": self.converged(),
            "ca_critical_estimate": e.map(|e| e.value),
            "ca_critical_error": e.map(|e| e.error),
            "ca_critical_extrapolated": e.map(|e| e.richardson),
            "observed_order": e.and_then(|e| e.order),
            "rule": "capsim's mesh-study rule (capsim::solve::fold::MeshEstimate): the error is the larger of the last change and the distance to the extrapolation; converged when every fold converged and the changes contract (observed order > 1)",
            "verdict": self.verdict(),
        })
    }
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
