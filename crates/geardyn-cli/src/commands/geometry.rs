//! `geardyn geometry CASE [--json]`.

use std::path::Path;

use geardyn_case::geometry_report;

use crate::error::CliResult;
use crate::output::print_stdout;
use crate::report::geometry_text;

/// Prints the geometry report as a table or JSON.
pub fn run(path: &Path, overrides: &[String], json: bool) -> CliResult<()> {
    let loaded = geardyn_case::load::load_case(path, overrides)?;
    if loaded.case.is_train() {
        let reports = geardyn_case::train::per_mesh(&loaded, geometry_report)?;
        let heading = format!("geardyn geometry — {} (gear train)", path.display());
        crate::output::print_per_mesh(&heading, &reports, json, geometry_text);
        return Ok(());
    }
    let report = geometry_report(&loaded)?;
    if json {
        let text = serde_json::to_string_pretty(&report).expect("a report of finite numbers serialises");
        print_stdout(&format!("{text}\n"));
    } else {
        print_stdout(&format!("geardyn geometry — {}\n\n{}", path.display(), geometry_text(&report)));
    }
    Ok(())
}
