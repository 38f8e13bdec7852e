//! The plot of a sweep (`geardyn sweep … --plot FILE`): the dynamic factor max F/F_static and
//! the RMS of the DTE against the first varied key, one line per combination of the other
//! varied keys (e.g. healthy and cracked). When the first key is the pinion speed, the speeds
//! at which the mesh frequency or one of its first harmonics meets the natural frequency of the
//! mesh mode, z1 n/60 · h = f_n (h = 1, 2, 3: the main resonance and its sub-harmonics), are
//! marked.

use std::path::Path;

use crate::error::{CliError, CliResult};
use crate::plot::{self, Figure, LegendCorner, Marker, Panel, Series};

/// One results row as the plot needs it.
struct Row {
    x: f64,
    group: String,
    dynamic_factor: Option<f64>,
    dte_rms: Option<f64>,
    natural_frequency: Option<f64>,
}

/// Reads `results.csv` and plots it to `file`; `z1` is the pinion's tooth count.
pub fn plot_results(results: &Path, file: &Path, varied: &[String], z1: u32) -> CliResult<()> {
    let rows = read_rows(results, varied)?;
    if rows.is_empty() {
        return Err(CliError::usage(format!(
            "no successful case in `{}` to plot (the first varied key must be numeric)",
            results.display()
        )));
    }
    let mut groups: Vec<String> = Vec::new();
    for r in &rows {
        if !groups.contains(&r.group) {
            groups.push(r.group.clone());
        }
    }
    let series = |value: fn(&Row) -> Option<f64>, scale: f64| -> Vec<Series> {
        groups
            .iter()
            .enumerate()
            .map(|(i, g)| {
                let (x, y): (Vec<f64>, Vec<f64>) = rows
                    .iter()
                    .filter(|r| &r.group == g)
                    .filter_map(|r| Some((r.x, value(r)? * scale)))
                    .unzip();
                Series { label: g.clone(), x, y, color: i, stems: false }
            })
            .collect()
    };
    let x_label = varied[0].clone();
    let markers = resonance_markers(&rows, &varied[0], z1);
    let figure = Figure {
        title: "Sweep: dynamic factor and RMS transmission error".into(),
        panels: vec![
            Panel {
                x_label: x_label.clone(),
                y_label: "dynamic factor max F / F_static".into(),
                series: series(|r| r.dynamic_factor, 1.0),
                markers: markers.clone(),
                legend: LegendCorner::UpperLeft,
                ..Panel::default()
            },
            Panel {
                x_label,
                y_label: "RMS DTE (µm)".into(),
                series: series(|r| r.dte_rms, 1e6),
                markers,
                legend: LegendCorner::UpperLeft,
                ..Panel::default()
            },
        ],
        size: None,
    };
    plot::save(&figure, file)
}

/// Speeds n = 60 f_n / (h z1) rpm for h = 1, 2, 3 when x is the pinion speed in rpm.
fn resonance_markers(rows: &[Row], x_key: &str, z1: u32) -> Vec<Marker> {
    let Some(f_n) = rows.iter().find_map(|r| r.natural_frequency) else { return Vec::new() };
    if x_key != "operating.speed_rpm" {
        return Vec::new();
    }
    let (lo, hi) = rows.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| (a.min(r.x), b.max(r.x)));
    (1..=3)
        .map(|h| (h, 60.0 * f_n / (f64::from(h) * f64::from(z1))))
        .filter(|(_, n)| (lo..=hi).contains(n))
        .map(|(h, n)| Marker {
            x: n,
            label: if h == 1 { format!("f_m = f_n ({n:.0} rpm)") } else { format!("{h}·f_m = f_n") },
            color: 7,
        })
        .collect()
}

fn read_rows(results: &Path, varied: &[String]) -> CliResult<Vec<Row>> {
    let bad = |e: csv::Error| CliError::usage(format!("cannot read `{}`: {e}", results.display()));
    let mut reader = csv::Reader::from_path(results).map_err(bad)?;
    let header: Vec<String> = reader.headers().map_err(bad)?.iter().map(String::from).collect();
    let col = |name: &str| header.iter().position(|h| h == name);
    let (x_col, status) = (col(&varied[0]), col("status"));
    let others: Vec<usize> = varied[1..].iter().filter_map(|k| col(k)).collect();
    let mut rows = Vec::new();
    for record in reader.records() {
        let record = record.map_err(bad)?;
        let num = |c: Option<usize>| c.and_then(|c| record.get(c)).and_then(|v| v.parse::<f64>().ok());
        if status.and_then(|c| record.get(c)) != Some("ok") {
            continue;
        }
        let Some(x) = num(x_col) else { continue };
        let group = others
            .iter()
            .map(|&c| format!("{} = {}", header[c], record.get(c).unwrap_or("")))
            .collect::<Vec<_>>()
            .join(", ");
        rows.push(Row {
            x,
            group,
            dynamic_factor: num(col("dynamic_factor")),
            dte_rms: num(col("dte_m.rms")),
            natural_frequency: num(col("run.natural_frequency_hz")),
        });
    }
    Ok(rows)
}
