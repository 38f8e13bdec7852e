//! `geardyn._geardyn`: the compiled half of the Python package `geardyn` (SPEC §8).
//!
//! A thin edge over the library pipeline (`geardyn-case`): it converts Python values to the
//! case model and back, hands run channels to numpy without copying, and maps the pipeline's
//! errors to `geardyn.CaseError`. Nothing here computes physics.

use pyo3::prelude::*;

/// The compiled module.
#[pymodule]
fn _geardyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
