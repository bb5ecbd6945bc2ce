//! Solvers. Generic numerics over closures ([`newton`], [`rkc`]) and their use on the capsule:
//! the transient from rest, Newton steady states, continuation of the steady branch, its
//! stability and fold with the mesh study, and the paper-style transient bounds.

pub mod bounds;
pub mod budget;
pub mod continuation;
pub mod fold;
pub mod fold_system;
pub mod jacobian;
pub mod newton;
pub mod rkc;
pub mod stability;
pub mod steady;
pub mod transient;
pub mod wrinkles;
