//! # capsim-core — the engine under capsim's discretisations
//!
//! What the axisymmetric solver (`capsim`) and the spherical-harmonic solver (`capsim3d`)
//! share, with no discretisation in it: the membrane laws and their specification
//! ([`membrane`]), the polygon mesh of the pictures ([`mesh`]), Gauss–Legendre rules ([`quadrature`]), the wall-clock budget
//! ([`budget`]), the one error type ([`error`]), the one outcome enum with its exit status
//! ([`outcome`]), the RKC time step and the one adaptive integrator ([`rkc`]), the one damped Newton method
//! over a dense or Krylov linear solve ([`newton`]) and the resolution study's error-bar rule
//! ([`continuation`]), and the shape of a validation problem with its reference solution
//! ([`validation`]).
//!
//! Scales as in capsim: lengths by the radius d of the sphere of equal volume, tensions by the
//! surface modulus E_s (by γ for a drop). Layers: this crate imports no other capsim crate;
//! the discretisations import it, never the reverse.

#![warn(missing_docs)]

pub mod budget;
pub mod continuation;
pub mod error;
pub mod membrane;
pub mod mesh;
pub mod newton;
pub mod outcome;
pub mod quadrature;
pub mod rkc;
pub mod validation;

pub use error::CapsimError;
pub use outcome::Status;
