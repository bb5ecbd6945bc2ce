//! The 3D problem as the user states it, resolved into a [`Capsule`]: one specification for
//! the command line, its TOML file and Python ([`Keywords3d`]: the same names, the same
//! checks, the same messages).

use crate::capsule::{Capsule, Clustering, ReferenceShape, Resolution};
use crate::error::CapsimError;
use crate::flow::LinearFlow;
use crate::vector::Vec3;
use capsim_core::membrane::LawSpec;

/// The imposed flow by name or gradient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlowSpec {
    /// `u∞ = (y, 0, 0)`.
    SimpleShear,
    /// `u∞ = (x, −y, 0)`.
    PlanarExtension,
    /// `u∞ = (2x, −y, −z)`.
    UniaxialExtension,
    /// `u∞ = L·x`, L traceless.
    Gradient([[f64; 3]; 3]),
}

impl FlowSpec {
    /// The flow named `shear`, `planar` or `uniaxial`.
    pub fn named(name: &str) -> Result<Self, CapsimError> {
        match name {
            "shear" | "simple-shear" => Ok(FlowSpec::SimpleShear),
            "planar" | "planar-extension" => Ok(FlowSpec::PlanarExtension),
            "uniaxial" | "uniaxial-extension" => Ok(FlowSpec::UniaxialExtension),
            other => Err(CapsimError::invalid(
                "flow",
                other,
                "one of shear, planar, uniaxial (or a velocity_gradient)",
            )),
        }
    }

    /// The name in the outputs.
    pub fn name(&self) -> &'static str {
        match self {
            FlowSpec::SimpleShear => "shear",
            FlowSpec::PlanarExtension => "planar",
            FlowSpec::UniaxialExtension => "uniaxial",
            FlowSpec::Gradient(_) => "gradient",
        }
    }

    /// The flow.
    pub fn flow(&self) -> Result<LinearFlow, CapsimError> {
        Ok(match *self {
            FlowSpec::SimpleShear => LinearFlow::simple_shear(),
            FlowSpec::PlanarExtension => LinearFlow::planar_extension(),
            FlowSpec::UniaxialExtension => LinearFlow::uniaxial_extension(),
            FlowSpec::Gradient(g) => LinearFlow::from_gradient(g)?,
        })
    }
}

/// A capsule problem in 3D.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem3d {
    /// The membrane law (a drop is refused: a later stage).
    pub law: LawSpec,
    /// The reference shape.
    pub shape: ReferenceShape,
    /// The imposed flow.
    pub flow: FlowSpec,
    /// Ω = μGd/E_s (3D papers' `Ca_G = μγ̇a/G_s = 3Ω`, E_s = 3G_s).
    pub capillary_number: f64,
    /// The discretisation.
    pub resolution: Resolution,
}

impl Problem3d {
    /// The capsule, every field checked.
    pub fn build(&self) -> Result<Capsule, CapsimError> {
        if self.law == LawSpec::Drop {
            return Err(CapsimError::invalid(
                "law",
                "drop",
                "a capsule law (neo-hookean, mooney, skalak): drops in 3D are a later stage",
            ));
        }
        let law = self.law.law()?;
        Capsule::new(
            self.shape,
            law,
            self.flow.flow()?,
            self.capillary_number,
            self.resolution,
        )
    }
}

impl Problem3d {
    /// True when the flow has no vorticity (a symmetric gradient): the membrane can be at rest,
    /// so steady shapes and folds are defined (`steady`, `fold`).
    pub fn is_extensional(&self) -> Result<bool, CapsimError> {
        let g = self.flow.flow()?.gradient;
        let vorticity = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (g[i][j] - g[j][i]).abs())
            .fold(0.0, f64::max);
        Ok(vorticity <= 1e-12)
    }
}

/// The problem's keywords, each optional (the defaults: simple shear, Ca_G = 0.3, neo-Hookean,
/// a sphere, p = 12), as `capsim run3d`'s flags and TOML keys and `capsim.Problem3d`'s
/// arguments. A keyword that does not belong with the others is refused, not ignored.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Keywords3d {
    pub flow: Option<String>,
    /// Nine numbers, row by row.
    pub velocity_gradient: Option<Vec<f64>>,
    /// Ω = μGd/E_s.
    pub ca: Option<f64>,
    /// Ca_G = μγ̇a/G_s = 3Ω.
    pub ca_g: Option<f64>,
    pub law: Option<String>,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    /// "sphere" or "spheroid".
    pub shape: Option<String>,
    pub aspect: Option<f64>,
    pub axis: Option<Vec<f64>>,
    pub degree: Option<usize>,
    pub dealiasing_degree: Option<usize>,
    pub quadrature_degree: Option<usize>,
    pub label_clustering: Option<f64>,
    pub label_axis: Option<Vec<f64>>,
    pub label_plane_clustering: Option<f64>,
    pub label_plane_normal: Option<Vec<f64>>,
}

/// Default Ca_G = μγ̇a/G_s.
pub const DEFAULT_CA_G: f64 = 0.3;

/// Default spherical-harmonic degree p.
pub const DEFAULT_DEGREE: usize = 12;

fn three(field: &'static str, v: &[f64]) -> Result<[f64; 3], CapsimError> {
    match v {
        [a, b, c] => Ok([*a, *b, *c]),
        _ => Err(CapsimError::invalid(
            field,
            format!("{v:?}"),
            "three numbers x,y,z",
        )),
    }
}

/// A label clustering from its strength and axis keywords (the axis `default` when not
/// given); an axis without its strength is refused.
fn clustering(
    (strength_field, strength): (&'static str, Option<f64>),
    (axis_field, axis): (&'static str, Option<&[f64]>),
    default: Vec3,
) -> Result<Option<Clustering>, CapsimError> {
    match (strength, axis) {
        (Some(alpha), axis) => {
            let axis = axis.map_or(Ok(default), |v| three(axis_field, v))?;
            Ok(Some(Clustering { axis, alpha }))
        }
        (None, Some(axis)) => Err(CapsimError::invalid(
            axis_field,
            format!("{axis:?}"),
            format!("{strength_field} too (the axis is its)"),
        )),
        (None, None) => Ok(None),
    }
}

impl Keywords3d {
    fn flow_spec(&self) -> Result<FlowSpec, CapsimError> {
        match (&self.velocity_gradient, &self.flow) {
            (Some(_), Some(name)) => Err(CapsimError::invalid(
                "velocity_gradient",
                "(given)",
                format!("either a flow or a velocity_gradient, not both (flow = {name})"),
            )),
            (Some(g), None) if g.len() == 9 => Ok(FlowSpec::Gradient([
                [g[0], g[1], g[2]],
                [g[3], g[4], g[5]],
                [g[6], g[7], g[8]],
            ])),
            (Some(g), None) => Err(CapsimError::invalid(
                "velocity_gradient",
                format!("{g:?}"),
                "nine numbers, row by row",
            )),
            (None, name) => FlowSpec::named(name.as_deref().unwrap_or("shear")),
        }
    }

    fn capillary_number(&self) -> Result<f64, CapsimError> {
        match (self.ca, self.ca_g) {
            (Some(_), Some(g)) => Err(CapsimError::invalid(
                "ca_g",
                g,
                "either ca (Ω = μGd/E_s) or ca_g (= 3Ω), not both",
            )),
            (Some(ca), None) => Ok(ca),
            (None, Some(g)) => Ok(g / 3.0),
            (None, None) => Ok(DEFAULT_CA_G / 3.0),
        }
    }

    fn reference_shape(&self) -> Result<ReferenceShape, CapsimError> {
        match self.shape.as_deref().unwrap_or("sphere") {
            "sphere" => {
                if let Some(a) = self.aspect {
                    return Err(CapsimError::invalid(
                        "aspect",
                        a,
                        "no aspect for shape sphere (give shape = spheroid)",
                    ));
                }
                if let Some(axis) = &self.axis {
                    return Err(CapsimError::invalid(
                        "axis",
                        format!("{axis:?}"),
                        "no axis for shape sphere (give shape = spheroid)",
                    ));
                }
                Ok(ReferenceShape::Sphere)
            }
            "spheroid" => {
                let axis = three("axis", self.axis.as_deref().unwrap_or(&[1.0, 0.0, 0.0]))?;
                let aspect = self.aspect.ok_or_else(|| {
                    CapsimError::invalid("aspect", "(missing)", "the spheroid's a/b in [0.1, 10]")
                })?;
                Ok(ReferenceShape::Spheroid { aspect, axis })
            }
            other => Err(CapsimError::invalid("shape", other, "sphere or spheroid")),
        }
    }

    fn resolution(&self) -> Result<Resolution, CapsimError> {
        let mut resolution = Resolution::new(self.degree.unwrap_or(DEFAULT_DEGREE));
        if let Some(d) = self.dealiasing_degree {
            resolution.dealiasing_degree = d;
        }
        if let Some(q) = self.quadrature_degree {
            resolution.quadrature_degree = q;
        }
        resolution.clustering = clustering(
            ("label_clustering", self.label_clustering),
            ("label_axis", self.label_axis.as_deref()),
            [1.0, 0.0, 0.0],
        )?;
        resolution.plane_clustering = clustering(
            ("label_plane_clustering", self.label_plane_clustering),
            ("label_plane_normal", self.label_plane_normal.as_deref()),
            [0.0, 1.0, 0.0],
        )?;
        Ok(resolution)
    }

    /// The problem (its capsule is checked by [`Problem3d::build`]).
    pub fn resolve(&self) -> Result<Problem3d, CapsimError> {
        let law = capsim_core::membrane::law_spec(self.law.as_deref(), self.psi, self.skalak_c)?;
        Ok(Problem3d {
            law,
            shape: self.reference_shape()?,
            flow: self.flow_spec()?,
            capillary_number: self.capillary_number()?,
            resolution: self.resolution()?,
        })
    }
}
