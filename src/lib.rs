//! # capsim
//!
//! Axisymmetric boundary-integral solver for capsules and drops freely suspended in a Stokes
//! elongational flow: the system of Li, Barthès-Biesel & Helmy (1988), *J. Fluid Mech.* 187,
//! 179–196, with spectral accuracy.
//!
//! Scales: lengths by d (radius of the sphere of equal volume), velocities by Gd, tensions by
//! the surface modulus E_s; the capillary number is Ω = μGd/E_s. The imposed flow is
//! `v∞ = (2x, −r)` (extension rate 2G along the axis x).
//!
//! Physics and numerics only; no I/O. Modules:
//! - [`shape`]: reference shapes (sphere, spheroid, slug, disk) and the paper's Table 3;
//! - [`membrane`]: constitutive laws (Mooney, neo-Hookean, Skalak, Laplace/drop);
//! - [`kernel`]: the ring Stokeslet with its logarithmic part; [`elliptic`]: K and E;
//! - [`spectral`], [`quadrature`], [`discretization`]: symmetric trigonometric interpolation on
//!   material labels and log-corrected Gauss panels;
//! - [`geometry`], [`load`]: curvatures, stretches, tensions and membrane load (3.6–3.11);
//! - [`single_layer`], [`model`]: the boundary velocity (3.2);
//! - [`transient`], [`redistribute`]: time integration to steady state or burst;
//! - [`exact`]: exact and asymptotic solutions used as truths by the tests;
//! - [`low_order`]: the paper's Simpson-rule single layer with its two singular treatments (Table 1).
#![warn(missing_docs)]

pub mod checks;
pub mod continuation;
pub mod discretization;
pub mod elliptic;
pub mod error;
pub mod exact;
pub mod flow;
pub mod geometry;
pub mod kernel;
pub mod load;
pub mod low_order;
pub mod membrane;
pub mod model;
pub mod quadrature;
pub mod redistribute;
pub mod shape;
pub mod single_layer;
pub mod spectral;
pub mod steady;
pub mod transient;

pub use error::CapsimError;
