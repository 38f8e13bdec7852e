//! `geardyn friction` end to end on `examples/paper-friction.toml` (the seed's Fig. 3–4 case:
//! Coulomb μ = 0.5, 20 N m, 1200 rpm) and every kind of bad friction/lubricant input.
//! Proves: the JSON carries the numbers the closed forms give (F = T/rb1 = 560.09 N in single
//! contact and F/2 in double, |v_s| at A and E, efficiency 1 − μ H_V with H_V = 0.17777 for
//! the seed pair); the CSV has one column set per pair slot with the reversal at the pitch
//! point; the plot is written (PNG and SVG, atomically); the other models run from the case
//! file with μ in the lubricated-gear range; bad keys fail with key, value, rule and fix.

mod common;
use common::*;

fn friction_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["friction", "examples/paper-friction.toml", "--json"];
    all.extend_from_slice(args);
    serde_json::from_str(&ok(&all)).expect("friction --json prints JSON")
}

fn num(j: &serde_json::Value, path: &[&str]) -> f64 {
    let mut v = j;
    for k in path {
        v = &v[*k];
    }
    v.as_f64().unwrap_or_else(|| panic!("{path:?} is not a number in {j}"))
}

#[test]
fn the_paper_case_gives_the_seeds_loads_reversal_and_the_hv_efficiency() {
    let j = friction_json(&[]);
    assert_eq!(j["model"], "coulomb");
    assert_eq!(num(&j, &["mu", "min"]), 0.5);
    // F = 20 N m / rb1 (35.7083 mm) = 560.09 N in single contact, half of it in double contact.
    assert!((num(&j, &["normal_force_n", "max"]) - 560.094).abs() < 1e-2);
    assert!((num(&j, &["normal_force_n", "min"]) - 280.047).abs() < 1e-2);
    // v_s = (ω1 + ω2)(s − s_P): −1.9437 m/s at A, +1.7851 m/s at E (1200 rpm, 19/34 teeth).
    assert!((num(&j, &["sliding_velocity_m_s", "min"]) + 1.9437).abs() < 1e-3);
    assert!((num(&j, &["sliding_velocity_m_s", "max"]) - 1.7851).abs() < 2e-3);
    // The pair's pinion torque changes sign at P: positive (aiding) before, negative after.
    assert!(num(&j, &["pair_friction_torque_pinion_nm", "max"]) > 3.0);
    assert!(num(&j, &["pair_friction_torque_pinion_nm", "min"]) < -3.0);
    // Mean loss = μ H_V P_in with H_V = 0.177770 (see friction_reference.rs).
    let hv = num(&j, &["loss_factor_hv"]);
    assert!((hv - 0.177770).abs() < 1e-6);
    assert!((num(&j, &["efficiency"]) - (1.0 - 0.5 * hv)).abs() < 1e-9);
    assert!((num(&j, &["efficiency_hv"]) - num(&j, &["efficiency"])).abs() < 1e-9);
    assert!((num(&j, &["input_power_w"]) - 20.0 * 40.0 * std::f64::consts::PI).abs() < 1e-6);
}

#[test]
fn the_table_names_the_model_and_the_direction_rule() {
    let text = ok(&["friction", "examples/paper-friction.toml"]);
    assert!(text.contains("mesh efficiency"), "{text}");
    assert!(text.contains("loss factor H_V"), "{text}");
    assert!(text.contains("reverses exactly at the pitch point"), "{text}");
}

#[test]
fn the_csv_has_slot_columns_and_the_reversal_at_the_pitch_point() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("curve.csv");
    ok(&["friction", "examples/paper-friction.toml", "--out", csv.to_str().unwrap()]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "theta1_rad",
        "t_s",
        "pairs",
        "s_slot0_m",
        "normal_force_slot0_n",
        "sliding_velocity_slot0_m_s",
        "mu_slot0",
        "friction_force_slot0_n",
        "mu_slot1",
        "friction_torque_pinion_nm",
        "friction_torque_gear_nm",
        "friction_power_w",
    ] {
        assert!(header.contains(&col), "missing {col}: {header:?}");
    }
    let idx = |name: &str| header.iter().position(|c| *c == name).unwrap();
    let (s0, f0) = (idx("s_slot0_m"), idx("friction_force_slot0_n"));
    let s_p = 0.0129968;
    let mut seen = (false, false);
    for line in lines {
        let row: Vec<&str> = line.split(',').collect();
        assert_eq!(row.len(), header.len());
        if row[s0].is_empty() {
            continue;
        }
        let (s, f): (f64, f64) = (row[s0].parse().unwrap(), row[f0].parse().unwrap());
        if s < s_p - 1e-6 {
            assert!(f < 0.0, "{line}");
            seen.0 = true;
        } else if s > s_p + 1e-6 {
            assert!(f > 0.0, "{line}");
            seen.1 = true;
        }
    }
    assert_eq!(seen, (true, true));
}

#[test]
fn plots_are_written_as_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    for ext in ["png", "svg"] {
        let file = dir.path().join(format!("friction.{ext}"));
        ok(&["friction", "examples/paper-friction.toml", "--plot", file.to_str().unwrap()]);
        assert!(std::fs::metadata(&file).unwrap().len() > 20_000, "{ext}");
    }
    let svg = std::fs::read_to_string(dir.path().join("friction.svg")).unwrap();
    assert!(svg.contains("pitch point") && svg.contains("double contact"));
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names.len(), 2, "no temporary files left: {names:?}");
    let e = fails(&["friction", "examples/paper-friction.toml", "--plot", "friction.jpg"]);
    assert!(e.contains("must end in .png or .svg"), "{e}");
}

#[test]
fn every_model_runs_from_the_case_file_with_a_lubricated_gear_mu() {
    let (_dir, path) = temp_case(&paper_friction_without_coefficient());
    for model in ["xu_kahraman", "ehl_shear", "iso_tr_14179"] {
        let set = format!("friction.model={model}");
        let args =
            ["friction", path.to_str().unwrap(), "--json", "--set", &set, "--set", "operating.torque_nm=130"];
        let j: serde_json::Value = serde_json::from_str(&ok(&args)).unwrap();
        assert_eq!(j["model"], model);
        let (lo, hi) = (num(&j, &["mu", "min"]), num(&j, &["mu", "max"]));
        assert!(lo >= 0.0 && hi > 0.01 && hi < 0.1, "{model}: μ in [{lo}, {hi}]");
        let eta = num(&j, &["efficiency"]);
        assert!(eta > 0.985 && eta < 0.999, "{model}: {eta}");
    }
}

fn paper_friction_without_coefficient() -> String {
    std::fs::read_to_string(root().join("examples/paper-friction.toml"))
        .unwrap()
        .replace("coefficient = 0.5            # Fig. 4: \"a constant friction coefficient of 0.5\"\n", "")
}

#[test]
fn a_coefficient_with_another_model_is_an_error() {
    let e = fails(&["friction", "examples/paper-friction.toml", "--set", "friction.model=xu_kahraman"]);
    assert!(e.contains("`friction.coefficient = 0.5`: is only used by model = \"coulomb\""), "{e}");
    assert!(e.contains("remove the key"), "{e}");
}

#[test]
fn bad_friction_and_lubricant_values_name_key_value_rule_and_fix() {
    let case = "examples/paper-friction.toml";
    let e = fails(&["friction", case, "--set", "friction.coefficient=-0.1"]);
    assert!(e.contains("`friction.coefficient = -0.1`: must be zero or a positive number"), "{e}");
    assert!(e.contains("0.03–0.1"), "{e}");
    let e = fails(&["friction", case, "--set", "friction.smoothing_velocity_m_s=0"]);
    assert!(e.contains("`friction.smoothing_velocity_m_s = 0`: must be a number greater than zero"), "{e}");

    let text = paper_friction_without_coefficient();
    let (_dir, path) = temp_case(&text);
    let p = path.to_str().unwrap();
    let ehl = "friction.model=ehl_shear";
    let e = fails(&["friction", p, "--set", ehl, "--set", "lubricant.dynamic_viscosity_mpa_s=-5"]);
    assert!(
        e.contains("`lubricant.dynamic_viscosity_mpa_s = -5`: must be a number greater than zero"),
        "{e}"
    );
    assert!(e.contains("23.1 mPa s"), "{e}");
    // Exclusive keys (SPEC §7): an override of one replaces the other given in the file, …
    common::ok(&["friction", p, "--set", ehl, "--set", "lubricant.kinematic_viscosity_mm2_s=27.2"]);
    // … but both given as overrides is still an error.
    let e = fails(&[
        "friction",
        p,
        "--set",
        ehl,
        "--set",
        "lubricant.kinematic_viscosity_mm2_s=27.2",
        "--set",
        "lubricant.dynamic_viscosity_mpa_s=23.1",
    ]);
    assert!(e.contains("not both"), "{e}");
    let e = fails(&["friction", p, "--set", ehl, "--set", "lubricant.pressure_viscosity_per_gpa=-20"]);
    assert!(e.contains("`lubricant.pressure_viscosity_per_gpa = -20`: must lie in [0, 100) 1/GPa"), "{e}");
    let e = fails(&["friction", p, "--set", ehl, "--set", "lubricant.limiting_shear_coefficient=0.9"]);
    assert!(e.contains("mineral oils have 0.05–0.1"), "{e}");
    let e = fails(&["friction", p, "--set", ehl, "--set", "lubricant.roughness_um=-1"]);
    assert!(e.contains("`lubricant.roughness_um = -1`"), "{e}");
    let iso = "friction.model=iso_tr_14179";
    let e = fails(&["friction", p, "--set", iso, "--set", "lubricant.roughness_um=0"]);
    assert!(e.contains("must be > 0 for iso_tr_14179"), "{e}");
    let e = fails(&["friction", p, "--set", iso, "--set", "lubricant.oil_type_factor=0"]);
    assert!(e.contains("`lubricant.oil_type_factor = 0`"), "{e}");
    let e = fails(&["friction", p, "--set", "lubricant.viscosity=5"]);
    assert!(e.contains("unknown field `viscosity`"), "{e}");
    assert!(e.contains("dynamic_viscosity_mpa_s"), "{e}");
}

#[test]
fn missing_inputs_and_unsupported_stiffness_are_explained() {
    let text = std::fs::read_to_string(root().join("examples/paper-friction.toml")).unwrap();
    let (_dir, path) = temp_case(&text.replace("torque_nm = 20.0 ", "# torque_nm = 20.0 "));
    let e = fails(&["friction", path.to_str().unwrap()]);
    assert!(e.contains("`operating.torque_nm = (missing)`"), "{e}");
    // The potential-energy stiffness shares the load unequally in double contact: the pair
    // nearer the pitch point (slower sliding) is stiffer and carries more, so the loss falls a
    // little below the equal-sharing H_V value (3.4 % for the seed pair).
    let out = ok(&[
        "friction",
        "examples/paper-friction.toml",
        "--set",
        "stiffness.model=potential_energy",
        "--json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    let (eta, eta_hv) = (j["efficiency"].as_f64().unwrap(), j["efficiency_hv"].as_f64().unwrap());
    let (loss, loss_hv) = (1.0 - eta, 1.0 - eta_hv);
    assert!(loss < loss_hv && loss > 0.9 * loss_hv, "PE loss {loss} vs H_V {loss_hv}");
    let e = fails(&["friction", "examples/paper-friction.toml", "--set", "friction.model=coulomb_like"]);
    assert!(e.contains("unknown variant `coulomb_like`"), "{e}");
}
