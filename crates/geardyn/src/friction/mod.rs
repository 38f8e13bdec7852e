//! Tooth-flank friction (SPEC §4): sliding kinematics of a pair and the friction coefficient.
//!
//! Sign convention (SPEC §4–5.1): the sliding velocity of a pair at s is
//! v_s = ω1 s − ω2 (L − s) (the pinion's flank speed minus the gear's, both taken along the
//! common tangent, with ρ1 = s and ρ2 = L − s the radii of curvature of the involutes). The
//! friction force μ λ N with λ = sgn(v_s) acts on the pinion against its sliding, torque
//! −μ λ N s, and on the gear with it, torque +μ λ N (L − s); its power loss is μ N |v_s|.
//!
//! One concept per file: [`kinematics`] (flank speeds, Hertz line contact), [`lubricant`]
//! (oil properties), the coefficient models [`xu_kahraman`], [`ehl_shear`], [`iso_tr_14179`],
//! [`loss`] (forces, torques, power, the loss factor H_V) and [`quasi_static`] (the seed's
//! Fig. 3–4 engagement at constant speed and torque).

pub mod ehl_shear;
pub mod iso_tr_14179;
pub mod kinematics;
pub mod loss;
pub mod lubricant;
pub mod quasi_static;
pub mod xu_kahraman;

pub use ehl_shear::EhlShear;
pub use iso_tr_14179::IsoTr14179;
pub use kinematics::FlankContact;
pub use loss::{pair_friction, PairFriction};
pub use lubricant::Lubricant;
pub use quasi_static::QuasiStatic;
pub use xu_kahraman::XuKahraman;

use crate::error::{require_positive, Error, Result};
use crate::geometry::Geometry;

/// The state of one pair in contact, as the friction-coefficient models need it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PairContact {
    /// Contact position on the LOA, m from T1.
    pub s: f64,
    /// Radii of curvature of the pinion and gear flanks at the contact, ρ1 = s, ρ2 = L − s, m.
    pub radius_of_curvature: [f64; 2],
    /// Angular speeds of pinion and gear (each in its own driven sense), rad/s.
    pub omega: [f64; 2],
    /// Normal force carried by the pair, N (≥ 0).
    pub normal_force: f64,
}

impl PairContact {
    /// The pair at `s` on a line of action of length `line_of_action`.
    pub fn new(s: f64, line_of_action: f64, omega: [f64; 2], normal_force: f64) -> PairContact {
        PairContact { s, radius_of_curvature: [s, line_of_action - s], omega, normal_force }
    }

    /// Sliding velocity v_s = ω1 ρ1 − ω2 ρ2, m/s (SPEC §4).
    pub fn sliding_velocity(&self) -> f64 {
        sliding_velocity(self.omega, self.radius_of_curvature)
    }
}

/// Sliding velocity v_s = ω1 ρ1 − ω2 ρ2 of the flanks, m/s; zero at the pitch point (SPEC §4).
pub fn sliding_velocity(omega: [f64; 2], radius_of_curvature: [f64; 2]) -> f64 {
    omega[0] * radius_of_curvature[0] - omega[1] * radius_of_curvature[1]
}

/// Friction direction λ: sgn(v_s), or tanh(v_s / v_ε) when smoothed with v_ε > 0 (SPEC §4).
pub fn friction_direction(sliding_velocity: f64, smoothing: Option<f64>) -> f64 {
    match smoothing {
        Some(v_eps) if v_eps > 0.0 => (sliding_velocity / v_eps).tanh(),
        _ => {
            if sliding_velocity > 0.0 {
                1.0
            } else if sliding_velocity < 0.0 {
                -1.0
            } else {
                0.0
            }
        }
    }
}

/// How the friction coefficient of a pair is obtained (`[friction] model`).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum FrictionModel {
    /// No flank friction.
    #[default]
    None,
    /// Constant μ (Coulomb). The seed's Fig. 4 uses 0.5 for illustration; real gears 0.03–0.1.
    Coulomb {
        /// Friction coefficient μ.
        mu: f64,
    },
    /// Xu, Kahraman et al. 2007 EHL regression, μ(SR, P_h, ν0, S, V_e, R) per pair.
    XuKahraman {
        /// Flank contact and oil data.
        model: XuKahraman,
    },
    /// The seed's Eq. 11: oil-film shear over the Hertz width with limiting shear, per pair.
    EhlShear {
        /// Flank contact and oil.
        model: EhlShear,
    },
    /// ISO/TR 14179-2 mean coefficient: one μ for the mesh at the nominal operating point.
    IsoTr14179 {
        /// The coefficient and the nominal quantities it came from.
        model: IsoTr14179,
    },
}

impl FrictionModel {
    /// Friction coefficient μ ≥ 0 of a pair.
    #[inline]
    pub fn coefficient(&self, pair: &PairContact) -> f64 {
        match self {
            FrictionModel::None => 0.0,
            FrictionModel::Coulomb { mu } => *mu,
            FrictionModel::XuKahraman { model } => model.coefficient(pair),
            FrictionModel::EhlShear { model } => model.coefficient(pair),
            FrictionModel::IsoTr14179 { model } => model.mu,
        }
    }

    /// Whether the model produces any friction.
    pub fn is_none(&self) -> bool {
        matches!(self, FrictionModel::None)
    }

    /// Constant μ, checked: finite and ≥ 0.
    pub fn coulomb(mu: f64) -> Result<FrictionModel> {
        let model = FrictionModel::Coulomb { mu };
        model.validate()?;
        Ok(model)
    }

    /// Xu–Kahraman for a flank contact and a lubricant, checked.
    pub fn xu_kahraman(flank: FlankContact, lubricant: &Lubricant) -> Result<FrictionModel> {
        Ok(FrictionModel::XuKahraman { model: XuKahraman::new(flank, lubricant)? })
    }

    /// Film shear (seed Eq. 11) for a flank contact and a lubricant, checked.
    pub fn ehl_shear(flank: FlankContact, lubricant: &Lubricant) -> Result<FrictionModel> {
        Ok(FrictionModel::EhlShear { model: EhlShear::new(flank, lubricant)? })
    }

    /// ISO/TR 14179-2 mean coefficient of a geometry at an operating point, checked.
    pub fn iso_tr_14179(
        geometry: &Geometry,
        operating: &OperatingPoint,
        lubricant: &Lubricant,
    ) -> Result<FrictionModel> {
        Ok(FrictionModel::IsoTr14179 { model: IsoTr14179::new(geometry, operating, lubricant)? })
    }

    /// Checks a model built directly from its variant (the constructors above check already).
    pub fn validate(&self) -> Result<()> {
        match self {
            FrictionModel::None => Ok(()),
            FrictionModel::Coulomb { mu } | FrictionModel::IsoTr14179 { model: IsoTr14179 { mu, .. } } => {
                if mu.is_finite() && *mu >= 0.0 {
                    Ok(())
                } else {
                    Err(Error::InvalidFrictionCoefficient { value: *mu })
                }
            }
            FrictionModel::XuKahraman { model } => {
                FlankContact::new(model.flank.face_width, model.flank.equivalent_modulus)?;
                let oil = Lubricant {
                    dynamic_viscosity: model.viscosity,
                    roughness: model.roughness,
                    ..Lubricant::default()
                };
                oil.validate()
            }
            FrictionModel::EhlShear { model } => {
                FlankContact::new(model.flank.face_width, model.flank.equivalent_modulus)?;
                model.lubricant.validate()
            }
        }
    }

    /// The model's case-file name (`[friction] model`).
    pub fn name(&self) -> &'static str {
        match self {
            FrictionModel::None => "none",
            FrictionModel::Coulomb { .. } => "coulomb",
            FrictionModel::XuKahraman { .. } => "xu_kahraman",
            FrictionModel::EhlShear { .. } => "ehl_shear",
            FrictionModel::IsoTr14179 { .. } => "iso_tr_14179",
        }
    }
}

/// The nominal operating point of a mesh: constant pinion speed and drive torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatingPoint {
    /// Pinion speed ω1, rad/s (> 0).
    pub pinion_speed: f64,
    /// Drive torque on the pinion T1, N m (> 0).
    pub pinion_torque: f64,
}

impl OperatingPoint {
    /// Checks ω1 > 0 and T1 > 0.
    pub fn validate(&self) -> Result<()> {
        require_positive("pinion speed", self.pinion_speed)?;
        require_positive("pinion torque", self.pinion_torque)
    }

    /// Rigid-mesh speeds [ω1, ω2 = ω1 z1/z2], rad/s.
    pub fn speeds(&self, geometry: &Geometry) -> [f64; 2] {
        [self.pinion_speed, self.pinion_speed / geometry.gear_ratio]
    }

    /// Input power P_in = T1 ω1, W.
    pub fn input_power(&self) -> f64 {
        self.pinion_torque * self.pinion_speed
    }
}

/// Bearing friction torque of the seed (M_tr): T_b = μ_b r_b |F| sgn(ω), N m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingFriction {
    /// Bearing friction coefficient μ_b.
    pub coefficient: f64,
    /// Friction radius of the bearing r_b, m.
    pub radius: f64,
}

impl BearingFriction {
    /// A bearing friction with μ_b ≥ 0 and r_b > 0, checked.
    pub fn new(coefficient: f64, radius: f64) -> Result<BearingFriction> {
        let b = BearingFriction { coefficient, radius };
        b.validate()?;
        Ok(b)
    }

    /// Checks μ_b finite and ≥ 0, r_b > 0.
    pub fn validate(&self) -> Result<()> {
        if !(self.coefficient.is_finite() && self.coefficient >= 0.0) {
            return Err(Error::InvalidFrictionCoefficient { value: self.coefficient });
        }
        require_positive("bearing friction radius", self.radius)
    }

    /// T_b = μ_b r_b |F| sgn(ω) for a bearing load F (N) and shaft speed ω (rad/s), N m.
    pub fn torque(&self, bearing_load: f64, omega: f64) -> f64 {
        self.coefficient * self.radius * bearing_load.abs() * friction_direction(omega, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sliding_reverses_at_the_pitch_point() {
        // Pitch point: ω1 ρ1 = ω2 ρ2, i.e. s_P/(L − s_P) = ω2/ω1 = z1/z2.
        let (l, w1, z1, z2) = (0.036254, 125.66, 19.0, 34.0);
        let w2 = w1 * z1 / z2;
        let s_p = l * z1 / (z1 + z2);
        let v = |s: f64| PairContact::new(s, l, [w1, w2], 100.0).sliding_velocity();
        assert!(v(s_p).abs() < 1e-12);
        assert!(v(s_p - 1e-4) < 0.0 && v(s_p + 1e-4) > 0.0);
    }

    #[test]
    fn direction_is_sign_or_smoothed_sign() {
        assert_eq!(friction_direction(0.3, None), 1.0);
        assert_eq!(friction_direction(-0.3, None), -1.0);
        assert_eq!(friction_direction(0.0, None), 0.0);
        assert!((friction_direction(0.01, Some(0.01)) - 1f64.tanh()).abs() < 1e-15);
    }
}
