//! Where a result comes from: capsim's version and commit, the command line and the machine,
//! recorded in every summary, table and report.

use serde::{Deserialize, Serialize};

/// The provenance of a result file.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Provenance {
    /// capsim's version (Cargo package version).
    pub capsim_version: String,
    /// The git commit of the build (`-dirty` with uncommitted changes, `unknown` outside git).
    pub commit: String,
    /// The command line, one argument per element.
    pub command_line: Vec<String>,
    /// Operating system and architecture, e.g. `linux x86_64`.
    pub platform: String,
    /// Worker threads of the parallel loops (`RAYON_NUM_THREADS` or the cores).
    pub threads: usize,
    /// Start time, seconds since 1970-01-01 UTC.
    pub started_unix_seconds: u64,
    /// The face that made the result when it is not the command line (`python`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interface: Option<String>,
}

impl Provenance {
    /// The provenance of this process.
    pub fn current() -> Self {
        Provenance {
            capsim_version: env!("CARGO_PKG_VERSION").into(),
            commit: env!("CAPSIM_COMMIT").into(),
            command_line: std::env::args_os()
                .map(|a| a.to_string_lossy().into_owned())
                .collect(),
            platform: format!("{} {}", std::env::consts::OS, std::env::consts::ARCH),
            threads: rayon::current_num_threads(),
            started_unix_seconds: std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs())
                .unwrap_or(0),
            interface: None,
        }
    }

    /// The provenance of this process, made through `interface` (e.g. `python`).
    pub fn through(interface: &str) -> Self {
        Provenance {
            interface: Some(interface.into()),
            ..Provenance::current()
        }
    }

    /// `capsim VERSION (commit C): ARGS` on one line, for CSV comments and reports.
    pub fn one_line(&self) -> String {
        format!(
            "capsim {} (commit {}) on {} with {} threads: {}",
            self.capsim_version,
            self.commit,
            self.platform,
            self.threads,
            self.command_line.join(" ")
        )
    }
}
