//! `geardyn.dataset`'s compiled half: a data set planned by the library from a spec
//! ([`geardyn_case::dataset::Dataset`]), whose chunks of records run with the GIL released and
//! come back as the Parquet bytes the CLI writes to `DIR/data/part-NNNNNN.parquet` (the same
//! bytes; `pyarrow` reads them).

use std::path::PathBuf;
use std::sync::Arc;

use geardyn_case::dataset::plan::chunk_of;
use geardyn_case::dataset::Dataset;
use geardyn_case::CaseResult;
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::convert::to_py;
use crate::errors::OrRaise;

/// A planned data set (`geardyn._geardyn.DatasetPlan`).
#[pyclass(name = "DatasetPlan", module = "geardyn._geardyn", frozen)]
pub struct PyDataset {
    inner: Arc<Dataset>,
}

#[pymethods]
impl PyDataset {
    /// A data set from a spec file (`path`), or from spec text whose base case is relative to
    /// `root` (`text`, `root`).
    #[staticmethod]
    #[pyo3(signature = (path=None, text=None, root=None))]
    fn load(
        py: Python<'_>,
        path: Option<PathBuf>,
        text: Option<String>,
        root: Option<PathBuf>,
    ) -> PyResult<Self> {
        let ds = match (path, text) {
            (Some(p), None) => py.detach(|| Dataset::from_file(&p)),
            (None, Some(t)) => {
                let anchor = root.unwrap_or_else(|| PathBuf::from(".")).join("<spec>");
                py.detach(|| Dataset::from_toml(&t, &anchor))
            }
            _ => return Err(pyo3::exceptions::PyTypeError::new_err("give a spec path or spec text")),
        }
        .or_raise(py)?;
        let ds = py.detach(|| ds.preflight().map(|_| ds)).or_raise(py)?;
        Ok(PyDataset { inner: Arc::new(ds) })
    }

    /// Number of records.
    #[getter]
    fn records(&self) -> usize {
        self.inner.records.len()
    }

    /// Number of chunks (Parquet files of the CLI).
    #[getter]
    fn chunks(&self) -> u64 {
        (self.inner.records.len() as u64).div_ceil(u64::from(self.inner.spec.records_per_chunk))
    }

    /// The manifest (`dataset.json`) as a dict.
    fn manifest<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.manifest())
    }

    /// Runs the records of chunk `c` (GIL released) and returns its Parquet bytes.
    fn run_chunk<'py>(&self, py: Python<'py>, c: u64) -> PyResult<Bound<'py, PyBytes>> {
        let ds = self.inner.clone();
        let per_chunk = ds.spec.records_per_chunk;
        let bytes = py
            .detach(move || -> CaseResult<Vec<u8>> {
                let mine: Vec<_> = ds.records.iter().filter(|r| chunk_of(r.index, per_chunk) == c).collect();
                let records = ds.run_records(&mine)?;
                Ok(ds.encode(&records))
            })
            .or_raise(py)?;
        Ok(PyBytes::new(py, &bytes))
    }
}
