//! The signal analysis of a train's run (SPEC §5.5–6): any column of the run, order-tracked on
//! one wheel's rotation and averaged over its revolutions, with the indicators of the pair's
//! analysis ([`crate::analysis`], the same [`RunAnalyzer`]).
//!
//! What is analysed, fixed by the case and never by its faults (so that the healthy and the
//! faulty records of a data set are analysed alike):
//! - the signal: `[analysis] signal`, a column of the train's time series; `dte` (the default)
//!   is the first mesh's DTE `dte_<mesh>_m`;
//! - the wheel followed: `[analysis] wheel`, else the driving wheel of the signal's mesh (a mesh
//!   column), the wheel of a wheel column (`theta_<w>_rad`, …), or the drive wheel;
//! - the teeth [z_w, z_mate] of that wheel in the signal's mesh (or its first mesh), so the
//!   angle grid has a whole number of samples per mesh period of that mesh.
//!
//! A DTE column is resampled with its exact rate (`dte_rate_<mesh>_m_s`), any other column
//! with its central-difference rate, as for the pair.

use std::f64::consts::TAU;

use super::run::{train_channels, MESH_CHANNELS, WHEEL_CHANNELS};
use super::PreparedTrain;
use crate::analysis::RunAnalyzer;
use crate::analysis::{
    analyse_sensor_record, check_section, pitch_point_angle, AnalysisSummary, DifferencedSignal, RunAnalysis,
};
use crate::error::CaseResult;
use crate::schema::{invalid, AnalysisSection, AnalysisSignalName, ToothSelector};
use crate::sensor::SensorRun;

/// Where the analysed signal and the followed wheel's rotation are in a train's row
/// ([`super::train_row`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainTrack {
    /// θ of the followed wheel.
    pub theta: usize,
    /// ω of the followed wheel.
    pub omega: usize,
    /// The analysed column.
    pub value: usize,
    /// Its exact rate, for a DTE column.
    pub rate: Option<usize>,
}

/// The analysis settings of a prepared train (its `[analysis]` as `section` says) and where
/// its inputs are in the row.
pub fn train_analysis_settings(
    p: &PreparedTrain,
    section: &AnalysisSection,
) -> CaseResult<(AnalysisSummary, TrainTrack)> {
    check_section(section)?;
    let model = &p.model;
    let names: Vec<String> = train_channels(p).into_iter().map(|c| c.name).collect();
    let position = |name: &str| names.iter().position(|n| n == name);
    let signal = &section.signal;
    // `dte` is the first mesh's DTE (`dte_m`, the pair's column, is not a train's); `sensor` the
    // [sensor]'s record, analysed as its column would be.
    let column = match (signal.0.as_str(), &p.sensor) {
        ("dte", _) => format!("dte_{}_m", model.meshes[0].name),
        ("sensor", Some(sensor)) => sensor.signal.clone(),
        ("sensor", None) => {
            return Err(invalid(
                "analysis.signal",
                &signal.0,
                "`sensor` analyses the record of [sensor], and this case has none",
                "add a [sensor] section (e.g. signal = \"mesh_force_s2_n\", sample_rate_hz = 20000) or analyse a column",
            )
            .into())
        }
        _ => signal.0.clone(),
    };
    let Some(value) = position(&column).filter(|&i| i > 0) else {
        return Err(invalid(
            "analysis.signal",
            &signal.0,
            "must be `dte` (the first mesh's DTE) or a time-series column of this train",
            &format!("use one of: {}", names[1..].join(", ")),
        )
        .into());
    };
    let named = |(pattern, _, _): &(&str, &str, &str), name: &str| pattern.replace("{}", name);
    let signal_mesh =
        model.meshes.iter().position(|m| MESH_CHANNELS.iter().any(|c| named(c, &m.name) == column));
    let column_wheel =
        model.wheel_names.iter().find(|w| WHEEL_CHANNELS.iter().any(|c| named(c, w.as_str()) == column));
    let wheel = followed_wheel(p, section.wheel.as_deref(), signal_mesh, column_wheel)?;
    // The mesh that sets the teeth: the signal's, if the wheel is in it, else the wheel's first.
    let in_mesh = |m: usize| model.meshes[m].wheels.iter().position(|w| *w == wheel);
    let mesh = signal_mesh
        .filter(|&m| in_mesh(m).is_some())
        .or_else(|| (0..model.meshes.len()).find(|&m| in_mesh(m).is_some()))
        .unwrap_or(0);
    let role = in_mesh(mesh).unwrap_or(0);
    let kin = &model.meshes[mesh].pair.mesh.kinematics;
    let teeth = if role == 0 { kin.teeth } else { [kin.teeth[1], kin.teeth[0]] };
    let w = model.wheel_names.iter().position(|n| *n == wheel).unwrap_or(0);
    let shaft_hz = model.speed_ratio[model.wheel_coordinates[w]] * model.nominal_speed / TAU;
    let faulty_tooth = p.case.faults.iter().find(|f| f.wheel == wheel).and_then(|f| match f.tooth {
        ToothSelector::Index(t) => u32::try_from(t).ok(),
        ToothSelector::Name(_) => None,
    });
    // The pitch-point angle of a tooth of the mesh's driving wheel (the pair's pinion).
    let faulty_tooth_angle_deg =
        faulty_tooth.filter(|_| role == 0).map(|t| pitch_point_angle(kin, t).to_degrees());
    let (theta, omega) = (named(&WHEEL_CHANNELS[0], &wheel), named(&WHEEL_CHANNELS[1], &wheel));
    // A mesh's DTE has its exact rate (the next of MESH_CHANNELS).
    let rate = signal_mesh
        .map(|m| &model.meshes[m].name)
        .filter(|name| named(&MESH_CHANNELS[0], name) == column)
        .and_then(|name| position(&named(&MESH_CHANNELS[1], name)));
    let track = TrainTrack {
        theta: position(&theta).unwrap_or(0),
        omega: position(&omega).unwrap_or(0),
        value,
        rate,
    };
    let resampling = match track.rate {
        Some(_) => format!("cubic Hermite of ({column}, its rate) against ({theta}, {omega})"),
        None => {
            format!("cubic Hermite of ({column}, its central-difference rate) against ({theta}, {omega})")
        }
    };
    let summary = AnalysisSummary {
        signal: if signal.is_sensor() { signal.clone() } else { AnalysisSignalName(column) },
        resampling,
        faulty_tooth,
        faulty_tooth_angle_deg,
        warnings: fault_warnings(p, &wheel, signal_mesh.unwrap_or(mesh)),
        wheel: Some(wheel),
        ..AnalysisSummary::before_run(section, p.run.sample_rate, teeth, shaft_hz)
    };
    Ok((summary, track))
}

/// The wheel the analysis follows: `analysis.wheel` (checked), else the signal mesh's driving
/// wheel, the column's wheel, or the drive wheel.
fn followed_wheel(
    p: &PreparedTrain,
    given: Option<&str>,
    signal_mesh: Option<usize>,
    column_wheel: Option<&String>,
) -> CaseResult<String> {
    let model = &p.model;
    if let Some(w) = given {
        if !model.wheel_names.iter().any(|n| n == w) {
            return Err(invalid(
                "analysis.wheel",
                w,
                "is not the name of a [[wheel]]",
                &format!("use one of {}", model.wheel_names.join(", ")),
            )
            .into());
        }
        return Ok(w.to_string());
    }
    Ok(match (signal_mesh, column_wheel) {
        (Some(m), _) => model.meshes[m].wheels[0].clone(),
        (None, Some(w)) => w.clone(),
        (None, None) => p.case.operating.drive_wheel.clone().unwrap_or_else(|| model.wheel_names[0].clone()),
    })
}

/// Warnings for faults the analysis does not follow: on the other wheel of the analysed mesh
/// (not synchronous with the followed wheel's revolutions), or in another mesh.
fn fault_warnings(p: &PreparedTrain, wheel: &str, mesh: usize) -> Vec<String> {
    let model = &p.model;
    let mut out = Vec::new();
    for f in p.case.faults.iter().filter(|f| f.wheel != wheel) {
        let m = model.meshes.iter().position(|m| m.wheels.contains(&f.wheel)).unwrap_or(0);
        let message = if model.meshes[mesh].wheels.contains(&f.wheel) {
            format!(
                "wheel {} is faulty and the TSA follows wheel {wheel}'s revolutions: the fault is not \
                 synchronous with them and is smeared over the TSA; set analysis.wheel = \"{}\" to follow it",
                f.wheel, f.wheel
            )
        } else {
            let name = &model.meshes[m].name;
            format!(
                "wheel {} is faulty, in mesh {name}, and the analysed signal is mesh {}'s: set \
                 analysis.signal = \"dte_{name}_m\" (and analysis.wheel = \"{}\") to analyse it",
                f.wheel, model.meshes[mesh].name, f.wheel
            )
        };
        if !out.contains(&message) {
            out.push(message);
        }
    }
    out
}

/// Streams a train's rows into the analyzer of its settings.
pub struct TrainAnalyzer {
    analyzer: RunAnalyzer,
    track: TrainTrack,
    differenced: DifferencedSignal,
}

impl TrainAnalyzer {
    /// The analyzer of given settings (a data set's record: its own noise and window).
    pub fn with_settings(
        summary: AnalysisSummary,
        track: TrainTrack,
        samples: usize,
    ) -> CaseResult<TrainAnalyzer> {
        let interval = 1.0 / summary.sample_rate_hz;
        Ok(TrainAnalyzer {
            analyzer: RunAnalyzer::new(summary, samples)?,
            track,
            differenced: DifferencedSignal::new(interval),
        })
    }

    /// Takes a resampling error measured before ([`RunAnalyzer::with_known_resampling_error`]).
    pub fn with_known_resampling_error(&mut self, e: f64) {
        self.analyzer.with_known_resampling_error(e);
    }

    /// Adds one row ([`super::train_row`]).
    pub fn push(&mut self, row: &[f64]) {
        self.push_from(|c| row[c]);
    }

    /// Adds every sample of a recorded run (one vector per column, [`super::train_channels`]).
    pub fn push_columns(&mut self, columns: &[Vec<f64>]) {
        let samples = columns[self.track.value].len();
        (0..samples).for_each(|i| self.push_from(|c| columns[c][i]));
    }

    /// Adds one sample whose column c is `value(c)`.
    #[inline]
    fn push_from(&mut self, value: impl Fn(usize) -> f64) {
        let t = self.track;
        let (theta, omega, v) = (value(t.theta), value(t.omega), value(t.value));
        match t.rate {
            Some(r) => self.analyzer.push(theta, omega, v, value(r)),
            None => self.differenced.push(&mut self.analyzer, theta, omega, v),
        }
    }

    /// The analysis.
    pub fn finish(mut self) -> RunAnalysis {
        self.differenced.finish(&mut self.analyzer);
        self.analyzer.finish()
    }
}

/// The analysis of a train's `[sensor]` record (`[analysis] signal = "sensor"`) with its run's
/// settings ([`train_analysis_settings`]): tracked on the followed wheel's rotation at the
/// sensor's samples.
pub fn analyse_train_sensor(settings: AnalysisSummary, s: &SensorRun) -> CaseResult<RunAnalysis> {
    let wheel = settings.wheel.clone().unwrap_or_default();
    analyse_sensor_record(settings, s, &format!("(theta_{wheel}_rad, omega_{wheel}_rad_s)"))
}
