//! The torsional 2-DOF model of the seed (its Eq. 4; SPEC §5.1), state y = (θ1, θ2, ω1, ω2):
//!
//! ```text
//!   J1 ω̇1 = T_in  − rb1 Σ N_j − Σ μ_j λ_j N_j s_j       − T_b1
//!   J2 ω̇2 = rb2 Σ N_j + Σ μ_j λ_j N_j (L − s_j) − T_out − T_b2
//!   N_j  = k_j(θ1) f(δ) + c_j δ̇   (pairs in contact, else 0)
//!   δ    = rb1 θ1 − rb2 θ2 − e(θ1)
//! ```
//!
//! k_j from [`MeshStiffness`] (a function of the pinion angle), c_j from [`super::damping`],
//! f(δ) from [`super::contact`], friction μ_j from [`FrictionModel`] with the direction λ_j:
//! unsmoothed, λ_j = sgn(v_s,j) of the actual sliding velocity v_s = ω1 s_j − ω2 (L − s_j), its
//! zero crossings located as state events on the dense output (with Filippov sticking where
//! friction can hold v_s = 0, see [`super::sliding`]); smoothed, λ = tanh(v_s/v_ε).
//! Friction acts with the compressive part of N_j (a pair pulled by its damper carries none).
//! Bearing torques T_b = μ_b r_b |Σ N_j| sgn(ω) (the seed's M_tr).
//!
//! Cost: the pairs of a mesh segment, their stiffness curves and zones are found once per
//! segment ([`MeshMode`]); a right-hand-side call then does the arithmetic of the equations
//! above and the table reads, with the divisions and the motor line precomputed
//! ([`Coefficients`]).

use crate::friction::{BearingFriction, FrictionModel};
use crate::mesh::{PairPosition, MAX_PAIRS};
use crate::solver::{Context, EventSystem, Segment};
use crate::stiffness::{curve::BOUNDARY_TOL, Contact, Contacts, MeshStiffness};

use super::contact::ContactMode;
use super::damping::Damping;
use super::drive::{motor_line_slope, reflected_inertia, rigid_body_speed_weights, Drive, Load};
use super::mesh_element::{MeshElement, MeshMotion, PairForces};
use super::mesh_states::{self, MeshHost};
use super::mode::{MeshMode, ModePair, Sliding};
use super::sliding::SlidingRate;
use super::transmission_error::TransmissionError;

/// Everything the mesh carries at one instant (the algebraic outputs of the model).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeshState {
    /// The pairs in contact (geometric) with their stiffness k_j.
    pub contacts: Contacts,
    /// Dynamic transmission error δ, m.
    pub dte: f64,
    /// δ̇, m/s.
    pub dte_rate: f64,
    /// Normal force N_j of each pair (order of `contacts`), N.
    pub force: [f64; MAX_PAIRS],
    /// Friction coefficient μ_j of each pair.
    pub mu: [f64; MAX_PAIRS],
    /// Sliding velocity v_s of each pair, m/s.
    pub sliding_velocity: [f64; MAX_PAIRS],
    /// Friction direction λ_j of each pair.
    pub direction: [f64; MAX_PAIRS],
    /// Mesh stiffness Σ k_j, N/m.
    pub stiffness: f64,
    /// Mesh force Σ N_j, N.
    pub mesh_force: f64,
    /// Friction torques on pinion (−Σ μλN s) and gear (+Σ μλN (L − s)), N m.
    pub friction_torque: [f64; 2],
    /// Bearing friction torques T_b1, T_b2 (opposing rotation), N m.
    pub bearing_torque: [f64; 2],
    /// Drive torque T_in (for a speed drive: the torque it must supply), N m.
    pub drive_torque: f64,
    /// Output torque T_out, N m.
    pub load_torque: f64,
    /// Angular accelerations ω̇1, ω̇2, rad/s².
    pub acceleration: [f64; 2],
    /// Flanks in contact.
    pub mode: ContactMode,
}

/// The forces at one state: the algebraic part of the right-hand side, the mesh element's pair
/// forces and what the model adds. The right-hand side keeps only the accelerations (the rest is
/// optimised away); [`TorsionalModel::mesh_state`] keeps everything.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Forces {
    pairs: PairForces,
    dte: f64,
    dte_rate: f64,
    bearing_torque: [f64; 2],
    drive_torque: f64,
    load_torque: f64,
    acceleration: [f64; 2],
}

/// Constants of the right-hand side derived once from the model's fields (reciprocals, the
/// motor's torque line), so that a call does no division and no square root. The model's
/// public fields describe it; changing one after [`TorsionalModel::new`] is not supported
/// (build a new model).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Coefficients {
    /// 1/J1, 1/J2, 1/(kg m²).
    pub(crate) inverse_inertia: [f64; 2],
    /// √(k̄/m_e), rad/s.
    pub(crate) natural_frequency: f64,
    /// The motor line T = b (ω_s − ω_c), ω_c = w1 ω1 + w2 ω2 (the rigid-body speed,
    /// `drive::rigid_body_speed_weights`), as [ω_s, b, w1, w2] (rad/s, N m s, 1, 1).
    pub(crate) motor: Option<[f64; 4]>,
}

impl Coefficients {
    /// The constants of a model's fields.
    pub(crate) fn new(m: &TorsionalModel) -> Coefficients {
        let motor = match m.drive {
            Drive::Motor { rated_torque, rated_speed, slip } => {
                let synchronous = rated_speed / (1.0 - slip);
                let [w1, w2] = rigid_body_speed_weights(m.inertia, m.base_radius);
                Some([synchronous, motor_line_slope(rated_torque, rated_speed, slip), w1, w2])
            }
            _ => None,
        };
        Coefficients {
            inverse_inertia: [1.0 / m.inertia[0], 1.0 / m.inertia[1]],
            natural_frequency: m.natural_frequency(),
            motor,
        }
    }
}

/// The 2-DOF torsional model.
#[derive(Debug, Clone)]
pub struct TorsionalModel {
    /// Mesh stiffness (pairs in contact and their k_j).
    pub mesh: MeshStiffness,
    /// Polar moments of inertia J1, J2, kg m².
    pub inertia: [f64; 2],
    /// Base radii rb1, rb2, m.
    pub base_radius: [f64; 2],
    /// Length of the line of action L, m.
    pub line_of_action: f64,
    /// Pitch point s_P, m from T1.
    pub pitch_point: f64,
    /// Total backlash j along the line of action, m.
    pub backlash: f64,
    /// Reduced mass m_e = J1 J2/(J1 rb2² + J2 rb1²), kg.
    pub reduced_mass: f64,
    /// Damping settings.
    pub damping: Damping,
    /// Mesh damping coefficient c = 2 ζ √(k̄ m_e), N s/m.
    pub damping_coefficient: f64,
    /// Flank friction coefficient model.
    pub friction: FrictionModel,
    /// Smoothing velocity v_ε of the friction direction, m/s (None: the exact sign of v_s).
    pub friction_smoothing: Option<f64>,
    /// Bearing friction (both shafts).
    pub bearing: Option<BearingFriction>,
    /// Drive of the pinion.
    pub drive: Drive,
    /// Load on the gear.
    pub load: Load,
    /// Static transmission error.
    pub transmission_error: TransmissionError,
    /// Nominal pinion speed, rad/s (with a speed profile: its speed at t = 0).
    pub nominal_speed: f64,
    /// The operating profile (speed, torque, fluctuation over time; empty: constant).
    pub profile: super::profile::OperatingProfile,
    /// Mesh-event offsets within an angular pitch, rad.
    pub(crate) offsets: Vec<f64>,
    /// Constants of the right-hand side derived from the fields above at construction.
    pub(crate) coefficients: Coefficients,
    /// The mesh coupling element (its constants from the fields above).
    pub(crate) element: MeshElement,
    /// Fraction of the angular pitch in double contact (ε_α − 1, for the pulsation).
    pub(crate) duty: f64,
}

impl TorsionalModel {
    /// Angular resolution of the stiffness's boundaries, BOUNDARY_TOL·φ_p, rad.
    pub(crate) fn boundary_angle(&self) -> f64 {
        BOUNDARY_TOL * self.mesh.kinematics.angular_pitch
    }

    /// The inertia of the rigid-body rotation the drive turns, J1 + J2 (rb1/rb2)², kg m².
    pub fn reflected_inertia(&self) -> f64 {
        reflected_inertia(self.inertia, self.base_radius)
    }

    /// Natural frequency of the mesh mode √(k̄/m_e), rad/s.
    pub fn natural_frequency(&self) -> f64 {
        (self.mesh.healthy_mean() / self.reduced_mass).sqrt()
    }

    /// The pairs' separations (flank deviations, pitch errors, runout) the model runs with.
    pub fn separation(&self) -> &crate::separation::Separation {
        &self.element.separation
    }

    /// The mesh-event offsets in use (entry, exit, and the nominal pitch point if asked for).
    pub fn event_offsets(&self) -> &[f64] {
        &self.offsets
    }

    /// δ and δ̇ of a state: rb1 θ1 − rb2 θ2 − e(θ1) and rb1 ω1 − rb2 ω2 − e′(θ1) ω1.
    #[inline]
    pub fn dte(&self, y: &[f64; 4]) -> (f64, f64) {
        let [r1, r2] = self.base_radius;
        let x = r1 * y[0] - r2 * y[1];
        let v = r1 * y[2] - r2 * y[3];
        if self.transmission_error.is_none() {
            (x, v)
        } else {
            let e = &self.transmission_error;
            (x - e.value(y[0]), v - e.slope(y[0]) * y[2])
        }
    }

    /// The mesh state at (t, y) in a step's context (segment and mode).
    #[inline]
    pub fn mesh_state(&self, t: f64, y: &[f64; 4], ctx: &Context<MeshMode>) -> MeshState {
        let mode = &ctx.mode;
        let f = self.forces(t, y, ctx.segment.mesh_angle(y[0]), mode, true);
        let p = &f.pairs;
        let mut contacts = Contacts { len: mode.len, ..Contacts::default() };
        for (j, pair) in mode.pairs().iter().enumerate() {
            contacts.items[j] = Contact { pair: PairPosition { s: p.s[j], ..pair.position }, k: p.k[j] };
        }
        MeshState {
            contacts,
            dte: f.dte,
            dte_rate: f.dte_rate,
            force: p.n,
            mu: p.mu,
            sliding_velocity: p.vs,
            direction: p.lambda,
            stiffness: p.stiffness,
            mesh_force: p.mesh_force,
            friction_torque: p.friction_torque,
            bearing_torque: f.bearing_torque,
            drive_torque: f.drive_torque,
            load_torque: f.load_torque,
            acceleration: f.acceleration,
            mode: mode.contact,
        }
    }

    /// The forces at state y with the mesh read at angle θ (clamped into the segment by the
    /// caller) and the pairs of `mode`: the mesh element's pair forces, the bearing torques and
    /// the accelerations. With `hold` false a sticking pair carries no friction (λ = 0: the A
    /// of [`super::sliding`]).
    #[inline(always)]
    fn forces(&self, t: f64, y: &[f64; 4], theta: f64, mode: &MeshMode, hold: bool) -> Forces {
        let (dte, dte_rate) = self.dte(y);
        let motion = MeshMotion {
            deflection: dte,
            deflection_rate: dte_rate,
            theta,
            omega: [y[2], y[3]],
            gear_angle: y[1],
        };
        let pairs = self.element.pair_forces(&self.mesh, &motion, mode);
        let mut out = Forces { pairs, dte, dte_rate, ..Forces::default() };
        if let Some(b) = self.bearing {
            let mesh_force = out.pairs.mesh_force;
            out.bearing_torque = [b.torque(mesh_force, y[2]), b.torque(mesh_force, y[3])];
        }
        self.accelerations(t, &mut out, y, theta);
        if out.pairs.sticking && hold {
            self.hold_sticking_pairs(t, &mut out, y, theta, mode);
        }
        out
    }

    /// Gives each sticking pair the friction λ = A/B that keeps its v_s at zero (Filippov; see
    /// [`super::sliding`]) and the accelerations with it. `out` holds the forces with λ = 0 for
    /// those pairs.
    #[cold]
    fn hold_sticking_pairs(&self, t: f64, out: &mut Forces, y: &[f64; 4], theta: f64, mode: &MeshMode) {
        for (j, p) in mode.pairs().iter().enumerate() {
            if p.sliding != Sliding::Stick {
                continue;
            }
            let lambda = self.pair_sliding_rate(out, y, j).stick_direction();
            self.element.hold(&mut out.pairs, j, lambda);
            self.accelerations(t, out, y, theta);
        }
    }

    /// dv_s/dt = A − λ B of pair j ([`MeshElement::sliding_rate`]) with this model's
    /// accelerations (no s²/J1 with a prescribed pinion speed, whose drive absorbs the
    /// pinion's torque).
    fn pair_sliding_rate(&self, out: &Forces, y: &[f64; 4], j: usize) -> SlidingRate {
        let [inv_j1, inv_j2] = self.coefficients.inverse_inertia;
        let pinion = if self.drive.prescribed_speed().is_some() { 0.0 } else { inv_j1 };
        let rb1 = self.mesh.kinematics.rb1;
        self.element.sliding_rate(&out.pairs, j, rb1, [y[2], y[3]], out.acceleration, [pinion, inv_j2])
    }

    /// Drive and load torques and the equations of motion (SPEC §5.1).
    #[inline(always)]
    fn accelerations(&self, t: f64, s: &mut Forces, y: &[f64; 4], theta: f64) {
        let [r1, r2] = self.base_radius;
        let [inv_j1, inv_j2] = self.coefficients.inverse_inertia;
        let [tb1, tb2] = s.bearing_torque;
        let [tf1, tf2] = s.pairs.friction_torque;
        let mesh_force = s.pairs.mesh_force;
        if !self.profile.is_constant() {
            // An operating profile (super::profile): drive and load at time t.
            let pinion = tf1 - r1 * mesh_force - tb1;
            s.load_torque = self.load_at(t).torque(y[3]);
            let a1 = match self.drive_torque(t, y, theta, None) {
                Some(tin) => {
                    s.drive_torque = tin;
                    (tin + pinion) * inv_j1
                }
                None => {
                    let rate = self.profile.speed_at(t, self.nominal_speed).1;
                    s.drive_torque = rate / inv_j1 - pinion;
                    rate
                }
            };
            s.acceleration = [a1, (r2 * mesh_force + tf2 - s.load_torque - tb2) * inv_j2];
            return;
        }
        s.load_torque = self.load.torque(y[3]);
        let a1 = match self.drive_torque(t, y, theta, None) {
            Some(tin) => {
                s.drive_torque = tin;
                (tin - r1 * mesh_force + tf1 - tb1) * inv_j1
            }
            None => {
                // A prescribed speed: the drive supplies what holds ω̇1 = 0.
                s.drive_torque = r1 * mesh_force - tf1 + tb1;
                0.0
            }
        };
        let a2 = (r2 * mesh_force + tf2 - s.load_torque - tb2) * inv_j2;
        s.acceleration = [a1, a2];
    }

    /// Whether the pairs' sliding states are state events of `mode`: the exact friction
    /// direction (no smoothing), friction that acts, drive flanks in contact (without contact
    /// or on the back flanks, N⁺ = 0 and the direction does not matter; it is set anew when the
    /// drive flanks meet again).
    #[inline]
    pub(crate) fn tracks_sliding(&self, mode: &MeshMode) -> bool {
        self.element.friction_acts
            && self.element.friction_smoothing.is_none()
            && mode.contact == ContactMode::Drive
    }

    /// v_s = ω1 s − ω2 (L − s) of a pair of the mode at mesh angle θ, m/s.
    #[inline]
    pub(crate) fn sliding_velocity(&self, y: &[f64; 4], theta: f64, pair: &ModePair) -> f64 {
        let kin = &self.mesh.kinematics;
        let s = kin.s_a + kin.rb1 * (theta - pair.offset);
        y[2] * s - y[3] * (self.line_of_action - s)
    }

    /// The mode of state y (rotations θ1, θ2, ω1, ω2; mesh deflection δ) in `segment` with
    /// flanks `contact`: the segment's pairs with their stiffness lookups; a pair already in
    /// `previous` keeps how it slides and whether it touches, a new one slides as its v_s says
    /// and touches if δ − e_j ≥ 0 ([`super::pair_contact`]).
    pub fn mode_in(
        &self,
        y: &[f64; 4],
        delta: f64,
        segment: Segment,
        contact: ContactMode,
        previous: Option<&MeshMode>,
    ) -> MeshMode {
        let contacts = self.mesh.contacts(segment.mesh_angle(y[0]));
        let mut mode = MeshMode { contact, segment, len: contacts.len, pairs: Default::default() };
        let (l, phi) = (self.line_of_action, self.mesh.kinematics.angular_pitch);
        for (j, c) in contacts.as_slice().iter().enumerate() {
            let pair = c.pair;
            let sliding = match previous.and_then(|m| m.pair_of(pair.engagement)) {
                Some(p) => p.sliding,
                None => Sliding::of(y[2] * pair.s - y[3] * (l - pair.s)),
            };
            mode.pairs[j] = ModePair {
                position: pair,
                offset: pair.engagement as f64 * phi,
                lookup: self.mesh.lookup(&pair),
                sliding,
                touching: true,
            };
        }
        self.settle_contact_keeping(y, delta, &mut mode, previous);
        mode
    }

    /// The start of a run: nominal speeds (δ̇ = 0) and the static deflection δ0 = F_s/k(0) of the
    /// static mesh force F_s = T_out(ω2)/rb2 at θ1 = 0. Without a mean load (F_s = 0) and with
    /// backlash j > 0 (a rattle study), the start is the middle of the gap, δ0 = −j/2: the
    /// equilibrium δ0 = 0 would sit on the contact boundary, where every step changes mode.
    pub fn initial_state(&self) -> [f64; 4] {
        let [r1, r2] = self.base_radius;
        let w1 = self.nominal_speed;
        let e = &self.transmission_error;
        let w2 = (r1 - e.slope(0.0)) * w1 / r2;
        let force = self.static_mesh_force();
        let delta0 = if force == 0.0 && self.backlash > 0.0 {
            -0.5 * self.backlash
        } else {
            self.static_deflection(force, 0.0)
        };
        let theta2 = (-delta0 - e.value(0.0)) / r2;
        [0.0, theta2, w1, w2]
    }

    /// Static mesh force F_s = T_out(nominal ω2)/rb2 (= T_in/rb1 with the seed's balanced
    /// torques), N: the reference of the dynamic factor.
    pub fn static_mesh_force(&self) -> f64 {
        let [r1, r2] = self.base_radius;
        self.load.torque(self.nominal_speed * r1 / r2) / r2
    }

    /// The previous and the next mesh event around θ (events within the segment tolerance
    /// below θ count as passed), rad.
    fn events_around(&self, theta: f64) -> (f64, f64) {
        let kin = &self.mesh.kinematics;
        let probe = theta + 0.5 * self.boundary_angle();
        let end = kin.next_event(probe, &self.offsets);
        let phi = kin.angular_pitch;
        let base = (probe / phi).floor() * phi;
        let mut start = f64::NEG_INFINITY;
        for cycle in [-1.0, 0.0] {
            for &o in &self.offsets {
                let e = base + cycle * phi + o;
                if e <= probe && e > start {
                    start = e;
                }
            }
        }
        (start, end)
    }
}

impl EventSystem<4> for TorsionalModel {
    type Mode = MeshMode;

    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 4], ctx: &Context<MeshMode>, dy: &mut [f64; 4]) {
        let a = self.forces(t, y, ctx.segment.mesh_angle(y[0]), &ctx.mode, true).acceleration;
        *dy = [y[2], y[3], a[0], a[1]];
    }

    fn mesh_angle(&self, _t: f64, y: &[f64; 4]) -> f64 {
        y[0]
    }

    fn mesh_rate(&self, _t: f64, y: &[f64; 4], dy: &[f64; 4]) -> (f64, f64) {
        (y[2], dy[2])
    }

    fn segment(&self, theta: f64) -> Segment {
        let (start, end) = self.events_around(theta);
        Segment { start, end, margin: 2.0 * self.boundary_angle() }
    }

    fn landing_tolerance(&self) -> f64 {
        0.25 * self.boundary_angle()
    }

    fn initial_mode(&self, _t: f64, y: &[f64; 4]) -> MeshMode {
        let delta = self.dte(y).0;
        self.mode_in(y, delta, self.segment(y[0]), ContactMode::of(delta, self.backlash), None)
    }

    fn enter_segment(&self, _t: f64, y: &[f64; 4], segment: &Segment, mode: MeshMode) -> MeshMode {
        self.mode_in(y, self.dte(y).0, *segment, mode.contact, Some(&mode))
    }

    /// The smallest of the contact and the sliding margins ([`super::mesh_states`]), m.
    fn mode_margin(&self, t: f64, y: &[f64; 4], mode: MeshMode) -> f64 {
        mesh_states::mode_margin(self, t, y, &mode)
    }

    /// The mode after the state event that ended `mode` ([`super::mesh_states`]).
    fn next_mode(&self, t: f64, y: &[f64; 4], mode: MeshMode) -> MeshMode {
        mesh_states::next_mode(self, t, y, mode)
    }

    fn time_scale(&self) -> f64 {
        1.0 / self.coefficients.natural_frequency
    }

    /// The error measured in metres along the line of action: the rigid position rb1 θ1, the
    /// relative displacement rb1 θ1 − rb2 θ2 and, divided by the mesh natural frequency ω_n, the
    /// velocities rb1 ω1 and rb1 ω1 − rb2 ω2. Relative errors of the relative motion are taken
    /// against the vibration amplitude max(|δ|, |δ̇|/ω_n), those of the rigid motion against
    /// rb1 |ω1|/ω_n (the travel in 1/ω_n) — never against the angles, which grow without bound.
    fn error_norm(&self, err: &[f64; 4], y0: &[f64; 4], y1: &[f64; 4], rtol: f64, atol: f64) -> f64 {
        let [r1, r2] = self.base_radius;
        let wn = self.coefficients.natural_frequency;
        let vib = |y: &[f64; 4]| (r1 * y[0] - r2 * y[1]).abs().max((r1 * y[2] - r2 * y[3]).abs() / wn);
        let w_vib = atol + rtol * vib(y0).max(vib(y1));
        let w_speed = atol + rtol * r1 * y0[2].abs().max(y1[2].abs()) / wn;
        let e = [
            r1 * err[0] / w_speed,
            (r1 * err[0] - r2 * err[1]) / w_vib,
            r1 * err[2] / wn / w_speed,
            (r1 * err[2] - r2 * err[3]) / wn / w_vib,
        ];
        (e.iter().map(|v| v * v).sum::<f64>() / 4.0).sqrt()
    }
}

impl MeshHost for TorsionalModel {
    type Mode = MeshMode;
    type Forces = Forces;

    fn mesh_modes(mode: &MeshMode) -> &[MeshMode] {
        std::slice::from_ref(mode)
    }

    fn mesh_modes_mut(mode: &mut MeshMode) -> &mut [MeshMode] {
        std::slice::from_mut(mode)
    }

    fn mesh_pair(&self, _m: usize) -> &TorsionalModel {
        self
    }

    #[inline]
    fn mesh_rotations(&self, y: &[f64], _m: usize) -> [f64; 4] {
        [y[0], y[1], y[2], y[3]]
    }

    #[inline]
    fn mesh_deflection(&self, y: &[f64], m: usize) -> f64 {
        self.dte(&self.mesh_rotations(y, m)).0
    }

    fn reference_speed(&self, _m: usize) -> f64 {
        self.mesh.kinematics.rb1 * self.nominal_speed
    }

    fn free_forces(&self, t: f64, y: &[f64], mode: &MeshMode) -> Forces {
        let y = self.mesh_rotations(y, 0);
        self.forces(t, &y, mode.segment.mesh_angle(y[0]), mode, false)
    }

    fn sliding_rate(&self, f: &Forces, y: &[f64], _m: usize, j: usize) -> SlidingRate {
        self.pair_sliding_rate(f, &self.mesh_rotations(y, 0), j)
    }
}
