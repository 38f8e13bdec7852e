//! Writing results: atomically (a temporary file in the same directory, renamed into place
//! when complete), so an interrupted run never leaves a truncated file that looks complete;
//! and to stdout without panicking when the reader goes away (`geardyn … | head`).

use std::io::Write;
use std::path::{Path, PathBuf};

pub mod timeseries;

use crate::error::{CliError, CliResult};

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> CliResult<()> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes).map_err(|source| io_error("write", path, source))?;
    file.commit()
}

/// A file written under a temporary name and renamed to its final name by [`AtomicFile::commit`].
/// Dropped without commit, the temporary file is removed.
pub struct AtomicFile {
    temp: tempfile::NamedTempFile,
    path: std::path::PathBuf,
}

impl AtomicFile {
    /// Opens a temporary file beside `path` (creating the directory if needed).
    pub fn create(path: &Path) -> CliResult<AtomicFile> {
        AtomicFile::create_with_suffix(path, ".partial")
    }

    /// As [`AtomicFile::create`], with the temporary name ending in `suffix`.
    pub fn create_with_suffix(path: &Path, suffix: &str) -> CliResult<AtomicFile> {
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        std::fs::create_dir_all(dir).map_err(|source| io_error("create directory", dir, source))?;
        let temp = tempfile::Builder::new()
            .prefix(".geardyn-")
            .suffix(suffix)
            .tempfile_in(dir)
            .map_err(|source| io_error("create a temporary file in", dir, source))?;
        Ok(AtomicFile { temp, path: path.to_path_buf() })
    }

    /// Path of the temporary file (for writers that open the file by name).
    pub fn temp_path(&self) -> &Path {
        self.temp.path()
    }

    /// Flushes and renames the file into place.
    pub fn commit(self) -> CliResult<()> {
        let path = self.path;
        let file = self.temp.as_file();
        file.sync_all().map_err(|source| io_error("write", &path, source))?;
        // A temporary file is created private (0600); a result is an ordinary file.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let readable = std::fs::Permissions::from_mode(0o644);
            file.set_permissions(readable).map_err(|source| io_error("write", &path, source))?;
        }
        self.temp.persist(&path).map_err(|e| io_error("write", &path, e.error))?;
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.temp.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.temp.flush()
    }
}

/// An I/O error about `path`.
pub fn io_error(action: &'static str, path: &Path, source: std::io::Error) -> CliError {
    CliError::Io { action, path: path.to_path_buf(), source }
}

/// Prints to stdout; a closed pipe ends the output quietly instead of panicking.
pub fn print_stdout(text: &str) {
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|_| out.flush());
}

/// `file` in `dir` as the user would type it: `--out out/` gives `out/timeseries.csv`, not
/// `out//timeseries.csv` (repeated and trailing separators and inner `.` dropped, a leading `./`
/// kept as typed).
pub fn shown(dir: &Path, file: impl AsRef<Path>) -> String {
    tidy(&dir.join(file))
}

/// A path as the user would type it (see [`shown`]).
pub fn tidy(path: &Path) -> String {
    path.components().collect::<PathBuf>().display().to_string()
}

/// The line `wrote a, b` naming the files a command wrote (see [`tidy`]); empty when none.
pub fn wrote(files: &[Option<&Path>]) -> String {
    let names: Vec<String> = files.iter().flatten().map(|p| tidy(p)).collect();
    if names.is_empty() {
        String::new()
    } else {
        format!("wrote {}\n", names.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shown_paths_have_no_doubled_or_trailing_separators() {
        assert_eq!(shown(Path::new("out/"), "timeseries.csv"), "out/timeseries.csv");
        assert_eq!(shown(Path::new("out//"), "timeseries.csv"), "out/timeseries.csv");
        assert_eq!(shown(Path::new("out"), "timeseries.csv"), "out/timeseries.csv");
        assert_eq!(shown(Path::new("./runs//a/"), "summary.json"), "./runs/a/summary.json");
        assert_eq!(shown(Path::new("/tmp/x/"), "k.png"), "/tmp/x/k.png");
        assert_eq!(tidy(Path::new("figs//k.png")), "figs/k.png");
        assert_eq!(tidy(Path::new("k.png")), "k.png");
    }

    #[test]
    fn an_atomic_write_leaves_only_the_file_readable_by_others() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/result.json");
        write_atomic(&path, b"{}").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"{}");
        let names: Vec<_> = std::fs::read_dir(path.parent().unwrap()).unwrap().collect();
        assert_eq!(names.len(), 1, "no temporary file left");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o644);
        }
    }

    #[test]
    fn an_uncommitted_file_disappears_and_the_target_is_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("timeseries.csv");
        std::fs::write(&path, "old complete file").unwrap();
        {
            let mut f = AtomicFile::create(&path).unwrap();
            f.write_all(b"half a ro").unwrap();
            // dropped without commit: an interrupted run
        }
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old complete file");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
