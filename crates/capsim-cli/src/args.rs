//! Flags and the TOML configuration file (same keys; flags override the file).

use super::InputError;
use capsim::keywords::ProblemKeywords;
use capsim::problem::ProblemSpec;
use capsim::solve::transient::TransientOptions;
use clap::{Args, Parser, Subcommand};
use serde::Deserialize;
use std::path::PathBuf;

/// Axisymmetric boundary-integral solver for capsules and drops in elongational Stokes flow.
#[derive(Debug, Parser)]
#[command(name = "capsim", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Transient run from the reference shape to a steady state or burst
    /// (default: neo-Hookean sphere, Ω = 0.05, λ = 1; files in out/run/).
    #[command(allow_negative_numbers = true)]
    Run(Box<RunArgs>),
    /// A capsule in 3D in simple shear, planar or uniaxial extension, or any linear flow
    /// (spherical harmonics of degree p; default neo-Hookean sphere in shear at Ca_G = 0.3,
    /// p = 12; files in out/run3d/).
    #[command(name = "run3d", allow_negative_numbers = true)]
    Run3d(Box<crate::run3d::Run3dArgs>),
    /// Steady shape by Newton's method (same flags and files as run; residuals.csv for history).
    #[command(allow_negative_numbers = true)]
    Steady(Box<RunArgs>),
    /// Steady branch over a list or range of Ω, or the whole branch by continuation.
    #[command(allow_negative_numbers = true)]
    Sweep(Box<SweepArgs>),
    /// The membrane modulus E_s fitted to measured deformations D(G), with a 95 % interval
    /// (fit.json, fit.csv, fit.svg, residuals.svg in out/fit).
    #[command(allow_negative_numbers = true)]
    Fit(Box<FitArgs>),
    /// The sweep of a job array's shards (`sweep --shard K/N`), written as the unsharded sweep
    /// would be.
    Merge(MergeArgs),
    /// Critical capillary number Ω_c (the fold of the steady branch) with a mesh study.
    #[command(allow_negative_numbers = true)]
    Critical(Box<CriticalArgs>),
    /// The paper's Table 3 computed (A/B, K_s, A, B) beside the printed values.
    Shapes(ShapesArgs),
    /// The paper's Tables 1–3 and Figures 2–13 recomputed, with its claims checked, as a
    /// report (report.md, report.html, SVG figures, CSV tables; default out/reproduce).
    Reproduce(ReproduceArgs),
    /// The validation checks (problems with known answers) as a table: check, truth, value,
    /// error, tolerance.
    Validate(ValidateArgs),
}

fn positive(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err("expected a finite number > 0".into()),
    }
}

fn non_negative(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err("expected a finite number ≥ 0".into()),
    }
}

fn unit_interval(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err("expected a number in [0, 1]".into()),
    }
}

fn node_count(s: &str) -> Result<usize, String> {
    use capsim::problem::{MAX_NODES, MIN_NODES};
    match s.trim().parse::<usize>() {
        Ok(n) if (MIN_NODES..=MAX_NODES).contains(&n) => Ok(n),
        _ => Err(format!("expected an integer in [{MIN_NODES}, {MAX_NODES}]")),
    }
}

fn semi_axes(s: &str) -> Result<[f64; 2], String> {
    let v: Vec<&str> = s.split(',').collect();
    let msg = || "expected A,B with two finite numbers > 0".to_string();
    if v.len() != 2 {
        return Err(msg());
    }
    let a = positive(v[0].trim()).map_err(|_| msg())?;
    let b = positive(v[1].trim()).map_err(|_| msg())?;
    Ok([a, b])
}

/// Model and numerics shared by the commands that solve.
#[derive(Debug, Args, Clone, Default)]
pub struct ModelArgs {
    /// Reference shape: sphere, spheroid, slug or disk.
    #[arg(long)]
    pub shape: Option<String>,
    /// Aspect ratio A/B of the isovolumic reference shape (V = 4π/3).
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub aspect: Option<f64>,
    /// Explicit reference semi-axes A,B (instead of --aspect).
    #[arg(long, value_parser = semi_axes, allow_hyphen_values = true)]
    pub semi_axes: Option<[f64; 2]>,
    /// Membrane law: mooney, neo-hookean, skalak or drop.
    #[arg(long)]
    pub law: Option<String>,
    /// Mooney nonlinearity ψ' in [0, 1] (0 = neo-Hookean).
    #[arg(long, value_parser = unit_interval, allow_hyphen_values = true)]
    pub psi: Option<f64>,
    /// Skalak area-dilatation parameter C ≥ 0.
    #[arg(long, value_parser = non_negative, allow_hyphen_values = true)]
    pub skalak_c: Option<f64>,
    /// Capillary number Ω = μGd/E_s (for a drop μGd/γ), > 0; for `sweep` a list
    /// `0.01,0.02` or a range `start:stop:step`.
    #[arg(long, allow_hyphen_values = true)]
    pub ca: Option<String>,
    /// Viscosity ratio λ (inner over outer) in [0, 1e4]; a capsule's steady shapes do not depend
    /// on it, its transient and stability do, and a drop's everything.
    #[arg(long, value_parser = non_negative, allow_hyphen_values = true)]
    pub lambda: Option<f64>,
    /// Material points on the quarter meridian, equator to pole (4–1024).
    #[arg(long, value_parser = node_count, allow_hyphen_values = true)]
    pub nodes: Option<usize>,
    /// Time limit of the computation in seconds (default 900): past it the run or solve stops
    /// with status failed and says so.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub max_seconds: Option<f64>,
    /// Use the tangential load as printed in the paper's (3.10a), q_s/λ_s² (a misprint; only
    /// to show its effect).
    #[arg(long)]
    pub paper_qs_factor: bool,
    /// Configuration file (TOML, same keys as the flags with '_' for '-').
    #[arg(long)]
    pub config: Option<PathBuf>,
}

/// `capsim run` flags.
#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Final time, in units of 1/G.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub t_max: Option<f64>,
    /// Steady when the max surface speed (units Gd) falls below this.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub tol: Option<f64>,
    /// Burst when max λ_s (capsule) or a/A (drop) exceeds this.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub burst_stretch: Option<f64>,
    /// Output directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the summary as JSON on stdout (and no progress bar).
    #[arg(long)]
    pub json: bool,
    /// Also write the final surface for ParaView (surface.vtp: VTK XML PolyData with the
    /// stretches, tensions and normal load as point data).
    #[arg(long)]
    pub vtk: bool,
    /// With --vtk on run: the time between the frames of the surface's time series
    /// (surface.pvd and surface/frame_NNNN.vtp), units 1/G (default 0.1).
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub vtk_every: Option<f64>,
    /// run: the spectral filter of the positions, auto (from N = 64 on), off, or a cut in
    /// (0, 1) (the fraction of the modes kept whole).
    #[arg(long)]
    pub spectral_filter: Option<String>,
}

/// `capsim sweep` flags.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Trace the whole branch by pseudo-arclength continuation instead of a list.
    #[arg(long)]
    pub continuation: bool,
    /// Largest Ω searched by continuation.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub ca_max: Option<f64>,
    /// Keep the points already in the output's sweep.csv and compute only the missing ones.
    #[arg(long)]
    pub resume: bool,
    /// Compute only shard K of N of the list (the points i with i mod N = K − 1), for a job
    /// array: the shards write into the same --out, then `capsim merge` writes the sweep.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output directory (default out/sweep).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also write each steady surface for ParaView: points/ca_Ω.vtp (a list), or
    /// branch/point_NNNN.vtp listed by branch.pvd (--continuation).
    #[arg(long)]
    pub vtk: bool,
    /// Print the table as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `capsim fit` flags.
#[derive(Debug, Args)]
pub struct FitArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// The measurements: a CSV with the columns shear_rate (1/s), deformation and optionally
    /// uncertainty (the standard uncertainty of D).
    #[arg(long)]
    pub data: PathBuf,
    /// Viscosity μ of the outer fluid, Pa·s.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub viscosity: f64,
    /// Radius d of the capsule (of the sphere of equal volume), m.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub radius: f64,
    /// Also fit the Mooney parameter ψ' in [0, 1] (law mooney; psi not given).
    #[arg(long)]
    pub fit_psi: bool,
    /// Also fit the Skalak parameter C in [0, 10] (law skalak; skalak_c not given).
    #[arg(long)]
    pub fit_c: bool,
    /// Output directory (default out/fit).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `capsim merge` flags.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The sweep's output directory, where the shards wrote (default out/sweep).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the table as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `capsim critical` flags.
#[derive(Debug, Args)]
pub struct CriticalArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Largest Ω searched for a fold.
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub ca_max: Option<f64>,
    /// Also bracket Ω_c by transient runs at this spacing in Ω (the paper's procedure).
    #[arg(long, value_parser = positive, allow_hyphen_values = true)]
    pub bounds: Option<f64>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `capsim shapes` flags.
#[derive(Debug, Args)]
pub struct ShapesArgs {
    /// Print the table as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `capsim reproduce` flags.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Output directory.
    #[arg(long, default_value = "out/reproduce")]
    pub out: PathBuf,
    /// Coarse resolution (under a minute; marked as such in the report).
    #[arg(long)]
    pub quick: bool,
    /// Viscosity ratio λ of the paper's study in [0, 1e4] (default 1, the paper's; the report's
    /// λ section has its own values).
    #[arg(long, value_parser = non_negative, allow_hyphen_values = true)]
    pub lambda: Option<f64>,
    /// Add the 3D section (Tables 6–7, Figure 16: spheres in shear, the uniaxial check against
    /// the axisymmetric solver) at p = 12 (p = 8 with --quick); a few minutes more
    #[arg(long = "with-3d")]
    pub with_3d: bool,
}

/// `capsim validate` flags.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// Print the table as JSON.
    #[arg(long)]
    pub json: bool,
}

/// The configuration file: every key optional, unknown keys rejected.
#[derive(Debug, Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub struct FileConfig {
    pub shape: Option<String>,
    pub aspect: Option<f64>,
    pub semi_axes: Option<[f64; 2]>,
    pub law: Option<String>,
    pub psi: Option<f64>,
    pub skalak_c: Option<f64>,
    pub ca: Option<CaValue>,
    pub lambda: Option<f64>,
    pub nodes: Option<usize>,
    pub max_seconds: Option<f64>,
    pub t_max: Option<f64>,
    pub tol: Option<f64>,
    pub burst_stretch: Option<f64>,
    pub out: Option<PathBuf>,
    pub paper_qs_factor: Option<bool>,
    /// Largest Ω of a continuation (sweep --continuation, critical).
    pub ca_max: Option<f64>,
    /// Spacing of the transient bounds (critical).
    pub bounds: Option<f64>,
    /// Trace the branch by continuation (sweep).
    pub continuation: Option<bool>,
    /// The transient's spectral filter (run): auto, off or a cut.
    pub spectral_filter: Option<String>,
}

/// The `ca` key of the configuration file: a number (run, steady), or for sweep also a list
/// of numbers or a range text `"start:stop:step"`.
#[derive(Debug, Deserialize, Clone, PartialEq)]
#[serde(untagged)]
pub enum CaValue {
    /// One capillary number.
    Number(f64),
    /// A list of capillary numbers (sweep).
    List(Vec<f64>),
    /// A list or range as text, as the flag takes it (sweep).
    Text(String),
}

impl CaValue {
    /// The value as the flag would have spelled it.
    pub fn as_flag_text(&self) -> String {
        match self {
            CaValue::Number(v) => format!("{v}"),
            CaValue::List(v) => v
                .iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(","),
            CaValue::Text(t) => t.clone(),
        }
    }
}

pub use capsim::keywords::{DEFAULT_CA, DEFAULT_NODES};

/// Refuses the transient's settings (`tol`, `t_max`, `burst_stretch`) in a command that does
/// not use them, whether given as flags (`flags`, in that order) or in the file: a setting is
/// used or refused, never recorded unused.
pub fn refuse_run_settings(
    command: &str,
    flags: [Option<f64>; 3],
    file: &FileConfig,
) -> Result<(), InputError> {
    let given = [
        ("tol", flags[0].or(file.tol)),
        ("t_max", flags[1].or(file.t_max)),
        ("burst_stretch", flags[2].or(file.burst_stretch)),
    ];
    match given.iter().find_map(|(f, v)| v.map(|v| (f, v))) {
        Some((field, v)) => Err(InputError(format!(
            "invalid {field} = {v:e}: {command} takes no {field} (a setting of run's transient)"
        ))),
        None => Ok(()),
    }
}

/// Refuses the file's keys of other commands (`ca_max`, `bounds`, `continuation`) that
/// `command` does not take; `takes` lists those it does.
pub fn refuse_other_keys(
    command: &str,
    file: &FileConfig,
    takes: &[&str],
) -> Result<(), InputError> {
    let given = [
        ("ca_max", file.ca_max.map(|v| format!("{v:?}"))),
        ("bounds", file.bounds.map(|v| format!("{v:?}"))),
        ("continuation", file.continuation.map(|v| v.to_string())),
        ("spectral_filter", file.spectral_filter.clone()),
    ];
    for (key, value) in given {
        if let (Some(v), false) = (value, takes.contains(&key)) {
            return Err(InputError(format!(
                "invalid {key} = {v} in the config file: {command} takes no {key}"
            )));
        }
    }
    Ok(())
}

/// The largest Ω of a continuation (flag over file), checked
/// ([`capsim::keywords::ca_max`]).
pub fn ca_max(flag: Option<f64>, file: &FileConfig) -> Result<Option<f64>, InputError> {
    Ok(capsim::keywords::ca_max(flag.or(file.ca_max))?)
}

/// Reads and parses a configuration file.
pub fn read_config(path: &Option<PathBuf>) -> Result<FileConfig, InputError> {
    let Some(path) = path else {
        return Ok(FileConfig::default());
    };
    let shown = path.display();
    let bytes = std::fs::read(path).map_err(|e| {
        InputError(format!(
            "invalid config = {shown}: cannot read it ({})",
            super::output::io_words(&e)
        ))
    })?;
    let text = String::from_utf8(bytes)
        .map_err(|_| InputError(format!("invalid config = {shown}: not a UTF-8 text file")))?;
    let config: FileConfig = toml::from_str(&text).map_err(|e| {
        let msg = e.message().replace('\n', " ");
        let place = e.span().map(|span| {
            let line_no = text.get(..span.start).unwrap_or("").matches('\n').count() + 1;
            let line = text.lines().nth(line_no - 1).unwrap_or("").trim();
            let line: String = line.chars().take(60).collect();
            format!(" line {line_no} `{line}`")
        });
        InputError(format!(
            "invalid config = {shown}:{}: {msg}",
            place.unwrap_or_default()
        ))
    })?;
    if config
        .out
        .as_ref()
        .is_some_and(|o| o.as_os_str().is_empty())
    {
        return Err(InputError(format!(
            "invalid out = \"\" in {shown}: expected a directory path"
        )));
    }
    Ok(config)
}

impl ModelArgs {
    /// The time limit (flag over file over [`capsim::keywords::DEFAULT_MAX_SECONDS`]).
    pub fn max_seconds(&self, file: &FileConfig) -> Result<f64, InputError> {
        Ok(capsim::keywords::max_seconds(
            self.max_seconds.or(file.max_seconds),
        )?)
    }

    /// Merges flags over the file and checks every field.
    pub fn resolve(&self, file: &FileConfig) -> Result<ProblemSpec, InputError> {
        self.resolve_with_nodes(file, DEFAULT_NODES)
    }

    /// [`ModelArgs::resolve`] with a command-specific default resolution.
    pub fn resolve_with_nodes(
        &self,
        file: &FileConfig,
        default_nodes: usize,
    ) -> Result<ProblemSpec, InputError> {
        Ok(self.keywords(file)?.resolve(default_nodes)?)
    }

    /// The problem's keywords, flags over the file (Ω parsed, the rest checked by
    /// [`ProblemKeywords::resolve`]).
    pub fn keywords(&self, file: &FileConfig) -> Result<ProblemKeywords, InputError> {
        let ca = match &self.ca {
            Some(text) => text.trim().parse::<f64>().map_err(|_| {
                InputError(format!(
                    "invalid ca = {text}: expected a number in [1e-6, 1e3]"
                ))
            })?,
            None => match &file.ca {
                None => DEFAULT_CA,
                Some(CaValue::Number(v)) => *v,
                Some(other) => {
                    return Err(InputError(format!(
                        "invalid ca = {} in the config file: expected one number in [1e-6, 1e3] (a list is for sweep)",
                        other.as_flag_text()
                    )))
                }
            },
        };
        let keywords = ProblemKeywords {
            shape: self.shape.clone().or(file.shape.clone()),
            aspect: self.aspect.or(file.aspect),
            semi_axes: self.semi_axes.or(file.semi_axes),
            law: self.law.clone().or(file.law.clone()),
            psi: self.psi.or(file.psi),
            skalak_c: self.skalak_c.or(file.skalak_c),
            ca: Some(ca),
            lambda: self.lambda.or(file.lambda),
            nodes: self.nodes.or(file.nodes),
            paper_qs_factor: self.paper_qs_factor || file.paper_qs_factor.unwrap_or(false),
        };
        Ok(keywords)
    }

    /// Refuses Ω (flag or file) in a command that does not take one, saying `why`.
    pub fn refuse_ca(&self, file: &FileConfig, why: &str) -> Result<(), InputError> {
        match self
            .ca
            .clone()
            .or(file.ca.as_ref().map(|c| c.as_flag_text()))
        {
            Some(ca) => Err(InputError(format!("invalid ca = {ca}: {why}"))),
            None => Ok(()),
        }
    }
}

impl RunArgs {
    /// The output directory: flag over file over `default`.
    pub fn out_dir(&self, file: &FileConfig, default: &str) -> PathBuf {
        self.out
            .clone()
            .or(file.out.clone())
            .unwrap_or_else(|| default.into())
    }

    /// Transient options: flags over the file over the defaults.
    pub fn transient_options(&self, file: &FileConfig) -> Result<TransientOptions, InputError> {
        Ok(capsim::keywords::transient_options(
            self.t_max.or(file.t_max),
            self.tol.or(file.tol),
            self.burst_stretch.or(file.burst_stretch),
            self.spectral_filter
                .as_deref()
                .or(file.spectral_filter.as_deref()),
        )?)
    }
}
