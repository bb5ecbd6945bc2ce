//! The keys of a fit that say what the data are (`capsim fit`'s flags and TOML keys, the
//! keywords of `capsim.fit`): the flow they come from, the deformation measure they use, and
//! the data file's columns mapped to the fit's fields.

use super::range::{Degree, Positive};
use crate::CapsimError;
use capsim::observables::DeformationMeasure;
use capsim_io::table::{Column, Quantity};
use clap::Args;
use serde::{Deserialize, Deserializer, Serialize};
use std::collections::BTreeMap;
use std::str::FromStr;

/// The columns of a measurement file: shear_rate (a rate), deformation, uncertainty (optional).
pub const MEASUREMENT_COLUMNS: [Column; 3] = [
    Column {
        field: "shear_rate",
        quantity: Quantity::Rate,
        required: true,
    },
    Column {
        field: "deformation",
        quantity: Quantity::Dimensionless,
        required: true,
    },
    Column {
        field: "uncertainty",
        quantity: Quantity::Dimensionless,
        required: false,
    },
];

/// The columns of a tube's measurement file: flow_rate (a volume rate), deformation,
/// uncertainty (optional).
pub const TUBE_COLUMNS: [Column; 3] = [
    Column {
        field: "flow_rate",
        quantity: Quantity::FlowRate,
        required: true,
    },
    MEASUREMENT_COLUMNS[1],
    MEASUREMENT_COLUMNS[2],
];

/// The data file's columns mapped to the fit's fields: `field=header,…` on the command line,
/// a table `[columns]` (or the same string) in a file.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ColumnMap(pub BTreeMap<String, String>);

impl FromStr for ColumnMap {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let mut map = BTreeMap::new();
        for pair in s.split(',').filter(|p| !p.trim().is_empty()) {
            let Some((field, header)) = pair.split_once('=') else {
                return Err(format!(
                    "expected field=header pairs separated by commas (fields shear_rate or \
                     flow_rate, deformation, uncertainty), found {pair:?}"
                ));
            };
            map.insert(field.trim().to_string(), header.trim().to_string());
        }
        Ok(ColumnMap(map))
    }
}

impl<'de> Deserialize<'de> for ColumnMap {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Form {
            Table(BTreeMap<String, String>),
            Text(String),
        }
        match Form::deserialize(d)? {
            Form::Table(map) => Ok(ColumnMap(map)),
            Form::Text(text) => text.parse().map_err(serde::de::Error::custom),
        }
    }
}

/// What the data are.
#[derive(Debug, Clone, Default, PartialEq, Args, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FitKeys {
    /// The flow the data come from (required): uniaxial, the axisymmetric extension
    /// v∞ = G(2x, −r) (the axisymmetric solver's branch to its fold); shear, simple shear
    /// v∞ = (G y, 0, 0) seen along the vorticity z (G = γ̇); planar, the planar extension
    /// v∞ = G(x, −y, 0) seen along z (both through the 3D solver, a sphere at λ = 1), G the
    /// shear_rate column; tube, the capsule on the axis of a round tube of radius
    /// --tube-radius, driven at the flow_rate column (the tube solver's steady states)
    #[arg(long)]
    pub flow: Option<String>,
    /// The deformation measure of the data (required): taylor ((L − B)/(L + B) of the
    /// profile), d12 (the ellipsoid of second moments), circularity (1 − 2√(πA)/P of the
    /// profile; in a tube, of the side view's convex silhouette, as deformability cytometry
    /// reports it) or length (L/2a, the length over the rest diameter)
    #[arg(long)]
    pub measure: Option<String>,
    /// The data file's columns for the fit's fields, field=header pairs separated by commas
    /// (fields shear_rate, or flow_rate with flow tube, deformation, uncertainty; default:
    /// the fields' own names), e.g. --columns "shear_rate=G [1/s],deformation=D"
    #[arg(long)]
    pub columns: Option<ColumnMap>,
    /// Tube fits (required there): the tube's radius R in metres; the confinement a/R is
    /// --radius over it, in (0, 1)
    #[arg(long, allow_hyphen_values = true)]
    pub tube_radius: Option<Positive>,
    /// Tube fits: also fit the prestress α in [0, 0.25] (prestress not given): a curve per α
    /// tried; refused when the data cannot tell E_s and α apart
    #[arg(long)]
    pub fit_prestress: bool,
    /// Shear and planar fits: the degree p of the 3D solver's spherical harmonics, 2–64
    /// (default 12)
    #[arg(long)]
    pub degree: Option<Degree>,
    /// Shear, planar and tube fits: the largest Ω = μGd/E_s of the model's curve, its steady
    /// states at 8 equal steps up to it (default 0.125 in shear, Ca_G = 0.375; 0.05 in planar
    /// extension: at the default degree 12 both converge at each point); in a tube the
    /// largest Ca = μV/E_s, 48 steady states up to it (default 0.03, Ca_G = 0.09)
    #[arg(long)]
    pub ca_max: Option<Positive>,
}

/// The flow of a fit's data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitFlow {
    /// The axisymmetric extension v∞ = G(2x, −r).
    Uniaxial,
    /// The Poiseuille flow of a round tube, the capsule on its axis.
    Tube,
    /// Simple shear v∞ = (G y, 0, 0).
    Shear,
    /// Planar extension v∞ = G(x, −y, 0).
    Planar,
}

impl FitFlow {
    /// The name, as the `flow` key spells it.
    pub fn name(self) -> &'static str {
        match self {
            FitFlow::Uniaxial => "uniaxial",
            FitFlow::Tube => "tube",
            FitFlow::Shear => "shear",
            FitFlow::Planar => "planar",
        }
    }

    /// The flow and its model in words.
    pub fn describe(self) -> &'static str {
        match self {
            FitFlow::Uniaxial => "the axisymmetric extension v∞ = G(2x, −r), G the shear rate; the axisymmetric solver's steady branch to its fold",
            FitFlow::Tube => "the pressure-driven flow of a round tube of radius R at the flow rate Q (mean velocity V = Q/πR²), the capsule on its axis, Ca = μV/E_s; the tube solver's steady states in the capsule's frame",
            FitFlow::Shear => "simple shear v∞ = (G y, 0, 0), G the shear rate, seen along the vorticity z; the 3D solver's steady tank-treading shapes",
            FitFlow::Planar => "planar extension v∞ = G(x, −y, 0), G the strain rate, seen along z; the 3D solver's steady shapes by Newton–Krylov",
        }
    }

    /// The default largest Ω (a tube's Ca) of a curve up to a limit.
    fn default_ca_max(self) -> f64 {
        match self {
            FitFlow::Planar => 0.05,
            FitFlow::Tube => DEFAULT_TUBE_CA_MAX,
            _ => 0.125,
        }
    }
}

/// The default largest Ca = μV/E_s of a tube fit's curve (Ca_G = 0.09, below the loss of the
/// steady state at a/R = 0.9).
pub const DEFAULT_TUBE_CA_MAX: f64 = 0.03;

/// A tube fit's keys: the tube's radius (m) and the curve's largest Ca.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeFit {
    /// R, m.
    pub tube_radius: f64,
    /// The curve's largest Ca = μV/E_s.
    pub ca_max: f64,
    /// Whether the prestress α is fitted too.
    pub fit_prestress: bool,
}

/// The range of the prestress α searched by a tube fit.
pub const PRESTRESS_FIT_RANGE: (f64, f64) = (0.0, 0.25);

/// The resolved keys.
#[derive(Debug, Clone, PartialEq)]
pub struct FitData {
    /// The flow of the data.
    pub flow: FitFlow,
    /// The measure of the data.
    pub measure: DeformationMeasure,
    /// The columns' mapping (empty: the fields' own names).
    pub columns: BTreeMap<String, String>,
    /// Shear and planar: the 3D solver's degree p and the curve's largest Ω.
    pub model3d: Option<(usize, f64)>,
    /// Tube: the tube's radius and the curve's largest Ca.
    pub tube: Option<TubeFit>,
}

impl FitData {
    /// The data file's columns: flow_rate in a tube, shear_rate elsewhere.
    pub fn columns_wanted(&self) -> &'static [Column] {
        match self.flow {
            FitFlow::Tube => &TUBE_COLUMNS,
            _ => &MEASUREMENT_COLUMNS,
        }
    }
}

/// The flow's values and what they model.
pub const FLOWS: &str = "uniaxial (the axisymmetric extension v∞ = G(2x, −r)), shear (v∞ = (G y, 0, 0)), planar (v∞ = G(x, −y, 0)) or tube (a round tube's Poiseuille flow)";

impl FitKeys {
    /// The keys checked: a flow and a measure given and known, the 3D keys only with a 3D
    /// flow.
    pub fn resolve(&self) -> Result<FitData, CapsimError> {
        let flow = match self.flow.as_deref() {
            None => {
                return Err(CapsimError::refused_setting(
                    "flow",
                    format!("required: the flow the data come from, {FLOWS}"),
                ))
            }
            Some("uniaxial") => FitFlow::Uniaxial,
            Some("shear") => FitFlow::Shear,
            Some("planar") => FitFlow::Planar,
            Some("tube") => FitFlow::Tube,
            Some(other) => return Err(CapsimError::invalid("flow", other, FLOWS)),
        };
        let measures = "taylor, d12, circularity or length";
        let measure = match self.measure.as_deref() {
            None => {
                return Err(CapsimError::refused_setting(
                    "measure",
                    format!("required: the deformation measure of the data, {measures}"),
                ))
            }
            Some("taylor") => DeformationMeasure::Taylor,
            Some("d12") => DeformationMeasure::Ellipsoid,
            Some("circularity") => DeformationMeasure::Circularity,
            Some("length") => DeformationMeasure::Length,
            Some(other) => return Err(CapsimError::invalid("measure", other, measures)),
        };
        if flow == FitFlow::Tube && measure == DeformationMeasure::Ellipsoid {
            return Err(CapsimError::refused(
                "measure",
                "d12",
                "a tube's data are measured by length, taylor or circularity",
            ));
        }
        Ok(FitData {
            flow,
            measure,
            columns: self.columns.clone().unwrap_or_default().0,
            model3d: self.model3d(flow)?,
            tube: self.tube(flow)?,
        })
    }

    /// A tube fit's keys (the tube's radius required); the tube's radius refused elsewhere.
    fn tube(&self, flow: FitFlow) -> Result<Option<TubeFit>, CapsimError> {
        match (flow, self.tube_radius) {
            (FitFlow::Tube, Some(r)) => Ok(Some(TubeFit {
                tube_radius: r.get(),
                ca_max: self.ca_max.map_or(DEFAULT_TUBE_CA_MAX, |c| c.get()),
                fit_prestress: self.fit_prestress,
            })),
            (FitFlow::Tube, None) => Err(CapsimError::refused_setting(
                "tube_radius",
                "required with flow tube: the tube's radius R in metres (a/R = radius/R)",
            )),
            (_, Some(r)) => Err(CapsimError::refused(
                "tube_radius",
                r.get(),
                "flow tube only (the other flows have no wall)",
            )),
            (_, None) if self.fit_prestress => Err(CapsimError::refused(
                "fit_prestress",
                "true",
                "flow tube only (not yet for the free capsule's flows)",
            )),
            (_, None) => Ok(None),
        }
    }

    /// The 3D solver's degree and the curve's largest Ω (shear, planar); the degree refused
    /// with uniaxial and tube, the largest Ω with uniaxial.
    fn model3d(&self, flow: FitFlow) -> Result<Option<(usize, f64)>, CapsimError> {
        if flow == FitFlow::Tube {
            return match self.degree {
                Some(d) => Err(CapsimError::refused(
                    "degree",
                    d.get(),
                    "flow shear or planar (the 3D solver's curve); a tube fit's resolution is nodes",
                )),
                None => Ok(None),
            };
        }
        if flow != FitFlow::Uniaxial {
            let degree = self
                .degree
                .map_or(super::model3d::DEFAULT_DEGREE, |d| d.get());
            let ca_max = self.ca_max.map_or(flow.default_ca_max(), |c| c.get());
            return Ok(Some((degree, ca_max)));
        }
        let why = "flow shear or planar (the 3D solver's curve); a uniaxial fit traces the axisymmetric branch to its fold, its resolution set by nodes";
        match (self.degree, self.ca_max) {
            (Some(d), _) => Err(CapsimError::refused("degree", d.get(), why)),
            (None, Some(c)) => Err(CapsimError::refused("ca_max", c.get(), why)),
            (None, None) => Ok(None),
        }
    }
}
