//! The analysis chain in one call: spectra, order tracking, TSA and its parts, listed mesh
//! lines, indicators. This is the entry point of `geardyn analyze` and of `simulate`'s summary.
//!
//! Steps, for a signal x_i sampled at fs with pinion angle θ1_i:
//! 1. statistics of the raw signal ([`SignalStatistics`]);
//! 2. amplitude spectrum of x − x̄ over the whole record (Hz) and its Welch PSD;
//! 3. resampling to N_rev samples per pinion revolution ([`resample_to_angle`]); the order
//!    spectrum of the R whole revolutions (pinion orders fall on bins: bin spacing 1/R order);
//! 4. mesh harmonics and sidebands read from the order spectrum ([`locate_lines`]);
//! 5. TSA over the R revolutions, its regular, residual and difference signals ([`decompose`]);
//! 6. the indicators ([`Indicators`]).
//!
//! Steps 2–4 (the [`Spectra`]) are what plots and `geardyn analyze`'s CSV files show; the TSA and
//! the indicators do not use them. [`AnalysisOptions::spectra`] = false leaves them out: on a long
//! record they are most of the chain's cost (two FFTs of the whole record, one of them often of a
//! length with large prime factors). [`spectra_of`] computes them later, bit for bit the same,
//! from the time record and its angle-domain copy: the caller's own for
//! [`PinionAngle::Tracked`] (a run keeps both); for the other two angle inputs the copy is made
//! inside [`analyze`] and not kept, so analyse with `spectra = true` when you want them.

use std::f64::consts::PI;

use super::harmonics::{expected_lines, locate_lines, SpectralLine};
use super::indicators::{self as ind, Indicators, SignalStatistics};
use super::resample::AngleSignal;
use super::resample::{
    constant_speed_angle, default_samples_per_rev, mean_shaft_frequency, resample_to_angle,
};
use super::spectrum::{amplitude_spectrum, welch_psd, FftPlanner, Psd, Spectrum, WelchOptions};
use super::tsa::{decompose, time_synchronous_average, Decomposition, RegularOrders, Tsa};
use super::window::Window;
use super::{check_rate, check_signal};
use crate::error::{require_positive, Error, Result};

/// How the pinion angle of each sample is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PinionAngle<'a> {
    /// Constant pinion speed f1 (Hz): θ1_i = 2π f1 i/fs.
    ConstantSpeed {
        /// Pinion rotation frequency f1, Hz.
        shaft_hz: f64,
    },
    /// The unwrapped pinion angle θ1 (rad) at every sample (a simulation's θ1, a tachometer).
    Measured(&'a [f64]),
    /// Already order-tracked: the signal on a uniform pinion-angle grid (e.g. streamed through
    /// [`super::tracking::HermiteResampler`] while a simulation runs) and the mean pinion
    /// rotation frequency f1 (Hz) of the record; `values` stays the time-domain record.
    Tracked {
        /// The angle-domain signal.
        signal: &'a AngleSignal,
        /// Mean pinion rotation frequency f1, Hz.
        shaft_hz: f64,
    },
}

/// A signal to analyse and what is known about the gears.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignalInput<'a> {
    /// Samples, uniform in time (e.g. the DTE in m, an acceleration in m/s²).
    pub values: &'a [f64],
    /// Sample rate fs, Hz.
    pub sample_rate_hz: f64,
    /// Pinion angle of the samples.
    pub pinion_angle: PinionAngle<'a>,
    /// Pinion teeth z1 (the TSA is over pinion revolutions).
    pub pinion_teeth: u32,
    /// Gear teeth z2, for the gear sidebands (optional).
    pub gear_teeth: Option<u32>,
    /// Pinion angle θ1 (rad, any multiple of 2π) at which the faulty tooth is in mesh, e.g. its
    /// pitch-point passage; only carried to the results (reduced to [0, 2π)) to mark the TSA.
    pub faulty_tooth_angle_rad: Option<f64>,
}

/// Settings of [`analyze`]; `Default` gives the documented defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisOptions {
    /// Window of the time and order spectra. Default Hann.
    pub window: Window,
    /// Mesh harmonics listed. Default 5.
    pub harmonics: u32,
    /// Sidebands ±1 … ±n listed around each harmonic. Default 3.
    pub sidebands: u32,
    /// Which orders are regular in the TSA (shaft orders, sidebands). Default 2 and 1.
    pub shaft_orders: u32,
    /// Sidebands ±1 … ±n of each mesh harmonic counted as regular (removed from the difference
    /// signal). Default 1 (Lebold's first-order sidebands).
    pub regular_sidebands: u32,
    /// Samples per revolution of the angle-domain signal. Default
    /// [`default_samples_per_rev`] of fs and the mean speed.
    pub samples_per_rev: Option<usize>,
    /// Welch settings. Default: Hann, half overlap, segments of the largest power of two ≤ a
    /// quarter of the record (at most 65 536).
    pub welch: Option<WelchOptions>,
    /// Numerical floor of the difference and residual signals, as a fraction of the TSA's AC
    /// RMS. Default [`DIFFERENCE_FLOOR`]. A difference signal d with RMS(d) ≤ floor · RMS(TSA − x̄)
    /// is taken as numerical noise (resampling error, round-off): FM4, M6A and M8A are then
    /// `None`, as is NA4 when the residual is below the floor. 0 reports every moment of a
    /// signal with non-zero variance.
    pub difference_floor: f64,
    /// Compute the [`Spectra`] (steps 2–4). Default true; false leaves [`Analysis::spectra`]
    /// `None` (a `simulate` run's indicators, whose spectra only its plots need).
    pub spectra: bool,
}

/// Default [`AnalysisOptions::difference_floor`]: 1e-3 (−60 dB) of the TSA's AC RMS.
///
/// Why this value: a noise-free simulated healthy mesh is periodic in the mesh, so its true
/// difference signal is zero; what the chain finds instead is the error of resampling a
/// uniformly timed record to angle at the stiffness jumps, which is not mesh-periodic (see
/// [`super::tracking`]). For the seed pair at 100 kHz on a mesh-locked grid
/// ([`super::resample::mesh_locked_samples_per_rev`]) that error is 3.4e-4 of the TSA's RMS with
/// cubic Lagrange resampling and 1.4e-4 with cubic Hermite (δ, δ̇); the smallest simulated crack
/// (10 % stiffness reduction) gives 7.1e-2, and measured signals carry sensor noise far above
/// −60 dB. The floor sits 3× above the Lagrange error and 70× below the 10 % crack. The error
/// grows as the sample rate falls (≈ h^2.5), so `simulate` raises the floor to the error it
/// measures on each run ([`super::tracking::ResamplingCheck`]).
pub const DIFFERENCE_FLOOR: f64 = 1e-3;

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            window: Window::Hann,
            harmonics: 5,
            sidebands: 3,
            shaft_orders: 2,
            regular_sidebands: 1,
            samples_per_rev: None,
            welch: None,
            difference_floor: DIFFERENCE_FLOOR,
            spectra: true,
        }
    }
}

/// The spectra of an analysed record (steps 2–4 of the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Spectra {
    /// Amplitude spectrum of x − x̄ in Hz.
    pub spectrum: Spectrum,
    /// Welch PSD of x, per Hz.
    pub psd: Psd,
    /// Amplitude spectrum of the angle-domain signal over R whole revolutions, in pinion orders.
    pub order_spectrum: Spectrum,
    /// Mesh harmonics and sidebands read from `order_spectrum` (frequencies in orders).
    pub lines: Vec<SpectralLine>,
}

/// Everything [`analyze`] finds.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Sample rate fs, Hz.
    pub sample_rate_hz: f64,
    /// Mean pinion rotation frequency f1, Hz.
    pub shaft_hz: f64,
    /// Mesh frequency z1 f1, Hz.
    pub mesh_hz: f64,
    /// Statistics of the raw signal.
    pub statistics: SignalStatistics,
    /// The spectra; None when [`AnalysisOptions::spectra`] is false.
    pub spectra: Option<Spectra>,
    /// The time-synchronous average.
    pub tsa: Tsa,
    /// Its regular, residual and difference signals.
    pub decomposition: Decomposition,
    /// The indicators.
    pub indicators: Indicators,
    /// The faulty tooth's angle in [0, 2π), rad, if given.
    pub faulty_tooth_angle_rad: Option<f64>,
    /// RMS of the difference signal over the TSA's AC RMS (compared with the floor).
    pub difference_level: f64,
    /// RMS of the residual signal over the TSA's AC RMS (compared with the floor).
    pub residual_level: f64,
    /// The floor used ([`AnalysisOptions::difference_floor`]).
    pub difference_floor: f64,
    /// The orders counted as regular in the decomposition.
    pub orders: RegularOrders,
}

impl Analysis {
    /// The spectra, or [`Error::SpectraNotComputed`] when [`AnalysisOptions::spectra`] left them
    /// out.
    pub fn computed_spectra(&self) -> Result<&Spectra> {
        self.spectra.as_ref().ok_or(Error::SpectraNotComputed)
    }

    /// Recomputes the indicators with another numerical floor (e.g. raised to a measured
    /// resampling error, [`super::tracking::ResamplingCheck`]).
    pub fn set_difference_floor(&mut self, floor: f64) {
        self.difference_floor = floor;
        self.indicators =
            indicators_with_floor(&self.tsa, &self.decomposition, self.orders.pinion_teeth, floor);
    }

    /// True when FM4, M6A and M8A are undefined because the difference signal is at or below
    /// the floor (numerical noise), not because the signal has no variance at all.
    pub fn difference_below_floor(&self) -> bool {
        self.difference_level <= self.difference_floor
    }

    /// True when NA4 is undefined because the residual signal is at or below the floor.
    pub fn residual_below_floor(&self) -> bool {
        self.residual_level <= self.difference_floor
    }
}

/// Runs the chain (module documentation) with a fresh [`FftPlanner`].
pub fn analyze(input: &SignalInput, options: &AnalysisOptions) -> Result<Analysis> {
    analyze_with(&mut FftPlanner::new(), input, options)
}

/// [`analyze`] reusing `planner`'s FFT plans (for many signals of the same length).
pub fn analyze_with(
    planner: &mut FftPlanner,
    input: &SignalInput,
    options: &AnalysisOptions,
) -> Result<Analysis> {
    let x = input.values;
    let fs = input.sample_rate_hz;
    check_signal("signal", x)?;
    check_rate(fs)?;
    if input.pinion_teeth == 0 {
        return Err(Error::InvalidParameter {
            name: "pinion teeth z1",
            value: 0.0,
            rule: "must be at least 1",
        });
    }
    let resampled;
    let (angle_signal, shaft_hz) = match input.pinion_angle {
        PinionAngle::Tracked { signal, shaft_hz } => {
            require_positive("shaft frequency f1 (Hz)", shaft_hz)?;
            check_signal("angle-domain signal", &signal.values)?;
            check_nyquist(input.pinion_teeth, options, signal.samples_per_rev, shaft_hz)?;
            (signal, shaft_hz)
        }
        PinionAngle::ConstantSpeed { shaft_hz } => {
            require_positive("shaft frequency f1 (Hz)", shaft_hz)?;
            let theta = constant_speed_angle(x.len(), fs, shaft_hz, 0.0);
            resampled = resample(x, &theta, fs, shaft_hz, input.pinion_teeth, options)?;
            (&resampled, shaft_hz)
        }
        PinionAngle::Measured(theta) => {
            super::resample::check_angle(theta, x.len())?;
            let shaft_hz = mean_shaft_frequency(theta, fs);
            resampled = resample(x, theta, fs, shaft_hz, input.pinion_teeth, options)?;
            (&resampled, shaft_hz)
        }
    };
    let tsa = time_synchronous_average(angle_signal, 1)?;
    let spectra = match options.spectra {
        true => Some(spectra_of(planner, input, angle_signal, options)?),
        false => None,
    };
    let orders = RegularOrders {
        pinion_teeth: input.pinion_teeth,
        shaft_orders: options.shaft_orders,
        sidebands: options.regular_sidebands,
    };
    let decomposition = decompose(planner, &tsa, &orders)?;
    let floor = options.difference_floor;
    let indicators = indicators_with_floor(&tsa, &decomposition, input.pinion_teeth, floor);
    let ac_rms = ind::variance(&tsa.values).sqrt();
    let level = |s: &[f64]| if ac_rms > 0.0 { ind::rms(s) / ac_rms } else { 0.0 };
    Ok(Analysis {
        sample_rate_hz: fs,
        shaft_hz,
        mesh_hz: shaft_hz * input.pinion_teeth as f64,
        statistics: SignalStatistics::of(x),
        spectra,
        tsa,
        indicators,
        faulty_tooth_angle_rad: input.faulty_tooth_angle_rad.map(|a| a.rem_euclid(2.0 * PI)),
        difference_level: level(&decomposition.difference),
        residual_level: level(&decomposition.residual),
        difference_floor: floor,
        decomposition,
        orders,
    })
}

/// The spectra (steps 2–4 of the module documentation) of `input`'s time record and of its
/// angle-domain copy `angle` over its whole revolutions (the TSA's), with `options`' window,
/// Welch settings, harmonics and sidebands: what [`analyze_with`] computes when
/// [`AnalysisOptions::spectra`] is true, bit for bit, given the same `angle` (the one of
/// [`PinionAngle::Tracked`]; `input.pinion_angle` itself is not read).
pub fn spectra_of(
    planner: &mut FftPlanner,
    input: &SignalInput,
    angle: &AngleSignal,
    options: &AnalysisOptions,
) -> Result<Spectra> {
    let (x, fs) = (input.values, input.sample_rate_hz);
    let n = angle.samples_per_rev;
    // The whole revolutions, counted as `time_synchronous_average` counts them.
    let revolutions = angle.values.len() / n.max(1);
    if revolutions == 0 {
        return Err(Error::TooFewRevolutions {
            revolutions: angle.revolutions(),
            samples: angle.values.len(),
            needed: 1,
        });
    }
    let whole = &angle.values[..revolutions * n];
    let spectrum = amplitude_spectrum(planner, &remove_mean(x), fs, options.window)?;
    let psd = welch_psd(planner, x, fs, &options.welch.unwrap_or_else(|| default_welch(x.len())))?;
    let order_spectrum = amplitude_spectrum(planner, &remove_mean(whole), n as f64, options.window)?;
    let expected = expected_lines(input.pinion_teeth, input.gear_teeth, options.harmonics, options.sidebands);
    let lines = locate_lines(&order_spectrum, 1.0, &expected);
    Ok(Spectra { spectrum, psd, order_spectrum, lines })
}

/// Resamples a time record to the angle grid of `options` (4-point Lagrange, [`resample_to_angle`]).
fn resample(
    x: &[f64],
    theta: &[f64],
    fs: f64,
    shaft_hz: f64,
    pinion_teeth: u32,
    options: &AnalysisOptions,
) -> Result<super::resample::AngleSignal> {
    let samples_per_rev = options.samples_per_rev.unwrap_or_else(|| default_samples_per_rev(fs, shaft_hz));
    check_nyquist(pinion_teeth, options, samples_per_rev, shaft_hz)?;
    resample_to_angle(x, theta, samples_per_rev)
}

/// The indicators of a TSA and its decomposition (definitions in [`super::indicators`]), with
/// the default floor [`DIFFERENCE_FLOOR`].
pub fn indicators_of(tsa: &Tsa, parts: &Decomposition, pinion_teeth: u32) -> Indicators {
    indicators_with_floor(tsa, parts, pinion_teeth, DIFFERENCE_FLOOR)
}

/// The indicators of a TSA and its decomposition. Moments of a difference or residual signal
/// whose RMS is at most `floor` times the TSA's AC RMS (numerical noise: an ideal periodic mesh
/// with nothing else in it) are `None`; so are they when that RMS is exactly zero.
pub fn indicators_with_floor(tsa: &Tsa, parts: &Decomposition, pinion_teeth: u32, floor: f64) -> Indicators {
    let x = &tsa.values;
    let ac_rms = ind::variance(x).sqrt();
    let significant = |s: &[f64]| {
        let r = ind::rms(s);
        r > 0.0 && r > floor * ac_rms
    };
    let z = pinion_teeth as usize;
    let amplitudes = &parts.order_amplitude;
    let mesh: Vec<f64> =
        amplitudes.iter().enumerate().filter(|(m, _)| *m > 0 && m % z == 0).map(|(_, a)| *a).collect();
    let difference = significant(&parts.difference).then_some(&parts.difference[..]);
    let residual = significant(&parts.residual).then_some(&parts.residual[..]);
    let sideband = |m: usize| amplitudes.get(m).copied().unwrap_or(0.0);
    Indicators {
        rms: ac_rms,
        peak: ind::peak(x),
        peak_to_peak: ind::peak_to_peak(x),
        crest_factor: ind::crest_factor(x),
        kurtosis: ind::kurtosis(x),
        fm0: ind::fm0(x, &mesh),
        fm4: difference.and_then(ind::fm4),
        m6a: difference.and_then(ind::m6a),
        m8a: difference.and_then(ind::m8a),
        na4: residual.and_then(|r| ind::na4(r, &[])),
        energy_ratio: ind::energy_ratio(&parts.difference, &parts.regular),
        sideband_level: ind::sideband_level_factor(sideband(z - 1), sideband(z + 1), x),
    }
}

/// x − x̄.
fn remove_mean(x: &[f64]) -> Vec<f64> {
    let m = ind::mean(x);
    x.iter().map(|v| v - m).collect()
}

/// The default Welch settings for a record of `len` samples.
fn default_welch(len: usize) -> WelchOptions {
    let quarter = (len / 4).max(2);
    let segment_len = if len < 16 { len.max(2) } else { (1usize << quarter.ilog2()).min(65_536) };
    WelchOptions { segment_len, overlap: segment_len / 2, window: Window::Hann }
}

/// The angle-domain signal must hold the first mesh harmonic and the sidebands analysed.
fn check_nyquist(z1: u32, options: &AnalysisOptions, samples_per_rev: usize, shaft_hz: f64) -> Result<()> {
    let highest_order = z1 + options.regular_sidebands.max(1);
    if 2 * (highest_order as usize) < samples_per_rev {
        return Ok(());
    }
    Err(Error::MeshAboveNyquist {
        mesh_hz: z1 as f64 * shaft_hz,
        highest_order,
        nyquist_hz: samples_per_rev as f64 / 2.0 * shaft_hz,
    })
}
