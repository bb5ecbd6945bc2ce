//! `capsim.tube(**keys)`: a capsule's steady motion on the axis of a straight tube, by the same
//! keys, workflow and record as `capsim tube` (`capsim_front::workflow::tube`).

use crate::compute::{value_error, without_gil};
use crate::keys::keys_except;
use crate::problem3d::copied;
use crate::results::json_to_python;
use capsim::solve::budget::Deadline;
use capsim::tube::spec::TubePoint;
use capsim_front::keys::tube::{TubeKeys, CA_G_PER_CA};
use capsim_front::workflow::tube::{tube as solve_tube, tube_critical as study_tube, TubeOutcome};
use numpy::PyArray1;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A capsule's steady motion in a tube: status ("steady" or "failed"), reason, the steady
/// state's velocity U/V, extra_pressure_drop (Δp⁺ R/μV, end pressures) and
/// extra_pressure_drop_reciprocal (the reciprocal theorem), length L/2a, width (r_max/a), gap
/// (1 − r_max, units R), compression (None, or where a tension is negative); the branch of the
/// continuation in Ca as numpy arrays (ca, ca_g, branch_velocity, branch_extra_pressure_drop,
/// branch_length); the steady membrane from the front pole to the rear (x, r, units R;
/// tension_meridional, tension_azimuthal, units E_s). to_dict() is summary.json's record.
#[pyclass(module = "capsim", frozen, get_all)]
pub struct Tube {
    status: String,
    reason: String,
    velocity: Option<f64>,
    extra_pressure_drop: Option<f64>,
    extra_pressure_drop_reciprocal: Option<f64>,
    length: Option<f64>,
    width: Option<f64>,
    gap: Option<f64>,
    compression: Option<String>,
    ca: Py<PyArray1<f64>>,
    ca_g: Py<PyArray1<f64>>,
    branch_velocity: Py<PyArray1<f64>>,
    branch_extra_pressure_drop: Py<PyArray1<f64>>,
    branch_length: Py<PyArray1<f64>>,
    x: Py<PyArray1<f64>>,
    r: Py<PyArray1<f64>>,
    tension_meridional: Py<PyArray1<f64>>,
    tension_azimuthal: Py<PyArray1<f64>>,
    record: Py<PyAny>,
}

impl Tube {
    fn new(py: Python<'_>, o: &TubeOutcome) -> PyResult<Self> {
        let array = |v: Vec<f64>| PyArray1::from_vec(py, v).unbind();
        let branch = |f: fn(&TubePoint) -> f64| array(o.branch.iter().map(f).collect());
        let steady = o.record.steady;
        let record =
            serde_json::to_value(&o.record).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok(Tube {
            status: o.record.status.into(),
            reason: o.record.reason.clone(),
            velocity: steady.map(|s| s.velocity),
            extra_pressure_drop: steady.map(|s| s.extra_pressure_drop),
            extra_pressure_drop_reciprocal: steady.map(|s| s.extra_pressure_drop_reciprocal),
            length: steady.map(|s| s.length),
            width: steady.map(|s| s.width),
            gap: steady.map(|s| s.gap),
            compression: o.record.compression.clone(),
            ca: branch(|p| p.ca),
            ca_g: branch(|p| CA_G_PER_CA * p.ca),
            branch_velocity: branch(|p| p.velocity),
            branch_extra_pressure_drop: branch(|p| p.extra_pressure_drop),
            branch_length: branch(|p| p.length),
            x: array(o.profile.x.clone()),
            r: array(o.profile.r.clone()),
            tension_meridional: array(o.profile.tensions.iter().map(|t| t[0]).collect()),
            tension_azimuthal: array(o.profile.tensions.iter().map(|t| t[1]).collect()),
            record: json_to_python(py, &record)?,
        })
    }
}

#[pymethods]
impl Tube {
    /// The record: summary.json's keys (the problem, the steady state, the compression note).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        copied(py, &self.record)
    }
}

/// The keys of `capsim tube` that are not keywords of capsim.tube and capsim.tube_critical.
fn steady_only() -> Vec<&'static str> {
    let mut keys = vec!["critical"];
    keys.extend_from_slice(&capsim_front::keys::tube::CHANNEL_KEYS);
    keys
}

/// A capsule's steady motion on the axis of a straight tube (as `capsim tube`):
/// ``capsim.tube(confinement=0.9, ca=None, ca_g=None, law="neo-hookean", psi=None,
/// skalak_c=None, prestress=0.05, nodes=32, max_seconds=900)``, one of ca = μV/E_s and
/// ca_g = μV/G_s = 3 ca (default ca_g = 0.05). Returns a Tube.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
pub fn tube(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Tube> {
    let why = "the critical study is capsim.tube_critical(**keys), a passage through a channel capsim.passage(**keys)";
    let model: TubeKeys = keys_except(py, kwargs, &[], &[], &steady_only(), why)?;
    let spec = model.resolve().map_err(value_error)?;
    let seconds = model.max_seconds().map_err(value_error)?;
    let deadline = Deadline::after_seconds(seconds).interruptible();
    let outcome = without_gil(py, || solve_tube(&spec, deadline, &mut |_| {}))?;
    Tube::new(py, &outcome.map_err(value_error)?)
}

/// Checks the keywords of ``capsim.tube`` without solving (for a sweep's grid): TypeError for
/// a keyword it does not take, ValueError for a value out of range.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
pub fn check_tube_keys(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
    let why = "the critical study is capsim.tube_critical(**keys), a passage through a channel capsim.passage(**keys)";
    let model: TubeKeys = keys_except(py, kwargs, &[], &[], &steady_only(), why)?;
    model.resolve().map_err(value_error)?;
    model.max_seconds().map_err(value_error)?;
    Ok(())
}

/// The loss of a tube capsule's steady state at N/2, 3N/4, N nodes (as `capsim tube
/// --critical`): kind ("fold", "unbounded-length" or "stalled"), ca_critical and
/// ca_critical_error (Ca = μV/E_s), ca_g_critical and ca_g_critical_error (Ca_G = 3 Ca),
/// converged (the error bar is a promise), reason; to_dict() is summary.json's record with
/// each resolution's loss and steady state.
#[pyclass(module = "capsim", frozen, get_all)]
pub struct TubeCritical {
    kind: String,
    ca_critical: Option<f64>,
    ca_critical_error: Option<f64>,
    ca_g_critical: Option<f64>,
    ca_g_critical_error: Option<f64>,
    converged: bool,
    reason: String,
    record: Py<PyAny>,
}

#[pymethods]
impl TubeCritical {
    /// The record: summary.json's keys.
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        copied(py, &self.record)
    }
}

/// The loss of a tube capsule's steady state (as `capsim tube --critical`), by the keys of
/// ``capsim.tube``; the walk starts from the steady state at ca (or ca_g), the study runs at
/// nodes/2, 3 nodes/4 and nodes (at least 16). Returns a TubeCritical.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
pub fn tube_critical(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<TubeCritical> {
    let why = "capsim.tube_critical is the critical study already, of a straight tube";
    let model: TubeKeys = keys_except(py, kwargs, &[], &[], &steady_only(), why)?;
    let spec = model.resolve().map_err(value_error)?;
    let seconds = model.max_seconds().map_err(value_error)?;
    let deadline = Deadline::after_seconds(seconds).interruptible();
    let outcome = without_gil(py, || study_tube(&spec, deadline, &mut |_, _| {}))?;
    let r = outcome.map_err(value_error)?.record;
    let json = serde_json::to_value(&r).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok(TubeCritical {
        kind: json["kind"].as_str().unwrap_or("stalled").to_string(),
        ca_critical: r.ca_critical,
        ca_critical_error: r.ca_critical_error,
        ca_g_critical: r.ca_g_critical,
        ca_g_critical_error: r.ca_g_critical_error,
        converged: r.converged,
        reason: r.reason.clone(),
        record: json_to_python(py, &json)?,
    })
}
