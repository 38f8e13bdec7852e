//! The response plot of `simulate --plot` (the seed's Fig. 5–8): the dynamic transmission
//! error, the gear rotation response (θ2 less its straight-line fit: the gear's angular
//! vibration) and the mesh stiffness over time, with the engagements of a faulty pinion tooth
//! marked.

use std::path::Path;

use geardyn_case::schema::Case;
use geardyn_case::Prepared;

use crate::error::CliResult;
use crate::plot::{save, Figure, Marker, Panel, Series};

/// Samples kept for the plot (only with --plot; proportional to the output).
#[derive(Debug, Default)]
pub struct Traces {
    /// t, s.
    pub t: Vec<f64>,
    /// θ1, rad.
    pub theta1: Vec<f64>,
    /// θ2, rad.
    pub theta2: Vec<f64>,
    /// δ, m.
    pub dte: Vec<f64>,
    /// k, N/m.
    pub k: Vec<f64>,
}

impl Traces {
    /// Keeps what the response plot draws of one sample.
    pub fn push(&mut self, s: &geardyn::dynamics::Sample) {
        self.t.push(s.t);
        self.theta1.push(s.theta[0]);
        self.theta2.push(s.theta[1]);
        self.dte.push(s.mesh.dte);
        self.k.push(s.mesh.stiffness);
    }
}

/// θ − (a + b t), the least-squares straight line removed.
pub fn detrend(t: &[f64], y: &[f64]) -> Vec<f64> {
    let n = t.len().max(1) as f64;
    let (mt, my) = (t.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = t.iter().zip(y).map(|(a, b)| (a - mt) * (b - my)).sum();
    let sxx: f64 = t.iter().map(|a| (a - mt) * (a - mt)).sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    t.iter().zip(y).map(|(a, b)| b - my - slope * (a - mt)).collect()
}

/// Times at which a faulty pinion tooth starts an engagement (θ1 passes k φ_p, k ≡ tooth).
fn fault_markers(p: &Prepared, traces: &Traces) -> Vec<Marker> {
    let kin = &p.model.mesh.kinematics;
    let z1 = i64::from(kin.teeth[0]);
    let mut out = Vec::new();
    for w in 1..traces.t.len() {
        let (a, b) = (kin.latest_engagement(traces.theta1[w - 1]), kin.latest_engagement(traces.theta1[w]));
        if a != b {
            for &tooth in &p.faulty_pinion_teeth {
                if b.rem_euclid(z1) == i64::from(tooth) {
                    out.push(Marker { x: traces.t[w] * 1e3, label: format!("tooth {tooth}"), color: 1 });
                }
            }
        }
    }
    out
}

/// The window of one pinion revolution to zoom into: the one starting at the first engagement of
/// a faulty pinion tooth, else the last whole revolution of the record, as (t0, t1) in ms.
fn zoom_window(p: &Prepared, t_ms: &[f64], markers: &[Marker]) -> (f64, f64) {
    let revolution = std::f64::consts::TAU / p.model.nominal_speed * 1e3;
    let (first, last) = (t_ms.first().copied().unwrap_or(0.0), t_ms.last().copied().unwrap_or(1.0));
    let pad = 0.1 * revolution;
    let fits = |m: &&Marker| m.x - pad >= first && m.x - pad + revolution <= last;
    match markers.iter().find(fits) {
        Some(m) => (m.x - pad, m.x - pad + revolution),
        None => ((last - revolution).max(first), last),
    }
}

/// Writes DIR/response.png and DIR/response.svg: the DTE of the whole record on top, then one
/// pinion revolution of DTE, gear rotation response and mesh stiffness.
pub fn response_plot(case: &Case, p: &Prepared, traces: &Traces, dir: &Path) -> CliResult<()> {
    let t_ms: Vec<f64> = traces.t.iter().map(|t| t * 1e3).collect();
    let markers = fault_markers(p, traces);
    let zoom = zoom_window(p, &t_ms, &markers);
    let line = |y: Vec<f64>, color| Series { label: String::new(), x: t_ms.clone(), y, color, stems: false };
    let dte_um: Vec<f64> = traces.dte.iter().map(|v| v * 1e6).collect();
    let rotation: Vec<f64> = detrend(&traces.t, &traces.theta2).iter().map(|v| v * 1e6).collect();
    let panel = |y_label: &str, series: Series, x_range| Panel {
        x_label: "time t (ms)".into(),
        y_label: y_label.into(),
        series: vec![series],
        markers: markers.clone(),
        x_range,
        ..Panel::default()
    };
    let panels = vec![
        panel("DTE δ (µm)", line(dte_um.clone(), 0), None),
        panel("DTE δ (µm), one revolution", line(dte_um, 0), Some(zoom)),
        panel("gear rotation θ₂ − fit (µrad)", line(rotation, 2), Some(zoom)),
        panel("mesh stiffness k (N/µm)", line(traces.k.iter().map(|v| v * 1e-6).collect(), 3), Some(zoom)),
    ];
    let title = case.description.clone().unwrap_or_else(|| "geardyn simulate".into());
    let figure = Figure { title, panels, size: Some((1200, 1300)) };
    save(&figure, &dir.join("response.png"))?;
    save(&figure, &dir.join("response.svg"))
}
