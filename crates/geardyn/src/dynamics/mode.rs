//! The discrete state of the mesh frozen over an integration step: the solver's *mode* (see
//! [`crate::solver`]) for the torsional model. It holds
//! - which flanks touch ([`ContactMode`], changed by contact-loss state events);
//! - the pairs in contact in the current mesh segment with everything their stiffness lookup
//!   needs (engagement offset k φ_p, curve, zone, health factor). The set of pairs and each
//!   pair's contact zone only change at mesh events, so they are found once per segment
//!   ([`crate::solver::EventSystem::enter_segment`]) instead of at every right-hand-side call
//!   (the tooth indices need integer divisions, the zone a search);
//! - how each pair slides ([`Sliding`]), which fixes its friction direction λ_j and changes at
//!   the located zero crossings of its sliding velocity (see [`super::sliding`]).

use crate::mesh::{PairPosition, MAX_PAIRS};
use crate::solver::Segment;
use crate::stiffness::PairLookup;

use super::contact::ContactMode;

/// How a pair in contact slides, which fixes the direction λ of its friction (SPEC §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Sliding {
    /// v_s > 0 (the pinion's flank slides ahead, beyond the pitch point): λ = +1.
    #[default]
    Forward,
    /// v_s < 0 (before the pitch point): λ = −1.
    Backward,
    /// v_s = 0 held by friction (a Filippov sliding mode, pure rolling): λ ∈ (−1, 1) is the
    /// value that keeps dv_s/dt = 0.
    Stick,
}

impl Sliding {
    /// The slip state of a sliding velocity (v_s = 0 counts as forward).
    pub fn of(sliding_velocity: f64) -> Sliding {
        if sliding_velocity >= 0.0 {
            Sliding::Forward
        } else {
            Sliding::Backward
        }
    }

    /// λ of a slipping pair: +1 forward, −1 backward (`None` while it sticks).
    #[inline]
    pub fn direction(self) -> Option<f64> {
        match self {
            Sliding::Forward => Some(1.0),
            Sliding::Backward => Some(-1.0),
            Sliding::Stick => None,
        }
    }
}

/// One pair in contact over a mesh segment.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModePair {
    /// Engagement, slot and teeth (with the position where the segment was entered).
    pub position: PairPosition,
    /// k φ_p of its engagement k, rad: s_j(θ1) = s_A + rb1 (θ1 − k φ_p).
    pub offset: f64,
    /// Where its stiffness is read.
    pub lookup: PairLookup,
    /// How it slides.
    pub sliding: Sliding,
    /// Whether its drive flanks touch (δ − e_j ≥ 0, [`crate::separation`]). Only read when the
    /// mesh has separations; without them every pair of the mode follows [`MeshMode::contact`].
    pub touching: bool,
}

/// The torsional model's discrete state over a step (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshMode {
    /// Flanks in contact. With separations ([`crate::separation`]): `Drive` while at least one
    /// pair touches (which ones: [`ModePair::touching`]), `Separated` while none does, `Back`
    /// for back-flank contact (nominal flanks).
    pub contact: ContactMode,
    /// The mesh segment whose pairs these are.
    pub segment: Segment,
    /// How many entries of `pairs` are valid.
    pub len: usize,
    /// The pairs in contact, the most recently engaged first.
    pub pairs: [ModePair; MAX_PAIRS],
}

impl Default for MeshMode {
    /// No pairs, drive flanks, an unbounded segment (a placeholder before a mesh's first
    /// segment is entered).
    fn default() -> Self {
        MeshMode {
            contact: ContactMode::Drive,
            segment: Segment::UNBOUNDED,
            len: 0,
            pairs: Default::default(),
        }
    }
}

impl MeshMode {
    /// The valid pairs.
    #[inline]
    pub fn pairs(&self) -> &[ModePair] {
        &self.pairs[..self.len]
    }

    /// The pair of engagement k, if it is in contact.
    pub fn pair_of(&self, engagement: i64) -> Option<&ModePair> {
        self.pairs().iter().find(|p| p.position.engagement == engagement)
    }
}
