//! `geardyn friction CASE [--plot FILE.png|svg] [--out curve.csv] [--json]`: the quasi-static
//! engagement of the seed's Fig. 3–4 — constant nominal speed and torque, the load shared by
//! stiffness, and per pair N, v_s, μ, friction force and the friction torques on pinion (arm s)
//! and gear (arm L − s) — over one engagement of a pair (A → E) and over a few mesh periods.
//! The mean loss is integrated exactly and compared with the Niemann/ISO loss factor H_V.

use std::fmt::Write as _;
use std::path::Path;

use geardyn::friction::loss::{mean_mesh_efficiency, tooth_loss_factor_of};
use geardyn::friction::quasi_static::MeshFriction;
use geardyn::friction::{FrictionModel, OperatingPoint, QuasiStatic};
use geardyn::geometry::mesh_period;
use geardyn::{Geometry, MeshStiffness};
use serde::Serialize;

use crate::error::{CliError, CliResult};
use crate::output::{print_stdout, write_atomic};
use crate::plot::{self, Band, Figure, Marker, Panel, Series};
use crate::report::Table;
use geardyn_case::friction::{friction_model, operating_point, smoothing};
use geardyn_case::load::load_case;
use geardyn_case::schema::{Case, StiffnessModelName};

/// Samples per mesh period of the written curve.
const SAMPLES_PER_PERIOD: usize = 1000;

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
    let loaded = load_case(path, overrides)?;
    let case = &loaded.case;
    let geometry = geardyn_case::build_geometry(&loaded)?;
    let stiffness = case.stiffness_options(&loaded, &geometry)?;
    let mesh = MeshStiffness::build(&geometry, &stiffness).map_err(|source| CliError::Model {
        context: "the [stiffness] of the case cannot be built".into(),
        source,
    })?;
    let operating = operating_point(case)?;
    let model = friction_model(case, &geometry)?;
    let v_eps = smoothing(case)?;
    let qs = QuasiStatic::new(&geometry, &mesh, &model, v_eps, operating)
        .map_err(|source| CliError::Model { context: "the quasi-static engagement".into(), source })?;
    let curve = Curve::sample(&qs, &geometry);
    let report = FrictionReport::new(&qs, &curve, &geometry, &model, &operating, v_eps, case);
    if let Some(out) = outputs.out {
        write_atomic(out, curve.csv(operating.pinion_speed).as_bytes())?;
    }
    if let Some(file) = outputs.plot {
        plot::save(&curve.figure(&geometry, &report), file)?;
    }
    if outputs.json {
        let text = serde_json::to_string_pretty(&report).expect("a report of finite numbers serialises");
        print_stdout(&format!("{text}\n"));
    } else {
        print_stdout(&format!("geardyn friction — {}\n\n{}", path.display(), report.to_text()));
    }
    Ok(())
}

/// The sampled curve: θ1 ∈ [0, n φ_p) with n ≥ 3 mesh periods, so engagement 0 (which enters
/// at θ1 = 0, s = s_A) is followed from A to E and the mesh over several periods.
struct Curve {
    samples: Vec<MeshFriction>,
    periods: usize,
    slots: usize,
    angular_pitch: f64,
}

impl Curve {
    fn sample(qs: &QuasiStatic<'_>, geometry: &Geometry) -> Curve {
        let phi = 2.0 * std::f64::consts::PI / f64::from(geometry.pair.pinion.teeth);
        let periods = (geometry.contact_ratio.ceil() as usize + 1).max(3);
        let n = periods * SAMPLES_PER_PERIOD;
        let samples = (0..=n).map(|i| qs.at(i as f64 / SAMPLES_PER_PERIOD as f64 * phi)).collect();
        let slots = (geometry.contact_ratio.ceil() as usize).clamp(1, geardyn::mesh::MAX_PAIRS);
        Curve { samples, periods, slots, angular_pitch: phi }
    }

    /// The samples of engagement 0 (the tracked pair), with their state.
    fn tracked(&self) -> impl Iterator<Item = (&MeshFriction, &geardyn::friction::PairFriction)> {
        self.samples.iter().filter_map(|m| m.engagement(0).map(|p| (m, &p.friction)))
    }

    /// CSV: one row per sample; per slot s, N, v_s, μ, friction force (empty when the slot is
    /// not in contact); total friction torques and power.
    fn csv(&self, omega1: f64) -> String {
        let mut out = String::from("theta1_rad,t_s,pairs");
        for k in 0..self.slots {
            let _ = write!(
                out,
                ",s_slot{k}_m,normal_force_slot{k}_n,sliding_velocity_slot{k}_m_s,mu_slot{k},friction_force_slot{k}_n"
            );
        }
        out.push_str(",friction_torque_pinion_nm,friction_torque_gear_nm,friction_power_w\n");
        for m in &self.samples {
            let _ = write!(out, "{:.9e},{:.9e},{}", m.theta1, m.theta1 / omega1, m.len);
            for k in 0..self.slots {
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

    /// Intervals of θ1 (in the sampled range) with more pairs in contact than the minimum.
    fn multi_contact_intervals(&self) -> Vec<(f64, f64)> {
        let min = self.samples.iter().map(|m| m.len).min().unwrap_or(1);
        let mut out = Vec::new();
        let mut start = None;
        for m in &self.samples {
            match (m.len > min, start) {
                (true, None) => start = Some(m.theta1),
                (false, Some(a)) => {
                    out.push((a, m.theta1));
                    start = None;
                }
                _ => {}
            }
        }
        if let (Some(a), Some(last)) = (start, self.samples.last()) {
            out.push((a, last.theta1));
        }
        out
    }

    fn figure(&self, geometry: &Geometry, report: &FrictionReport) -> Figure {
        let p = &geometry.path;
        let mm = |s: f64| s * 1e3;
        let tracked: Vec<_> = self.tracked().collect();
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
        let pick =
            |g: fn(&geardyn::friction::PairFriction) -> f64| tracked.iter().map(|(_, f)| g(f)).collect();
        let deg = 180.0 / std::f64::consts::PI;
        let theta: Vec<f64> = self.samples.iter().map(|m| m.theta1 * deg).collect();
        let mesh_series = |label: &str, color, i: usize| Series {
            label: label.into(),
            x: theta.clone(),
            y: self.samples.iter().map(|m| m.torque[i]).collect(),
            color,
            stems: false,
        };
        let pitch_offset = (p.s_p - p.s_a) / geometry.base_radius[0];
        let mesh_markers: Vec<Marker> = (0..=self.periods)
            .map(|k| (k as f64 * self.angular_pitch + pitch_offset) * deg)
            .filter(|x| *x <= theta.last().copied().unwrap_or(0.0))
            .map(|x| Marker { x, label: " P".into(), color: 7 })
            .collect();
        let mesh_bands = self
            .multi_contact_intervals()
            .into_iter()
            .map(|(a, b)| Band { x: (a * deg, b * deg), color: 2, label: "double contact".into() })
            .collect();
        Figure {
            title: format!(
                "Flank friction over one engagement — {}, mean μ = {:.3}, {:.0} rpm, {:.0} N m; efficiency {:.2} %",
                report.model,
                report.mean_coefficient,
                report.pinion_speed_rpm,
                report.pinion_torque_nm,
                100.0 * report.efficiency
            ),
            panels: vec![
                along(
                    "force on the pair (N)",
                    vec![
                        series("normal force N", 0, pick(|f| f.contact.normal_force)),
                        series("friction force μλN", 1, pick(|f| f.friction_force)),
                    ],
                ),
                along("sliding velocity v_s (m/s)", vec![series("v_s = ω₁s − ω₂(L − s)", 0, pick(|f| f.sliding_velocity))]),
                along("friction coefficient μ", vec![series(&format!("μ ({})", report.model), 4, pick(|f| f.coefficient))]),
                along(
                    "friction torque of the pair (N m)",
                    vec![
                        series("on the pinion, −μλN s", 0, pick(|f| f.torque[0])),
                        series("on the gear, +μλN (L − s)", 1, pick(|f| f.torque[1])),
                    ],
                ),
                {
                    // With a constant μ both torques are −μ F p_b/2 in double contact: say why
                    // only one line shows there.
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
                        bands: mesh_bands,
                        markers: mesh_markers,
                        x_range: None,
                    }
                },
            ],
            size: Some((1200, 60 + 5 * 330)),
        }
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

/// Minimum and maximum of a series.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Range {
    fn of(values: impl Iterator<Item = f64>) -> Range {
        values.fold(Range { min: f64::INFINITY, max: f64::NEG_INFINITY }, |r, v| Range {
            min: r.min.min(v),
            max: r.max.max(v),
        })
    }
}

/// The JSON of `geardyn friction --json`.
#[derive(Debug, Clone, Serialize)]
pub struct FrictionReport {
    /// Friction model name.
    pub model: &'static str,
    /// Stiffness model the load shares come from.
    pub stiffness_model: &'static str,
    /// v_ε of the smoothed direction, m/s (null: exact sign).
    pub smoothing_velocity_m_s: Option<f64>,
    /// Nominal pinion speed, rpm.
    pub pinion_speed_rpm: f64,
    /// Nominal drive torque, N m.
    pub pinion_torque_nm: f64,
    /// T1 ω1, W.
    pub input_power_w: f64,
    /// Mesh period, s.
    pub mesh_period_s: f64,
    /// Line of action L, m.
    pub line_of_action_m: f64,
    /// Path of contact s_A, s_B, s_P, s_D, s_E, m from T1.
    pub path_m: [f64; 5],
    /// μ over the tracked engagement (A → E).
    pub mu: Range,
    /// Time mean of μ over the tracked engagement.
    pub mean_coefficient: f64,
    /// v_s over the tracked engagement, m/s (negative before the pitch point).
    pub sliding_velocity_m_s: Range,
    /// N of the tracked pair, N.
    pub normal_force_n: Range,
    /// Friction torque of the tracked pair on the pinion, N m.
    pub pair_friction_torque_pinion_nm: Range,
    /// Friction torque of the tracked pair on the gear, N m.
    pub pair_friction_torque_gear_nm: Range,
    /// Mesh friction torque on the pinion over the sampled periods, N m.
    pub friction_torque_pinion_nm: Range,
    /// Mesh friction torque on the gear, N m.
    pub friction_torque_gear_nm: Range,
    /// Mean friction power loss over a mesh period (exact piecewise integration), W.
    pub mean_power_loss_w: f64,
    /// Mean loss / input power.
    pub loss_fraction: f64,
    /// 1 − loss fraction (flank friction only).
    pub efficiency: f64,
    /// Niemann/ISO tooth loss factor H_V (null where its formula does not hold).
    pub loss_factor_hv: Option<f64>,
    /// The independent estimate 1 − μ̄ H_V.
    pub efficiency_hv: Option<f64>,
}

impl FrictionReport {
    fn new(
        qs: &QuasiStatic<'_>,
        curve: &Curve,
        geometry: &Geometry,
        model: &FrictionModel,
        operating: &OperatingPoint,
        smoothing: Option<f64>,
        case: &Case,
    ) -> FrictionReport {
        let tracked: Vec<_> = curve.tracked().map(|(_, f)| *f).collect();
        let mean_coefficient =
            tracked.iter().map(|f| f.coefficient).sum::<f64>() / tracked.len().max(1) as f64;
        let mean_power_loss_w = qs.mean_power_loss();
        let input = qs.input_power();
        let hv = tooth_loss_factor_of(geometry);
        let p = &geometry.path;
        let mesh_range = |i: usize| Range::of(curve.samples.iter().map(|m| m.torque[i]));
        FrictionReport {
            model: model.name(),
            stiffness_model: match case.stiffness.model {
                StiffnessModelName::Constant => "constant",
                StiffnessModelName::Rectangular => "rectangular",
                StiffnessModelName::PotentialEnergy => "potential_energy",
                StiffnessModelName::Iso6336 => "iso6336",
                StiffnessModelName::Table => "table",
            },
            smoothing_velocity_m_s: smoothing,
            pinion_speed_rpm: operating.pinion_speed * 30.0 / std::f64::consts::PI,
            pinion_torque_nm: operating.pinion_torque,
            input_power_w: input,
            mesh_period_s: mesh_period(geometry.pair.pinion.teeth, operating.pinion_speed),
            line_of_action_m: geometry.line_of_action,
            path_m: [p.s_a, p.s_b, p.s_p, p.s_d, p.s_e],
            mu: Range::of(tracked.iter().map(|f| f.coefficient)),
            mean_coefficient,
            sliding_velocity_m_s: Range::of(tracked.iter().map(|f| f.sliding_velocity)),
            normal_force_n: Range::of(tracked.iter().map(|f| f.contact.normal_force)),
            pair_friction_torque_pinion_nm: Range::of(tracked.iter().map(|f| f.torque[0])),
            pair_friction_torque_gear_nm: Range::of(tracked.iter().map(|f| f.torque[1])),
            friction_torque_pinion_nm: mesh_range(0),
            friction_torque_gear_nm: mesh_range(1),
            mean_power_loss_w,
            loss_fraction: mean_power_loss_w / input,
            efficiency: 1.0 - mean_power_loss_w / input,
            loss_factor_hv: hv,
            efficiency_hv: hv.map(|h| mean_mesh_efficiency(mean_coefficient, h)),
        }
    }

    fn to_text(&self) -> String {
        let mut t = Table::default();
        t.header("", "min", "max");
        t.pair_row("friction coefficient μ", "", [self.mu.min, self.mu.max], 4);
        t.pair_row(
            "sliding velocity v_s",
            "m/s",
            [self.sliding_velocity_m_s.min, self.sliding_velocity_m_s.max],
            4,
        );
        t.pair_row("pair normal force N", "N", [self.normal_force_n.min, self.normal_force_n.max], 2);
        let r = |r: Range| [r.min, r.max];
        t.pair_row("pair friction torque pinion", "N m", r(self.pair_friction_torque_pinion_nm), 4);
        t.pair_row("pair friction torque gear", "N m", r(self.pair_friction_torque_gear_nm), 4);
        t.pair_row("mesh friction torque pinion", "N m", r(self.friction_torque_pinion_nm), 4);
        t.pair_row("mesh friction torque gear", "N m", r(self.friction_torque_gear_nm), 4);
        t.blank();
        t.row("mean coefficient μ_m", "", self.mean_coefficient, 4);
        t.row("input power", "W", self.input_power_w, 2);
        t.row("mean friction power loss", "W", self.mean_power_loss_w, 4);
        t.row("mesh efficiency", "%", 100.0 * self.efficiency, 4);
        if let (Some(hv), Some(e)) = (self.loss_factor_hv, self.efficiency_hv) {
            t.row("loss factor H_V", "", hv, 5);
            t.row("efficiency 1 − μ_m H_V", "%", 100.0 * e, 4);
        }
        let mut out = t.finish();
        let _ = writeln!(
            out,
            "\nmodel {}, load shares from the {} stiffness (healthy teeth), {}",
            self.model,
            self.stiffness_model,
            match self.smoothing_velocity_m_s {
                Some(v) => format!("direction tanh(v_s / {v} m/s)"),
                None => "direction sgn(v_s): reverses exactly at the pitch point".into(),
            }
        );
        out
    }
}
