//! Where the time of one data-set record goes (issue 15 part 4): a 1 s record of the
//! lateral-torsional example (1200 rpm, 100 kHz, DOPRI5), integration alone (`[analysis]
//! enabled = false`), with the analysis of the DTE, and with a 20 kHz sensor on the housing
//! accelerometer (resonance, anti-alias, noise) analysed instead. The differences are the
//! analysis' and the sensor's costs; and the seed pair written at 1 MHz with and without its
//! analysis. `cargo bench -p geardyn-case --bench record_cost`;
//! figures in bench/record_cost.md.

use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use geardyn_case::{prepare, simulate, LoadedCase};

fn record(set: &[&str]) -> LoadedCase {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lateral-torsional.toml");
    let mut all = vec!["simulation.duration_s=1", "simulation.settle_revolutions=1"];
    all.extend_from_slice(set);
    let set: Vec<String> = all.iter().map(|s| s.to_string()).collect();
    LoadedCase::from_file(path, &set).expect("the shipped example loads")
}

fn record_cost(c: &mut Criterion) {
    let sensor = [
        "sensor.signal=acc1_v_m_s2",
        "sensor.sample_rate_hz=20000",
        "sensor.noise_snr_db=20",
        "sensor.transfer={natural_frequency_hz=4000, damping_ratio=0.05}",
    ];
    let cases = [
        ("integration only (analysis.enabled = false)", record(&["analysis.enabled=false"])),
        ("integration + analysis of dte", record(&[])),
        ("integration + sensor (no analysis)", record(&[&sensor[..], &["analysis.enabled=false"]].concat())),
        (
            "integration + sensor + analysis of the sensor",
            record(&[&sensor[..], &["analysis.signal=sensor"]].concat()),
        ),
    ];
    let mut group = c.benchmark_group("1 s record, lateral-torsional, 100 kHz");
    group.sample_size(10);
    for (name, case) in &cases {
        let p = prepare(case).unwrap();
        group.bench_function(*name, |b| b.iter(|| simulate(&p).unwrap()));
    }
    group.finish();
}

/// The analysis at a 1 MHz output rate (the rate of the note: order tracking then had
/// ~28 % of the run): `examples/paper.toml` (torsional, 4 written + 2 settling revolutions at
/// 1200 rpm) written at 1 MHz, with and without its analysis of the DTE (with and without
/// sensor noise).
fn analysis_at_1_mhz(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper.toml");
    let case = |extra: &[&str]| {
        let mut set = vec!["simulation.sample_rate_hz=1000000".to_string()];
        set.extend(extra.iter().map(|s| s.to_string()));
        LoadedCase::from_file(&path, &set).expect("the shipped example loads")
    };
    let cases = [
        ("integration only (analysis.enabled = false)", case(&["analysis.enabled=false"])),
        ("integration + analysis of dte", case(&[])),
        // With noise the record carries its noise-free copy for the check (and the noise is drawn).
        ("integration + analysis of dte with sensor noise", case(&["analysis.sensor_noise_rms_m=1e-8"])),
    ];
    let mut group = c.benchmark_group("paper.toml written at 1 MHz");
    group.sample_size(10);
    for (name, case) in &cases {
        let p = prepare(case).unwrap();
        group.bench_function(*name, |b| b.iter(|| simulate(&p).unwrap()));
    }
    group.finish();
}

criterion_group!(benches, record_cost, analysis_at_1_mhz);
criterion_main!(benches);
