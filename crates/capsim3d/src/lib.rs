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
//!
//! The pipeline, in the same rooms as the axisymmetric crate: [`geometry`] ([`sht`]: grid,
//! Legendre functions, transform; [`surface`]: fundamental forms, normal, curvatures, area,
//! volume; [`mesh`]: the display mesh) → [`mechanics`] (stretches, tensions from
//! `capsim::membrane`, load q = ∇_s·τ) → [`bim`] ([`single_layer`]: singular quadrature by
//! rotation) → [`capsule`] (v = u∞ + (1/Ω)·single layer, with [`flow`]) → [`solve`]
//! ([`transient`]: RKC to a steady or tank-treading shape; [`steady`], [`fold`],
//! [`fold_study`]) → [`observables`] (D₁₂, θ, the tank-treading tracer). [`problem`] is the
//! specification.
//!
//! ```
//! use capsim_core::membrane::Mooney;
//! use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
//! use capsim3d::flow::LinearFlow;
//!
//! // A neo-Hookean sphere in simple shear at Ω = 0.05 (Ca_G = μγ̇a/G_s = 0.15), degree 4.
//! let law = Box::new(Mooney::new(0.0).unwrap());
//! let capsule = Problem::new(ReferenceShape::Sphere, law, LinearFlow::simple_shear(), 0.05, Resolution::new(4)).unwrap();
//! let v = capsule.velocity(capsule.reference());
//! // At rest the membrane carries no load: the material points move with the imposed flow.
//! let x = capsule.transform().synthesise_many(&capsule.reference().position);
//! assert!((v.velocity[7][0] - x[7][1]).abs() < 1e-14);
//! ```

pub mod bim;
pub mod capsule;
pub mod error;
pub mod flow;
pub mod geometry;

pub mod mechanics;
pub mod observables;
pub mod problem;
pub mod solve;
pub mod validation;

// The modules at their former paths (`capsim3d::transient`, `capsim3d::sht`, …).
pub use bim::single_layer;
pub use geometry::{mesh, sht, surface, vector};
pub use solve::{fold, fold_study, steady, transient};
