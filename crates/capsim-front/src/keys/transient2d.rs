//! The keys of the axisymmetric transient (`capsim run`'s flags and TOML keys), resolved into
//! `capsim::solve::transient::TransientOptions`.

use super::range::{Positive, Stretch};
use crate::CapsimError;
use capsim::solve::transient::TransientOptions;
use clap::Args;
use serde::{Deserialize, Serialize};

/// The transient's keys, each optional.
#[derive(Debug, Clone, Default, PartialEq, Args, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Transient2dKeys {
    /// Final time, in units of 1/G.
    #[arg(long, allow_hyphen_values = true)]
    pub t_max: Option<Positive>,
    /// Steady when the max surface speed (units Gd) falls below this.
    #[arg(long, allow_hyphen_values = true)]
    pub tol: Option<Positive>,
    /// Burst when max λ_s (capsule) or a/A (drop) exceeds this.
    #[arg(long, allow_hyphen_values = true)]
    pub burst_stretch: Option<Stretch>,
    /// run: the spectral filter of the positions, auto (from N = 64 on), off, or a cut in
    /// (0, 1) (the fraction of the modes kept whole).
    #[arg(long)]
    pub spectral_filter: Option<String>,
}

impl Transient2dKeys {
    /// The transient's options (each default when absent).
    pub fn options(&self) -> Result<TransientOptions, CapsimError> {
        crate::keys::problem2d::transient_options(
            self.t_max.map(|v| v.get()),
            self.tol.map(|v| v.get()),
            self.burst_stretch.map(|v| v.get()),
            self.spectral_filter.as_deref(),
        )
    }

    /// Refuses the transient's keys in `command`, which has no transient: a setting is used or
    /// refused, never recorded unused.
    pub fn refuse(&self, command: &str) -> Result<(), CapsimError> {
        let given = [
            ("tol", self.tol.map(|v| v.get())),
            ("t_max", self.t_max.map(|v| v.get())),
            ("burst_stretch", self.burst_stretch.map(|v| v.get())),
        ];
        if let Some((field, v)) = given.iter().find_map(|(f, v)| v.map(|v| (f, v))) {
            return Err(CapsimError::refused(
                field,
                format!("{v:e}"),
                format!("{command} takes no {field} (a setting of run's transient)"),
            ));
        }
        match &self.spectral_filter {
            Some(filter) => Err(CapsimError::refused(
                "spectral_filter",
                filter,
                format!("{command} has no transient to filter"),
            )),
            None => Ok(()),
        }
    }
}
