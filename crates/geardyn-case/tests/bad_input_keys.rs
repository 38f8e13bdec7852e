//! Issue 16, classes 2–4: inputs that used to grind for minutes, pass silently or fail without
//! a key now fail up front (no run starts) with an error naming the key that causes it.

use std::path::Path;

use geardyn_case::{prepare, simulate, CaseError, LoadedCase};

fn paper(sets: &[&str]) -> Result<LoadedCase, CaseError> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper.toml");
    LoadedCase::from_file(root, &sets.iter().map(|s| s.to_string()).collect::<Vec<_>>())
}

/// The key of the error `sets` give (from reading or preparing the case).
fn key_of(sets: &[&str]) -> String {
    let e =
        paper(sets).and_then(|c| prepare(&c).map(|_| ())).expect_err(&format!("{sets:?} must be refused"));
    match &e {
        CaseError::Invalid(k) => k.key.clone(),
        other => panic!("{sets:?}: not a key error: {other}"),
    }
}

#[test]
fn implausible_values_are_refused_with_their_key_before_any_run() {
    for (sets, key) in [
        (&["bearing.friction_coefficient=2"][..], "bearing.friction_coefficient"),
        (&["pinion.face_width_mm=1e-12"], "pinion.face_width_mm"),
        (&["pair.module_mm=1e-9"], "pair.module_mm"),
        (&["pair.module_mm=1e9"], "pair.module_mm"),
        (&["operating.torque_nm=1e30"], "operating.torque_nm"),
        (&["simulation.atol=1e10"], "simulation.atol"),
        (&["simulation.solver=rk4", "simulation.step_s=1e-12"], "simulation.step_s"),
        (&["simulation.settle_revolutions=1e7"], "simulation.settle_revolutions"),
        (&["operating.torque_nm=0"], "operating.torque_nm"),
        // The fuzzer's hang: a 14-tooth gear whose bearing friction takes 114 % of its torque.
        (&["gear.teeth=14", "bearing.friction_coefficient=1.0"], "bearing.friction_coefficient"),
    ] {
        assert_eq!(key_of(sets), key, "{sets:?}");
    }
}

#[test]
fn input_that_used_to_be_accepted_is_refused_naming_the_key() {
    for (sets, key) in [
        (&["simulation=[]"][..], "simulation"),
        (&["pinion=[19, 0.0, 20.0]"], "pinion"),
        (&["simulation.step_s=1e-6"], "simulation.step_s"),
        (
            &[
                "stiffness.model=potential_energy",
                "fault=[{kind=\"root_crack\", wheel=\"pinion\", tooth=0, depth_mm=1000.0, angle_deg=0.0001}]",
            ],
            "fault.0.depth_mm",
        ),
    ] {
        assert_eq!(key_of(sets), key, "{sets:?}");
    }
}

#[test]
fn a_combination_rule_names_every_key_and_the_fix() {
    let e = paper(&["pair.pressure_angle_deg=14.5"]).and_then(|c| prepare(&c).map(|_| ())).unwrap_err();
    let m = e.to_string();
    for k in
        ["pair.rack_tip_radius_coef", "pair.pressure_angle_deg", "pair.dedendum_coef", "pair.addendum_coef"]
    {
        assert!(m.contains(k), "{k} missing: {m}");
    }
    // The fix it gives works: ρf* ≤ (hf* − ha*)/(1 − sin 14.5°) = 0.3335.
    assert!(m.contains("at most 0.3335"), "{m}");
    let fixed = paper(&["pair.pressure_angle_deg=14.5", "pair.rack_tip_radius_coef=0.3335"]).unwrap();
    assert!(geardyn_case::build_geometry(&fixed)
        .map_err(|e| e.to_string())
        .unwrap_err()
        .contains("interference"));
}

#[test]
fn zero_mean_load_with_backlash_is_a_rattle_run_that_works() {
    let c = paper(&[
        "operating.torque_nm=0",
        "pair.backlash_mm=0.1",
        "simulation.revolutions=1",
        "simulation.settle_revolutions=0.5",
    ])
    .unwrap();
    let run = simulate(&prepare(&c).unwrap()).unwrap();
    // Started in the middle of the gap (δ0 = −j/2 = −50 µm) with no load to close it.
    assert!((run.summary.dte_m.mean + 50e-6).abs() < 1e-6, "{}", run.summary.dte_m.mean);
}
