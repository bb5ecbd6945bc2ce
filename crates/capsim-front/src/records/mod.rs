//! The results as data (`Serialize`): one record per workflow, written by the command line as
//! JSON and handed to Python as dictionaries.

pub mod critical;
pub mod provenance;
pub mod run2d;
pub mod run3d;
