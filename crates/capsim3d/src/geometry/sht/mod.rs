//! Real spherical harmonics of degree ≤ p: the grid, the normalised Legendre functions, the
//! transform and its spectral derivatives.

mod grid;
mod legendre;
mod transform;

pub use grid::Grid;
pub use legendre::{
    fill_normalized_legendre, legendre_theta_derivatives, normalized_legendre, triangle_index,
    triangle_len,
};
pub use transform::{Coefficients, GridDerivatives, SphericalTransform};
