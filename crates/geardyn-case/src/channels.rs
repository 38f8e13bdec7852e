//! The channels of a run (SPEC §6): one table of names and units that the time-series writers
//! (CSV, NPY), the Python module and `summary.json` → `run.columns` all read. Names are
//! snake_case with the unit as suffix; per pair slot i (engagement number mod ⌈ε_α⌉) three
//! channels follow the fixed ones.

use geardyn::dynamics::{ContactMode, Sample};
use serde::Serialize;

/// One channel: its column name and its SI unit.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Channel {
    /// Column name (snake_case, unit suffix), e.g. `dte_m`.
    pub name: String,
    /// SI unit, e.g. `m`, `rad/s`, `N`; `1` for a count or a code.
    pub unit: &'static str,
    /// What it is, for a reader of the file.
    pub description: &'static str,
}

/// The channels every run has: (name, unit, description), in column order.
pub const FIXED_CHANNELS: &[(&str, &str, &str)] = &[
    ("t_s", "s", "time since the start, settling included"),
    ("theta1_rad", "rad", "pinion angle, in its driven sense"),
    ("theta2_rad", "rad", "gear angle, in its driven sense"),
    ("omega1_rad_s", "rad/s", "pinion speed"),
    ("omega2_rad_s", "rad/s", "gear speed"),
    ("alpha1_rad_s2", "rad/s^2", "pinion angular acceleration"),
    ("alpha2_rad_s2", "rad/s^2", "gear angular acceleration"),
    ("dte_m", "m", "dynamic transmission error rb1 θ1 − rb2 θ2 − e"),
    ("dte_rate_m_s", "m/s", "rate of the dynamic transmission error"),
    ("k_n_per_m", "N/m", "mesh stiffness"),
    ("mesh_force_n", "N", "mesh force Σ N_j"),
    ("pairs", "1", "tooth pairs on the path of contact"),
    ("contact", "1", "1 drive flanks, 0 apart, −1 back flanks"),
    ("friction_torque1_nm", "N m", "flank friction torque on the pinion"),
    ("friction_torque2_nm", "N m", "flank friction torque on the gear"),
    ("drive_torque_nm", "N m", "drive torque"),
    ("load_torque_nm", "N m", "load torque"),
];

/// The per-slot channels: (name pattern with `{i}`, unit, description).
pub const SLOT_CHANNELS: &[(&str, &str, &str)] = &[
    ("mu_slot{i}", "1", "friction coefficient of the pair in slot i (NaN while empty)"),
    ("v_s_slot{i}_m_s", "m/s", "sliding velocity of the pair in slot i (NaN while empty)"),
    ("force_slot{i}_n", "N", "normal force of the pair in slot i"),
];

/// The channels of a mesh with `slots` pair slots, in column order.
pub fn channels(slots: usize) -> Vec<Channel> {
    let fixed = FIXED_CHANNELS.iter().map(|&(name, unit, description)| Channel {
        name: name.to_string(),
        unit,
        description,
    });
    let slot = (0..slots).flat_map(|i| {
        SLOT_CHANNELS.iter().map(move |&(pattern, unit, description)| Channel {
            name: pattern.replace("{i}", &i.to_string()),
            unit,
            description,
        })
    });
    fixed.chain(slot).collect()
}

/// Column names for a mesh with `slots` pair slots.
pub fn columns(slots: usize) -> Vec<String> {
    channels(slots).into_iter().map(|c| c.name).collect()
}

/// Contact state as a number: 1 drive flanks, 0 apart, −1 back flanks.
pub fn contact_code(mode: ContactMode) -> f64 {
    match mode {
        ContactMode::Drive => 1.0,
        ContactMode::Separated => 0.0,
        ContactMode::Back => -1.0,
    }
}

/// The values of one row, in the order of [`channels`].
pub fn row(s: &Sample, slots: usize, out: &mut Vec<f64>) {
    out.clear();
    let m = &s.mesh;
    out.extend_from_slice(&[
        s.t,
        s.theta[0],
        s.theta[1],
        s.omega[0],
        s.omega[1],
        m.acceleration[0],
        m.acceleration[1],
        m.dte,
        m.dte_rate,
        m.stiffness,
        m.mesh_force,
        m.contacts.len as f64,
        contact_code(m.mode),
        m.friction_torque[0],
        m.friction_torque[1],
        m.drive_torque,
        m.load_torque,
    ]);
    for i in 0..slots {
        out.extend_from_slice(&[s.mu_slot[i], s.sliding_slot[i], s.force_slot[i]]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_carry_units_and_slots() {
        let c = columns(2);
        assert_eq!(c[0], "t_s");
        assert!(c.contains(&"dte_m".to_string()) && c.contains(&"v_s_slot1_m_s".to_string()));
        assert_eq!(c.len(), 17 + 6);
        let ch = channels(1);
        assert_eq!(ch.iter().find(|c| c.name == "mesh_force_n").unwrap().unit, "N");
        assert_eq!(ch.last().unwrap().name, "force_slot0_n");
    }
}
