//! `summary.json` of `simulate` (SPEC §7): geometry, stiffness, solver statistics, DTE and mesh
//! force statistics, dynamic factor, and the run settings. Statistics are accumulated while the
//! samples stream past (no sample is kept).

use geardyn::signal::Indicators;
use geardyn::solver::SolverStats;
use serde::Serialize;

use crate::analysis::AnalysisSummary;
use crate::geometry::GeometryReport;
use crate::stiffness_report::StiffnessReport;

/// Running mean, RMS, min and max of a signal.
#[derive(Debug, Clone, Copy)]
pub struct Running {
    n: u64,
    sum: f64,
    sum_sq: f64,
    min: f64,
    max: f64,
}

impl Default for Running {
    fn default() -> Self {
        Running { n: 0, sum: 0.0, sum_sq: 0.0, min: f64::INFINITY, max: f64::NEG_INFINITY }
    }
}

impl Running {
    /// Adds a value.
    pub fn push(&mut self, v: f64) {
        self.n += 1;
        self.sum += v;
        self.sum_sq += v * v;
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }

    /// Mean.
    pub fn mean(&self) -> f64 {
        self.sum / self.n.max(1) as f64
    }

    /// Root mean square (of the values, not of their deviation from the mean).
    pub fn rms(&self) -> f64 {
        (self.sum_sq / self.n.max(1) as f64).sqrt()
    }

    /// Smallest value.
    pub fn min(&self) -> f64 {
        self.min
    }

    /// Largest value.
    pub fn max(&self) -> f64 {
        self.max
    }
}

/// `dte_m` of the summary, m.
#[derive(Debug, Clone, Serialize)]
pub struct DteStats {
    /// Mean δ.
    pub mean: f64,
    /// RMS of δ.
    pub rms: f64,
    /// max δ − min δ.
    pub peak_to_peak: f64,
    /// Smallest δ.
    pub min: f64,
    /// Largest δ.
    pub max: f64,
}

impl DteStats {
    /// From running statistics.
    pub fn from(r: &Running) -> DteStats {
        DteStats { mean: r.mean(), rms: r.rms(), peak_to_peak: r.max() - r.min(), min: r.min(), max: r.max() }
    }
}

/// `mesh_force_n` of the summary, N.
#[derive(Debug, Clone, Serialize)]
pub struct ForceStats {
    /// Mean mesh force.
    pub mean: f64,
    /// Largest mesh force.
    pub max: f64,
    /// Smallest mesh force.
    pub min: f64,
    /// Static mesh force T_out/rb2 (= T_in/rb1 for the seed's balanced torques).
    pub static_force: f64,
}

/// `rattle` of the summary: how the teeth move in the backlash (SPEC §5.1: drive flanks in
/// contact for δ ≥ 0, apart for −j < δ < 0, back flanks for δ ≤ −j), from the written samples.
#[derive(Debug, Clone, Serialize)]
pub struct RattleStats {
    /// Impacts: samples where the teeth are in contact (either flank) after a sample apart.
    pub impacts: u64,
    /// Impacts per pinion revolution of the written record.
    pub impacts_per_revolution: f64,
    /// Fraction of the samples with the drive flanks in contact.
    pub drive_flank_fraction: f64,
    /// Fraction of the samples with the back flanks in contact.
    pub back_flank_fraction: f64,
    /// Fraction of the samples with the teeth apart (no mesh force).
    pub separated_fraction: f64,
    /// Largest |mesh force| of the record, N (the impact force on either flank).
    pub peak_mesh_force_n: f64,
    /// What the record shows when it has no impact (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// Streams the contact mode of each sample into [`RattleStats`].
#[derive(Debug, Clone, Copy, Default)]
pub struct RattleCounter {
    samples: u64,
    modes: [u64; 3],
    impacts: u64,
    previous: Option<geardyn::dynamics::ContactMode>,
    peak_force: f64,
    theta: Option<(f64, f64)>,
}

impl RattleCounter {
    /// Adds a sample: its contact mode, mesh force (N) and pinion angle θ1 (rad).
    pub fn push(&mut self, mode: geardyn::dynamics::ContactMode, force: f64, theta1: f64) {
        use geardyn::dynamics::ContactMode as M;
        self.samples += 1;
        self.modes[match mode {
            M::Drive => 0,
            M::Back => 1,
            M::Separated => 2,
        }] += 1;
        if self.previous == Some(M::Separated) && mode != M::Separated {
            self.impacts += 1;
        }
        self.previous = Some(mode);
        self.peak_force = self.peak_force.max(force.abs());
        self.theta = Some((self.theta.map_or(theta1, |t| t.0), theta1));
    }

    /// The statistics of the samples pushed.
    pub fn finish(&self) -> RattleStats {
        let n = self.samples.max(1) as f64;
        let revolutions = self.theta.map_or(0.0, |(a, b)| (b - a) / std::f64::consts::TAU);
        let note = (self.impacts == 0).then(|| {
            if self.modes[2] == self.samples {
                "no impact: the teeth stayed apart in the backlash the whole record (nothing drives them across \
                 the gap); a rattle needs an excitation, e.g. operating.drive = \"torque\" with \
                 operating.torque_ripple_nm, or a mean load that closes the gap"
                    .to_string()
            } else {
                "no impact: the teeth did not leave the flanks they were on (no rattle in this record)".to_string()
            }
        });
        RattleStats {
            impacts: self.impacts,
            impacts_per_revolution: if revolutions > 0.0 { self.impacts as f64 / revolutions } else { 0.0 },
            drive_flank_fraction: self.modes[0] as f64 / n,
            back_flank_fraction: self.modes[1] as f64 / n,
            separated_fraction: self.modes[2] as f64 / n,
            peak_mesh_force_n: self.peak_force,
            note,
        }
    }
}

/// `bearing_force_n` of the summary: |F_b| of each wheel's bearings, N.
#[derive(Debug, Clone, Serialize)]
pub struct BearingForceStats {
    /// Pinion bearings.
    pub pinion: WheelForce,
    /// Gear bearings.
    pub gear: WheelForce,
}

/// Mean and largest force of one wheel's bearings, N.
#[derive(Debug, Clone, Serialize)]
pub struct WheelForce {
    /// Mean |F_b|.
    pub mean: f64,
    /// Largest |F_b|.
    pub max: f64,
}

/// The `solver` object: SPEC §7 keys plus the method and its settings.
#[derive(Debug, Clone, Serialize)]
pub struct SolverReport {
    /// `dopri5` or `rk4`.
    pub method: String,
    /// rtol (dopri5).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rtol: Option<f64>,
    /// atol, m (dopri5).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub atol: Option<f64>,
    /// Step, s (rk4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_s: Option<f64>,
    /// The statistics.
    #[serde(flatten)]
    pub stats: SolverStats,
}

/// The `run` object: what was simulated and written.
#[derive(Debug, Clone, Serialize)]
pub struct RunReport {
    /// Settling time simulated and not written, s.
    pub settle_s: f64,
    /// Written duration, s.
    pub duration_s: f64,
    /// Output sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Samples written.
    pub samples: u64,
    /// Mesh natural frequency √(k̄/m_e)/2π, Hz.
    pub natural_frequency_hz: f64,
    /// Mesh damping coefficient c, N s/m.
    pub damping_coefficient_n_s_per_m: f64,
    /// Time-series column names.
    pub columns: Vec<String>,
}

/// `summary.json` → `errors`: the manufacturing errors of both wheels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorsReport {
    /// Pinion.
    pub pinion: WheelErrorsReport,
    /// Gear.
    pub gear: WheelErrorsReport,
}

/// One wheel's manufacturing errors as the run used them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WheelErrorsReport {
    /// Flank position deviation F_i of each tooth along the line of action (cumulative pitch
    /// deviation, mean removed), µm; empty without pitch deviations.
    pub position_deviation_um: Vec<f64>,
    /// Runout amplitude on the line of action, µm.
    pub runout_um: f64,
    /// Runout phase, degrees.
    pub runout_phase_deg: f64,
}

impl ErrorsReport {
    /// The report of a model's separations (`None` when neither wheel has errors).
    pub fn of(separation: &geardyn::separation::Separation) -> Option<ErrorsReport> {
        let wheel = |w: &geardyn::separation::WheelDeviations| WheelErrorsReport {
            position_deviation_um: w.position.iter().map(|f| f * 1e6).collect(),
            runout_um: w.runout.map_or(0.0, |r| r.amplitude * 1e6),
            runout_phase_deg: w.runout.map_or(0.0, |r| r.phase.to_degrees()),
        };
        let report = ErrorsReport { pinion: wheel(&separation.pinion), gear: wheel(&separation.gear) };
        let none = |w: &WheelErrorsReport| w.position_deviation_um.is_empty() && w.runout_um == 0.0;
        (!(none(&report.pinion) && none(&report.gear))).then_some(report)
    }
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The object of `geometry --json`.
    pub geometry: GeometryReport,
    /// Stiffness statistics (as `geardyn stiffness --json`).
    pub stiffness: StiffnessReport,
    /// Solver statistics.
    pub solver: SolverReport,
    /// DTE statistics, m.
    pub dte_m: DteStats,
    /// Mesh-force statistics, N.
    pub mesh_force_n: ForceStats,
    /// The dynamic factor: the peak mesh force in the direction of the load over the static
    /// force, max(F)/F_s (min(F)/F_s for a negative load, on the back flanks). Null when the
    /// static force is zero (a run without mean load); `dynamic_factor_note` then says why.
    pub dynamic_factor: Option<f64>,
    /// Why `dynamic_factor` is null (absent when it has a value).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dynamic_factor_note: Option<String>,
    /// Rattle indicators of a run with backlash (`pair.backlash_mm > 0`; absent without).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rattle: Option<RattleStats>,
    /// Mesh deflection δ statistics (coupled models, SPEC §5.2), m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh_deflection_m: Option<DteStats>,
    /// Bearing force magnitude statistics per wheel (lateral-torsional model), N.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing_force_n: Option<BearingForceStats>,
    /// The manufacturing errors the run had (`[pinion.errors]`, `[gear.errors]`), as used:
    /// drawn pitch deviations are listed, so a data set's record says what its wheel was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub errors: Option<ErrorsReport>,
    /// Signal indicators of the analysed signal (issue 6).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub indicators: Option<Indicators>,
    /// How the indicators were computed, numerical diagnostics, and why any is missing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub analysis: Option<AnalysisSummary>,
    /// The synthetic sensor's settings and what it measured (`[sensor]`, SPEC §9).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensor: Option<crate::sensor::SensorSummary>,
    /// Run settings.
    pub run: RunReport,
}

/// The summary scalars of a sweep's `results.csv`, in column order: (column name = the path of
/// the value in `summary.json`, value; `None` where the summary has none, an empty cell).
pub const SUMMARY_COLUMNS: &[&str] = &[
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

impl Summary {
    /// The values of [`SUMMARY_COLUMNS`], in that order, read from the typed summary.
    pub fn scalars(&self) -> Vec<(&'static str, Option<f64>)> {
        let head = [
            Some(self.dte_m.mean),
            Some(self.dte_m.rms),
            Some(self.dte_m.peak_to_peak),
            Some(self.mesh_force_n.mean),
            Some(self.mesh_force_n.max),
            Some(self.mesh_force_n.min),
            self.dynamic_factor,
            Some(self.stiffness.mean_n_per_m),
            Some(self.stiffness.max_reduction_percent),
        ];
        let stats = &self.solver.stats;
        let tail = [
            Some(stats.steps as f64),
            Some(stats.rejected_steps as f64),
            Some(stats.rhs_calls as f64),
            Some(stats.events as f64),
            Some(self.run.natural_frequency_hz),
        ];
        let values = head.into_iter().chain(indicator_values(self.indicators.as_ref())).chain(tail);
        SUMMARY_COLUMNS.iter().copied().zip(values).collect()
    }
}

/// The indicators of [`SUMMARY_COLUMNS`] (`indicators.rms` … `indicators.energy_ratio`), in
/// that order (`None` without indicators or where one is undefined).
pub(crate) fn indicator_values(i: Option<&geardyn::signal::Indicators>) -> [Option<f64>; 10] {
    [
        i.map(|i| i.rms),
        i.map(|i| i.peak),
        i.and_then(|i| i.crest_factor),
        i.and_then(|i| i.kurtosis),
        i.and_then(|i| i.fm0),
        i.and_then(|i| i.fm4),
        i.and_then(|i| i.m6a),
        i.and_then(|i| i.m8a),
        i.and_then(|i| i.na4),
        i.and_then(|i| i.energy_ratio),
    ]
}
