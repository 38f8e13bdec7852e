//! Drive and load torques (SPEC §5.3).
//!
//! Every torque is a function of the pinion angle θ1 and the wheel speeds, never of time
//! alone, so that ripple and pulsation stay locked to the rotation when the speed changes.

use std::f64::consts::TAU;

use crate::error::{require_positive, Error, Result};

/// A harmonic ripple of the drive torque locked to the pinion rotation:
/// ΔT = A sin(n θ1 + φ), N m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ripple {
    /// Amplitude A, N m.
    pub amplitude: f64,
    /// Order n: cycles per pinion revolution (the mesh order is z1).
    pub order: f64,
    /// Phase φ, rad.
    pub phase: f64,
}

/// Slip of the motor at its rated torque when none is given: 2 %, typical of induction motors
/// (1–5 %) and what the seed's examples use.
pub const DEFAULT_MOTOR_SLIP: f64 = 0.02;

/// How the pinion is driven.
#[derive(Debug, Clone, PartialEq)]
pub enum Drive {
    /// A torque T = T0 + Σ ripples + the seed's rectangular pulsation (see
    /// [`rectangular_pulsation`]), N m. With a constant load it leaves the mean speed free.
    Torque {
        /// Mean torque T0, N m.
        mean: f64,
        /// Harmonic ripples.
        ripple: Vec<Ripple>,
        /// Relative amplitude a of the rectangular pulsation at the mesh frequency (0: none).
        pulsation: f64,
    },
    /// A motor with a linear torque–speed line through the rated point (ω_r, T_r) and the
    /// synchronous speed ω_s = ω_r/(1 − slip): T = T_r (ω_s − ω_c)/(ω_s − ω_r), acting on the
    /// pinion. It holds the mean speed near ω_r and delivers T_r there (the seed's drive,
    /// SPEC §0). The speed it sees is the rigid-body speed ω_c of the pair
    /// ([`rigid_body_speed`]), not the pinion's instantaneous ω1: a real motor reaches the
    /// pinion through its rotor inertia and a coupling, which filter the mesh-frequency
    /// vibration out of what its torque responds to. Fed back on ω1, the line's slope
    /// T_r/(ω_s − ω_r) (50.7 N m s for the seed's 130 N m at 2 % slip) would act as a torsional
    /// damper far stronger than the pinion's inertia at kHz, hold the pinion still, and make
    /// the mesh ring at about half of √(k/m_e)/2π, heavily damped.
    Motor {
        /// Rated torque T_r, N m.
        rated_torque: f64,
        /// Rated speed ω_r, rad/s.
        rated_speed: f64,
        /// Slip at the rated point, (ω_s − ω_r)/ω_s, in (0, 1).
        slip: f64,
    },
    /// A prescribed constant pinion speed (an infinitely stiff speed control), rad/s. The drive
    /// torque is then whatever keeps ω̇1 = 0.
    Speed {
        /// Pinion speed, rad/s.
        speed: f64,
    },
}

/// How the gear is loaded (the output torque T_out in the gear's driven sense).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Load {
    /// Constant torque, N m (the seed: M_p2 = i·M_p1).
    Torque {
        /// Output torque, N m.
        torque: f64,
    },
    /// T = T_n ω2/ω_n: a viscous brake through the nominal point.
    Viscous {
        /// Torque at the nominal speed, N m.
        torque: f64,
        /// Nominal gear speed, rad/s.
        speed: f64,
    },
    /// T = T_n (ω2/ω_n)|ω2/ω_n|: a fan or propeller through the nominal point.
    Quadratic {
        /// Torque at the nominal speed, N m.
        torque: f64,
        /// Nominal gear speed, rad/s.
        speed: f64,
    },
}

/// The seed's rectangular torque pulsation (its Eq. 9: the torque is carried by a "pulsating
/// rectangular" force, one pair or two), as a zero-mean square wave in the pinion angle with the
/// mesh period: r = 1 − d during the first d·φ_p of each angular pitch φ_p (double contact,
/// d = ε_α − 1) and −d for the rest, so that its mean is zero. Its jumps fall on the mesh
/// events (pair entry at 0, pair exit at d·φ_p).
pub fn rectangular_pulsation(theta1: f64, angular_pitch: f64, duty: f64) -> f64 {
    let phase = (theta1 / angular_pitch).rem_euclid(1.0);
    if phase < duty {
        1.0 - duty
    } else {
        -duty
    }
}

impl Drive {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        match self {
            Drive::Torque { mean, ripple, pulsation } => {
                finite("drive torque", *mean)?;
                for r in ripple {
                    finite("torque ripple amplitude", r.amplitude)?;
                    finite("torque ripple order", r.order)?;
                }
                finite("torque pulsation", *pulsation)
            }
            Drive::Motor { rated_torque, rated_speed, slip } => {
                finite("motor rated torque", *rated_torque)?;
                require_positive("motor rated speed", *rated_speed)?;
                if !(*slip > 0.0 && *slip < 1.0) {
                    return Err(Error::InvalidParameter {
                        name: "motor slip",
                        value: *slip,
                        rule: "must lie strictly between 0 and 1 (induction motors: 0.01–0.05)",
                    });
                }
                Ok(())
            }
            Drive::Speed { speed } => require_positive("prescribed pinion speed", *speed),
        }
    }

    /// Drive torque T_in at pinion angle θ1, N m, with `omega` the speed the drive sees (for
    /// [`Drive::Motor`] the rigid-body speed ω_c; for [`Drive::Speed`]: 0, the model computes
    /// the reaction). `angular_pitch` and `duty` define the pulsation.
    #[inline]
    pub fn torque(&self, theta1: f64, omega: f64, angular_pitch: f64, duty: f64) -> f64 {
        match self {
            Drive::Torque { mean, .. } => self.torque_with_mean(*mean, theta1, angular_pitch, duty),
            Drive::Motor { rated_torque, rated_speed, slip } => {
                motor_torque(*rated_torque, *rated_speed, *slip, omega)
            }
            Drive::Speed { .. } => 0.0,
        }
    }

    /// The rate b/J (1/s) at which a motor pulls a speed deviation of the rigid-body rotation
    /// of inertia `inertia` (kg m²) back, b the slope of its torque line
    /// ([`motor_line_slope`]); 0 for the other drives.
    pub fn motor_pull_back_rate(&self, inertia: f64) -> f64 {
        match *self {
            Drive::Motor { rated_torque, rated_speed, slip } => {
                motor_line_slope(rated_torque, rated_speed, slip).abs() / inertia
            }
            _ => 0.0,
        }
    }

    /// The nominal pinion torque: the mean of `Torque`, the rated torque of `Motor`, 0 for
    /// `Speed` (N m).
    pub fn nominal_torque(&self) -> f64 {
        match self {
            Drive::Torque { mean, .. } => *mean,
            Drive::Motor { rated_torque, .. } => *rated_torque,
            Drive::Speed { .. } => 0.0,
        }
    }

    /// [`Drive::torque`] of a `Torque` drive with its mean replaced by `mean` (an operating
    /// profile's torque), N m; the other drives as [`Drive::torque`] at ω = 0.
    #[inline]
    pub fn torque_with_mean(&self, mean: f64, theta1: f64, angular_pitch: f64, duty: f64) -> f64 {
        match self {
            Drive::Torque { ripple, pulsation, .. } => {
                let mut t = mean;
                for r in ripple {
                    t += r.amplitude * (r.order * theta1 + r.phase).sin();
                }
                if *pulsation != 0.0 {
                    t += pulsation * mean * rectangular_pulsation(theta1, angular_pitch, duty);
                }
                t
            }
            other => other.torque(theta1, 0.0, angular_pitch, duty),
        }
    }

    /// The nominal pinion speed this drive runs at (given for the others), rad/s.
    pub fn prescribed_speed(&self) -> Option<f64> {
        match self {
            Drive::Speed { speed } => Some(*speed),
            _ => None,
        }
    }

    /// Whether the drive torque jumps at the mesh events (the rectangular pulsation).
    pub fn has_pulsation(&self) -> bool {
        matches!(self, Drive::Torque { pulsation, .. } if *pulsation != 0.0)
    }

    /// Period of the slowest ripple, for documentation of the run, s (None: no ripple).
    pub fn ripple_period(&self, omega1: f64) -> Option<f64> {
        match self {
            Drive::Torque { ripple, .. } => {
                ripple.iter().map(|r| TAU / (r.order.abs() * omega1)).reduce(f64::max)
            }
            _ => None,
        }
    }
}

/// Rigid-body speed of the pair seen from the pinion, rad/s:
/// ω_c = (J1 ω1 + J2 (rb1/rb2) ω2) / (J1 + J2 (rb1/rb2)²).
/// The numerator is the pair's angular momentum reflected to the pinion; the mesh force
/// changes it by −rb1 N + (rb1/rb2) rb2 N = 0, so ω_c carries none of the mesh vibration
/// (it is the mass-weighted rigid mode, orthogonal to the mesh mode) and equals ω1 in rigid
/// rotation (ω2 = ω1 rb1/rb2). Returns the weights [w1, w2] with ω_c = w1 ω1 + w2 ω2.
pub fn rigid_body_speed_weights(inertia: [f64; 2], base_radius: [f64; 2]) -> [f64; 2] {
    let ratio = base_radius[0] / base_radius[1];
    let reflected = reflected_inertia(inertia, base_radius);
    [inertia[0] / reflected, inertia[1] * ratio / reflected]
}

/// The pair's inertia reflected to the pinion, J1 + J2 (rb1/rb2)² (kg m²): the inertia of the
/// rigid-body rotation the drive turns.
#[inline]
pub fn reflected_inertia(inertia: [f64; 2], base_radius: [f64; 2]) -> f64 {
    let ratio = base_radius[0] / base_radius[1];
    inertia[0] + inertia[1] * ratio * ratio
}

/// ω_c = w1 ω1 + w2 ω2 with the weights of [`rigid_body_speed_weights`], rad/s.
pub fn rigid_body_speed(inertia: [f64; 2], base_radius: [f64; 2], omega: [f64; 2]) -> f64 {
    let [w1, w2] = rigid_body_speed_weights(inertia, base_radius);
    w1 * omega[0] + w2 * omega[1]
}

/// The slope of the motor's torque–speed line of [`motor_torque`], b = −dT/dω =
/// T_r/(ω_s − ω_r) with ω_s = ω_r/(1 − s), N m s. With J the inertia it turns, b/J (1/s) is
/// the rate at which the motor pulls a speed deviation back: it grows as 1/ω_r, so a motor
/// drive at a very low speed is a very stiff system.
#[inline]
pub fn motor_line_slope(rated_torque: f64, rated_speed: f64, slip: f64) -> f64 {
    let synchronous = rated_speed / (1.0 - slip);
    rated_torque / (synchronous - rated_speed)
}

/// Torque of a motor with a linear torque–speed line, T = T_r (ω_s − ω)/(ω_s − ω_r) with
/// ω_s = ω_r/(1 − s) (the linear part of an induction motor's characteristic), N m.
#[inline]
pub fn motor_torque(rated_torque: f64, rated_speed: f64, slip: f64, omega: f64) -> f64 {
    let synchronous = rated_speed / (1.0 - slip);
    rated_torque * (synchronous - omega) / (synchronous - rated_speed)
}

impl Load {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Load::Torque { torque } => finite("load torque", torque),
            Load::Viscous { torque, speed } | Load::Quadratic { torque, speed } => {
                finite("load torque", torque)?;
                require_positive("load nominal speed", speed)
            }
        }
    }

    /// The same load with its (nominal) torque replaced, N m (an operating profile's).
    pub fn with_torque(self, torque: f64) -> Load {
        match self {
            Load::Torque { .. } => Load::Torque { torque },
            Load::Viscous { speed, .. } => Load::Viscous { torque, speed },
            Load::Quadratic { speed, .. } => Load::Quadratic { torque, speed },
        }
    }

    /// Output torque T_out at gear speed ω2, N m.
    #[inline]
    pub fn torque(&self, omega2: f64) -> f64 {
        match *self {
            Load::Torque { torque } => torque,
            Load::Viscous { torque, speed } => torque * omega2 / speed,
            Load::Quadratic { torque, speed } => {
                let r = omega2 / speed;
                torque * r * r.abs()
            }
        }
    }
}

fn finite(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidParameter { name, value, rule: "must be a finite number" })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_motor_delivers_rated_torque_at_rated_speed_and_zero_at_synchronous() {
        let (tr, wr, s) = (130.0, 125.0, 0.02);
        assert!((motor_torque(tr, wr, s, wr) - tr).abs() < 1e-12);
        assert!(motor_torque(tr, wr, s, wr / (1.0 - s)).abs() < 1e-9);
        // Slope −T_r/(ω_s − ω_r): a 1 % speed drop raises the torque by (1 − s)/s %.
        let up = motor_torque(tr, wr, s, 0.99 * wr) / tr - 1.0;
        assert!((up - 0.01 * (1.0 - s) / s).abs() < 1e-12);
    }

    #[test]
    fn the_pulsation_has_zero_mean_and_jumps_at_the_contact_boundaries() {
        let (phi, d) = (0.33, 0.61);
        let n = 100_000;
        let mean: f64 =
            (0..n).map(|i| rectangular_pulsation((i as f64 + 0.5) / n as f64 * phi, phi, d)).sum();
        assert!((mean / n as f64).abs() < 1e-4);
        assert_eq!(rectangular_pulsation(0.0, phi, d), 1.0 - d);
        assert_eq!(rectangular_pulsation(0.999 * d * phi, phi, d), 1.0 - d);
        assert_eq!(rectangular_pulsation(1.001 * d * phi, phi, d), -d);
    }

    #[test]
    fn loads_pass_through_the_nominal_point() {
        for l in [Load::Viscous { torque: 10.0, speed: 5.0 }, Load::Quadratic { torque: 10.0, speed: 5.0 }] {
            assert!((l.torque(5.0) - 10.0).abs() < 1e-12);
        }
        assert!((Load::Quadratic { torque: 10.0, speed: 5.0 }.torque(10.0) - 40.0).abs() < 1e-12);
        assert!((Load::Viscous { torque: 10.0, speed: 5.0 }.torque(10.0) - 20.0).abs() < 1e-12);
    }
}
