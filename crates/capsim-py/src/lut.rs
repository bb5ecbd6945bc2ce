//! `capsim.lut(**keys)`: a look-up table of real-time deformability cytometry in dclab's
//! format, by the same keys, workflow and record as `capsim lut`
//! (`capsim_front::workflow::lut`).

use crate::compute::{value_error, without_gil};
use crate::keys::keys_except;
use crate::problem3d::copied;
use crate::results::json_to_python;
use capsim::solve::budget::Deadline;
use capsim_front::files::lut::lut_file;
use capsim_front::keys::lut::LutKeys;
use capsim_front::keys::names;
use capsim_front::keys::tube::{TubeKeys, CA_G_PER_CA};
use capsim_front::records::provenance::Provenance;
use capsim_front::workflow::lut::{lut as make_table, lut_inputs, LutOutcome, LutPoint};
use numpy::PyArray1;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A look-up table: status ("steady", or "failed" when a row stopped short or the time ran
/// out), reason, and per steady state numpy arrays confinement (a/R), ca_g, area_um (the
/// convex silhouette's area, µm²), deform (1 − its circularity), emodulus (the shell's
/// Young's modulus E = E_s/h, kPa) and surface_modulus (E_s, N/m). write(path) writes the
/// table as `capsim lut` writes lut.txt (dclab's `register_lut` reads it); to_dict() is
/// summary.json's record.
#[pyclass(module = "capsim", frozen)]
pub struct Lut {
    #[pyo3(get)]
    status: String,
    #[pyo3(get)]
    reason: String,
    #[pyo3(get)]
    confinement: Py<PyArray1<f64>>,
    #[pyo3(get)]
    ca_g: Py<PyArray1<f64>>,
    #[pyo3(get)]
    area_um: Py<PyArray1<f64>>,
    #[pyo3(get)]
    deform: Py<PyArray1<f64>>,
    #[pyo3(get)]
    emodulus: Py<PyArray1<f64>>,
    #[pyo3(get)]
    surface_modulus: Py<PyArray1<f64>>,
    text: String,
    record: Py<PyAny>,
}

impl Lut {
    fn new(py: Python<'_>, o: &LutOutcome) -> PyResult<Self> {
        let column = |f: fn(&LutPoint) -> f64| {
            PyArray1::from_vec(py, o.points.iter().map(f).collect()).unbind()
        };
        let provenance = Provenance::through("python");
        let software = format!(
            "capsim {} ({})",
            provenance.capsim_version, provenance.commit
        );
        let record =
            serde_json::to_value(&o.record).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok(Lut {
            status: o.record.status.into(),
            reason: o.record.reason.clone(),
            confinement: column(|p| p.confinement),
            ca_g: column(|p| CA_G_PER_CA * p.steady.ca),
            area_um: column(|p| p.area_um),
            deform: column(|p| p.deform),
            emodulus: column(|p| p.emodulus),
            surface_modulus: column(|p| p.surface_modulus),
            text: lut_file(o, &software),
            record: json_to_python(py, &record)?,
        })
    }
}

#[pymethods]
impl Lut {
    /// Writes the table in dclab's text format to `path` (as lut.txt of `capsim lut`). The
    /// file appears whole or not at all (written aside, then renamed).
    fn write(&self, path: std::path::PathBuf) -> PyResult<()> {
        crate::results::write_whole(&path, self.text.as_bytes())
    }

    /// The record: summary.json's keys (the plan, the rows, what the modulus means).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        copied(py, &self.record)
    }
}

/// A look-up table for deformability cytometry (as `capsim lut`): the capsule's keys of
/// ``capsim.tube`` (law, psi, skalak_c, prestress, nodes, max_seconds) and the table's
/// (shell_thickness, required; channel_width, flow_rate, viscosity, confinements, ca_g_min,
/// ca_g_max, points, identifier). Returns a Lut.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
pub fn lut(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Lut> {
    let (capsule, table) = (PyDict::new(py), PyDict::new(py));
    let table_names = names::<LutKeys>();
    for (key, value) in kwargs.into_iter().flat_map(|d| d.iter()) {
        let name: String = key.extract()?;
        let into = if table_names.contains(&name) {
            &table
        } else {
            &capsule
        };
        into.set_item(key, value)?;
    }
    let capsule: TubeKeys = keys_except(py, Some(&capsule), &[], &[], &[], "")?;
    let table: LutKeys = keys_except(py, Some(&table), &[], &[], &[], "")?;
    let (template, plan) = lut_inputs(&capsule, &table).map_err(value_error)?;
    let seconds = capsule.max_seconds().map_err(value_error)?;
    let deadline = Deadline::after_seconds(seconds).interruptible();
    let outcome = without_gil(py, || {
        make_table(&template, &plan, deadline, &mut |_, _| {})
    })?;
    Lut::new(py, &outcome.map_err(value_error)?)
}
