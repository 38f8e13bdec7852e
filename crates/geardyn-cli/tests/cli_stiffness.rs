//! `geardyn stiffness` end to end (SPEC §7, issue 3): the JSON keys of the contract and the
//! figures of the seed pair (scaled mean = Table 1's 4.621106e8 N/m exactly; ISO 6336 values
//! to 4 digits, hand-checked in the library tests), the CSV header and its consistency with the
//! report, plot files, the crack table's monotonicity, a table-model CSV, and every kind of bad
//! stiffness/fault/table input: exit code 2, no panic, a message naming key, value, rule, fix
//! (and file and line for the CSV).

mod common;
use common::*;

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&ok(args)).expect("stiffness --json prints JSON")
}

fn case_with(extra: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    temp_case(&format!("{}\n{extra}", paper_text()))
}

const CRACK: &str =
    "[[fault]]\nkind = \"root_crack\"\nwheel = \"pinion\"\ntooth = 3\ndepth_mm = 2.0\nangle_deg = 45.0\n";

#[test]
fn paper_json_has_the_spec_keys_and_the_seed_figures() {
    let j = json(&["stiffness", "examples/paper.toml", "--json"]);
    for key in [
        "mean_n_per_m",
        "max_n_per_m",
        "min_n_per_m",
        "revolution_mean_n_per_m",
        "revolution_max_n_per_m",
        "revolution_min_n_per_m",
        "hertz_n_per_m",
        "iso6336_c_prime_n_per_m",
        "iso6336_c_gamma_n_per_m",
        "model",
        "warnings",
    ] {
        assert!(j.get(key).is_some(), "missing key {key}");
    }
    let f = |k: &str| j[k].as_f64().unwrap();
    assert_eq!(j["model"], "rectangular");
    assert!((f("mean_n_per_m") / 4.621106e8 - 1.0).abs() < 1e-12);
    assert!(f("max_n_per_m") > f("mean_n_per_m") && f("mean_n_per_m") > f("min_n_per_m"));
    // The rectangular default takes the single/double ratio of the potential-energy curve.
    let pe = &j["potential_energy"];
    let ratio = f("max_n_per_m") / f("min_n_per_m");
    let pe_ratio = j["double_contact_mean_n_per_m"].as_f64().unwrap()
        / j["single_contact_mean_n_per_m"].as_f64().unwrap();
    assert!((ratio - pe_ratio).abs() < 1e-9 && ratio > 1.5 && ratio < 1.9, "{ratio}");
    assert!(pe["mean_n_per_m"].as_f64().unwrap() > f("iso6336_c_prime_n_per_m"));
    assert_eq!(format!("{:.4e}", f("iso6336_c_prime_n_per_m")), "2.4762e8");
    assert_eq!(format!("{:.4e}", f("iso6336_c_gamma_n_per_m")), "3.6130e8");
    assert_eq!(format!("{:.4e}", f("hertz_n_per_m")), "3.6249e9");
    assert!(j.get("crack_table").is_none());
}

#[test]
fn csv_has_the_contract_columns_and_matches_the_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("k.csv");
    let j = json(&["stiffness", "examples/paper.toml", "--json", "--out", out.to_str().unwrap()]);
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "theta1_rad,k_n_per_m,pairs,k_slot0_n_per_m,k_slot1_n_per_m");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 19 * 256 + 1, "one revolution, 256 rows per mesh period");
    assert!((rows.last().unwrap()[0] - 2.0 * std::f64::consts::PI).abs() < 1e-8);
    for r in &rows {
        assert!((r[1] - (r[3] + r[4])).abs() < 1e-6 * r[1], "k is the sum of the slots");
        assert!(r[2] == 1.0 || r[2] == 2.0);
    }
    // Duty of double contact = ε − 1 = 0.612, and the sampled mean ≈ the report's mean.
    let double = rows.iter().filter(|r| r[2] == 2.0).count() as f64 / rows.len() as f64;
    assert!((double - 0.612).abs() < 0.005, "{double}");
    let mean = rows.iter().map(|r| r[1]).sum::<f64>() / rows.len() as f64;
    assert!((mean / j["mean_n_per_m"].as_f64().unwrap() - 1.0).abs() < 0.01);
    // No temporary file is left beside the CSV.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn plots_are_written_as_png_and_svg() {
    let (dir, path) = case_with(CRACK);
    let p = path.to_str().unwrap();
    for ext in ["png", "svg"] {
        let plot = dir.path().join(format!("k.{ext}"));
        ok(&["stiffness", p, "--set", "stiffness.model=potential_energy", "--plot", plot.to_str().unwrap()]);
        assert!(std::fs::metadata(&plot).unwrap().len() > 10_000, "{ext}");
    }
    let svg = std::fs::read_to_string(dir.path().join("k.svg")).unwrap();
    assert!(svg.contains("with faults") && svg.contains("healthy") && svg.contains("single-pair contact"));
}

#[test]
fn a_root_crack_lowers_the_revolution_minimum_and_the_crack_table_is_monotone() {
    let (_dir, path) = case_with(CRACK);
    let p = path.to_str().unwrap();
    let j = json(&["stiffness", p, "--set", "stiffness.model=potential_energy", "--json", "--crack-table"]);
    let f = |k: &str| j[k].as_f64().unwrap();
    assert!(f("revolution_min_n_per_m") < 0.95 * f("min_n_per_m"));
    assert!(f("max_reduction_percent") > 3.0 && f("max_reduction_percent") < 30.0);
    let table = &j["crack_table"];
    assert_eq!(table["wheel"], "pinion");
    assert_eq!(table["tooth"], 3);
    assert_eq!(table["angle_deg"], 45.0);
    let rows = table["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 8, "0.5 … 4 mm all within the model at 45°");
    let red: Vec<f64> = rows.iter().map(|r| r["max_reduction_percent"].as_f64().unwrap()).collect();
    assert!(red.windows(2).all(|w| w[1] > w[0]), "{red:?}");
    assert!(red[0] > 0.1 && red[7] < 60.0, "{red:?}");
    // The 2 mm row is the configured crack's reduction.
    assert!((red[3] - f("max_reduction_percent")).abs() < 0.05, "{red:?}");
    let text = ok(&["stiffness", p, "--set", "stiffness.model=potential_energy", "--crack-table"]);
    assert!(text.contains("crack table: pinion tooth 3, crack at 45.0°"), "{text}");
}

#[test]
fn a_gear_fault_widens_the_span_to_a_gear_revolution() {
    let extra = "[[fault]]\nkind = \"stiffness_reduction\"\nwheel = \"gear\"\ntooth = 30\nfraction = 0.35\n";
    let (_dir, path) = case_with(extra);
    let j = json(&["stiffness", path.to_str().unwrap(), "--json"]);
    assert_eq!(j["revolution_span_pinion_revolutions"], 2.0);
    let red = j["max_reduction_percent"].as_f64().unwrap();
    assert!((red - 35.0).abs() < 1e-6, "{red}");
    let j = json(&["stiffness", path.to_str().unwrap(), "--json", "--revolutions", "1"]);
    assert!(
        j["max_reduction_percent"].as_f64().unwrap() < 1e-9,
        "gear tooth 30 does not mesh in revolution 1"
    );
}

#[test]
fn iso_and_table_models_run() {
    let j = json(&[
        "stiffness",
        "examples/paper.toml",
        "--json",
        "--set",
        "stiffness.model=iso6336",
        "--set",
        "stiffness.mean_n_per_m=361.3e6",
    ]);
    assert_eq!(j["model"], "iso6336");
    let (dir, path) = case_with("");
    std::fs::write(
        dir.path().join("k.csv"),
        "# FE result\ntheta1_deg,k_n_per_m\n0,5.0e8\n7.0,5.0e8\n7.1,3.0e8\n18.95,3.0e8\n",
    )
    .unwrap();
    let j = json(&[
        "stiffness",
        path.to_str().unwrap(),
        "--json",
        "--set",
        "stiffness.model=table",
        "--set",
        "stiffness.file=k.csv",
        "--set",
        "stiffness.mean_n_per_m=4e8",
    ]);
    assert_eq!(j["model"], "table");
    assert!((j["mean_n_per_m"].as_f64().unwrap() / 4e8 - 1.0).abs() < 1e-12);
}

fn fails_with(extra: &str, sets: &[&str], needles: &[&str]) {
    let (_dir, path) = case_with(extra);
    let mut args = vec!["stiffness", path.to_str().unwrap()];
    for s in sets {
        args.push("--set");
        args.push(s);
    }
    let e = fails(&args);
    for n in needles {
        assert!(e.contains(n), "expected `{n}` in: {e}");
    }
}

#[test]
fn bad_faults_name_key_value_rule_and_fix() {
    let fault = |body: &str| format!("[[fault]]\n{body}\n");
    fails_with(
        &fault("kind = \"stiffness_reduction\"\ntooth = 19\nfraction = 0.2"),
        &[],
        &[
            "`fault.0.tooth = 19`",
            "the pinion has 19 teeth, numbered 0 to 18",
            "use a tooth index from 0 to 18",
        ],
    );
    fails_with(
        &fault("kind = \"stiffness_reduction\"\nwheel = \"gear\"\ntooth = -1\nfraction = 0.2"),
        &[],
        &["`fault.0.tooth = -1`", "the gear has 34 teeth"],
    );
    fails_with(
        &fault("kind = \"stiffness_reduction\"\nfraction = 1.0"),
        &[],
        &["`fault.0.fraction = 1`", "must lie in [0, 1)"],
    );
    fails_with(&fault("kind = \"stiffness_reduction\""), &[], &["`fault.0.fraction = (missing)`"]);
    fails_with(
        &fault("kind = \"root_crack\"\nangle_deg = 45"),
        &["stiffness.model=potential_energy"],
        &["`fault.0.depth_mm = (missing)`", "a root_crack needs its depth", "depth_mm = 2.0"],
    );
    fails_with(
        &fault("kind = \"root_crack\"\ndepth_mm = 5.5"),
        &["stiffness.model=potential_energy"],
        &["`fault.0.depth_mm = 5.5`", "below 4.928 mm", "reaches the tooth centre line"],
    );
    fails_with(
        &fault("kind = \"root_crack\"\ndepth_mm = 1.0"),
        &[],
        &[
            "`fault.0.kind = root_crack`",
            "needs the tooth geometry",
            "stiffness.model = \"potential_energy\"",
        ],
    );
    fails_with(
        &fault("kind = \"stiffness_reduction\"\nfraction = 0.1\ndepth_mm = 1"),
        &[],
        &["`fault.0.depth_mm = (given)`"],
    );
    fails_with(&fault("kind = \"cracked\""), &[], &["unknown variant `cracked`"]);
}

#[test]
fn bad_stiffness_keys_name_key_value_rule_and_fix() {
    fails_with("", &["stiffness.mean_n_per_m=-1"], &["`stiffness.mean_n_per_m = -1`", "greater than zero"]);
    fails_with(
        "",
        &["stiffness.k_single_n_per_m=3e8"],
        &["`stiffness.k_double_n_per_m = (missing)`", "needs both k_single_n_per_m and k_double_n_per_m"],
    );
    fails_with(
        "",
        &["stiffness.k_n_per_m=3e8"],
        &["`stiffness.k_n_per_m = (given)`", "used only by model = constant"],
    );
    fails_with(
        "",
        &["stiffness.model=iso6336", "stiffness.shape=triangle"],
        &["stiffness.shape=triangle", "unknown variant `triangle`", "expected `constant` or `rectangular`"],
    );
    fails_with("", &["stiffness.model=table"], &["`stiffness.file = (missing)`"]);
    fails_with("", &["stiffness.modle=table"], &["unknown field `modle`"]);
}

#[test]
fn bad_table_files_name_the_file_and_the_line() {
    let cases: &[(&str, &str)] = &[
        ("theta1_deg,k_n_per_m\n0,5e8\n10,4e8\n5,3e8\n", "line 4 of"),
        ("theta1_deg,k_n_per_m\n0,5e8\n10,-4e8\n", "line 3 of"),
        ("theta1_deg,k_n_per_m\n0,5e8\n10;4e8\n", "line 3 of"),
        ("angle,k\n0,5e8\n", "line 1 of"),
    ];
    let rules =
        ["must increase strictly", "finite number ≥ 0", "is not two numbers", "the header `angle,k` must be"];
    for ((csv, line), rule) in cases.iter().zip(rules) {
        let (dir, path) = case_with("");
        std::fs::write(dir.path().join("bad.csv"), csv).unwrap();
        let e = fails(&[
            "stiffness",
            path.to_str().unwrap(),
            "--set",
            "stiffness.model=table",
            "--set",
            "stiffness.file=bad.csv",
        ]);
        assert!(e.contains("`stiffness.file = \"bad.csv\"`") && e.contains("bad.csv`:"), "{e}");
        assert!(e.contains(line) && e.contains(rule), "{e}");
    }
    // A table too short for one mesh period.
    let (dir, path) = case_with("");
    std::fs::write(dir.path().join("short.csv"), "theta1_deg,k_n_per_m\n0,5e8\n10,4e8\n").unwrap();
    let e = fails(&[
        "stiffness",
        path.to_str().unwrap(),
        "--set",
        "stiffness.model=table",
        "--set",
        "stiffness.file=short.csv",
    ]);
    assert!(e.contains("must cover one mesh period"), "{e}");
    // A missing table file is an I/O error (exit 1) naming the file.
    let out = geardyn(&[
        "stiffness",
        "examples/paper.toml",
        "--set",
        "stiffness.model=table",
        "--set",
        "stiffness.file=nope.csv",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("nope.csv"));
}

#[test]
fn bad_command_options_are_errors() {
    let e = fails(&["stiffness", "examples/paper.toml", "--revolutions", "0"]);
    assert!(e.contains("--revolutions 0"), "{e}");
    let e = fails(&["stiffness", "examples/paper.toml", "--plot", "k.jpg"]);
    assert!(e.contains("must end in .png or .svg"), "{e}");
}

/// Issue 17: `[stiffness] tooth_form` — `generated` is the default of a new case, the shipped
/// examples pin `classic` (their outputs are the golden files), `stiffness --json` says which
/// form was used, the two forms give different potential-energy curves (the generated tooth is
/// stiffer, docs/tooth-form.md), and `--tooth-plot` draws the tooth with its crack.
#[test]
fn the_tooth_form_is_chosen_reported_and_drawn() {
    let pe = ["--set", "stiffness.model=potential_energy", "--set", "stiffness.mean_n_per_m=4.621106e8"];
    let json = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["stiffness", "examples/paper.toml", "--json"];
        args.extend_from_slice(extra);
        serde_json::from_str(&ok(&args)).unwrap()
    };
    assert_eq!(json(&[])["tooth_form"], "classic", "the seed example pins the classic form");
    let classic = json(&pe);
    let generated = json(&[&pe[..], &["--set", "stiffness.tooth_form=generated"]].concat());
    assert_eq!(generated["tooth_form"], "generated");
    let pe_mean = |v: &serde_json::Value| v["potential_energy"]["mean_n_per_m"].as_f64().unwrap();
    assert!(
        pe_mean(&generated) > pe_mean(&classic) * 1.01,
        "{} vs {}",
        pe_mean(&generated),
        pe_mean(&classic)
    );
    // A case that does not name the form gets the generated one.
    let text = paper_text().replace("tooth_form = \"classic\"", "");
    let (_dir, path) = temp_case(&text);
    let v: serde_json::Value =
        serde_json::from_str(&ok(&["stiffness", path.to_str().unwrap(), "--json"])).unwrap();
    assert_eq!(v["tooth_form"], "generated");
    let e = fails(&["stiffness", "examples/paper.toml", "--set", "stiffness.tooth_form=trochoid"]);
    assert!(e.contains("unknown variant `trochoid`") && e.contains("`generated` or `classic`"), "{e}");
    // The tooth plot, with the crack of a root-crack case.
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("tooth.png");
    let cracked = std::fs::read_to_string(root().join("examples/paper-crack-35.toml"))
        .unwrap()
        .replace("kind = \"stiffness_reduction\"", "kind = \"root_crack\"")
        .replace("fraction = 0.35", "depth_mm = 1.5 #");
    let (_cdir, cpath) = temp_case(&cracked);
    let out = geardyn(&[
        "stiffness",
        cpath.to_str().unwrap(),
        "--set",
        "stiffness.model=potential_energy",
        "--tooth-plot",
        png.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
}
