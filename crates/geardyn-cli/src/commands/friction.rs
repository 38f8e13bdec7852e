//! `geardyn friction CASE [--plot FILE.png|svg] [--out curve.csv] [--json]`: the quasi-static
//! engagement of the seed's Fig. 3–4 — constant nominal speed and torque, the load shared by
//! stiffness, and per pair N, v_s, μ, friction force and the friction torques on pinion (arm s)
//! and gear (arm L − s) — over one engagement of a pair (A → E) and over a few mesh periods.
//! The mean loss is integrated exactly and compared with the Niemann/ISO loss factor H_V.

use std::fmt::Write as _;
use std::path::Path;

use geardyn::Geometry;
use geardyn_case::friction_report::{
    friction_analysis, FrictionAnalysis, FrictionCurve, FrictionReport, Range,
};

use crate::error::CliResult;
use crate::output::{print_stdout, write_atomic, wrote};
use crate::plot::{self, Band, Figure, Marker, Panel, Series};
use crate::report::Table;

/// What `--plot`, `--out` and `--json` ask for.
pub struct Outputs<'a> {
    /// Plot file (.png or .svg).
    pub plot: Option<&'a Path>,
    /// CSV file of the curve.
    pub out: Option<&'a Path>,
    /// Print JSON instead of a table.
    pub json: bool,
}

/// Runs the command.
pub fn run(path: &Path, overrides: &[String], outputs: Outputs<'_>) -> CliResult<()> {
    let loaded = geardyn_case::load::load_case(path, overrides)?;
    if loaded.case.is_train() {
        return train(path, &loaded, &outputs);
    }
    let FrictionAnalysis { geometry, curve, report, operating } = friction_analysis(&loaded)?;
    if let Some(out) = outputs.out {
        write_atomic(out, csv(&curve, operating.pinion_speed).as_bytes())?;
    }
    if let Some(file) = outputs.plot {
        plot::save(&figure(&curve, &geometry, &report), file)?;
    }
    if outputs.json {
        let text = serde_json::to_string_pretty(&report).expect("a report of finite numbers serialises");
        print_stdout(&format!("{text}\n"));
    } else {
        let files = wrote(&[outputs.out, outputs.plot]);
        print_stdout(&format!("geardyn friction — {}\n\n{}{files}", path.display(), to_text(&report)));
    }
    Ok(())
}

/// CSV: one row per sample; per slot s, N, v_s, μ, friction force (empty when the slot is
/// not in contact); total friction torques and power.
fn csv(curve: &FrictionCurve, omega1: f64) -> String {
    let mut out = String::from("theta1_rad,t_s,pairs");
    for k in 0..curve.slots {
        let _ = write!(
                out,
                ",s_slot{k}_m,normal_force_slot{k}_n,sliding_velocity_slot{k}_m_s,mu_slot{k},friction_force_slot{k}_n"
            );
    }
    out.push_str(",friction_torque_pinion_nm,friction_torque_gear_nm,friction_power_w\n");
    for m in &curve.samples {
        let _ = write!(out, "{:.9e},{:.9e},{}", m.theta1, m.theta1 / omega1, m.len);
        for k in 0..curve.slots {
            match m.as_slice().iter().find(|p| p.slot == k) {
                Some(p) => {
                    let f = &p.friction;
                    let _ = write!(
                        out,
                        ",{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}",
                        f.contact.s,
                        f.contact.normal_force,
                        f.sliding_velocity,
                        f.coefficient,
                        f.friction_force
                    );
                }
                None => out.push_str(",,,,,"),
            }
        }
        let _ = writeln!(out, ",{:.9e},{:.9e},{:.9e}", m.torque[0], m.torque[1], m.power_loss);
    }
    out
}

/// The plot of the engagement: four panels along the path of contact for the tracked pair,
/// and the mesh friction torques over several mesh periods.
fn figure(curve: &FrictionCurve, geometry: &Geometry, report: &FrictionReport) -> Figure {
    let mut panels = engagement_panels(curve, geometry, report);
    panels.push(mesh_torque_panel(curve, geometry, report));
    Figure {
        title: format!(
            "Flank friction over one engagement — {}, mean μ = {:.3}, {:.0} rpm, {:.0} N m; efficiency {:.2} %",
            report.model,
            report.mean_coefficient,
            report.pinion_speed_rpm,
            report.pinion_torque_nm,
            100.0 * report.efficiency
        ),
        panels,
        size: Some((1200, 60 + 5 * 330)),
    }
}

/// Force, sliding velocity, μ and the pair's friction torques against s, the tracked pair from
/// A to E, double contact shaded, A B P D E marked.
fn engagement_panels(curve: &FrictionCurve, geometry: &Geometry, report: &FrictionReport) -> Vec<Panel> {
    let p = &geometry.path;
    let mm = |s: f64| s * 1e3;
    let tracked: Vec<_> = curve.tracked().collect();
    let s: Vec<f64> = tracked.iter().map(|(_, f)| mm(f.contact.s)).collect();
    let series = |label: &str, color, y: Vec<f64>| Series {
        label: label.into(),
        x: s.clone(),
        y,
        color,
        stems: false,
    };
    let double: Vec<Band> = [(p.s_a, p.s_b.max(p.s_a)), (p.s_d.min(p.s_e), p.s_e)]
        .iter()
        .filter(|(a, b)| b > a)
        .map(|&(a, b)| Band { x: (mm(a), mm(b)), color: 2, label: "double contact".into() })
        .collect();
    let points = [("A", p.s_a), ("B", p.s_b), ("P pitch point", p.s_p), ("D", p.s_d), ("E", p.s_e)];
    let markers: Vec<Marker> =
        points.iter().map(|&(l, x)| Marker { x: mm(x), label: format!(" {l}"), color: 7 }).collect();
    let along = |y_label: &str, series: Vec<Series>| Panel {
        x_label: "contact position on the line of action s (mm from T1)".into(),
        y_label: y_label.into(),
        y_range: headroom(&series),
        legend: Default::default(),
        series,
        bands: double.clone(),
        markers: markers.clone(),
        x_range: Some((mm(p.s_a), mm(p.s_e))),
    };
    let pick = |g: fn(&geardyn::friction::PairFriction) -> f64| tracked.iter().map(|(_, f)| g(f)).collect();
    vec![
        along(
            "force on the pair (N)",
            vec![
                series("normal force N", 0, pick(|f| f.contact.normal_force)),
                series("friction force μλN", 1, pick(|f| f.friction_force)),
            ],
        ),
        along(
            "sliding velocity v_s (m/s)",
            vec![series("v_s = ω₁s − ω₂(L − s)", 0, pick(|f| f.sliding_velocity))],
        ),
        along(
            "friction coefficient μ",
            vec![series(&format!("μ ({})", report.model), 4, pick(|f| f.coefficient))],
        ),
        along(
            "friction torque of the pair (N m)",
            vec![
                series("on the pinion, −μλN s", 0, pick(|f| f.torque[0])),
                series("on the gear, +μλN (L − s)", 1, pick(|f| f.torque[1])),
            ],
        ),
    ]
}

/// The mesh friction torques on both wheels against the pinion angle over the sampled periods,
/// multi-contact shaded, the pitch-point passages marked.
fn mesh_torque_panel(curve: &FrictionCurve, geometry: &Geometry, report: &FrictionReport) -> Panel {
    let p = &geometry.path;
    let deg = 180.0 / std::f64::consts::PI;
    let theta: Vec<f64> = curve.samples.iter().map(|m| m.theta1 * deg).collect();
    let mesh_series = |label: &str, color, i: usize| Series {
        label: label.into(),
        x: theta.clone(),
        y: curve.samples.iter().map(|m| m.torque[i]).collect(),
        color,
        stems: false,
    };
    let pitch_offset = (p.s_p - p.s_a) / geometry.base_radius[0];
    let markers: Vec<Marker> = (0..=curve.periods)
        .map(|k| (k as f64 * curve.angular_pitch + pitch_offset) * deg)
        .filter(|x| *x <= theta.last().copied().unwrap_or(0.0))
        .map(|x| Marker { x, label: " P".into(), color: 7 })
        .collect();
    let bands = curve
        .multi_contact_intervals()
        .into_iter()
        .map(|(a, b)| Band { x: (a * deg, b * deg), color: 2, label: "double contact".into() })
        .collect();
    // With a constant μ both torques are −μ F p_b/2 in double contact: say why only one line
    // shows there.
    let gear = if matches!(report.model, "coulomb" | "iso_tr_14179") {
        "on the gear (= the pinion's in double contact)"
    } else {
        "on the gear"
    };
    let series = vec![mesh_series("on the pinion", 0, 0), mesh_series(gear, 1, 1)];
    Panel {
        x_label: "pinion angle θ₁ (deg; the tracked pair enters at 0)".into(),
        y_label: "mesh friction torque (N m)".into(),
        y_range: headroom(&series),
        legend: Default::default(),
        series,
        bands,
        markers,
        x_range: None,
    }
}

/// A y range with room above the data for the legend (upper right) and the marker labels.
fn headroom(series: &[Series]) -> Option<(f64, f64)> {
    let r = Range::of(series.iter().flat_map(|s| s.y.iter().copied()).filter(|v| v.is_finite()));
    if !(r.max >= r.min) {
        return None;
    }
    let span = if r.max > r.min { r.max - r.min } else { r.max.abs().max(1.0) };
    Some((r.min - 0.08 * span, r.max + 0.45 * span))
}

/// The report as a readable table.
fn to_text(r: &FrictionReport) -> String {
    let mut t = Table::default();
    t.header("", "min", "max");
    t.pair_row("friction coefficient μ", "", [r.mu.min, r.mu.max], 4);
    t.pair_row("sliding velocity v_s", "m/s", [r.sliding_velocity_m_s.min, r.sliding_velocity_m_s.max], 4);
    t.pair_row("pair normal force N", "N", [r.normal_force_n.min, r.normal_force_n.max], 2);
    let range = |r: Range| [r.min, r.max];
    t.pair_row("pair friction torque pinion", "N m", range(r.pair_friction_torque_pinion_nm), 4);
    t.pair_row("pair friction torque gear", "N m", range(r.pair_friction_torque_gear_nm), 4);
    t.pair_row("mesh friction torque pinion", "N m", range(r.friction_torque_pinion_nm), 4);
    t.pair_row("mesh friction torque gear", "N m", range(r.friction_torque_gear_nm), 4);
    t.blank();
    t.row("mean coefficient μ_m", "", r.mean_coefficient, 4);
    t.row("input power", "W", r.input_power_w, 2);
    t.row("mean friction power loss", "W", r.mean_power_loss_w, 4);
    t.row("mesh efficiency", "%", 100.0 * r.efficiency, 4);
    if let (Some(hv), Some(e)) = (r.loss_factor_hv, r.efficiency_hv) {
        t.row("loss factor H_V", "", hv, 5);
        t.row("efficiency 1 − μ_m H_V", "%", 100.0 * e, 4);
    }
    let mut out = t.finish();
    let _ = writeln!(
        out,
        "\nmodel {}, load shares from the {} stiffness (healthy teeth), {}",
        r.model,
        r.stiffness_model,
        match r.smoothing_velocity_m_s {
            Some(v) => format!("direction tanh(v_s / {v} m/s)"),
            None => "direction sgn(v_s): reverses exactly at the pitch point".into(),
        }
    );
    out
}

/// `friction` of a gear train: each mesh's report at its own speed and torque.
fn train(path: &Path, loaded: &geardyn_case::LoadedCase, outputs: &Outputs<'_>) -> CliResult<()> {
    if outputs.out.is_some() || outputs.plot.is_some() {
        return Err(crate::error::CliError::from(geardyn_case::CaseError::Usage(
            "--out and --plot write one mesh's engagement: for a gear train use --json, which reports every mesh".into(),
        )));
    }
    let reports = geardyn_case::train::per_mesh(loaded, |sub| Ok(friction_analysis(sub)?.report))?;
    let heading = format!("geardyn friction — {} (gear train)", path.display());
    crate::output::print_per_mesh(&heading, &reports, outputs.json, to_text);
    Ok(())
}
