//! The train's right-hand side and its events (see the module doc of [`super`]): each mesh's
//! pair forces at its own segment's angle, the flexible shafts, the drive and the load; the
//! earliest mesh event to land on; contact loss per mesh.

use crate::solver::{Context, EventSystem, Landing, Segment};

use super::super::contact::ContactMode;
use super::super::mesh_element::{MeshMotion, PairForces};
use super::super::mesh_states;
use super::super::mode::MeshMode;
use super::{TrainMode, TrainModel, MAX_TRAIN_MESHES};

/// The forces of one mesh at a state.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct MeshForces {
    pub(crate) pairs: PairForces,
    pub(crate) dte: f64,
    pub(crate) dte_rate: f64,
}

impl TrainModel {
    /// The forces of mesh m at state y in its mode (the angle clamped into its segment).
    #[inline(always)]
    pub(crate) fn mesh_forces(&self, y: &[f64], m: usize, mode: &MeshMode) -> MeshForces {
        let pair = &self.meshes[m].pair;
        let rot = self.rotations(y, m);
        let (dte, dte_rate) = pair.dte(&rot);
        let motion = MeshMotion {
            deflection: dte,
            deflection_rate: dte_rate,
            theta: mode.segment.mesh_angle(rot[0]),
            omega: [rot[2], rot[3]],
            gear_angle: rot[1],
        };
        MeshForces { pairs: pair.element.pair_forces(&pair.mesh, &motion, mode), dte, dte_rate }
    }

    /// The torque on each coordinate (first n entries of `torque`) from every element, the
    /// drive torque and the load torque (N m); the meshes' forces go to `meshes`.
    #[inline(always)]
    pub(crate) fn torques(
        &self,
        y: &[f64],
        mode: &TrainMode,
        torque: &mut [f64],
        meshes: &mut [MeshForces; MAX_TRAIN_MESHES],
    ) -> (f64, f64) {
        let n = self.coordinate_count();
        torque[..n].iter_mut().for_each(|t| *t = 0.0);
        for (m, mesh) in self.meshes.iter().enumerate() {
            let f = self.mesh_forces(y, m, &mode.meshes[m]);
            let [a, b] = mesh.coordinates;
            let [ra, rb] = mesh.pair.base_radius;
            let [tf1, tf2] = f.pairs.friction_torque;
            torque[a] += tf1 - ra * f.pairs.mesh_force;
            torque[b] += rb * f.pairs.mesh_force + tf2;
            meshes[m] = f;
        }
        for s in &self.shafts {
            let [i, j] = s.coordinates;
            let t = s.stiffness * (y[i] - y[j]) + s.damping * (y[n + i] - y[n + j]);
            torque[i] -= t;
            torque[j] += t;
        }
        let d = self.drive_coordinate;
        let drive = match &self.motor {
            Some((synchronous, slope, weights)) => {
                let omega_c: f64 = weights.iter().zip(&y[n..2 * n]).map(|(w, o)| w * o).sum();
                slope * (synchronous - omega_c)
            }
            None if self.drive.prescribed_speed().is_some() => -torque[d],
            None => {
                let phi = self.meshes[0].pair.mesh.kinematics.angular_pitch;
                self.drive.torque(y[d], y[n + d], phi, 0.0)
            }
        };
        torque[d] += drive;
        let l = self.load_coordinate;
        let load = self.load.torque(y[n + l]);
        torque[l] -= load;
        (drive, load)
    }

    /// The accelerations of every coordinate into `dy[n..2n]` (a prescribed drive speed holds
    /// its coordinate's at 0), sticking pairs held ([`Self::hold_sticking_pairs`]).
    #[inline(always)]
    pub(crate) fn accelerations(
        &self,
        y: &[f64],
        mode: &TrainMode,
        dy: &mut [f64],
        meshes: &mut [MeshForces; MAX_TRAIN_MESHES],
    ) -> (f64, f64) {
        self.accelerations_with(y, mode, dy, meshes, true)
    }

    /// [`Self::accelerations`]; with `hold` false a sticking pair carries no friction (λ = 0:
    /// the A of [`crate::dynamics::sliding`]).
    #[inline(always)]
    pub(crate) fn accelerations_with(
        &self,
        y: &[f64],
        mode: &TrainMode,
        dy: &mut [f64],
        meshes: &mut [MeshForces; MAX_TRAIN_MESHES],
        hold: bool,
    ) -> (f64, f64) {
        let n = self.coordinate_count();
        let (head, tail) = dy.split_at_mut(n);
        let torques = self.torques(y, mode, head, meshes);
        for i in 0..n {
            tail[i] = head[i] * self.inverse_inertia[i];
        }
        if self.drive.prescribed_speed().is_some() {
            tail[self.drive_coordinate] = 0.0;
        }
        head.copy_from_slice(&y[n..2 * n]);
        if hold && meshes[..self.meshes.len()].iter().any(|f| f.pairs.sticking) {
            self.hold_sticking_pairs(y, mode, dy, meshes);
        }
        torques
    }

    /// The mode of each mesh at state y, entering its segment (`previous`: the modes before).
    fn modes_at(&self, y: &[f64], previous: Option<&TrainMode>) -> TrainMode {
        let mut out = TrainMode { len: self.meshes.len(), meshes: [MeshMode::default(); MAX_TRAIN_MESHES] };
        for (m, mesh) in self.meshes.iter().enumerate() {
            let pair = &mesh.pair;
            let rot = self.rotations(y, m);
            let delta = pair.dte(&rot).0;
            let segment = EventSystem::<4>::segment(pair, rot[0]);
            let (contact, before) = match previous {
                Some(p) => (p.meshes[m].contact, Some(&p.meshes[m])),
                None => (ContactMode::of(delta, pair.backlash), None),
            };
            out.meshes[m] = pair.mode_in(&rot, delta, segment, contact, before);
        }
        out
    }
}

impl<const N: usize> EventSystem<N> for TrainModel {
    type Mode = TrainMode;

    #[inline]
    fn rhs(&self, _t: f64, y: &[f64; N], ctx: &Context<TrainMode>, dy: &mut [f64; N]) {
        let mut meshes = [MeshForces::default(); MAX_TRAIN_MESHES];
        let used = 2 * self.coordinate_count();
        self.accelerations(y, &ctx.mode, &mut dy[..used], &mut meshes);
        dy[used..].iter_mut().for_each(|v| *v = 0.0);
    }

    /// Not used (the train's events are per mesh, [`Self::landing`]): the drive's angle.
    fn mesh_angle(&self, _t: f64, y: &[f64; N]) -> f64 {
        y[self.drive_coordinate]
    }

    fn mesh_rate(&self, _t: f64, y: &[f64; N], dy: &[f64; N]) -> (f64, f64) {
        let n = self.coordinate_count();
        (y[n + self.drive_coordinate], dy[n + self.drive_coordinate])
    }

    /// The train keeps a segment per mesh in its mode: the solver's own is unbounded.
    fn segment(&self, _theta: f64) -> Segment {
        Segment::UNBOUNDED
    }

    fn landing_tolerance(&self) -> f64 {
        self.meshes.iter().map(|m| EventSystem::<4>::landing_tolerance(&m.pair)).fold(f64::INFINITY, f64::min)
    }

    /// The mesh whose next event comes first, by the linear time to it (θ_e − θ)/θ̇ (negative
    /// once passed, so an overshot event is the one landed on).
    fn landing(&self, _t: f64, y: &[f64; N], dy: &[f64; N], ctx: &Context<TrainMode>) -> Landing {
        let n = self.coordinate_count();
        let mut best: Option<(f64, Landing)> = None;
        for (m, mesh) in self.meshes.iter().enumerate() {
            let a = mesh.coordinates[0];
            let l = Landing {
                angle: y[a],
                end: ctx.mode.meshes[m].segment.end,
                rate: y[n + a],
                accel: dy[n + a],
                tolerance: EventSystem::<4>::landing_tolerance(&mesh.pair),
            };
            let time = (l.end - l.angle) / l.rate;
            if best.is_none_or(|(b, _)| time < b) {
                best = Some((time, l));
            }
        }
        best.map(|(_, l)| l).unwrap_or(Landing {
            angle: 0.0,
            end: f64::INFINITY,
            rate: 1.0,
            accel: 0.0,
            tolerance: 0.0,
        })
    }

    fn initial_mode(&self, _t: f64, y: &[f64; N]) -> TrainMode {
        self.modes_at(y, None)
    }

    fn enter_segment(&self, _t: f64, y: &[f64; N], _segment: &Segment, mode: TrainMode) -> TrainMode {
        self.modes_at(y, Some(&mode))
    }

    /// The smallest of every mesh's contact margin and, with the exact friction direction, of
    /// its pairs' sliding margins, m ([`crate::dynamics::mesh_states`]).
    fn mode_margin(&self, t: f64, y: &[f64; N], mode: TrainMode) -> f64 {
        mesh_states::mode_margin(self, t, y, &mode)
    }

    /// The state event that ended `mode` is the margin nearest zero: a pair's sliding (it slips
    /// the other way or sticks) or a mesh's contact (flanks part or meet).
    fn next_mode(&self, t: f64, y: &[f64; N], mode: TrainMode) -> TrainMode {
        mesh_states::next_mode(self, t, y, mode)
    }

    fn time_scale(&self) -> f64 {
        1.0 / self.top_frequency
    }

    /// The error in metres, as the pair's ([`TorsionalModel`]'s `error_norm`): the drive
    /// wheel's travel rb θ_d and speed rb ω_d/ω_n against the rigid motion, each mesh's
    /// relative displacement and velocity (/ its ω_n) and each flexible shaft's twist (at the
    /// base radius of its far end) against their vibration amplitudes.
    fn error_norm(&self, err: &[f64; N], y0: &[f64; N], y1: &[f64; N], rtol: f64, atol: f64) -> f64 {
        let n = self.coordinate_count();
        let (r, wn, d) = (self.reference_radius, self.reference_frequency, self.drive_coordinate);
        let w_speed = atol + rtol * r * y0[n + d].abs().max(y1[n + d].abs()) / wn;
        let mut pos = (r * err[d] / w_speed).powi(2);
        let mut vel = (r * err[n + d] / wn / w_speed).powi(2);
        let mut count = 2;
        for mesh in &self.meshes {
            let [a, b] = mesh.coordinates;
            let [ra, rb] = mesh.pair.base_radius;
            let wm = mesh.pair.coefficients.natural_frequency;
            let vib =
                |y: &[f64; N]| (ra * y[a] - rb * y[b]).abs().max((ra * y[n + a] - rb * y[n + b]).abs() / wm);
            let w_vib = atol + rtol * vib(y0).max(vib(y1));
            pos += ((ra * err[a] - rb * err[b]) / w_vib).powi(2);
            vel += ((ra * err[n + a] - rb * err[n + b]) / wm / w_vib).powi(2);
            count += 2;
        }
        for s in &self.shafts {
            let [i, j] = s.coordinates;
            let ws = (s.stiffness * (self.inverse_inertia[i] + self.inverse_inertia[j])).sqrt();
            let vib = |y: &[f64; N]| {
                (s.radius * (y[i] - y[j])).abs().max((s.radius * (y[n + i] - y[n + j])).abs() / ws)
            };
            let w_vib = atol + rtol * vib(y0).max(vib(y1));
            pos += (s.radius * (err[i] - err[j]) / w_vib).powi(2);
            vel += (s.radius * (err[n + i] - err[n + j]) / ws / w_vib).powi(2);
            count += 2;
        }
        ((pos + vel) / count as f64).sqrt()
    }
}
