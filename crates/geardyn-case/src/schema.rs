//! The case schema (SPEC §7): serde structs in the user's engineering units, and their
//! conversion to the library's SI types. A case comes from TOML text or any serde value (a
//! Python dict) with the same keys. Every section denies unknown keys, so a typo is an
//! error and never silently ignored. Keys not given take the defaults documented on each field.

use geardyn::{BasicRack, GearPair, InertiaMethod, Wheel};
use serde::{Deserialize, Serialize};

use crate::error::InvalidKey;

/// A whole case file.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// One line saying what the case is (shown by `geardyn examples`).
    #[serde(default)]
    pub description: Option<String>,
    /// Pair data: module, rack, backlash.
    #[serde(default)]
    pub pair: PairSection,
    /// Wheel 1, the driver.
    #[serde(default)]
    pub pinion: WheelSection,
    /// Wheel 2, the driven wheel.
    #[serde(default)]
    pub gear: WheelSection,
    /// How the polar inertias are obtained.
    #[serde(default)]
    pub inertia: InertiaSection,
    /// Speed, torque, drive and load.
    #[serde(default)]
    pub operating: OperatingSection,
    /// Mesh stiffness model.
    #[serde(default)]
    pub stiffness: StiffnessSection,
    /// Mesh damping.
    #[serde(default)]
    pub damping: DampingSection,
    /// Tooth-flank friction.
    #[serde(default)]
    pub friction: FrictionSection,
    /// The oil (EHL friction models).
    #[serde(default)]
    pub lubricant: LubricantSection,
    /// Bearing friction.
    #[serde(default)]
    pub bearing: BearingSection,
    /// Tooth faults, any number (`[[fault]]`).
    #[serde(default, rename = "fault")]
    pub faults: Vec<FaultSection>,
    /// Duration, sampling and solver.
    #[serde(default)]
    pub simulation: SimulationSection,
    /// The vibration analysis `simulate` runs on the written record (`summary.json` indicators).
    #[serde(default)]
    pub analysis: AnalysisSection,
    /// Which dynamic model (SPEC §5.2): torsional (default) or lateral-torsional.
    #[serde(default)]
    pub model: ModelSection,
    /// Motor and load inertias on torsional shafts (SPEC §5.2); absent: none.
    #[serde(default)]
    pub driveline: Option<DrivelineSection>,
}

/// `[model]`: the dynamic model (SPEC §5.2).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct ModelSection {
    /// `torsional` (default, SPEC §5.1) or `lateral_torsional` (bearings, SPEC §5.2).
    pub kind: ModelKindName,
}

/// Names of the dynamic models.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelKindName {
    /// The 2-DOF torsional model (rigid bearings).
    #[default]
    Torsional,
    /// q = (x1, y1, θ1, x2, y2, θ2) on bearings.
    LateralTorsional,
}

/// `[driveline]` (SPEC §5.2): every key optional, defaults of `geardyn::dynamics::DriveLine`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct DrivelineSection {
    /// Motor rotor inertia, kg m². Default 5e-3.
    pub motor_inertia_kgm2: Option<f64>,
    /// Input shaft torsional stiffness, N m/rad. Default 1e4.
    pub input_shaft_stiffness_nm_per_rad: Option<f64>,
    /// Input shaft torsional damping, N m s/rad. Default 1.
    pub input_shaft_damping_nm_s_per_rad: Option<f64>,
    /// Load inertia, kg m². Default 2e-2.
    pub load_inertia_kgm2: Option<f64>,
    /// Output shaft torsional stiffness, N m/rad. Default 3e4.
    pub output_shaft_stiffness_nm_per_rad: Option<f64>,
    /// Output shaft torsional damping, N m s/rad. Default 2.
    pub output_shaft_damping_nm_s_per_rad: Option<f64>,
}

/// `[pair]`: data common to both wheels.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct PairSection {
    /// Normal module, mm. Required.
    pub module_mm: Option<f64>,
    /// Pressure angle of the basic rack, degrees. Default 20.
    pub pressure_angle_deg: f64,
    /// Addendum coefficient ha*. Default 1.0 (ISO 53).
    pub addendum_coef: f64,
    /// Dedendum coefficient hf* = ha* + c*. Default 1.25 (ISO 53).
    pub dedendum_coef: f64,
    /// Rack tip radius coefficient ρf*. Default 0.38 (ISO 53 profile A).
    pub rack_tip_radius_coef: f64,
    /// Total backlash along the line of action, mm. Default 0.
    pub backlash_mm: f64,
    /// Angle of the line of action from the horizontal, degrees (lateral-torsional model).
    /// Default: the centres on a horizontal line, the working pressure angle α_w.
    pub orientation_deg: Option<f64>,
}

impl Default for PairSection {
    fn default() -> Self {
        let rack = BasicRack::default();
        PairSection {
            module_mm: None,
            pressure_angle_deg: 20.0,
            addendum_coef: rack.addendum_coef,
            dedendum_coef: rack.dedendum_coef,
            rack_tip_radius_coef: rack.tip_radius_coef,
            backlash_mm: 0.0,
            orientation_deg: None,
        }
    }
}

/// `[pinion]` and `[gear]`: one wheel.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct WheelSection {
    /// Number of teeth. Required.
    pub teeth: Option<i64>,
    /// Profile shift coefficient x. Default 0.
    pub profile_shift: f64,
    /// Face width, mm. Required.
    pub face_width_mm: Option<f64>,
    /// Hub bore diameter, mm. Default 0 (solid blank).
    pub bore_diameter_mm: f64,
    /// Young's modulus, GPa. Default 210 (steel).
    pub youngs_modulus_gpa: f64,
    /// Poisson's ratio. Default 0.3 (steel).
    pub poisson_ratio: f64,
    /// Density, kg/m³. Default 7850 (steel).
    pub density_kg_m3: f64,
    /// Explicit polar moment of inertia, kg m² (overrides `[inertia] method`).
    pub inertia_kgm2: Option<f64>,
    /// Mass for the lateral motion, kg. Default: the blank's (SPEC §2).
    pub mass_kg: Option<f64>,
    /// Isotropic bearing stiffness of the wheel's shaft, N/m (lateral-torsional model).
    /// Default 3e8 (two ball bearings).
    pub bearing_stiffness_n_per_m: Option<f64>,
    /// Horizontal bearing stiffness, N/m (instead of the isotropic key).
    pub bearing_stiffness_h_n_per_m: Option<f64>,
    /// Vertical bearing stiffness, N/m (instead of the isotropic key).
    pub bearing_stiffness_v_n_per_m: Option<f64>,
    /// Isotropic bearing damping, N s/m. Default 2000.
    pub bearing_damping_n_s_per_m: Option<f64>,
    /// Horizontal bearing damping, N s/m.
    pub bearing_damping_h_n_s_per_m: Option<f64>,
    /// Vertical bearing damping, N s/m.
    pub bearing_damping_v_n_s_per_m: Option<f64>,
}

impl Default for WheelSection {
    fn default() -> Self {
        let w = Wheel::default();
        WheelSection {
            teeth: None,
            profile_shift: w.profile_shift,
            face_width_mm: None,
            bore_diameter_mm: 0.0,
            youngs_modulus_gpa: w.youngs_modulus / 1e9,
            poisson_ratio: w.poisson_ratio,
            density_kg_m3: w.density,
            inertia_kgm2: None,
            mass_kg: None,
            bearing_stiffness_n_per_m: None,
            bearing_stiffness_h_n_per_m: None,
            bearing_stiffness_v_n_per_m: None,
            bearing_damping_n_s_per_m: None,
            bearing_damping_h_n_s_per_m: None,
            bearing_damping_v_n_s_per_m: None,
        }
    }
}

/// `[inertia]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct InertiaSection {
    /// `disk` (default: pitch-diameter cylinder less the bore) or `paper` (seed Eq. 5–6).
    pub method: InertiaMethodName,
}

/// Names of the inertia methods.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InertiaMethodName {
    /// Solid cylinder of the pitch diameter less the bore.
    #[default]
    Disk,
    /// The seed's Eq. 5–6 as printed.
    Paper,
}

/// `[operating]`: the operating point.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperatingSection {
    /// Nominal pinion speed, rpm. Required.
    pub speed_rpm: Option<f64>,
    /// Nominal drive torque on the pinion, N m. Required.
    pub torque_nm: Option<f64>,
    /// `motor` (default), `torque` or `speed`.
    pub drive: DriveName,
    /// Slip of the `motor` drive at the rated torque (fraction of the rated speed). Default 0.02.
    pub motor_slip: Option<f64>,
    /// `torque` (default: i·T_in), `viscous` or `quadratic`.
    pub load: LoadName,
    /// Output torque at the nominal speed, N m. Default i·torque_nm (the seed's M_p2 = i·M_p1).
    pub load_torque_nm: Option<f64>,
    /// Amplitude of a harmonic drive-torque ripple, N m (`drive = "torque"` only).
    pub torque_ripple_nm: Option<f64>,
    /// Order of the ripple: cycles per pinion revolution. Default 1.
    pub torque_ripple_order: Option<f64>,
    /// Relative amplitude of the seed's rectangular torque pulsation at the mesh frequency
    /// (`drive = "torque"` only). Default 0.
    pub torque_pulsation: Option<f64>,
}

/// Names of the drives (SPEC §5.3).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DriveName {
    /// Linear torque–speed line through the rated point.
    #[default]
    Motor,
    /// Constant torque (plus ripple).
    Torque,
    /// Prescribed pinion speed.
    Speed,
}

/// Names of the loads (SPEC §5.3).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadName {
    /// Constant output torque i·T_in.
    #[default]
    Torque,
    /// Torque proportional to the gear speed, through the nominal point.
    Viscous,
    /// Torque proportional to the square of the gear speed (fan, propeller).
    Quadratic,
}

/// `[stiffness]`: the mesh stiffness model (SPEC §3).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct StiffnessSection {
    /// Model name. Default `potential_energy`.
    pub model: StiffnessModelName,
    /// Scale the curve to this mean mesh stiffness, N/m.
    pub mean_n_per_m: Option<f64>,
    /// Stiffness of the `constant` model, N/m.
    pub k_n_per_m: Option<f64>,
    /// Single-contact stiffness of the `rectangular` model, N/m.
    pub k_single_n_per_m: Option<f64>,
    /// Double-contact stiffness of the `rectangular` model, N/m.
    pub k_double_n_per_m: Option<f64>,
    /// Include the fillet-foundation compliance in `potential_energy`. Default true.
    pub fillet_foundation: bool,
    /// Tooth form of the potential-energy model (and of the PE ratio `rectangular` takes):
    /// `generated` (default: the rack-cut tooth with its trochoidal fillet) or `classic` (the
    /// seed's involute to the root circle).
    pub tooth_form: Option<ToothFormName>,
    /// CSV file of the `table` model (relative to the case file).
    pub file: Option<String>,
    /// Shape of the `iso6336` stiffness: `constant` (default) or `rectangular`.
    pub shape: Option<IsoShapeName>,
}

impl Default for StiffnessSection {
    fn default() -> Self {
        StiffnessSection {
            model: StiffnessModelName::PotentialEnergy,
            mean_n_per_m: None,
            k_n_per_m: None,
            k_single_n_per_m: None,
            k_double_n_per_m: None,
            fillet_foundation: true,
            tooth_form: None,
            file: None,
            shape: None,
        }
    }
}

/// Names of the stiffness models.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StiffnessModelName {
    /// Constant k.
    Constant,
    /// The seed's square wave.
    Rectangular,
    /// Potential-energy method (default).
    #[default]
    PotentialEnergy,
    /// ISO 6336-1 method B.
    Iso6336,
    /// Read from a CSV file.
    Table,
}

/// `[damping]`: mesh damping (SPEC §5.1).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct DampingSection {
    /// Damping ratio ζ of the mesh mode. Default 0.08 (the seed's `c`, SPEC §0).
    pub ratio: f64,
    /// `proportional` (default: c_j = c k_j / k̄) or `constant`.
    pub model: DampingModelName,
}

impl Default for DampingSection {
    fn default() -> Self {
        DampingSection {
            ratio: geardyn::dynamics::Damping::default().ratio,
            model: DampingModelName::Proportional,
        }
    }
}

/// Tooth forms of the potential-energy model (SPEC §3).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ToothFormName {
    /// The rack-cut tooth: involute from the form circle, trochoidal fillet, undercut.
    #[default]
    Generated,
    /// Involute down to the root circle, straight below the base circle (the seed's).
    Classic,
}

impl StiffnessSection {
    /// The tooth form (default `generated`).
    pub fn tooth_form(&self) -> geardyn::ToothForm {
        match self.tooth_form.unwrap_or_default() {
            ToothFormName::Generated => geardyn::ToothForm::Generated,
            ToothFormName::Classic => geardyn::ToothForm::Classic,
        }
    }
}

/// Names of the damping models.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DampingModelName {
    /// Per-pair damping proportional to the pair's stiffness.
    #[default]
    Proportional,
    /// A constant c split over the pairs in contact.
    Constant,
}

/// `[friction]`: tooth-flank friction (SPEC §4).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct FrictionSection {
    /// Model name. Default `none`.
    pub model: FrictionModelName,
    /// Friction coefficient μ of the `coulomb` model.
    pub coefficient: Option<f64>,
    /// Smoothing velocity v_ε of the friction direction λ = tanh(v_s/v_ε), m/s. Default: none
    /// (λ = sgn v_s, reversing where v_s crosses zero, located by the integrator).
    pub smoothing_velocity_m_s: Option<f64>,
}

/// `[lubricant]`: the oil at its operating temperature (used by `xu_kahraman`, `ehl_shear`,
/// `iso_tr_14179`). Defaults: ISO VG 100 mineral gear oil at 70 °C (`geardyn::friction::lubricant`).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct LubricantSection {
    /// Dynamic viscosity η0 at the oil temperature and ambient pressure, mPa s. Default 23.1.
    pub dynamic_viscosity_mpa_s: Option<f64>,
    /// Kinematic viscosity at the oil temperature, mm²/s (cSt); with `density_kg_m3` it gives
    /// η0 = ν ρ. Give this or `dynamic_viscosity_mpa_s`, not both.
    pub kinematic_viscosity_mm2_s: Option<f64>,
    /// Density at the oil temperature, kg/m³. Default 849.
    pub density_kg_m3: f64,
    /// Barus pressure–viscosity coefficient α, 1/GPa. Default 20.
    pub pressure_viscosity_per_gpa: f64,
    /// Limiting shear stress at ambient pressure τ_L0, MPa. Default 1.
    pub limiting_shear_stress_mpa: f64,
    /// Growth of the limiting shear stress with pressure γ_L (τ_L = τ_L0 + γ_L p). Default 0.07.
    pub limiting_shear_coefficient: f64,
    /// Flank roughness Ra (mean of pinion and gear), µm. Default 0.4.
    pub roughness_um: f64,
    /// ISO/TR 14179-2 lubricant factor X_L. Default 1.0 (mineral oil).
    pub oil_type_factor: f64,
}

impl Default for LubricantSection {
    fn default() -> Self {
        let oil = geardyn::friction::Lubricant::default();
        LubricantSection {
            dynamic_viscosity_mpa_s: None,
            kinematic_viscosity_mm2_s: None,
            density_kg_m3: oil.density,
            pressure_viscosity_per_gpa: oil.pressure_viscosity * 1e9,
            limiting_shear_stress_mpa: oil.limiting_shear_stress * 1e-6,
            limiting_shear_coefficient: oil.limiting_shear_coefficient,
            roughness_um: oil.roughness * 1e6,
            oil_type_factor: oil.oil_type_factor,
        }
    }
}

/// Names of the friction-coefficient models.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionModelName {
    /// No flank friction.
    #[default]
    None,
    /// Constant μ.
    Coulomb,
    /// Xu, Kahraman et al. 2007 EHL regression.
    XuKahraman,
    /// The seed's Eq. 11 oil-film shear.
    EhlShear,
    /// ISO/TR 14179 mean coefficient. (snake_case alone would spell it `iso_tr14179`; SPEC §4
    /// names it `iso_tr_14179`.)
    #[serde(rename = "iso_tr_14179")]
    IsoTr14179,
}

/// `[bearing]`: bearing friction torque M_tr = μ_b r_b |F| sgn ω (seed M_tr).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct BearingSection {
    /// Bearing friction coefficient μ_b. Default 0 (no bearing friction).
    pub friction_coefficient: f64,
    /// Friction radius of the bearing, mm.
    pub radius_mm: Option<f64>,
}

/// `[[fault]]`: a fault on one tooth of one wheel (SPEC §3).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FaultSection {
    /// `stiffness_reduction` or `root_crack`.
    pub kind: FaultKindName,
    /// `pinion` (default) or `gear`.
    #[serde(default = "default_fault_wheel")]
    pub wheel: WheelName,
    /// Index of the faulty tooth, 0-based. Default 0.
    #[serde(default)]
    pub tooth: i64,
    /// Stiffness reduction of `stiffness_reduction`, fraction in [0, 1).
    #[serde(default)]
    pub fraction: Option<f64>,
    /// Crack depth of `root_crack`, mm.
    #[serde(default)]
    pub depth_mm: Option<f64>,
    /// Crack angle to the tooth centre line of `root_crack`, degrees.
    #[serde(default)]
    pub angle_deg: Option<f64>,
}

fn default_fault_wheel() -> WheelName {
    WheelName::Pinion
}

/// Names of the fault kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FaultKindName {
    /// The seed's model: the pairs with that tooth lose a fraction of their stiffness.
    StiffnessReduction,
    /// A straight root crack of given depth and angle.
    RootCrack,
}

/// `pinion` or `gear`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelName {
    /// Wheel 1.
    Pinion,
    /// Wheel 2.
    Gear,
}

/// `[simulation]`: duration, output sampling and solver (SPEC §5.4).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimulationSection {
    /// Written duration, s (give this or `revolutions`).
    pub duration_s: Option<f64>,
    /// Written duration in pinion revolutions.
    pub revolutions: Option<f64>,
    /// Simulated but not written settling time, pinion revolutions.
    pub settle_revolutions: Option<f64>,
    /// Output sample rate, Hz.
    pub sample_rate_hz: Option<f64>,
    /// `dopri5` (default) or `rk4`.
    pub solver: Option<SolverName>,
    /// Relative tolerance of the adaptive solver.
    pub rtol: Option<f64>,
    /// Absolute tolerance of the adaptive solver.
    pub atol: Option<f64>,
    /// Step of the fixed-step solver, s.
    pub step_s: Option<f64>,
}

/// Names of the integrators (SPEC §5.4).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SolverName {
    /// Adaptive Dormand–Prince 5(4) with dense output.
    #[default]
    Dopri5,
    /// Classical Runge–Kutta 4 with a fixed step.
    Rk4,
}

impl SolverName {
    /// The name as written in the case file.
    pub fn as_str(self) -> &'static str {
        match self {
            SolverName::Dopri5 => "dopri5",
            SolverName::Rk4 => "rk4",
        }
    }
}

impl SimulationSection {
    /// The solver (default `dopri5`).
    pub fn solver(&self) -> SolverName {
        self.solver.unwrap_or_default()
    }
}

/// The rack's tip round must fit the root clearance (ISO 53): ρf*(1 − sin α) ≤ hf* − ha*.
/// A combination rule of four keys: the message names them all and the value of each that
/// would make the rack fit.
fn check_rack_tip_fits(pressure_angle_deg: f64, rack: &BasicRack) -> Result<(), InvalidKey> {
    let sin = pressure_angle_deg.to_radians().sin();
    let clearance = rack.dedendum_coef - rack.addendum_coef;
    let need = rack.tip_radius_coef * (1.0 - sin);
    // The library's tolerance: ISO 53's ρf* = 0.38 at 20° fills the clearance 0.25 to 0.0001.
    if need <= clearance + 1e-3 {
        return Ok(());
    }
    Err(invalid(
        "pair.rack_tip_radius_coef",
        rack.tip_radius_coef,
        &format!(
            "the rack's tip round must fit the root clearance: rack_tip_radius_coef × (1 − sin pressure_angle_deg) \
             = {need:.4} must not exceed dedendum_coef − addendum_coef = {clearance:.4} (pair.pressure_angle_deg = \
             {pressure_angle_deg}, pair.dedendum_coef = {}, pair.addendum_coef = {})",
            rack.dedendum_coef, rack.addendum_coef
        ),
        &format!(
            "lower pair.rack_tip_radius_coef to at most {:.4}, or raise pair.dedendum_coef to at least {:.4}",
            (clearance / (1.0 - sin)).max(0.0),
            rack.addendum_coef + need
        ),
    ))
}

/// Shapes of the `iso6336` stiffness.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum IsoShapeName {
    /// c_γα·b, constant.
    #[default]
    Constant,
    /// c′·b in single contact, 1.75 c′·b in double contact.
    Rectangular,
}

// ---- conversion to the library's SI types ---------------------------------------------

/// Builds an [`InvalidKey`] error.
pub fn invalid(key: &str, value: impl ToString, rule: &str, fix: &str) -> InvalidKey {
    InvalidKey {
        key: key.to_string(),
        value: value.to_string(),
        rule: rule.to_string(),
        fix: fix.to_string(),
    }
}

/// A key that must be given.
pub fn required<T: Copy>(key: &str, value: Option<T>, fix: &str) -> Result<T, InvalidKey> {
    value.ok_or_else(|| invalid(key, "(missing)", "this key is required", fix))
}

/// A finite number > 0.
pub fn positive(key: &str, value: f64, fix: &str) -> Result<f64, InvalidKey> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(key, value, "must be a number greater than zero", fix))
    }
}

/// A finite number ≥ 0.
pub fn non_negative(key: &str, value: f64, fix: &str) -> Result<f64, InvalidKey> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(key, value, "must be zero or a positive number", fix))
    }
}

impl Case {
    /// The gear pair in SI units, each key checked on its own; the library then checks the
    /// combinations (contact ratio, interference, pointed tips).
    pub fn gear_pair(&self) -> Result<GearPair, InvalidKey> {
        let p = &self.pair;
        let module_mm = required("pair.module_mm", p.module_mm, "give the module in mm, e.g. module_mm = 4")?;
        let module_mm = positive("pair.module_mm", module_mm, "give the module in mm, e.g. 4")?;
        let module_mm = crate::plausibility::check_module(module_mm)?;
        if !(p.pressure_angle_deg > 0.0 && p.pressure_angle_deg < 45.0) {
            return Err(invalid(
                "pair.pressure_angle_deg",
                p.pressure_angle_deg,
                "must lie between 0 and 45 degrees",
                "spur gears use 14.5–25°; the standard is 20",
            ));
        }
        let rack = BasicRack {
            addendum_coef: positive("pair.addendum_coef", p.addendum_coef, "the standard value is 1.0")?,
            dedendum_coef: positive("pair.dedendum_coef", p.dedendum_coef, "the standard value is 1.25")?,
            tip_radius_coef: non_negative(
                "pair.rack_tip_radius_coef",
                p.rack_tip_radius_coef,
                "the standard value is 0.38",
            )?,
        };
        check_rack_tip_fits(p.pressure_angle_deg, &rack)?;
        let backlash_mm = non_negative("pair.backlash_mm", p.backlash_mm, "use 0 for a tight mesh")?;
        let (pinion, gear) = (self.pinion.wheel("pinion")?, self.gear.wheel("gear")?);
        for (name, w) in [("pinion", &pinion), ("gear", &gear)] {
            crate::plausibility::check_face_width(name, w.face_width * 1e3, module_mm)?;
        }
        Ok(GearPair {
            module: module_mm * 1e-3,
            pressure_angle: p.pressure_angle_deg.to_radians(),
            rack,
            backlash: backlash_mm * 1e-3,
            pinion,
            gear,
            inertia_method: match self.inertia.method {
                InertiaMethodName::Disk => InertiaMethod::Disk,
                InertiaMethodName::Paper => InertiaMethod::Paper,
            },
        })
    }

    /// Nominal pinion speed, rad/s.
    pub fn pinion_speed(&self) -> Result<f64, InvalidKey> {
        let rpm = required(
            "operating.speed_rpm",
            self.operating.speed_rpm,
            "give the pinion speed in rpm, e.g. speed_rpm = 1200",
        )?;
        Ok(positive("operating.speed_rpm", rpm, "give the pinion speed in rpm, e.g. 1200")?
            * std::f64::consts::PI
            / 30.0)
    }
}

impl WheelSection {
    /// One wheel in SI units; `name` is `pinion` or `gear` (the section name).
    fn wheel(&self, name: &str) -> Result<Wheel, InvalidKey> {
        let key = |k: &str| format!("{name}.{k}");
        let teeth = required(&key("teeth"), self.teeth, "give the number of teeth, e.g. teeth = 19")?;
        if !(3..=10_000).contains(&teeth) {
            return Err(invalid(
                &key("teeth"),
                teeth,
                "the number of teeth must be a whole number from 3 to 10000",
                "give the tooth count of the wheel, e.g. 19",
            ));
        }
        if !(self.profile_shift.is_finite() && self.profile_shift.abs() <= 2.0) {
            return Err(invalid(
                &key("profile_shift"),
                self.profile_shift,
                "must lie between -2 and 2",
                "profile shifts in practice lie within ±1; 0 for an unshifted wheel",
            ));
        }
        let b = required(
            &key("face_width_mm"),
            self.face_width_mm,
            "give the face width in mm, e.g. face_width_mm = 20",
        )?;
        let b = positive(&key("face_width_mm"), b, "give the face width in mm, e.g. 20")?;
        let bore = non_negative(&key("bore_diameter_mm"), self.bore_diameter_mm, "use 0 for a solid blank")?;
        let e = positive(&key("youngs_modulus_gpa"), self.youngs_modulus_gpa, "steel is 210 GPa")?;
        if !(self.poisson_ratio > 0.0 && self.poisson_ratio < 0.5) {
            return Err(invalid(
                &key("poisson_ratio"),
                self.poisson_ratio,
                "must lie strictly between 0 and 0.5",
                "steel is 0.3",
            ));
        }
        let rho = positive(&key("density_kg_m3"), self.density_kg_m3, "steel is 7850 kg/m³")?;
        let inertia = match self.inertia_kgm2 {
            Some(j) => {
                Some(positive(&key("inertia_kgm2"), j, "remove the key to compute it from the blank")?)
            }
            None => None,
        };
        Ok(Wheel {
            teeth: teeth as u32,
            profile_shift: self.profile_shift,
            face_width: b * 1e-3,
            bore_diameter: bore * 1e-3,
            youngs_modulus: e * 1e9,
            poisson_ratio: self.poisson_ratio,
            density: rho,
            inertia,
        })
    }
}

/// `[analysis]`: the signal analysis of `simulate` (SPEC §6–7 `indicators`). Optional; the
/// defaults analyse the noise-free DTE.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct AnalysisSection {
    /// Signal analysed. Default `dte` (the dynamic transmission error δ, SPEC §7).
    pub signal: AnalysisSignalName,
    /// RMS of white Gaussian sensor noise added to the analysed signal (not to
    /// timeseries.csv), in the unit of that signal: m for the DTE (the key's name, kept for
    /// compatibility), m/s² for an acceleration column. Default 0 (noise-free). A noise-free healthy mesh is periodic, so its
    /// difference signal is empty and FM4 undefined; with noise it is ≈ 3, as measured.
    pub sensor_noise_rms_m: f64,
    /// Seed of the noise (the same seed gives the same noise, on every machine). Default 1.
    pub noise_seed: u64,
    /// Analyse at most the last this many pinion revolutions of the written record, so the
    /// analysis' memory stays bounded for long runs. Default 64.
    pub max_revolutions: f64,
}

impl Default for AnalysisSection {
    fn default() -> Self {
        AnalysisSection {
            signal: AnalysisSignalName::default(),
            sensor_noise_rms_m: 0.0,
            noise_seed: 1,
            max_revolutions: crate::analysis::default_max_revolutions(),
        }
    }
}

/// The signal `simulate` analyses (SPEC §5.2: any column): `dte` (the default, the dynamic
/// transmission error δ with its rate δ̇) or the name of any time-series column of the run,
/// e.g. `acc1_v_m_s2` (a housing accelerometer) or `mesh_deflection_m`.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, Serialize)]
#[serde(transparent)]
pub struct AnalysisSignalName(pub String);

impl Default for AnalysisSignalName {
    fn default() -> Self {
        AnalysisSignalName("dte".into())
    }
}

impl AnalysisSignalName {
    /// Whether this is the DTE (`dte` or `dte_m`), analysed with its exact rate.
    pub fn is_dte(&self) -> bool {
        self.0 == "dte" || self.0 == "dte_m"
    }
}
