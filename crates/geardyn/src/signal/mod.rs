//! Vibration signal analysis (SPEC §6, issue 6): the chain a gear-diagnostics researcher would
//! otherwise write by hand, for simulated signals (the DTE, an acceleration) and measured ones.
//!
//! One concept per file:
//! - [`window`]: data windows, coherent gain, equivalent noise bandwidth;
//! - [`spectrum`]: one-sided amplitude spectrum (a sine of amplitude A reads A) and Welch PSD;
//! - [`harmonics`]: mesh harmonics and their pinion/gear sidebands, located and read;
//! - [`resample`]: order tracking, from uniform time to uniform pinion angle;
//! - [`tracking`]: order tracking with rates (cubic Hermite on δ, δ̇ and θ1, ω1), streaming;
//! - [`noise`]: seeded Gaussian noise for synthetic measurements;
//! - [`sensor`]: the measurement chain of a synthetic sensor (housing resonance, anti-alias
//!   filter, resampling, noise at an SNR);
//! - [`ringing`]: the frequency and decay of a free damped oscillation (Prony fit);
//! - [`tsa`]: time-synchronous average; regular, residual and difference signals;
//! - [`indicators`]: RMS … NA4, energy ratio, sideband level (Lebold et al. 2000);
//! - [`analysis`]: the whole chain in one call, [`analyze`], as `simulate` and `analyze` use it.
//!
//! Pure computation: slices in, owned results out, typed [`crate::Error`]s for bad input.

pub mod analysis;
pub mod harmonics;
pub mod indicators;
pub mod noise;
pub mod resample;
pub mod ringing;
pub mod sensor;
pub mod spectrum;
pub mod tracking;
pub mod tsa;
pub mod window;

pub use analysis::{
    analyze, spectra_of, Analysis, AnalysisOptions, PinionAngle, SignalInput, Spectra, DIFFERENCE_FLOOR,
};
pub use harmonics::{LineKind, SpectralLine};
pub use indicators::{Indicators, SignalStatistics};
pub use noise::GaussianNoise;
pub use resample::AngleSignal;
pub use sensor::{sensor_signal, Resonance, Sensor, SensorNoise, SensorOptions, SensorRecord};
pub use spectrum::{amplitude_spectrum, welch_psd, FftPlanner, Psd, Spectrum, WelchOptions};
pub use tracking::{
    resample_to_angle_with_rates, HermiteResampler, RecordTsa, ResamplingCheck, TrackedSample,
};
pub use tsa::{Decomposition, RegularOrders, Tsa};
pub use window::Window;

use crate::error::{Error, Result};

/// Checks that a signal is non-empty and finite.
pub(crate) fn check_signal(signal: &'static str, x: &[f64]) -> Result<()> {
    if x.is_empty() {
        return Err(Error::EmptySignal { signal });
    }
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFiniteSample { signal, index, value: x[index] }),
        None => Ok(()),
    }
}

/// Checks a sample rate (Hz, or samples per revolution): finite and > 0.
pub(crate) fn check_rate(fs: f64) -> Result<()> {
    crate::error::require_positive("sample rate fs (Hz)", fs)
}
