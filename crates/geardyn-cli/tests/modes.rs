//! `geardyn modes` end to end (SPEC §5.2): the JSON keys of the contract, ascending frequencies
//! without the rigid-body mode, unit-max shapes, energy fractions in [0, 1], the plot, and bad
//! input named.

mod common;

use serde_json::Value;

#[test]
fn modes_json_has_the_contract_keys() {
    let out = common::ok(&["modes", "examples/lateral-torsional.toml", "--json"]);
    let v: Value = serde_json::from_str(&out).unwrap();
    let f: Vec<f64> =
        v["natural_frequencies_hz"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(f.len(), 5, "six coordinates less the rigid-body rotation");
    assert!(f.windows(2).all(|w| w[0] < w[1]) && f[0] > 0.0);
    assert_eq!(v["dof_names"].as_array().unwrap().len(), 6);
    for shape in v["mode_shapes"].as_array().unwrap() {
        let s: Vec<f64> = shape.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        assert!(s.iter().fold(0.0f64, |a, b| a.max(b.abs())) == 1.0);
    }
    for e in v["mesh_strain_energy_fraction"].as_array().unwrap() {
        let e = e.as_f64().unwrap();
        assert!((0.0..=1.0 + 1e-12).contains(&e));
    }
}

#[test]
fn modes_plots_and_names_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("modes.png");
    common::ok(&["modes", "examples/paper.toml", "--plot", png.to_str().unwrap()]);
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    let e = common::fails(&[
        "modes",
        "examples/lateral-torsional.toml",
        "--set",
        "gear.bearing_damping_n_s_per_m=-1",
    ]);
    assert!(e.contains("gear.bearing_damping_n_s_per_m"), "{e}");
}
