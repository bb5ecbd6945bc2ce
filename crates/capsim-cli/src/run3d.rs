//! `capsim run3d`: the 3D capsule in any linear flow (capsim3d), from the reference shape to a
//! steady shape (at rest in extension, tank-treading in shear) or burst.

use super::fold3d::{branch_plot, branch_table, fold_study, fold_summary, study_summary};
use super::output::{json_text, OutputDir};
use super::provenance::Provenance;
use super::run::{csv_columns, progress_bar};
use super::InputError;
use anyhow::Result;
use capsim::solve::budget::Deadline;
use capsim3d::capsule::{Capsule, ReferenceShape};
use capsim3d::fold::{fold, FoldOptions};
use capsim3d::fold_study::study_degrees;
use capsim3d::mesh::{section, surface_mesh};
use capsim3d::observables::axial_semi_axes;
use capsim3d::problem::{FlowSpec, Keywords3d, Problem3d};
use capsim3d::sht::SphericalTransform;
use capsim3d::steady::{steady_state, SteadyOptions, TRANSIENT_HANDOVER};
use capsim3d::surface::Surface;
use capsim3d::transient::{observe_state, run, RunOptions, RunResult, Status};
use capsim3d::vector::dot;
use capsim_io::plot::{line_chart, to_scale, Curve, Frame};
use clap::Args;
use serde::Deserialize;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/run3d";

/// The files of run3d, the completeness marker first.
const RESULT_FILES: [&str; 8] = [
    "summary.json",
    "history.csv",
    "history.svg",
    "sections.svg",
    "surface.vtp",
    "surface.pvd",
    "branch.csv",
    "branch.svg",
];

/// Flags of `capsim run3d` (every one also a key of the TOML file, '-' as '_').
#[derive(Debug, Args, Clone, Default)]
pub struct Run3dArgs {
    /// Imposed flow: shear (u = (y, 0, 0)), planar (x, −y, 0) or uniaxial (2x, −y, −z)
    #[arg(long)]
    pub flow: Option<String>,
    /// Any traceless velocity gradient L (u = L·x) as nine numbers, row by row, instead of --flow
    #[arg(long, value_delimiter = ',')]
    pub velocity_gradient: Option<Vec<f64>>,
    /// Capillary number Ω = μGd/E_s (the axisymmetric commands' --ca), > 0
    #[arg(long)]
    pub ca: Option<f64>,
    /// Capillary number of 3D papers Ca_G = μγ̇a/G_s = 3Ω (E_s = 3G_s), instead of --ca
    #[arg(long)]
    pub ca_g: Option<f64>,
    /// Membrane law: neo-hookean, mooney or skalak
    #[arg(long)]
    pub law: Option<String>,
    /// Mooney nonlinearity ψ' in [0, 1]
    #[arg(long)]
    pub psi: Option<f64>,
    /// Skalak area-dilatation parameter C ≥ 0
    #[arg(long)]
    pub skalak_c: Option<f64>,
    /// Reference shape: sphere or spheroid (isovolumic with the unit sphere)
    #[arg(long)]
    pub shape: Option<String>,
    /// Spheroid aspect ratio a/b in [0.1, 10]
    #[arg(long)]
    pub aspect: Option<f64>,
    /// Direction of the spheroid's axis of revolution, x,y,z (default 1,0,0)
    #[arg(long, value_delimiter = ',')]
    pub axis: Option<Vec<f64>>,
    /// Degree p of the spherical harmonics, 2–64 (default 12)
    #[arg(long)]
    pub degree: Option<usize>,
    /// Degree of the dealiasing grid, ≥ degree (default 2·degree)
    #[arg(long)]
    pub dealiasing_degree: Option<usize>,
    /// Degree of the singular quadrature's turned rule, ≥ degree (default degree)
    #[arg(long)]
    pub quadrature_degree: Option<usize>,
    /// Labels clustered toward the ends of --label-axis by α in [0, 0.9] (a sphere only; 0.3
    /// resolves uniaxial extension's tips ~5× better at p = 12–16)
    #[arg(long)]
    pub label_clustering: Option<f64>,
    /// The axis of --label-clustering, x,y,z (default 1,0,0: uniaxial extension's axis)
    #[arg(long, value_delimiter = ',')]
    pub label_axis: Option<Vec<f64>>,
    /// Labels also clustered toward the plane normal to --label-plane-normal by β in [0, 0.9]
    /// (a sphere only; for flattened shapes: planar extension's fold, β = 0.5 with
    /// --label-clustering 0.3 and --quadrature-degree 1.5p)
    #[arg(long)]
    pub label_plane_clustering: Option<f64>,
    /// The normal of --label-plane-clustering's plane, x,y,z (default 0,1,0: planar
    /// extension's compressed axis)
    #[arg(long, value_delimiter = ',')]
    pub label_plane_normal: Option<Vec<f64>>,
    /// Final time, units 1/G (default 30)
    #[arg(long)]
    pub t_max: Option<f64>,
    /// Steady when the largest normal speed |v·n| falls below this (units Gd, default 1e-5)
    #[arg(long)]
    pub tol: Option<f64>,
    /// Also steady when D12, θ/π and the semi-axes vary less than this over --window (default 1e-5)
    #[arg(long)]
    pub shape_tol: Option<f64>,
    /// The time window of --shape-tol, units 1/G (default 2)
    #[arg(long)]
    pub window: Option<f64>,
    /// Burst when the largest principal stretch exceeds this (default 4)
    #[arg(long)]
    pub burst_stretch: Option<f64>,
    /// Absolute local error tolerance of a time step, units d (default 1e-8)
    #[arg(long)]
    pub atol: Option<f64>,
    /// Let the volume drift with the velocity's truncation to degree p (by default the rate's
    /// discretisation flux is removed: the volume is conserved to the time step's accuracy)
    #[arg(long)]
    pub no_volume_correction: bool,
    /// Declare the shape steady only once it has held still over a whole turn of the tracer,
    /// so that the tank-treading period is measured (shear flows: a velocity gradient with
    /// vorticity; not with --steady)
    #[arg(long)]
    pub full_turn: bool,
    /// Time limit in seconds (default 900)
    #[arg(long)]
    pub max_seconds: Option<f64>,
    /// Configuration file (TOML, the flags' names with '_' for '-')
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Output directory (default out/run3d)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the summary as JSON on stdout (and no progress bar)
    #[arg(long)]
    pub json: bool,
    /// Also write the surface for ParaView: surface.vtp and the series surface.pvd + surface/frame_NNNN.vtp
    #[arg(long)]
    pub vtk: bool,
    /// With --vtk: time between frames, units 1/G (default 0.5)
    #[arg(long)]
    pub vtk_every: Option<f64>,
    /// Extensional flows: the steady shape by Newton–Krylov, from the transient's shape once
    /// its normal speed is below 1e-2; --tol is then Newton's (the shape's speed, default 1e-8)
    #[arg(long)]
    pub steady: bool,
    /// Extensional flows: follow the steady branch from --ca, in the half-length along the
    /// stretching axis, to its fold Ω_c (implies --steady); also writes branch.csv, branch.svg
    #[arg(long)]
    pub fold: bool,
    /// With --fold: the first step in the half-length, units d (default 0.1)
    #[arg(long)]
    pub fold_step: Option<f64>,
    /// With --fold: converged when Ω_c is within this of a solved steady point (default 1e-9)
    #[arg(long)]
    pub fold_tol: Option<f64>,
    /// With --fold: the fold also at these lower degrees, increasing, at least two (e.g.
    /// 12,16 with --degree 20), the dealiasing and quadrature degrees in proportion: Ω_c's error
    /// bar from the study in p (capsim's mesh-study rule and a quadrature check; a study that
    /// does not converge fails; the whole study shares --max-seconds)
    #[arg(long, value_delimiter = ',')]
    pub fold_degrees: Option<Vec<usize>>,
}

/// The TOML file of run3d: the flags' keys, unknown keys refused.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Run3dFile {
    flow: Option<String>,
    velocity_gradient: Option<Vec<f64>>,
    ca: Option<f64>,
    ca_g: Option<f64>,
    law: Option<String>,
    psi: Option<f64>,
    skalak_c: Option<f64>,
    shape: Option<String>,
    aspect: Option<f64>,
    axis: Option<Vec<f64>>,
    degree: Option<usize>,
    dealiasing_degree: Option<usize>,
    quadrature_degree: Option<usize>,
    label_clustering: Option<f64>,
    label_axis: Option<Vec<f64>>,
    label_plane_clustering: Option<f64>,
    label_plane_normal: Option<Vec<f64>>,
    t_max: Option<f64>,
    tol: Option<f64>,
    shape_tol: Option<f64>,
    window: Option<f64>,
    burst_stretch: Option<f64>,
    atol: Option<f64>,
    no_volume_correction: Option<bool>,
    full_turn: Option<bool>,
    max_seconds: Option<f64>,
    out: Option<PathBuf>,
    vtk_every: Option<f64>,
    steady: Option<bool>,
    fold: Option<bool>,
    fold_step: Option<f64>,
    fold_tol: Option<f64>,
    fold_degrees: Option<Vec<usize>>,
}

fn refuse(field: &str, value: impl std::fmt::Display, expected: &str) -> InputError {
    InputError(format!("invalid {field} = {value}: expected {expected}"))
}

fn read_file(path: &Option<PathBuf>) -> Result<Run3dFile, InputError> {
    let Some(path) = path else {
        return Ok(Run3dFile::default());
    };
    let text = std::fs::read_to_string(path).map_err(|e| {
        refuse(
            "config",
            path.display(),
            &format!(
                "a readable UTF-8 TOML file ({})",
                super::output::io_words(&e)
            ),
        )
    })?;
    toml::from_str(&text).map_err(|e| {
        InputError(format!(
            "invalid config = {}: {}",
            path.display(),
            e.message().replace('\n', " ")
        ))
    })
}

/// A positive finite setting (flag over file over default).
fn positive(field: &'static str, value: Option<f64>, default: f64) -> Result<f64, InputError> {
    capsim3d::error::positive(field, value, default).map_err(|e| InputError(e.to_string()))
}

/// What the flags over the file resolve to.
struct Resolved {
    problem: Problem3d,
    /// The transient's options.
    options: RunOptions,
    /// Newton's, with `--steady` or `--fold`.
    newton: Option<SteadyOptions>,
    /// The fold search's, with `--fold` (its `steady` field is `newton`).
    fold: Option<FoldOptions>,
    /// The degrees of the fold's study in p, the finest last (with `--fold-degrees`).
    fold_degrees: Option<Vec<usize>>,
    max_seconds: f64,
}

fn resolve(args: &Run3dArgs, file: &Run3dFile) -> Result<Resolved, InputError> {
    let keywords = Keywords3d {
        flow: args.flow.clone().or(file.flow.clone()),
        velocity_gradient: args
            .velocity_gradient
            .clone()
            .or(file.velocity_gradient.clone()),
        ca: args.ca.or(file.ca),
        ca_g: args.ca_g.or(file.ca_g),
        law: args.law.clone().or(file.law.clone()),
        psi: args.psi.or(file.psi),
        skalak_c: args.skalak_c.or(file.skalak_c),
        shape: args.shape.clone().or(file.shape.clone()),
        aspect: args.aspect.or(file.aspect),
        axis: args.axis.clone().or(file.axis.clone()),
        degree: args.degree.or(file.degree),
        dealiasing_degree: args.dealiasing_degree.or(file.dealiasing_degree),
        quadrature_degree: args.quadrature_degree.or(file.quadrature_degree),
        label_clustering: args.label_clustering.or(file.label_clustering),
        label_axis: args.label_axis.clone().or(file.label_axis.clone()),
        label_plane_clustering: args.label_plane_clustering.or(file.label_plane_clustering),
        label_plane_normal: args
            .label_plane_normal
            .clone()
            .or(file.label_plane_normal.clone()),
    };
    let problem = keywords.resolve().map_err(|e| InputError(e.to_string()))?;
    let fold = args.fold || file.fold.unwrap_or(false);
    let steady = fold || args.steady || file.steady.unwrap_or(false);
    let defaults = RunOptions::default();
    let options = RunOptions {
        t_max: positive("t_max", args.t_max.or(file.t_max), defaults.t_max)?,
        tol: if steady {
            TRANSIENT_HANDOVER
        } else {
            positive("tol", args.tol.or(file.tol), defaults.tol)?
        },
        shape_tol: positive(
            "shape_tol",
            args.shape_tol.or(file.shape_tol),
            defaults.shape_tol,
        )?,
        window: positive("window", args.window.or(file.window), defaults.window)?,
        burst_stretch: positive(
            "burst_stretch",
            args.burst_stretch.or(file.burst_stretch),
            defaults.burst_stretch,
        )?,
        atol: positive("atol", args.atol.or(file.atol), defaults.atol)?,
        volume_correction: !(args.no_volume_correction
            || file.no_volume_correction.unwrap_or(false)),
        full_turn: args.full_turn || file.full_turn.unwrap_or(false),
        frame_interval: match (args.vtk, args.vtk_every.or(file.vtk_every)) {
            (true, every) => Some(positive("vtk_every", every, 0.5)?),
            (false, Some(every)) => {
                return Err(refuse(
                    "vtk_every",
                    every,
                    "--vtk too (it spaces the frames of the surface series)",
                ))
            }
            (false, None) => None,
        },
        ..defaults
    };
    if options.burst_stretch <= 1.0 {
        return Err(refuse(
            "burst_stretch",
            options.burst_stretch,
            "a stretch > 1",
        ));
    }
    let max_seconds = capsim::keywords::max_seconds(args.max_seconds.or(file.max_seconds))?;
    if options.full_turn {
        let extensional = problem
            .is_extensional()
            .map_err(|e| InputError(e.to_string()))?;
        if extensional || steady {
            return Err(refuse(
                "full_turn",
                "true",
                &format!(
                    "a transient in a flow with vorticity (the tracer turns with it): flow {} {}",
                    problem.flow.name(),
                    if steady {
                        "is solved by Newton here (--steady / --fold)"
                    } else {
                        "has none"
                    }
                ),
            ));
        }
    }
    let newton = if steady {
        let extensional = problem
            .is_extensional()
            .map_err(|e| InputError(e.to_string()))?;
        if !extensional {
            let field = if fold { "fold" } else { "steady" };
            return Err(refuse(field, "true", &format!("an extensional flow (a symmetric velocity gradient): flow {} has vorticity, its capsule tank-treads (run the transient)", problem.flow.name())));
        }
        Some(SteadyOptions {
            tol: positive("tol", args.tol.or(file.tol), SteadyOptions::default().tol)?,
            ..SteadyOptions::default()
        })
    } else {
        None
    };
    let (fold_step, fold_tol) = (
        args.fold_step.or(file.fold_step),
        args.fold_tol.or(file.fold_tol),
    );
    let fold = match (fold, newton) {
        (true, Some(steady)) => {
            let defaults = FoldOptions::default();
            Some(FoldOptions {
                step: positive("fold_step", fold_step, defaults.step)?,
                tol: positive("fold_tol", fold_tol, defaults.tol)?,
                steady,
                ..defaults
            })
        }
        _ => {
            if let Some((field, value)) = [("fold_step", fold_step), ("fold_tol", fold_tol)]
                .into_iter()
                .find_map(|(f, v)| v.map(|v| (f, v)))
            {
                return Err(refuse(field, value, "--fold too (it sets the fold search)"));
            }
            None
        }
    };
    let fold_degrees = fold_study_degrees(
        args.fold_degrees.clone().or(file.fold_degrees.clone()),
        fold.is_some(),
        problem.resolution.degree,
    )?;
    Ok(Resolved {
        problem,
        options,
        newton,
        fold,
        fold_degrees,
        max_seconds,
    })
}

/// The study's degrees (`capsim3d::fold_study::study_degrees`), with `--fold` only.
fn fold_study_degrees(
    lower: Option<Vec<usize>>,
    fold: bool,
    degree: usize,
) -> Result<Option<Vec<usize>>, InputError> {
    let Some(lower) = lower else {
        return Ok(None);
    };
    if !fold {
        return Err(refuse(
            "fold_degrees",
            format!("{lower:?}"),
            "--fold too (it adds the fold's study in p)",
        ));
    }
    study_degrees(&lower, degree)
        .map(Some)
        .map_err(|e| InputError(e.to_string()))
}

/// Runs the command; returns the status name.
pub fn run3d(args: &Run3dArgs) -> Result<String> {
    let file = read_file(&args.config)?;
    let Resolved {
        problem,
        mut options,
        newton,
        fold: fold_options,
        fold_degrees,
        max_seconds,
    } = resolve(args, &file)?;
    let capsule = problem.build().map_err(|e| InputError(e.to_string()))?;
    let out = OutputDir::prepare(
        &args
            .out
            .clone()
            .or(file.out.clone())
            .unwrap_or(DEFAULT_OUT.into()),
        &RESULT_FILES,
    )?;
    let _ = std::fs::remove_dir_all(out.path().join("surface"));
    options.deadline = Deadline::after_seconds(max_seconds).interruptible();
    let newton = newton.map(|n| SteadyOptions {
        deadline: options.deadline,
        ..n
    });
    let pb = progress_bar(args.json);
    let start = Instant::now();
    let mut count = 0usize;
    let result = run(&capsule, &options, &mut |h| {
        count += 1;
        if count.is_multiple_of(5) {
            pb.set_message(format!(
                "t = {:.3}  D12 = {:.6}  θ/π = {:.5}  max|v·n| = {:.1e}",
                h.t,
                h.deformation,
                h.inclination / std::f64::consts::PI,
                h.normal_speed
            ));
            pb.tick();
        }
    });
    let fold_options = fold_options.map(|f| FoldOptions {
        steady: SteadyOptions {
            deadline: options.deadline,
            ..f.steady
        },
        ..f
    });
    let transient_ok = result.status != Status::Failed;
    let fold_result = fold_options.filter(|_| transient_ok).map(|f| {
        pb.set_message("the steady branch to its fold (Newton–Krylov at each point)");
        pb.tick();
        fold(&capsule, &result.surface, &f)
    });
    let newton_result = newton
        .filter(|_| transient_ok && fold_options.is_none())
        .map(|newton| {
            pb.set_message("Newton–Krylov on the shape");
            pb.tick();
            steady_state(&capsule, &result.surface, &newton)
        });
    let study = match (&fold_result, &fold_options, &fold_degrees) {
        (Some(finest), Some(f), Some(degrees)) => Some(fold_study(
            &problem,
            &result.surface,
            f,
            degrees,
            finest,
            &pb,
        )?),
        _ => None,
    };
    pb.finish_and_clear();
    let mut result = result;
    if let Some(found) = &fold_result {
        if let Some(best) = found.best.and_then(|b| found.branch.get(b)) {
            // Observed at its own Ω (the velocity, hence the normal speed, depends on it).
            let at_best = Problem3d {
                capillary_number: best.capillary_number,
                ..problem.clone()
            }
            .build()
            .map_err(|e| anyhow::anyhow!("{e}"))?;
            let t = result.history.last().map_or(0.0, |h| h.t);
            result
                .history
                .push(observe_state(&at_best, &best.surface, t));
            result.surface = best.surface.clone();
        }
        // The shape written is the best solved point: a steady state.
        let status = if found.converged {
            Status::Steady
        } else {
            Status::Failed
        };
        (result.status, result.reason) = (status, format!("fold: {}", found.reason));
        if let Some(study) = &study {
            if !study.converged() {
                result.status = Status::Failed;
                result.reason = format!("fold: {}; {}", found.reason, study.verdict());
            }
        }
    }
    if let Some(solved) = &newton_result {
        let t = result.history.last().map_or(0.0, |h| h.t);
        result
            .history
            .push(observe_state(&capsule, &solved.surface, t));
        result.surface = solved.surface.clone();
        let status = if solved.converged {
            Status::Steady
        } else {
            Status::Failed
        };
        (result.status, result.reason) = (status, format!("Newton–Krylov: {}", solved.reason));
    }
    let mut summary = summary(
        &problem,
        &capsule,
        &result,
        &options,
        max_seconds,
        start.elapsed().as_secs_f64(),
    );
    if let (Some(solved), Some(newton)) = (&newton_result, &newton) {
        summary["newton"] = json!({
            "converged": solved.converged, "speeds": solved.speeds, "volume_multiplier": solved.volume_multiplier,
            "gauge_multipliers": solved.gauge_multipliers, "evaluations": solved.evaluations,
            "tol": newton.tol, "forcing": newton.forcing, "max_multiplier": newton.max_multiplier,
            "start": format!("the transient's shape once max |v·n| < {TRANSIENT_HANDOVER}"),
        });
    }
    if let (Some(found), Some(f)) = (&fold_result, &fold_options) {
        summary["fold"] = fold_summary(found, f);
        if let Some(study) = &study {
            summary["fold_study"] = study_summary(study);
        }
        // The shape reported is the best solved point of the branch, at its own Ω.
        if let Some(best) = found.best.and_then(|b| found.branch.get(b)) {
            summary["ca_start"] = json!(capsule.capillary_number());
            summary["ca"] = json!(best.capillary_number);
            summary["ca_g"] = json!(3.0 * best.capillary_number);
        }
    }
    let comments = vec![
        Provenance::current().one_line(),
        format!("problem: {}", summary["problem"]),
        format!("solver: {}", summary["solver"]),
    ];
    out.write("history.csv", &history_table(&result, &comments))?;
    if let Some(found) = &fold_result {
        out.write("branch.csv", &branch_table(found, &comments))?;
        out.write("branch.svg", branch_plot(found)?.as_bytes())?;
    }
    out.write(
        "history.svg",
        history_plot(&result, capsule.capillary_number())?.as_bytes(),
    )?;
    out.write(
        "sections.svg",
        sections_plot(&capsule, &result.surface)?.as_bytes(),
    )?;
    if args.vtk {
        out.write(
            "surface.vtp",
            vtk_text(&capsule, &result.surface).as_bytes(),
        )?;
        let folder = OutputDir::prepare(&out.path().join("surface"), &[])?;
        let mut listed = Vec::new();
        for (k, (t, surface)) in result.frames.iter().enumerate() {
            let name = format!("frame_{k:04}.vtp");
            folder.write(&name, vtk_text(&capsule, surface).as_bytes())?;
            listed.push((*t, format!("surface/{name}")));
        }
        out.write(
            "surface.pvd",
            capsim_io::vtk::collection(&listed).as_bytes(),
        )?;
    }
    out.write("summary.json", &json_text(&summary)?)?;
    if args.json {
        out!("{}", String::from_utf8(json_text(&summary)?)?);
    } else {
        print_summary(&summary, &out);
    }
    Ok(summary["status"].as_str().unwrap_or("failed").to_string())
}

fn summary(
    problem: &Problem3d,
    capsule: &Capsule,
    result: &RunResult,
    options: &RunOptions,
    max_seconds: f64,
    wall: f64,
) -> serde_json::Value {
    let last = result.history.last().expect("a run has its start");
    let omega = capsule.capillary_number();
    let (shape, aspect, axis) = match problem.shape {
        ReferenceShape::Sphere => ("sphere", 1.0, None),
        ReferenceShape::Spheroid { aspect, axis } => ("spheroid", aspect, Some(axis)),
    };
    let gradient = capsule.flow().gradient;
    let axial = (problem.flow == FlowSpec::UniaxialExtension
        && problem.shape == ReferenceShape::Sphere)
        .then(|| {
            let (a, b) = axial_semi_axes(&result.surface, [1.0, 0.0, 0.0]);
            json!({"half_length": a, "equatorial_radius": b, "deformation": (a - b) / (a + b)})
        });
    let problem_json = json!({
        "flow": problem.flow.name(), "velocity_gradient": gradient, "ca": omega, "law": problem.law.name(),
        "psi": problem.law.psi(), "skalak_c": problem.law.skalak_c(), "shape": shape, "aspect": aspect, "axis": axis,
        "degree": problem.resolution.degree, "dealiasing_degree": problem.resolution.dealiasing_degree,
        "quadrature_degree": problem.resolution.quadrature_degree,
        "label_clustering": problem.resolution.clustering.map(|c| c.alpha),
        "label_axis": problem.resolution.clustering.map(|c| c.axis),
        "label_plane_clustering": problem.resolution.plane_clustering.map(|c| c.alpha),
        "label_plane_normal": problem.resolution.plane_clustering.map(|c| c.axis),
    });
    let mut summary = json!({
        "status": result.status.name(),
        "reason": result.reason,
        "flow": problem.flow.name(),
        "ca": omega,
        "ca_g": 3.0 * omega,
        "law": problem.law.name(),
        "psi": problem.law.psi(),
        "skalak_c": problem.law.skalak_c(),
        "shape": shape,
        "degree": problem.resolution.degree,
        "deformation_d12": last.deformation,
        "inclination_over_pi": last.inclination / std::f64::consts::PI,
        "semi_axes": last.semi_axes,
        "tank_treading_period": result.tank_treading_period(),
        "max_tension": last.max_tension,
        "max_tension_at": last.max_tension_at,
        "min_tension": last.min_tension,
        "max_stretch": last.max_stretch,
        "area_change": last.area_change,
        "volume_drift": last.volume_drift,
        "axisymmetric_semi_axes": axial,
        "steps": result.steps,
        "rejected_steps": result.rejected,
        "evaluations": result.evaluations,
        "time": last.t,
        "wall_seconds": wall,
        "problem": problem_json,
        "solver": {
            "method": "RKC (capsim::solve::rkc) on the position coefficients",
            "t_max": options.t_max, "tol": options.tol, "shape_tol": options.shape_tol, "window": options.window,
            "burst_stretch": options.burst_stretch, "atol": options.atol, "max_volume_drift": options.max_volume_drift,
            "volume_correction": options.volume_correction, "full_turn": options.full_turn,
            "max_steps": options.max_steps, "vtk_every": options.frame_interval, "max_seconds": max_seconds,
        },
        "provenance": serde_json::to_value(Provenance::current()).unwrap_or_default(),
    });
    // The volume the correction removed: what the drift would have been without it.
    summary["removed_volume"] = json!(last.removed_volume);
    // The shape's remaining motion over the stopping rule's window: the error bar of the final
    // D12, θ/π and semi-axes (null when the run was shorter than the window).
    summary["shape_spread"] = json!(result.shape_spread);
    summary
}

fn history_table(result: &RunResult, comments: &[String]) -> Vec<u8> {
    let h = &result.history;
    let column = |name: &'static str, f: fn(&capsim3d::transient::HistoryPoint) -> f64| {
        (name, h.iter().map(f).collect::<Vec<_>>())
    };
    let columns = vec![
        column("t", |p| p.t),
        column("deformation_d12", |p| p.deformation),
        column("inclination_over_pi", |p| {
            p.inclination / std::f64::consts::PI
        }),
        column("semi_axis_1", |p| p.semi_axes[0]),
        column("semi_axis_2", |p| p.semi_axes[1]),
        column("semi_axis_3", |p| p.semi_axes[2]),
        column("max_tension", |p| p.max_tension),
        column("min_tension", |p| p.min_tension),
        column("max_stretch", |p| p.max_stretch),
        column("area_change", |p| p.area_change),
        column("volume_drift", |p| p.volume_drift),
        column("removed_volume", |p| p.removed_volume),
        column("normal_speed", |p| p.normal_speed),
        column("tracer_angle", |p| p.tracer_angle),
    ];
    csv_columns(comments, &columns)
}

fn history_plot(result: &RunResult, omega: f64) -> Result<String> {
    let curves = vec![
        Curve::new(
            "D12",
            result
                .history
                .iter()
                .map(|h| (h.t, h.deformation))
                .collect(),
            0,
        ),
        Curve::new(
            "θ/π",
            result
                .history
                .iter()
                .map(|h| (h.t, h.inclination / std::f64::consts::PI))
                .collect(),
            1,
        ),
    ];
    let title = format!(
        "Deformation and inclination, Ω = {omega} (Ca_G = {:.4})",
        3.0 * omega
    );
    line_chart(&Frame::fitted(&title, "t G", "D12, θ/π", &curves), &curves)
}

/// The sections of the final and the reference surface by the planes z = 0 (the shear
/// plane), y = 0 and x = 0, to scale.
fn sections_plot(capsule: &Capsule, surface: &Surface) -> Result<String> {
    let fine = SphericalTransform::new(3 * capsule.transform().degree());
    let deformed = surface_mesh(surface, &fine, vec![]);
    let reference = surface_mesh(capsule.reference(), &fine, vec![]);
    let mut curves = Vec::new();
    for (k, (axis, name)) in [
        (2, "z = 0 (x, y)"),
        (1, "y = 0 (x, z)"),
        (0, "x = 0 (y, z)"),
    ]
    .into_iter()
    .enumerate()
    {
        curves.push(Curve::new(name, section(&deformed, axis), k));
        curves
            .push(Curve::new(format!("reference, {name}"), section(&reference, axis), k).dashed());
    }
    line_chart(&to_scale("Sections of the capsule", &curves), &curves)
}

/// The surface as VTK PolyData with the principal stretches and tensions, the area
/// dilatation and the normal load at the material points.
fn vtk_text(capsule: &Capsule, surface: &Surface) -> String {
    let state = capsule.membrane().state(surface);
    let geometry = surface.geometry(capsule.transform());
    let pick = |f: &dyn Fn(usize) -> f64| (0..geometry.points.len()).map(f).collect::<Vec<f64>>();
    let fields = vec![
        ("stretch_1", pick(&|k| state.stretches[k].0)),
        ("stretch_2", pick(&|k| state.stretches[k].1)),
        ("tension_1", pick(&|k| state.tensions[k].0)),
        ("tension_2", pick(&|k| state.tensions[k].1)),
        (
            "area_dilatation",
            pick(&|k| state.stretches[k].0 * state.stretches[k].1),
        ),
        (
            "q_n",
            pick(&|k| dot(state.load[k], geometry.points[k].normal)),
        ),
    ];
    capsim_io::vtk::polydata(&surface_mesh(surface, capsule.transform(), fields))
}

fn print_summary(s: &serde_json::Value, out: &OutputDir) {
    let text = |key: &str| s[key].as_str().unwrap_or("").to_string();
    let number = |key: &str| s[key].as_f64().unwrap_or(f64::NAN);
    outln!(
        "capsim run3d: {}, law {}, flow {}, Ω = μGd/E_s = {:.6} (Ca_G = μγ̇a/G_s = {:.6}), p = {}",
        text("shape"),
        text("law"),
        text("flow"),
        number("ca"),
        number("ca_g"),
        s["degree"]
    );
    outln!(
        "  status              {} ({})",
        text("status"),
        text("reason")
    );
    outln!(
        "  D12, θ/π            {:.6}, {:.6}",
        number("deformation_d12"),
        number("inclination_over_pi")
    );
    outln!("  semi-axes           {}", s["semi_axes"]);
    if let Some(fold) = s.get("fold") {
        let f = |key: &str| fold[key].as_f64().unwrap_or(f64::NAN);
        let reason = fold["reason"].as_str().unwrap_or("");
        if fold["converged"] == true {
            outln!(
                "  fold Ω_c (Ca_G)     {:.10} (+{:.1e}) ({:.10}), {} points: {reason}",
                f("ca_critical"),
                f("ca_critical_error"),
                f("ca_g_critical"),
                fold["points"]
            );
        } else {
            outln!(
                "  fold Ω_c            NOT CONVERGED after {} points: {reason}",
                fold["points"]
            );
        }
    }
    if let Some(study) = s.get("fold_study") {
        let f = |key: &str| study[key].as_f64().unwrap_or(f64::NAN);
        let verdict = study["verdict"].as_str().unwrap_or("");
        if study["converged"] == true {
            outln!(
                "  Ω_c over p          {:.8} ± {:.1e}: {verdict}",
                f("ca_critical_estimate"),
                f("ca_critical_error")
            );
        } else {
            outln!("  Ω_c over p          NOT CONVERGED: {verdict}");
        }
    }
    outln!("  tank-treading       {}", s["tank_treading_period"]);
    outln!(
        "  max tension, at     {:.6}, {}",
        number("max_tension"),
        s["max_tension_at"]
    );
    outln!(
        "  area change, drift  {:.3e}, {:.2e}",
        number("area_change"),
        number("volume_drift")
    );
    outln!(
        "  steps, time         {}, t = {:.3} / G, wall {:.1} s",
        s["steps"],
        number("time"),
        number("wall_seconds")
    );
    outln!("  files               {}/", out.path().display());
}
