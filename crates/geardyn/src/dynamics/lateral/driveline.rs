//! The drive line (SPEC §5.2, `[driveline]`): a motor inertia J_m on a torsional input shaft to
//! the pinion and a load inertia J_l on an output shaft from the gear (the layouts of Chaari,
//! Fakhfakh & Haddar 2009, Eur. J. Mech. A 28:461, and Luo et al. 2019, Mech. Syst. Signal
//! Process. 119:155). With it the drive acts on the motor and the load on the load inertia:
//!
//! ```text
//!   J_m θ̈_m = T_in − T_s1,            T_s1 = k_s1 (θ_m − θ1) + c_s1 (ω_m − ω1)
//!   J1 θ̈1   = T_s1 − rb1 Σ N_j − …
//!   J2 θ̈2   = rb2 Σ N_j + … − T_s2,   T_s2 = k_s2 (θ2 − θ_l) + c_s2 (ω2 − ω_l)
//!   J_l θ̈_l = T_s2 − T_out(ω_l)
//! ```
//!
//! θ_m in the pinion's sense, θ_l in the gear's. A motor drive then responds to its own rotor
//! speed ω_m (the rotor inertia and the shaft filter the mesh vibration, which is what the
//! torsional model's rigid-body speed stands for without a drive line); a speed drive holds ω_m.

use crate::error::{Error, Result};

/// Motor and load inertias on torsional shafts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveLine {
    /// Motor rotor inertia J_m, kg m². Default 5e-3 (a 4 kW 4-pole induction motor: 0.01–0.02;
    /// a 1–2 kW one 3e-3–6e-3). Range: finite, > 0.
    pub motor_inertia: f64,
    /// Input shaft (and coupling) torsional stiffness k_s1, N m/rad. Default 1e4
    /// (a 25 mm steel shaft of 0.3 m: G π d⁴/(32 ℓ) = 1.0e4). Range: finite, > 0.
    pub input_shaft_stiffness: f64,
    /// Input shaft torsional damping c_s1, N m s/rad. Default 1.0. Range: finite, ≥ 0.
    pub input_shaft_damping: f64,
    /// Load inertia J_l, kg m². Default 2e-2. Range: finite, > 0.
    pub load_inertia: f64,
    /// Output shaft torsional stiffness k_s2, N m/rad. Default 3e4 (a 30 mm shaft of 0.2 m).
    /// Range: finite, > 0.
    pub output_shaft_stiffness: f64,
    /// Output shaft torsional damping c_s2, N m s/rad. Default 2.0. Range: finite, ≥ 0.
    pub output_shaft_damping: f64,
}

impl Default for DriveLine {
    fn default() -> Self {
        DriveLine {
            motor_inertia: 5e-3,
            input_shaft_stiffness: 1e4,
            input_shaft_damping: 1.0,
            load_inertia: 2e-2,
            output_shaft_stiffness: 3e4,
            output_shaft_damping: 2.0,
        }
    }
}

impl DriveLine {
    /// Checks the ranges of the doc comments.
    pub fn validate(&self) -> Result<()> {
        let positive = [
            ("drive-line motor inertia", self.motor_inertia),
            ("drive-line input shaft stiffness", self.input_shaft_stiffness),
            ("drive-line load inertia", self.load_inertia),
            ("drive-line output shaft stiffness", self.output_shaft_stiffness),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(Error::InvalidParameter { name, value, rule: "must be a finite number > 0" });
            }
        }
        for (name, value) in [
            ("drive-line input shaft damping", self.input_shaft_damping),
            ("drive-line output shaft damping", self.output_shaft_damping),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(Error::InvalidParameter { name, value, rule: "must be a finite number ≥ 0" });
            }
        }
        Ok(())
    }

    /// Torque of a torsional shaft T = k (θ_a − θ_b) + c (ω_a − ω_b) transmitted from end a to
    /// end b, N m (k N m/rad, c N m s/rad).
    #[inline]
    pub fn shaft_torque(stiffness: f64, damping: f64, twist: f64, twist_rate: f64) -> f64 {
        stiffness * twist + damping * twist_rate
    }
}
