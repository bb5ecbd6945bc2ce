//! The solvers over the engine: the transient (an `Evolution` of the engine's integrator), the
//! steady shape (a `NewtonSystem` solved by Newton–Krylov), the fold of the steady branch and
//! its study in the degree p.

pub mod fold;
pub mod fold_study;
pub mod steady;
pub mod transient;
