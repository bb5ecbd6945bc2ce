//! The workflows: the chains of solvers a command runs, written once for the command line and
//! Python.

pub mod critical;
pub mod curve3d;
pub mod fit;
pub mod fit_tube;
pub mod lut;
pub mod passage;
pub mod run3d;
pub mod steady2d;
pub mod store;
pub mod sweep;
pub mod tube;
