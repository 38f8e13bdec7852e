//! The flank friction of a case over one engagement at constant speed and torque (the seed's
//! Fig. 3–4): the quasi-static load sharing, N, v_s, μ, friction force and torques per pair
//! (`geardyn friction`), and the report of `geardyn friction --json`: ranges over the tracked
//! engagement, mean loss against the loss factor H_V.

use geardyn::friction::loss::{mean_mesh_efficiency, tooth_loss_factor_of};
use geardyn::friction::quasi_static::MeshFriction;
use geardyn::friction::{FrictionModel, OperatingPoint, QuasiStatic};
use geardyn::geometry::mesh_period;
use geardyn::{Geometry, MeshStiffness};
use serde::Serialize;

use crate::error::{CaseError, CaseResult};
use crate::friction::{friction_model, operating_point, smoothing};
use crate::geometry::build_geometry;
use crate::load::LoadedCase;
use crate::schema::{Case, StiffnessModelName};

/// Samples per mesh period of the curve.
pub const SAMPLES_PER_PERIOD: usize = 1000;

/// The friction of a case: its geometry, the sampled curve and the report.
#[derive(Debug, Clone)]
pub struct FrictionAnalysis {
    /// The geometry.
    pub geometry: Geometry,
    /// The curve over several mesh periods.
    pub curve: FrictionCurve,
    /// The report (`geardyn friction --json`).
    pub report: FrictionReport,
    /// The operating point (nominal speed and torque).
    pub operating: OperatingPoint,
}

/// The friction curve and report of a case.
pub fn friction_analysis(loaded: &LoadedCase) -> CaseResult<FrictionAnalysis> {
    let case = &loaded.case;
    let geometry = build_geometry(loaded)?;
    let stiffness = case.stiffness_options(loaded, &geometry)?;
    let mesh = MeshStiffness::build(&geometry, &stiffness)
        .map_err(CaseError::model("the [stiffness] of the case cannot be built"))?;
    let operating = operating_point(case)?;
    let model = friction_model(case, &geometry)?;
    let v_eps = smoothing(case)?;
    let qs = QuasiStatic::new(&geometry, &mesh, &model, v_eps, operating)
        .map_err(CaseError::model("the quasi-static engagement"))?;
    let curve = FrictionCurve::sample(&qs, &geometry);
    let report = FrictionReport::new(&qs, &curve, &geometry, &model, &operating, v_eps, case);
    Ok(FrictionAnalysis { geometry, curve, report, operating })
}

/// The sampled curve: θ1 ∈ [0, n φ_p) with n ≥ 3 mesh periods, so engagement 0 (which enters
/// at θ1 = 0, s = s_A) is followed from A to E and the mesh over several periods.
#[derive(Debug, Clone)]
pub struct FrictionCurve {
    /// The mesh at each sample.
    pub samples: Vec<MeshFriction>,
    /// Mesh periods sampled.
    pub periods: usize,
    /// Pair slots.
    pub slots: usize,
    /// Angular pitch φ_p, rad.
    pub angular_pitch: f64,
}

impl FrictionCurve {
    /// Samples the engagement.
    pub fn sample(qs: &QuasiStatic<'_>, geometry: &Geometry) -> FrictionCurve {
        let phi = 2.0 * std::f64::consts::PI / f64::from(geometry.pair.pinion.teeth);
        let periods = (geometry.contact_ratio.ceil() as usize + 1).max(3);
        let n = periods * SAMPLES_PER_PERIOD;
        let samples = (0..=n).map(|i| qs.at(i as f64 / SAMPLES_PER_PERIOD as f64 * phi)).collect();
        let slots = (geometry.contact_ratio.ceil() as usize).clamp(1, geardyn::mesh::MAX_PAIRS);
        FrictionCurve { samples, periods, slots, angular_pitch: phi }
    }

    /// The samples of engagement 0 (the tracked pair), with their state.
    pub fn tracked(&self) -> impl Iterator<Item = (&MeshFriction, &geardyn::friction::PairFriction)> {
        self.samples.iter().filter_map(|m| m.engagement(0).map(|p| (m, &p.friction)))
    }

    /// Intervals of θ1 (in the sampled range) with more pairs in contact than the minimum.
    pub fn multi_contact_intervals(&self) -> Vec<(f64, f64)> {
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
    /// The range of some values.
    pub fn of(values: impl Iterator<Item = f64>) -> Range {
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
    /// The report of a sampled engagement.
    pub fn new(
        qs: &QuasiStatic<'_>,
        curve: &FrictionCurve,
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
}
