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
        if json {
            let text = serde_json::to_string_pretty(&geardyn_case::train::per_mesh_json(&reports))
                .expect("a report of finite numbers serialises");
            print_stdout(&format!("{text}\n"));
        } else {
            let mut text = format!("geardyn geometry — {} (gear train)\n", path.display());
            for (name, r) in &reports {
                text.push_str(&format!("\nmesh {name}\n{}", geometry_text(r)));
            }
            print_stdout(&text);
        }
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
