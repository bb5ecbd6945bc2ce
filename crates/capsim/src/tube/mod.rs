//! Particles on the axis of a channel: a tube, a constriction, a pore, a wall profile
//! ([`crate::geometry::channel`]), driven by a pressure-driven flow of imposed rate.
//!
//! The boundary integral runs over the wall (Gauss–Legendre panels, [`crate::bim::panels`]),
//! the two end sections where the flow is Poiseuille's ([`outer`]) and the particle; the
//! unknowns are the tractions, the inlet pressure and the particle's velocity (`system.rs`).
//! [`rigid`] solves a rigid spheroid.

pub mod capsule;
pub mod continuation;
pub mod critical;
pub mod curve;
pub mod empty;
pub mod loss;
pub mod mesh;
pub mod observe;
pub mod outer;
pub mod passage;
pub mod rigid;
pub mod spec;
pub mod steady;
pub(crate) mod system;
pub mod transient;
pub mod viscosity;

use crate::CapsimError;

/// The resolution of a channel problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeResolution {
    /// Gauss points per panel (wall and particle; default 16, accepted 4..=32).
    pub order: usize,
    /// Largest wall panel, far from the particle (default 2, units of R).
    pub wall_panel: f64,
    /// Wall panel beside the particle (default 0.5, units of R; the panels grow from it by
    /// half the distance beyond the particle's extent plus one R).
    pub near_panel: f64,
    /// Wall panel over the channel's feature, the throat or the pore (default 0.25, units of R).
    pub feature_panel: f64,
    /// Panels on the particle's meridian (default 8).
    pub particle_panels: usize,
}

impl Default for TubeResolution {
    fn default() -> Self {
        TubeResolution {
            order: 16,
            wall_panel: 2.0,
            near_panel: 0.5,
            feature_panel: 0.25,
            particle_panels: 8,
        }
    }
}

impl TubeResolution {
    /// Checks every field, naming the first one out of range.
    pub fn validate(&self) -> Result<(), CapsimError> {
        if !(4..=32).contains(&self.order) {
            return Err(CapsimError::invalid(
                "order",
                self.order,
                "an integer in [4, 32]",
            ));
        }
        for (name, v) in [
            ("wall_panel", self.wall_panel),
            ("near_panel", self.near_panel),
        ] {
            if !(v > 1e-4 && v <= 10.0) {
                return Err(CapsimError::invalid(
                    name,
                    v,
                    "a length in (1e-4, 10] (units of R)",
                ));
            }
        }
        if !(2..=512).contains(&self.particle_panels) {
            return Err(CapsimError::invalid(
                "particle_panels",
                self.particle_panels,
                "an integer in [2, 512]",
            ));
        }
        Ok(())
    }

    /// The wall panel length at x, for a particle over `[x_a, x_b]` in a channel whose feature
    /// spans `feature`: the near panel beside the particle, growing by half the distance beyond
    /// its extent plus one R up to the wall panel, and no longer than the feature panel over
    /// the feature.
    pub fn panel_size(&self, x: f64, (xa, xb): (f64, f64), feature: (f64, f64)) -> f64 {
        let beyond = (xa - 1.0 - x).max(x - xb - 1.0).max(0.0);
        let size = (self.near_panel + 0.5 * beyond).min(self.wall_panel);
        if feature.0 < feature.1 && (feature.0..=feature.1).contains(&x) {
            size.min(self.feature_panel)
        } else {
            size
        }
    }
}
