//! A command's own keys beside the model's: the output folder, the largest Ω of a
//! continuation, the switch to continuation and the bracketing by transients. Each a flag and
//! a key of the `--config` file, declared once.

use super::range::{Folder, Positive};
use crate::CapsimError;
use clap::Args;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The output folder (a flag and a key of the file).
#[derive(Debug, Args, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutKey {
    /// Output directory.
    #[arg(long)]
    pub out: Option<Folder>,
}

impl OutKey {
    /// The output directory, `default` when not given.
    pub fn dir(&self, default: &str) -> PathBuf {
        self.out
            .as_ref()
            .map_or_else(|| default.into(), |o| o.path().to_path_buf())
    }
}

/// The largest Ω of a continuation (sweep --continuation, critical).
#[derive(Debug, Args, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CaMaxKey {
    /// Largest Ω searched by continuation or for a fold, in (0.002, 1e3].
    #[arg(long, allow_hyphen_values = true)]
    pub ca_max: Option<Positive>,
}

impl CaMaxKey {
    /// The value, checked ([`super::problem2d::ca_max`]).
    pub fn get(&self) -> Result<Option<f64>, CapsimError> {
        super::problem2d::ca_max(self.ca_max.map(|c| c.get()))
    }
}

/// `sweep --continuation`.
#[derive(Debug, Args, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContinuationKey {
    /// Trace the whole branch by pseudo-arclength continuation instead of a list.
    #[arg(long)]
    pub continuation: bool,
}

/// `critical --bounds`.
#[derive(Debug, Args, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundsKey {
    /// Also bracket Ω_c by transient runs at this spacing in Ω (the paper's procedure).
    #[arg(long, allow_hyphen_values = true)]
    pub bounds: Option<Positive>,
}
