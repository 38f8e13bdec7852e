//! Bearing supports of the lateral-torsional model (SPEC §5.2): a linear spring and damper per
//! wheel between its centre and the housing, with a horizontal and a vertical principal axis,
//! expressed in the line-of-action frame the model's coordinates use.
//!
//! Frames. The model's frame has y along the line of action (from T1 toward T2, the sense in
//! which the mesh force pushes the gear) and x perpendicular to it, e_x = e_y turned by +90°
//! (the off-line-of-action direction, where flank friction acts: on the pinion along +x with
//! λ = +1). The line of action makes the angle φ with the horizontal (`[pair] orientation_deg`),
//! so the housing components of a vector (x, y) are
//!
//! ```text
//!   h = −x sin φ + y cos φ,   v = x cos φ + y sin φ,     [h v]ᵀ = R [x y]ᵀ,  R = Rᵀ = R⁻¹,
//! ```
//!
//! and a bearing of principal stiffnesses k_h, k_v acts in the model's frame with
//! K = R diag(k_h, k_v) R: K_xx = k_h sin²φ + k_v cos²φ, K_yy = k_h cos²φ + k_v sin²φ,
//! K_xy = (k_v − k_h) sin φ cos φ (Kahraman & Singh 1990, J. Sound Vib. 142:49; the same
//! rotation for the damping). Isotropic bearings give K = k I in any frame.
//!
//! Magnitudes: the radial stiffness of a deep-groove ball bearing of a small gearbox (bore
//! 25–35 mm) at a radial load of 1–2 kN is 1e8–3e8 N/m (Hertz point contacts of the most loaded
//! ball, Palmgren's load–deflection relation; Harris & Kotzalas 2006, *Rolling Bearing
//! Analysis*, 5th ed., vol. 1 ch. 8), so a wheel on two such bearings sits on 2e8–6e8 N/m.

use crate::error::{Error, Result};

/// The bearing support of one wheel, in the housing frame (h horizontal, v vertical).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingSupport {
    /// Horizontal stiffness k_h, N/m. Default 3e8 (two ball bearings, see the module doc).
    /// Range: finite, > 0.
    pub stiffness_h: f64,
    /// Vertical stiffness k_v, N/m. Default 3e8. Range: finite, > 0.
    pub stiffness_v: f64,
    /// Horizontal damping c_h, N s/m. Default 2000 (ζ ≈ 0.04 for the seed's pinion of 0.71 kg
    /// on 3e8 N/m; rolling bearings 0.01–0.1). Range: finite, ≥ 0.
    pub damping_h: f64,
    /// Vertical damping c_v, N s/m. Default 2000. Range: finite, ≥ 0.
    pub damping_v: f64,
}

impl Default for BearingSupport {
    fn default() -> Self {
        BearingSupport::isotropic(3e8, 2000.0)
    }
}

impl BearingSupport {
    /// The same stiffness (N/m) and damping (N s/m) in every direction.
    pub fn isotropic(stiffness: f64, damping: f64) -> BearingSupport {
        BearingSupport {
            stiffness_h: stiffness,
            stiffness_v: stiffness,
            damping_h: damping,
            damping_v: damping,
        }
    }

    /// Checks the ranges of the doc comments.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in [
            ("bearing stiffness (horizontal)", self.stiffness_h),
            ("bearing stiffness (vertical)", self.stiffness_v),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(Error::InvalidParameter {
                    name,
                    value,
                    rule: "must be a finite stiffness > 0 N/m (rolling bearings: 1e8–1e9)",
                });
            }
        }
        for (name, value) in
            [("bearing damping (horizontal)", self.damping_h), ("bearing damping (vertical)", self.damping_v)]
        {
            if !(value.is_finite() && value >= 0.0) {
                return Err(Error::InvalidParameter {
                    name,
                    value,
                    rule: "must be a finite damping ≥ 0 N s/m",
                });
            }
        }
        Ok(())
    }

    /// Stiffness matrix in the line-of-action frame [K_xx, K_xy, K_yy], N/m, for a line of
    /// action at φ (rad) from the horizontal (module doc).
    pub fn stiffness_matrix(&self, orientation: f64) -> [f64; 3] {
        principal_to_line_of_action(self.stiffness_h, self.stiffness_v, orientation)
    }

    /// Damping matrix in the line-of-action frame [C_xx, C_xy, C_yy], N s/m.
    pub fn damping_matrix(&self, orientation: f64) -> [f64; 3] {
        principal_to_line_of_action(self.damping_h, self.damping_v, orientation)
    }
}

/// R diag(a_h, a_v) R of the module doc as [xx, xy, yy].
fn principal_to_line_of_action(h: f64, v: f64, orientation: f64) -> [f64; 3] {
    let (s, c) = orientation.sin_cos();
    [h * s * s + v * c * c, (v - h) * s * c, h * c * c + v * s * s]
}

/// The housing components (h, v) of a vector (x, y) of the line-of-action frame, for a line of
/// action at φ from the horizontal: h = −x sin φ + y cos φ, v = x cos φ + y sin φ.
#[inline]
pub fn to_housing(xy: [f64; 2], orientation_sin_cos: (f64, f64)) -> [f64; 2] {
    let (s, c) = orientation_sin_cos;
    [-xy[0] * s + xy[1] * c, xy[0] * c + xy[1] * s]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_of_action_matrix_rotates_the_principal_stiffnesses() {
        let b = BearingSupport { stiffness_h: 2e8, stiffness_v: 5e8, damping_h: 0.0, damping_v: 0.0 };
        // φ = 0: the LOA is horizontal, y = h and x = v.
        let k = b.stiffness_matrix(0.0);
        assert!((k[0] - 5e8).abs() < 1e-6 && k[1].abs() < 1e-6 && (k[2] - 2e8).abs() < 1e-6);
        // Invariants: trace and determinant of K do not depend on the frame.
        let k = b.stiffness_matrix(0.37);
        assert!((k[0] + k[2] - 7e8).abs() < 1e-3);
        assert!(((k[0] * k[2] - k[1] * k[1]) / 1e16 - 10.0).abs() < 1e-9);
        // The force −K u, turned to the housing, is −diag(k_h, k_v) of the turned u.
        let (u, phi): ([f64; 2], f64) = ([1e-6, -2e-6], 0.37);
        let f = [-(k[0] * u[0] + k[1] * u[1]), -(k[1] * u[0] + k[2] * u[1])];
        let (fh, uh) = (to_housing(f, phi.sin_cos()), to_housing(u, phi.sin_cos()));
        assert!((fh[0] + 2e8 * uh[0]).abs() < 1e-9 && (fh[1] + 5e8 * uh[1]).abs() < 1e-9);
    }
}
