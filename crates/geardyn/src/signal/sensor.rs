//! The measurement chain of a synthetic sensor (SPEC §9): what an accelerometer on the housing
//! records of a simulated channel.
//!
//! ```text
//!   x(t_n) ──▶ housing resonance H_r ──▶ anti-alias low-pass H_aa ──▶ resample to f_s ──▶ + noise
//!   (run rate)   ω0²/(s² + 2ζω0 s + ω0²)     Butterworth, order 8,       cubic (Catmull–Rom)   white, N(0, σ²)
//!                                            cut-off 0.4 f_s
//! ```
//!
//! - The resonance is one housing mode between the bearing and the accelerometer, a unit-DC-gain
//!   second-order system |H_r(f)| = 1/√((1 − r²)² + (2ζr)²), r = f/f0 (any vibration textbook,
//!   e.g. Inman, Engineering Vibration, Eq. 2.37 normalised).
//! - Both filters are discretised by the bilinear transform with the frequency prewarped at the
//!   filter's own corner (Oppenheim & Schafer, Discrete-Time Signal Processing, 3rd ed., §7.2.2):
//!   the digital response at f is *exactly* the analog one at the warped frequency
//!   Ω(f) = ω_c tan(π f/f_in)/tan(π f_c/f_in), so the resonance peak and the Butterworth corner
//!   sit at the right frequency at any run rate, and the error elsewhere is the warping
//!   Ω/2πf − 1 ≈ (π f/f_in)²/3 (below 1 % for f < f_in/20).
//! - The anti-alias filter is causal (as in a real data acquisition card: it delays the signal
//!   by its group delay, ≈ 0.3 ms at a 20 kHz sensor rate) and attenuates by 20·8·log10(f/f_c) dB
//!   above its corner: ≥ 44 dB for content at 0.75 f_s and above (which would alias into the
//!   band below 0.25 f_s).
//! - Noise: white Gaussian with the RMS σ given, or σ = std(y)·10^(−SNR/20) for a signal-to-noise
//!   ratio in dB on the noise-free sensor output y (its fluctuating part: the standard deviation,
//!   so a DC offset such as the static mesh deflection does not count as signal). The source is
//!   [`GaussianNoise`] (SplitMix64 + Box–Muller): the same seed gives the same record on every
//!   machine.
//!
//! The chain streams ([`Sensor::push`]) so that a run's memory stays the sensor record's.

use std::f64::consts::PI;

use crate::error::{require_positive, Error, Result};
use crate::signal::noise::GaussianNoise;

/// Order of the anti-alias Butterworth low-pass (four biquads).
pub const ANTI_ALIAS_ORDER: usize = 8;
/// Corner of the anti-alias low-pass as a fraction of the sensor's sample rate (0.8 of Nyquist).
pub const ANTI_ALIAS_CUTOFF: f64 = 0.4;

/// One housing resonance between bearing and accelerometer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resonance {
    /// Natural frequency f0, Hz.
    pub natural_frequency: f64,
    /// Damping ratio ζ, in (0, 1).
    pub damping_ratio: f64,
}

/// The sensor's additive white noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SensorNoise {
    /// No noise.
    None,
    /// A signal-to-noise ratio, dB: σ = std(y)·10^(−SNR/20).
    SnrDb(f64),
    /// An RMS σ in the unit of the signal.
    Rms(f64),
}

/// Settings of the measurement chain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorOptions {
    /// The housing resonance (None: the bearing's signal reaches the sensor unchanged).
    pub resonance: Option<Resonance>,
    /// Low-pass before resampling ([`ANTI_ALIAS_ORDER`], corner [`ANTI_ALIAS_CUTOFF`]·f_s).
    pub anti_alias: bool,
    /// The sensor's sample rate f_s, Hz; at most the input's.
    pub sample_rate: f64,
    /// Additive noise.
    pub noise: SensorNoise,
    /// Seed of the noise.
    pub seed: u64,
}

impl SensorOptions {
    /// Checks the settings for an input sampled at `input_rate` Hz.
    pub fn validate(&self, input_rate: f64) -> Result<()> {
        require_positive("input sample rate", input_rate)?;
        require_positive("sensor sample rate", self.sample_rate)?;
        if self.sample_rate > input_rate * (1.0 + 1e-12) {
            return Err(Error::InvalidParameter {
                name: "sensor sample rate",
                value: self.sample_rate,
                rule: "must not exceed the sample rate of the simulated signal",
            });
        }
        if let Some(r) = self.resonance {
            require_positive("resonance natural frequency", r.natural_frequency)?;
            if r.natural_frequency >= 0.5 * input_rate {
                return Err(Error::InvalidParameter {
                    name: "resonance natural frequency",
                    value: r.natural_frequency,
                    rule: "must lie below half the sample rate of the simulated signal",
                });
            }
            if !(r.damping_ratio > 0.0 && r.damping_ratio < 1.0) {
                return Err(Error::InvalidParameter {
                    name: "resonance damping ratio",
                    value: r.damping_ratio,
                    rule: "must lie strictly between 0 and 1",
                });
            }
        }
        match self.noise {
            SensorNoise::SnrDb(v) if !v.is_finite() => Err(Error::InvalidParameter {
                name: "sensor SNR",
                value: v,
                rule: "must be a finite number of dB",
            }),
            SensorNoise::Rms(v) if !(v.is_finite() && v >= 0.0) => Err(Error::InvalidParameter {
                name: "sensor noise RMS",
                value: v,
                rule: "must be zero or a positive number",
            }),
            _ => Ok(()),
        }
    }
}

/// A second-order section y = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²) x, transposed direct
/// form II.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    /// Numerator b0, b1, b2.
    pub b: [f64; 3],
    /// Denominator a1, a2 (a0 = 1).
    pub a: [f64; 2],
    state: [f64; 2],
}

impl Biquad {
    /// The next output for input x.
    #[inline]
    pub fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.state[0];
        self.state[0] = self.b[1] * x - self.a[0] * y + self.state[1];
        self.state[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// |H(e^{j2πf/fs})| of the section, from its coefficients.
    pub fn magnitude(&self, f: f64, fs: f64) -> f64 {
        let w = 2.0 * PI * f / fs;
        let (c1, s1, c2, s2) = (w.cos(), w.sin(), (2.0 * w).cos(), (2.0 * w).sin());
        let num = (self.b[0] + self.b[1] * c1 + self.b[2] * c2).hypot(self.b[1] * s1 + self.b[2] * s2);
        let den = (1.0 + self.a[0] * c1 + self.a[1] * c2).hypot(self.a[0] * s1 + self.a[1] * s2);
        num / den
    }
}

/// The second-order low-pass H(s) = ω0²/(s² + 2ζω0 s + ω0²) (f0 Hz, ζ) discretised at `fs` Hz
/// by the bilinear transform s = K (1 − z⁻¹)/(1 + z⁻¹) prewarped at ω0, K = ω0/tan(π f0/fs):
/// b = ω0² (1, 2, 1)/a0, a = (2(ω0² − K²), K² − 2ζω0K + ω0²)/a0, a0 = K² + 2ζω0K + ω0²
/// (Oppenheim & Schafer §7.2.2).
pub fn second_order_lowpass(f0: f64, zeta: f64, fs: f64) -> Biquad {
    let w0 = 2.0 * PI * f0;
    let k = w0 / (PI * f0 / fs).tan();
    let (k2, w2, d) = (k * k, w0 * w0, 2.0 * zeta * w0 * k);
    let a0 = k2 + d + w2;
    Biquad {
        b: [w2 / a0, 2.0 * w2 / a0, w2 / a0],
        a: [2.0 * (w2 - k2) / a0, (k2 - d + w2) / a0],
        state: [0.0; 2],
    }
}

/// |H(f)| = 1/√((1 − r²)² + (2ζr)²), r = f/f0, of the analog second-order low-pass.
pub fn second_order_magnitude(f: f64, f0: f64, zeta: f64) -> f64 {
    let r = f / f0;
    1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt()
}

/// A Butterworth low-pass of even `order` with corner `fc` Hz at `fs` Hz: order/2 second-order
/// sections with ζ_k = sin(π(2k + 1)/(2·order)) (the pole pairs on the unit circle of the
/// normalised s plane), each discretised by [`second_order_lowpass`] at fc.
pub fn butterworth_lowpass(order: usize, fc: f64, fs: f64) -> Vec<Biquad> {
    (0..order / 2)
        .map(|k| {
            let zeta = (PI * (2 * k + 1) as f64 / (2 * order) as f64).sin();
            second_order_lowpass(fc, zeta, fs)
        })
        .collect()
}

/// A streaming fractional-rate resampler: from samples at `input_rate` (the first at index 0)
/// to samples at `output_rate` at times k/output_rate, by the cubic Catmull–Rom interpolant
/// through the four input samples around each output time (the end samples repeated at the
/// record's ends). Output k falls on input position p_k = k·input_rate/output_rate; when the
/// ratio is an integer every output is an input sample exactly.
#[derive(Debug, Clone)]
pub struct Resampler {
    ratio: f64,
    /// The last four inputs, x[n − 3] … x[n] (n: index of the newest).
    window: [f64; 4],
    received: u64,
    next: u64,
    /// Outputs so far.
    pub output: Vec<f64>,
}

impl Resampler {
    /// From `input_rate` to `output_rate` (Hz, output ≤ input).
    pub fn new(input_rate: f64, output_rate: f64) -> Resampler {
        Resampler {
            ratio: input_rate / output_rate,
            window: [0.0; 4],
            received: 0,
            next: 0,
            output: Vec::new(),
        }
    }

    /// Input position of output k.
    fn position(&self, k: u64) -> f64 {
        k as f64 * self.ratio
    }

    /// Adds the next input sample x[n].
    pub fn push(&mut self, x: f64) {
        if self.received == 0 {
            self.window = [x; 4];
        } else {
            self.window = [self.window[1], self.window[2], self.window[3], x];
        }
        self.received += 1;
        // The outputs in the interval [n − 2, n − 1]: the window holds x[n − 3] … x[n] (x[−1]
        // taken as x[0]).
        let interval = (self.received - 1) as f64 - 2.0;
        while self.position(self.next).floor() <= interval {
            let u = self.position(self.next) - interval;
            let w = self.window;
            self.output.push(catmull_rom(w[0], w[1], w[2], w[3], u));
            self.next += 1;
        }
    }

    /// Emits the outputs of the last interval [L − 1, L] (x[L + 1] taken as x[L]) and returns
    /// all outputs.
    pub fn finish(mut self) -> Vec<f64> {
        if self.received == 0 {
            return self.output;
        }
        let last = (self.received - 1) as f64;
        let w = self.window;
        if self.received == 1 {
            self.output.push(w[3]);
            return self.output;
        }
        while self.position(self.next) <= last + 1e-9 {
            let u = (self.position(self.next) - (last - 1.0)).min(1.0);
            self.output.push(catmull_rom(w[1], w[2], w[3], w[3], u));
            self.next += 1;
        }
        self.output
    }
}

/// The Catmull–Rom cubic through x0…x3 at fraction u ∈ [0, 1] between x1 and x2.
#[inline]
fn catmull_rom(x0: f64, x1: f64, x2: f64, x3: f64, u: f64) -> f64 {
    let a = -0.5 * x0 + 1.5 * x1 - 1.5 * x2 + 0.5 * x3;
    let b = x0 - 2.5 * x1 + 2.0 * x2 - 0.5 * x3;
    let c = 0.5 * (x2 - x0);
    ((a * u + b) * u + c) * u + x1
}

/// What the sensor recorded.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorRecord {
    /// Sample rate, Hz.
    pub sample_rate: f64,
    /// The samples, the first at the time of the first input sample.
    pub values: Vec<f64>,
    /// The same without the noise.
    pub clean: Vec<f64>,
    /// RMS σ of the noise added (0: none), in the unit of the signal.
    pub noise_rms: f64,
    /// Standard deviation of the noise-free sensor output, in the unit of the signal.
    pub signal_std: f64,
}

/// The streaming measurement chain.
#[derive(Debug, Clone)]
pub struct Sensor {
    options: SensorOptions,
    filters: Vec<Biquad>,
    resampler: Resampler,
}

impl Sensor {
    /// A sensor for an input sampled at `input_rate` Hz.
    pub fn new(options: SensorOptions, input_rate: f64) -> Result<Sensor> {
        options.validate(input_rate)?;
        let mut filters = Vec::new();
        if let Some(r) = options.resonance {
            filters.push(second_order_lowpass(r.natural_frequency, r.damping_ratio, input_rate));
        }
        if options.anti_alias {
            filters.extend(butterworth_lowpass(
                ANTI_ALIAS_ORDER,
                ANTI_ALIAS_CUTOFF * options.sample_rate,
                input_rate,
            ));
        }
        Ok(Sensor { options, filters, resampler: Resampler::new(input_rate, options.sample_rate) })
    }

    /// Adds the next input sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        let y = self.filters.iter_mut().fold(x, |v, f| f.step(v));
        self.resampler.push(y);
    }

    /// The record: resampled, with the noise added.
    pub fn finish(self) -> SensorRecord {
        let o = self.options;
        SensorRecord::with_noise(o.sample_rate, self.resampler.finish(), o.noise, o.seed)
    }
}

impl SensorRecord {
    /// A record of the noise-free sensor output `clean` (at `sample_rate` Hz) with white
    /// Gaussian noise of the RMS σ that `noise` gives (σ = std(clean)·10^(−SNR/20) for an SNR)
    /// drawn from the stream of `seed`: the last stage of the chain, on its own so that one
    /// noise-free output can be measured with several noise draws (the data set's
    /// realisations) exactly as [`Sensor::finish`] would.
    pub fn with_noise(sample_rate: f64, clean: Vec<f64>, noise: SensorNoise, seed: u64) -> SensorRecord {
        let signal_std = standard_deviation(&clean);
        let mut values = clean.clone();
        let noise_rms = match noise {
            SensorNoise::None => 0.0,
            SensorNoise::Rms(s) => s,
            SensorNoise::SnrDb(snr) => signal_std * 10f64.powf(-snr / 20.0),
        };
        if noise_rms > 0.0 {
            let mut g = GaussianNoise::new(seed);
            for v in &mut values {
                *v += noise_rms * g.standard_normal();
            }
        }
        SensorRecord { sample_rate, values, clean, noise_rms, signal_std }
    }
}

/// The whole chain on a record sampled at `input_rate` Hz.
pub fn sensor_signal(x: &[f64], input_rate: f64, options: &SensorOptions) -> Result<SensorRecord> {
    let mut s = Sensor::new(*options, input_rate)?;
    for v in x {
        s.push(*v);
    }
    Ok(s.finish())
}

/// Standard deviation (population) of x, 0 for fewer than two values.
fn standard_deviation(x: &[f64]) -> f64 {
    if x.len() < 2 {
        return 0.0;
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
}
