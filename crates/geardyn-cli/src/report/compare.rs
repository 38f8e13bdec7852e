//! The comparison of `simulate` runs (`geardyn compare`): the runs as read, the indicator rows
//! with their trends, and the readable table.

use std::path::PathBuf;

use serde::Serialize;
use serde_json::Value;

use geardyn_case::analysis::AnalysisSummary;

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
    /// The analysis settings, to repeat the analysis for the plot (not printed).
    #[serde(skip)]
    pub analysis: Option<AnalysisSummary>,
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
