//! `capsim tube`: a capsule's steady motion on the axis of a straight tube, by continuation in
//! Ca from 10⁻³ to the problem's (`capsim::tube::spec`), recorded.

use crate::keys::tube::CA_G_PER_CA;
use crate::records::tube::{
    compression_note, end_note, LossRecord, TubeCriticalRecord, TubeProblemRecord, TubeRecord,
};
use capsim::solve::critical::mesh_study_nodes;
use capsim::tube::critical::{LengthPoint, LossKind, SteadyLoss};
use capsim::tube::loss::LossStudy;
use capsim::tube::spec::{TubeBranch, TubePoint, TubeSpec, TUBE_NODES_RANGE};
use capsim::tube::steady::TubeSteady;
use capsim::CapsimError;
use capsim_core::budget::Deadline;
use capsim_core::mesh::PolygonMesh;
use capsim_core::newton::NewtonOptions;
use capsim_core::outcome::Status;
use std::time::Instant;

/// The steady state's membrane at its nodes, and the wall's nodes, for the files.
#[derive(Debug, Clone, Default)]
pub struct TubeProfile {
    /// Axial positions (centroid at 0), units R.
    pub x: Vec<f64>,
    /// Radial positions.
    pub r: Vec<f64>,
    /// Meridional and azimuthal tensions, units E_s.
    pub tensions: Vec<[f64; 2]>,
    /// Meridional and azimuthal stretches.
    pub stretches: Vec<[f64; 2]>,
}

impl TubeProfile {
    /// The membrane of the steady state `s`.
    fn of(s: TubeSteady) -> Self {
        let m = &s.flow.membrane;
        let n = s.x.len();
        TubeProfile {
            tensions: (0..n).map(|j| [m.tension_s[j], m.tension_phi[j]]).collect(),
            stretches: (0..n).map(|j| [m.stretch_s[j], m.stretch_phi[j]]).collect(),
            x: s.x,
            r: s.r,
        }
    }
}

/// What the workflow gives the faces.
#[derive(Debug, Clone)]
pub struct TubeOutcome {
    pub record: TubeRecord,
    /// The branch's points in order of Ca.
    pub branch: Vec<TubePoint>,
    /// The last steady state's membrane (empty when none was found).
    pub profile: TubeProfile,
    /// The revolved membrane and wall for ParaView (none without a steady state).
    pub surfaces: Option<[PolygonMesh; 2]>,
}

/// Points per ring of the revolved surfaces.
pub const SURFACE_AZIMUTHS: usize = 64;

/// Solves `spec` before `deadline` (the time limit and the interrupt); `progress` sees each
/// point of the branch. Bad input is an error; a branch that stops short is status failed with
/// its reason.
pub fn tube(
    spec: &TubeSpec,
    deadline: Deadline,
    progress: &mut dyn FnMut(&TubePoint),
) -> Result<TubeOutcome, CapsimError> {
    let start = Instant::now();
    let (problem, _, _) = spec.branch_problem()?;
    let problem_record = TubeProblemRecord::of(spec, &problem);
    drop(problem);
    let options = NewtonOptions {
        deadline,
        ..NewtonOptions::default()
    };
    let mut seen = Vec::new();
    let solved = spec.steady_branch(&options, &mut |p| {
        seen.push(*p);
        progress(p)
    });
    // The branch in order of Ca when it was found; else the points seen before the failure.
    let branch = match &solved {
        Ok(b) => b.points.clone(),
        Err(_) => seen,
    };
    let (status, reason, profile, steady, surfaces) = match solved {
        Ok(TubeBranch {
            problem,
            points,
            last,
            route,
        }) => {
            let surfaces = [
                problem.membrane_mesh((&last.x, &last.r), &last.flow.membrane, SURFACE_AZIMUTHS),
                problem.wall_mesh(SURFACE_AZIMUTHS),
            ];
            let point = points[points.len() - 1];
            let profile = TubeProfile::of(last);
            let reason = format!(
                "Newton converged at Ca = {:.6e} (|μ| = {:.1e}), {}",
                spec.ca,
                point.volume_multiplier.abs(),
                route.describe()
            );
            (Status::Steady, reason, profile, Some(point), Some(surfaces))
        }
        Err(e) => (
            Status::Failed,
            e.to_string(),
            TubeProfile::default(),
            None,
            None,
        ),
    };
    let record = TubeRecord {
        status: status.name(),
        reason,
        problem: problem_record,
        compression: steady.as_ref().and_then(compression_note),
        ends: steady.as_ref().and_then(end_note),
        steady,
        branch_points: branch.len(),
        time_seconds: start.elapsed().as_secs_f64(),
    };
    Ok(TubeOutcome {
        record,
        branch,
        profile,
        surfaces,
    })
}

/// What the critical study gives the faces.
#[derive(Debug, Clone)]
pub struct TubeCriticalOutcome {
    pub record: TubeCriticalRecord,
    /// Each resolution's walk: (N, [(L₁/a, Ca)]).
    pub walks: Vec<(usize, Vec<[f64; 2]>)>,
}

/// The loss of `spec`'s steady state at the resolutions N/2, 3N/4, N (N = `spec.nodes`, at
/// least 16), each walk in the elongation started from the steady state at `spec.ca`, and the
/// critical Ca's error bar; `progress` sees each resolution's points. Bad input is an error;
/// a resolution whose branch does not reach `spec.ca`, or the time limit, ends the study with
/// no loss and that reason.
pub fn tube_critical(
    spec: &TubeSpec,
    deadline: Deadline,
    progress: &mut dyn FnMut(usize, &LengthPoint),
) -> Result<TubeCriticalOutcome, CapsimError> {
    let start = Instant::now();
    let nodes = critical_nodes(spec)?;
    let (problem, _, _) = spec.branch_problem()?;
    let problem_record = TubeProblemRecord::of(spec, &problem);
    drop(problem);
    let options = NewtonOptions {
        deadline,
        ..NewtonOptions::default()
    };
    let (study, stopped) = match spec.loss_study(&nodes, &options, progress) {
        Ok(study) => (study, None),
        Err(e @ (CapsimError::InvalidParameter { .. } | CapsimError::Refused { .. })) => {
            return Err(e)
        }
        Err(e) => (LossStudy::empty(&nodes), Some(e.to_string())),
    };
    let resolutions: Vec<LossRecord> = study
        .losses
        .iter()
        .zip(&study.points)
        .zip(&nodes)
        .map(|((l, p), &n)| loss_record(n, l, p))
        .collect();
    let walks = study
        .losses
        .iter()
        .zip(&nodes)
        .map(|(l, &n)| (n, l.walk.clone()))
        .collect();
    let estimate = study.study.ca.as_ref();
    let elongation = study.study.deformation.as_ref();
    let record = TubeCriticalRecord {
        kind: study.kind(),
        ca_critical: estimate.map(|e| e.value),
        ca_critical_error: estimate.map(|e| e.error),
        ca_critical_richardson: estimate.map(|e| e.richardson),
        ca_g_critical: estimate.map(|e| CA_G_PER_CA * e.value),
        ca_g_critical_error: estimate.map(|e| CA_G_PER_CA * e.error),
        converged: estimate.is_some_and(|e| e.converged),
        order: estimate.and_then(|e| e.order),
        elongation_at_critical: elongation.map(|e| e.value),
        elongation_at_critical_error: elongation.map(|e| e.error),
        same_fold_disagreement: study.study.disagreement.clone(),
        reason: stopped.unwrap_or_else(|| study_reason(&study, &resolutions)),
        problem: problem_record,
        resolutions,
        time_seconds: start.elapsed().as_secs_f64(),
    };
    Ok(TubeCriticalOutcome { record, walks })
}

/// The resolutions of `spec`'s critical study, N/2, 3N/4, N (N = `spec.nodes`, at least 16);
/// a capsule that does not fit the tube at rest refused (the study's branches start there).
pub fn critical_nodes(spec: &TubeSpec) -> Result<Vec<usize>, CapsimError> {
    if spec.confinement >= 1.0 {
        return Err(CapsimError::refused(
            "confinement",
            spec.confinement,
            "the critical study starts from rest, where a capsule fits the tube: a/R < 1",
        ));
    }
    if spec.nodes < 2 * TUBE_NODES_RANGE.start() {
        return Err(CapsimError::invalid(
            "nodes",
            spec.nodes,
            "an integer in [16, 256] for the critical study (resolutions N/2, 3N/4, N)",
        ));
    }
    mesh_study_nodes(spec.nodes)
}

/// The record of the loss `l` at N = `n`, its steady state observed as `steady`.
fn loss_record(n: usize, l: &SteadyLoss, steady: &TubePoint) -> LossRecord {
    LossRecord {
        nodes: n,
        kind: l.kind,
        ca: l.ca,
        ca_g: CA_G_PER_CA * l.ca,
        elongation: l.length,
        refined: l.refined,
        steady: *steady,
        reason: l.reason.clone(),
    }
}

/// The study in words, with the compression at the finest resolution's loss.
fn study_reason(study: &LossStudy, resolutions: &[LossRecord]) -> String {
    let mut finest = study
        .losses
        .last()
        .map(|l| l.reason.clone())
        .unwrap_or_default();
    if let Some(note) = resolutions.last().and_then(|r| compression_note(&r.steady)) {
        finest.push_str(&format!(" (there {note})"));
    }
    match (study.kind(), study.study.ca.as_ref()) {
        (LossKind::Fold, Some(e)) if e.converged => format!(
            "{finest}; the critical Ca converged in N (order {})",
            e.order.map_or("at the floor".into(), |p| format!("{p:.2}"))
        ),
        (LossKind::Fold, Some(e)) => match (&study.study.disagreement, &study.study.deformation) {
            (Some(_), Some(at)) => format!(
                "{finest}; the critical Ca changes at order {} (error bar {:.1e}), but the \
                 elongation L₁/a at the fold does not converge (finest {:.6}, last change \
                 {:.1e}): the resolutions may have found different points of a flat maximum, \
                 so the error bar is not a promise; raise --nodes",
                e.order.map_or("–".into(), |p| format!("{p:.2}")),
                e.error,
                at.value,
                at.error
            ),
            _ => format!(
                "{finest}; the critical Ca did not converge in N (error bar {:.1e} from the \
                 last changes, no order above 1): the error bar is not a promise, raise --nodes",
                e.error
            ),
        },
        (LossKind::Fold, None) | (LossKind::Stalled, _) => {
            format!("the resolutions do not all find a refined fold; the finest: {finest}")
        }
        (LossKind::UnboundedLength, _) => finest,
    }
}
