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

use serde::Serialize;
use serde_json::Value;

use crate::error::{CliError, CliResult};
use crate::output::{io_error, print_stdout};
use geardyn_case::analysis::{AnalysisSummary, RunAnalysis, RunAnalyzer};

/// The indicators compared, in table order (keys of `summary.json` → `indicators`).
pub const INDICATORS: &[&str] = &[
    "rms",
    "peak",
    "peak_to_peak",
    "crest_factor",
    "kurtosis",
    "fm0",
    "fm4",
    "m6a",
    "m8a",
    "na4",
    "energy_ratio",
    "sideband_level",
];

/// One run as read from its directory.
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    /// The directory.
    pub dir: PathBuf,
    /// Its last path component.
    pub name: String,
    /// `stiffness.max_reduction_percent` of the summary: the fault's severity.
    pub stiffness_reduction_percent: Option<f64>,
    /// `summary.json` → `indicators` (null for undefined ones).
    pub indicators: Value,
    /// `summary.json` → `analysis` → `warnings`.
    pub warnings: Vec<String>,
    #[serde(skip)]
    analysis: Option<AnalysisSummary>,
}

/// How an indicator develops over the runs, in the order given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Trend {
    /// Defined in every run and strictly increasing.
    Rising,
    /// Strictly increasing over the runs where it is defined (at least two), null in others.
    RisingWhereDefined,
    /// Defined in every run and strictly decreasing.
    Falling,
    /// Anything else.
    Mixed,
}

/// One indicator across the runs.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// Indicator key.
    pub name: &'static str,
    /// Its value per run (None: null or missing).
    pub values: Vec<Option<f64>>,
    /// Value over the first run's (None when either is undefined or the first is 0).
    pub ratio_to_first: Vec<Option<f64>>,
    /// Trend over the runs.
    pub trend: Trend,
}

/// The JSON of `geardyn compare`.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// The runs, in the order given.
    pub runs: Vec<Run>,
    /// One row per indicator.
    pub indicators: Vec<Row>,
}

/// Runs the command.
pub fn run(dirs: &[PathBuf], json: bool, plot: Option<&Path>) -> CliResult<()> {
    if let Some(p) = plot {
        crate::compare_plot::check_extension(p)?;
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
        crate::compare_plot::save(&comparison, &analyses, path)?;
        if !json {
            print_stdout(&format!("wrote {}\n", path.display()));
        }
    }
    Ok(())
}

/// Reads `DIR/summary.json`; errors say which file is missing or incomplete and what to run.
pub fn read_run(dir: &Path) -> CliResult<Run> {
    let file = dir.join("summary.json");
    let missing = |what: String| {
        CliError::Usage(format!(
            "`{}` {what}; `geardyn compare` reads the run directories that `geardyn simulate CASE --out {}` writes: run that first",
            file.display(),
            dir.display()
        ))
    };
    if !dir.is_dir() {
        return Err(CliError::Usage(format!(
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

/// The rows of a set of runs.
pub fn compare(runs: Vec<Run>) -> Comparison {
    let indicators = INDICATORS
        .iter()
        .map(|&name| {
            let values: Vec<Option<f64>> = runs.iter().map(|r| r.indicators[name].as_f64()).collect();
            let first = values.first().copied().flatten().filter(|v| *v != 0.0);
            let ratio_to_first = values.iter().map(|v| Some((*v)? / first?)).collect();
            Row { name, trend: trend(&values), values, ratio_to_first }
        })
        .collect();
    Comparison { runs, indicators }
}

/// The trend of values in order (see [`Trend`]).
pub fn trend(values: &[Option<f64>]) -> Trend {
    let defined: Vec<f64> = values.iter().flatten().copied().collect();
    let rising = defined.windows(2).all(|w| w[1] > w[0]);
    let falling = defined.windows(2).all(|w| w[1] < w[0]);
    let all = defined.len() == values.len();
    match (all, defined.len() >= 2, rising, falling) {
        (true, true, true, _) => Trend::Rising,
        (false, true, true, _) => Trend::RisingWhereDefined,
        (true, true, _, true) => Trend::Falling,
        _ => Trend::Mixed,
    }
}

/// A readable table: one column per run, the ratio to the first run in parentheses.
pub fn to_text(c: &Comparison) -> String {
    let mut s = format!(
        "geardyn compare — {} runs: indicators of the DTE's time-synchronous average (FM4, M6A, M8A, \
         energy ratio on the difference signal, NA4 on the residual); (×r) = ratio to the first run\n\n",
        c.runs.len()
    );
    let width = c.runs.iter().map(|r| r.name.chars().count()).max().unwrap_or(0).max(20) + 2;
    s.push_str(&format!("{:<24}", "run"));
    for r in &c.runs {
        s.push_str(&format!("{:>width$}", r.name));
    }
    s.push_str(&format!("{:>14}\n", "trend"));
    s.push_str(&format!("{:<24}", "stiffness reduction %"));
    for r in &c.runs {
        let v = r.stiffness_reduction_percent.map_or_else(|| "—".into(), |v| format!("{v:.1}"));
        s.push_str(&format!("{v:>width$}"));
    }
    s.push('\n');
    for row in &c.indicators {
        s.push_str(&format!("{:<24}", row.name));
        for (v, ratio) in row.values.iter().zip(&row.ratio_to_first) {
            let cell = match (v, ratio) {
                (None, _) => "null".to_string(),
                (Some(v), Some(r)) if row.values.len() > 1 => format!("{} (×{r:.3})", number(*v)),
                (Some(v), _) => number(*v),
            };
            s.push_str(&format!("{cell:>width$}"));
        }
        s.push_str(&format!("{:>14}\n", trend_name(row.trend)));
    }
    let rising: Vec<&str> =
        c.indicators.iter().filter(|r| r.trend == Trend::Rising).map(|r| r.name).collect();
    s.push_str(&format!("\nrising over the runs in the order given: {}\n", list(&rising)));
    let partly: Vec<&str> =
        c.indicators.iter().filter(|r| r.trend == Trend::RisingWhereDefined).map(|r| r.name).collect();
    if !partly.is_empty() {
        s.push_str(&format!("rising where defined (null in some runs): {}\n", list(&partly)));
    }
    for r in c.runs.iter().filter(|r| !r.warnings.is_empty()) {
        for w in &r.warnings {
            s.push_str(&format!("note ({}): {w}\n", r.name));
        }
    }
    s
}

fn list(names: &[&str]) -> String {
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

fn trend_name(t: Trend) -> &'static str {
    match t {
        Trend::Rising => "rising",
        Trend::RisingWhereDefined => "rising*",
        Trend::Falling => "falling",
        Trend::Mixed => "mixed",
    }
}

/// Four significant digits, in exponent form outside [0.01, 1e5).
fn number(v: f64) -> String {
    if v != 0.0 && (v.abs() < 0.01 || v.abs() >= 1e5) {
        format!("{v:.4e}")
    } else {
        format!("{v:.4}")
    }
}

/// Repeats a run's analysis on its `timeseries.csv` with the settings in its summary.
fn reanalyse(run: &Run) -> CliResult<RunAnalysis> {
    let file = run.dir.join("timeseries.csv");
    let Some(settings) = &run.analysis else {
        return Err(CliError::Usage(format!(
            "`{}` has no `analysis` settings; re-run `geardyn simulate CASE --out {}` to plot it",
            run.dir.join("summary.json").display(),
            run.dir.display()
        )));
    };
    if !file.is_file() {
        return Err(CliError::Usage(format!(
            "`{}` does not exist; `compare --plot` draws the runs from their time series: re-run \
             `geardyn simulate CASE --out {}`",
            file.display(),
            run.dir.display()
        )));
    }
    let names = ["theta1_rad", "omega1_rad_s", "dte_m", "dte_rate_m_s"];
    let c = crate::commands::analyze::read_columns(&file, &names)?;
    let mut analyzer = RunAnalyzer::new(settings.settings_only(), c[0].len())?;
    for (((theta, omega), dte), rate) in c[0].iter().zip(&c[1]).zip(&c[2]).zip(&c[3]) {
        analyzer.push(*theta, *omega, *dte, *rate);
    }
    let again = analyzer.finish();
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trends_are_classified() {
        assert_eq!(trend(&[Some(1.0), Some(2.0), Some(3.0)]), Trend::Rising);
        assert_eq!(trend(&[None, Some(2.0), Some(3.0)]), Trend::RisingWhereDefined);
        assert_eq!(trend(&[Some(3.0), Some(2.0)]), Trend::Falling);
        assert_eq!(trend(&[Some(1.0), Some(3.0), Some(2.0)]), Trend::Mixed);
        assert_eq!(trend(&[Some(1.0), Some(1.0)]), Trend::Mixed);
        assert_eq!(trend(&[None, Some(1.0)]), Trend::Mixed);
    }
}
