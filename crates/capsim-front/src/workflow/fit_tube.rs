//! The fit of the membrane modulus to data from capsules in a round tube: the capsule of the
//! keys at the confinement a/R of the experiment (its radius over the tube's), the curve of
//! the data's measure over Ca = μV/E_s from the tube solver's steady states
//! ([`TubeSpec::steady_curve`]), the fit of E_s by it, its record. Each measured flow rate Q
//! enters as the rate V/a ([`capsim::tube::curve::tube_rate`]), so that the fit's
//! Ω = μ(V/a)a/E_s is the tube's Ca.

use super::fit::{fit_record, FitPlan, Fitted};
use crate::keys::fit::FitFlow;
use crate::keys::fit::PRESTRESS_FIT_RANGE;
use crate::keys::problem2d::{law_spec, ProblemKeywords};
use crate::keys::tube::{CA_G_PER_CA, DEFAULT_TUBE_NODES, DEFAULT_TUBE_PRESTRESS};
use crate::records::fit::ParameterRecord;
use crate::CapsimError;
use capsim::fit::curve::CurveEnd;
use capsim::fit::law_parameter::{fit_modulus_and_parameter, FreeParameter, ParameterFit};
use capsim::fit::{fit_modulus, ModulusFit};
use capsim::tube::curve::TubeCurve;
use capsim::tube::curve::TUBE_CURVE_POINTS;
use capsim::tube::spec::TubeSpec;
use capsim::tube::TubeResolution;
use capsim_core::budget::Deadline;
use capsim_core::newton::NewtonOptions;
use serde::Serialize;

/// The capsule of a tube fit at confinement a/R from `keywords`: its law and prestress
/// (default [`DEFAULT_TUBE_PRESTRESS`], as `capsim tube`; refused when the fit finds it,
/// `fit_prestress`), its nodes on the whole meridian (default [`DEFAULT_TUBE_NODES`]); the
/// keys without meaning in a tube refused.
pub fn tube_model(
    keywords: &ProblemKeywords,
    (free, fit_prestress): (Option<FreeParameter>, bool),
    confinement: f64,
) -> Result<TubeSpec, CapsimError> {
    let refuse = |field: &str, value: String, what: &str| {
        CapsimError::refused(field, value, format!("a tube fit's capsule: {what}"))
    };
    if let Some(free) = free {
        return Err(refuse(
            free.switch(),
            "true".into(),
            "it fits E_s alone; give the law's parameter",
        ));
    }
    if let (true, Some(alpha)) = (fit_prestress, keywords.prestress) {
        return Err(CapsimError::refused(
            "prestress",
            alpha,
            "the fit finds it (drop it or fit_prestress)",
        ));
    }
    if !(confinement > 0.0 && confinement < 1.0) {
        return Err(CapsimError::invalid(
            "radius",
            format!("{confinement} of the tube's radius"),
            "a capsule narrower than the tube: a/R = radius/tube_radius in (0, 1)",
        ));
    }
    let shape = keywords.shape.as_deref().unwrap_or("sphere");
    if shape != "sphere" || keywords.aspect.is_some() || keywords.semi_axes.is_some() {
        return Err(refuse(
            "shape",
            shape.into(),
            "a sphere at rest, without aspect or semi_axes",
        ));
    }
    if let Some(l) = keywords.lambda.filter(|&l| l != 1.0) {
        return Err(refuse(
            "viscosity_ratio",
            l.to_string(),
            "its steady shape does not depend on λ (the membrane is at rest in its frame); leave it at 1",
        ));
    }
    if keywords.paper_qs_factor {
        return Err(refuse(
            "paper_qs_factor",
            "true".into(),
            "the paper's misprint is a free capsule's study",
        ));
    }
    let spec = TubeSpec {
        confinement,
        law: law_spec(keywords.law.as_deref(), keywords.psi, keywords.skalak_c)?,
        prestress: keywords.prestress.unwrap_or(DEFAULT_TUBE_PRESTRESS),
        ca: 1e-3,
        nodes: keywords.nodes.unwrap_or(DEFAULT_TUBE_NODES),
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    spec.validate()?;
    Ok(spec)
}

/// The problem of a tube fit in its record.
#[derive(Debug, Clone, Serialize)]
pub struct TubeFitProblem {
    /// The channel: a straight tube.
    pub channel: &'static str,
    /// The tube's radius R, m.
    pub tube_radius: f64,
    /// a/R.
    pub confinement: f64,
    pub law: &'static str,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    /// The inflation ratio α.
    pub prestress: f64,
    /// Material points on the whole meridian.
    pub nodes: usize,
}

/// The solver of a tube fit in its record.
#[derive(Debug, Clone, Serialize)]
pub struct TubeFitSolver {
    /// The curve's largest Ca = μV/E_s, and Ca_G = 3 Ca.
    pub ca_max: f64,
    pub ca_g_max: f64,
    /// Steady states behind the curve, and those reached.
    pub grid_points: usize,
    pub points_reached: usize,
    /// Why the states stop before ca_max, if they do.
    pub stopped: Option<String>,
    pub max_seconds: f64,
}

/// The fit of `plan`'s tube data by the curve of `spec` up to `ca_max`, stopping at
/// `deadline`; `progress` sees a line per steady state of the curve.
pub fn fit_tube(
    plan: &FitPlan,
    (spec, ca_max, tube_radius): (&TubeSpec, f64, f64),
    deadline: Deadline,
    progress: &mut dyn FnMut(String),
) -> Result<Fitted, CapsimError> {
    let options = NewtonOptions {
        deadline,
        ..NewtonOptions::default()
    };
    let fit_prestress = plan.fits_prestress();
    let (curve, modulus, prestress) = if fit_prestress {
        fit_with_prestress(plan, (spec, ca_max), &options, progress)?
    } else {
        let curve = tube_curve(plan, (spec, ca_max), &options, progress)?;
        let modulus = fit_modulus(&curve.curve, plan.data(), plan.experiment())?;
        (curve, modulus, None)
    };
    let spec = &TubeSpec {
        prestress: prestress.as_ref().map_or(spec.prestress, |p| p.value),
        ..*spec
    };
    let problem = TubeFitProblem {
        channel: "tube",
        tube_radius,
        confinement: spec.confinement,
        law: spec.law.name(),
        psi: spec.law.psi(),
        skalak_c: spec.law.skalak_c(),
        prestress: spec.prestress,
        nodes: spec.nodes,
    };
    let solver = TubeFitSolver {
        ca_max,
        ca_g_max: CA_G_PER_CA * ca_max,
        grid_points: TUBE_CURVE_POINTS,
        points_reached: curve.points.len(),
        stopped: curve.stopped.clone(),
        max_seconds: plan.max_seconds(),
    };
    let mut record = fit_record(plan, &curve.curve, &modulus, &None);
    record.prestress = prestress.as_ref().map(ParameterRecord::from);
    record.problem = serde_json::to_value(problem).unwrap_or_default();
    record.solver = serde_json::to_value(solver).unwrap_or_default();
    record.notes = tube_notes(&curve.points, curve.stopped.as_deref());
    let flow_rate = std::f64::consts::PI * tube_radius * tube_radius * plan.experiment().radius;
    for row in &mut record.points {
        row.flow_rate = Some(row.shear_rate * flow_rate);
    }
    record.curve_flow_rate = Some(record.curve_shear_rate * flow_rate);
    // Where the states stop short the curve ends there for the fit, but that is where the
    // continuation stopped, not a located loss of the steady state (`capsim tube --critical`):
    // the notes say why, and no critical Ca is recorded.
    record.ca_critical = None;
    record.critical_shear_rate = None;
    debug_assert_eq!(plan.flow(), FitFlow::Tube);
    Ok(Fitted {
        curve: curve.curve,
        modulus,
        parameter: None,
        record,
    })
}

/// The curve of `spec` up to `ca_max` in the plan's measure, ending at a fold where its
/// steady states stop short (data beyond are then refused, not clipped); `progress` sees a
/// line per steady state.
fn tube_curve(
    plan: &FitPlan,
    (spec, ca_max): (&TubeSpec, f64),
    options: &NewtonOptions,
    progress: &mut dyn FnMut(String),
) -> Result<TubeCurve, CapsimError> {
    let mut curve = spec.steady_curve(plan.measure(), ca_max, options, &mut |p| {
        progress(format!(
            "  model (α = {}): Ca = {:.5} (Ca_G = {:.5}), L/2a = {:.6}, deform = {:.6}",
            spec.prestress,
            p.ca,
            CA_G_PER_CA * p.ca,
            p.length,
            p.deform
        ))
    })?;
    if curve.stopped.is_some() {
        curve.curve = curve.curve.with_end(CurveEnd::Fold);
    }
    Ok(curve)
}

/// E_s with the prestress α over [`PRESTRESS_FIT_RANGE`]: the profile χ² over α, a curve per
/// α ([`fit_modulus_and_parameter`], which refuses data that cannot tell the two apart); the
/// curve at the best α, the modulus and α's fit.
fn fit_with_prestress(
    plan: &FitPlan,
    (spec, ca_max): (&TubeSpec, f64),
    options: &NewtonOptions,
    progress: &mut dyn FnMut(String),
) -> Result<(TubeCurve, ModulusFit, Option<ParameterFit>), CapsimError> {
    let progress = std::cell::RefCell::new(progress);
    let curve_at = |alpha: f64| {
        let at = TubeSpec {
            prestress: alpha,
            ..*spec
        };
        let mut lines = Vec::new();
        let curve = tube_curve(plan, (&at, ca_max), options, &mut |l| lines.push(l));
        let end = curve.as_ref().map_or("no curve".to_string(), |c| {
            format!(
                "{} steady states to Ca = {:.5}",
                c.points.len(),
                c.curve.ca_max()
            )
        });
        (*progress.borrow_mut())(format!("  model: α = {alpha:.5}, {end}"));
        curve.map(|c| c.curve)
    };
    let (modulus, alpha) = fit_modulus_and_parameter(
        &curve_at,
        ("α", "fit_prestress", PRESTRESS_FIT_RANGE),
        plan.data(),
        plan.experiment(),
    )?;
    let at = TubeSpec {
        prestress: alpha.value,
        ..*spec
    };
    let curve = tube_curve(plan, (&at, ca_max), options, &mut |_| {})?;
    Ok((curve, modulus, Some(alpha)))
}

/// The notes of a tube fit: where the curve stopped, where its states are compressed.
fn tube_notes(points: &[capsim::tube::spec::TubePoint], stopped: Option<&str>) -> Vec<String> {
    let mut notes = Vec::new();
    if let Some(why) = stopped {
        let last = points.last().map_or(0.0, |p| p.ca);
        notes.push(format!(
            "the model's steady states stop at Ca = {last:.5} (no data beyond are fitted): {why}"
        ));
    }
    if let Some(p) = points.iter().find(|p| p.min_tensions[1] < 0.0) {
        notes.push(format!(
            "from Ca = {:.5} the model's parallels are compressed (azimuthal tension {:.2e} E_s): an axisymmetric model cannot show the wrinkles a real membrane forms there",
            p.ca, p.min_tensions[1]
        ));
    }
    notes
}
