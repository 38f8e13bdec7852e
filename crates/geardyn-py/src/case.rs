//! `geardyn.Case`: a loaded case (the library's [`LoadedCase`]) — from a file, TOML text or a
//! dict, with `key.path=value` overrides exactly as the CLI's `--set`.

use std::path::PathBuf;

use geardyn_case::LoadedCase;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyMapping, PyString, PyTuple};

use crate::convert::{from_py, to_py};
use crate::errors::OrRaise;

/// A gear-pair case: the keys of SPEC §7 in engineering units (a case file's content).
#[pyclass(module = "geardyn", name = "Case", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyCase {
    pub loaded: LoadedCase,
}

/// Overrides given as a dict (typed values) or as `key=value` strings (CLI text).
enum Overrides {
    Text(Vec<String>),
    Values(Vec<(String, serde_json::Value)>),
}

fn overrides(set: Option<&Bound<'_, PyAny>>) -> PyResult<Overrides> {
    let Some(set) = set.filter(|s| !s.is_none()) else { return Ok(Overrides::Text(Vec::new())) };
    if let Ok(map) = set.cast::<PyMapping>() {
        let mut values = Vec::new();
        for item in map.items()?.iter() {
            let (key, value): (String, Bound<'_, PyAny>) = item.extract()?;
            let value = from_py(&value, &key)?;
            values.push((key, value));
        }
        return Ok(Overrides::Values(values));
    }
    if set.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(
            "overrides: give a dict {\"key.path\": value} or a list of \"key.path=value\" strings, not one string",
        ));
    }
    let text: Vec<String> = set.extract().map_err(|_| {
        PyTypeError::new_err(
            "overrides: give a dict {\"key.path\": value} or a list of \"key.path=value\" strings",
        )
    })?;
    Ok(Overrides::Text(text))
}

impl PyCase {
    fn applied(py: Python<'_>, loaded: LoadedCase, o: Overrides) -> PyResult<PyCase> {
        let loaded = match o {
            Overrides::Text(t) if t.is_empty() => loaded,
            Overrides::Text(t) => loaded.with_set(&t).or_raise(py)?,
            Overrides::Values(v) => loaded.with_values(&v).or_raise(py)?,
        };
        Ok(PyCase { loaded })
    }
}

#[pymethods]
impl PyCase {
    /// Reads a case file (TOML); `set` applies overrides as `--set` does: a dict
    /// `{"operating.speed_rpm": 3000}` or a list `["operating.speed_rpm=3000"]`.
    #[staticmethod]
    #[pyo3(signature = (path, set=None))]
    fn from_file(py: Python<'_>, path: PathBuf, set: Option<&Bound<'_, PyAny>>) -> PyResult<PyCase> {
        match overrides(set)? {
            // Text overrides go in with the file, so their errors read as the CLI's.
            Overrides::Text(t) => Ok(PyCase { loaded: LoadedCase::from_file(&path, &t).or_raise(py)? }),
            values => PyCase::applied(py, LoadedCase::from_file(&path, &[]).or_raise(py)?, values),
        }
    }

    /// A case from TOML text. `base_path` names it in messages and anchors the files it names
    /// (`[stiffness] file`); default `<toml>` in the working directory.
    #[staticmethod]
    #[pyo3(signature = (text, base_path=None, set=None))]
    fn from_toml(
        py: Python<'_>,
        text: &str,
        base_path: Option<PathBuf>,
        set: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyCase> {
        let path = base_path.unwrap_or_else(|| PathBuf::from("<toml>"));
        let loaded = LoadedCase::from_toml(text, path, &[]).or_raise(py)?;
        PyCase::applied(py, loaded, overrides(set)?)
    }

    /// A case from a dict with the sections and keys of a case file (what `to_dict` returns).
    #[staticmethod]
    #[pyo3(signature = (case, base_path=None))]
    fn from_dict(py: Python<'_>, case: &Bound<'_, PyAny>, base_path: Option<PathBuf>) -> PyResult<PyCase> {
        let value = from_py(case, "")?;
        let path = base_path.unwrap_or_else(|| PathBuf::from("<dict>"));
        let loaded = LoadedCase::from_value(value, path).or_raise(py)?;
        Ok(PyCase { loaded })
    }

    /// A new case with overrides applied, as the CLI's `--set`: a dict of key paths to values
    /// (`{"fault.0.fraction": 0.2}`) or a list of `"key.path=value"` strings.
    fn with_set(&self, py: Python<'_>, overrides: &Bound<'_, PyAny>) -> PyResult<PyCase> {
        PyCase::applied(py, self.loaded.clone(), self::overrides(Some(overrides))?)
    }

    /// The case as a dict (every key, defaults included; engineering units as in the file).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.loaded.to_value())
    }

    /// The case as TOML text (every key, defaults included); it reads back to the same case.
    fn to_toml(&self) -> String {
        self.loaded.to_toml()
    }

    /// The path the case was read from (or the name given to text and dicts).
    #[getter]
    fn path(&self) -> PathBuf {
        self.loaded.path.clone()
    }

    fn __repr__(&self) -> String {
        format!("<geardyn.Case {}>", self.loaded.path.display())
    }

    /// Pickling: the TOML text and the path (relative files are read from its directory).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rebuild = py.import("geardyn._geardyn")?.getattr("_case_from_state")?;
        let state = (self.loaded.to_toml(), self.loaded.path.clone());
        Ok((rebuild, state.into_pyobject(py)?))
    }
}

/// Rebuilds a pickled case (see `Case.__reduce__`).
#[pyfunction]
pub fn _case_from_state(py: Python<'_>, text: &str, path: PathBuf) -> PyResult<PyCase> {
    let loaded = LoadedCase::from_toml(text, path, &[]).or_raise(py)?;
    Ok(PyCase { loaded })
}
