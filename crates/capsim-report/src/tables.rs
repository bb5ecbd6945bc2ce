//! Tables 1–3 of the paper, recomputed beside the printed values.

use crate::compute::{Resolution, Traced, TransientBounds};
use anyhow::Result;
use capsim::bim::low_order::{EvenMeridian, SingularTreatment};
use capsim::bim::spectral::{interpolate, Parity};
use capsim::geometry::shape::{clustering_map, Shape, ShapeKind, TABLE3_PRINTED};
use capsim::validation::checks::{
    max_speed, rigid_spheroid_residual, rigid_spheroid_traction_error,
};
use capsim::validation::rigid_spheroid::rigid_spheroid_velocity;
use serde::Serialize;

/// Points of Table 1 (I = 0 equator … 30 pole).
pub const TABLE1_POINTS: [usize; 5] = [0, 1, 15, 29, 30];

/// Table 1 as printed: (I, present v_x, v_r, Rallison–Acrivos v_x, v_r).
pub const TABLE1_PRINTED: [(usize, f64, f64, f64, f64); 5] = [
    (0, 0.0, 0.4e-4, 0.0, 0.8e-3),
    (1, 0.2e-6, 0.5e-4, 0.3e-4, 0.2e-2),
    (15, 0.3e-5, 0.7e-4, 0.4e-3, 0.5e-2),
    (29, 0.5e-4, 0.8e-4, 0.8e-2, 0.4e-2),
    (30, 0.6e-4, 0.0, 0.5e-2, 0.0),
];

/// One row of Table 1 (velocities divided by max |v∞| on the surface; magnitudes).
#[derive(Debug, Serialize)]
pub struct Table1Row {
    pub point: usize,
    pub paper_present_vx: f64,
    pub paper_present_vr: f64,
    pub replica_present_vx: f64,
    pub replica_present_vr: f64,
    pub paper_ra_vx: f64,
    pub paper_ra_vr: f64,
    pub replica_ra_vx: f64,
    pub replica_ra_vr: f64,
    pub capsim_vx: f64,
    pub capsim_vr: f64,
}

/// Table 1 and the note on point N − 1 (direct value of the replica there).
pub struct Table1 {
    pub rows: Vec<Table1Row>,
    /// Replica (subtraction) at I = 29 computed directly rather than interpolated.
    pub direct_29: (f64, f64),
    /// Max residual of capsim over the nodes at N = 16, 24, 32.
    pub capsim_max: Vec<(usize, f64)>,
    /// Nodes of the capsim column.
    pub capsim_nodes: usize,
    /// Max over all 31 points of the replica (subtraction, I = 29 interpolated) and of the
    /// Rallison–Acrivos replica, max(|v_x|, |v_r|).
    pub replica_max: (f64, f64),
    /// capsim's traction solve on the same spheroid at N = 24 (error up to a pressure).
    pub traction_error: f64,
}

/// capsim's residual velocity on the 4:1 spheroid at `m` nodes (normalised by max |v∞|): its
/// max over the nodes and its spectral interpolants at the labels `at`.
fn capsim_residual(shape: &Shape, m: usize, at: &[f64]) -> (f64, Vec<(f64, f64)>) {
    let v = rigid_spheroid_residual(shape, m).expect("prolate");
    let pts = at
        .iter()
        .map(|&t| {
            (
                interpolate(Parity::CosOdd, &v.0, t, 0),
                interpolate(Parity::SinOdd, &v.1, t, 0),
            )
        })
        .collect();
    (max_speed(&v), pts)
}

/// Label t of the material point at parametric angle θ (x = A cos θ): solves g(t) = θ.
fn label_of_angle(shape: &Shape, theta: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if clustering_map(shape.clustering, mid).0 < theta {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Table 1: the rigid 4:1 spheroid (31 points evenly spaced in arclength on the half meridian).
pub fn table1(res: &Resolution) -> Result<Table1> {
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 4.0)?;
    let n = 30;
    let present = rigid_spheroid_velocity(shape.a, shape.b, n, SingularTreatment::Subtraction)
        .expect("prolate");
    let ra = rigid_spheroid_velocity(shape.a, shape.b, n, SingularTreatment::RallisonAcrivos)
        .expect("prolate");
    // The paper's remedy at N − 1: linear interpolation between N − 2 and N (§4).
    let mut present_paper = present.clone();
    present_paper[29] = (
        0.5 * (present[28].0 + present[30].0),
        0.5 * (present[28].1 + present[30].1),
    );
    let mer = EvenMeridian::spheroid(shape.a, shape.b, n);
    let labels: Vec<f64> = TABLE1_POINTS
        .iter()
        .map(|&i| label_of_angle(&shape, (mer.x[n - i] / shape.a).clamp(-1.0, 1.0).acos()))
        .collect();
    let capsim_nodes = if res.quick { 12 } else { 16 };
    let (ours_max, ours) = capsim_residual(&shape, capsim_nodes, &labels);
    let capsim_max = [16, 24, 32]
        .iter()
        .map(|&m| match m == capsim_nodes {
            true => (m, ours_max),
            false => (m, capsim_residual(&shape, m, &[]).0),
        })
        .collect();
    let rows = TABLE1_PRINTED
        .iter()
        .zip(&ours)
        .map(|(&(i, pvx, pvr, rvx, rvr), &(cx, cr))| Table1Row {
            point: i,
            paper_present_vx: pvx,
            paper_present_vr: pvr,
            replica_present_vx: present_paper[i].0.abs(),
            replica_present_vr: present_paper[i].1.abs(),
            paper_ra_vx: rvx,
            paper_ra_vr: rvr,
            replica_ra_vx: ra[i].0.abs(),
            replica_ra_vr: ra[i].1.abs(),
            capsim_vx: cx.abs(),
            capsim_vr: cr.abs(),
        })
        .collect();
    let max = |v: &[(f64, f64)]| {
        v.iter()
            .map(|p| p.0.abs().max(p.1.abs()))
            .fold(0.0, f64::max)
    };
    Ok(Table1 {
        replica_max: (max(&present_paper), max(&ra)),
        traction_error: rigid_spheroid_traction_error(&shape, 24).expect("prolate"),
        rows,
        direct_29: (present[29].0.abs(), present[29].1.abs()),
        capsim_max,
        capsim_nodes,
    })
}

/// Table 2 as printed: (kind, A/B, A, B, lower, upper, λ_c).
pub const TABLE2_PRINTED: [(ShapeKind, f64, f64, f64, f64, f64, f64); 8] = [
    (ShapeKind::Spheroid, 0.75, 0.83, 1.10, 0.086, 0.090, 2.78),
    (ShapeKind::Spheroid, 1.00, 1.00, 1.00, 0.083, 0.086, 2.75),
    (ShapeKind::Spheroid, 1.33, 1.21, 0.91, 0.068, 0.072, 2.64),
    (ShapeKind::Spheroid, 2.00, 1.59, 0.79, 0.057, 0.062, 2.32),
    (ShapeKind::Slug, 1.29, 1.14, 0.89, 0.076, 0.080, 2.62),
    (ShapeKind::Slug, 1.33, 1.16, 0.87, 0.074, 0.078, 2.60),
    (ShapeKind::Disk, 0.71, 0.77, 1.08, 0.092, 0.096, 2.71),
    (ShapeKind::Disk, 0.75, 0.80, 1.07, 0.091, 0.095, 2.68),
];

/// One row of Table 2.
#[derive(Debug, Serialize)]
pub struct Table2Row {
    pub shape: String,
    pub aspect: f64,
    pub paper_lower: f64,
    pub paper_upper: f64,
    pub paper_stretch: f64,
    pub paper_test_lower: Option<f64>,
    pub paper_test_upper: Option<f64>,
    pub paper_test_stretch: Option<f64>,
    pub strict_lower: Option<f64>,
    pub strict_upper: Option<f64>,
    pub ca_critical: Option<f64>,
    pub ca_critical_error: Option<f64>,
    pub ca_critical_converged: bool,
    pub deformation_at_critical: Option<f64>,
    pub max_stretch_at_critical: Option<f64>,
    pub critical_in_paper_bounds: bool,
}

/// Table 2 from the traced branches and transient bounds (same order as [`TABLE2_PRINTED`]).
pub fn table2(traced: &[&Traced], bounds: &[TransientBounds]) -> Vec<Table2Row> {
    TABLE2_PRINTED
        .iter()
        .zip(traced)
        .zip(bounds)
        .map(|((&(kind, aspect, _, _, lo, hi, lc), t), b)| {
            let paper = b.paper();
            let strict = b.strict();
            let (pl, pu, ps) = (paper.lower, paper.upper, paper.stretch);
            let (sl, su) = (strict.lower, strict.upper);
            let fold = t.branch.fold.as_ref();
            let c = t.critical();
            Table2Row {
                shape: if aspect == 1.0 {
                    "sphere".into()
                } else {
                    kind.name().into()
                },
                aspect,
                paper_lower: lo,
                paper_upper: hi,
                paper_stretch: lc,
                paper_test_lower: pl,
                paper_test_upper: pu,
                paper_test_stretch: ps,
                strict_lower: sl,
                strict_upper: su,
                ca_critical: c,
                ca_critical_error: t.critical_error(),
                ca_critical_converged: t.estimate.as_ref().is_some_and(|e| e.converged),
                deformation_at_critical: fold.map(|f| f.deformation),
                max_stretch_at_critical: fold.map(|f| f.max_stretch),
                critical_in_paper_bounds: c.is_some_and(|c| (lo..=hi).contains(&c)),
            }
        })
        .collect()
}

/// One row of Table 3.
#[derive(Debug, Serialize)]
pub struct Table3Row {
    pub shape: String,
    pub aspect: f64,
    pub sphericity_index: f64,
    pub paper_sphericity_index: f64,
    pub a: f64,
    pub paper_a: f64,
    pub b: f64,
    pub paper_b: f64,
    pub agrees: bool,
}

/// Table 3: exact K_s and isovolumic semi-axes.
pub fn table3() -> Result<Vec<Table3Row>> {
    TABLE3_PRINTED
        .iter()
        .map(|&(kind, aspect, ks, a, b)| {
            let s = Shape::isovolumic(kind, aspect)?;
            let k = s.sphericity_index();
            // The paper prints 2–3 digits: agreement within half a unit of the last digit
            // (and of the rounding of A/B).
            let agrees =
                (k - ks).abs() <= 0.0015 && (s.a - a).abs() <= 0.0051 && (s.b - b).abs() <= 0.0051;
            Ok(Table3Row {
                shape: if aspect == 1.0 {
                    "sphere".into()
                } else {
                    kind.name().into()
                },
                aspect,
                sphericity_index: k,
                paper_sphericity_index: ks,
                a: s.a,
                paper_a: a,
                b: s.b,
                paper_b: b,
                agrees,
            })
        })
        .collect()
}
