//! The direction of flank friction, λ_j = sgn(v_s,j) with v_s,j = ω1 s_j − ω2 (L − s_j)
//! (SPEC §4), taken exactly: each pair's [`Sliding`] state is part of the solver's mode and its
//! changes are *state events* located on the dense output, like contact loss.
//!
//! Why not the nominal pitch point: sgn(s_j − s_P) is the sign of v_s at the nominal speed
//! ratio, a known mesh angle, but with vibration the zero of v_s moves (v_s = 0 at
//! s* = L ω2/(ω1 + ω2), and δ̇ of a few % of the pitch-line speed shifts it by 0.1–0.3 mm,
//! tens of µs). Measured on the paper case (potential-energy stiffness, 35 % crack, Coulomb
//! μ = 0.06, 2 revolutions): the nominal rule moves the DTE by 3.3e-3 of its maximum against
//! the exact sign (the smoothed direction tanh(v_s/v_ε) converging linearly as v_ε → 0 to
//! 4.6e-7 at v_ε = 1e-5 m/s), ~30 times the 1e-4 a comparison needs and 10⁴ times the
//! integration error at rtol 1e-8 (ARCHITECTURE.md, "Friction direction").
//!
//! The switching rule is Filippov's sliding-mode construction (Filippov 1988, *Differential
//! Equations with Discontinuous Righthand Sides*, Kluwer; for friction oscillators Leine &
//! Nijmeijer 2004, *Dynamics and Bifurcations of Non-Smooth Mechanical Systems*, Springer).
//! With s_j moving at ṡ = rb1 ω1,
//!
//! ```text
//!   dv_s/dt = ω̇1 s − ω̇2 (L − s) + rb1 ω1 (ω1 + ω2) = A − λ B,
//!   B = μ N⁺ (s²/J1 + (L − s)²/J2) ≥ 0,
//! ```
//!
//! A being dv_s/dt with this pair's friction left out (N depends on the state only, so the
//! accelerations are affine in λ). Where v_s reaches 0:
//! - |A| > B: the motion crosses, the pair slips on with λ = sgn A;
//! - |A| < B: friction holds v_s = 0 (both sides push back onto it): the pair *sticks* with
//!   λ = A/B ∈ (−1, 1), the value that keeps dv_s/dt = 0, until |A/B| reaches 1, where it slips
//!   with λ = sgn A.
//!
//! At 1200 rpm the kinematic term rb1 ω1 (ω1 + ω2) ≈ 880 m/s² of the seed pair outweighs B
//! (≈ 190 m/s² for μ = 0.06 at 130 N m), so pairs cross; sticking needs a slow mesh or a large μ.
//! Only one pair can have v_s = 0 at a time (v_s rises with s, pairs are p_b apart).
//!
//! Margins, ≥ 0 while a state holds, in metres along the line of action so that the smallest
//! one names the event (see [`super::model`]): slipping λ v_s/ω_n; sticking
//! (1 − |A/B|) v_ref/ω_n with v_ref the nominal pitch-line speed rb1 Ω1.

use super::mode::Sliding;

/// The Filippov coefficients of one pair at one state: dv_s/dt = A − λ B.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingRate {
    /// A: the rate of v_s with this pair's friction left out, m/s².
    pub free: f64,
    /// B = μ N⁺ (s²/J1 + (L − s)²/J2) ≥ 0: how much a unit λ slows v_s, m/s².
    pub friction: f64,
}

impl SlidingRate {
    /// λ = A/B that keeps dv_s/dt = 0 while the pair sticks (±∞ or NaN when B = 0: no stick).
    #[inline]
    pub fn stick_direction(&self) -> f64 {
        self.free / self.friction
    }

    /// The state a pair enters when its sliding velocity reaches zero, or leaves sticking:
    /// slip with λ = sgn A where |A| ≥ B, else stick.
    pub fn after_zero(&self) -> Sliding {
        if self.free.abs() < self.friction {
            Sliding::Stick
        } else if self.free >= 0.0 {
            Sliding::Forward
        } else {
            Sliding::Backward
        }
    }

    /// The state a pair in state `ended` enters at the state event that ended it: from
    /// slipping, [`Self::after_zero`] (the other slip direction if rounding returns the same);
    /// from sticking, slip with λ = sgn A. The rate is taken with the pair's friction left out.
    pub fn after_event(&self, ended: Sliding) -> Sliding {
        match ended {
            Sliding::Stick if self.free >= 0.0 => Sliding::Forward,
            Sliding::Stick => Sliding::Backward,
            slipping => match self.after_zero() {
                same if same == slipping && slipping == Sliding::Forward => Sliding::Backward,
                same if same == slipping => Sliding::Forward,
                other => other,
            },
        }
    }
}

/// The margin of a sliding state, m: λ v_s/ω_n while slipping, (1 − |A/B|) v_ref/ω_n while
/// sticking (`stick_direction` = A/B). ≥ 0 while the state holds.
#[inline]
pub fn sliding_margin(
    sliding: Sliding,
    sliding_velocity: f64,
    stick_direction: f64,
    reference_speed: f64,
    natural_frequency: f64,
) -> f64 {
    match sliding {
        Sliding::Forward => sliding_velocity / natural_frequency,
        Sliding::Backward => -sliding_velocity / natural_frequency,
        Sliding::Stick => {
            let m = 1.0 - stick_direction.abs();
            // B = 0 gives NaN or ∞: no friction can hold the pair, so the stick has ended.
            if m.is_nan() {
                -reference_speed / natural_frequency
            } else {
                m * reference_speed / natural_frequency
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_motion_crosses_where_friction_cannot_hold_it_and_sticks_where_it_can() {
        // Kinematic rate 880 m/s², friction 190 m/s²: crosses forward.
        assert_eq!(SlidingRate { free: 880.0, friction: 190.0 }.after_zero(), Sliding::Forward);
        assert_eq!(SlidingRate { free: -880.0, friction: 190.0 }.after_zero(), Sliding::Backward);
        // Friction stronger than the rate that drives v_s through zero: it holds v_s = 0 with
        // λ = A/B inside (−1, 1).
        let r = SlidingRate { free: 50.0, friction: 190.0 };
        assert_eq!(r.after_zero(), Sliding::Stick);
        assert!((r.stick_direction() - 50.0 / 190.0).abs() < 1e-15);
        // Without friction (μ N = 0) nothing sticks.
        assert_eq!(SlidingRate { free: 0.0, friction: 0.0 }.after_zero(), Sliding::Forward);
    }

    #[test]
    fn margins_are_positive_while_the_state_holds_and_vanish_at_its_end() {
        let (v_ref, wn) = (4.5, 3.9e4);
        assert!(sliding_margin(Sliding::Forward, 0.2, 0.0, v_ref, wn) > 0.0);
        assert!(sliding_margin(Sliding::Backward, 0.2, 0.0, v_ref, wn) < 0.0);
        assert_eq!(sliding_margin(Sliding::Forward, 0.0, 0.0, v_ref, wn), 0.0);
        assert!(sliding_margin(Sliding::Stick, 0.0, 0.5, v_ref, wn) > 0.0);
        assert_eq!(sliding_margin(Sliding::Stick, 0.0, -1.0, v_ref, wn), 0.0);
        assert!(sliding_margin(Sliding::Stick, 0.0, f64::NAN, v_ref, wn) < 0.0);
        assert!(sliding_margin(Sliding::Stick, 0.0, f64::INFINITY, v_ref, wn) < 0.0);
    }
}
