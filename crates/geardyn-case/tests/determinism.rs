//! Issue 16, class 6: a case's result does not depend on what ran before it in the process (a
//! resumed sweep equals an uninterrupted one), on the thread, or on `--jobs`. Compared bit for
//! bit: the summary's JSON prints every f64 in shortest round-trip form, so equal text is equal
//! bits.

use std::path::Path;

use geardyn_case::{prepare, simulate, LoadedCase};

fn case(file: &str, sets: &[&str]) -> LoadedCase {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut all =
        vec!["simulation.revolutions=2".to_string(), "simulation.settle_revolutions=0.5".to_string()];
    all.extend(sets.iter().map(|s| s.to_string()));
    LoadedCase::from_file(root.join("examples").join(file), &all).unwrap()
}

/// The summary of a run as JSON text (bit-exact floats).
fn summary(c: &LoadedCase) -> String {
    let run = simulate(&prepare(c).unwrap()).unwrap();
    serde_json::to_string(&run.summary).unwrap()
}

/// The summary computed on a fresh thread (nothing ran before it there).
fn alone(c: &LoadedCase) -> String {
    let c = c.clone();
    std::thread::spawn(move || summary(&c)).join().unwrap()
}

#[test]
fn a_case_after_other_cases_on_the_same_thread_equals_the_case_alone() {
    // B: a cracked pinion with sensor noise; A: other speeds and sample counts, so every FFT
    // length and cached plan differs from B's.
    let b = case("paper-crack-35.toml", &["analysis.sensor_noise_rms_m=1e-8"]);
    let before = [
        case("paper.toml", &["operating.speed_rpm=1300"]),
        case("paper-friction.toml", &["simulation.sample_rate_hz=37000"]),
        case("paper-crack-10.toml", &["simulation.revolutions=3"]),
        // Same lengths as B (the cached plans B uses), other numbers in them.
        case("paper-crack-35.toml", &["operating.torque_nm=80", "analysis.sensor_noise_rms_m=3e-8"]),
    ];
    let reference = alone(&b);
    let after = std::thread::spawn(move || {
        for a in &before {
            summary(a);
        }
        summary(&b)
    })
    .join()
    .unwrap();
    assert_eq!(after, reference, "B after A on one thread differs from B alone");
}

#[test]
fn a_case_gives_the_same_bits_on_every_thread_and_every_repeat() {
    let b = case("paper-crack-20.toml", &[]);
    let reference = alone(&b);
    let on_this_thread = [summary(&b), summary(&b)];
    assert_eq!(on_this_thread[0], reference);
    assert_eq!(on_this_thread[1], reference);
}
