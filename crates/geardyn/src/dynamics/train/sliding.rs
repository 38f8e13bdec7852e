//! Flank friction with the exact sign in a train (SPEC §4, [`crate::dynamics::sliding`]): each
//! mesh's pairs slip forward or backward (λ = ±1) or stick (Filippov: λ = A/B keeps v_s = 0),
//! and the end of each state is a state event located on the dense output, as for the pair.
//! The friction of a pair acts on the two coordinates of its mesh only, so a sticking pair's
//! A and B take those coordinates' accelerations and inertias (1/J; 0 for a coordinate whose
//! speed the drive prescribes).

use crate::mesh::MAX_PAIRS;

use super::super::mode::Sliding;
use super::super::sliding::{sliding_margin, SlidingRate};
use super::rhs::MeshForces;
use super::{TrainMode, TrainModel, MAX_TRAIN_MESHES};

impl TrainModel {
    /// 1/J of a coordinate as the friction of a pair sees it (0 when the drive holds its speed).
    fn friction_compliance(&self, c: usize) -> f64 {
        if self.drive.prescribed_speed().is_some() && c == self.drive_coordinate {
            0.0
        } else {
            self.inverse_inertia[c]
        }
    }

    /// dv_s/dt = A − λ B of pair j of mesh m, from the accelerations in `dy[n..2n]`.
    pub(crate) fn sliding_rate(
        &self,
        y: &[f64],
        dy: &[f64],
        f: &MeshForces,
        m: usize,
        j: usize,
    ) -> SlidingRate {
        let n = self.coordinate_count();
        let mesh = &self.meshes[m];
        let [a, b] = mesh.coordinates;
        let g = [self.friction_compliance(a), self.friction_compliance(b)];
        let rb1 = mesh.pair.mesh.kinematics.rb1;
        mesh.pair.element.sliding_rate(&f.pairs, j, rb1, [y[n + a], y[n + b]], [dy[n + a], dy[n + b]], g)
    }

    /// Gives each sticking pair of every mesh the λ = A/B that holds its v_s at zero, and the
    /// accelerations with it (`dy`, `meshes` hold the forces with λ = 0 for those pairs).
    #[cold]
    pub(crate) fn hold_sticking_pairs(
        &self,
        y: &[f64],
        mode: &TrainMode,
        dy: &mut [f64],
        meshes: &mut [MeshForces; MAX_TRAIN_MESHES],
    ) {
        let n = self.coordinate_count();
        for (m, mesh) in self.meshes.iter().enumerate() {
            if !meshes[m].pairs.sticking {
                continue;
            }
            for (j, p) in mode.meshes[m].pairs().iter().enumerate() {
                if p.sliding != Sliding::Stick {
                    continue;
                }
                let lambda = self.sliding_rate(y, dy, &meshes[m], m, j).stick_direction();
                let before = meshes[m].pairs.friction_torque;
                mesh.pair.element.hold(&mut meshes[m].pairs, j, lambda);
                let after = meshes[m].pairs.friction_torque;
                for (k, c) in mesh.coordinates.into_iter().enumerate() {
                    dy[n + c] += (after[k] - before[k]) * self.friction_compliance(c);
                }
            }
        }
    }

    /// The sliding margins of every tracked mesh's pairs at state y, m (∞ where not tracked).
    pub(crate) fn sliding_margins(
        &self,
        y: &[f64],
        mode: &TrainMode,
    ) -> [[f64; MAX_PAIRS]; MAX_TRAIN_MESHES] {
        let mut out = [[f64::INFINITY; MAX_PAIRS]; MAX_TRAIN_MESHES];
        if !self.tracks_sliding(mode) {
            return out;
        }
        let (dy, free) = self.free_accelerations(y, mode);
        for (m, mesh) in self.meshes.iter().enumerate() {
            let pair = &mesh.pair;
            let mm = &mode.meshes[m];
            if !pair.tracks_sliding(mm) {
                continue;
            }
            let rot = self.rotations(y, m);
            let theta = mm.segment.mesh_angle(rot[0]);
            let v_ref = pair.mesh.kinematics.rb1 * self.speed_ratio[mesh.coordinates[0]] * self.nominal_speed;
            let wn = pair.coefficients.natural_frequency;
            let separated = pair.element.has_separation();
            for (j, p) in mm.pairs().iter().enumerate() {
                if separated && !p.touching {
                    continue;
                }
                let stick = match p.sliding {
                    Sliding::Stick => self.sliding_rate(y, &dy, &free[m], m, j).stick_direction(),
                    _ => 0.0,
                };
                out[m][j] =
                    sliding_margin(p.sliding, pair.sliding_velocity(&rot, theta, p), stick, v_ref, wn);
            }
        }
        out
    }

    /// Whether any mesh tracks its pairs' sliding (exact-sign friction on the drive flanks).
    pub(crate) fn tracks_sliding(&self, mode: &TrainMode) -> bool {
        self.meshes.iter().zip(&mode.meshes).any(|(m, mm)| m.pair.tracks_sliding(mm))
    }

    /// The accelerations and mesh forces with every sticking pair's friction left out (λ = 0).
    fn free_accelerations(&self, y: &[f64], mode: &TrainMode) -> ([f64; 32], [MeshForces; MAX_TRAIN_MESHES]) {
        let n = self.coordinate_count();
        let mut dy = [0.0; 32];
        let mut meshes = [MeshForces::default(); MAX_TRAIN_MESHES];
        self.accelerations_with(y, mode, &mut dy[..2 * n], &mut meshes, false);
        (dy, meshes)
    }

    /// The mode after pair j of mesh m ended its sliding state at state y: from slipping, the
    /// state [`SlidingRate::after_zero`] gives (the other slip direction if rounding returns the
    /// same); from sticking, slip with λ = sgn A — as for the pair.
    pub(crate) fn after_sliding_event(&self, y: &[f64], mode: TrainMode, m: usize, j: usize) -> TrainMode {
        let mut free_mode = mode;
        free_mode.meshes[m].pairs[j].sliding = Sliding::Stick;
        let (dy, free) = self.free_accelerations(y, &free_mode);
        let rate = self.sliding_rate(y, &dy, &free[m], m, j);
        let next = rate.after_event(mode.meshes[m].pairs[j].sliding);
        let mut out = mode;
        out.meshes[m].pairs[j].sliding = next;
        out
    }
}
