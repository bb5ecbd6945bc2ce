//! Result files and the output directory: capsim-io's atomic output folder, CSV and JSON
//! ([`capsim_io::output`]).

pub use capsim_io::output::*;
