//! The module functions: the library pipeline called from Python, its results converted to
//! dicts and arrays. Each run releases the GIL while it integrates (`Python::detach`), so
//! threads run cases side by side.

use geardyn_case::sweep::{expand, parse_vary};
use geardyn_case::{
    friction_study, geometry_report, prepare, simulate_recorded, stiffness_study, LoadedCase, SUMMARY_COLUMNS,
};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Serialize;

use crate::case::PyCase;
use crate::convert::to_py;
use crate::errors::OrRaise;
use crate::run::PyRun;

fn report_to_py<'py>(py: Python<'py>, report: &impl Serialize) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(report)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("report does not serialise: {e}")))?;
    to_py(py, &value)
}

/// The geometry of the pair, as `geardyn geometry --json` (SI units: m, kg, kg m², Hz, s).
#[pyfunction]
pub fn geometry<'py>(py: Python<'py>, case: &PyCase) -> PyResult<Bound<'py, PyAny>> {
    let report = geometry_report(&case.loaded).or_raise(py)?;
    report_to_py(py, &report)
}

/// The mesh stiffness report, as `geardyn stiffness --json` (N/m), plus `"curve"`: k(θ1) over
/// the span as float64 arrays `theta1_rad`, `k_n_per_m`, `pairs`, `k_slot{i}_n_per_m` (the
/// columns of `geardyn stiffness --out`). `revolutions`: the span in pinion revolutions
/// (default one, or one gear revolution when a gear tooth is faulty).
#[pyfunction]
#[pyo3(signature = (case, revolutions=None))]
pub fn stiffness<'py>(
    py: Python<'py>,
    case: &PyCase,
    revolutions: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let loaded = &case.loaded;
    let (study, curve) = py
        .detach(|| {
            stiffness_study(loaded, revolutions).map(|s| {
                let curve = s.curve();
                (s.report, curve)
            })
        })
        .or_raise(py)?;
    let report = report_to_py(py, &study)?;
    let arrays = PyDict::new(py);
    for (name, values) in curve.columns() {
        arrays.set_item(name, values.to_vec().into_pyarray(py))?;
    }
    report.set_item("curve", arrays)?;
    Ok(report)
}

/// The flank friction over one engagement at the nominal speed and torque, as
/// `geardyn friction --json` (μ, v_s in m/s, forces in N, torques in N m, power in W, the mesh
/// efficiency and the Niemann/ISO loss factor H_V).
#[pyfunction]
pub fn friction<'py>(py: Python<'py>, case: &PyCase) -> PyResult<Bound<'py, PyAny>> {
    let loaded = &case.loaded;
    let report = py.detach(|| friction_study(loaded).map(|s| s.report)).or_raise(py)?;
    report_to_py(py, &report)
}

/// Simulates the case (as `geardyn simulate`) and returns the run: every channel in memory as
/// float64 arrays, the summary as summary.json. The GIL is released while it integrates.
#[pyfunction]
pub fn simulate(py: Python<'_>, case: &PyCase) -> PyResult<PyRun> {
    let loaded = &case.loaded;
    let (run, recording) = py.detach(|| prepare(loaded).and_then(|p| simulate_recorded(&p))).or_raise(py)?;
    let summary = serde_json::to_value(&run.summary)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("summary does not serialise: {e}")))?;
    let names = recording.channels.iter().map(|c| c.name.clone()).collect();
    let units = recording.channels.iter().map(|c| c.unit.to_string()).collect();
    PyRun::new(py, summary, names, units, recording.data)
}

/// Case ids with the (key, value text) overrides of each case.
type SweepPlan = Vec<(String, Vec<(String, String)>)>;

/// The plan of a sweep: `[(case_id, [(key, value text), ...]), ...]` for `--vary`-style
/// arguments (`"key=v1,v2"`, `"key=start:stop:count"`), the first varying slowest.
#[pyfunction]
pub fn _sweep_plan(py: Python<'_>, vary: Vec<String>) -> PyResult<SweepPlan> {
    let varies = vary.iter().map(|v| parse_vary(v)).collect::<Result<Vec<_>, _>>().or_raise(py)?;
    Ok(expand(&varies).into_iter().map(|c| (c.id, c.values)).collect())
}

/// One case of a sweep: the base case with the case's values set, simulated without keeping
/// samples. Returns `(status, [(column, value)], error)`: `("ok", scalars, None)` or
/// `("failed", [], message)` — a failing case is a row, not an exception.
#[pyfunction]
pub fn _sweep_case(
    py: Python<'_>,
    case: &PyCase,
    values: Vec<(String, String)>,
) -> (&'static str, Vec<(&'static str, f64)>, Option<String>) {
    let loaded = &case.loaded;
    py.detach(|| match run_sweep_case(loaded, &values) {
        Ok(scalars) => ("ok", scalars, None),
        Err(message) => ("failed", Vec::new(), Some(message.replace('\n', " "))),
    })
}

fn run_sweep_case(
    base: &LoadedCase,
    values: &[(String, String)],
) -> Result<Vec<(&'static str, f64)>, String> {
    let sets: Vec<String> = values.iter().map(|(k, v)| format!("{k}={v}")).collect();
    let outcome = std::panic::catch_unwind(|| {
        let loaded = base.with_set(&sets)?;
        let prepared = prepare(&loaded)?;
        geardyn_case::simulate(&prepared)
    })
    .map_err(|_| "internal error (panic) in this case; please report it".to_string())?;
    let run = outcome.map_err(|e| e.to_string())?;
    Ok(run.summary.scalars().into_iter().filter_map(|(name, v)| v.map(|v| (name, v))).collect())
}

/// The summary scalars of a sweep row, in column order (the columns of results.csv after the
/// varied keys).
pub fn sweep_columns() -> Vec<&'static str> {
    SUMMARY_COLUMNS.to_vec()
}
