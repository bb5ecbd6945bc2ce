//! The record of a fit of the membrane modulus: fit.json, and the rows of fit.csv.

use super::provenance::Provenance;
use capsim::fit::law_parameter::ParameterFit;
use capsim_io::table::ReadColumn;
use serde::Serialize;

/// fit.json (and the dictionary of Python's `Fit.to_dict`).
#[derive(Debug, Clone, Serialize)]
pub struct FitRecord {
    /// The flow the data come from.
    pub flow: &'static str,
    /// It in words.
    pub flow_description: &'static str,
    /// The deformation measure of the data and of the model: taylor, d12 or circularity.
    pub measure: &'static str,
    /// It in words.
    pub measure_description: &'static str,
    /// The data file's columns as read: field, header, unit, factor (empty for arrays).
    pub columns: Vec<ReadColumn>,
    /// E_s, N/m.
    pub modulus: f64,
    /// The standard error of E_s, N/m.
    pub standard_error: f64,
    /// 95 % confidence interval, N/m.
    pub interval: [f64; 2],
    /// The shear modulus G_s = E_s/3, N/m.
    pub shear_modulus: f64,
    /// χ² of the residuals (weighted by the uncertainties when given).
    pub chi_square: f64,
    /// Points less fitted parameters.
    pub degrees_of_freedom: usize,
    /// Whether the uncertainties weighted the fit.
    pub weighted: bool,
    /// The largest Ω of the model's curve: Ω_c when it ends at a fold, else the ca_max asked.
    pub curve_ca_max: f64,
    /// The shear rate of `curve_ca_max` at the fitted modulus, 1/s.
    pub curve_shear_rate: f64,
    /// In a tube, the flow rate at the curve's end, m³/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curve_flow_rate: Option<f64>,
    /// Ω_c of the model when its curve ends at a fold (uniaxial), else null (the 3D curve
    /// stops at its ca_max with steady states beyond).
    pub ca_critical: Option<f64>,
    /// The shear rate at which Ω_c is reached, 1/s (null without a fold).
    pub critical_shear_rate: Option<f64>,
    /// The outer viscosity μ, Pa·s.
    pub viscosity: f64,
    /// The radius d, m.
    pub radius: f64,
    /// The Mooney parameter ψ', when fitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub psi: Option<ParameterRecord>,
    /// The Skalak parameter C, when fitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub skalak_c: Option<ParameterRecord>,
    /// The fitted prestress α of a tube fit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prestress: Option<ParameterRecord>,
    /// What the reader of the fit should know about its model (e.g. a compressed membrane).
    pub notes: Vec<String>,
    /// One row per measurement.
    pub points: Vec<FitRow>,
    /// The problem of the model (with the fitted law).
    pub problem: serde_json::Value,
    /// The continuation's settings.
    pub solver: serde_json::Value,
    /// Where the fit comes from.
    pub provenance: Provenance,
}

/// A fitted law parameter in fit.json.
#[derive(Debug, Clone, Serialize)]
pub struct ParameterRecord {
    /// The value.
    pub value: f64,
    /// Its standard error.
    pub standard_error: f64,
    /// Its 95 % confidence interval.
    pub interval: [f64; 2],
    /// True when the value is at a bound of the law's range.
    pub at_bound: bool,
    /// The correlation of its estimate with E_s's.
    pub correlation: f64,
}

impl From<&ParameterFit> for ParameterRecord {
    fn from(p: &ParameterFit) -> Self {
        ParameterRecord {
            value: p.value,
            standard_error: p.standard_error,
            correlation: p.correlation,
            interval: [p.interval.0, p.interval.1],
            at_bound: p.at_bound,
        }
    }
}

/// A row of fit.csv: a measurement, its capillary number at the fitted modulus, the model's D
/// there and the residual D − D_model.
#[derive(Debug, Clone, Serialize)]
pub struct FitRow {
    /// G, 1/s (in a tube, V/a: the mean velocity over the capsule's radius).
    pub shear_rate: f64,
    /// The measured D.
    pub deformation: f64,
    /// Its uncertainty, when given.
    pub uncertainty: Option<f64>,
    /// Ω = μGd/E_s at the fitted E_s.
    pub capillary_number: f64,
    /// The model's D at that Ω.
    pub model: f64,
    /// D − D_model.
    pub residual: f64,
    /// In a tube, the flow rate Q, m³/s (Q = πR²a·G).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow_rate: Option<f64>,
}

/// The solver block of a 3D fit's record: the curve's grid and each solved point.
#[derive(Debug, Clone, Serialize)]
pub struct Curve3dRecord {
    /// The curve's largest Ω.
    pub ca_max: f64,
    /// Its grid points above Ω = 0.
    pub grid_points: usize,
    /// Each point's Ω, measure and solver's reason.
    pub points: Vec<crate::workflow::curve3d::CurvePoint>,
    /// The time limit, s.
    pub max_seconds: f64,
}
