//! The result objects: a state (the shape with its fields along the meridian), a steady state
//! and a transient built on it, a branch and a critical capillary number.

use capsim::geometry::meridian::Meridian;
use capsim::observables::revolved::{revolved_surface, DEFAULT_AZIMUTHS};
use capsim::observables::{profile_columns, taylor_deformation, Observables};
use capsim::problem::Problem;
use capsim::solve::continuation::Branch as BranchResult;
use capsim::solve::steady::SteadyState as SteadySolution;
use capsim::solve::transient::TransientResult;
use capsim_front::records::critical::{CriticalRecord, FoldRecord};
use capsim_front::records::provenance::Provenance;
use capsim_front::records::run2d::{Outcome, Run2dRecord};
use numpy::PyArray1;
use pyo3::exceptions::{PyAttributeError, PyOSError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde_json::Value;
use std::sync::Arc;

/// A JSON value as the Python object `json.loads` makes of it.
pub fn json_to_python(py: Python<'_>, value: &Value) -> PyResult<Py<PyAny>> {
    let text = value.to_string();
    Ok(py.import("json")?.call_method1("loads", (text,))?.unbind())
}

pub use capsim_front::records::solver_record;

fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

fn dict_of_columns<'py>(
    py: Python<'py>,
    columns: Vec<(&str, Vec<f64>)>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, values) in columns {
        d.set_item(name, array(py, values))?;
    }
    Ok(d)
}

/// A shape of the capsule with its observables and its fields along the meridian.
///
/// Attributes: status, reason, deformation D = (a − b)/(a + b)·… as the paper defines it from
/// the reference semi-axes, taylor_deformation (L − B)/(L + B), max_stretch (max λ_s; a/A for
/// a drop), equator_tension (σ_ss at the equator, units E_s; None for a drop), semi_axes
/// (a, b in units d), volume_drift (relative), steps, time (units 1/G), wall_seconds.
/// The profile (equator to pole, numpy arrays) is `profile` (a dict, e.g. for
/// `pandas.DataFrame(state.profile)`) and each column is also an attribute: S, x, r, lambda_s,
/// lambda_phi, tension_s, tension_phi, q_s, q_n, area_dilatation (a drop: x, r, q_n).
#[pyclass(module = "capsim", subclass, frozen)]
pub struct State {
    problem: Arc<Problem>,
    meridian: Meridian,
    observables: Observables,
    status: String,
    reason: String,
    steps: usize,
    time: f64,
    wall_seconds: f64,
    solver: Value,
}

impl State {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        problem: Arc<Problem>,
        meridian: Meridian,
        status: &str,
        reason: String,
        steps: usize,
        time: f64,
        wall_seconds: f64,
        solver: Value,
    ) -> Self {
        let observables = Observables::of(&problem, &meridian);
        State {
            problem,
            meridian,
            observables,
            status: status.into(),
            reason,
            steps,
            time,
            wall_seconds,
            solver,
        }
    }

    /// The record of summary.json (the command line's record, `capsim_front::records::run2d`).
    fn summary(&self) -> Value {
        let outcome = Outcome {
            meridian: &self.meridian,
            status: &self.status,
            reason: self.reason.clone(),
            steps: self.steps,
            time: self.time,
            solver: self.solver.clone(),
        };
        let record = Run2dRecord::of(
            &self.problem,
            &outcome,
            self.wall_seconds,
            Provenance::through("python"),
        );
        serde_json::to_value(record).unwrap_or_default()
    }
}

#[pymethods]
impl State {
    /// "steady", "burst", "unfinished" or "failed".
    #[getter]
    fn status(&self) -> &str {
        &self.status
    }
    /// Why the computation ended, in words.
    #[getter]
    fn reason(&self) -> &str {
        &self.reason
    }
    /// Deformation D (the paper's, from the reference semi-axes).
    #[getter]
    fn deformation(&self) -> f64 {
        self.observables.deformation
    }
    /// Taylor's deformation (L − B)/(L + B) of the current shape.
    #[getter]
    fn taylor_deformation(&self) -> f64 {
        self.observables.taylor_deformation
    }
    /// Largest meridional stretch λ_s (a drop: a/A).
    #[getter]
    fn max_stretch(&self) -> f64 {
        self.observables.max_stretch
    }
    /// σ_ss at the equator (units E_s); None for a drop.
    #[getter]
    fn equator_tension(&self) -> Option<f64> {
        (!self.problem.is_fluid()).then_some(self.observables.equator_tension)
    }
    /// Semi-axes (a, b), units d.
    #[getter]
    fn semi_axes(&self) -> (f64, f64) {
        self.observables.semi_axes
    }
    /// Relative volume change |V − V₀|/V₀ (signed).
    #[getter]
    fn volume_drift(&self) -> f64 {
        self.observables.volume_drift
    }
    /// Accepted time steps (transient) or Newton iterations (steady).
    #[getter]
    fn steps(&self) -> usize {
        self.steps
    }
    /// Simulated time, units 1/G (0 for a steady solve).
    #[getter]
    fn time(&self) -> f64 {
        self.time
    }
    /// Wall-clock seconds of the computation.
    #[getter]
    fn wall_seconds(&self) -> f64 {
        self.wall_seconds
    }
    /// The fields along the meridian, equator to pole: a dict of numpy arrays (the columns
    /// of profile.csv).
    #[getter]
    fn profile<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        dict_of_columns(py, profile_columns(&self.problem, &self.meridian))
    }
    /// Writes the revolved surface for ParaView to `path` (VTK XML PolyData, `.vtp`: the
    /// meridian revolved at `azimuths` angles with the point data lambda_s, lambda_phi,
    /// tension_s, tension_phi, q_n, area_dilatation; a drop: q_n), as `--vtk` writes
    /// surface.vtp. The file appears whole or not at all (written aside, then renamed).
    #[pyo3(signature = (path, *, azimuths=DEFAULT_AZIMUTHS))]
    fn write_vtk(&self, path: std::path::PathBuf, azimuths: usize) -> PyResult<()> {
        if !(3..=4096).contains(&azimuths) {
            return Err(crate::compute::value_error(capsim::CapsimError::invalid(
                "azimuths",
                azimuths,
                "an integer in [3, 4096]",
            )));
        }
        let surface = revolved_surface(&self.problem, &self.meridian, azimuths);
        write_whole(&path, capsim_io::vtk::polydata(&surface).as_bytes())
    }
    /// The summary as a dict, with the keys and values of summary.json.
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        json_to_python(py, &self.summary())
    }
    fn __getattr__(&self, py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        profile_columns(&self.problem, &self.meridian)
            .into_iter()
            .find(|(column, _)| *column == name)
            .map(|(_, values)| array(py, values).into_any().unbind())
            .ok_or_else(|| PyAttributeError::new_err(format!("no attribute {name:?}")))
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let this = slf.get();
        Ok(format!(
            "capsim.{}(status={:?}, deformation={}, nodes={})",
            slf.get_type().name()?,
            this.status,
            this.observables.deformation,
            this.problem.nodes()
        ))
    }
}

/// A steady state (Problem.steady): a State with Newton's residuals (max norm, before the
/// first and after every iteration), the volume multiplier (0 at an exact steady state) and
/// the number of unstable modes of the linearised dynamics (None when the eigenvalue solver
/// failed).
#[pyclass(module = "capsim", extends = State, frozen)]
pub struct SteadyState {
    residuals: Vec<f64>,
    multiplier: f64,
    unstable_modes: Option<usize>,
}

impl SteadyState {
    pub fn create(
        py: Python<'_>,
        state: State,
        s: &SteadySolution,
        unstable_modes: Result<usize, String>,
    ) -> PyResult<Py<SteadyState>> {
        let steady = SteadyState {
            residuals: s.residuals.clone(),
            multiplier: s.unknowns.multiplier,
            unstable_modes: unstable_modes.ok(),
        };
        Py::new(py, PyClassInitializer::from(state).add_subclass(steady))
    }
}

#[pymethods]
impl SteadyState {
    /// Newton's max-norm residuals, a numpy array.
    #[getter]
    fn residuals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array(py, self.residuals.clone())
    }
    /// The volume multiplier μ at the solution.
    #[getter]
    fn multiplier(&self) -> f64 {
        self.multiplier
    }
    /// Eigenvalues with positive real part of the linearised dynamics (None: unknown).
    #[getter]
    fn unstable_modes(&self) -> Option<usize> {
        self.unstable_modes
    }
}

/// A transient (Problem.run): a State (the final shape) with its history, one row per accepted
/// step: t (units 1/G), deformation, equator_tension, min_tension (the smallest principal
/// tension; negative where the membrane is compressed), max_speed (units Gd), max_stretch,
/// max_relative_speed (the paper's convergence measure), roughness (the amplitude of the upper
/// half of the positions' spectrum, units d) and roughness_ratio (its mean square per mode over
/// the band below's, root of: above 1 when wrinkles turn the spectrum up).
#[pyclass(module = "capsim", extends = State, frozen)]
pub struct Transient {
    result: TransientResult,
}

impl Transient {
    pub fn create(py: Python<'_>, state: State, result: TransientResult) -> PyResult<Py<Self>> {
        Py::new(
            py,
            PyClassInitializer::from(state).add_subclass(Transient { result }),
        )
    }
}

#[pymethods]
impl Transient {
    /// The history: a dict of numpy arrays (the columns of history.csv and a few more).
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let h = &self.result.history;
        let column = |f: fn(&capsim::solve::transient::HistoryPoint) -> f64| {
            h.iter().map(f).collect::<Vec<f64>>()
        };
        dict_of_columns(
            py,
            vec![
                ("t", column(|p| p.t)),
                ("deformation", column(|p| p.deformation)),
                ("equator_tension", column(|p| p.equator_tension)),
                ("min_tension", column(|p| p.min_tension)),
                ("max_speed", column(|p| p.max_speed)),
                ("max_stretch", column(|p| p.max_stretch)),
                ("max_relative_speed", column(|p| p.max_relative_speed)),
                ("roughness", column(|p| p.roughness)),
                ("roughness_ratio", column(|p| p.roughness_ratio)),
            ],
        )
    }
    /// Rejected time steps.
    #[getter]
    fn rejected(&self) -> usize {
        self.result.rejected
    }
    /// Velocity evaluations.
    #[getter]
    fn evaluations(&self) -> usize {
        self.result.evaluations
    }
}

/// A steady branch (Problem.branch): `table`, a dict of numpy arrays over its points in order
/// (ca, deformation, taylor_deformation, max_stretch, equator_tension — NaN for a drop —,
/// unstable_modes — NaN where unknown), `end` (why the tracing stopped), `fold` (a dict, or
/// None), and `state(i)`, the State of point i.
#[pyclass(module = "capsim", frozen)]
pub struct Branch {
    problem: Arc<Problem>,
    branch: BranchResult,
    solver: Value,
}

impl Branch {
    pub fn new(problem: Arc<Problem>, branch: BranchResult, solver: Value) -> Self {
        Branch {
            problem,
            branch,
            solver,
        }
    }
}

#[pymethods]
impl Branch {
    fn __len__(&self) -> usize {
        self.branch.points.len()
    }
    /// The points as columns of numpy arrays.
    #[getter]
    fn table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = &self.branch.points;
        let fluid = self.problem.is_fluid();
        let column = |f: &dyn Fn(&capsim::solve::continuation::BranchPoint) -> f64| {
            p.iter().map(f).collect::<Vec<f64>>()
        };
        dict_of_columns(
            py,
            vec![
                ("ca", column(&|q| q.ca)),
                ("deformation", column(&|q| q.deformation)),
                (
                    "taylor_deformation",
                    column(&|q| taylor_deformation(&self.problem, &q.meridian)),
                ),
                ("max_stretch", column(&|q| q.max_stretch)),
                (
                    "equator_tension",
                    column(&|q| if fluid { f64::NAN } else { q.equator_tension }),
                ),
                (
                    "unstable_modes",
                    column(&|q| q.unstable_modes.map_or(f64::NAN, |n| n as f64)),
                ),
            ],
        )
    }
    /// Why the tracing stopped, in words.
    #[getter]
    fn end(&self) -> String {
        self.branch.end.to_string()
    }
    /// The fold found along the branch (a dict: ca, deformation, …), or None.
    #[getter]
    fn fold(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        self.branch
            .fold
            .as_ref()
            .map(|f| {
                let record = FoldRecord::of(f, self.problem.is_fluid());
                json_to_python(py, &serde_json::to_value(record).unwrap_or_default())
            })
            .transpose()
    }
    /// The State of point i (negative i counts from the end).
    fn state(&self, i: isize) -> PyResult<State> {
        let n = self.branch.points.len() as isize;
        let k = if i < 0 { i + n } else { i };
        let point = (0..n)
            .contains(&k)
            .then(|| &self.branch.points[k as usize])
            .ok_or_else(|| {
                pyo3::exceptions::PyIndexError::new_err(format!(
                    "branch point {i} out of range ({n} points)"
                ))
            })?;
        let problem = Arc::new(self.problem.with_capillary_number(point.ca));
        let status = match point.unstable_modes {
            Some(0) => "steady",
            Some(_) => "unstable",
            None => "stability unknown",
        };
        Ok(State::new(
            problem,
            point.meridian.clone(),
            status,
            "pseudo-arclength continuation".into(),
            0,
            0.0,
            0.0,
            self.solver.clone(),
        ))
    }
}

/// The critical capillary number (Problem.critical): ca_critical Ω_c at the finest resolution
/// with its error bar `error`, `converged`, the Richardson estimate and the observed order,
/// D, the max stretch and σ_ss at the fold, the resolutions `nodes` and Ω_c at each, and
/// `reason` when the study did not converge (None when it did).
#[pyclass(module = "capsim", frozen)]
pub struct Critical {
    record: Value,
}

impl Critical {
    /// The record of `capsim critical --json` (`capsim_front::records::critical`).
    pub fn new(record: CriticalRecord) -> Self {
        Critical {
            record: serde_json::to_value(record).unwrap_or_default(),
        }
    }

    fn number(&self, key: &str) -> Option<f64> {
        self.record[key].as_f64()
    }
}

#[pymethods]
impl Critical {
    /// Ω_c at the finest resolution (None without a fold at every resolution).
    #[getter]
    fn ca_critical(&self) -> Option<f64> {
        self.number("ca_critical")
    }
    /// The error bar of Ω_c.
    #[getter]
    fn error(&self) -> Option<f64> {
        self.number("ca_critical_error")
    }
    /// True when the mesh study converged and the resolutions found the same fold.
    #[getter]
    fn converged(&self) -> bool {
        self.record["converged"].as_bool().unwrap_or(false)
    }
    /// D at the fold (finest resolution).
    #[getter]
    fn deformation(&self) -> Option<f64> {
        self.number("deformation_at_critical")
    }
    /// The resolutions of the study.
    #[getter]
    fn nodes(&self) -> Vec<usize> {
        self.record["nodes"]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|n| n.as_u64())
                    .map(|n| n as usize)
                    .collect()
            })
            .unwrap_or_default()
    }
    /// Ω_c at each resolution (None where no fold was found).
    #[getter]
    fn ca_critical_by_nodes(&self) -> Vec<Option<f64>> {
        self.record["ca_critical_by_nodes"]
            .as_array()
            .map(|a| a.iter().map(Value::as_f64).collect())
            .unwrap_or_default()
    }
    /// Why the study did not converge (None when it did).
    #[getter]
    fn reason(&self) -> Option<String> {
        self.record["reason"].as_str().map(String::from)
    }
    /// Everything as a dict (the keys of `capsim critical --json` it shares).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        json_to_python(py, &self.record)
    }
    fn __repr__(&self) -> String {
        format!(
            "capsim.Critical(ca_critical={:?}, error={:?}, converged={})",
            self.ca_critical(),
            self.error(),
            self.converged()
        )
    }
}

/// Writes `bytes` to `path` whole or not at all: aside (`path.partial`), then renamed.
pub(crate) fn write_whole(path: &std::path::Path, bytes: &[u8]) -> PyResult<()> {
    let mut aside = path.to_path_buf().into_os_string();
    aside.push(".partial");
    std::fs::write(&aside, bytes)
        .and_then(|_| std::fs::rename(&aside, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&aside);
            PyOSError::new_err(format!("cannot write {}: {e}", path.display()))
        })
}
