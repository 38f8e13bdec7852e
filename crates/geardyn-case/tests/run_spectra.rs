//! A run's spectra wait for a plot (`RunAnalysis::compute_spectra`): before the call they are
//! absent; after it they are, bit for bit, what the whole chain (`geardyn::signal::analyze` with
//! the default options, spectra included) gives on the run's recorded DTE order-tracked the way
//! the run does it (cubic Hermite of (δ, δ̇) against (θ1, ω1) on the run's grid); the TSA is the
//! run's too. A second call changes nothing.

use std::path::Path;

use geardyn::signal::{analyze, resample_to_angle_with_rates, AnalysisOptions, PinionAngle, SignalInput};
use geardyn_case::{prepare, simulate_recorded, LoadedCase};

#[test]
fn a_runs_spectra_are_the_whole_chains_when_asked() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper-crack-20.toml");
    let p = prepare(&LoadedCase::from_file(path, &[]).unwrap()).unwrap();
    let (mut run, rec) = simulate_recorded(&p).unwrap();
    let settings = run.summary.analysis.clone().expect("the run is analysed");
    assert_eq!(settings.first_sample, Some(0), "4 revolutions: every written sample is analysed");
    assert!(run.analysis.analysis.as_ref().expect("an analysis").spectra.is_none());

    let (a, spectra) = run.analysis.compute_spectra().unwrap().expect("the run has an analysis");
    let spectra = spectra.clone();

    let get = |name: &str| rec.get(name).unwrap_or_else(|| panic!("channel {name}"));
    let (fs, n) = (settings.sample_rate_hz, settings.samples_per_revolution);
    let angle = resample_to_angle_with_rates(
        get("dte_m"),
        get("dte_rate_m_s"),
        get("theta1_rad"),
        get("omega1_rad_s"),
        fs,
        n,
    )
    .unwrap();
    let input = SignalInput {
        values: get("dte_m"),
        sample_rate_hz: fs,
        pinion_angle: PinionAngle::Tracked { signal: &angle, shaft_hz: a.shaft_hz },
        pinion_teeth: 19,
        gear_teeth: Some(34),
        faulty_tooth_angle_rad: None,
    };
    let whole = analyze(&input, &AnalysisOptions::default()).unwrap();
    // Debug prints every f64 as its shortest round trip: equal strings are equal bits.
    assert_eq!(format!("{:?}", whole.tsa), format!("{:?}", a.tsa));
    assert_eq!(format!("{:?}", whole.spectra.expect("the default computes them")), format!("{spectra:?}"));
    assert!(spectra.lines.iter().any(|l| l.amplitude > 0.0), "the mesh lines are found");

    let (_, again) = run.analysis.compute_spectra().unwrap().expect("the run has an analysis");
    assert_eq!(format!("{again:?}"), format!("{spectra:?}"));
    assert_eq!(format!("{:?}", run.analysis.analysis.unwrap().spectra.unwrap()), format!("{spectra:?}"));
}
