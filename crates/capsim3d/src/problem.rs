//! The 3D problem as the user states it, resolved into a [`Capsule`]: one specification for
//! the command line, its TOML file and (later) Python.

use crate::capsule::{Capsule, ReferenceShape, Resolution};
use crate::error::Error3d;
use crate::flow::LinearFlow;
use capsim::problem::LawSpec;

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
    pub fn named(name: &str) -> Result<Self, Error3d> {
        match name {
            "shear" | "simple-shear" => Ok(FlowSpec::SimpleShear),
            "planar" | "planar-extension" => Ok(FlowSpec::PlanarExtension),
            "uniaxial" | "uniaxial-extension" => Ok(FlowSpec::UniaxialExtension),
            other => Err(Error3d::invalid(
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
    pub fn flow(&self) -> Result<LinearFlow, Error3d> {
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
    pub fn build(&self) -> Result<Capsule, Error3d> {
        if self.law == LawSpec::Drop {
            return Err(Error3d::invalid(
                "law",
                "drop",
                "a capsule law (neo-hookean, mooney, skalak): drops in 3D are a later stage",
            ));
        }
        let law = self.law.law().map_err(|e| Error3d::Law(e.to_string()))?;
        Capsule::new(
            self.shape,
            law,
            self.flow.flow()?,
            self.capillary_number,
            self.resolution,
        )
    }
}
