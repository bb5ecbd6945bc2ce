//! `capsim.fit`: the membrane modulus from measured deformations.

use crate::compute::{value_error, without_gil};
use capsim::fit::curve::SteadyCurve;
use capsim::fit::law_parameter::{FreeParameter, ParameterFit};
use capsim::fit::{Experiment, Measurement, ModulusFit};
use capsim::solve::budget::Deadline;
use capsim_front::keys::fit::FitKeys;
use capsim_front::keys::problem2d::ProblemKeywords;
use capsim_front::workflow::fit::{fit as fit_data, FitModel, FitPlan};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

/// The fitted membrane modulus (capsim.fit): modulus E_s (N/m), standard_error, interval (the
/// 95 % confidence interval), chi_square, degrees_of_freedom, weighted (whether the
/// uncertainties weighted the fit), ca_critical (Ω_c of the model, None without a fold and
/// for a tube),
/// curve_ca_max (the model curve's end) and, per point, numpy
/// arrays capillary_numbers, model (D of the fitted curve) and residuals (D − model).
/// `curve(shear_rates)` evaluates the fitted D(G) (NaN beyond the curve's end).
#[pyclass(module = "capsim", frozen)]
pub struct Fit {
    fit: ModulusFit,
    curve: SteadyCurve,
    experiment: Experiment,
    parameter: Option<(FreeParameter, ParameterFit)>,
    notes: Vec<String>,
    /// G per unit of `curve`'s argument: 1 (shear rates), 1/(πR²a) in a tube (flow rates).
    rate_per_input: f64,
    /// The record's Ω_c (none for a tube, whose curve stops where its continuation does).
    ca_critical: Option<f64>,
    /// A tube fit's prestress α, when fitted.
    prestress: Option<capsim_front::records::fit::ParameterRecord>,
}

#[pymethods]
impl Fit {
    /// The fitted parameter (fit_psi, fit_c, or a tube's fit_prestress): a dict with name
    /// (psi, skalak_c, prestress), value, standard_error, interval (95 %), at_bound and
    /// correlation (of its estimate with E_s's); None when only E_s was fitted.
    #[getter]
    fn parameter<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, pyo3::types::PyDict>>> {
        let (name, value, se, interval, at_bound, rho) = match (&self.parameter, &self.prestress) {
            (Some((free, p)), _) => (
                free.name(),
                p.value,
                p.standard_error,
                p.interval,
                p.at_bound,
                p.correlation,
            ),
            (None, Some(p)) => (
                "prestress",
                p.value,
                p.standard_error,
                (p.interval[0], p.interval[1]),
                p.at_bound,
                p.correlation,
            ),
            (None, None) => return Ok(None),
        };
        let d = pyo3::types::PyDict::new(py);
        d.set_item("name", name)?;
        d.set_item("value", value)?;
        d.set_item("standard_error", se)?;
        d.set_item("interval", interval)?;
        d.set_item("at_bound", at_bound)?;
        d.set_item("correlation", rho)?;
        Ok(Some(d))
    }
    /// E_s, N/m.
    #[getter]
    fn modulus(&self) -> f64 {
        self.fit.modulus
    }
    /// Standard error of E_s, N/m.
    #[getter]
    fn standard_error(&self) -> f64 {
        self.fit.standard_error
    }
    /// 95 % confidence interval of E_s, N/m.
    #[getter]
    fn interval(&self) -> (f64, f64) {
        self.fit.interval
    }
    /// χ² at the optimum.
    #[getter]
    fn chi_square(&self) -> f64 {
        self.fit.chi_square
    }
    /// n − 1.
    #[getter]
    fn degrees_of_freedom(&self) -> usize {
        self.fit.degrees_of_freedom
    }
    /// Whether the uncertainties weighted the fit.
    #[getter]
    fn weighted(&self) -> bool {
        self.fit.weighted
    }
    /// Ω_c of the model: above G = Ω_c E_s/(μd) the capsule has no steady state (a uniaxial
    /// fit's branch to its fold); None for a shear or planar fit, whose curve stops at ca_max.
    #[getter]
    fn ca_critical(&self) -> Option<f64> {
        self.ca_critical
    }
    /// What to know about the model (a compressed membrane in a shear or planar fit), as in
    /// fit.json's notes.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.notes.clone()
    }
    /// The largest Ω of the model's curve: Ω_c at a fold, else the ca_max asked.
    #[getter]
    fn curve_ca_max(&self) -> f64 {
        self.curve.ca_max()
    }
    /// Ω of each point at the fitted modulus.
    #[getter]
    fn capillary_numbers<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.fit.capillary_numbers.clone())
    }
    /// The model's D at each point.
    #[getter]
    fn model<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.fit.model.clone())
    }
    /// D − model at each point.
    #[getter]
    fn residuals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.fit.residuals.clone())
    }
    /// The fitted D at the shear rates G (1/s), in a tube fit at the flow rates Q (m³/s); NaN
    /// beyond the curve's end.
    fn curve<'py>(
        &self,
        py: Python<'py>,
        shear_rates: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let e = &self.experiment;
        let d: Vec<f64> = shear_rates
            .as_slice()?
            .iter()
            .map(|v| {
                let g = v * self.rate_per_input;
                let ca = e.viscosity * g * e.radius / self.fit.modulus;
                self.curve.deformation(ca).map_or(f64::NAN, |(d, _)| d)
            })
            .collect();
        Ok(PyArray1::from_vec(py, d))
    }
    fn __repr__(&self) -> String {
        format!(
            "capsim.Fit(modulus={:.6e}, interval=({:.6e}, {:.6e}))",
            self.fit.modulus, self.fit.interval.0, self.fit.interval.1
        )
    }
}

/// The membrane modulus E_s (N/m) fitted to measured deformations (as `capsim fit`):
/// ``capsim.fit(shear_rate, deformation, uncertainty=None, *, viscosity, radius, flow, measure, **problem)``
/// with shear_rate G in 1/s, deformation D, the standard uncertainty of D (optional: then the
/// fit is weighted by it), the outer viscosity μ in Pa·s, the radius d in m, the flow the data
/// come from (required: "uniaxial", the axisymmetric extension v∞ = G(2x, −r); "shear",
/// v∞ = (G y, 0, 0), or "planar", v∞ = G(x, −y, 0), through the 3D solver as `capsim fit
/// --flow`; "tube", the capsule on the axis of a round tube of radius tube_radius (m), the
/// data then given at flow_rate Q (m³/s) instead of shear_rate), the measure of D (required:
/// "taylor", "d12", "circularity" or "length" (L/2a), as `capsim fit --measure`), and the
/// problem's keywords (shape, aspect, law, psi, skalak_c, viscosity_ratio, nodes, prestress,
/// default nodes 24; for shear and planar law, psi, skalak_c, prestress, degree (default 12)
/// and ca_max, the model curve's largest Ω (default 0.125 in shear, 0.05 in planar); for a
/// tube law, psi, skalak_c, prestress (default 0.05), nodes on the whole meridian (default
/// 32) and ca_max, the curve's largest Ca = μV/E_s (default 0.03)). fit_psi=True (law
/// "mooney") or fit_c=True (law "skalak", C in [0, 10]) also fits the law's parameter
/// (uniaxial only); fit_prestress=True the prestress α in [0, 0.25] (tube only). A second
/// parameter the data cannot tell apart from E_s is refused (ValueError). Returns a Fit.
#[pyfunction]
#[pyo3(signature = (shear_rate=None, deformation=None, uncertainty=None, *, viscosity, radius,
    flow=None, measure=None, flow_rate=None, tube_radius=None, shape=None, aspect=None, semi_axes=None, law=None, psi=None, skalak_c=None,
    viscosity_ratio=None, nodes=None, prestress=None, degree=None, ca_max=None, max_seconds=None,
    fit_psi=false, fit_c=false, fit_prestress=false))]
#[allow(clippy::too_many_arguments)]
pub fn fit(
    py: Python<'_>,
    shear_rate: Option<Vec<f64>>,
    deformation: Option<Vec<f64>>,
    uncertainty: Option<Vec<f64>>,
    viscosity: f64,
    radius: f64,
    flow: Option<String>,
    measure: Option<String>,
    flow_rate: Option<Vec<f64>>,
    tube_radius: Option<f64>,
    shape: Option<String>,
    aspect: Option<f64>,
    semi_axes: Option<(f64, f64)>,
    law: Option<String>,
    psi: Option<f64>,
    skalak_c: Option<f64>,
    viscosity_ratio: Option<f64>,
    nodes: Option<i64>,
    prestress: Option<f64>,
    degree: Option<i64>,
    ca_max: Option<f64>,
    max_seconds: Option<f64>,
    fit_psi: bool,
    fit_c: bool,
    fit_prestress: bool,
) -> PyResult<Fit> {
    let what = fit_keys(flow, measure, tube_radius, (degree, ca_max), fit_prestress)?;
    let free = FreeParameter::from_switches(fit_psi, fit_c).map_err(value_error)?;
    let experiment = Experiment { viscosity, radius };
    let (rates, rate_per_input) = rates(&what, shear_rate, flow_rate, &experiment)?;
    let deformation =
        deformation.ok_or_else(|| PyValueError::new_err("invalid deformation: required"))?;
    let data = measurements(rates, deformation, uncertainty)?;
    let keywords = ProblemKeywords {
        shape,
        aspect,
        semi_axes: semi_axes.map(|(a, b)| [a, b]),
        law,
        psi,
        skalak_c,
        ca: None,
        lambda: viscosity_ratio,
        nodes: nodes_keyword(nodes)?,
        paper_qs_factor: false,
        prestress: prestress
            .map(|v| keyword::<capsim_front::keys::range::Prestress>("prestress", v))
            .transpose()?
            .map(|p| p.get()),
    };
    let seconds = capsim_front::keys::problem2d::max_seconds(max_seconds).map_err(value_error)?;
    let model = FitModel::resolve(&what, keywords, free, radius).map_err(value_error)?;
    let plan = FitPlan::new(
        (data, Vec::new()),
        (&what, model),
        experiment,
        (free, seconds),
    )
    .map_err(value_error)?;
    let deadline = Deadline::after_seconds(seconds).interruptible();
    let result = without_gil(py, || fit_data(&plan, deadline, &mut |_| {}))?;
    let fitted = result.map_err(|e| match e {
        capsim::CapsimError::Refused { .. } => value_error(e),
        other => PyRuntimeError::new_err(other.to_string()),
    })?;
    let (fit, curve, parameter) = (fitted.modulus, fitted.curve, fitted.parameter);
    Ok(Fit {
        fit,
        curve,
        experiment,
        parameter,
        prestress: fitted.record.prestress.clone(),
        ca_critical: fitted.record.ca_critical,
        notes: fitted.record.notes,
        rate_per_input,
    })
}

/// The fit's keys from the keywords, each checked by its key type.
fn fit_keys(
    flow: Option<String>,
    measure: Option<String>,
    tube_radius: Option<f64>,
    (degree, ca_max): (Option<i64>, Option<f64>),
    fit_prestress: bool,
) -> PyResult<capsim_front::keys::fit::FitData> {
    FitKeys {
        flow,
        measure,
        columns: None,
        tube_radius: tube_radius.map(|v| keyword("tube_radius", v)).transpose()?,
        fit_prestress,
        degree: degree.map(|v| keyword("degree", v)).transpose()?,
        ca_max: ca_max.map(|v| keyword("ca_max", v)).transpose()?,
    }
    .resolve()
    .map_err(value_error)
}

/// The rates G of the data: the shear rates, or in a tube the flow rates Q turned into V/a
/// (with G per unit Q); the other array refused.
fn rates(
    what: &capsim_front::keys::fit::FitData,
    shear_rate: Option<Vec<f64>>,
    flow_rate: Option<Vec<f64>>,
    e: &Experiment,
) -> PyResult<(Vec<f64>, f64)> {
    let refuse = |field: &str, why: &str| PyValueError::new_err(format!("invalid {field}: {why}"));
    match (what.tube, shear_rate, flow_rate) {
        (Some(t), None, Some(q)) => {
            let per = capsim::tube::curve::tube_rate(1.0, t.tube_radius, e.radius);
            Ok((q.iter().map(|v| v * per).collect(), per))
        }
        (Some(_), Some(_), _) => Err(refuse(
            "shear_rate",
            "a tube's data are given at flow_rate (m³/s)",
        )),
        (Some(_), None, None) => Err(refuse("flow_rate", "required with flow \"tube\" (m³/s)")),
        (None, _, Some(_)) => Err(refuse(
            "flow_rate",
            "flow \"tube\" only; the other flows' data are given at shear_rate (1/s)",
        )),
        (None, Some(g), None) => Ok((g, 1.0)),
        (None, None, None) => Err(refuse("shear_rate", "required (1/s)")),
    }
}

/// The measured points from the three arrays, of one length.
fn measurements(
    shear_rate: Vec<f64>,
    deformation: Vec<f64>,
    uncertainty: Option<Vec<f64>>,
) -> PyResult<Vec<Measurement>> {
    let n = shear_rate.len();
    if deformation.len() != n || uncertainty.as_ref().is_some_and(|u| u.len() != n) {
        return Err(PyValueError::new_err(format!(
            "invalid data: the rates, deformation and uncertainty need the same length ({n}, {}, {})",
            deformation.len(),
            uncertainty.as_ref().map_or(n, Vec::len)
        )));
    }
    Ok((0..n)
        .map(|i| Measurement {
            shear_rate: shear_rate[i],
            deformation: deformation[i],
            uncertainty: uncertainty.as_ref().map(|u| u[i]),
        })
        .collect())
}

/// A keyword's value checked by its key type's range (the flag's and the TOML key's message).
fn keyword<T: std::str::FromStr<Err = String>>(
    field: &str,
    value: impl std::fmt::Display,
) -> PyResult<T> {
    value
        .to_string()
        .parse()
        .map_err(|e| PyValueError::new_err(format!("invalid {field} = {value}: {e}")))
}

/// The `nodes` keyword as a count: a negative integer is refused as out of range (ValueError),
/// not as an overflow.
pub fn nodes_keyword(nodes: Option<i64>) -> PyResult<Option<usize>> {
    nodes
        .map(|n| {
            usize::try_from(n).map_err(|_| {
                crate::compute::value_error(capsim::CapsimError::invalid(
                    "nodes",
                    n,
                    format!(
                        "an integer in [{}, {}]",
                        capsim::problem::MIN_NODES,
                        capsim::problem::MAX_NODES
                    ),
                ))
            })
        })
        .transpose()
}
