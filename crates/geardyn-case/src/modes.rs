//! `geardyn modes` (SPEC §5.2): the natural frequencies, mode shapes and mesh strain energy
//! fractions of a case's linear model, from the library's [`CoupledModel::modes`]; a torsional
//! case is the bare assembly (its one mode is √(k̄/m_e)).

use geardyn::dynamics::{CoupledModel, CoupledOptions, ModeStiffness, Modes};
use serde::Serialize;

use crate::error::{CaseError, CaseResult};
use crate::load::LoadedCase;
use crate::pipeline::prepare;
use crate::schema::{invalid, ModelKindName};

/// The JSON of `geardyn modes --json`: the modes and what they were computed for.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// `torsional` or `lateral_torsional`.
    pub model: &'static str,
    /// Whether a drive line is part of the model.
    pub driveline: bool,
    /// The pinion angle of `--angle-deg`, degrees (absent: the mean mesh stiffness).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angle_deg: Option<f64>,
    /// Mesh frequency at the case's speed, Hz (for the interference diagram).
    pub mesh_frequency_hz: f64,
    /// Pinion speed of the case, rpm.
    pub pinion_speed_rpm: f64,
    /// Pinion teeth z1 (mesh frequency = z1 n1).
    pub pinion_teeth: u32,
    /// The modes.
    #[serde(flatten)]
    pub modes: Modes,
}

/// The modes of a case with the mean mesh stiffness, or k(θ1) at `angle_deg` (degrees).
pub fn modes_report(loaded: &LoadedCase, angle_deg: Option<f64>) -> CaseResult<ModesReport> {
    let p = prepare(loaded)?;
    let coupled = match p.coupled {
        Some(c) => c,
        None => CoupledModel::new(&p.geometry, p.model.clone(), &CoupledOptions::default())
            .map_err(CaseError::model("the linear model"))?,
    };
    let at = match angle_deg {
        None => ModeStiffness::Mean,
        Some(a) if a.is_finite() => ModeStiffness::Angle(a.to_radians()),
        Some(a) => {
            return Err(invalid("--angle-deg", a, "must be a finite angle", "e.g. --angle-deg 5").into())
        }
    };
    let modes = coupled.modes(at).map_err(CaseError::model("the modes"))?;
    let speed = p.model.nominal_speed;
    let z1 = p.geometry.pair.pinion.teeth;
    Ok(ModesReport {
        model: match loaded.case.model.kind {
            ModelKindName::Torsional => "torsional",
            ModelKindName::LateralTorsional => "lateral_torsional",
        },
        driveline: coupled.layout.driveline.is_some(),
        angle_deg,
        mesh_frequency_hz: geardyn::geometry::mesh_frequency(z1, speed),
        pinion_speed_rpm: speed * 30.0 / std::f64::consts::PI,
        pinion_teeth: z1,
        modes,
    })
}
