//! The `stiffness` command's pipeline as one call: case → geometry → stiffness options → mesh
//! stiffness → report over a span, and k(θ1) sampled over that span (the CSV of
//! `geardyn stiffness --out`, the `curve` of Python's `geardyn.stiffness`).

use std::f64::consts::PI;

use geardyn::{Geometry, MeshStiffness, StiffnessOptions};

use crate::error::{CaseError, CaseResult};
use crate::load::LoadedCase;
use crate::stiffness_report::{default_revolutions, StiffnessReport, SAMPLES_PER_PERIOD};

/// A case's mesh stiffness and its report over `revolutions` pinion revolutions.
pub struct StiffnessStudy {
    /// The pair's geometry.
    pub geometry: Geometry,
    /// The stiffness options of the case (model, faults, scaling).
    pub options: StiffnessOptions,
    /// The mesh stiffness built from them.
    pub mesh: MeshStiffness,
    /// The span of the report and the curve, pinion revolutions.
    pub revolutions: f64,
    /// The report (`geardyn stiffness --json`).
    pub report: StiffnessReport,
}

/// k(θ1) over the span of a study, column by column.
#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessCurve {
    /// Pinion angle θ1, rad, from 0 to the span (both ends included).
    pub theta1_rad: Vec<f64>,
    /// Mesh stiffness Σ k_j, N/m.
    pub k_n_per_m: Vec<f64>,
    /// Tooth pairs in contact.
    pub pairs: Vec<f64>,
    /// Stiffness of the pair in each slot (0 while the slot is empty), N/m.
    pub k_slot_n_per_m: Vec<Vec<f64>>,
}

/// Builds the mesh stiffness of a case and its report over `revolutions` pinion revolutions
/// (default: one, or enough for one gear revolution when a gear tooth is faulty).
pub fn stiffness_study(loaded: &LoadedCase, revolutions: Option<f64>) -> CaseResult<StiffnessStudy> {
    let geometry = crate::build_geometry(loaded)?;
    let options = loaded.case.stiffness_options(loaded, &geometry)?;
    let mesh = MeshStiffness::build(&geometry, &options).map_err(|source| CaseError::Model {
        context: format!("the mesh stiffness of `{}`", loaded.path.display()),
        source,
    })?;
    let revolutions = match revolutions {
        Some(r) if !(r.is_finite() && r > 0.0 && r <= 1000.0) => {
            return Err(CaseError::Usage(format!(
                "--revolutions {r}: must be a number of pinion revolutions greater than 0 and at most 1000"
            )))
        }
        Some(r) => r,
        None => default_revolutions(&geometry, &options.faults),
    };
    let report = StiffnessReport::new(&geometry, &mesh, &options.faults, revolutions, options.mean.is_some());
    Ok(StiffnessStudy { geometry, options, mesh, revolutions, report })
}

impl StiffnessStudy {
    /// k(θ1) at [`SAMPLES_PER_PERIOD`] points per mesh period over the span.
    pub fn curve(&self) -> StiffnessCurve {
        let kin = self.mesh.kinematics;
        let n = ((self.revolutions * f64::from(kin.teeth[0])).round() as usize).max(1) * SAMPLES_PER_PERIOD;
        let span = self.revolutions * 2.0 * PI;
        let mut curve = StiffnessCurve {
            theta1_rad: Vec::with_capacity(n + 1),
            k_n_per_m: Vec::with_capacity(n + 1),
            pairs: Vec::with_capacity(n + 1),
            k_slot_n_per_m: vec![Vec::with_capacity(n + 1); kin.slots],
        };
        for i in 0..=n {
            let theta = i as f64 / n as f64 * span;
            let c = self.mesh.contacts(theta);
            let mut slots = vec![0.0; kin.slots];
            for contact in c.as_slice() {
                slots[contact.pair.slot] = contact.k;
            }
            curve.theta1_rad.push(theta);
            curve.k_n_per_m.push(c.total());
            curve.pairs.push(c.len as f64);
            for (column, k) in curve.k_slot_n_per_m.iter_mut().zip(slots) {
                column.push(k);
            }
        }
        curve
    }
}

impl StiffnessCurve {
    /// The columns with their names: `theta1_rad`, `k_n_per_m`, `pairs`, `k_slot{i}_n_per_m`.
    pub fn columns(&self) -> Vec<(String, &[f64])> {
        let mut c: Vec<(String, &[f64])> = vec![
            ("theta1_rad".into(), &self.theta1_rad),
            ("k_n_per_m".into(), &self.k_n_per_m),
            ("pairs".into(), &self.pairs),
        ];
        for (i, k) in self.k_slot_n_per_m.iter().enumerate() {
            c.push((format!("k_slot{i}_n_per_m"), k));
        }
        c
    }
}
