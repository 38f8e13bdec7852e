//! `geardyn simulate` end to end as a user runs it: the seed's paper case writes the time
//! series (SPEC §6 column names with units), summary.json with the SPEC §7 keys and numbers that
//! hold physically (mean mesh force = the static force T_in/rb1 = 3640.6 N to 0.5 %, dynamic
//! factor > 1, solver statistics), the .npy copy (header parsed, same numbers as the CSV) and
//! the plots; the crack examples show a larger DTE range than the healthy case; bad solver
//! settings are rejected with key, value, rule and fix (exit code 2, no panic).

mod common;
use common::*;

fn simulate(dir: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    let out = dir.to_str().unwrap();
    let mut args = vec![
        "simulate",
        "examples/paper.toml",
        "--out",
        out,
        "--set",
        "simulation.revolutions=1",
        "--set",
        "simulation.settle_revolutions=1",
    ];
    args.extend_from_slice(extra);
    ok(&args);
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn the_paper_case_writes_timeseries_summary_npy_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let s = simulate(dir.path(), &["--npy", "--plot"]);
    for key in ["geometry", "stiffness", "solver", "dte_m", "mesh_force_n", "dynamic_factor"] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}");
    }
    for key in ["steps", "rejected_steps", "rhs_calls", "events"] {
        assert!(s["solver"][key].as_u64().unwrap() > 0 || key == "rejected_steps", "{key}");
    }
    for key in ["mean", "rms", "peak_to_peak"] {
        assert!(s["dte_m"][key].as_f64().unwrap() > 0.0, "{key}");
    }
    assert_eq!(s["geometry"]["mesh_frequency_hz"].as_f64().unwrap(), 380.0);
    let mean_force = s["mesh_force_n"]["mean"].as_f64().unwrap();
    let static_force = 130.0 / s["geometry"]["base_radius_m"][0].as_f64().unwrap();
    assert!((mean_force / static_force - 1.0).abs() < 5e-3, "{mean_force} vs {static_force}");
    assert!(s["dynamic_factor"].as_f64().unwrap() > 1.2);

    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for name in [
        "t_s",
        "theta1_rad",
        "theta2_rad",
        "omega1_rad_s",
        "omega2_rad_s",
        "alpha1_rad_s2",
        "alpha2_rad_s2",
        "dte_m",
        "dte_rate_m_s",
        "k_n_per_m",
        "mesh_force_n",
        "pairs",
        "friction_torque1_nm",
        "friction_torque2_nm",
        "mu_slot0",
        "v_s_slot0_m_s",
        "mu_slot1",
        "v_s_slot1_m_s",
    ] {
        assert!(header.contains(&name), "no column {name}: {header:?}");
    }
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    // One revolution at 100 kHz: 0.05 s → 5001 samples, uniform, after one settling revolution.
    assert_eq!(rows.len(), 5001);
    assert_eq!(s["run"]["samples"].as_u64().unwrap(), 5001);
    assert!((rows[0][0] - 0.05).abs() < 1e-12 && (rows[1][0] - rows[0][0] - 1e-5).abs() < 1e-12);

    let npy = std::fs::read(dir.path().join("timeseries.npy")).unwrap();
    assert_eq!(&npy[..6], b"\x93NUMPY");
    let hlen = u16::from_le_bytes([npy[8], npy[9]]) as usize;
    let head = std::str::from_utf8(&npy[10..10 + hlen]).unwrap();
    assert!(head.contains(&format!("'shape': (5001, {})", header.len())), "{head}");
    let data = &npy[10 + hlen..];
    assert_eq!(data.len(), 8 * 5001 * header.len());
    let value = |r: usize, c: usize| {
        let i = 8 * (r * header.len() + c);
        f64::from_le_bytes(data[i..i + 8].try_into().unwrap())
    };
    let dte = header.iter().position(|h| *h == "dte_m").unwrap();
    assert_eq!(value(1234, dte), rows[1234][dte], "the CSV's shortest round-trip text is the .npy value");
    for plot in ["response.png", "response.svg"] {
        assert!(std::fs::metadata(dir.path().join(plot)).unwrap().len() > 10_000, "{plot}");
    }
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n.contains("partial") || n.starts_with(".geardyn"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn a_cracked_tooth_raises_the_dte_range() {
    let range = |case: &str| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().to_str().unwrap();
        ok(&[
            "simulate",
            case,
            "--out",
            out,
            "--set",
            "simulation.revolutions=1",
            "--set",
            "simulation.settle_revolutions=1",
        ]);
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
        s["dte_m"]["peak_to_peak"].as_f64().unwrap()
    };
    let healthy = range("examples/paper.toml");
    let cracked = range("examples/paper-crack-35.toml");
    assert!(cracked > 1.5 * healthy, "cracked {cracked} vs healthy {healthy}");
}

#[test]
fn bad_solver_settings_are_rejected_with_key_value_rule_and_fix() {
    let bad = |set: &[&str], expected: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        let mut args = vec!["simulate", "examples/paper.toml", "--out", dir.path().to_str().unwrap()];
        for s in set {
            args.push("--set");
            args.push(s);
        }
        let e = fails(&args);
        for text in expected {
            assert!(e.contains(text), "{set:?}: `{text}` not in {e}");
        }
        assert!(!dir.path().join("summary.json").exists());
    };
    bad(&["simulation.solver=rk4", "simulation.step_s=0"], &["simulation.step_s = 0", "greater than zero"]);
    bad(&["simulation.solver=rk4", "simulation.step_s=-1e-6"], &["simulation.step_s = -0.000001"]);
    bad(
        &["simulation.solver=rk4", "simulation.step_s=1e-3"],
        &["simulation.step_s", "natural period", "T_n/40"],
    );
    bad(&["simulation.rtol=0"], &["simulation.rtol = 0", "strictly between 0 and 1", "1e-8"]);
    bad(&["simulation.rtol=-1e-8"], &["simulation.rtol"]);
    bad(&["simulation.atol=0"], &["simulation.atol = 0"]);
    bad(
        &["simulation.sample_rate_hz=500"],
        &["simulation.sample_rate_hz = 500", "twice the mesh frequency (380.0 Hz), 760.0 Hz"],
    );
    bad(
        &["simulation.duration_s=0.1", "simulation.revolutions=2"],
        &["given twice", "either duration_s or revolutions"],
    );
    bad(&["simulation.revolutions=0"], &["simulation.revolutions = 0"]);
    bad(
        &["simulation.solver=euler"],
        &["simulation.solver=euler", "unknown variant `euler`", "dopri5", "rk4"],
    );
    bad(&["simulation.settle_revolutions=-1"], &["simulation.settle_revolutions = -1"]);
    bad(&["simulation.step"], &["expected KEY=VALUE"]);
    bad(&["simulation.stepsize=1e-6"], &["unknown field", "stepsize"]);
}

/// SPEC §7: a `--set` of one of two exclusive keys replaces the other (issue 10: the paper case
/// sets `revolutions`, and `--set simulation.duration_s=0.05` used to fail with "given twice").
#[test]
fn a_duration_set_on_the_command_line_replaces_the_files_revolutions() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    ok(&["simulate", "examples/paper.toml", "--set", "simulation.duration_s=0.05", "--out", out]);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["run"]["duration_s"].as_f64(), Some(0.05));
    assert_eq!(s["run"]["samples"].as_u64(), Some(5001));
}
