//! Invariants of the torsional model (SPEC §4, §5.1), on the seed's gear pair:
//! - energy balance W_in − W_out = damping + friction + bearing losses + ΔT + ΔV over a run
//!   with constant stiffness (where ∫ k f δ̇ dt = ΔV exactly), motor drive, Coulomb friction and
//!   bearing friction; and with the seed's square wave, the balance with the elastic work. The
//!   residual must be below 1e-6 of the losses (it is the integration error at rtol 1e-10);
//! - identical results (bit for bit) across repeated runs;
//! - friction wired with the signs of SPEC §5.1: the power of the two friction torques equals
//!   Σ μ N |v_s| wherever no pair is near the pitch point (SPEC §4 power check; with the exact
//!   direction it holds at every sample, `friction_direction.rs`); Coulomb μ = 0 is
//!   bit-for-bit the frictionless model (same events), and equal to 1e-8 with its own events
//!   (different step sequences at rtol 1e-10);
//! - backlash: at light load and a mesh frequency at the natural frequency the teeth separate
//!   (state events located; no force while apart; δ within (−j, 0)) and re-engage with impacts
//!   (a peak mesh force over twice the static one).

mod common;
use common::*;

use geardyn::dynamics::energy::energy_account;
use geardyn::dynamics::{ContactMode, DynamicsOptions};
use geardyn::friction::{BearingFriction, FrictionModel};

fn paper_options(g: &geardyn::Geometry) -> DynamicsOptions {
    DynamicsOptions::motor(SPEED, 130.0, g.gear_ratio)
}

#[test]
fn energy_balances_with_constant_stiffness_friction_and_bearings() {
    let g = geometry(0.0);
    let options = DynamicsOptions {
        friction: FrictionModel::Coulomb { mu: 0.06 },
        bearing: Some(BearingFriction { coefficient: 0.002, radius: 0.03 }),
        ..paper_options(&g)
    };
    let m = model(&g, constant_mesh(&g, K_MEAN), &options);
    let a = energy_account(&m, &run(0.0, 0.02, 1e3, dopri(1e-10, 1e-15))).unwrap();
    let losses = a.damping_loss + a.friction_loss + a.bearing_loss;
    assert!(a.friction_loss > 0.0 && a.bearing_loss > 0.0 && a.damping_loss > 0.0, "{a:?}");
    let residual = a.input_work - a.output_work - (losses + a.kinetic_change + a.potential_change);
    assert!(residual.abs() < 1e-6 * losses, "residual {residual:e} J of losses {losses:e} J: {a:?}");
    assert!((a.elastic_work - a.potential_change).abs() < 1e-6 * losses, "{a:?}");
}

#[test]
fn energy_balances_with_the_square_wave() {
    let g = geometry(0.0);
    let options = DynamicsOptions { friction: FrictionModel::Coulomb { mu: 0.06 }, ..paper_options(&g) };
    let m = model(&g, rectangular_mesh(&g, 0.35), &options);
    let a = energy_account(&m, &run(0.0, 0.05, 1e3, dopri(1e-10, 1e-15))).unwrap();
    let losses = a.damping_loss + a.friction_loss;
    assert!(a.residual.abs() < 1e-6 * losses, "residual {:e} J of losses {losses:e} J: {a:?}", a.residual);
    // Entry and exit are mesh events (2 per mesh period for 19 periods); the switches of the
    // friction direction are state events where v_s crosses zero (one per period).
    assert!(a.stats.mesh_events >= 37 && a.stats.state_events >= 18, "{:?}", a.stats);
}

#[test]
fn repeated_runs_are_identical() {
    let g = geometry(0.0);
    let m = model(&g, rectangular_mesh(&g, 0.2), &paper_options(&g));
    let r = run(0.01, 0.02, 1e5, dopri(1e-8, 1e-12));
    let (a, sa) = samples(&m, &r);
    let (b, sb) = samples(&m, &r);
    assert_eq!(sa, sb);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.t.to_bits(), y.t.to_bits());
        assert_eq!(x.theta.map(f64::to_bits), y.theta.map(f64::to_bits));
        assert_eq!(x.mesh.dte.to_bits(), y.mesh.dte.to_bits());
        assert_eq!(x.mesh.mesh_force.to_bits(), y.mesh.mesh_force.to_bits());
    }
}

#[test]
fn friction_power_is_mu_n_abs_vs_away_from_the_pitch_point() {
    let g = geometry(0.0);
    let options = DynamicsOptions { friction: FrictionModel::Coulomb { mu: 0.08 }, ..paper_options(&g) };
    let m = model(&g, rectangular_mesh(&g, 0.0), &options);
    let (s, stats) = samples(&m, &run(0.02, 0.01, 2e5, dopri(1e-9, 1e-13)));
    assert!(
        stats.mesh_events >= 22 && stats.state_events >= 11,
        "entry and exit (mesh events), v_s = 0 (state events) for 11.4 mesh periods: {stats:?}"
    );
    let mut checked = 0;
    for x in &s {
        let slots = m.mesh.kinematics.slots;
        let near_pitch = (0..slots).any(|i| x.sliding_slot[i].abs() < 0.02);
        if near_pitch {
            continue;
        }
        let power = -(x.mesh.friction_torque[0] * x.omega[0] + x.mesh.friction_torque[1] * x.omega[1]);
        let expected: f64 = (0..slots)
            .filter(|i| !x.sliding_slot[*i].is_nan())
            .map(|i| 0.08 * x.force_slot[i].max(0.0) * x.sliding_slot[i].abs())
            .sum();
        assert!(
            (power - expected).abs() <= 1e-9 * expected.abs().max(1.0),
            "t = {}: {power} W vs {expected} W",
            x.t
        );
        checked += 1;
    }
    assert!(checked > s.len() / 2, "{checked} of {}", s.len());
    // Friction opposes sliding: the pinion's friction torque is negative when its flank slides
    // ahead (v_s > 0, beyond the pitch point).
    assert!(
        s.iter().any(|x| x.mesh.friction_torque[0] < 0.0)
            && s.iter().any(|x| x.mesh.friction_torque[0] > 0.0)
    );
}

#[test]
fn zero_friction_coefficient_is_the_frictionless_model() {
    let g = geometry(0.0);
    let with_events = |friction: FrictionModel, pitch: Option<bool>| {
        let r = run(0.0, 0.02, 5e4, dopri(1e-10, 1e-15));
        let o = DynamicsOptions { friction, pitch_point_events: pitch, ..paper_options(&g) };
        samples(&model(&g, rectangular_mesh(&g, 0.35), &o), &r).0
    };
    let none = with_events(FrictionModel::None, Some(true));
    let zero = with_events(FrictionModel::Coulomb { mu: 0.0 }, Some(true));
    for (a, b) in none.iter().zip(&zero) {
        assert_eq!(a.theta.map(f64::to_bits), b.theta.map(f64::to_bits), "t = {}", a.t);
        assert_eq!(a.omega.map(f64::to_bits), b.omega.map(f64::to_bits), "t = {}", a.t);
        assert_eq!(b.mesh.friction_torque, [0.0, 0.0]);
    }
    let plain = with_events(FrictionModel::None, None);
    let zero_own = with_events(FrictionModel::Coulomb { mu: 0.0 }, None);
    for (a, b) in plain.iter().zip(&zero_own) {
        assert!((a.mesh.dte - b.mesh.dte).abs() < 1e-8 * a.mesh.dte.abs(), "t = {}", a.t);
    }
}

#[test]
fn backlash_at_light_load_and_high_speed_loses_contact_and_impacts() {
    let j = 1e-4;
    let g = geometry(j);
    let torque = 5.0;
    let mesh = rectangular_mesh(&g, 0.0);
    // Mesh frequency at the mesh natural frequency (primary resonance of the square wave).
    let fn_hz = (K_MEAN / g.reduced_mass).sqrt() / std::f64::consts::TAU;
    let speed = fn_hz / 19.0 * std::f64::consts::TAU;
    let options = DynamicsOptions { speed, ..torque_options(&g, torque, 0.05) };
    let m = model(&g, mesh, &options);
    let (s, stats) = samples(&m, &run(0.01, 0.01, 1e6, dopri(1e-9, 1e-13)));
    let static_force = torque / g.base_radius[0];
    let apart: Vec<_> = s.iter().filter(|x| x.mesh.mode == ContactMode::Separated).collect();
    assert!(stats.state_events >= 10, "{stats:?}");
    assert!(apart.len() > s.len() / 50, "{} of {} samples apart", apart.len(), s.len());
    for x in &s {
        match x.mesh.mode {
            ContactMode::Separated => {
                assert_eq!(x.mesh.mesh_force, 0.0);
                assert!(x.mesh.dte <= 1e-15 && x.mesh.dte >= -j - 1e-15, "δ = {}", x.mesh.dte);
            }
            ContactMode::Drive => assert!(x.mesh.dte >= -1e-15, "δ = {} in contact", x.mesh.dte),
            ContactMode::Back => assert!(x.mesh.dte <= -j + 1e-15),
        }
    }
    let peak = s.iter().map(|x| x.mesh.mesh_force).fold(f64::MIN, f64::max);
    assert!(peak > 2.0 * static_force, "impact force {peak} N vs static {static_force} N");
}

/// Issue 10: an option struct built in code is checked as strictly as one from a case file —
/// a negative friction coefficient, a negative bearing friction, a zero smoothing velocity and a
/// damping ratio of 1 are each refused by `TorsionalModel::new` (through
/// `DynamicsOptions::validate`), and the seed's options pass.
#[test]
fn options_built_in_code_are_validated() {
    use geardyn::dynamics::{Damping, TorsionalModel};
    let g = geometry(0.0);
    let mesh = || constant_mesh(&g, K_MEAN);
    let ok = paper_options(&g);
    assert!(ok.validate().is_ok());
    let bad = [
        DynamicsOptions { friction: FrictionModel::Coulomb { mu: -1.0 }, ..ok.clone() },
        DynamicsOptions { bearing: Some(BearingFriction { coefficient: -0.1, radius: 0.03 }), ..ok.clone() },
        DynamicsOptions { friction_smoothing: Some(0.0), ..ok.clone() },
        DynamicsOptions { damping: Damping { ratio: 1.0, ..Damping::default() }, ..ok.clone() },
        DynamicsOptions { speed: f64::NAN, ..ok.clone() },
    ];
    for options in bad {
        assert!(options.validate().is_err(), "{options:?}");
        assert!(TorsionalModel::new(&g, mesh(), &options).is_err(), "{options:?}");
    }
}
