//! The lateral-torsional model through the case pipeline (SPEC §5.2, §7):
//! - a crack study on the housing accelerometer: with `[analysis] signal = "acc1_v_m_s2"` the
//!   crack indicators rise with the stiffness reduction of pinion tooth 0 (0, 10, 35 %) as they
//!   do on the DTE — FM0 and the energy ratio increase monotonically on both signals (the
//!   seed's cracks, 8 revolutions at 1200 rpm);
//! - the bearing keys are checked with the key named, and keys of the other model are errors;
//! - the modes of examples/lateral-torsional.toml: the x modes are the bare bearing modes
//!   √(k_b/m_i) (friction-free linear model: x does not couple), the rigid-bearing limit of the
//!   mesh mode is the torsional √(k/m_e).

use std::path::Path;

use geardyn_case::{modes_report, prepare, simulate, LoadedCase};

fn case(file: &str, set: &[&str]) -> LoadedCase {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    LoadedCase::from_file(root.join("examples").join(file), &set).unwrap()
}

fn indicators(file: &str, signal: &str) -> (f64, f64) {
    let set =
        ["model.kind=lateral_torsional", "simulation.revolutions=8", &format!("analysis.signal={signal}")];
    let run = simulate(&prepare(&case(file, &set)).unwrap()).unwrap();
    let i = run.summary.indicators.expect("indicators");
    (i.fm0.unwrap(), i.energy_ratio.unwrap())
}

#[test]
fn crack_indicators_rise_on_the_housing_acceleration_as_on_the_dte() {
    for signal in ["dte", "acc1_v_m_s2"] {
        let values: Vec<(f64, f64)> = ["paper.toml", "paper-crack-10.toml", "paper-crack-35.toml"]
            .iter()
            .map(|f| indicators(f, signal))
            .collect();
        eprintln!("{signal}: (FM0, energy ratio) at 0, 10, 35 %: {values:?}");
        for w in values.windows(2) {
            assert!(w[1].0 > w[0].0 && w[1].1 > w[0].1, "{signal}: indicators do not rise: {values:?}");
        }
    }
}

#[test]
fn bearing_keys_are_checked_by_name() {
    let bad = |set: &[&str]| prepare(&case("paper.toml", set)).unwrap_err().to_string();
    let e = bad(&["model.kind=lateral_torsional", "gear.bearing_stiffness_n_per_m=0"]);
    assert!(e.contains("gear.bearing_stiffness_n_per_m"), "{e}");
    let e = bad(&["model.kind=lateral_torsional", "pinion.bearing_stiffness_h_n_per_m=2e8"]);
    assert!(e.contains("pinion.bearing_stiffness_v_n_per_m") && e.contains("partner"), "{e}");
    let e = bad(&["pinion.bearing_stiffness_n_per_m=2e8"]);
    assert!(e.contains("lateral_torsional"), "{e}");
    // A torsional run has no housing accelerometer (checked before it integrates).
    let p = prepare(&case("paper.toml", &["analysis.signal=acc1_v_m_s2"])).unwrap();
    let e = simulate(&p).unwrap_err().to_string();
    assert!(e.contains("analysis.signal") && e.contains("dte_m"), "{e}");
}

#[test]
fn the_example_modes_have_the_bearing_and_mesh_limits() {
    let r = modes_report(&case("lateral-torsional.toml", &[]), None).unwrap();
    let p = prepare(&case("lateral-torsional.toml", &[])).unwrap();
    let m = p.geometry.mass;
    let f = |k: f64, mass: f64| (k / mass).sqrt() / std::f64::consts::TAU;
    let hz = &r.modes.natural_frequencies_hz;
    assert_eq!(hz.len(), 5);
    for want in [f(3e8, m[0]), f(3e8, m[1])] {
        assert!(hz.iter().any(|h| (h / want - 1.0).abs() < 1e-9), "no x mode at {want} Hz in {hz:?}");
    }
    let stiff = ["pinion.bearing_stiffness_n_per_m=1e14", "gear.bearing_stiffness_n_per_m=1e14"];
    let rigid = modes_report(&case("lateral-torsional.toml", &stiff), None).unwrap();
    let torsional = modes_report(&case("paper.toml", &[]), None).unwrap();
    let mesh = rigid.modes.natural_frequencies_hz[0];
    let want = torsional.modes.natural_frequencies_hz[0];
    assert!((mesh / want - 1.0).abs() < 1e-4, "rigid-bearing mesh mode {mesh} Hz vs torsional {want} Hz");
}
