//! `geardyn dataset` end to end (SPEC §9): the same spec and seed give byte-identical Parquet on a
//! rerun and across --jobs; shards partition the chunk files and together are the whole data
//! set; a killed run (a chunk missing, a dead process' partial file left) resumes without
//! duplicates; the split keeps every physical case in one split; bad specs name the spec key.
//! The Parquet files are read back with the parquet crate's own Arrow reader.

mod common;
use common::*;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use arrow_array::{Array, Int64Array, RecordBatch, StringArray};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;

/// A tiny spec: 2 labels × 2 speeds × 2 realisations = 8 records of 0.05 s in chunks of 3.
fn spec(extra: &str) -> String {
    let base = root().join("examples/paper.toml");
    format!(
        r#"base = "{}"
seed = 7
realisations = 2
records_per_chunk = 3
set = ["stiffness.model=potential_energy", "simulation.duration_s=0.05", "simulation.settle_revolutions=0.5", "simulation.rtol=1e-6", "simulation.atol=1e-10"]
[signal]
channel = "dte_m"
sample_rate_hz = 20000.0
[[label]]
kind = "healthy"
[[label]]
kind = "root_crack"
severity = [2.0]
[speed_rpm]
values = [1200.0, 1500.0]
[noise_snr_db]
values = [20.0]
{extra}"#,
        base.display()
    )
}

fn write_spec(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("spec.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn run(spec: &Path, out: &Path, extra: &[&str]) -> String {
    let mut args = vec!["dataset", spec.to_str().unwrap(), "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    ok(&args)
}

/// The chunk files of a folder: name → bytes.
fn files(out: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(out.join("data"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "parquet"))
        .map(|p| (p.file_name().unwrap().to_string_lossy().to_string(), std::fs::read(&p).unwrap()))
        .collect()
}

fn batches(bytes: &[u8]) -> Vec<RecordBatch> {
    let reader = ParquetRecordBatchReaderBuilder::try_new(bytes::Bytes::copy_from_slice(bytes))
        .unwrap()
        .build()
        .unwrap();
    reader.map(|b| b.unwrap()).collect()
}

fn int64(b: &RecordBatch, name: &str) -> Vec<i64> {
    b.column_by_name(name).unwrap().as_any().downcast_ref::<Int64Array>().unwrap().values().to_vec()
}

fn strings(b: &RecordBatch, name: &str) -> Vec<String> {
    let a = b.column_by_name(name).unwrap().as_any().downcast_ref::<StringArray>().unwrap();
    (0..a.len()).map(|i| a.value(i).to_string()).collect()
}

#[test]
fn reruns_and_job_counts_give_byte_identical_parquet() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(dir.path(), &spec(""));
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let said = run(&spec, &a, &["--jobs", "1"]);
    assert!(said.contains("8 records run now") && said.contains("records/s"), "{said}");
    run(&spec, &b, &["--jobs", "2"]);
    let (fa, fb) = (files(&a), files(&b));
    assert_eq!(
        fa.keys().collect::<Vec<_>>(),
        ["part-000000.parquet", "part-000001.parquet", "part-000002.parquet"]
    );
    assert!(fa == fb, "--jobs 1 and --jobs 2 write the same bytes");
    std::fs::remove_dir_all(&b).unwrap();
    run(&spec, &b, &["--jobs", "2"]);
    assert!(fa == files(&b), "a rerun into a fresh folder writes the same bytes");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(a.join("dataset.json")).unwrap()).unwrap();
    assert_eq!(manifest["records"], 8);
    assert_eq!(manifest["labels"][1]["name"], "root_crack depth_mm=2");
    assert!(manifest["columns"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c["name"] == "signal" && c["unit"] == "m"));
}

#[test]
fn shards_partition_the_records_and_make_the_whole() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(dir.path(), &spec(""));
    let whole = dir.path().join("whole");
    run(&spec, &whole, &[]);
    let mut merged = BTreeMap::new();
    for i in 0..2 {
        let out = dir.path().join(format!("shard{i}"));
        run(&spec, &out, &["--shard", &format!("{i}/2")]);
        for (name, bytes) in files(&out) {
            assert!(merged.insert(name.clone(), bytes).is_none(), "{name} is in two shards");
        }
    }
    assert!(merged == files(&whole), "the shards' files are the whole data set's, byte for byte");
}

#[test]
fn a_killed_run_resumes_without_duplicates() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(dir.path(), &spec(""));
    let out = dir.path().join("out");
    run(&spec, &out, &[]);
    let before = files(&out);
    // "Kill": the middle chunk was never written, and a dead process left its temporary file.
    std::fs::remove_file(out.join("data/part-000001.parquet")).unwrap();
    std::fs::write(out.join("data/.geardyn-999999999-abc.partial"), b"half a file").unwrap();
    let said = run(&spec, &out, &[]);
    assert!(said.contains("3 records run now") && said.contains("5 already done"), "{said}");
    let after = files(&out);
    assert!(before == after, "the resumed chunk is the one that was lost");
    let ids: Vec<i64> =
        after.values().flat_map(|b| batches(b)).flat_map(|b| int64(&b, "record_id")).collect();
    assert_eq!(ids, (0..8).collect::<Vec<i64>>(), "every record once, in order");
    assert!(!out.join("data/.geardyn-999999999-abc.partial").exists(), "the stale temporary file is gone");
}

#[test]
fn no_physical_case_is_in_two_splits() {
    let dir = tempfile::tempdir().unwrap();
    // 2 labels × 6 speeds = 12 physical cases, 2 realisations each.
    let text = spec("").replace("values = [1200.0, 1500.0]", "uniform = [900.0, 1800.0]\ncount = 6");
    let spec = write_spec(dir.path(), &text);
    let out = dir.path().join("out");
    run(&spec, &out, &[]);
    let mut split_of: BTreeMap<i64, BTreeSet<String>> = BTreeMap::new();
    let mut splits = BTreeSet::new();
    for b in files(&out).values().flat_map(|b| batches(b)) {
        for (g, s) in int64(&b, "group_id").into_iter().zip(strings(&b, "split")) {
            splits.insert(s.clone());
            split_of.entry(g).or_default().insert(s);
        }
    }
    assert_eq!(split_of.len(), 12);
    assert!(split_of.values().all(|s| s.len() == 1), "{split_of:?}");
    assert_eq!(splits.len(), 3, "12 cases at 0.7/0.15/0.15 fill all three splits");
}

#[test]
fn a_chipped_tooth_label_runs_with_its_default_severity() {
    // Issue 30: `severity` alone sets a chipped tooth's depth_mm (its width is a key of the label).
    let dir = tempfile::tempdir().unwrap();
    let text = spec("").replace(
        "kind = \"root_crack\"\nseverity = [2.0]",
        "kind = \"chipped_tooth\"\nseverity = [2.0]\nkeys = { width_mm = 10.0 }",
    );
    let out = dir.path().join("out");
    let said = run(&write_spec(dir.path(), &text), &out, &[]);
    assert!(said.contains("8 records run now"), "{said}");
    let labels: BTreeSet<String> =
        files(&out).values().flat_map(|b| batches(b)).flat_map(|b| strings(&b, "label")).collect();
    assert!(labels.contains("chipped_tooth depth_mm=2"), "{labels:?}");
}

#[test]
fn bad_specs_name_the_spec_key() {
    let dir = tempfile::tempdir().unwrap();
    for (change, key) in [
        (spec("").replace("realisations = 2", "realisation = 2"), "unknown field `realisation`"),
        (spec("").replace("severity = [2.0]", "severity = [40.0]"), "`label.1.severity = 40`"),
        (spec("").replace("severity = [2.0]", ""), "`label.1.severity = (missing)`"),
        (spec("").replace("kind = \"root_crack\"", "kind = \"root_crak\""), "label.1.kind"),
        // Issue 30: a chipped tooth's severity is its depth_mm; the width it needs is asked for.
        (
            spec("").replace("kind = \"root_crack\"", "kind = \"chipped_tooth\""),
            "`label.1.keys.width_mm = (missing)`",
        ),
        (
            spec("")
                .replace("kind = \"root_crack\"", "kind = \"chipped_tooth\"\nseverity_key = \"length_mm\""),
            "`label.1.severity_key = \"length_mm\"`: is not a key of kind = \"chipped_tooth\"",
        ),
        (spec("").replace("channel = \"dte_m\"", "channel = \"dte\""), "`signal.channel = \"dte\"`"),
        (spec("").replace("[1200.0, 1500.0]", "[1200.0, -5.0]"), "`speed_rpm"),
        (spec("[split]\ntrain = 0.9\n"), "`split.test = 0.15`: train + validation + test must add up to 1"),
        (spec("").replace("base = \"", "base = \"nowhere/"), "`base = \"nowhere/"),
    ] {
        let path = write_spec(dir.path(), &change);
        let e = fails(&["dataset", path.to_str().unwrap(), "--out", dir.path().join("o").to_str().unwrap()]);
        assert!(e.contains(key), "expected {key}: {e}");
    }
    assert!(!dir.path().join("o").exists(), "nothing is written for a bad spec");
}

#[test]
fn the_shipped_specs_run_end_to_end() {
    // (spec, records, channel, unit, samples per record: 0.25 s at 20 kHz, both ends)
    let shipped = [
        ("examples/dataset.toml", 45, "dte_m", "m", 5001),
        ("examples/dataset-accelerometer.toml", 48, "sensor", "m/s^2", 5001),
    ];
    for (spec, records, channel, unit, samples) in shipped {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("o");
        let said = run(&root().join(spec), &out, &["--jobs", "2"]);
        assert!(said.contains(&format!("{records} records run now")), "{spec}: {said}");
        let manifest: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("dataset.json")).unwrap()).unwrap();
        assert_eq!(manifest["signal"]["channel"], channel, "{spec}");
        assert_eq!(manifest["signal"]["unit"], unit, "{spec}");
        let mut ids = Vec::new();
        for bytes in files(&out).values() {
            for b in batches(bytes) {
                ids.extend(int64(&b, "record_id"));
                let signal = b.column_by_name("signal").unwrap();
                let list = signal.as_any().downcast_ref::<arrow_array::ListArray>().unwrap();
                for i in 0..list.len() {
                    assert_eq!(list.value(i).len(), samples, "{spec}: samples of a record");
                }
                let rates = b.column_by_name("sample_rate_hz").unwrap();
                let rates = rates.as_any().downcast_ref::<arrow_array::Float64Array>().unwrap();
                assert!(rates.values().iter().all(|&f| f == 20000.0), "{spec}: the signal's rate");
            }
        }
        assert_eq!(ids, (0..records).collect::<Vec<i64>>(), "{spec}: every record once, in order");
    }
}
