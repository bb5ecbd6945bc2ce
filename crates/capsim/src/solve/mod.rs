//! Solvers. Generic numerics over closures ([`newton`], [`rkc`]) and their use on the capsule:
//! the transient from rest, Newton steady states, continuation of the steady branch, its
//! stability and fold with the mesh study, and the paper-style transient bounds.

pub mod bounds;
pub mod branch;
pub mod continuation;
pub mod critical;
pub mod equations;
pub mod fold;
pub mod fold_system;
pub mod jacobian;

pub mod stability;
pub mod steady;
pub mod transient;
pub mod workflow;
pub mod wrinkles;

pub use capsim_core::budget;
pub use capsim_core::newton;
pub use capsim_core::rkc::step as rkc;
