//! `capsim run3d --fold`: the steady branch in an extensional flow followed to its fold
//! (`capsim3d::fold`), written as branch.csv and branch.svg.

use anyhow::Result;
use capsim3d::fold::{BranchPoint, FoldResult};
use capsim_io::output::csv_columns;
use capsim_io::plot::{line_chart, Curve, Frame};

/// branch.csv: one row per solved point in order of the half-length.
pub fn branch_table(result: &FoldResult, comments: &[String]) -> Vec<u8> {
    let b = &result.branch;
    let column = |name: &'static str, f: fn(&BranchPoint) -> f64| {
        (name, b.iter().map(f).collect::<Vec<_>>())
    };
    let columns = vec![
        column("half_length", |p| p.half_length),
        column("ca", |p| p.ca),
        column("ca_g", |p| 3.0 * p.ca),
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
        .map(|b| (b.ca, b.deformation))
        .collect();
    let mut curves = vec![Curve::new("steady branch", points, 0).with_markers()];
    if result.ca.is_finite() {
        let (low, high) = result
            .branch
            .iter()
            .map(|b| b.deformation)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), d| {
                (l.min(d), h.max(d))
            });
        let omega = result.ca;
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
