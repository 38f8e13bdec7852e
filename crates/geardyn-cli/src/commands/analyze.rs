//! `geardyn analyze SIGNAL.csv --column NAME --fs HZ --shaft-hz F --teeth Z …`: the signal
//! analysis chain of `geardyn::signal` on one column of any CSV file (a measured signal, or a
//! column of a simulation's `timeseries.csv`).
//!
//! Prints the indicators (a table, or JSON with `--json`); with `--out DIR` writes
//! `indicators.json`, `spectrum.csv`, `order_spectrum.csv`, `psd.csv` and `tsa.csv`, and with
//! `--plot` also the time-signal, spectrum and TSA plots (PNG and SVG) into DIR.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use geardyn::signal::analysis::Spectra;
use geardyn::signal::{
    analyze, Analysis, AnalysisOptions, PinionAngle, SignalInput, SignalStatistics, Window,
};
use geardyn::signal::{Indicators, LineKind};
use serde::Serialize;

use crate::case::columns::read_columns;
use crate::error::{CliError, CliResult};
use crate::limits::MAX_SPECTRAL_LINES;
use crate::output::{print_stdout, write_atomic};
use crate::plot::signal;

/// Arguments of `geardyn analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// CSV file with a header row (lines starting with `#` are skipped).
    pub signal: PathBuf,
    /// Column to analyse (header name), e.g. `dte_m`.
    #[arg(long)]
    pub column: String,
    /// Sample rate of the signal, Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub fs: f64,
    /// Pinion rotation frequency, Hz (constant speed). Not needed with --angle-column.
    #[arg(long, value_name = "F", required_unless_present = "angle_column", allow_negative_numbers = true)]
    pub shaft_hz: Option<f64>,
    /// Column with the unwrapped pinion angle θ1 in rad, for order tracking of a run whose
    /// speed varies; without it the speed is taken constant at --shaft-hz.
    #[arg(long, value_name = "NAME")]
    pub angle_column: Option<String>,
    /// Pinion teeth z1 (the TSA is over pinion revolutions).
    #[arg(long, value_name = "Z", value_parser = clap::value_parser!(u32).range(1..))]
    pub teeth: u32,
    /// Gear teeth z2, to list the sidebands at the gear rotation frequency too.
    #[arg(long, value_name = "Z2", value_parser = clap::value_parser!(u32).range(1..))]
    pub gear_teeth: Option<u32>,
    /// Pinion angle of the faulty tooth, degrees: marked on the TSA plot.
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub fault_angle_deg: Option<f64>,
    /// Window of the spectra.
    #[arg(long, value_enum, default_value_t = WindowArg::Hann)]
    pub window: WindowArg,
    /// Mesh harmonics listed.
    #[arg(long, default_value_t = 5)]
    pub harmonics: u32,
    /// Sidebands listed on each side of every mesh harmonic.
    #[arg(long, default_value_t = 3)]
    pub sidebands: u32,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Directory for indicators.json, spectrum.csv, order_spectrum.csv, psd.csv, tsa.csv.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Also draw the plots (PNG and SVG) into --out.
    #[arg(long, requires = "out")]
    pub plot: bool,
}

/// The windows on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WindowArg {
    /// Hann (default).
    Hann,
    /// Rectangular (exact for whole periods only).
    Rectangular,
    /// Five-term flat-top (amplitude to 0.01 dB).
    FlatTop,
}

impl From<WindowArg> for Window {
    fn from(w: WindowArg) -> Window {
        match w {
            WindowArg::Hann => Window::Hann,
            WindowArg::Rectangular => Window::Rectangular,
            WindowArg::FlatTop => Window::FlatTop,
        }
    }
}

/// Runs the command.
pub fn run(args: &AnalyzeArgs) -> CliResult<()> {
    check_args(args)?;
    let mut names = vec![args.column.as_str()];
    names.extend(args.angle_column.as_deref());
    let columns = read_columns(&args.signal, &names)?;
    let pinion_angle = match &args.angle_column {
        Some(_) => PinionAngle::Measured(&columns[1]),
        None => PinionAngle::ConstantSpeed { shaft_hz: args.shaft_hz.unwrap_or_default() },
    };
    let input = SignalInput {
        values: &columns[0],
        sample_rate_hz: args.fs,
        pinion_angle,
        pinion_teeth: args.teeth,
        gear_teeth: args.gear_teeth,
        faulty_tooth_angle_rad: args.fault_angle_deg.map(f64::to_radians),
    };
    let options = AnalysisOptions {
        window: args.window.into(),
        harmonics: args.harmonics,
        sidebands: args.sidebands,
        ..AnalysisOptions::default()
    };
    let analysis = analyze(&input, &options).map_err(|source| {
        CliError::model(
            format!("cannot analyse column `{}` of `{}`", args.column, args.signal.display()),
            source,
        )
    })?;
    let spectra = analysis.computed_spectra().map_err(|source| CliError::model("the spectra", source))?;
    let report = AnalysisReport::new(&analysis, spectra, &args.signal.display().to_string(), &args.column);
    let json = serde_json::to_string_pretty(&report).expect("a report of numbers serialises");
    if args.json {
        print_stdout(&format!("{json}\n"));
    } else {
        print_stdout(&report.to_text());
    }
    if let Some(dir) = &args.out {
        write_outputs(dir, &analysis, spectra, &json)?;
        if args.plot {
            let time = signal::SignalTrace { name: &args.column, values: &columns[0], fs: args.fs };
            signal::save_all(dir, "", &analysis, spectra, &time)?;
        }
    }
    Ok(())
}

/// Checks the numbers clap cannot (finite, positive).
fn check_args(args: &AnalyzeArgs) -> CliResult<()> {
    let positive = |flag: &str, v: f64, what: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(CliError::usage(format!("{flag} = {v}: {what} must be a finite number greater than zero")))
        }
    };
    positive("--fs", args.fs, "the sample rate in Hz")?;
    if args.angle_column.is_none() {
        positive("--shaft-hz", args.shaft_hz.unwrap_or_default(), "the pinion rotation frequency in Hz")?;
    }
    check_line_count(args.harmonics, args.sidebands)?;
    if let Some(a) = args.fault_angle_deg.filter(|a| !a.is_finite()) {
        return Err(CliError::usage(format!(
            "--fault-angle-deg = {a}: give the faulty tooth's angle in degrees"
        )));
    }
    Ok(())
}

/// The lines listed, harmonics × (1 + 4 sidebands) (a pinion and a gear sideband on each side
/// of every harmonic), must stay within [`MAX_SPECTRAL_LINES`]: checked before anything is
/// allocated, so `--harmonics 1000000000` is a message, not an out-of-memory abort.
fn check_line_count(harmonics: u32, sidebands: u32) -> CliResult<()> {
    let lines = u64::from(harmonics) * (1 + 4 * u64::from(sidebands));
    if lines <= MAX_SPECTRAL_LINES {
        return Ok(());
    }
    Err(CliError::usage(format!(
        "--harmonics {harmonics} --sidebands {sidebands}: {lines} spectral lines (harmonics × (1 + 4 × \
         sidebands)) is more than the {MAX_SPECTRAL_LINES} listed at most; lines above the Nyquist \
         frequency are not read anyway, so give fewer harmonics or sidebands (default 5 and 3)"
    )))
}

/// Writes indicators.json and the CSV files into `dir`.
fn write_outputs(dir: &Path, a: &Analysis, spectra: &Spectra, json: &str) -> CliResult<()> {
    write_atomic(&dir.join("indicators.json"), format!("{json}\n").as_bytes())?;
    let mut s = String::from("frequency_hz,order,amplitude\n");
    for (f, v) in spectra.spectrum.frequency.iter().zip(&spectra.spectrum.amplitude) {
        s.push_str(&format!("{f},{},{v:e}\n", f / a.shaft_hz));
    }
    write_atomic(&dir.join("spectrum.csv"), s.as_bytes())?;
    let mut s = String::from("order,frequency_hz,amplitude\n");
    for (o, v) in spectra.order_spectrum.frequency.iter().zip(&spectra.order_spectrum.amplitude) {
        s.push_str(&format!("{o},{},{v:e}\n", o * a.shaft_hz));
    }
    write_atomic(&dir.join("order_spectrum.csv"), s.as_bytes())?;
    let mut s = String::from("frequency_hz,psd_per_hz\n");
    for (f, v) in spectra.psd.frequency.iter().zip(&spectra.psd.density) {
        s.push_str(&format!("{f},{v:e}\n"));
    }
    write_atomic(&dir.join("psd.csv"), s.as_bytes())?;
    let d = &a.decomposition;
    let mut s = String::from("pinion_angle_deg,tsa,regular,residual,difference\n");
    for m in 0..a.tsa.values.len() {
        let angle = a.tsa.angle(m).to_degrees();
        s.push_str(&format!(
            "{angle},{:e},{:e},{:e},{:e}\n",
            a.tsa.values[m],
            d.regular[m] + d.mean,
            d.residual[m],
            d.difference[m]
        ));
    }
    write_atomic(&dir.join("tsa.csv"), s.as_bytes())
}

/// The JSON of `geardyn analyze` (and `indicators.json`).
#[derive(Debug, Clone, Serialize)]
pub struct AnalysisReport {
    /// The file analysed.
    pub file: String,
    /// The column analysed.
    pub column: String,
    /// Samples read.
    pub samples: usize,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Mean pinion rotation frequency, Hz.
    pub shaft_hz: f64,
    /// Mesh frequency z1 f1, Hz.
    pub mesh_frequency_hz: f64,
    /// Whole revolutions in the TSA.
    pub revolutions: usize,
    /// Samples per revolution of the angle-domain signal.
    pub samples_per_revolution: usize,
    /// Window of the spectra.
    pub window: Window,
    /// Indicators on the TSA (SPEC §7 `indicators`).
    pub indicators: Indicators,
    /// Statistics of the raw signal.
    pub signal: SignalStatistics,
    /// Mesh harmonics and sidebands from the order spectrum.
    pub lines: Vec<LineReport>,
    /// RMS of the difference signal over the TSA's AC RMS.
    pub difference_level: f64,
    /// RMS of the residual signal over the TSA's AC RMS.
    pub residual_level: f64,
    /// Below this level (fraction of the TSA's AC RMS) difference and residual signals are
    /// taken as numerical noise and their moments are null.
    pub difference_floor: f64,
}

/// One mesh line in the report.
#[derive(Debug, Clone, Serialize)]
pub struct LineReport {
    /// mesh_harmonic, pinion_sideband or gear_sideband.
    pub kind: LineKind,
    /// Mesh harmonic k.
    pub harmonic: u32,
    /// Sideband j (0 for the harmonic).
    pub sideband: i32,
    /// Expected order (pinion revolutions).
    pub order: f64,
    /// Order where the peak was found.
    pub measured_order: f64,
    /// That order at the mean speed, Hz.
    pub frequency_hz: f64,
    /// Peak amplitude, signal units.
    pub amplitude: f64,
    /// Separated from its neighbours by the window.
    pub resolved: bool,
}

impl AnalysisReport {
    /// The report of an analysis of `column` in `file` and its spectra.
    pub fn new(a: &Analysis, spectra: &Spectra, file: &str, column: &str) -> AnalysisReport {
        let lines = spectra
            .lines
            .iter()
            .map(|l| LineReport {
                kind: l.kind,
                harmonic: l.harmonic,
                sideband: l.sideband,
                order: l.order,
                measured_order: l.frequency,
                frequency_hz: l.frequency * a.shaft_hz,
                amplitude: l.amplitude,
                resolved: l.resolved,
            })
            .collect();
        AnalysisReport {
            file: file.into(),
            column: column.into(),
            samples: spectra.spectrum.samples,
            sample_rate_hz: a.sample_rate_hz,
            shaft_hz: a.shaft_hz,
            mesh_frequency_hz: a.mesh_hz,
            revolutions: a.tsa.revolutions,
            samples_per_revolution: a.tsa.samples_per_rev(),
            window: spectra.spectrum.window,
            indicators: a.indicators,
            signal: a.statistics,
            lines,
            difference_level: a.difference_level,
            residual_level: a.residual_level,
            difference_floor: a.difference_floor,
        }
    }

    /// A readable table.
    pub fn to_text(&self) -> String {
        let mut s = format!("geardyn analyze — `{}` of {}\n\n", self.column, self.file);
        s.push_str(&format!(
            "{} samples at {} Hz; pinion {:.4} Hz, mesh {:.4} Hz; TSA of {} revolutions × {} samples\n\n",
            self.samples,
            self.sample_rate_hz,
            self.shaft_hz,
            self.mesh_frequency_hz,
            self.revolutions,
            self.samples_per_revolution
        ));
        let g = &self.signal;
        s.push_str(&format!(
            "signal mean {:.6e}, RMS {:.6e}, peak-to-peak {:.6e}\n\n",
            g.mean, g.rms, g.peak_to_peak
        ));
        s.push_str("indicators (on the TSA; FM4, M6A, M8A, energy ratio on the difference signal, NA4 on the residual)\n");
        let i = &self.indicators;
        let rows: [(&str, Option<f64>); 12] = [
            ("RMS", Some(i.rms)),
            ("peak", Some(i.peak)),
            ("peak-to-peak", Some(i.peak_to_peak)),
            ("crest factor", i.crest_factor),
            ("kurtosis", i.kurtosis),
            ("FM0", i.fm0),
            ("FM4", i.fm4),
            ("M6A", i.m6a),
            ("M8A", i.m8a),
            ("NA4", i.na4),
            ("energy ratio", i.energy_ratio),
            ("sideband level factor", i.sideband_level),
        ];
        for (name, v) in rows {
            let level = if name == "NA4" { self.residual_level } else { self.difference_level };
            let why = if level > 1e-12 { "undefined (below the floor)" } else { "undefined (zero variance)" };
            let text = v.map_or_else(|| why.to_string(), |v| format!("{v:.6}"));
            let text = if name.starts_with("RMS") || name.starts_with("peak") {
                v.map_or(text, |v| format!("{v:.6e}"))
            } else {
                text
            };
            s.push_str(&format!("  {name:<24} {text:>16}\n"));
        }
        s.push_str(&format!(
            "  difference / residual signal: {:.3e} / {:.3e} of the TSA's RMS (moments null at or below {:.0e})\n",
            self.difference_level, self.residual_level, self.difference_floor
        ));
        s.push_str(&self.lines_table());
        s
    }

    /// Mesh harmonics with their first-order sidebands, one row per harmonic (all lines are in
    /// the JSON).
    fn lines_table(&self) -> String {
        let amp = |kind: LineKind, k: u32, j: i32| {
            self.lines
                .iter()
                .find(|l| l.kind == kind && l.harmonic == k && l.sideband == j)
                .map_or_else(|| "—".to_string(), |l| format!("{:.4e}", l.amplitude))
        };
        let mut s = String::from(
            "\nmesh harmonics and first-order sidebands (order spectrum, amplitudes in signal units)\n  \
             k   order  frequency Hz     amplitude   pinion −1   pinion +1     gear −1     gear +1\n",
        );
        for l in self.lines.iter().filter(|l| l.kind == LineKind::MeshHarmonic) {
            let k = l.harmonic;
            s.push_str(&format!(
                "  {k:<2} {:>7.2} {:>13.3} {:>13.4e} {:>11} {:>11} {:>11} {:>11}\n",
                l.order,
                l.frequency_hz,
                l.amplitude,
                amp(LineKind::PinionSideband, k, -1),
                amp(LineKind::PinionSideband, k, 1),
                amp(LineKind::GearSideband, k, -1),
                amp(LineKind::GearSideband, k, 1)
            ));
        }
        s
    }
}
