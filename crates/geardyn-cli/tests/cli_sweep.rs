//! `geardyn sweep` end to end: the product of the variations, one row per case with the
//! varied values and summary scalars, failures recorded without stopping the sweep, resume
//! after a kill with no lost or duplicated rows, and shards that concatenate to the whole.

mod common;
use common::*;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// Short runs: half a revolution settling, one written.
const SHORT: [&str; 4] = ["--set", "simulation.revolutions=1", "--set", "simulation.settle_revolutions=0.5"];

fn sweep(out: &Path, extra: &[&str]) -> String {
    let (code, stdout, stderr) = sweep_status(out, extra);
    assert_eq!(code, Some(0), "the sweep must succeed: {stderr}");
    stdout
}

/// Exit code, stdout and stderr of a sweep of the crack example (never a panic).
fn sweep_status(out: &Path, extra: &[&str]) -> (Option<i32>, String, String) {
    let out = out.to_str().unwrap();
    let mut args = vec!["sweep", "examples/paper-crack-35.toml", "--out", out];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(extra);
    let o = geardyn(&args);
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!stderr.contains("panicked"), "{stderr}");
    (o.status.code(), String::from_utf8_lossy(&o.stdout).to_string(), stderr)
}

fn rows(path: &Path) -> Vec<Vec<String>> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let mut out = vec![header];
    out.extend(r.records().map(|rec| rec.unwrap().iter().map(String::from).collect()));
    out
}

#[test]
fn a_sweep_whose_cases_all_fail_says_why_on_stderr() {
    // Issue 30: every case fails, each for its own reason; the user reads them without the CSV.
    let dir = tempfile::tempdir().unwrap();
    let (code, _, stderr) = sweep_status(dir.path(), &["--vary", "operating.speed_rpm=-5,abc"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("2 of the 2 cases") && stderr.contains("2 distinct reasons:"), "{stderr}");
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with("  c00000")).collect();
    assert_eq!(lines.len(), 2, "{stderr}");
    assert!(
        lines[0].starts_with("  c000000 (operating.speed_rpm=-5): ") && lines[0].contains("speed_rpm"),
        "{stderr}"
    );
    assert!(
        lines[1].starts_with("  c000001 (operating.speed_rpm=abc): ") && lines[1].contains("abc"),
        "{stderr}"
    );
}

#[test]
fn the_product_runs_and_records_failures_without_stopping() {
    let dir = tempfile::tempdir().unwrap();
    let vary = ["--vary", "operating.speed_rpm=600,1200", "--vary", "fault.0.fraction=0.2,1.5"];
    let (code, text, stderr) = sweep_status(dir.path(), &vary);
    assert!(text.contains("4 cases run now (2 ok, 2 failed)"), "{text}");
    // Any failed case makes the exit code non-zero (issue 10), with the count and where to look.
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("2 of the 4 cases") && stderr.contains("`error` column"), "{stderr}");
    // The one reason, on stderr with its first case and its key (issue 30).
    assert!(
        stderr.contains("the reason:\n  c000001 (operating.speed_rpm=600, fault.0.fraction=1.5)"),
        "{stderr}"
    );
    assert!(stderr.contains("and 1 more case: ") && stderr.contains("must lie in [0, 1)"), "{stderr}");
    let r = rows(&dir.path().join("results.csv"));
    assert_eq!(&r[0][..4], ["case_id", "status", "operating.speed_rpm", "fault.0.fraction"]);
    assert!(r[0].contains(&"dynamic_factor".to_string()) && r[0].contains(&"solver.rhs_calls".to_string()));
    assert_eq!(r.len(), 5);
    let status: Vec<&str> = r[1..].iter().map(|row| row[1].as_str()).collect();
    assert_eq!(status, ["ok", "failed", "ok", "failed"]);
    let error = r[2].last().unwrap();
    assert!(error.contains("must lie in [0, 1)"), "{error}");
    // The dynamic factor of a case with a 20 % crack exceeds 1.
    let col = r[0].iter().position(|c| c == "dynamic_factor").unwrap();
    assert!(r[1][col].parse::<f64>().unwrap() > 1.0);
    // A re-run finds everything done and rewrites the same rows.
    let (code, again, _) = sweep_status(dir.path(), &vary);
    assert!(again.contains("0 cases run now") && again.contains("4 already done"), "{again}");
    assert_eq!(code, Some(1), "the failed rows are still there, so the resumed sweep fails too");
    assert_eq!(rows(&dir.path().join("results.csv")), r);
    // A different sweep into the same directory is refused.
    let out = dir.path().to_str().unwrap();
    let e = fails(&["sweep", "examples/paper.toml", "--out", out, "--vary", "operating.speed_rpm=600"]);
    assert!(e.contains("holds a different sweep"), "{e}");
}

#[test]
fn a_killed_sweep_resumes_with_no_lost_or_duplicated_rows() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap().to_string();
    let vary = ["--vary", "operating.speed_rpm=600:3000:80"];
    let mut args: Vec<&str> = vec!["sweep", "examples/paper-crack-35.toml", "--out", &out, "--jobs", "1"];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(&vary);
    let mut child =
        Command::new(env!("CARGO_BIN_EXE_geardyn")).args(&args).current_dir(root()).spawn().unwrap();
    let cases = dir.path().join("cases");
    let start = Instant::now();
    while std::fs::read_dir(&cases).map_or(0, |d| d.count()) < 3 && start.elapsed() < Duration::from_secs(60)
    {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let done = std::fs::read_dir(&cases).unwrap().count();
    assert!((3..80).contains(&done), "killed part-way: {done} cases done");
    let text = ok(&args);
    assert!(text.contains(&format!("{} already done", done)) || text.contains("already done"), "{text}");
    let r = rows(&dir.path().join("results.csv"));
    let ids: Vec<&str> = r[1..].iter().map(|row| row[0].as_str()).collect();
    let expected: Vec<String> = (0..80).map(|i| format!("c{i:06}")).collect();
    assert_eq!(ids, expected, "every case exactly once, in order");
    assert!(r[1..].iter().all(|row| row[1] == "ok"));
    // A kill (SIGKILL) can leave the temporary file of the case being written: hidden, named
    // `.partial`, never mistaken for a result. Every result file is complete JSON.
    for entry in std::fs::read_dir(&cases).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().to_string();
        if name.ends_with(".json") {
            let text = std::fs::read_to_string(cases.join(&name)).unwrap();
            serde_json::from_str::<serde_json::Value>(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        } else {
            assert!(name.starts_with(".geardyn-") && name.ends_with(".partial"), "{name}");
        }
    }
}

#[test]
fn shards_concatenate_to_the_whole_sweep() {
    let vary = ["--vary", "operating.speed_rpm=600:1800:5", "--vary", "fault.0.fraction=0.1,0.35"];
    let whole = tempfile::tempdir().unwrap();
    sweep(whole.path(), &vary);
    let all = rows(&whole.path().join("results.csv"));
    let parts = tempfile::tempdir().unwrap();
    let mut merged: Vec<Vec<String>> = Vec::new();
    for i in 0..3 {
        let shard = format!("{i}/3");
        let mut extra = vary.to_vec();
        extra.extend_from_slice(&["--shard", &shard]);
        sweep(parts.path(), &extra);
        let r = rows(&parts.path().join(format!("results-shard-{i}-of-3.csv")));
        assert_eq!(r[0], all[0], "same header in every shard");
        merged.extend(r.into_iter().skip(1));
    }
    merged.sort();
    let mut expected = all[1..].to_vec();
    expected.sort();
    assert_eq!(merged, expected);
}

#[test]
fn bad_sweep_options_are_explained() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let e = fails(&["sweep", "examples/paper.toml", "--out", out, "--vary", "operating.speed_rpm"]);
    assert!(e.contains("expected KEY=v1,v2,... or KEY=start:stop:count"), "{e}");
    let e = fails(&["sweep", "examples/paper.toml", "--out", out, "--vary", "a.b=1", "--shard", "3/3"]);
    assert!(e.contains("expected i/N with 0 ≤ i < N"), "{e}");
    let e = fails(&["sweep", "examples/paper.toml", "--out", out, "--vary", "a.b=1", "--vary", "a.b=2"]);
    assert!(e.contains("the key is varied twice"), "{e}");
    let e = fails(&["sweep", "examples/paper.toml", "--out", out, "--vary", "operating.speed_rpm=1:2:x"]);
    assert!(e.contains("count `x` must be a whole number"), "{e}");
}

#[test]
fn the_speed_sweep_example_plots_its_curve() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let plot = dir.path().join("curve.svg");
    let mut args = vec!["sweep", "examples/speed-sweep.toml", "--out", out, "--plot", plot.to_str().unwrap()];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(&[
        "--vary",
        "operating.speed_rpm=6000:24000:4",
        "--vary",
        "fault.0.fraction=0,0.35",
    ]);
    ok(&args);
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("dynamic factor") && svg.contains("fault.0.fraction = 0.35"), "legend and axes");
    assert!(svg.contains("f_m = f_n"), "the main resonance is marked");
    let e = fails(&["sweep", "examples/paper.toml", "--out", out, "--vary", "stiffness.model=rectangular"]);
    assert!(e.contains("holds a different sweep"), "{e}");
}

/// Issue 10: an error every case shares (a key that does not exist, a fault index the case does
/// not have, a base case that cannot mesh) stops the sweep before anything runs or is written,
/// with the one message; the folder stays free for a correct sweep.
#[test]
fn an_error_every_case_shares_stops_the_sweep_before_it_runs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let (code, _, e) = sweep_status(&out, &["--vary", "operating.sped_rpm=600,1200"]);
    assert_eq!(code, Some(2), "{e}");
    assert!(
        e.contains("every case of the sweep fails the same way") && e.contains("unknown field `sped_rpm`"),
        "{e}"
    );
    assert!(!out.exists(), "nothing was written");
    let (code, _, e) =
        sweep_status(&out, &["--vary", "operating.speed_rpm=600,1200", "--set", "pair.module_mm=-4"]);
    assert_eq!(code, Some(2), "{e}");
    assert!(e.contains("`pair.module_mm = -4`"), "{e}");
    assert!(!out.exists());
    // A correct sweep into the same folder then runs.
    let text = sweep(&out, &["--vary", "operating.speed_rpm=600,1200"]);
    assert!(text.contains("2 cases run now (2 ok, 0 failed)"), "{text}");
    // A failure that depends on the varied value is not shared: the sweep runs and records it.
    let other = dir.path().join("t");
    let (code, text, _) = sweep_status(&other, &["--vary", "fault.0.fraction=0.2,1.5,0.3"]);
    assert_eq!(code, Some(1));
    assert!(text.contains("3 cases run now (2 ok, 1 failed)"), "{text}");
}
