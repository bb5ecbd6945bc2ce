//! capsim's front door, the layer the faces (the command line, Python) and the report share.
//!
//! - [`keys`]: every user-facing key declared once, as a struct deriving clap's `Args` and
//!   serde's `Deserialize`: a flag, a key of the `--config` TOML file and a Python keyword
//!   argument come from the same field, and are refused alike (the range lives in the key's
//!   type, [`keys::range`]). Precedence: flag over file over default.
//! - [`workflow`]: the chains of solvers a command runs (transient → Newton → fold → study),
//!   written once.
//! - [`files`]: the result files of the workflows (CSV, SVG, JSON, VTK).
//! - [`records`]: the results as data (`Serialize`), written by the command line as JSON and
//!   handed to Python as dictionaries.
//!
//! The front door imports the engine (`capsim-core`) and the two discretisations (`capsim`,
//! `capsim3d`); nothing below imports it.

pub mod files;
pub mod keys;
pub mod records;
pub mod stub;
pub mod workflow;

pub use capsim_core::error::CapsimError;
