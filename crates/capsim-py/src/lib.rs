//! capsim's Python module, `capsim._capsim` (re-exported by the package `capsim`): a problem
//! built from keywords with the command line's validation (`capsim_front::keys`), its steady
//! state, transient, branch and critical capillary number, and the results as objects with
//! numpy arrays. Every computation runs with the GIL released and stops at Ctrl-C
//! (`compute::without_gil`).
//!
//! Units as everywhere in capsim: lengths in d (the radius of the sphere of equal volume),
//! times in 1/G, tensions in E_s (γ for a drop), loads in E_s/d.

mod compute;
mod fit;
mod keys;
mod lut;
mod passage;
mod problem;
mod problem3d;
mod results;
mod tube;

use pyo3::prelude::*;

#[pymodule]
fn _capsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<problem::Problem>()?;
    m.add_class::<results::State>()?;
    m.add_class::<results::SteadyState>()?;
    m.add_class::<results::Transient>()?;
    m.add_class::<results::Branch>()?;
    m.add_class::<results::Critical>()?;
    m.add_class::<fit::Fit>()?;
    m.add_class::<problem3d::Problem3d>()?;
    m.add_class::<problem3d::Run3d>()?;
    m.add_class::<problem3d::Steady3d>()?;
    m.add_class::<problem3d::Fold3d>()?;
    m.add_class::<problem3d::FoldStudy3d>()?;
    m.add_class::<tube::Tube>()?;
    m.add_class::<passage::Passage>()?;
    m.add_class::<lut::Lut>()?;
    m.add_class::<tube::TubeCritical>()?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(tube::tube, m)?)?;
    m.add_function(wrap_pyfunction!(tube::check_tube_keys, m)?)?;
    m.add_function(wrap_pyfunction!(passage::passage, m)?)?;
    m.add_function(wrap_pyfunction!(lut::lut, m)?)?;
    m.add_function(wrap_pyfunction!(tube::tube_critical, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("__commit__", env!("CAPSIM_COMMIT"))?;
    Ok(())
}
