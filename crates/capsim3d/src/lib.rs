//! # capsim3d — a capsule in any linear Stokes flow, in three dimensions
//!
//! The integral equation of Li, Barthès-Biesel & Helmy (1988, eq. 3.2) without the axisymmetry:
//! for λ = 1 the velocity of the membrane is
//! `v(x) = v∞(x) + (1/(8πΩ)) ∫ G(x, y)·q(y) dA(y)`, `G = I/r + r r/r³`, with the load q
//! exerted by the membrane on the fluids (capsim's SPEC §3–4: lengths by the radius d of the
//! sphere of equal volume, velocities by Gd, tensions by E_s).
//!
//! The surface is a map of the unit sphere, `X(θ, φ)`, expanded in real spherical harmonics of
//! degree ≤ p ([`sht`]); the labels (θ, φ) are the material points of the reference sphere.

pub mod capsule;
pub mod error;
pub mod flow;
pub mod mechanics;
pub mod mesh;
pub mod observables;
pub mod problem;
pub mod sht;
pub mod single_layer;
pub mod surface;
pub mod transient;
pub mod vector;
