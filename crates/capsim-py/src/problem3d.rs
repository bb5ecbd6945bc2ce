//! `capsim.Problem3d`: the 3D capsule (crate `capsim3d`) from keywords, its transient, steady
//! shape and fold, as `capsim run3d` computes them.

use crate::compute::without_gil;
use crate::results::json_to_python;
use capsim::solve::budget::Deadline;
use capsim3d::capsule::Capsule;
use capsim3d::capsule::ReferenceShape;
use capsim3d::error::{positive, CapsimError};
use capsim3d::fold::{fold, FoldOptions};
use capsim3d::fold_study::{degree_study, study_degrees, DegreeStudy};
use capsim3d::observables::axial_semi_axes;
use capsim3d::problem::{FlowSpec, Keywords3d, Problem3d as Spec};
use capsim3d::steady::{steady_state, SteadyOptions, TRANSIENT_HANDOVER};
use capsim3d::surface::Surface;
use capsim3d::transient::{run, RunOptions, RunResult, Status};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use serde_json::json;

fn value_error(e: CapsimError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A capsule in any linear Stokes flow, in 3D, from keywords (those of `capsim run3d`):
///
/// ``Problem3d(flow="shear", velocity_gradient=None, ca=None, ca_g=None, law="neo-hookean",
/// psi=None, skalak_c=None, shape="sphere", aspect=None, axis=None, degree=12,
/// dealiasing_degree=None, quadrature_degree=None, label_clustering=None, label_axis=None,
/// label_plane_clustering=None, label_plane_normal=None)``
///
/// - flow: "shear" (u = γ̇(y, 0, 0)), "planar" ((x, −y, 0)) or "uniaxial" ((2x, −y, −z)), or
///   velocity_gradient: nine numbers row by row (traceless).
/// - ca: Ω = μGd/E_s, or ca_g: μγ̇a/G_s = 3Ω (default Ca_G = 0.3).
/// - law: "neo-hookean", "mooney" (psi = ψ'), "skalak" (skalak_c = C, default 1).
/// - shape: "sphere" or "spheroid" (aspect a/b, axis x,y,z; isovolumic).
/// - degree: spherical-harmonic degree p (2–64); label_clustering α in [0, 0.9] toward the
///   ends of label_axis (default x); label_plane_clustering β in [0, 0.9] toward the plane
///   normal to label_plane_normal (default y: planar extension's flattened fold shape).
///
/// A bad value raises ValueError with the command line's message (the field and the range).
#[pyclass(module = "capsim", frozen)]
pub struct Problem3d {
    spec: Spec,
    capsule: Capsule,
}

fn deadline(max_seconds: Option<f64>) -> PyResult<Deadline> {
    let seconds = capsim::keywords::max_seconds(max_seconds)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(Deadline::after_seconds(seconds).interruptible())
}

/// The surface's material points (n × 3) as a numpy array.
fn points(py: Python<'_>, capsule: &Capsule, surface: &Surface) -> Py<PyAny> {
    let xyz: Vec<f64> = capsule
        .transform()
        .synthesise_many(&surface.position)
        .iter()
        .flatten()
        .copied()
        .collect();
    let n = xyz.len() / 3;
    PyArray1::from_vec(py, xyz)
        .reshape([n, 3])
        .map(|a| a.into_any().unbind())
        .unwrap_or_else(|_| py.None())
}

impl Problem3d {
    fn extensional(&self, method: &'static str) -> PyResult<()> {
        if self.spec.is_extensional().map_err(value_error)? {
            return Ok(());
        }
        Err(value_error(CapsimError::invalid(
            method,
            "true",
            format!(
                "an extensional flow (a symmetric velocity gradient): flow {} has vorticity, its capsule tank-treads (use run())",
                self.spec.flow.name()
            ),
        )))
    }

    /// The transient to the hand-over speed, for Newton; its failure (or the time limit) as the
    /// reason.
    fn start(&self, deadline: Deadline) -> Result<Surface, String> {
        let options = RunOptions {
            tol: TRANSIENT_HANDOVER,
            deadline,
            ..RunOptions::default()
        };
        let result = run(&self.capsule, &options, &mut |_| {});
        match result.status {
            Status::Failed => Err(format!("the transient before Newton: {}", result.reason)),
            _ => Ok(result.surface),
        }
    }
}

#[pymethods]
impl Problem3d {
    #[new]
    #[pyo3(signature = (*, flow=None, velocity_gradient=None, ca=None, ca_g=None, law=None,
        psi=None, skalak_c=None, shape=None, aspect=None, axis=None, degree=None,
        dealiasing_degree=None, quadrature_degree=None, label_clustering=None, label_axis=None,
        label_plane_clustering=None, label_plane_normal=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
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
    ) -> PyResult<Self> {
        let spec = Keywords3d {
            flow,
            velocity_gradient,
            ca,
            ca_g,
            law,
            psi,
            skalak_c,
            shape,
            aspect,
            axis,
            degree,
            dealiasing_degree,
            quadrature_degree,
            label_clustering,
            label_axis,
            label_plane_clustering,
            label_plane_normal,
        }
        .resolve()
        .map_err(value_error)?;
        let capsule = spec.build().map_err(value_error)?;
        Ok(Problem3d { spec, capsule })
    }

    /// Ω = μGd/E_s.
    #[getter]
    fn ca(&self) -> f64 {
        self.spec.capillary_number
    }

    /// Ca_G = μγ̇a/G_s = 3Ω.
    #[getter]
    fn ca_g(&self) -> f64 {
        3.0 * self.spec.capillary_number
    }

    /// The spherical-harmonic degree p.
    #[getter]
    fn degree(&self) -> usize {
        self.spec.resolution.degree
    }

    /// The flow's name ("gradient" for a given velocity gradient).
    #[getter]
    fn flow(&self) -> &'static str {
        self.spec.flow.name()
    }

    fn __repr__(&self) -> String {
        format!(
            "capsim.Problem3d(flow={:?}, ca={}, law={:?}, degree={})",
            self.spec.flow.name(),
            self.spec.capillary_number,
            self.spec.law.name(),
            self.spec.resolution.degree
        )
    }

    /// The transient from the reference shape (as `capsim run3d`): to a steady shape (max
    /// |v·n| < tol, or D12, θ/π and the semi-axes within shape_tol over window), a burst, t_max
    /// or a failure. volume_correction removes the rate's discretisation flux (default True);
    /// full_turn waits until the shape has held still over a whole turn of the tracer, so that
    /// the tank-treading period is measured (default False; flows with vorticity only).
    #[pyo3(signature = (*, t_max=None, tol=None, shape_tol=None, window=None,
        burst_stretch=None, atol=None, volume_correction=true, full_turn=false, max_seconds=None))]
    #[allow(clippy::too_many_arguments)]
    fn run(
        &self,
        py: Python<'_>,
        t_max: Option<f64>,
        tol: Option<f64>,
        shape_tol: Option<f64>,
        window: Option<f64>,
        burst_stretch: Option<f64>,
        atol: Option<f64>,
        volume_correction: bool,
        full_turn: bool,
        max_seconds: Option<f64>,
    ) -> PyResult<Run3d> {
        let d = RunOptions::default();
        let options = RunOptions {
            t_max: positive("t_max", t_max, d.t_max).map_err(value_error)?,
            tol: positive("tol", tol, d.tol).map_err(value_error)?,
            shape_tol: positive("shape_tol", shape_tol, d.shape_tol).map_err(value_error)?,
            window: positive("window", window, d.window).map_err(value_error)?,
            burst_stretch: positive("burst_stretch", burst_stretch, d.burst_stretch)
                .map_err(value_error)?,
            atol: positive("atol", atol, d.atol).map_err(value_error)?,
            volume_correction,
            full_turn,
            deadline: deadline(max_seconds)?,
            ..d
        };
        if full_turn && self.spec.is_extensional().map_err(value_error)? {
            return Err(value_error(CapsimError::invalid(
                "full_turn",
                "True",
                "a flow with vorticity (the tracer turns with it)",
            )));
        }
        if options.burst_stretch <= 1.0 {
            return Err(value_error(CapsimError::invalid(
                "burst_stretch",
                options.burst_stretch,
                "a stretch > 1",
            )));
        }
        let result = without_gil(py, || run(&self.capsule, &options, &mut |_| {}))?;
        Ok(Run3d::new(py, &self.capsule, &result))
    }

    /// The steady shape in an extensional flow (as `capsim run3d --steady`): the transient to
    /// max |v·n| < 1e-2, then Newton–Krylov to tol (the shape's speed, default 1e-8). Raises
    /// RuntimeError when the transient fails first.
    #[pyo3(signature = (*, tol=None, max_seconds=None))]
    fn steady(
        &self,
        py: Python<'_>,
        tol: Option<f64>,
        max_seconds: Option<f64>,
    ) -> PyResult<Steady3d> {
        self.extensional("steady")?;
        let d = SteadyOptions::default();
        let deadline = deadline(max_seconds)?;
        let options = SteadyOptions {
            tol: positive("tol", tol, d.tol).map_err(value_error)?,
            deadline,
            ..d
        };
        let solved = without_gil(py, || {
            self.start(deadline)
                .map(|start| steady_state(&self.capsule, &start, &options))
        })?
        .map_err(PyRuntimeError::new_err)?;
        let geometry = solved.surface.geometry(self.capsule.transform());
        let ellipsoid = capsim3d::observables::EquivalentEllipsoid::of(&geometry);
        let axial = (self.spec.flow == FlowSpec::UniaxialExtension
            && self.spec.shape == ReferenceShape::Sphere)
            .then(|| axial_semi_axes(&solved.surface, [1.0, 0.0, 0.0]));
        Ok(Steady3d {
            converged: solved.converged,
            axisymmetric_semi_axes: axial,
            reason: solved.reason.clone(),
            ca: solved.capillary_number,
            semi_axes: ellipsoid.semi_axes().to_vec(),
            deformation_d12: ellipsoid.shear_plane().deformation,
            speeds: solved.speeds.clone(),
            volume_multiplier: solved.volume_multiplier,
            points: points(py, &self.capsule, &solved.surface),
        })
    }

    /// The fold Ω_c of the steady branch in an extensional flow (as `capsim run3d --fold`):
    /// continuation from this problem's Ω in the half-length along the stretching axis, in
    /// steps of fold_step (0.1), converged when Ω_c is within fold_tol (1e-9) of a solved
    /// point, each point solved by Newton to tol (1e-8). With degrees (lower degrees,
    /// increasing, at least two, as run3d's --fold-degrees) also the fold at each of them and
    /// Ω_c's study in p (`study`: a FoldStudy3d); otherwise `study` is None. Raises
    /// RuntimeError when the transient before the first solve fails.
    #[pyo3(signature = (*, fold_step=None, fold_tol=None, tol=None, max_seconds=None, degrees=None))]
    fn fold(
        &self,
        py: Python<'_>,
        fold_step: Option<f64>,
        fold_tol: Option<f64>,
        tol: Option<f64>,
        max_seconds: Option<f64>,
        degrees: Option<Vec<usize>>,
    ) -> PyResult<Fold3d> {
        self.extensional("fold")?;
        let degrees = degrees
            .map(|lower| study_degrees(&lower, self.spec.resolution.degree))
            .transpose()
            .map_err(value_error)?;
        let d = FoldOptions::default();
        let deadline = deadline(max_seconds)?;
        let options = FoldOptions {
            step: positive("fold_step", fold_step, d.step).map_err(value_error)?,
            tol: positive("fold_tol", fold_tol, d.tol).map_err(value_error)?,
            steady: SteadyOptions {
                tol: positive("tol", tol, d.steady.tol).map_err(value_error)?,
                deadline,
                ..d.steady
            },
            ..d
        };
        let (found, study) = without_gil(py, || {
            let start = self.start(deadline)?;
            let found = fold(&self.capsule, &start, &options);
            let study = match &degrees {
                Some(degrees) => Some(
                    degree_study(&self.spec, &start, &options, degrees, &found, &mut |_| {})
                        .map_err(|e| e.to_string())?,
                ),
                None => None,
            };
            Ok::<_, String>((found, study))
        })?
        .map_err(PyRuntimeError::new_err)?;
        let column = |f: fn(&capsim3d::fold::BranchPoint) -> f64| {
            PyArray1::from_vec(py, found.branch.iter().map(f).collect()).unbind()
        };
        let finite = |v: f64| v.is_finite().then_some(v);
        Ok(Fold3d {
            converged: found.converged,
            reason: found.reason.clone(),
            ca_critical: finite(found.capillary_number),
            ca_g_critical: finite(3.0 * found.capillary_number),
            ca_critical_error: finite(found.error),
            ca: column(|b| b.capillary_number),
            half_length: column(|b| b.half_length),
            deformation: column(|b| b.deformation),
            best: found.best,
            study: study
                .map(|s| Py::new(py, FoldStudy3d::from(&s)))
                .transpose()?,
        })
    }
}

/// A 3D transient: status and reason, the history as numpy arrays (t, deformation_d12,
/// inclination_over_pi, volume_drift, removed_volume — the volume the correction took out,
/// what the drift would have been —, max_tension, max_stretch), the last shape's semi_axes,
/// the tank-treading period (None before a full turn), the shape_spread (the error bar of the
/// final shape, None for a run shorter than the stopping rule's window), steps, and the
/// material points of the last shape (n × 3).
#[pyclass(module = "capsim", frozen, get_all)]
pub struct Run3d {
    status: String,
    reason: String,
    t: Py<PyArray1<f64>>,
    deformation_d12: Py<PyArray1<f64>>,
    inclination_over_pi: Py<PyArray1<f64>>,
    volume_drift: Py<PyArray1<f64>>,
    removed_volume: Py<PyArray1<f64>>,
    max_tension: Py<PyArray1<f64>>,
    max_stretch: Py<PyArray1<f64>>,
    semi_axes: Vec<f64>,
    tank_treading_period: Option<f64>,
    shape_spread: Option<f64>,
    steps: usize,
    points: Py<PyAny>,
}

impl Run3d {
    fn new(py: Python<'_>, capsule: &Capsule, result: &RunResult) -> Self {
        let h = &result.history;
        let column = |f: fn(&capsim3d::transient::HistoryPoint) -> f64| {
            PyArray1::from_vec(py, h.iter().map(f).collect()).unbind()
        };
        Run3d {
            status: result.status.name().into(),
            reason: result.reason.clone(),
            t: column(|p| p.t),
            deformation_d12: column(|p| p.deformation),
            inclination_over_pi: column(|p| p.inclination / std::f64::consts::PI),
            volume_drift: column(|p| p.volume_drift),
            removed_volume: column(|p| p.removed_volume),
            max_tension: column(|p| p.max_tension),
            max_stretch: column(|p| p.max_stretch),
            semi_axes: h.last().map_or(vec![], |p| p.semi_axes.to_vec()),
            tank_treading_period: result.tank_treading_period(),
            shape_spread: result.shape_spread,
            steps: result.steps,
            points: points(py, capsule, &result.surface),
        }
    }
}

#[pymethods]
impl Run3d {
    /// The last row's observables as a dict.
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let last = |a: &Py<PyArray1<f64>>| -> f64 {
            let v = a.bind(py).to_vec().unwrap_or_default();
            v.last().copied().unwrap_or(f64::NAN)
        };
        json_to_python(
            py,
            &json!({
                "status": self.status, "reason": self.reason, "time": last(&self.t),
                "deformation_d12": last(&self.deformation_d12),
                "inclination_over_pi": last(&self.inclination_over_pi),
                "volume_drift": last(&self.volume_drift), "semi_axes": self.semi_axes,
                "tank_treading_period": self.tank_treading_period,
                "shape_spread": self.shape_spread, "steps": self.steps,
            }),
        )
    }
}

/// A 3D steady shape: converged, reason, ca, the equivalent ellipsoid's semi_axes and D12 in
/// the x–y plane, axisymmetric_semi_axes (uniaxial extension of a sphere), Newton's speeds per step, the volume multiplier, the material points (n × 3).
#[pyclass(module = "capsim", frozen, get_all)]
pub struct Steady3d {
    converged: bool,
    reason: String,
    ca: f64,
    semi_axes: Vec<f64>,
    deformation_d12: f64,
    /// Uniaxial extension of a sphere: the half-length a of the material point on the axis and
    /// the radius b of the labels' equator (the axisymmetric solver's a, b).
    axisymmetric_semi_axes: Option<(f64, f64)>,
    speeds: Vec<f64>,
    volume_multiplier: f64,
    points: Py<PyAny>,
}

/// The fold of a 3D steady branch: converged, reason, ca_critical (and ca_g_critical = 3Ω_c)
/// with ca_critical_error (None when not found), the solved points' ca, half_length and
/// deformation (numpy arrays, in order of the half-length), the index best of the largest Ω
/// (None when no point was solved) and study, Ω_c's study in p (a FoldStudy3d, with
/// `fold(degrees=...)`; else None). The Ω_c error of one fold is its search's at that degree,
/// not the discretisation's: the study gives that.
#[pyclass(module = "capsim", frozen, get_all)]
pub struct Fold3d {
    converged: bool,
    reason: String,
    ca_critical: Option<f64>,
    ca_g_critical: Option<f64>,
    ca_critical_error: Option<f64>,
    ca: Py<PyArray1<f64>>,
    half_length: Py<PyArray1<f64>>,
    deformation: Py<PyArray1<f64>>,
    best: Option<usize>,
    study: Option<Py<FoldStudy3d>>,
}

/// Ω_c's study in p (`Problem3d.fold(degrees=...)`, run3d's `fold_study` block): the degrees,
/// each fold's ca_critical (None where it did not converge) and fold_converged, the estimate
/// ca_critical_estimate ± ca_critical_error (the larger of capsim's mesh-study rule's,
/// rule_error, and the change of the quadrature check: the second-finest degree's fold with
/// the quadrature degree raised by a third, quadrature_check_ca_critical; None when a fold
/// failed), ca_critical_extrapolated, observed_order, converged and the verdict.
#[pyclass(module = "capsim", frozen, get_all)]
pub struct FoldStudy3d {
    degrees: Vec<usize>,
    ca_critical: Vec<Option<f64>>,
    fold_converged: Vec<bool>,
    converged: bool,
    ca_critical_estimate: Option<f64>,
    ca_critical_error: Option<f64>,
    rule_error: Option<f64>,
    quadrature_check_ca_critical: Option<f64>,
    ca_critical_extrapolated: Option<f64>,
    observed_order: Option<f64>,
    verdict: String,
}

impl From<&DegreeStudy> for FoldStudy3d {
    fn from(s: &DegreeStudy) -> Self {
        let e = s.estimate.as_ref();
        FoldStudy3d {
            degrees: s.degrees.clone(),
            ca_critical: s
                .capillary_numbers
                .iter()
                .map(|&v| v.is_finite().then_some(v))
                .collect(),
            fold_converged: s.folds_converged.clone(),
            converged: s.converged(),
            ca_critical_estimate: e.map(|e| e.value),
            ca_critical_error: Some(s.error()).filter(|v| v.is_finite()),
            rule_error: e.map(|e| e.error),
            quadrature_check_ca_critical: s
                .check
                .as_ref()
                .map(|c| c.capillary_number)
                .filter(|v| v.is_finite()),
            ca_critical_extrapolated: e.map(|e| e.richardson),
            observed_order: e.and_then(|e| e.order),
            verdict: s.verdict(),
        }
    }
}
