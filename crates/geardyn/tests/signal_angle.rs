//! The angle domain (`geardyn::signal::{resample, tsa}`):
//! - order tracking: a signal locked to the pinion with a 10 % speed fluctuation is smeared in
//!   the time spectrum (peak < 0.5 of the amplitude) but, resampled with its θ1(t), gives clean
//!   orders: amplitudes to 2e-4 relative and no other line above 1e-4 (the cubic
//!   interpolation's stated worst case at the highest order's ν = f/fs ≈ 0.042 is 1.1e-4 of the
//!   amplitude; measured 5e-5);
//! - the TSA of a periodic signal plus white noise converges to the periodic signal as 1/√R:
//!   a least-squares slope of log error against log R of −0.5 ± 0.03 over R = 4 … 512, and
//!   error·√R/σ within ±10 % of 1 at each R (the RMS over N = 1000 noise samples has a relative
//!   spread of 1/√(2N) ≈ 2.2 %, so ±10 % is 4.5 of those);
//! - the TSA's index 0 is pinion angle 0 whatever angle the record starts at;
//! - the spectra left out of an analysis (`AnalysisOptions::spectra` = false) and computed later
//!   with `spectra_of` are those of the whole chain bit for bit, and leaving them out changes
//!   nothing else;
//! - bad angle input (short, not increasing, wrong length) is a typed error.

mod signal_common;

use std::f64::consts::PI;

use geardyn::signal::analysis::spectra_of;
use geardyn::signal::resample::{constant_speed_angle, resample_to_angle};
use geardyn::signal::tsa::time_synchronous_average;
use geardyn::signal::{
    amplitude_spectrum, analyze, AnalysisOptions, AngleSignal, FftPlanner, LineKind, PinionAngle,
    SignalInput, Window,
};
use geardyn::Error;
use signal_common::{healthy_mesh, Gaussian};

/// θ1(t) of a pinion turning at f1 (1 + a sin 2π f_v t): θ = 2π f1 [t − a (cos 2π f_v t − 1)/(2π f_v)].
fn fluctuating_angle(n: usize, fs: f64, f1: f64, a: f64, fv: f64) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            2.0 * PI * f1 * (t - a * ((2.0 * PI * fv * t).cos() - 1.0) / (2.0 * PI * fv))
        })
        .collect()
}

#[test]
fn order_tracking_recovers_clean_orders_under_speed_fluctuation() {
    let (fs, f1, seconds) = (20_000.0, 20.0, 4.0);
    let n = (fs * seconds) as usize;
    let theta = fluctuating_angle(n, fs, f1, 0.10, 2.0);
    let x: Vec<f64> = theta.iter().map(|&th| (19.0 * th).cos() + 0.3 * (38.0 * th + 0.5).cos()).collect();
    let mut planner = FftPlanner::new();

    // In time the 380 Hz line is spread over ±38 Hz: its peak is a fraction of the amplitude.
    let time = amplitude_spectrum(&mut planner, &x, fs, Window::Hann).unwrap();
    let k = (380.0 / time.resolution) as usize;
    let smeared = time.amplitude[k - 4..=k + 4].iter().copied().fold(0.0, f64::max);
    assert!(smeared < 0.5, "time-domain peak {smeared}");

    let angle = resample_to_angle(&x, &theta, 1000).unwrap();
    let revolutions = angle.values.len() / 1000;
    assert_eq!(revolutions, 80);
    let whole = &angle.values[..revolutions * 1000];
    let orders = amplitude_spectrum(&mut planner, whole, 1000.0, Window::Hann).unwrap();
    assert!((orders.resolution - 1.0 / 80.0).abs() < 1e-12);
    let at = |order: f64| orders.amplitude[(order / orders.resolution).round() as usize];
    let (a19, a38) = (at(19.0), at(38.0));
    // Measured: |A19 − 1| = 3.2e-6, |A38 − 0.3| = 1.6e-5 (5e-5 relative), other lines ≤ 3.1e-6.
    assert!((a19 - 1.0).abs() < 2e-4, "order 19: {a19}");
    assert!((a38 - 0.3).abs() < 2e-4 * 0.3, "order 38: {a38}");
    // Everything more than 2 bins (the Hann main lobe) from the two orders is below 1e-4.
    let leak = orders
        .frequency
        .iter()
        .zip(&orders.amplitude)
        .filter(|(o, _)| ((*o - 19.0).abs() > 2.0 / 80.0) && ((*o - 38.0).abs() > 2.0 / 80.0))
        .map(|(_, a)| *a)
        .fold(0.0, f64::max);
    assert!(leak < 1e-4, "largest other line {leak}");
    eprintln!(
        "order tracking: |A19 − 1| = {:.2e}, |A38 − 0.3| = {:.2e}, leakage {leak:.2e}",
        (a19 - 1.0).abs(),
        (a38 - 0.3).abs()
    );

    // The same through the whole chain with the measured angle: mesh line at order 19, its
    // pinion sidebands empty.
    let input = SignalInput {
        values: &x,
        sample_rate_hz: fs,
        pinion_angle: PinionAngle::Measured(&theta),
        pinion_teeth: 19,
        gear_teeth: Some(34),
        faulty_tooth_angle_rad: None,
    };
    let analysis = analyze(&input, &Default::default()).unwrap();
    assert!((analysis.shaft_hz - 20.0).abs() < 0.01, "{}", analysis.shaft_hz);
    let lines = &analysis.spectra.as_ref().expect("the default options compute the spectra").lines;
    let mesh = lines.iter().find(|l| l.kind == LineKind::MeshHarmonic && l.harmonic == 1).unwrap();
    assert!((mesh.amplitude - 1.0).abs() < 1e-3 && (mesh.frequency - 19.0).abs() < 1e-3, "{mesh:?}");
    let second = lines.iter().find(|l| l.kind == LineKind::MeshHarmonic && l.harmonic == 2).unwrap();
    assert!((second.amplitude - 0.3).abs() < 1e-3, "{second:?}");
    for l in lines.iter().filter(|l| l.kind == LineKind::PinionSideband) {
        assert!(l.amplitude < 1e-3, "{l:?}");
    }
}

#[test]
fn spectra_left_out_and_computed_later_are_the_same_bits() {
    // A mesh tone with a once-per-revolution modulation and white noise, at a fluctuating speed,
    // 5.3 revolutions (the order spectrum takes the 5 whole ones).
    let (fs, f1) = (10_000.0, 20.0);
    let theta = fluctuating_angle(2650, fs, f1, 0.05, 3.0);
    let mut noise = Gaussian::new(7);
    let x: Vec<f64> =
        theta.iter().map(|&th| (19.0 * th).cos() * (1.0 + 0.2 * th.cos()) + 0.01 * noise.sample()).collect();
    let angle = resample_to_angle(&x, &theta, 19 * 30).unwrap();
    let input = SignalInput {
        values: &x,
        sample_rate_hz: fs,
        pinion_angle: PinionAngle::Tracked { signal: &angle, shaft_hz: f1 },
        pinion_teeth: 19,
        gear_teeth: Some(34),
        faulty_tooth_angle_rad: None,
    };
    let full = analyze(&input, &AnalysisOptions::default()).unwrap();
    let lean_options = AnalysisOptions { spectra: false, ..AnalysisOptions::default() };
    let lean = analyze(&input, &lean_options).unwrap();
    assert!(lean.spectra.is_none());
    let spectra = full.spectra.clone().expect("the default computes the spectra");
    assert_eq!(full.tsa.revolutions, 5);
    assert_eq!(spectra.order_spectrum.samples, 5 * 19 * 30);
    assert!(lean.indicators.fm4.is_some(), "the noise gives a difference signal above the floor");
    // Debug prints every f64 as its shortest round trip: equal strings are equal bits.
    let without = |a: &geardyn::signal::Analysis| {
        format!("{:?}", geardyn::signal::Analysis { spectra: None, ..a.clone() })
    };
    assert_eq!(without(&full), format!("{lean:?}"));
    let later = spectra_of(&mut FftPlanner::new(), &input, &angle, &lean_options).unwrap();
    assert_eq!(format!("{later:?}"), format!("{spectra:?}"));
    // An angle signal shorter than one revolution has no order spectrum: an error, not a panic.
    let short = AngleSignal { values: angle.values[..19 * 30 - 1].to_vec(), ..angle.clone() };
    assert!(matches!(
        spectra_of(&mut FftPlanner::new(), &input, &short, &lean_options),
        Err(Error::TooFewRevolutions { .. })
    ));
}

#[test]
fn tsa_of_periodic_signal_plus_noise_converges_as_one_over_root_r() {
    let (fs, f1, n_rev, sigma) = (20_000.0, 20.0, 1000usize, 0.5);
    let max_rev = 512;
    let theta = constant_speed_angle(n_rev * max_rev, fs, f1, 0.0);
    let mut noise = Gaussian::new(42);
    let x: Vec<f64> = theta.iter().map(|&th| healthy_mesh(th, 19) + sigma * noise.sample()).collect();
    let truth: Vec<f64> = (0..n_rev).map(|m| healthy_mesh(2.0 * PI * m as f64 / n_rev as f64, 19)).collect();
    let mut points = Vec::new();
    for r in [4usize, 8, 16, 32, 64, 128, 256, 512] {
        let angle = resample_to_angle(&x[..r * n_rev], &theta[..r * n_rev], n_rev).unwrap();
        let tsa = time_synchronous_average(&angle, 1).unwrap();
        assert_eq!(tsa.revolutions, r);
        let err =
            (tsa.values.iter().zip(&truth).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / n_rev as f64).sqrt();
        let normalised = err * (r as f64).sqrt() / sigma;
        assert!((normalised - 1.0).abs() < 0.1, "R = {r}: error·√R/σ = {normalised}");
        points.push(((r as f64).ln(), err.ln()));
    }
    let slope = least_squares_slope(&points);
    eprintln!("TSA: slope of log error vs log R = {slope:.4}");
    assert!((slope + 0.5).abs() < 0.03, "slope {slope}");
}

fn least_squares_slope(p: &[(f64, f64)]) -> f64 {
    let n = p.len() as f64;
    let (mx, my) = (p.iter().map(|a| a.0).sum::<f64>() / n, p.iter().map(|a| a.1).sum::<f64>() / n);
    let sxy: f64 = p.iter().map(|a| (a.0 - mx) * (a.1 - my)).sum();
    let sxx: f64 = p.iter().map(|a| (a.0 - mx).powi(2)).sum();
    sxy / sxx
}

#[test]
fn tsa_index_zero_is_pinion_angle_zero() {
    // A narrow bump at pinion angle 2.0 rad (mod 2π), a record starting at θ1 = 1.234 rad.
    let (fs, f1) = (10_000.0, 12.5);
    let theta = constant_speed_angle(20_000, fs, f1, 1.234);
    let bump = |th: f64| (-((th.rem_euclid(2.0 * PI) - 2.0) / 0.05).powi(2)).exp();
    let x: Vec<f64> = theta.iter().map(|&t| bump(t)).collect();
    let angle = resample_to_angle(&x, &theta, 800).unwrap();
    let tsa = time_synchronous_average(&angle, 1).unwrap();
    let peak = (0..800).max_by(|&a, &b| tsa.values[a].total_cmp(&tsa.values[b])).unwrap();
    assert!((tsa.angle(peak) - 2.0).abs() <= 2.0 * PI / 800.0, "peak at {} rad", tsa.angle(peak));
    assert!((tsa.values[peak] - 1.0).abs() < 0.01);
}

#[test]
fn bad_angle_input_is_a_typed_error() {
    let x = vec![0.0; 100];
    let theta = constant_speed_angle(100, 1000.0, 1.0, 0.0); // 0.099 of a revolution
    let angle = resample_to_angle(&x, &theta, 64).unwrap();
    let e = time_synchronous_average(&angle, 1).unwrap_err();
    assert!(matches!(e, Error::TooFewRevolutions { needed: 1, .. }), "{e}");
    assert!(e.to_string().contains("at least 1 whole revolution"), "{e}");

    let e = resample_to_angle(&x, &theta[..50], 64).unwrap_err();
    assert!(matches!(e, Error::AngleLengthMismatch { signal: 100, angle: 50 }), "{e}");
    let mut back = theta.clone();
    back[30] = back[29];
    let e = resample_to_angle(&x, &back, 64).unwrap_err();
    assert!(matches!(e, Error::AngleNotIncreasing { index: 30, .. }), "{e}");
    assert!(e.to_string().contains("unwrapped"), "{e}");
    let mut nan = theta.clone();
    nan[3] = f64::NAN;
    let e = resample_to_angle(&x, &nan, 64).unwrap_err();
    assert!(matches!(e, Error::NonFiniteSample { signal: "pinion angle", index: 3, .. }), "{e}");
}
