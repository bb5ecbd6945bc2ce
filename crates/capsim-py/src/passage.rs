//! `capsim.passage(**keys)`: a capsule carried from rest through a constriction or a pore, by
//! the same keys, workflow and record as `capsim tube --channel …`
//! (`capsim_front::workflow::passage`).

use crate::compute::{value_error, without_gil};
use crate::keys::keys_except;
use crate::problem3d::copied;
use crate::results::json_to_python;
use capsim::solve::budget::Deadline;
use capsim::tube::transient::TubeRecord;
use capsim_front::keys::tube::TubeKeys;
use capsim_front::workflow::passage::{passage as run_passage, PassageOutcome};
use numpy::PyArray1;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A capsule's passage through a channel: status ("passed", "unfinished" at t_max, or
/// "failed"), reason, entry_time and exit_time (units R/V; None when not reached),
/// max_tension (units E_s), and per kept state numpy arrays time, centroid, velocity (U/V),
/// length (L/2a), tension (the largest), extra_pressure_drop (Δp⁺ R/μV) and volume; the final
/// membrane x, r; the wall's nodes wall_x, wall_r; snapshots, the shapes as the centroid
/// passed the feature's start, middle and end (dicts of time, centroid, x, r). to_dict() is
/// summary.json's record.
#[pyclass(module = "capsim", frozen, get_all)]
pub struct Passage {
    status: String,
    reason: String,
    entry_time: Option<f64>,
    exit_time: Option<f64>,
    max_tension: f64,
    time: Py<PyArray1<f64>>,
    centroid: Py<PyArray1<f64>>,
    velocity: Py<PyArray1<f64>>,
    length: Py<PyArray1<f64>>,
    tension: Py<PyArray1<f64>>,
    extra_pressure_drop: Py<PyArray1<f64>>,
    volume: Py<PyArray1<f64>>,
    x: Py<PyArray1<f64>>,
    r: Py<PyArray1<f64>>,
    wall_x: Py<PyArray1<f64>>,
    wall_r: Py<PyArray1<f64>>,
    snapshots: Py<PyAny>,
    record: Py<PyAny>,
}

impl Passage {
    fn new(py: Python<'_>, o: &PassageOutcome) -> PyResult<Self> {
        let array = |v: Vec<f64>| PyArray1::from_vec(py, v).unbind();
        let column = |f: fn(&TubeRecord) -> f64| array(o.history.iter().map(f).collect());
        let record =
            serde_json::to_value(&o.record).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        let s = &o.record.summary;
        Ok(Passage {
            status: o.record.status.into(),
            reason: o.record.reason.clone(),
            entry_time: s.entry_time,
            exit_time: s.exit_time,
            max_tension: s.max_tension[0],
            time: column(|s| s.time),
            centroid: column(|s| s.centroid),
            velocity: column(|s| s.velocity),
            length: column(|s| s.length),
            tension: column(|s| s.max_tension),
            extra_pressure_drop: column(|s| s.extra_pressure_drop),
            volume: column(|s| s.volume),
            x: array(o.membrane.0.clone()),
            r: array(o.membrane.1.clone()),
            wall_x: array(o.wall.iter().map(|w| w[0]).collect()),
            wall_r: array(o.wall.iter().map(|w| w[1]).collect()),
            snapshots: json_to_python(
                py,
                &serde_json::to_value(&o.snapshots)
                    .map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
            )?,
            record: json_to_python(py, &record)?,
        })
    }
}

#[pymethods]
impl Passage {
    /// The record: summary.json's keys (the problem, the outcome, what the passage measured).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        copied(py, &self.record)
    }
}

/// A capsule carried from rest through a channel (as `capsim tube --channel …`), by the keys
/// of ``capsim.tube`` and channel ("constriction" with throat and throat_length, or "pore"
/// with pore_radius, pore_length and corner) and t_max (default 30, units R/V). Returns a
/// Passage.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
pub fn passage(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Passage> {
    let why = "the critical study is capsim.tube_critical(**keys)";
    let model: TubeKeys = keys_except(py, kwargs, &[], &[], &["critical"], why)?;
    let spec = model.resolve().map_err(value_error)?;
    let channel = model.passage_channel().map_err(value_error)?.ok_or_else(|| {
        PyValueError::new_err(
            "invalid channel: capsim.passage needs channel \"constriction\" or \"pore\" (a straight tube's steady state is capsim.tube)",
        )
    })?;
    let seconds = model.max_seconds().map_err(value_error)?;
    let deadline = Deadline::after_seconds(seconds).interruptible();
    let t_max = model.t_max();
    let outcome = without_gil(py, || {
        run_passage(&spec, (&channel, t_max), deadline, &mut |_| {})
    })?;
    Passage::new(py, &outcome.map_err(value_error)?)
}
