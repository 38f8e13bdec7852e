//! The pictures of a gear train's run: one DTE panel per mesh and the meshes' stiffness, and
//! each mesh's DTE spectrum with the harmonics of every mesh marked.

use geardyn::dynamics::TrainSample;
use geardyn::signal::spectrum::{amplitude_spectrum, FftPlanner};
use geardyn::signal::window::Window;
use geardyn_case::train::PreparedTrain;

use super::{Figure, Marker, Panel, Series};
use crate::error::{CliError, CliResult};

/// Mesh harmonics marked in the spectrum.
const HARMONICS: usize = 3;

/// The samples the pictures need.
#[derive(Debug, Clone, Default)]
pub struct TrainTraces {
    t: Vec<f64>,
    dte: Vec<Vec<f64>>,
    k: Vec<Vec<f64>>,
}

impl TrainTraces {
    /// Adds a sample.
    pub fn push(&mut self, s: &TrainSample) {
        if self.dte.is_empty() {
            self.dte = vec![Vec::new(); s.meshes.len()];
            self.k = vec![Vec::new(); s.meshes.len()];
        }
        self.t.push(s.t);
        for (m, mesh) in s.meshes.iter().enumerate() {
            self.dte[m].push(mesh.dte);
            self.k[m].push(mesh.stiffness);
        }
    }
}

/// DTE of every mesh (µm) over time, then the meshes' stiffness (N/µm).
pub fn train_response_figure(title: &str, p: &PreparedTrain, traces: &TrainTraces) -> Figure {
    let t_ms: Vec<f64> = traces.t.iter().map(|t| t * 1e3).collect();
    let line = |label: String, y: Vec<f64>, color| Series { label, x: t_ms.clone(), y, color, stems: false };
    let mut panels: Vec<Panel> = p
        .model
        .meshes
        .iter()
        .enumerate()
        .map(|(m, mesh)| Panel {
            x_label: "time t (ms)".into(),
            y_label: format!("DTE of {} (µm)", mesh.name),
            series: vec![line(String::new(), traces.dte[m].iter().map(|v| v * 1e6).collect(), m)],
            ..Panel::default()
        })
        .collect();
    // The stiffness over the last 20 ms: a few mesh periods of each mesh.
    let end = t_ms.last().copied().unwrap_or(0.0);
    let start = t_ms.first().copied().unwrap_or(0.0).max(end - 20.0);
    panels.push(Panel {
        x_label: "time t (ms)".into(),
        y_label: "mesh stiffness k (N/µm), last 20 ms".into(),
        x_range: Some((start, end)),
        series: p
            .model
            .meshes
            .iter()
            .enumerate()
            .map(|(m, mesh)| line(mesh.name.clone(), traces.k[m].iter().map(|v| v * 1e-6).collect(), m))
            .collect(),
        ..Panel::default()
    });
    let height = 325 * panels.len() as u32;
    Figure { title: title.into(), panels, size: Some((1200, height)) }
}

/// The amplitude spectrum (Hann) of each mesh's DTE, its mean removed, with the first
/// harmonics of every mesh's frequency marked in that mesh's colour.
pub fn train_spectrum_figure(title: &str, p: &PreparedTrain, traces: &TrainTraces) -> CliResult<Figure> {
    let fs = p.run.sample_rate;
    let meshes = &p.model.meshes;
    let frequencies: Vec<f64> = (0..meshes.len()).map(|m| p.model.mesh_frequency(m)).collect();
    let top = frequencies.iter().cloned().fold(0.0, f64::max);
    let x_max = ((HARMONICS as f64 + 0.5) * top).min(0.5 * fs);
    let mut markers = Vec::new();
    for (m, f) in frequencies.iter().enumerate() {
        for n in 1..=HARMONICS {
            let x = n as f64 * f;
            if x < x_max {
                markers.push(Marker { x, label: format!("{} ×{n}", meshes[m].name), color: m });
            }
        }
    }
    let mut planner = FftPlanner::new();
    let mut panels = Vec::new();
    for (m, mesh) in meshes.iter().enumerate() {
        let mean = traces.dte[m].iter().sum::<f64>() / traces.dte[m].len().max(1) as f64;
        let x: Vec<f64> = traces.dte[m].iter().map(|v| (v - mean) * 1e6).collect();
        let s = amplitude_spectrum(&mut planner, &x, fs, Window::Hann).map_err(|e| {
            CliError::from(geardyn_case::CaseError::Model {
                context: format!("the spectrum of mesh {}", mesh.name),
                source: e,
            })
        })?;
        let keep: Vec<usize> = (0..s.frequency.len()).filter(|&i| s.frequency[i] <= x_max).collect();
        panels.push(Panel {
            x_label: "frequency (Hz)".into(),
            y_label: format!("DTE of {} (µm)", mesh.name),
            series: vec![Series {
                label: String::new(),
                x: keep.iter().map(|&i| s.frequency[i]).collect(),
                y: keep.iter().map(|&i| s.amplitude[i]).collect(),
                color: m,
                stems: false,
            }],
            markers: markers.clone(),
            x_range: Some((0.0, x_max)),
            ..Panel::default()
        });
    }
    let height = 380 * panels.len() as u32;
    Ok(Figure { title: format!("{title}: spectra"), panels, size: Some((1200, height)) })
}
