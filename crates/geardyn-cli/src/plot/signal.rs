//! Plots of a signal analysis, reusable by `analyze`, `simulate` and `compare`: the time
//! signal, the spectrum with the mesh harmonics and sidebands marked, and the TSA with its
//! residual and difference signals and the faulty tooth marked. Each figure is written as PNG
//! and SVG through [`crate::plot`].
//!
//! Values are drawn scaled by a power of 1000 (the axis title says which), so that tick labels
//! stay short whatever the signal's unit (a DTE of 1e-7 m reads 0.1 ×10⁻⁶).

use std::path::{Path, PathBuf};

use geardyn::signal::analysis::Spectra;
use geardyn::signal::{Analysis, LineKind};

use crate::error::CliResult;
use crate::plot::{save, Figure, Marker, Panel, Series};

/// A raw signal to draw.
#[derive(Debug, Clone, Copy)]
pub struct SignalTrace<'a> {
    /// Its name (column name, with unit suffix), used in titles and axis labels.
    pub name: &'a str,
    /// Samples.
    pub values: &'a [f64],
    /// Sample rate, Hz.
    pub fs: f64,
}

/// Writes `{prefix}signal`, `{prefix}spectrum` and `{prefix}tsa` as .png and .svg into `dir`
/// (`analyze` uses no prefix; `simulate` may use e.g. `dte_`); returns the paths.
pub fn save_all(
    dir: &Path,
    prefix: &str,
    analysis: &Analysis,
    spectra: &Spectra,
    trace: &SignalTrace,
) -> CliResult<Vec<PathBuf>> {
    let figures = [
        ("signal", time_figure(trace, analysis.shaft_hz)),
        ("spectrum", spectrum_figure(analysis, spectra, trace.name, &[])),
        ("tsa", tsa_figure(analysis, trace.name)),
    ];
    let mut paths = Vec::new();
    for (stem, figure) in figures {
        for ext in ["png", "svg"] {
            let path = dir.join(format!("{prefix}{stem}.{ext}"));
            save(&figure, &path)?;
            paths.push(path);
        }
    }
    Ok(paths)
}

/// The power of 1000 that brings `max_abs` into [1, 1000), and its label (`×10⁻⁶`).
pub fn engineering_scale(max_abs: f64) -> (f64, String) {
    if !(max_abs > 0.0) || !max_abs.is_finite() {
        return (1.0, String::new());
    }
    let exp = (max_abs.log10() / 3.0).floor() as i32 * 3;
    if exp == 0 {
        return (1.0, String::new());
    }
    (10f64.powi(-exp), format!(" ×10{}", superscript(exp)))
}

fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        s.push(DIGITS[c.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

fn series(label: &str, x: Vec<f64>, y: Vec<f64>, color: usize) -> Series {
    Series { label: label.into(), x, y, color, stems: false }
}

/// The raw signal over the whole record, and its first two revolutions.
pub fn time_figure(trace: &SignalTrace, shaft_hz: f64) -> Figure {
    let (scale, unit) = engineering_scale(max_abs(trace.values));
    let t: Vec<f64> = (0..trace.values.len()).map(|i| i as f64 / trace.fs).collect();
    let y: Vec<f64> = trace.values.iter().map(|v| v * scale).collect();
    let two_revs = (2.0 / shaft_hz * trace.fs).ceil() as usize;
    let n = two_revs.min(t.len());
    let label = format!("{}{unit}", trace.name);
    Figure {
        title: format!("Time signal `{}`", trace.name),
        panels: vec![
            Panel {
                x_label: "time t (s)".into(),
                y_label: label.clone(),
                series: vec![series("", t.clone(), y.clone(), 0)],
                ..Panel::default()
            },
            Panel {
                x_label: "time t (s), first two pinion revolutions".into(),
                y_label: label,
                series: vec![series("", t[..n].to_vec(), y[..n].to_vec(), 0)],
                ..Panel::default()
            },
        ],
        size: None,
    }
}

/// Amplitude spectrum in Hz with the mesh harmonics marked; the order spectrum in dB; a zoom on
/// the first mesh harmonic with its pinion (and gear) sidebands marked.
/// `natural_hz`: natural frequencies of the model, marked on the linear spectrum (those within
/// its range).
pub fn spectrum_figure(a: &Analysis, s: &Spectra, name: &str, natural_hz: &[f64]) -> Figure {
    let harmonics =
        s.lines.iter().filter(|l| l.kind == LineKind::MeshHarmonic).map(|l| l.harmonic).max().unwrap_or(1);
    let f_max = ((harmonics as f64 + 0.5) * a.mesh_hz).min(*s.spectrum.frequency.last().unwrap_or(&1.0));
    let (scale, unit) = engineering_scale(max_abs(&s.spectrum.amplitude));
    let mesh_markers = |unit_per_order: f64| -> Vec<Marker> {
        s.lines
            .iter()
            .filter(|l| l.kind == LineKind::MeshHarmonic)
            .map(|l| Marker { x: l.order * unit_per_order, label: format!("{}f_m", l.harmonic), color: 1 })
            .collect()
    };
    let linear = Panel {
        x_label: "frequency (Hz)".into(),
        y_label: format!("amplitude{unit}"),
        series: vec![series(
            &format!("{} window", s.spectrum.window.name()),
            s.spectrum.frequency.clone(),
            s.spectrum.amplitude.iter().map(|v| v * scale).collect(),
            0,
        )],
        markers: mesh_markers(a.shaft_hz)
            .into_iter()
            .chain(natural_hz.iter().enumerate().filter(|(_, f)| **f < f_max).map(|(i, &f)| Marker {
                x: f,
                label: format!("f_n{}", i + 1),
                color: 3,
            }))
            .collect(),
        x_range: Some((0.0, f_max)),
        ..Panel::default()
    };
    let z1 = a.mesh_hz / a.shaft_hz;
    let reference =
        s.lines.iter().find(|l| l.kind == LineKind::MeshHarmonic).map(|l| l.amplitude).unwrap_or(1.0);
    let db: Vec<f64> = s.order_spectrum.amplitude.iter().map(|v| decibel(*v, reference)).collect();
    let orders = Panel {
        x_label: "pinion order (cycles per revolution), order-tracked".into(),
        y_label: "dB re first mesh harmonic".into(),
        series: vec![series("", s.order_spectrum.frequency.clone(), db.clone(), 0)],
        markers: mesh_markers(1.0),
        x_range: Some((0.0, (harmonics as f64 + 0.5) * z1)),
        y_range: Some((-120.0, 10.0)),
        ..Panel::default()
    };
    let reach =
        s.lines.iter().filter(|l| l.harmonic == 1).map(|l| (l.order - z1).abs()).fold(1.0, f64::max) + 1.0;
    let sidebands = s
        .lines
        .iter()
        .filter(|l| l.harmonic == 1 && l.kind != LineKind::MeshHarmonic)
        .map(|l| match l.kind {
            LineKind::PinionSideband => Marker { x: l.order, label: format!("{:+}", l.sideband), color: 2 },
            _ => Marker { x: l.order, label: String::new(), color: 3 },
        })
        .chain(std::iter::once(Marker { x: z1, label: "f_m".into(), color: 1 }))
        .collect();
    let zoom = Panel {
        x_label: "pinion order around the mesh order z₁ (green: pinion sidebands ±j, purple: gear sidebands)"
            .into(),
        y_label: "dB re first mesh harmonic".into(),
        series: vec![series("", s.order_spectrum.frequency.clone(), db, 0)],
        markers: sidebands,
        x_range: Some((z1 - reach, z1 + reach)),
        y_range: Some((-120.0, 10.0)),
        ..Panel::default()
    };
    Figure {
        title: format!("Spectrum of `{name}` — f₁ = {:.3} Hz, f_m = {:.2} Hz", a.shaft_hz, a.mesh_hz),
        panels: vec![linear, orders, zoom],
        size: None,
    }
}

/// 20 log10(v / reference), floored at −200 dB.
fn decibel(v: f64, reference: f64) -> f64 {
    if v > 0.0 && reference > 0.0 {
        (20.0 * (v / reference).log10()).max(-200.0)
    } else {
        -200.0
    }
}

/// The TSA with its regular part; the residual and difference signals; the faulty tooth marked.
pub fn tsa_figure(a: &Analysis, name: &str) -> Figure {
    let deg: Vec<f64> = (0..a.tsa.values.len()).map(|m| a.tsa.angle(m).to_degrees()).collect();
    let d = &a.decomposition;
    let (scale, unit) = engineering_scale(max_abs(&a.tsa.values));
    let scaled = |v: &[f64], offset: f64| v.iter().map(|x| (x + offset) * scale).collect::<Vec<f64>>();
    let markers: Vec<Marker> = a
        .faulty_tooth_angle_rad
        .map(|f| Marker { x: f.to_degrees(), label: "faulty tooth".into(), color: 1 })
        .into_iter()
        .collect();
    let (part_scale, part_unit) = engineering_scale(max_abs(&d.residual).max(max_abs(&d.difference)));
    let part = |v: &[f64]| v.iter().map(|x| x * part_scale).collect::<Vec<f64>>();
    Figure {
        title: format!("Time-synchronous average of `{name}` over {} pinion revolutions", a.tsa.revolutions),
        panels: vec![
            Panel {
                x_label: "pinion angle θ₁ (deg)".into(),
                y_label: format!("{name}{unit}"),
                series: vec![
                    series(
                        "regular (mesh, sidebands, shaft orders)",
                        deg.clone(),
                        scaled(&d.regular, d.mean),
                        4,
                    ),
                    series("TSA", deg.clone(), scaled(&a.tsa.values, 0.0), 0),
                ],
                markers: markers.clone(),
                x_range: Some((0.0, 360.0)),
                ..Panel::default()
            },
            Panel {
                x_label: "pinion angle θ₁ (deg)".into(),
                y_label: format!("{name}{part_unit}"),
                series: vec![
                    series("residual (NA4)", deg.clone(), part(&d.residual), 2),
                    series("difference (FM4)", deg, part(&d.difference), 0),
                ],
                markers,
                x_range: Some((0.0, 360.0)),
                ..Panel::default()
            },
        ],
        size: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_are_powers_of_a_thousand() {
        assert_eq!(engineering_scale(3.2e-7), (1e9, " ×10⁻⁹".to_string()));
        assert_eq!(engineering_scale(12.0).0, 1.0);
        assert_eq!(engineering_scale(4.5e4), (1e-3, " ×10³".to_string()));
        assert_eq!(engineering_scale(0.0).0, 1.0);
    }
}
