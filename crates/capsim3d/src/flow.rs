//! Imposed linear flows `u∞ = L·x` (units of Gd, G the flow's rate): simple shear, planar and
//! uniaxial extension, or any traceless velocity gradient L.

use crate::error::CapsimError;
use crate::geometry::vector::{mat_vec, Vec3};

/// A linear flow `u∞(x) = L·x` with `tr L = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearFlow {
    /// The velocity gradient `Lᵢⱼ = ∂u∞ᵢ/∂xⱼ`, row-major.
    pub gradient: [[f64; 3]; 3],
}

/// The accepted size of a velocity gradient's largest entry (units G): the capillary number
/// carries the flow's strength, the gradient its shape.
pub const GRADIENT_SCALE: std::ops::RangeInclusive<f64> = 1e-3..=1e3;

impl LinearFlow {
    /// Simple shear `u∞ = (y, 0, 0)` (rate γ̇ = G): flow along x, gradient along y,
    /// vorticity along −z; its strain has eigenvalues ±1/2 (axes at 45° in the x–y plane).
    pub fn simple_shear() -> Self {
        LinearFlow {
            gradient: [[0.0, 1.0, 0.0], [0.0; 3], [0.0; 3]],
        }
    }

    /// Planar extension `u∞ = (x, −y, 0)`.
    pub fn planar_extension() -> Self {
        LinearFlow {
            gradient: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0; 3]],
        }
    }

    /// Uniaxial extension along x, `u∞ = (2x, −y, −z)`: the axisymmetric solver's flow (3.1).
    pub fn uniaxial_extension() -> Self {
        LinearFlow {
            gradient: [[2.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
        }
    }

    /// Any velocity gradient: finite and traceless (incompressible) to 1e-12 of its size.
    pub fn from_gradient(gradient: [[f64; 3]; 3]) -> Result<Self, CapsimError> {
        let size = gradient
            .iter()
            .flatten()
            .map(|v| v.abs())
            .fold(0.0, f64::max);
        if !gradient.iter().flatten().all(|v| v.is_finite()) || size == 0.0 {
            return Err(CapsimError::invalid(
                "velocity_gradient",
                format!("{gradient:?}"),
                "nine finite numbers, not all zero",
            ));
        }
        if !GRADIENT_SCALE.contains(&size) {
            return Err(CapsimError::invalid(
                "velocity_gradient",
                format!("{gradient:?}"),
                format!(
                    "entries in units of the rate G, the largest |L_ij| in [{:e}, {:e}] (scale the capillary number instead)",
                    GRADIENT_SCALE.start(),
                    GRADIENT_SCALE.end()
                ),
            ));
        }
        let trace = gradient[0][0] + gradient[1][1] + gradient[2][2];
        if trace.abs() > 1e-12 * size {
            return Err(CapsimError::invalid(
                "velocity_gradient",
                format!("{gradient:?}"),
                "a traceless matrix (incompressible flow)",
            ));
        }
        Ok(LinearFlow { gradient })
    }

    /// `u∞(x) = L·x`.
    pub fn velocity(&self, x: Vec3) -> Vec3 {
        mat_vec(&self.gradient, x)
    }

    /// The rate of strain `E = (L + Lᵀ)/2`.
    pub fn strain_rate(&self) -> [[f64; 3]; 3] {
        let l = &self.gradient;
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| 0.5 * (l[i][j] + l[j][i])))
    }
}
