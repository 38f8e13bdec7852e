//! Numeric columns of a CSV file with a header row (a measured signal for `analyze`, a run's
//! `timeseries.csv` for `compare`).

use std::path::Path;

use crate::error::{CliError, CliResult};
use crate::limits::{is_too_large, too_large, BoundedReader, MAX_SIGNAL_FILE_BYTES, MAX_SIGNAL_LINE_BYTES};
use crate::output::io_error;

/// Reads the named columns of a CSV file with a header row, as numbers. Errors name the file,
/// the line and the column; an unknown column lists the columns there are.
pub fn read_columns(path: &Path, names: &[&str]) -> CliResult<Vec<Vec<f64>>> {
    let file = std::fs::File::open(path).map_err(|source| io_error("read", path, source))?;
    let file = BoundedReader::new(file, MAX_SIGNAL_FILE_BYTES, MAX_SIGNAL_LINE_BYTES);
    let mut reader =
        csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).flexible(true).from_reader(file);
    let bad = |message: String| {
        if is_too_large(&message) {
            too_large(path, MAX_SIGNAL_FILE_BYTES, Some(MAX_SIGNAL_LINE_BYTES))
        } else {
            CliError::usage(format!("`{}`: {message}", path.display()))
        }
    };
    let header = reader.headers().map_err(|e| bad(format!("cannot read the header row: {e}")))?.clone();
    let mut index = Vec::with_capacity(names.len());
    for name in names {
        match header.iter().position(|h| h == *name) {
            Some(i) => index.push(i),
            None => {
                let list: Vec<&str> = header.iter().collect();
                return Err(bad(format!("no column `{name}`; the columns are: {}", list.join(", "))));
            }
        }
    }
    let mut columns = vec![Vec::new(); names.len()];
    for record in reader.records() {
        let record = record.map_err(|e| bad(format!("cannot read a row: {e}")))?;
        let line = record.position().map(|p| p.line()).unwrap_or(0);
        for ((column, &i), name) in columns.iter_mut().zip(&index).zip(names) {
            let cell = record.get(i).unwrap_or("");
            match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => column.push(v),
                _ => {
                    return Err(bad(format!(
                    "line {line}, column `{name}`: `{cell}` is not a finite number; fix or remove that row"
                )))
                }
            }
        }
    }
    if columns[0].is_empty() {
        return Err(bad(
            "the file has a header row but no data rows; give at least one revolution of samples".into(),
        ));
    }
    Ok(columns)
}
