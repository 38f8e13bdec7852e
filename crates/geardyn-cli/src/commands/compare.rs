//! `geardyn compare RUN_DIR RUN_DIR... [--json] [--plot FILE.png|svg]`: the indicators of
//! several `simulate` runs side by side (healthy against cracked), the trend of each over the
//! runs in the order given, and with `--plot` one figure: overlaid TSAs, overlaid order spectra
//! of the TSAs and the crack-severity panels (each indicator against the stiffness reduction,
//! or the run number, normalised).
//!
//! The table comes from each run's `summary.json`; the plot repeats each run's analysis on its
//! `timeseries.csv` with the settings recorded in `summary.json` → `analysis` (same resampling,
//! same seeded noise), so the curves are those the indicators were computed from.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::error::{CliError, CliResult};
use crate::output::{io_error, print_stdout};
use geardyn_case::analysis::{RunAnalysis, RunAnalyzer};

use crate::report::compare::{compare, to_text, Run, INDICATORS};

/// Runs the command.
pub fn run(dirs: &[PathBuf], json: bool, plot: Option<&Path>) -> CliResult<()> {
    if let Some(p) = plot {
        crate::plot::compare::check_extension(p)?;
    }
    let runs = dirs.iter().map(|d| read_run(d)).collect::<CliResult<Vec<Run>>>()?;
    let comparison = compare(runs);
    if json {
        let text = serde_json::to_string_pretty(&comparison).expect("a comparison of numbers serialises");
        print_stdout(&format!("{text}\n"));
    } else {
        print_stdout(&to_text(&comparison));
    }
    if let Some(path) = plot {
        let analyses = comparison.runs.iter().map(reanalyse).collect::<CliResult<Vec<RunAnalysis>>>()?;
        crate::plot::compare::save(&comparison, &analyses, path)?;
        if !json {
            print_stdout(&format!("wrote {}\n", crate::output::tidy(path)));
        }
    }
    Ok(())
}

/// Reads `DIR/summary.json`; errors say which file is missing or incomplete and what to run.
pub fn read_run(dir: &Path) -> CliResult<Run> {
    let file = dir.join("summary.json");
    let missing = |what: String| {
        CliError::usage(format!(
            "`{}` {what}; `geardyn compare` reads the run directories that `geardyn simulate CASE --out {}` writes: run that first",
            file.display(),
            dir.display()
        ))
    };
    if !dir.is_dir() {
        return Err(CliError::usage(format!(
            "`{}` is not a directory; give the --out directories of `geardyn simulate` runs",
            dir.display()
        )));
    }
    let text = match std::fs::read_to_string(&file) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(missing("does not exist".into())),
        Err(e) => return Err(io_error("read", &file, e)),
    };
    let summary: Value = serde_json::from_str(&text)
        .map_err(|e| missing(format!("is not valid JSON ({e}); it may be from an interrupted run")))?;
    let warnings: Vec<String> = summary["analysis"]["warnings"]
        .as_array()
        .map(|a| a.iter().filter_map(|w| w.as_str().map(String::from)).collect())
        .unwrap_or_default();
    let indicators = summary.get("indicators").cloned().ok_or_else(|| {
        let why = warnings.iter().find(|w| w.starts_with("indicators omitted")).cloned();
        missing(format!(
            "has no `indicators` ({})",
            why.unwrap_or_else(|| "written by a geardyn without the signal analysis".into())
        ))
    })?;
    let analysis = summary.get("analysis").and_then(|a| serde_json::from_value(a.clone()).ok());
    Ok(Run {
        name: dir.file_name().map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into_owned()),
        dir: dir.to_path_buf(),
        stiffness_reduction_percent: summary["stiffness"]["max_reduction_percent"].as_f64(),
        indicators,
        warnings,
        analysis,
    })
}

/// Repeats a run's analysis on its `timeseries.csv` with the settings in its summary.
fn reanalyse(run: &Run) -> CliResult<RunAnalysis> {
    let file = run.dir.join("timeseries.csv");
    let Some(settings) = &run.analysis else {
        return Err(CliError::usage(format!(
            "`{}` has no `analysis` settings; re-run `geardyn simulate CASE --out {}` to plot it",
            run.dir.join("summary.json").display(),
            run.dir.display()
        )));
    };
    if !file.is_file() {
        return Err(CliError::usage(format!(
            "`{}` does not exist; `compare --plot` draws the runs from their time series: re-run \
             `geardyn simulate CASE --out {}`",
            file.display(),
            run.dir.display()
        )));
    }
    let again = if settings.signal.is_dte() {
        let names = ["theta1_rad", "omega1_rad_s", "dte_m", "dte_rate_m_s"];
        let c = crate::case::columns::read_columns(&file, &names)?;
        let mut analyzer = RunAnalyzer::new(settings.settings_only(), c[0].len())?;
        for (((theta, omega), dte), rate) in c[0].iter().zip(&c[1]).zip(&c[2]).zip(&c[3]) {
            analyzer.push(*theta, *omega, *dte, *rate);
        }
        analyzer.finish()
    } else {
        // Another column: its rate by central differences, as `simulate` analysed it.
        let names = ["theta1_rad", "omega1_rad_s", settings.signal.0.as_str()];
        let c = crate::case::columns::read_columns(&file, &names)?;
        let mut analyzer = RunAnalyzer::new(settings.settings_only(), c[0].len())?;
        let mut d = geardyn_case::analysis::DifferencedSignal::new(1.0 / settings.sample_rate_hz);
        for ((theta, omega), v) in c[0].iter().zip(&c[1]).zip(&c[2]) {
            d.push(&mut analyzer, *theta, *omega, *v);
        }
        d.finish(&mut analyzer);
        analyzer.finish()
    };
    if let Some(name) = first_mismatch(&run.indicators, &again) {
        eprintln!(
            "warning: `{}` does not reproduce `{}` ({name} differs): the files are from different runs; \
             the plot shows the time series",
            file.display(),
            run.dir.join("summary.json").display()
        );
    }
    Ok(again)
}

/// The first indicator whose value in `summary` differs (relative 1e-9) from the repeated
/// analysis; the time series is written in shortest round-trip form, so a matching pair agrees
/// to the last bit.
fn first_mismatch(summary: &Value, again: &RunAnalysis) -> Option<&'static str> {
    let again = serde_json::to_value(again.indicators?).ok()?;
    INDICATORS.iter().copied().find(|name| match (summary[*name].as_f64(), again[*name].as_f64()) {
        (Some(a), Some(b)) => (a - b).abs() > 1e-9 * a.abs().max(b.abs()),
        (a, b) => a.is_some() != b.is_some(),
    })
}
