//! Data sets of a gear train (SPEC §5.5, §9; issue 24): a record's signal is a column of the
//! train's run on the record's case, with the record's noise; its indicators are those that
//! `simulate` computes on that column with that noise; its summary columns are the train's
//! (per mesh, then the indicators); a fault on one wheel shows in its mesh's indicators.

use std::path::{Path, PathBuf};

use geardyn_case::dataset::record::record_case;
use geardyn_case::dataset::{Dataset, Record};
use geardyn_case::train::{prepare_train, simulate_train_recorded, train_channels};
use geardyn_case::{CaseError, LoadedCase};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn dataset(text: &str) -> Result<Dataset, CaseError> {
    let ds = Dataset::from_toml(text, &root().join("examples/spec.toml"))?;
    ds.preflight()?;
    Ok(ds)
}

fn scalar(r: &Record, name: &str) -> Option<f64> {
    r.scalars.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no scalar {name}")).1
}

const TRAIN: &str = r#"
base = "two-stage.toml"
seed = 11
realisations = 2
set = ["simulation.duration_s=0.5", "simulation.settle_revolutions=2.0"]
[signal]
channel = "dte_s2_m"
sample_rate_hz = 20000.0
[[label]]
kind = "healthy"
[[label]]
kind = "root_crack"
wheel = "p2"
severity = [1.5]
keys = { angle_deg = 45.0 }
[noise_snr_db]
values = [30.0]
"#;

#[test]
fn a_train_record_is_its_column_with_its_noise_and_simulates_indicators() {
    let ds = dataset(TRAIN).unwrap();
    assert_eq!(ds.records.len(), 4, "2 labels × 2 realisations");
    let columns = ds.scalar_columns();
    assert_eq!(columns[0], "ratio");
    assert!(
        columns.iter().any(|c| c == "meshes.s2.dte_m.rms") && columns.iter().any(|c| c == "indicators.fm4")
    );
    let names: Vec<String> = ds.columns().into_iter().map(|c| c.name).collect();
    assert!(columns.iter().all(|c| names.contains(c)), "every summary column is a table column");
    let planned = &ds.records[2]; // the crack, first realisation
    let record = ds.run(planned).unwrap();
    // The signal: the record case's dte_s2_m, plus σ n with σ from 30 dB.
    let label = &ds.labels[planned.label as usize];
    let case = record_case(&ds.base, &ds.spec, label, planned).unwrap();
    let p = prepare_train(&case).unwrap();
    let (_, run) = simulate_train_recorded(&p).unwrap();
    let i = train_channels(&p).iter().position(|c| c.name == "dte_s2_m").unwrap();
    let clean = &run[i];
    assert_eq!(record.signal.len(), clean.len());
    assert_eq!(clean.len(), 10_001, "0.5 s at 20 kHz, both ends");
    let mean = clean.iter().sum::<f64>() / clean.len() as f64;
    let var = clean.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / clean.len() as f64;
    let sigma = (var * 10f64.powf(-3.0)).sqrt();
    assert!((record.noise_rms - sigma).abs() < 1e-12 * sigma, "{} vs {sigma}", record.noise_rms);
    let n = clean.len() as f64;
    let noise: f64 =
        record.signal.iter().zip(clean).map(|(s, c)| (f64::from(*s) - c).powi(2)).sum::<f64>() / n;
    assert!((noise.sqrt() / sigma - 1.0).abs() < 0.05, "noise RMS {} vs σ {sigma}", noise.sqrt());
    // The indicators: simulate's on dte_s2_m with that noise and seed.
    let text = std::fs::read_to_string(root().join("examples/two-stage.toml")).unwrap();
    let sets = [
        "simulation.duration_s=0.5".to_string(),
        "simulation.settle_revolutions=2.0".into(),
        "simulation.sample_rate_hz=20000.0".into(),
        "fault=[{kind=\"root_crack\", wheel=\"p2\", tooth=0, depth_mm=1.5, angle_deg=45.0}]".into(),
        "analysis.signal=\"dte_s2_m\"".into(),
        format!("analysis.sensor_noise_rms_m={:e}", record.noise_rms),
        format!("analysis.noise_seed={}", planned.noise_seed),
    ];
    let loaded = LoadedCase::from_toml(&text, root().join("examples/two-stage.toml"), &sets).unwrap();
    let (simulated, _) = simulate_train_recorded(&prepare_train(&loaded).unwrap()).unwrap();
    let expected = simulated.indicators.expect("indicators");
    assert_eq!(scalar(&record, "indicators.kurtosis"), expected.kurtosis);
    assert_eq!(scalar(&record, "indicators.fm4"), expected.fm4);
    assert_eq!(scalar(&record, "indicators.rms"), Some(expected.rms));
    assert_eq!(scalar(&record, "meshes.s2.dte_m.rms"), Some(simulated.meshes.0[1].1.dte_m.rms));
    // Both realisations share the integration and differ in their noise only.
    let both = ds.run_records(&[&ds.records[2], &ds.records[3]]).unwrap();
    assert_eq!(both[0].signal, record.signal, "shared or alone, the same record");
    assert_ne!(both[1].signal, record.signal);
    // The crack shows in s2's indicators against the healthy record at the same noise level.
    let healthy = ds.run(&ds.records[0]).unwrap();
    let (h, f) = (scalar(&healthy, "indicators.fm4").unwrap(), scalar(&record, "indicators.fm4").unwrap());
    assert!(f > 1.3 * h, "FM4 healthy {h}, cracked p2 {f}");
    // And the table encodes (one Parquet chunk).
    assert!(!ds.encode(&both).is_empty());
}

#[test]
fn a_train_data_set_names_what_it_cannot_do() {
    let key = |text: &str| match dataset(text) {
        Err(CaseError::Invalid(k)) => (k.key, format!("{} {}", k.rule, k.fix)),
        other => panic!("expected a keyed error, got {:?}", other.map(|_| ())),
    };
    let (k, text) = key(&TRAIN.replace("channel = \"dte_s2_m\"", "channel = \"dte_m\""));
    assert_eq!(k, "signal.channel");
    assert!(text.contains("dte_s2_m"), "{text}");
    let (k, text) = key(&TRAIN.replace("channel = \"dte_s2_m\"", "channel = \"sensor\""));
    assert_eq!(k, "signal.channel");
    assert!(text.contains("add a [sensor] section"), "{text}");
    // A fault label on a wheel the train does not have.
    let (k, text) = key(&TRAIN.replace("wheel = \"p2\"", "wheel = \"pinion\""));
    assert!(k.starts_with("label.1"), "{k}: {text}");
}

#[test]
fn a_train_sensor_record_is_the_sensor_record_of_simulate() {
    let text = TRAIN
        .replace(
            "\"simulation.settle_revolutions=2.0\"]",
            "\"simulation.settle_revolutions=2.0\", \"sensor.signal=mesh_force_s2_n\", \
             \"sensor.transfer.natural_frequency_hz=4000\", \"sensor.transfer.damping_ratio=0.05\"]",
        )
        .replace(
            "channel = \"dte_s2_m\"\nsample_rate_hz = 20000.0",
            "channel = \"sensor\"\nsample_rate_hz = 10000.0",
        );
    let ds = dataset(&text).unwrap();
    assert_eq!(ds.signal_unit(), "N");
    let planned = &ds.records[2];
    let record = ds.run(planned).unwrap();
    assert_eq!(record.sample_rate_hz, 10000.0);
    // simulate on the record's case, with the record's SNR and noise seed as the sensor's own.
    let label = &ds.labels[planned.label as usize];
    let case = record_case(&ds.base, &ds.spec, label, planned).unwrap();
    let sets = [
        "sensor.noise_snr_db=30.0".to_string(),
        format!("sensor.seed={}", planned.noise_seed),
        "analysis.enabled=true".into(),
    ];
    let case = case.with_set(&sets).unwrap();
    let p = prepare_train(&case).unwrap();
    let run = geardyn_case::train::simulate_train_observed(&p, |_| Ok::<(), ()>(())).unwrap();
    let sensor = run.sensor.unwrap();
    let expected: Vec<f32> = sensor.record.values.iter().map(|&v| v as f32).collect();
    assert_eq!(expected.len(), 5001, "0.5 s at 10 kHz, both ends");
    assert_eq!(record.signal, expected, "the record is simulate's sensor record, noise and all");
    assert_eq!(record.noise_snr_db, Some(30.0));
    for name in ["indicators.kurtosis", "indicators.fm4", "indicators.rms"] {
        let expected = run.summary.scalars().into_iter().find(|(n, _)| n == name).unwrap().1;
        assert!(expected.is_some(), "{name}");
        assert_eq!(scalar(&record, name), expected, "{name}");
    }
}
