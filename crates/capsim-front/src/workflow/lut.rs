//! `capsim lut`: a look-up table of real-time deformability cytometry from capsules in a
//! tube. Each row of the table is the steady branch in Ca of one confinement a/R (from
//! 10⁻³ to the plan's largest Ca_G, or where the branch stops), each steady state turned into
//! the laboratory's units: the channel of width W stands for a tube of radius
//! R = 1.094·W/2 (the equivalent radius of dclab's own axisymmetric tables), the mean
//! velocity V = Q/πR², the membrane's surface modulus E_s = ηV/Ca, and the table's modulus
//! the shell's Young's modulus E = E_s/h. The projected area is the convex silhouette's
//! (dclab's `area_um`) and the deformation 1 − its circularity (`deform`).
//!
//! dclab rescales a table to another channel or flow rate with E ∝ ηQ/W³, a bulk solid's law;
//! a shell's E_s scales as ηQ/W² (and E = E_s/h with h fixed), so a table is written for one
//! channel width, flow rate and viscosity, and is to be used at those.

use crate::keys::lut::{LutKeys, LutPlan};
use crate::keys::tube::TubeKeys;
use crate::keys::tube::CA_G_PER_CA;
use crate::CapsimError;
use capsim::tube::spec::{TubePoint, TubeSpec};
use capsim_core::budget::Deadline;
use capsim_core::newton::NewtonOptions;
use serde::Serialize;
use std::f64::consts::PI;
use std::time::Instant;

/// dclab's tube radius over the half-width of the square channel.
pub const TUBE_RADIUS_PER_HALF_WIDTH: f64 = 1.094;

/// One steady state of the table.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct LutPoint {
    /// a/R.
    pub confinement: f64,
    /// The steady state's observables (dimensionless).
    pub steady: TubePoint,
    /// The convex silhouette's area, µm².
    pub area_um: f64,
    /// 1 − circularity of the convex silhouette.
    pub deform: f64,
    /// The membrane's surface modulus E_s = ηV/Ca, N/m.
    pub surface_modulus: f64,
    /// The shell's Young's modulus E = E_s/h, kPa.
    pub emodulus: f64,
}

/// Where a row stopped short of the largest Ca_G.
#[derive(Debug, Clone, Serialize)]
pub struct LutRow {
    /// a/R.
    pub confinement: f64,
    /// Steady states in the row.
    pub points: usize,
    /// Why the row stops before the largest Ca_G (none when it reached it).
    pub stopped: Option<String>,
}

/// summary.json of `capsim lut`.
#[derive(Debug, Clone, Serialize)]
pub struct LutRecord {
    /// steady (every row reached its largest Ca_G), or failed (a row stopped short, or the
    /// time limit).
    pub status: &'static str,
    /// Why, in words.
    pub reason: String,
    /// The laboratory's conditions.
    pub plan: LutPlan,
    /// The tube's radius R = 1.094·W/2, µm.
    pub tube_radius: f64,
    /// The mean velocity V = Q/πR², m/s.
    pub mean_velocity: f64,
    /// The membrane law, its prestress α and the nodes of the meridian.
    pub law: &'static str,
    pub prestress: f64,
    pub nodes: usize,
    /// What the table's modulus means.
    pub modulus: String,
    /// The rows.
    pub rows: Vec<LutRow>,
    /// Steady states in the table.
    pub points: usize,
    /// Wall-clock time, seconds.
    pub time_seconds: f64,
}

/// What the workflow gives the faces.
#[derive(Debug, Clone)]
pub struct LutOutcome {
    pub record: LutRecord,
    pub points: Vec<LutPoint>,
}

/// The capsule's template and the table's plan from their keys: the capsule's keys that a
/// table sets itself (its rows' confinements and capillary numbers) or that do not apply to
/// its steady states (the critical study, a passage's channel and keys, λ) refused.
pub fn lut_inputs(capsule: &TubeKeys, table: &LutKeys) -> Result<(TubeSpec, LutPlan), CapsimError> {
    let rows = "a table's rows are set by confinements and ca_g_min, ca_g_max";
    let steady = "a table holds steady states in a straight tube, which do not depend on it";
    let refused = [
        ("confinement", capsule.confinement.is_some(), rows),
        ("ca", capsule.ca.is_some(), rows),
        ("ca_g", capsule.ca_g.is_some(), rows),
        ("critical", capsule.critical, steady),
        ("channel", capsule.channel.is_some(), steady),
        ("viscosity_ratio", capsule.viscosity_ratio.is_some(), steady),
    ];
    if let Some((name, _, why)) = refused.iter().find(|(_, given, _)| *given) {
        return Err(CapsimError::refused_setting(name, *why));
    }
    // The other channels' keys and t_max, refused as for the straight tube's steady state.
    capsule.passage_channel()?;
    let template = capsule.resolve()?;
    let plan = table.resolve(template.law.name())?;
    Ok((template, plan))
}

/// The table of `plan` for the capsule of `template` (its law, prestress, nodes and
/// resolution; its confinement and Ca replaced by each row's), stopped at `deadline`;
/// `progress` sees each steady state.
pub fn lut(
    template: &TubeSpec,
    plan: &LutPlan,
    deadline: Deadline,
    progress: &mut dyn FnMut(f64, &TubePoint),
) -> Result<LutOutcome, CapsimError> {
    let start = Instant::now();
    let options = NewtonOptions {
        deadline,
        ..NewtonOptions::default()
    };
    let tube_radius = TUBE_RADIUS_PER_HALF_WIDTH * plan.channel_width / 2.0;
    let mean_velocity = plan.flow_rate * 1e-9 / (PI * (tube_radius * 1e-6).powi(2));
    let (mut points, mut rows, mut stop) = (Vec::new(), Vec::new(), None);
    for &a in &plan.confinements {
        let (row, stopped) = match lut_row(template, plan, a, &options, progress) {
            Ok(done) => done,
            Err(e) if e.is_budget() => {
                stop = Some(e.to_string());
                break;
            }
            Err(e) => return Err(e),
        };
        let lab = |p: &TubePoint| laboratory(a, p, plan, tube_radius, mean_velocity);
        points.extend(row.iter().map(lab));
        rows.push(LutRow {
            confinement: a,
            points: row.len(),
            stopped,
        });
    }
    let record = record(
        template,
        plan,
        (tube_radius, mean_velocity),
        rows,
        stop,
        &points,
    );
    Ok(LutOutcome {
        record: LutRecord {
            time_seconds: start.elapsed().as_secs_f64(),
            ..record
        },
        points,
    })
}

/// The row a/R = `a`: the steady states at the plan's Ca_G
/// ([`TubeSpec::steady_at`]), and why the row stops short, if it does. Errors on bad input
/// and the time budget.
fn lut_row(
    template: &TubeSpec,
    plan: &LutPlan,
    a: f64,
    options: &NewtonOptions,
    progress: &mut dyn FnMut(f64, &TubePoint),
) -> Result<(Vec<TubePoint>, Option<String>), CapsimError> {
    let ca: Vec<f64> = plan.ca_g.iter().map(|g| g / CA_G_PER_CA).collect();
    let spec = TubeSpec {
        confinement: a,
        ..*template
    };
    spec.steady_at(&ca, options, &mut |p| progress(a, p))
}

/// The steady state `p` of the row a/R = `a` in the laboratory's units.
fn laboratory(a: f64, p: &TubePoint, plan: &LutPlan, radius: f64, velocity: f64) -> LutPoint {
    let surface_modulus = plan.viscosity * 1e-3 * velocity / p.ca;
    LutPoint {
        confinement: a,
        steady: *p,
        area_um: p.projected_area * PI * a * a * radius * radius,
        deform: p.deform,
        surface_modulus,
        emodulus: surface_modulus / (plan.shell_thickness * 1e-6) / 1e3,
    }
}

/// The record of the rows made (the time filled in by the caller).
fn record(
    template: &TubeSpec,
    plan: &LutPlan,
    (tube_radius, mean_velocity): (f64, f64),
    rows: Vec<LutRow>,
    stop: Option<String>,
    points: &[LutPoint],
) -> LutRecord {
    let short = rows.iter().filter(|r| r.stopped.is_some()).count();
    let empty = rows.iter().filter(|r| r.points == 0).count();
    let (status, reason) = match (&stop, empty, short) {
        (Some(why), _, _) => ("failed", format!("stopped before the last row: {why}")),
        (None, 0, 0) => ("steady", "every row reached its largest Ca_G".to_string()),
        (None, 0, n) => (
            "steady",
            format!(
                "{n} row(s) stop before the largest Ca_G, where the steady state is lost or \
                 the continuation failed (rows[].stopped); the table holds the points before"
            ),
        ),
        (None, n, _) => (
            "failed",
            format!("{n} row(s) have no steady state at the smallest Ca_G (rows[].stopped)"),
        ),
    };
    LutRecord {
        status,
        reason,
        plan: plan.clone(),
        tube_radius,
        mean_velocity,
        law: template.law.name(),
        prestress: template.prestress,
        nodes: template.nodes,
        modulus: modulus_note(plan.shell_thickness),
        rows,
        points: points.len(),
        time_seconds: 0.0,
    }
}

/// What the table's modulus column means.
pub fn modulus_note(thickness: f64) -> String {
    format!(
        "emodulus is the shell's Young's modulus E = E_s/h with h = {thickness} µm, E_s the \
         membrane's surface modulus (N/m) of a thin-shell capsule; not a bulk solid's modulus. \
         dclab rescales a table to other channels as E ∝ ηQ/W³, which does not hold for a \
         shell (E_s ∝ ηQ/W²): use this table at its own channel width, flow rate and viscosity"
    )
}
