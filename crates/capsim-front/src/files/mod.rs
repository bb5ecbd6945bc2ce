//! The result files of the workflows (CSV with its `#` header, SVG plots, JSON, VTK), written
//! into capsim-io's atomic output folder, the same for the command line and Python.

pub mod fit;
pub mod lut;
pub mod passage;
pub mod run2d;
pub mod sweep;
pub mod tube;
