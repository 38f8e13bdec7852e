//! The discrete state of a model's meshes as the solver's mode — which flanks are in contact
//! ([`super::pair_contact`]) and how each pair slides ([`super::sliding`]) — with the margins
//! that locate the state events and the state each event leads to. Written once here for every
//! model: the torsional pair and the lateral-torsional pair (one mesh each) and the train (one
//! per stage). A model says only where each mesh's wheels are in its state ([`MeshHost`]) and
//! how its accelerations take a pair's friction (the forces with a sticking pair's friction
//! left out, and the Filippov rate dv_s/dt = A − λ B from them).
//!
//! - Margin of a mode: the smallest of every mesh's contact margin (m, along the line of
//!   action) and, where a mesh tracks the exact friction direction, of its pairs' sliding
//!   margins ([`sliding_margin`]).
//! - The event that ended a mode is the margin nearest zero: a pair's sliding if one is below
//!   every contact margin (the pair then slips the other way or sticks,
//!   [`SlidingRate::after_event`]), else the contact of the mesh with the smallest margin
//!   ([`TorsionalModel::after_contact_event`]).

use super::mode::{MeshMode, Sliding};
use super::sliding::{sliding_margin, SlidingRate};
use super::TorsionalModel;

/// What the mesh-state logic needs of a model.
pub(crate) trait MeshHost {
    /// The solver's mode of the model (one [`MeshMode`] per mesh).
    type Mode: Copy;
    /// The forces of one evaluation, which [`Self::sliding_rate`] reads.
    type Forces;

    /// The modes of the meshes, in mesh order.
    fn mesh_modes(mode: &Self::Mode) -> &[MeshMode];

    /// The same, to change.
    fn mesh_modes_mut(mode: &mut Self::Mode) -> &mut [MeshMode];

    /// The pair model of mesh m (its element, transmission error, contact logic).
    fn mesh_pair(&self, m: usize) -> &TorsionalModel;

    /// θ_a, θ_b, ω_a, ω_b of mesh m's driving and driven wheel at state y.
    fn mesh_rotations(&self, y: &[f64], m: usize) -> [f64; 4];

    /// The deflection δ of mesh m at state y (the DTE; with bearings, plus their give), m.
    fn mesh_deflection(&self, y: &[f64], m: usize) -> f64;

    /// The nominal pitch-line speed of mesh m (the sticking margin's scale), m/s.
    fn reference_speed(&self, m: usize) -> f64;

    /// The forces at state y in `mode` with every sticking pair's friction left out (λ = 0).
    fn free_forces(&self, t: f64, y: &[f64], mode: &Self::Mode) -> Self::Forces;

    /// dv_s/dt = A − λ B of pair j of mesh m, from forces `f` ([`Self::free_forces`] for A).
    fn sliding_rate(&self, f: &Self::Forces, y: &[f64], m: usize, j: usize) -> SlidingRate;
}

/// Whether any mesh of the mode tracks its pairs' sliding (the exact friction direction on the
/// drive flanks, [`TorsionalModel::tracks_sliding`]).
#[inline]
pub(crate) fn tracks_sliding<H: MeshHost>(h: &H, mode: &H::Mode) -> bool {
    H::mesh_modes(mode).iter().enumerate().any(|(m, mm)| h.mesh_pair(m).tracks_sliding(mm))
}

/// Calls `visit(m, j, margin)` with the sliding margin of every pair j of every mesh m that
/// tracks sliding, m (a pair that does not touch, with separations, carries nothing and is
/// left out). The forces without the sticking pairs' friction are computed once, and only if a
/// pair sticks.
fn visit_sliding_margins<H: MeshHost>(
    h: &H,
    t: f64,
    y: &[f64],
    mode: &H::Mode,
    mut visit: impl FnMut(usize, usize, f64),
) {
    let modes = H::mesh_modes(mode);
    let sticks = |(m, mm): (usize, &MeshMode)| {
        h.mesh_pair(m).tracks_sliding(mm) && mm.pairs().iter().any(|p| p.sliding == Sliding::Stick)
    };
    let free = modes.iter().enumerate().any(sticks).then(|| h.free_forces(t, y, mode));
    for (m, mm) in modes.iter().enumerate() {
        let pair = h.mesh_pair(m);
        if !pair.tracks_sliding(mm) {
            continue;
        }
        let rot = h.mesh_rotations(y, m);
        let theta = mm.segment.mesh_angle(rot[0]);
        let (v_ref, wn) = (h.reference_speed(m), pair.coefficients.natural_frequency);
        let separated = pair.element.has_separation();
        for (j, p) in mm.pairs().iter().enumerate() {
            if separated && !p.touching {
                continue; // carries nothing: its direction does not matter
            }
            let stick = match (&free, p.sliding) {
                (Some(f), Sliding::Stick) => h.sliding_rate(f, y, m, j).stick_direction(),
                _ => 0.0,
            };
            visit(m, j, sliding_margin(p.sliding, pair.sliding_velocity(&rot, theta, p), stick, v_ref, wn));
        }
    }
}

/// The smallest contact margin of the meshes and the mesh that has it (the first of equals).
#[inline]
fn contact_margin<H: MeshHost>(h: &H, y: &[f64], mode: &H::Mode) -> (usize, f64) {
    let mut out = (0, f64::INFINITY);
    for (m, mm) in H::mesh_modes(mode).iter().enumerate() {
        let rot = h.mesh_rotations(y, m);
        let margin = h.mesh_pair(m).contact_margin(&rot, h.mesh_deflection(y, m), mm);
        if m == 0 || margin.total_cmp(&out.1).is_lt() {
            out = (m, margin);
        }
    }
    out
}

/// The margin of `mode` at state y (see the module doc), m.
#[inline]
pub(crate) fn mode_margin<H: MeshHost>(h: &H, t: f64, y: &[f64], mode: &H::Mode) -> f64 {
    let mut margin = contact_margin(h, y, mode).1;
    if tracks_sliding(h, mode) {
        visit_sliding_margins(h, t, y, mode, |_, _, s| margin = margin.min(s));
    }
    margin
}

/// The mode after the state event that ended `mode` at state y (see the module doc).
pub(crate) fn next_mode<H: MeshHost>(h: &H, t: f64, y: &[f64], mode: H::Mode) -> H::Mode {
    let (m, contact) = contact_margin(h, y, &mode);
    if tracks_sliding(h, &mode) {
        let mut ended: Option<(usize, usize, f64)> = None;
        visit_sliding_margins(h, t, y, &mode, |k, j, s| {
            if s < contact && ended.is_none_or(|(_, _, e)| s.total_cmp(&e).is_lt()) {
                ended = Some((k, j, s));
            }
        });
        if let Some((k, j, _)) = ended {
            return after_sliding_event(h, t, y, mode, k, j);
        }
    }
    let pair = h.mesh_pair(m);
    let rot = h.mesh_rotations(y, m);
    let mut out = mode;
    H::mesh_modes_mut(&mut out)[m] =
        pair.after_contact_event(&rot, h.mesh_deflection(y, m), H::mesh_modes(&mode)[m]);
    out
}

/// The mode after pair j of mesh m ended its sliding state at state y: from slipping, the state
/// [`SlidingRate::after_zero`] gives (the other slip direction if rounding returns the same);
/// from sticking, slip with λ = sgn A. A is taken with the pair's friction left out.
fn after_sliding_event<H: MeshHost>(h: &H, t: f64, y: &[f64], mode: H::Mode, m: usize, j: usize) -> H::Mode {
    let mut free = mode;
    H::mesh_modes_mut(&mut free)[m].pairs[j].sliding = Sliding::Stick;
    let forces = h.free_forces(t, y, &free);
    let ended = H::mesh_modes(&mode)[m].pairs[j].sliding;
    let next = h.sliding_rate(&forces, y, m, j).after_event(ended);
    let mut out = mode;
    H::mesh_modes_mut(&mut out)[m].pairs[j].sliding = next;
    out
}
