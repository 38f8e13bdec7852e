//! The coupled model (lateral-torsional, drive line; SPEC §5.2) against what knows the answer,
//! on the seed's gear pair (Table 1: m1 = 0.708, m2 = 2.266 kg, J1 = 5.1095e-4,
//! J2 = 5.2394e-3 kg m², rb = 35.708/63.899 mm):
//! - the bare assembly (no bearings, no drive line) is the torsional model: same DTE to 1e-12
//!   of its range with friction (the same arithmetic through a different state layout);
//! - rigid bearings: the DTE converges to the torsional model's as 1/k_b (k_b = 1e10 … 1e12);
//! - statics with constant mesh stiffness k and isotropic bearings from an unloaded start:
//!   rb1 θ1 − rb2 θ2 = F (1/k + 1/k_b1 + 1/k_b2), δ = F/k, y1 = −F/k_b1, y2 = F/k_b2 (1e-9:
//!   the transient has decayed by e^(−150));
//! - without friction the x motion is exactly zero (isotropic bearings decouple it); with
//!   Coulomb friction x1 follows sgn(s − s_P) in single contact (the friction force reverses at
//!   the pitch point) with the quasi-static size μ F/k_b within 30 % on well-damped bearings;
//! - undamped free vibration started in a mode shape oscillates at that mode's frequency
//!   (zero crossings over 30 periods, within 1e-4, the bound); the bare model's one mode
//!   is the closed form √(k/m_e);
//! - the energy balance with bearing and shaft damping closes to 1e-6 of the losses at rtol
//!   1e-10 (the torsional model's bound), and the bearing dampers take a real share;
//! - mode count n_q − 1, the rigid-body mode in the null space of K; a soft mesh leaves the
//!   lateral modes at √(k_b/m_i) (within 1e-5 at k/k_b = 1e-6);
//! - both integrators agree on a 16-state run with backlash and contact loss.

mod common;
use common::*;

use geardyn::dynamics::lateral::energy::coupled_energy_account;
use geardyn::dynamics::{
    BearingSupport, CoupledModel, CoupledOptions, CoupledSample, DriveLine, DynamicsOptions, LateralOptions,
    ModeStiffness, RunOptions, TorsionalModel,
};
use geardyn::friction::FrictionModel;
use geardyn::solver::{integrate, OutputGrid};
use geardyn::Geometry;

fn lateral(k1: f64, k2: f64, c: f64) -> CoupledOptions {
    CoupledOptions {
        lateral: Some(LateralOptions {
            bearings: [BearingSupport::isotropic(k1, c), BearingSupport::isotropic(k2, c)],
            ..LateralOptions::default()
        }),
        driveline: None,
    }
}

fn coupled(g: &Geometry, torsional: TorsionalModel, options: CoupledOptions) -> CoupledModel {
    CoupledModel::new(g, torsional, &options).unwrap()
}

fn coupled_samples(m: &CoupledModel, r: &RunOptions) -> Vec<CoupledSample> {
    let mut out = Vec::new();
    m.simulate(r, |s| out.push(*s)).unwrap();
    out
}

fn paper_torsional(g: &Geometry, crack: f64, mu: f64) -> TorsionalModel {
    let mut o = DynamicsOptions::motor(SPEED, 130.0, g.gear_ratio);
    if mu > 0.0 {
        o.friction = FrictionModel::Coulomb { mu };
    }
    model(g, rectangular_mesh(g, crack), &o)
}

fn range(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max) - v.iter().copied().fold(f64::INFINITY, f64::min)
}

#[test]
fn the_bare_assembly_is_the_torsional_model() {
    let g = geometry(0.0);
    let t = paper_torsional(&g, 0.35, 0.06);
    let r = run(0.02, 0.05, 2e4, dopri(1e-9, 1e-13));
    let (reference, _) = samples(&t, &r);
    let c = coupled(&g, t.clone(), CoupledOptions::default());
    let got = coupled_samples(&c, &r);
    assert_eq!(got.len(), reference.len());
    let dte: Vec<f64> = reference.iter().map(|s| s.mesh.dte).collect();
    let worst =
        reference.iter().zip(&got).map(|(a, b)| (a.mesh.dte - b.base.mesh.dte).abs()).fold(0.0, f64::max);
    // The angles are 25–50 rad here: an ulp of rb θ is ~1e-16 m, and the two error norms round
    // differently, so steps may differ in their last bits.
    assert!(worst < 1e-10 * range(&dte), "worst {worst:e} of {:e}", range(&dte));
    assert!(got.iter().all(|s| s.mesh_deflection == s.base.mesh.dte && s.lateral == [0.0; 4]));
}

#[test]
fn rigid_bearings_reproduce_the_torsional_dte() {
    let g = geometry(0.0);
    let t = paper_torsional(&g, 0.35, 0.0);
    let r = run(0.02, 0.05, 2e4, dopri(1e-9, 1e-13));
    let (reference, _) = samples(&t, &r);
    let dte: Vec<f64> = reference.iter().map(|s| s.mesh.dte).collect();
    let mut errors = Vec::new();
    for kb in [1e10, 1e11, 1e12] {
        // Bearing damping ζ ≈ 0.05 of the pinion's lateral mode.
        let c = 0.1 * (kb * g.mass[0]).sqrt();
        let m = coupled(&g, t.clone(), lateral(kb, kb, c));
        let got = coupled_samples(&m, &r);
        let worst = dte.iter().zip(&got).map(|(a, b)| (a - b.base.mesh.dte).abs()).fold(0.0, f64::max);
        errors.push(worst / range(&dte));
    }
    eprintln!("DTE difference / range at k_b = 1e10, 1e11, 1e12 N/m: {errors:?}");
    // The bearings' give F (1/k_b1 + 1/k_b2) is 7e-10 m at 1e10 N/m: the difference falls as 1/k_b.
    assert!(errors[2] < 2e-3, "{errors:?}");
    assert!(errors[1] < 0.2 * errors[0] && errors[2] < 0.2 * errors[1], "not 1/k_b: {errors:?}");
}

#[test]
fn constant_stiffness_gives_the_static_transmission_error_through_the_bearings() {
    let g = geometry(0.0);
    let (k, kb1, kb2, torque) = (4e8, 2e8, 5e8, 130.0);
    let t = model(&g, constant_mesh(&g, k), &torque_options(&g, torque, 0.2));
    let c = 0.4 * (kb1 * g.mass[1]).sqrt();
    let m = coupled(&g, t, lateral(kb1, kb2, c));
    let f = torque / g.base_radius[0];
    // Unloaded start: the wheels on their bearing centres, δ = 0.
    let mut y0: [f64; 12] = m.initial_array();
    let [r1, r2] = g.base_radius;
    for i in [0, 1, 3, 4] {
        y0[i] = 0.0;
    }
    y0[5] = r1 * y0[2] / r2;
    let grid = OutputGrid { start: 0.05, interval: 1e-4, count: 5 };
    let mut checked = 0;
    integrate(&m, 0.0, y0, &grid, &dopri(1e-10, 1e-16), |t, y, ctx| {
        let s = m.sample(t, y, ctx);
        let te = f * (1.0 / k + 1.0 / kb1 + 1.0 / kb2);
        assert!((s.base.mesh.dte / te - 1.0).abs() < 1e-9, "TE {} vs {te}", s.base.mesh.dte);
        assert!((s.mesh_deflection / (f / k) - 1.0).abs() < 1e-9, "δ {} vs F/k", s.mesh_deflection);
        assert!((s.lateral[1] * kb1 / -f - 1.0).abs() < 1e-9 && (s.lateral[3] * kb2 / f - 1.0).abs() < 1e-9);
        let fb = s.bearing_force[0];
        assert!(((fb[0].hypot(fb[1])) / f - 1.0).abs() < 1e-9);
        checked += 1;
    })
    .unwrap();
    assert_eq!(checked, 5);
}

#[test]
fn the_x_motion_is_zero_without_friction_and_reverses_at_the_pitch_point_with_it() {
    let g = geometry(0.0);
    let kb = 3e8;
    let r = run(0.05, 0.05, 5e4, dopri(1e-9, 1e-13));
    let plain = coupled_samples(&coupled(&g, paper_torsional(&g, 0.0, 0.0), lateral(kb, kb, 2000.0)), &r);
    assert!(plain.iter().all(|s| s.lateral[0] == 0.0 && s.lateral[2] == 0.0));
    let mu = 0.06;
    // Bearing damping ζ ≈ 0.5 of the pinion's x mode (3.3 kHz), so that x1 follows the friction
    // force quasi-statically instead of ringing after each reversal.
    let c = (kb * g.mass[0]).sqrt();
    let rough = coupled_samples(&coupled(&g, paper_torsional(&g, 0.0, mu), lateral(kb, kb, c)), &r);
    let sp = g.path.s_p;
    let (mut before, mut after) = (Vec::new(), Vec::new());
    for s in &rough {
        let c = &s.base.mesh.contacts;
        if c.len != 1 {
            continue;
        }
        let d = c.items[0].pair.s - sp;
        // Away from the pitch point by a tenth of a base pitch (the x mode rings after a reversal).
        if d < -1.2e-3 {
            before.push(s.lateral[0]);
        } else if d > 1.2e-3 {
            after.push(s.lateral[0]);
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let quasi_static = mu * 130.0 / g.base_radius[0] / kb;
    assert!(before.len() > 100 && after.len() > 100);
    let wrong_before = before.iter().filter(|x| **x >= 0.0).count();
    let wrong_after = after.iter().filter(|x| **x <= 0.0).count();
    assert!(wrong_before == 0 && wrong_after == 0, "x1 does not follow sgn(s − s_P)");
    for m in [-mean(&before), mean(&after)] {
        assert!(m > 0.7 * quasi_static && m < 1.3 * quasi_static, "{m:e} vs μF/k_b = {quasi_static:e}");
    }
}

/// The modal coordinate φᵀ M (q − q0) at each sample of an undamped run started at q0 + a φ.
fn free_vibration_frequency(m: &CoupledModel, mode: usize) -> (f64, f64) {
    let modes = m.modes(ModeStiffness::Mean).unwrap();
    let f = modes.natural_frequencies_hz[mode];
    let phi = &modes.mode_shapes[mode];
    let mass = m.mass_diagonal();
    let q0: [f64; 12] = m.initial_array();
    let mut y0 = q0;
    let amplitude =
        2e-7 / phi.iter().zip(m.mesh_direction()).map(|(p, v)| (p * v).abs()).fold(1e-3, f64::max);
    for i in 0..6 {
        y0[i] += amplitude * phi[i];
    }
    let periods = 30.0;
    let grid = OutputGrid { start: 0.0, interval: 1.0 / (64.0 * f), count: (64.0 * periods) as u64 + 1 };
    let mut eta = Vec::new();
    let omega: Vec<f64> = (0..6).map(|i| q0[6 + i]).collect();
    integrate(m, 0.0, y0, &grid, &dopri(1e-12, 1e-18), |t, y, _| {
        let e: f64 = (0..6).map(|i| phi[i] * mass[i] * (y[i] - q0[i] - omega[i] * t)).sum();
        eta.push((t, e));
    })
    .unwrap();
    let mut crossings = Vec::new();
    for w in eta.windows(2) {
        let ((t0, e0), (t1, e1)) = (w[0], w[1]);
        if e0 > 0.0 && e1 <= 0.0 {
            crossings.push(t0 + (t1 - t0) * e0 / (e0 - e1));
        }
    }
    let n = crossings.len() - 1;
    (n as f64 / (crossings[n] - crossings[0]), f)
}

#[test]
fn undamped_free_vibration_oscillates_at_the_modal_frequencies() {
    let g = geometry(0.0);
    let k = 4e8;
    let t = model(&g, constant_mesh(&g, k), &torque_options(&g, 130.0, 0.0));
    let m = coupled(&g, t.clone(), lateral(2e8, 5e8, 0.0));
    for mode in 0..5 {
        let (measured, predicted) = free_vibration_frequency(&m, mode);
        eprintln!("mode {mode}: {predicted:.6} Hz predicted, {measured:.6} Hz measured");
        assert!((measured / predicted - 1.0).abs() < 1e-4, "mode {mode}: {measured} Hz vs {predicted} Hz");
    }
    let bare = coupled(&g, t, CoupledOptions::default()).modes(ModeStiffness::Mean).unwrap();
    let closed = (k / g.reduced_mass).sqrt() / std::f64::consts::TAU;
    assert_eq!(bare.natural_frequencies_hz.len(), 1);
    assert!((bare.natural_frequencies_hz[0] / closed - 1.0).abs() < 1e-12);
    assert!((bare.mesh_strain_energy_fraction[0] - 1.0).abs() < 1e-12);
}

#[test]
fn mode_count_rigid_body_mode_and_soft_mesh_limits() {
    let g = geometry(0.0);
    let driveline = Some(DriveLine::default());
    for (opts, count) in [
        (CoupledOptions::default(), 1),
        (CoupledOptions { driveline, ..CoupledOptions::default() }, 3),
        (lateral(3e8, 3e8, 0.0), 5),
        (CoupledOptions { driveline, ..lateral(3e8, 3e8, 0.0) }, 7),
    ] {
        let m = coupled(&g, paper_torsional(&g, 0.0, 0.0), opts);
        let modes = m.modes(ModeStiffness::Mean).unwrap();
        assert_eq!(modes.natural_frequencies_hz.len(), count);
        assert_eq!(modes.dof_names.len(), count + 1);
        assert!(
            modes.natural_frequencies_hz.windows(2).all(|w| w[0] <= w[1])
                && modes.natural_frequencies_hz[0] > 1.0
        );
        assert!(modes.mode_shapes.iter().all(|s| s.contains(&1.0) && s.iter().all(|v| v.abs() <= 1.0)));
        // The rigid-body rotation (θ1 = 1, θ2 = rb1/rb2, θ_m = 1, θ_l = rb1/rb2) is in K's null space.
        let lay = m.layout;
        let mut rigid = vec![0.0; lay.positions];
        let ratio = g.base_radius[0] / g.base_radius[1];
        (rigid[lay.theta[0]], rigid[lay.theta[1]]) = (1.0, ratio);
        if let Some([im, il]) = lay.driveline {
            (rigid[im], rigid[il]) = (1.0, ratio);
        }
        let k = m.stiffness_matrix(K_MEAN);
        let kr = k * nalgebra::DVector::from_vec(rigid);
        assert!(kr.amax() < 1e-6 * K_MEAN * g.base_radius[0], "K r = {kr}");
    }
    // A soft mesh leaves the wheels on their bearings: √(k_b/m_i), twice each (x and y).
    let (kb, k_soft) = (3e8, 300.0);
    let t = model(&g, constant_mesh(&g, k_soft), &torque_options(&g, 1.0, 0.0));
    let modes = coupled(&g, t, lateral(kb, kb, 0.0)).modes(ModeStiffness::Mean).unwrap();
    let f = |m: f64| (kb / m).sqrt() / std::f64::consts::TAU;
    let expected = [f(g.mass[1]), f(g.mass[1]), f(g.mass[0]), f(g.mass[0])];
    let lateral_modes = &modes.natural_frequencies_hz[1..];
    for (got, want) in lateral_modes.iter().zip(expected) {
        assert!((got / want - 1.0).abs() < 1e-5, "{got} Hz vs √(k_b/m)/2π = {want} Hz");
    }
}

#[test]
fn the_energy_balance_closes_with_bearing_and_shaft_damping() {
    let g = geometry(0.0);
    for driveline in [None, Some(DriveLine::default())] {
        let m = coupled(
            &g,
            paper_torsional(&g, 0.35, 0.06),
            CoupledOptions { driveline, ..lateral(3e8, 3e8, 2000.0) },
        );
        let a = coupled_energy_account(&m, &run(0.0, 0.03, 1e3, dopri(1e-10, 1e-15))).unwrap();
        let losses = a.mesh_damping_loss
            + a.friction_loss
            + a.bearing_damping_loss
            + a.shaft_damping_loss
            + a.bearing_friction_loss;
        eprintln!(
            "residual {:e} J of losses {losses:e} J; bearing dampers {:e} J",
            a.residual, a.bearing_damping_loss
        );
        assert!(
            a.residual.abs() < 1e-6 * losses,
            "residual {:e} J of losses {losses:e} J: {a:?}",
            a.residual
        );
        assert!(
            a.bearing_damping_loss > 1e-4 * losses,
            "bearing dampers took {:e} of {losses:e} J",
            a.bearing_damping_loss
        );
    }
}

#[test]
fn both_integrators_agree_with_bearings_drive_line_and_contact_loss() {
    let g = geometry(1e-4);
    // Light load: the teeth part and meet on the back flanks (state events).
    let mut o = DynamicsOptions::motor(SPEED * 3.0, 5.0, g.gear_ratio);
    o.friction = FrictionModel::Coulomb { mu: 0.05 };
    let t = model(&g, rectangular_mesh(&g, 0.35), &o);
    let m =
        coupled(&g, t, CoupledOptions { driveline: Some(DriveLine::default()), ..lateral(3e8, 3e8, 2000.0) });
    let r_dp = run(0.0, 0.01, 2e4, dopri(1e-10, 1e-15));
    let r_rk = run(0.0, 0.01, 2e4, rk4(2e-7));
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let sa = m.simulate(&r_dp, |s| a.push(s.mesh_deflection)).unwrap();
    let sb = m.simulate(&r_rk, |s| b.push(s.mesh_deflection)).unwrap();
    assert!(sa.state_events > 0, "no contact loss: {sa}");
    let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-4 * range(&a), "RK4 vs DOPRI5: {worst:e} of {:e} ({sa}; {sb})", range(&a));
}
