//! The fit of the membrane modulus E_s (and optionally ψ' or C) to measured deformations
//! D(G): the measurements read, the model's steady curve computed once (the axisymmetric
//! branch for uniaxial extension, the 3D solver's curve for shear and planar extension), the
//! fit, its record.

use super::curve3d::{curve3d, CURVE_POINTS};
use super::fit_tube::tube_model;
use crate::keys::fit::{FitData, FitFlow};
use crate::keys::problem2d::{law_spec, prepare_free, ProblemKeywords, DEFAULT_CA};
use crate::records::critical::problem_record;
use crate::records::fit::{Curve3dRecord, FitRecord, FitRow, ParameterRecord};
use crate::records::provenance::Provenance;
use crate::records::run3d::Problem3dRecord;
use crate::records::solver_record;
use crate::CapsimError;
use capsim::fit::curve::{CurveEnd, SteadyCurve};
use capsim::fit::law_parameter::{fit_measurements, FreeParameter, ParameterFit};
use capsim::fit::{fit_modulus, Experiment, Measurement, ModulusFit};
use capsim::observables::DeformationMeasure;
use capsim::problem::ProblemSpec;
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::ContinuationOptions;
use capsim::tube::curve::tube_rate;
use capsim::tube::spec::TubeSpec;
use capsim3d::capsule::{ReferenceShape, Resolution};
use capsim3d::problem::{FlowSpec, ProblemSpec as Spec3d};
use capsim_io::table::{read_table, ReadColumn};
use std::path::Path;

/// Default resolution of the model's branch.
pub const FIT_NODES: usize = 24;

/// Reads the measurements from the table at `path` ([`capsim_io::table`]: the columns
/// shear_rate in a rate's unit (flow_rate in a volume rate's with flow tube), deformation,
/// optionally uncertainty, found by their names or by the keys' `columns`, a field → header
/// mapping); returns them with the columns as read. A tube's flow rates Q become the rates
/// V/a ([`tube_rate`]) of the capsule of `experiment`.
pub fn read_measurements(
    path: &Path,
    what: &FitData,
    experiment: &Experiment,
) -> Result<(Vec<Measurement>, Vec<ReadColumn>), CapsimError> {
    let table = read_table(path, what.columns_wanted(), &what.columns)?;
    let column = |field| table.values(field).unwrap_or(&[]);
    let rates: Vec<f64> = match what.tube {
        Some(t) => column("flow_rate")
            .iter()
            .map(|&q| tube_rate(q, t.tube_radius, experiment.radius))
            .collect(),
        None => column("shear_rate").to_vec(),
    };
    let points = measurements(&rates, column("deformation"), table.values("uncertainty"));
    Ok((points, table.columns))
}

/// The measurements of the rates G, deformations and optional uncertainties (same lengths).
pub fn measurements(g: &[f64], d: &[f64], u: Option<&[f64]>) -> Vec<Measurement> {
    (0..g.len().min(d.len()))
        .map(|i| Measurement {
            shear_rate: g[i],
            deformation: d[i],
            uncertainty: u.map(|u| u[i]),
        })
        .collect()
}

/// The model of a fit: the axisymmetric branch of a problem, or the 3D solver's curve.
#[derive(Debug, Clone)]
pub enum FitModel {
    /// Uniaxial extension: the axisymmetric branch of this problem to its fold.
    Axisymmetric(ProblemSpec),
    /// A round tube: the tube solver's curve of this capsule up to `ca_max` (Ca = μV/E_s).
    Tube {
        /// The capsule in the tube (its Ca unused).
        spec: TubeSpec,
        /// The curve's largest Ca.
        ca_max: f64,
        /// The tube's radius R, m.
        tube_radius: f64,
    },
    /// Shear or planar extension: the 3D solver's curve of this problem up to `ca_max`.
    ThreeD {
        /// The problem (its Ω unused).
        spec: Spec3d,
        /// The curve's largest Ω.
        ca_max: f64,
    },
}

/// A fit, checked: the data, the experiment, the model's problem and the free parameter.
pub struct FitPlan {
    data: Vec<Measurement>,
    flow: FitFlow,
    measure: DeformationMeasure,
    /// The data file's columns as read (none for data given as arrays).
    columns: Vec<ReadColumn>,
    experiment: Experiment,
    model: FitModel,
    free: Option<FreeParameter>,
    fit_prestress: bool,
    max_seconds: f64,
}

impl FitModel {
    /// The model's problem from `keywords` for the flow of `what` (its Ω refused by the
    /// caller: each point's follows from its shear rate; with `free`, the law's parameter left
    /// to the fit), for the capsule of radius `radius` (m; a tube's confinement).
    pub fn resolve(
        what: &FitData,
        mut keywords: ProblemKeywords,
        free: Option<FreeParameter>,
        radius: f64,
    ) -> Result<FitModel, CapsimError> {
        if let Some(tube) = what.tube {
            return Ok(FitModel::Tube {
                spec: tube_model(
                    &keywords,
                    (free, tube.fit_prestress),
                    radius / tube.tube_radius,
                )?,
                ca_max: tube.ca_max,
                tube_radius: tube.tube_radius,
            });
        }
        Ok(match what.model3d {
            None => {
                if let Some(free) = free {
                    prepare_free(free, &mut keywords)?;
                }
                FitModel::Axisymmetric(keywords.resolve(FIT_NODES)?)
            }
            Some((degree, ca_max)) => FitModel::ThreeD {
                spec: model3d(&keywords, what.flow, free, degree)?,
                ca_max,
            },
        })
    }
}

impl FitPlan {
    /// Checks the data (read from `columns`, in the measure of `what`) for the `model`.
    pub fn new(
        (data, columns): (Vec<Measurement>, Vec<ReadColumn>),
        (what, model): (&FitData, FitModel),
        experiment: Experiment,
        (free, max_seconds): (Option<FreeParameter>, f64),
    ) -> Result<FitPlan, CapsimError> {
        capsim::fit::check(&data, &experiment)?;
        capsim::fit::check_measure(&data, what.measure)?;
        Ok(FitPlan {
            data,
            flow: what.flow,
            measure: what.measure,
            columns,
            experiment,
            model,
            free,
            fit_prestress: what.tube.is_some_and(|t| t.fit_prestress),
            max_seconds,
        })
    }

    /// The experiment.
    pub fn experiment(&self) -> &Experiment {
        &self.experiment
    }

    /// The measurements.
    pub fn data(&self) -> &[Measurement] {
        &self.data
    }

    /// The measure of the data.
    pub fn measure(&self) -> DeformationMeasure {
        self.measure
    }

    /// The flow of the data.
    pub fn flow(&self) -> FitFlow {
        self.flow
    }

    /// Whether a tube fit finds the prestress too.
    pub fn fits_prestress(&self) -> bool {
        matches!(&self.model, FitModel::Tube { .. }) && self.fit_prestress
    }

    /// The time limit, seconds.
    pub fn max_seconds(&self) -> f64 {
        self.max_seconds
    }
}

/// The 3D problem of a shear or planar fit: the sphere at λ = 1 with the keywords' law, at
/// degree `degree`; the axisymmetric keys without meaning there, and a free law parameter,
/// refused.
fn model3d(
    keywords: &ProblemKeywords,
    flow: FitFlow,
    free: Option<FreeParameter>,
    degree: usize,
) -> Result<Spec3d, CapsimError> {
    let name = flow.name();
    let refuse = |field: &str, value: String, what: &str| {
        CapsimError::refused(
            field,
            value,
            format!("a {name} fit's model is the 3D solver's sphere at λ = 1: {what}"),
        )
    };
    if let Some(free) = free {
        return Err(refuse(free.switch(), "true".into(), "it fits E_s alone (each value of the law's parameter would need its own 3D curve); give the parameter"));
    }
    if let Some(n) = keywords.nodes {
        return Err(refuse("nodes", n.to_string(), "its resolution is degree"));
    }
    if let Some(l) = keywords.lambda.filter(|&l| l != 1.0) {
        return Err(refuse(
            "viscosity_ratio",
            l.to_string(),
            "viscosity_ratio 1 only",
        ));
    }
    let shape = keywords.shape.as_deref().unwrap_or("sphere");
    if shape != "sphere" || keywords.aspect.is_some() || keywords.semi_axes.is_some() {
        return Err(refuse(
            "shape",
            shape.into(),
            "shape sphere, without aspect or semi_axes",
        ));
    }
    if keywords.paper_qs_factor {
        return Err(refuse(
            "paper_qs_factor",
            "true".into(),
            "the paper's misprint is an axisymmetric study",
        ));
    }
    let law = law_spec(keywords.law.as_deref(), keywords.psi, keywords.skalak_c)?;
    if law == capsim::problem::LawSpec::Drop {
        return Err(refuse(
            "law",
            "drop".into(),
            "a capsule's law (neo-hookean, mooney, skalak)",
        ));
    }
    Ok(Spec3d {
        law,
        shape: ReferenceShape::Sphere,
        flow: FlowSpec::named(name)?,
        capillary_number: keywords.ca.unwrap_or(DEFAULT_CA),
        resolution: Resolution::new(degree),
        prestress: keywords.prestress.unwrap_or(0.0),
    })
}

/// A fit's results: the model's branch, the fitted modulus and parameter, the record.
pub struct Fitted {
    /// The model's steady branch D(Ω) (of the fitted law).
    pub curve: SteadyCurve,
    /// E_s with its error bar.
    pub modulus: ModulusFit,
    /// The fitted law parameter, with which it is.
    pub parameter: Option<(FreeParameter, ParameterFit)>,
    /// fit.json.
    pub record: FitRecord,
}

/// The fit of `plan`, stopping at `deadline`; `progress` sees a line per point of a 3D curve.
pub fn fit(
    plan: &FitPlan,
    deadline: Deadline,
    progress: &mut dyn FnMut(String),
) -> Result<Fitted, CapsimError> {
    match &plan.model {
        FitModel::Axisymmetric(spec) => fit_axisymmetric(plan, spec, deadline),
        FitModel::ThreeD { spec, ca_max } => fit_3d(plan, (spec, *ca_max), deadline, progress),
        FitModel::Tube {
            spec,
            ca_max,
            tube_radius,
        } => super::fit_tube::fit_tube(plan, (spec, *ca_max, *tube_radius), deadline, progress),
    }
}

/// The fit by the axisymmetric branch of `spec`.
fn fit_axisymmetric(
    plan: &FitPlan,
    spec: &ProblemSpec,
    deadline: Deadline,
) -> Result<Fitted, CapsimError> {
    let (data, experiment) = (&plan.data, &plan.experiment);
    let opts = ContinuationOptions::bounded(0.5, deadline);
    let result = fit_measurements(spec, (plan.free, plan.measure), data, experiment, &opts)?;
    let (curve, modulus) = (result.curve, result.modulus);
    let parameter = plan.free.zip(result.parameter);
    let spec = match &parameter {
        Some((free, p)) => ProblemSpec {
            law: free.law(p.value),
            ..spec.clone()
        },
        None => spec.clone(),
    };
    let record = FitRecord {
        solver: solver_record(&opts, plan.max_seconds),
        problem: problem_record(&spec),
        ..fit_record(plan, &curve, &modulus, &parameter)
    };
    Ok(Fitted {
        curve,
        modulus,
        parameter,
        record,
    })
}

/// The fit by the 3D solver's curve of `spec` up to `ca_max`.
fn fit_3d(
    plan: &FitPlan,
    (spec, ca_max): (&Spec3d, f64),
    deadline: Deadline,
    progress: &mut dyn FnMut(String),
) -> Result<Fitted, CapsimError> {
    let model = curve3d(
        spec,
        plan.measure,
        (CURVE_POINTS, ca_max),
        deadline,
        &mut |p| {
            progress(format!(
                "  model: Ω = {:.5}, {} = {:.6} ({})",
                p.ca,
                plan.measure.name(),
                p.deformation,
                p.reason
            ))
        },
    )?;
    let modulus = fit_modulus(&model.curve, &plan.data, &plan.experiment)?;
    let mut problem = serde_json::to_value(Problem3dRecord::of(spec, spec.flow.flow()?.gradient))
        .unwrap_or_default();
    if let Some(map) = problem.as_object_mut() {
        map.remove("ca");
    }
    let solver = Curve3dRecord {
        ca_max,
        grid_points: CURVE_POINTS,
        points: model.points.clone(),
        max_seconds: plan.max_seconds,
    };
    let notes = model.notes();
    let record = FitRecord {
        solver: serde_json::to_value(solver).unwrap_or_default(),
        problem,
        notes,
        ..fit_record(plan, &model.curve, &modulus, &None)
    };
    Ok(Fitted {
        curve: model.curve,
        modulus,
        parameter: None,
        record,
    })
}

/// The record of a fit of the plan's data by `curve` (its problem and solver left to the
/// caller).
pub(crate) fn fit_record(
    plan: &FitPlan,
    curve: &SteadyCurve,
    fitted: &ModulusFit,
    parameter: &Option<(FreeParameter, ParameterFit)>,
) -> FitRecord {
    let (data, e) = (&plan.data, &plan.experiment);
    let of = |which| {
        parameter
            .as_ref()
            .filter(|(free, _)| *free == which)
            .map(|(_, p)| ParameterRecord::from(p))
    };
    let rate = |ca: f64| ca * fitted.modulus / (e.viscosity * e.radius);
    let critical = (curve.end() == CurveEnd::Fold).then(|| curve.ca_max());
    FitRecord {
        flow: plan.flow.name(),
        flow_description: plan.flow.describe(),
        measure: plan.measure.name(),
        measure_description: plan.measure.describe(),
        columns: plan.columns.clone(),
        modulus: fitted.modulus,
        standard_error: fitted.standard_error,
        interval: [fitted.interval.0, fitted.interval.1],
        shear_modulus: fitted.modulus / 3.0,
        chi_square: fitted.chi_square,
        degrees_of_freedom: fitted.degrees_of_freedom,
        weighted: fitted.weighted,
        curve_ca_max: curve.ca_max(),
        curve_shear_rate: rate(curve.ca_max()),
        curve_flow_rate: None,
        ca_critical: critical,
        critical_shear_rate: critical.map(rate),
        viscosity: e.viscosity,
        radius: e.radius,
        psi: of(FreeParameter::Psi),
        skalak_c: of(FreeParameter::SkalakC),
        prestress: None,
        notes: Vec::new(),
        points: fit_rows(data, fitted),
        problem: serde_json::Value::Null,
        solver: serde_json::Value::Null,
        provenance: Provenance::current(),
    }
}

/// One row of fit.csv per measurement.
fn fit_rows(data: &[Measurement], fitted: &ModulusFit) -> Vec<FitRow> {
    data.iter()
        .enumerate()
        .map(|(i, m)| FitRow {
            shear_rate: m.shear_rate,
            deformation: m.deformation,
            uncertainty: m.uncertainty,
            capillary_number: fitted.capillary_numbers[i],
            model: fitted.model[i],
            residual: fitted.residuals[i],
            flow_rate: None,
        })
        .collect()
}
