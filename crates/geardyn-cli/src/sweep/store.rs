//! The sweep directory: a manifest that pins what the sweep is, one result file per finished
//! case (written atomically the moment the case ends, so a killed sweep loses nothing and a
//! re-run skips what is done), and `results.csv` assembled from those files.
//!
//! ```text
//! DIR/sweep.json            manifest: case text, base overrides, variations
//! DIR/cases/c000123.json    one finished case: its values, status, error, summary scalars
//! DIR/results.csv           all finished cases of this run (shard: results-shard-I-of-N.csv)
//! ```

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{CliError, CliResult};
use crate::limits::{read_text_bounded, MAX_CASE_FILE_BYTES};
use crate::output::{io_error, write_atomic, write_atomic_new};
use geardyn_case::sweep::{PlannedCase, Shard, Vary};

/// What a sweep is: a re-run into the same directory must match it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The case file's path as given.
    pub case_file: String,
    /// The case file's text.
    pub case_text: String,
    /// `--set` overrides applied to every case.
    pub overrides: Vec<String>,
    /// The variations.
    pub varies: Vec<Vary>,
}

/// The result of one case (the library's row of `results.csv`).
pub use geardyn_case::sweep::SweepRow as CaseResult;

/// An open sweep directory, locked for this process while it is open.
#[derive(Debug)]
pub struct SweepDir {
    root: PathBuf,
    /// `DIR/.lock`, held with an exclusive advisory lock (flock): released by the kernel when the
    /// process ends, however it ends, so a killed sweep leaves no lock behind.
    _lock: std::fs::File,
}

impl SweepDir {
    /// Opens (or starts) the sweep in `root`. A directory holding a different sweep, or that
    /// another running sweep holds, is an error.
    pub fn open(root: &Path, manifest: &Manifest) -> CliResult<SweepDir> {
        let cases = root.join("cases");
        std::fs::create_dir_all(&cases).map_err(|e| io_error("create directory", &cases, e))?;
        let lock = lock_folder(root, "geardyn sweep", "sweep")?;
        let path = root.join("sweep.json");
        let text = serde_json::to_string_pretty(manifest).expect("manifest serialises");
        // Created only if absent (atomic): of two sweeps started together, one creates it and
        // the other finds it, whatever the order.
        if !write_atomic_new(&path, text.as_bytes())? {
            check_same_sweep(root, &path, manifest)?;
        }
        Ok(SweepDir { root: root.to_path_buf(), _lock: lock })
    }

    fn case_path(&self, id: &str) -> PathBuf {
        self.root.join("cases").join(format!("{id}.json"))
    }

    /// Whether the case has a stored result.
    pub fn is_done(&self, id: &str) -> bool {
        self.case_path(id).exists()
    }

    /// Stores a case's result atomically.
    pub fn record(&self, result: &CaseResult) -> CliResult<()> {
        let text = serde_json::to_string(result).expect("result serialises");
        write_atomic(&self.case_path(&result.id), text.as_bytes())
    }

    /// Reads the stored result of a case, if any.
    pub fn load(&self, id: &str) -> CliResult<Option<CaseResult>> {
        let path = self.case_path(id);
        match std::fs::read_to_string(&path) {
            Ok(text) => serde_json::from_str(&text).map(Some).map_err(|e| {
                CliError::usage(format!(
                    "`{}` is damaged ({e}); delete it to re-run that case",
                    path.display()
                ))
            }),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(io_error("read", &path, e)),
        }
    }

    /// The results file of a shard: `results.csv` for the whole sweep.
    pub fn results_path(&self, shard: Shard) -> PathBuf {
        if shard == Shard::ALL {
            self.root.join("results.csv")
        } else {
            self.root.join(format!("results-shard-{}-of-{}.csv", shard.index, shard.count))
        }
    }

    /// Writes the results CSV of the shard's finished cases, in case order. Columns:
    /// `case_id, status, <varied keys…>, <columns…>, error`: the same header for every shard,
    /// so shard files concatenate (without their first lines) into the whole. Returns
    /// (path, rows, the rows whose case failed).
    pub fn assemble(
        &self,
        planned: &[PlannedCase],
        shard: Shard,
        varies: &[Vary],
        columns: &[&str],
    ) -> CliResult<(PathBuf, usize, Vec<CaseResult>)> {
        let mut results = Vec::new();
        for case in planned.iter().filter(|c| shard.contains(c.index)) {
            if let Some(r) = self.load(&case.id)? {
                results.push(r);
            }
        }
        let mut w = csv::Writer::from_writer(Vec::new());
        let header = geardyn_case::sweep::results_header(varies, columns);
        w.write_record(&header).expect("in-memory CSV");
        for r in &results {
            let mut row = vec![r.id.clone(), r.status.clone()];
            row.extend(r.values.iter().map(|(_, v)| v.clone()));
            for name in columns {
                let v = r.scalars.iter().find(|(n, _)| n == name).map(|(_, v)| format!("{v:e}"));
                row.push(v.unwrap_or_default());
            }
            row.push(r.error.clone().unwrap_or_default());
            w.write_record(&row).expect("in-memory CSV");
        }
        let bytes = w.into_inner().expect("in-memory CSV");
        let path = self.results_path(shard);
        write_atomic(&path, &bytes)?;
        let rows = results.len();
        let failed = results.into_iter().filter(|r| r.status != "ok").collect();
        Ok((path, rows, failed))
    }
}

/// Takes the exclusive lock of an output folder (`geardyn sweep`'s, `geardyn dataset`'s), or
/// says which run holds it.
pub fn lock_folder(root: &Path, command: &str, what: &str) -> CliResult<std::fs::File> {
    use fs4::fs_std::FileExt;
    let path = root.join(".lock");
    let file = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .read(true)
        .write(true)
        .open(&path)
        .map_err(|e| io_error("create the lock file", &path, e))?;
    match file.try_lock_exclusive() {
        Ok(true) => Ok(file),
        Ok(false) => Err(CliError::usage(format!(
            "`{}` is in use by another running `{command}` (it holds `{}`); wait for it to end, \
             or give this {what} another --out directory (to split one {what} over several processes \
             use --shard i/N with one --out each)",
            root.display(),
            path.display()
        ))),
        Err(e) => Err(io_error("lock", &path, e)),
    }
}

/// The manifest in `path` must be this sweep's.
fn check_same_sweep(root: &Path, path: &Path, manifest: &Manifest) -> CliResult<()> {
    let text = read_text_bounded(path, MAX_CASE_FILE_BYTES * 4, "read")?;
    let existing: Manifest = serde_json::from_str(&text).map_err(|e| {
        CliError::usage(format!(
            "`{}` is not a geardyn sweep manifest ({e}); use another --out",
            path.display()
        ))
    })?;
    if existing != *manifest {
        return Err(CliError::usage(format!(
            "`{}` holds a different sweep (case file, --set or --vary differ); resume it with the \
             same arguments, or use a new --out directory",
            root.display()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use geardyn_case::sweep::expand;

    fn manifest() -> Manifest {
        Manifest {
            case_file: "c.toml".into(),
            case_text: "x".into(),
            overrides: vec![],
            varies: vec![Vary { key: "a.b".into(), values: vec!["1".into(), "2".into(), "3".into()] }],
        }
    }

    fn result(case: &PlannedCase, ok: bool) -> CaseResult {
        CaseResult {
            index: case.index,
            id: case.id.clone(),
            values: case.values.clone(),
            status: if ok { "ok" } else { "failed" }.into(),
            error: (!ok).then(|| "contact ratio, with a comma".into()),
            scalars: if ok { vec![("dte_rms_m".into(), 1e-6 * case.index as f64)] } else { vec![] },
        }
    }

    #[test]
    fn results_are_assembled_in_order_with_failures_recorded() {
        let dir = tempfile::tempdir().unwrap();
        let m = manifest();
        let store = SweepDir::open(dir.path(), &m).unwrap();
        let planned = expand(&m.varies);
        store.record(&result(&planned[2], true)).unwrap();
        store.record(&result(&planned[0], false)).unwrap();
        assert!(store.is_done("c000002") && !store.is_done("c000001"));
        let (path, rows, failed) = store.assemble(&planned, Shard::ALL, &m.varies, &["dte_rms_m"]).unwrap();
        assert_eq!((rows, failed.len()), (2, 1));
        assert_eq!(failed[0].id, "c000000");
        let text = std::fs::read_to_string(path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "case_id,status,a.b,dte_rms_m,error");
        assert_eq!(lines[1], "c000000,failed,1,,\"contact ratio, with a comma\"");
        assert_eq!(lines[2], "c000002,ok,3,2e-6,");
    }

    #[test]
    fn a_different_sweep_in_the_same_directory_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        SweepDir::open(dir.path(), &manifest()).unwrap();
        SweepDir::open(dir.path(), &manifest()).expect("the same sweep resumes");
        let mut other = manifest();
        other.overrides.push("pinion.teeth=20".into());
        let e = SweepDir::open(dir.path(), &other).unwrap_err().to_string();
        assert!(e.contains("holds a different sweep"), "{e}");
    }

    #[test]
    fn a_folder_held_by_a_running_sweep_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let held = SweepDir::open(dir.path(), &manifest()).unwrap();
        let e = SweepDir::open(dir.path(), &manifest()).unwrap_err().to_string();
        assert!(e.contains("in use by another running `geardyn sweep`") && e.contains(".lock"), "{e}");
        drop(held);
        SweepDir::open(dir.path(), &manifest()).expect("free again once the first one ends");
    }
}
