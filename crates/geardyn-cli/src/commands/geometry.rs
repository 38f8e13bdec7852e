//! `geardyn geometry CASE [--json]`.

use std::path::Path;

use geardyn_case::geometry_report;

use crate::error::CliResult;
use crate::output::print_stdout;
use crate::report::geometry_text;

/// Prints the geometry report as a table or JSON.
pub fn run(path: &Path, overrides: &[String], json: bool) -> CliResult<()> {
    let loaded = geardyn_case::load::load_case(path, overrides)?;
    let report = geometry_report(&loaded)?;
    if json {
        let text = serde_json::to_string_pretty(&report).expect("a report of finite numbers serialises");
        print_stdout(&format!("{text}\n"));
    } else {
        print_stdout(&format!("geardyn geometry — {}\n\n{}", path.display(), geometry_text(&report)));
    }
    Ok(())
}
