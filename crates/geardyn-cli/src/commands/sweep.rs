//! `geardyn sweep CASE --vary KEY=LIST ... --out DIR [--jobs N] [--shard i/N]` (SPEC §7): every
//! case of the product is simulated as `simulate` would (without its time series) and one row
//! of summary scalars per case goes to `DIR/results.csv`. See [`crate::sweep`].

use std::path::Path;

use crate::case::Case;
use crate::commands::geometry::build as build_geometry;
use crate::commands::simulate::{prepare, summarize};
use crate::error::CliResult;
use crate::input::LoadedCase;
use crate::output::print_stdout;
use crate::sweep::{self, SweepOptions};

/// The summary scalars of a results row: paths into `summary.json`, also the column names.
pub const COLUMNS: &[&str] = &[
    "dte_m.mean",
    "dte_m.rms",
    "dte_m.peak_to_peak",
    "mesh_force_n.mean",
    "mesh_force_n.max",
    "mesh_force_n.min",
    "dynamic_factor",
    "stiffness.mean_n_per_m",
    "stiffness.max_reduction_percent",
    "indicators.rms",
    "indicators.peak",
    "indicators.crest_factor",
    "indicators.kurtosis",
    "indicators.fm0",
    "indicators.fm4",
    "indicators.m6a",
    "indicators.m8a",
    "indicators.na4",
    "indicators.energy_ratio",
    "solver.steps",
    "solver.rejected_steps",
    "solver.rhs_calls",
    "solver.events",
    "run.natural_frequency_hz",
];

/// Simulates one case and picks the [`COLUMNS`] out of its summary (missing or null ones stay
/// empty in the CSV).
fn run_case(case: &Case, path: &Path) -> Result<Vec<(String, f64)>, String> {
    let loaded = LoadedCase { case: case.clone(), path: path.to_path_buf() };
    let summary = build_geometry(&loaded)
        .and_then(|g| prepare(&loaded, g))
        .and_then(|p| summarize(case, &p))
        .map_err(|e| e.to_string())?;
    let json = serde_json::to_value(&summary).map_err(|e| e.to_string())?;
    Ok(COLUMNS
        .iter()
        .filter_map(|c| {
            let v = c.split('.').try_fold(&json, |v, k| v.get(k))?.as_f64()?;
            Some((c.to_string(), v))
        })
        .collect())
}

/// Runs the command and prints what it did; with `plot`, plots the results.
pub fn run(options: &SweepOptions, plot: Option<&Path>) -> CliResult<()> {
    let outcome = sweep::run(options, COLUMNS, &run_case)?;
    if let Some(file) = plot {
        let base = crate::input::load_case(&options.case, &options.overrides)?;
        let z1 = base.case.gear_pair()?.pinion.teeth;
        let keys: Vec<String> = options
            .varies
            .iter()
            .map(|v| v.split_once('=').map_or(v.as_str(), |(k, _)| k.trim()).to_string())
            .collect();
        crate::sweep_plot::plot_results(&outcome.results, file, &keys, z1)?;
    }
    print_stdout(&format!(
        "geardyn sweep — {}: {} cases run now ({} ok, {} failed), {} already done; {} rows in {}\n",
        options.case.display(),
        outcome.ok + outcome.failed,
        outcome.ok,
        outcome.failed,
        outcome.skipped,
        outcome.rows,
        crate::output::tidy(&outcome.results)
    ));
    print_stdout(&crate::output::wrote(&[plot]));
    Ok(())
}
