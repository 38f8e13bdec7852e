//! `geardyn.CaseError`: the library's [`CaseError`] as a Python `ValueError` subclass (defined in
//! `geardyn/_errors.py`) with `.key`, `.value`, `.rule`, `.fix` and `.kind`. The message is the
//! library's text, the one the CLI prints.

use geardyn_case::CaseError;
use pyo3::prelude::*;

/// A `geardyn.CaseError` for a library error.
pub fn case_error(py: Python<'_>, e: &CaseError) -> PyErr {
    let (kind, value, rule, fix) = match e {
        CaseError::Io { .. } => ("io", None, None, None),
        CaseError::Parse { .. } => ("parse", None, None, None),
        CaseError::Override { .. } => ("override", None, None, None),
        CaseError::Invalid(k) => {
            ("invalid", Some(k.value.as_str()), Some(k.rule.as_str()), Some(k.fix.as_str()))
        }
        CaseError::Model { .. } => ("model", None, None, None),
        CaseError::Usage(_) => ("usage", None, None, None),
    };
    let build = || -> PyResult<PyErr> {
        let class = py.import("geardyn._errors")?.getattr("CaseError")?;
        let instance = class.call1((e.to_string(), e.key(), value, rule, fix, kind))?;
        Ok(PyErr::from_value(instance))
    };
    build().unwrap_or_else(|failure| failure)
}

/// Maps a library result to a Python result.
pub trait OrRaise<T> {
    /// `Err(CaseError)` → a raised `geardyn.CaseError`.
    fn or_raise(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> OrRaise<T> for Result<T, CaseError> {
    fn or_raise(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|e| case_error(py, &e))
    }
}
