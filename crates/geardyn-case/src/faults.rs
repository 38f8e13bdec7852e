//! `[[fault]]` entries of a case → the library's [`Fault`] (SPEC §3), each key checked in the
//! user's units: the tooth index against the tooth count, the keys of other kinds refused, and
//! per kind its own ranges (a stiffness reduction in [0, 1); a root crack at 0–90° and shallower
//! than where it would reach the tooth centre line for the case's tooth form).

use geardyn::stiffness::cantilever::ToothBeam;
use geardyn::stiffness::crack::{max_crack_depth, DEFAULT_CRACK_ANGLE_DEG};
use geardyn::{Fault, Geometry, ToothForm, WheelId};

use crate::error::InvalidKey;
use crate::schema::{invalid, FaultKindName, FaultSection, WheelName};

/// The wheel of a fault.
pub fn wheel_id(w: WheelName) -> WheelId {
    match w {
        WheelName::Pinion => WheelId::Pinion,
        WheelName::Gear => WheelId::Gear,
    }
}

/// One `[[fault]]` entry (index `i`).
pub fn fault(i: usize, f: &FaultSection, geometry: &Geometry, form: ToothForm) -> Result<Fault, InvalidKey> {
    let site = Site { i, wheel: wheel_id(f.wheel) };
    let tooth = site.tooth(f.tooth, geometry)?;
    match f.kind {
        FaultKindName::StiffnessReduction => {
            site.not_for("depth_mm", f.depth_mm.is_some(), "root_crack")?;
            site.not_for("angle_deg", f.angle_deg.is_some(), "root_crack")?;
            let fraction = stiffness_reduction(&site, f.fraction)?;
            Ok(Fault::StiffnessReduction { wheel: site.wheel, tooth, fraction })
        }
        FaultKindName::RootCrack => {
            site.not_for("fraction", f.fraction.is_some(), "stiffness_reduction")?;
            let (depth, angle) = root_crack(&site, f, geometry, form)?;
            Ok(Fault::RootCrack { wheel: site.wheel, tooth, depth, angle })
        }
    }
}

/// Where a fault entry sits: its index in the case and its wheel.
struct Site {
    i: usize,
    wheel: WheelId,
}

impl Site {
    /// The key path `fault.i.k`.
    fn key(&self, k: &str) -> String {
        format!("fault.{}.{k}", self.i)
    }

    /// The tooth index, checked against the wheel's tooth count.
    fn tooth(&self, tooth: i64, geometry: &Geometry) -> Result<u32, InvalidKey> {
        let teeth = geometry.teeth(self.wheel);
        if !(0..i64::from(teeth)).contains(&tooth) {
            return Err(invalid(
                &self.key("tooth"),
                tooth,
                &format!("the {} has {teeth} teeth, numbered 0 to {}", self.wheel, teeth - 1),
                &format!("use a tooth index from 0 to {}", teeth - 1),
            ));
        }
        Ok(tooth as u32)
    }

    /// A key of another fault kind, refused.
    fn not_for(&self, k: &str, present: bool, kind: &str) -> Result<(), InvalidKey> {
        if present {
            return Err(invalid(
                &self.key(k),
                "(given)",
                &format!("this key belongs to kind = \"{kind}\""),
                "remove it",
            ));
        }
        Ok(())
    }
}

/// The fraction of a `stiffness_reduction`, in [0, 1).
fn stiffness_reduction(site: &Site, fraction: Option<f64>) -> Result<f64, InvalidKey> {
    let fraction = fraction.ok_or_else(|| {
        invalid(
            &site.key("fraction"),
            "(missing)",
            "a stiffness_reduction needs the fraction lost",
            "e.g. fraction = 0.35 (the seed uses 0.1, 0.2, 0.35)",
        )
    })?;
    if !(0.0..1.0).contains(&fraction) {
        return Err(invalid(
            &site.key("fraction"),
            fraction,
            "must lie in [0, 1) (1 would remove the tooth)",
            "the seed uses 0.1, 0.2 and 0.35",
        ));
    }
    Ok(fraction)
}

/// Depth (m) and angle (rad) of a `root_crack`: 0–90° to the centre line, shallower than where
/// it would reach the centre line of the case's tooth form.
fn root_crack(
    site: &Site,
    f: &FaultSection,
    geometry: &Geometry,
    form: ToothForm,
) -> Result<(f64, f64), InvalidKey> {
    let depth = f.depth_mm.ok_or_else(|| {
        invalid(
            &site.key("depth_mm"),
            "(missing)",
            "a root_crack needs its depth",
            "give the crack depth in mm, e.g. depth_mm = 2.0",
        )
    })?;
    let angle = f.angle_deg.unwrap_or(DEFAULT_CRACK_ANGLE_DEG);
    if !(angle > 0.0 && angle < 90.0) {
        return Err(invalid(
            &site.key("angle_deg"),
            angle,
            "must lie strictly between 0 and 90° to the tooth centre line",
            "45 is typical",
        ));
    }
    let wheel = site.wheel;
    let beam = ToothBeam::with_form(geometry, wheel, form).map_err(|e| {
        invalid(
            "stiffness.tooth_form",
            format!("\"{}\"", form.name()),
            &format!("the {wheel}'s generated tooth cannot be built for the crack: {e}"),
            "use tooth_form = \"classic\"",
        )
    })?;
    let max_mm = max_crack_depth(beam.crack_start_half_thickness(), angle.to_radians()) * 1e3;
    if !(depth.is_finite() && depth >= 0.0 && depth < max_mm) {
        return Err(invalid(
            &site.key("depth_mm"),
            depth,
            &format!(
                "must be ≥ 0 and below {max_mm:.3} mm, where a crack at {angle}° reaches the tooth centre line \
                 (the deepest crack the model holds)"
            ),
            "use a smaller depth, or a smaller angle_deg",
        ));
    }
    check_crack_along_tooth(&|k| site.key(k), depth, angle, geometry)?;
    Ok((depth * 1e-3, angle.to_radians()))
}

/// A crack must stay inside the tooth in every direction. Across the tooth, q sin ν < h_c is
/// checked against the centre line; along it, the crack's extent q cos ν must not pass the
/// tooth's whole depth h = (ha* + hf*) m (a crack of 1000 mm at 0.0001° passes the first rule
/// and leaves the tooth by a metre).
fn check_crack_along_tooth(
    key: &dyn Fn(&str) -> String,
    depth_mm: f64,
    angle_deg: f64,
    geometry: &Geometry,
) -> Result<(), InvalidKey> {
    let pair = &geometry.pair;
    let height_mm = (pair.rack.addendum_coef + pair.rack.dedendum_coef) * pair.module * 1e3;
    let along = depth_mm * angle_deg.to_radians().cos();
    if along <= height_mm {
        return Ok(());
    }
    Err(invalid(
        &key("depth_mm"),
        depth_mm,
        &format!(
            "at {} = {angle_deg}° the crack runs {along:.3} mm along the tooth centre line, past the tooth's \
             whole depth of {height_mm:.3} mm (a crack must stay inside the tooth in every direction)",
            key("angle_deg")
        ),
        &format!(
            "use a depth_mm of at most {:.3} mm at this angle, or a larger angle_deg (45 is typical)",
            height_mm / angle_deg.to_radians().cos()
        ),
    ))
}
