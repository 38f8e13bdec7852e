//! Order tracking with rates: resampling to a uniform pinion angle by cubic **Hermite**
//! interpolation, when the signal's time derivative and the pinion speed are known at every
//! sample (a simulation: the DTE δ with δ̇, the angle θ1 with ω1). Streaming: samples are pushed
//! one at a time and only the angle-domain output is kept, so a run can be analysed while it is
//! written without storing θ1.
//!
//! On each sample interval [t_i, t_i + h], h = 1/fs, with τ = (t − t_i)/h ∈ [0, 1], a quantity f
//! with value and rate at both ends is the cubic Hermite interpolant (Burden & Faires,
//! Numerical Analysis, §3.4)
//!
//!   f(τ) = H00(τ) f_i + H10(τ) h ḟ_i + H01(τ) f_{i+1} + H11(τ) h ḟ_{i+1},
//!   H00 = 2τ³ − 3τ² + 1, H10 = τ³ − 2τ² + τ, H01 = −2τ³ + 3τ², H11 = τ³ − τ².
//!
//! For each grid angle φ_j = j·2π/N_rev in the interval, τ_j solves θ(τ) = φ_j (Newton from the
//! linear guess, kept inside the bracket [0, 1], on the angle travelled since the interval's
//! start, `AngleStep`) and the output is x(τ_j). A second signal on the same samples (a
//! measured record's noise-free copy) can ride along at the same τ_j
//! ([`HermiteResampler::with_companion`]).
//!
//! Accuracy. Where the signal is smooth the error is at most h⁴ max|x⁗|/384 (Burden & Faires,
//! Thm 3.9): for a sinusoid of normalised frequency ν = f/fs, (2πν)⁴/384 of its amplitude —
//! 9 times below the 4-point Lagrange cubic of [`super::resample`] ((3/128)(2πν)⁴), e.g.
//! 5.3e-5 against 4.7e-4 of the amplitude for the seed pair's 6.2 kHz mesh mode at 100 kHz. In
//! an interval where x's second derivative jumps (a mesh-stiffness jump: δ̈ jumps by Δk δ/m_e)
//! the error is O(h² Δẍ) in that one interval only (Lagrange spreads it over the three intervals
//! whose stencil holds the jump). Those errors are not locked to the mesh period (the sample
//! times fall differently in every mesh period), so they survive the TSA and are what a
//! noise-free healthy run's difference signal is made of; see
//! [`super::analysis::AnalysisOptions::difference_floor`].

use std::f64::consts::PI;

use super::indicators::{rms, variance};
use super::resample::AngleSignal;
use super::spectrum::FftPlanner;
use super::tsa::{decompose, RegularOrders, Tsa};
use crate::error::{Error, Result};

/// One sample of a tracked signal: pinion angle and speed, signal value and rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackedSample {
    /// Unwrapped pinion angle θ1, rad.
    pub theta: f64,
    /// Pinion speed ω1 = dθ1/dt, rad/s.
    pub omega: f64,
    /// Signal value x.
    pub value: f64,
    /// Signal rate dx/dt, (unit of x)/s.
    pub rate: f64,
}

/// The cubic Hermite basis H00, H10, H01, H11 at τ (module documentation).
fn hermite_basis(t: f64) -> [f64; 4] {
    let (t2, t3) = (t * t, t * t * t);
    [2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + t, -2.0 * t3 + 3.0 * t2, t3 - t2]
}

/// The Hermite interpolant of (a, rate_a) and (b, rate_b) over a step h, at τ.
fn hermite(a: f64, rate_a: f64, b: f64, rate_b: f64, h: f64, t: f64) -> f64 {
    let w = hermite_basis(t);
    w[0] * a + w[1] * h * rate_a + w[2] * b + w[3] * h * rate_b
}

/// The Hermite interpolant of θ on one sample interval (module documentation) as the angle
/// travelled since the interval's start, in powers of τ:
///
///   u(τ) = θ(τ) − θ_a = c1 τ + c2 τ² + c3 τ³,
///   c1 = h ω_a,  c2 = 3Δθ − 2h ω_a − h ω_b,  c3 = h ω_a + h ω_b − 2Δθ,  Δθ = θ_b − θ_a (rad).
///
/// Why u and not θ: an evaluation of θ(τ) rounds at ε|θ|, which grows with the revolutions
/// (6e-11 of a 1 MHz step after 6 revolutions), and the Newton iteration then wanders at that
/// level; u rounds at ε Δθ, and φ − θ_a is exact for a grid angle φ in the interval (Sterbenz).
#[derive(Debug, Clone, Copy)]
struct AngleStep {
    theta_a: f64,
    delta: f64,
    c: [f64; 3],
}

impl AngleStep {
    fn new(a: &TrackedSample, b: &TrackedSample, h: f64) -> AngleStep {
        let delta = b.theta - a.theta;
        let (wa, wb) = (h * a.omega, h * b.omega);
        AngleStep { theta_a: a.theta, delta, c: [wa, 3.0 * delta - 2.0 * wa - wb, wa + wb - 2.0 * delta] }
    }

    /// τ ∈ [0, 1] where θ(τ) = φ: Newton from the linear guess, with bisection of the bracket
    /// whenever a step would leave it. Newton's next error is about K s², s the step and
    /// K = |u″|/(2u′), so a step s ≤ 1e-8 with K s² ≤ 1e-17 is taken as converged without
    /// another evaluation (two evaluations for most grid points).
    fn solve(&self, phi: f64) -> f64 {
        let [c1, c2, c3] = self.c;
        let v = phi - self.theta_a;
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        let mut t = (v / self.delta).clamp(0.0, 1.0);
        for _ in 0..40 {
            let g = ((c3 * t + c2) * t + c1) * t - v;
            if g == 0.0 {
                return t;
            }
            if g < 0.0 {
                lo = t;
            } else {
                hi = t;
            }
            let dg = (3.0 * c3 * t + 2.0 * c2) * t + c1;
            let newton = t - g / dg;
            // Inclusive: at the root within an ulp, Newton lands on the bound just set.
            let is_newton = dg > 0.0 && newton >= lo && newton <= hi;
            let next = if is_newton { newton } else { 0.5 * (lo + hi) };
            let step = (next - t).abs();
            let curvature = (6.0 * c3 * t + 2.0 * c2).abs() / (2.0 * dg);
            if step <= 1e-15 || (is_newton && step <= 1e-8 && curvature * step * step <= 1e-17) {
                return next;
            }
            t = next;
        }
        t
    }
}

/// Streaming resampler to a uniform pinion angle by cubic Hermite interpolation (module
/// documentation). Push the samples in time order, then [`HermiteResampler::finish`].
#[derive(Debug, Clone)]
pub struct HermiteResampler {
    samples_per_rev: usize,
    step: f64,
    h: f64,
    previous: Option<TrackedSample>,
    first_theta: f64,
    count: usize,
    first: i64,
    next: i64,
    output: Output,
    companion: Option<Companion>,
    problem: Option<Error>,
}

/// Where the angle-domain samples go.
#[derive(Debug, Clone)]
enum Output {
    /// Kept, in grid order.
    Signal(Vec<f64>),
    /// Folded into a TSA.
    Folded(Fold),
}

/// A TSA folded while the samples arrive: each whole revolution (counted from the first grid
/// sample, as [`super::tsa::time_synchronous_average`] does) is added to `sums`; `block` holds
/// the revolution in progress.
#[derive(Debug, Clone)]
struct Fold {
    sums: Vec<f64>,
    block: Vec<f64>,
    revolutions: usize,
}

impl Fold {
    fn new(samples_per_rev: usize) -> Fold {
        Fold { sums: vec![0.0; samples_per_rev], block: Vec::with_capacity(samples_per_rev), revolutions: 0 }
    }

    /// Adds the angle-domain sample of grid index `index`.
    fn store(&mut self, v: f64, index: i64) {
        let n = self.sums.len();
        self.block.push(v);
        if self.block.len() == n {
            // block[j] has grid index index − (n − 1) + j; the TSA index is that mod n.
            let start = (index - (n as i64 - 1)).rem_euclid(n as i64) as usize;
            for (j, b) in self.block.iter().enumerate() {
                self.sums[(start + j) % n] += b;
            }
            self.block.clear();
            self.revolutions += 1;
        }
    }

    /// The average of the whole revolutions folded (None before the first).
    fn tsa(self) -> Option<Tsa> {
        let r = self.revolutions;
        (r > 0).then(|| Tsa { values: self.sums.iter().map(|s| s / r as f64).collect(), revolutions: r })
    }
}

/// A second signal on the same samples (a measured record's noise-free copy), resampled with
/// the τ solved for the first one and folded into a TSA ([`HermiteResampler::with_companion`]).
#[derive(Debug, Clone)]
struct Companion {
    /// Value and rate of the previous sample.
    previous: (f64, f64),
    fold: Fold,
}

impl HermiteResampler {
    /// A resampler for samples at `sample_rate_hz` onto `samples_per_rev` points per pinion
    /// revolution; `expected_samples` (the record's length, if known) reserves the output.
    pub fn new(samples_per_rev: usize, sample_rate_hz: f64, expected_samples: usize) -> Result<Self> {
        super::check_rate(sample_rate_hz)?;
        if samples_per_rev < 4 {
            return Err(Error::InvalidParameter {
                name: "samples per revolution",
                value: samples_per_rev as f64,
                rule: "must be at least 4",
            });
        }
        Ok(HermiteResampler {
            samples_per_rev,
            step: 2.0 * PI / samples_per_rev as f64,
            h: 1.0 / sample_rate_hz,
            previous: None,
            first_theta: 0.0,
            count: 0,
            first: 0,
            next: 0,
            output: Output::Signal(Vec::with_capacity(expected_samples + samples_per_rev / 8)),
            companion: None,
            problem: None,
        })
    }

    /// A resampler that keeps only the time-synchronous average of what it is given (memory
    /// of two revolutions whatever the record's length); finish with
    /// [`HermiteResampler::finish_tsa`].
    pub fn folding(samples_per_rev: usize, sample_rate_hz: f64) -> Result<Self> {
        let mut r = HermiteResampler::new(samples_per_rev, sample_rate_hz, 0)?;
        r.output = Output::Folded(Fold::new(samples_per_rev));
        Ok(r)
    }

    /// Also folds a companion signal into a TSA: a second value and rate given with each
    /// sample ([`HermiteResampler::push_with_companion`]; [`HermiteResampler::push`] takes the
    /// sample's own), interpolated at the same τ. For a measured record and its noise-free copy
    /// (same θ1, ω1): the companion's TSA is bit for bit that of a [`HermiteResampler::folding`]
    /// resampler fed the copy, without solving the angle inversion a second time.
    pub fn with_companion(mut self) -> Self {
        debug_assert_eq!(self.count, 0, "a companion must see every sample");
        self.companion = Some(Companion { previous: (0.0, 0.0), fold: Fold::new(self.samples_per_rev) });
        self
    }

    /// Stops folding the companion (its TSA is then not needed).
    pub fn drop_companion(&mut self) {
        self.companion = None;
    }

    /// Stores the angle-domain sample of grid index `self.next`.
    fn store(&mut self, v: f64) {
        match &mut self.output {
            Output::Signal(values) => values.push(v),
            Output::Folded(fold) => fold.store(v, self.next),
        }
    }

    /// Adds the next sample. A non-finite value or an angle that does not increase is kept as
    /// the error [`HermiteResampler::finish`] returns; later samples are then ignored. A
    /// companion ([`HermiteResampler::with_companion`]) takes the sample's value and rate.
    pub fn push(&mut self, s: TrackedSample) {
        self.push_with_companion(s, s.value, s.rate);
    }

    /// [`HermiteResampler::push`], with the companion's value and rate at this sample (ignored
    /// without a companion).
    pub fn push_with_companion(&mut self, s: TrackedSample, companion_value: f64, companion_rate: f64) {
        if self.problem.is_some() {
            return;
        }
        let index = self.count;
        self.count += 1;
        let bad = [s.theta, s.omega, s.value, s.rate, companion_value, companion_rate]
            .into_iter()
            .find(|v| !v.is_finite());
        if let Some(value) = bad {
            self.problem = Some(Error::NonFiniteSample { signal: "tracked signal", index, value });
            return;
        }
        let c = (companion_value, companion_rate);
        let Some(a) = self.previous else {
            self.first_theta = s.theta;
            // Grid points within 1e-9 of a step outside the record still count (round-off).
            self.first = (s.theta / self.step - 1e-9).ceil() as i64;
            self.next = self.first;
            self.emit_at_start(&s, c.0);
            self.previous = Some(s);
            if let Some(companion) = &mut self.companion {
                companion.previous = c;
            }
            return;
        };
        if !(s.theta > a.theta) {
            self.problem = Some(Error::AngleNotIncreasing { index, previous: a.theta, value: s.theta });
            return;
        }
        let angle = AngleStep::new(&a, &s, self.h);
        while (self.next as f64) * self.step <= s.theta + 1e-9 * self.step {
            let t = angle.solve(self.next as f64 * self.step);
            self.store(hermite(a.value, a.rate, s.value, s.rate, self.h, t));
            if let Some(companion) = &mut self.companion {
                let (value, rate) = companion.previous;
                companion.fold.store(hermite(value, rate, c.0, c.1, self.h, t), self.next);
            }
            self.next += 1;
        }
        self.previous = Some(s);
        if let Some(companion) = &mut self.companion {
            companion.previous = c;
        }
    }

    /// A grid point within round-off below the first sample takes the first sample's value
    /// (and the companion's).
    fn emit_at_start(&mut self, s: &TrackedSample, companion_value: f64) {
        while (self.next as f64) * self.step <= s.theta {
            self.store(s.value);
            if let Some(companion) = &mut self.companion {
                companion.fold.store(companion_value, self.next);
            }
            self.next += 1;
        }
    }

    /// Samples pushed so far.
    pub fn samples(&self) -> usize {
        self.count
    }

    /// Mean pinion rotation frequency over the samples pushed, (θ_last − θ_0)/(2π (n − 1) h), Hz.
    pub fn mean_shaft_frequency(&self) -> f64 {
        match self.previous {
            Some(last) if self.count > 1 => {
                (last.theta - self.first_theta) / (2.0 * PI) / ((self.count - 1) as f64 * self.h)
            }
            _ => 0.0,
        }
    }

    /// The first problem met while pushing, or too few samples.
    fn check(&self) -> Result<()> {
        match &self.problem {
            Some(e) => Err(e.clone()),
            None if self.count < 2 => {
                Err(Error::SignalTooShort { samples: self.count, needed: 2, what: "Hermite resampling" })
            }
            None => Ok(()),
        }
    }

    /// The angle-domain signal, or the first problem met while pushing. (Empty for a
    /// [`HermiteResampler::folding`] resampler.)
    pub fn finish(self) -> Result<AngleSignal> {
        self.finish_with_companion().map(|(signal, _)| signal)
    }

    /// [`HermiteResampler::finish`] and the companion's TSA (None without a companion; an
    /// error when no whole revolution was pushed).
    pub fn finish_with_companion(self) -> Result<(AngleSignal, Option<Result<Tsa>>)> {
        self.check()?;
        let too_few = self.too_few_revolutions();
        let companion = self.companion.map(|c| c.fold.tsa().ok_or(too_few));
        let values = match self.output {
            Output::Signal(values) => values,
            Output::Folded(_) => Vec::new(),
        };
        let signal = AngleSignal { samples_per_rev: self.samples_per_rev, first: self.first, values };
        Ok((signal, companion))
    }

    /// The error of a record with no whole revolution.
    fn too_few_revolutions(&self) -> Error {
        let covered = self.mean_shaft_frequency() * (self.count.saturating_sub(1)) as f64 * self.h;
        Error::TooFewRevolutions { revolutions: covered, samples: self.count, needed: 1 }
    }

    /// The TSA over the whole revolutions pushed (index 0 = pinion angle 0 mod 2π), the same
    /// as [`super::tsa::time_synchronous_average`] of [`HermiteResampler::finish`]'s signal.
    pub fn finish_tsa(self) -> Result<Tsa> {
        self.check()?;
        let too_few = self.too_few_revolutions();
        match self.output {
            Output::Folded(fold) => fold.tsa().ok_or(too_few),
            Output::Signal(values) => {
                let signal = AngleSignal { samples_per_rev: self.samples_per_rev, first: self.first, values };
                super::tsa::time_synchronous_average(&signal, 1)
            }
        }
    }
}

/// Resamples `x` (uniform in time at `sample_rate_hz`, with its rate `x_rate`) onto a uniform
/// pinion-angle grid, given θ1 (rad) and ω1 (rad/s) at each sample: the batch form of
/// [`HermiteResampler`].
pub fn resample_to_angle_with_rates(
    x: &[f64],
    x_rate: &[f64],
    theta: &[f64],
    omega: &[f64],
    sample_rate_hz: f64,
    samples_per_rev: usize,
) -> Result<AngleSignal> {
    super::check_signal("signal", x)?;
    for (len, what) in [(x_rate.len(), "signal rate"), (omega.len(), "pinion speed")] {
        if len != x.len() {
            return Err(Error::SignalLengthMismatch { what, expected: x.len(), found: len });
        }
    }
    super::resample::check_angle(theta, x.len())?;
    let mut r = HermiteResampler::new(samples_per_rev, sample_rate_hz, x.len())?;
    for i in 0..x.len() {
        r.push(TrackedSample { theta: theta[i], omega: omega[i], value: x[i], rate: x_rate[i] });
    }
    r.finish()
}

/// A measurement of the resampling error of a noise-free signal: the same samples go through
/// two folding resamplers, one with every sample (step h) and one with every second sample
/// (step 2h), and the estimate is
///
///   E = RMS(d_h − d_2h) / RMS(x̄_h − mean),
///
/// d the difference signals of the two TSAs, x̄_h the fine TSA. The physical content of d is the
/// same in both and cancels; what is left is the two resampling errors. The coarse one is the
/// larger: ×16 where the signal is smooth (h⁴), ×5.6 measured in the intervals holding a
/// stiffness jump (the seed pair, 100–400 kHz); so E is some 3–6 times the error of the fine
/// resampling (measured: 5.4× for the seed pair at 100 kHz, 3.5× for the closed form of
/// `tests/signal_tracking.rs`) — a conservative floor for the difference signal (RMS(d)/RMS(TSA) ≤ E is
/// numerical noise). Feed it the signal *before* any synthetic sensor noise is added, which
/// would not cancel.
#[derive(Debug, Clone)]
pub struct ResamplingCheck {
    /// The fine folded TSA (None: the analysed record's own, [`ResamplingCheck::sharing_fine`]).
    fine: Option<HermiteResampler>,
    coarse: HermiteResampler,
    index: usize,
}

/// The analysed record's TSA and its difference signal, when they are the check's fine ones.
#[derive(Debug, Clone, Copy)]
pub struct RecordTsa<'a> {
    /// The record's TSA.
    pub tsa: &'a Tsa,
    /// Its difference signal ([`decompose`] with the check's orders).
    pub difference: &'a [f64],
}

impl ResamplingCheck {
    /// A check for samples at `sample_rate_hz` on `samples_per_rev` points per revolution.
    pub fn new(samples_per_rev: usize, sample_rate_hz: f64) -> Result<Self> {
        Ok(ResamplingCheck {
            fine: Some(HermiteResampler::folding(samples_per_rev, sample_rate_hz)?),
            coarse: HermiteResampler::folding(samples_per_rev, 0.5 * sample_rate_hz)?,
            index: 0,
        })
    }

    /// A check whose fine TSA is the analysed record's own: for a record that is the
    /// noise-free signal pushed here, resampled on the same grid by a [`HermiteResampler`] fed
    /// the same samples, so its TSA is the fine folded one bit for bit (the same τ, the same
    /// sums in the same order) and need not be resampled twice. Finish with
    /// [`ResamplingCheck::finish_with`].
    pub fn sharing_fine(samples_per_rev: usize, sample_rate_hz: f64) -> Result<Self> {
        Ok(ResamplingCheck { fine: None, ..ResamplingCheck::new(samples_per_rev, sample_rate_hz)? })
    }

    /// Adds the next sample.
    pub fn push(&mut self, s: TrackedSample) {
        if let Some(fine) = &mut self.fine {
            fine.push(s);
        }
        if self.index % 2 == 0 {
            self.coarse.push(s);
        }
        self.index += 1;
    }

    /// The estimate E (see the type's documentation), relative to the TSA's AC RMS.
    pub fn finish(self, planner: &mut FftPlanner, orders: &RegularOrders) -> Result<f64> {
        self.finish_with(planner, orders, None)
    }

    /// [`ResamplingCheck::finish`], the fine TSA taken from `record` when the check was made
    /// [`ResamplingCheck::sharing_fine`] (which then needs it).
    pub fn finish_with(
        self,
        planner: &mut FftPlanner,
        orders: &RegularOrders,
        record: Option<RecordTsa<'_>>,
    ) -> Result<f64> {
        let (ac, d_fine) = match (self.fine, record) {
            (Some(fine), _) => {
                let tsa = fine.finish_tsa()?;
                (variance(&tsa.values).sqrt(), decompose(planner, &tsa, orders)?.difference)
            }
            (None, Some(r)) => (variance(&r.tsa.values).sqrt(), r.difference.to_vec()),
            (None, None) => {
                return Err(Error::InvalidParameter {
                    name: "resampling check",
                    value: 0.0,
                    rule: "a check sharing the record's fine TSA needs that TSA to finish",
                })
            }
        };
        let coarse = self.coarse.finish_tsa()?;
        let d_coarse = decompose(planner, &coarse, orders)?.difference;
        let diff: Vec<f64> = d_fine.iter().zip(&d_coarse).map(|(a, b)| a - b).collect();
        Ok(if ac > 0.0 { rms(&diff) / ac } else { 0.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_reproduces_cubics() {
        // p(t) = 1 − 2t + 0.5t² − 0.25t³ on [0.3, 0.8]: values and rates at the ends.
        let p = |t: f64| 1.0 - 2.0 * t + 0.5 * t * t - 0.25 * t * t * t;
        let dp = |t: f64| -2.0 + t - 0.75 * t * t;
        let (a, h) = (0.3, 0.5);
        for tau in [0.0, 0.2, 0.5, 0.77, 1.0] {
            let v = hermite(p(a), dp(a), p(a + h), dp(a + h), h, tau);
            assert!((v - p(a + tau * h)).abs() < 1e-14, "τ = {tau}");
        }
    }

    #[test]
    fn angle_inversion_lands_on_the_angle() {
        let a = TrackedSample { theta: 1.0, omega: 100.0, value: 0.0, rate: 0.0 };
        let b = TrackedSample { theta: 1.0 + 1e-3 * 130.0, omega: 160.0, value: 0.0, rate: 0.0 };
        let step = AngleStep::new(&a, &b, 1e-3);
        for phi in [1.0, 1.03, 1.1, 1.13] {
            let t = step.solve(phi);
            let back = hermite(a.theta, a.omega, b.theta, b.omega, 1e-3, t);
            assert!((back - phi).abs() < 1e-13, "φ = {phi}: {back}");
        }
    }

    #[test]
    fn angle_inversion_is_exact_to_the_step_after_many_revolutions() {
        // 1 µs steps 1000 revolutions on (θ ≈ 6283 rad): the angle travelled u(τ) meets φ − θ_a
        // within a few ε of the step Δθ, where θ itself rounds at ε θ = 1.4e-12 rad (1e-8 of
        // the step). Also a speed that changes tenfold within the step, and one that starts
        // or ends at standstill (Newton then converges from one side onto the bound it set).
        let h = 1e-6;
        for (omega_a, omega_b) in
            [(125.66, 125.67), (20.0, 200.0), (200.0, 20.0), (0.0, 200.0), (1.0, 1000.0), (200.0, 0.0)]
        {
            let theta_a = 2.0 * PI * 1000.0 + 0.123;
            let delta = 0.5 * h * (omega_a + omega_b);
            let a = TrackedSample { theta: theta_a, omega: omega_a, value: 0.0, rate: 0.0 };
            let b = TrackedSample { theta: theta_a + delta, omega: omega_b, value: 0.0, rate: 0.0 };
            let delta = b.theta - a.theta;
            let step = AngleStep::new(&a, &b, h);
            // 1001 angles across the step (a stall at the root hit ~0.5 % of them).
            for k in 0..=1000 {
                let phi = a.theta + k as f64 / 1000.0 * delta;
                let t = step.solve(phi);
                assert!((0.0..=1.0).contains(&t));
                let u = hermite(0.0, omega_a, delta, omega_b, h, t);
                let error = (u - (phi - a.theta)).abs() / delta;
                assert!(error < 4.0 * f64::EPSILON, "ω {omega_a}→{omega_b}, k = {k}: {error:e}");
            }
        }
    }

    #[test]
    fn a_check_sharing_the_records_tsa_gives_the_same_estimate() {
        // A mesh-like signal (19 teeth, a sharp harmonic series) at a varying speed: the check
        // with its own fine TSA and the one taking the record's give the same E, bit for bit.
        let (fs, n) = (5000.0, 19 * 16);
        let theta = |t: f64| 0.3 + 2.0 * PI * 10.0 * t + 0.02 * (25.0 * t).sin();
        let omega = |t: f64| 2.0 * PI * 10.0 + 0.5 * (25.0 * t).cos();
        let x = |t: f64| (1..8).map(|k| (19.0 * k as f64 * theta(t)).sin() / k as f64).sum::<f64>();
        let mut record = HermiteResampler::new(n, fs, 0).unwrap();
        let mut own = ResamplingCheck::new(n, fs).unwrap();
        let mut sharing = ResamplingCheck::sharing_fine(n, fs).unwrap();
        for i in 0..2100 {
            let t = i as f64 / fs;
            let h = 1e-6;
            let rate = (x(t + h) - x(t - h)) / (2.0 * h);
            let s = TrackedSample { theta: theta(t), omega: omega(t), value: x(t), rate };
            record.push(s);
            own.push(s);
            sharing.push(s);
        }
        let mut planner = FftPlanner::new();
        let orders = RegularOrders::new(19);
        let tsa = record.finish_tsa().unwrap();
        let difference = decompose(&mut planner, &tsa, &orders).unwrap().difference;
        let e_own = own.finish(&mut planner, &orders).unwrap();
        let shared = RecordTsa { tsa: &tsa, difference: &difference };
        let e_shared = sharing.clone().finish_with(&mut planner, &orders, Some(shared)).unwrap();
        assert!(e_own > 0.0);
        assert_eq!(e_own.to_bits(), e_shared.to_bits(), "{e_own} {e_shared}");
        assert!(sharing.finish(&mut planner, &orders).is_err(), "a sharing check needs the record's TSA");
    }

    #[test]
    fn the_companion_tsa_is_the_folded_tsa_of_the_companion() {
        // A measured record (signal + pseudo-noise) carrying its noise-free copy: the
        // companion's TSA is bit for bit a folding resampler's fed the copy, and the record's
        // own output is unchanged by carrying it.
        let fs = 3000.0;
        // θ(0) = 0 is a grid point: the first sample is stored as it is (`emit_at_start`).
        let theta = |t: f64| 2.0 * PI * 10.0 * t + 0.03 * (20.0 * t).sin();
        let omega = |t: f64| 2.0 * PI * 10.0 + 0.6 * (20.0 * t).cos();
        let x = |t: f64| (4.0 * theta(t)).sin() + 0.1 * (9.0 * theta(t)).cos() + 0.3;
        let dx = |t: f64| omega(t) * (4.0 * (4.0 * theta(t)).cos() - 0.9 * (9.0 * theta(t)).sin());
        let mut carrying = HermiteResampler::new(60, fs, 0).unwrap().with_companion();
        let mut alone = HermiteResampler::new(60, fs, 0).unwrap();
        let mut clean = HermiteResampler::folding(60, fs).unwrap();
        for i in 0..1250 {
            let t = i as f64 / fs;
            let noise = 0.05 * ((i * 7919 % 1000) as f64 / 500.0 - 1.0);
            let s = TrackedSample { theta: theta(t), omega: omega(t), value: x(t), rate: dx(t) };
            let measured = TrackedSample { value: x(t) + noise, ..s };
            carrying.push_with_companion(measured, s.value, s.rate);
            alone.push(measured);
            clean.push(s);
        }
        let expected = clean.finish_tsa().unwrap();
        let (signal, companion) = carrying.finish_with_companion().unwrap();
        let companion = companion.expect("a companion").unwrap();
        assert_eq!(companion.revolutions, 4);
        assert_eq!(companion.revolutions, expected.revolutions);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&companion.values), bits(&expected.values));
        assert_eq!(bits(&signal.values), bits(&alone.finish().unwrap().values));
        // Fewer than one revolution: the companion's TSA is an error, the signal is there.
        let mut short = HermiteResampler::new(60, fs, 0).unwrap().with_companion();
        for i in 0..100 {
            let t = i as f64 / fs;
            short.push(TrackedSample { theta: theta(t), omega: omega(t), value: x(t), rate: dx(t) });
        }
        let (signal, companion) = short.finish_with_companion().unwrap();
        assert!(!signal.values.is_empty());
        assert!(matches!(companion, Some(Err(Error::TooFewRevolutions { .. }))));
    }

    #[test]
    fn the_folded_tsa_is_the_tsa_of_the_signal() {
        // A speed that varies, a record starting at an arbitrary angle, 3.6 revolutions.
        let fs = 2000.0;
        let theta = |t: f64| 0.7 + 2.0 * PI * 10.0 * t + 0.05 * (30.0 * t).sin();
        let omega = |t: f64| 2.0 * PI * 10.0 + 1.5 * (30.0 * t).cos();
        let x = |t: f64| (3.0 * theta(t)).sin() + 0.2 * (7.0 * theta(t)).cos();
        let (mut full, mut folded) =
            (HermiteResampler::new(64, fs, 0).unwrap(), HermiteResampler::folding(64, fs).unwrap());
        for i in 0..720 {
            let t = i as f64 / fs;
            let s = TrackedSample { theta: theta(t), omega: omega(t), value: x(t), rate: 0.0 };
            full.push(s);
            folded.push(s);
        }
        let a = full.finish_tsa().unwrap();
        let b = folded.finish_tsa().unwrap();
        assert_eq!((a.revolutions, b.revolutions), (3, 3));
        for (u, v) in a.values.iter().zip(&b.values) {
            // The same sums in the same order: bit for bit (what ResamplingCheck::sharing_fine
            // relies on).
            assert_eq!(u.to_bits(), v.to_bits(), "{u} {v}");
        }
    }

    #[test]
    fn constant_speed_on_the_grid_is_the_identity() {
        // fs/f1 = 100 samples per revolution exactly: every grid point is a sample.
        let (fs, f1) = (1000.0, 10.0);
        let n = 500;
        let w = 2.0 * PI * f1;
        let theta: Vec<f64> = (0..n).map(|i| w * i as f64 / fs).collect();
        let omega = vec![w; n];
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let rate = vec![0.0; n];
        let y = resample_to_angle_with_rates(&x, &rate, &theta, &omega, fs, 100).unwrap();
        assert_eq!((y.first, y.values.len()), (0, n));
        for (a, b) in x.iter().zip(&y.values) {
            assert!((a - b).abs() < 1e-12);
        }
    }
}
