//! Speed of the dynamics: 1 s simulated of the seed's paper case (rectangular stiffness scaled
//! to 4.621106e8 N/m, ζ 0.08, 130 N m motor drive, DOPRI5 rtol 1e-8 / atol 1e-12 m, 100 kHz
//! output), healthy and with pinion tooth 0 reduced by 35 %; RK4 at T_n/40 for comparison; the
//! case of `bench/compare.sh` (potential-energy stiffness, 35 % crack, Coulomb μ = 0.06); and
//! one right-hand-side call of the square-wave and of the comparison case.
//! `cargo bench -p geardyn --bench dynamics`; the ns per RHS call of a whole run (run time /
//! RHS calls from the solver statistics, so including the integrator, the events and the
//! 100 000 output samples) is printed once per case.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use geardyn::dynamics::{simulate, DynamicsOptions, RunOptions, TorsionalModel};
use geardyn::friction::FrictionModel;
use geardyn::solver::{Context, EventSystem, Method, SolverOptions};
use geardyn::{
    Fault, GearPair, Geometry, MeshStiffness, StiffnessModel, StiffnessOptions, ToothForm, WheelId,
};

/// The paper case with pinion tooth 0 reduced by `fraction`; `pe` for the potential-energy
/// stiffness (else the square wave), Coulomb μ (0: none).
fn paper_model(fraction: f64, pe: bool, mu: f64) -> TorsionalModel {
    let g = Geometry::new(&GearPair::seed_table1()).unwrap();
    let faults = if fraction > 0.0 {
        vec![Fault::StiffnessReduction { wheel: WheelId::Pinion, tooth: 0, fraction }]
    } else {
        vec![]
    };
    let model = if pe {
        StiffnessModel::PotentialEnergy { fillet_foundation: true, tooth_form: ToothForm::Classic }
    } else {
        StiffnessModel::Rectangular { k_single: 1.0, k_double: 1.6 }
    };
    let options = StiffnessOptions { model, mean: Some(4.621106e8), faults };
    let mesh = MeshStiffness::build(&g, &options).unwrap();
    let speed = 1200.0 * std::f64::consts::PI / 30.0;
    let mut dynamics = DynamicsOptions::motor(speed, 130.0, g.gear_ratio);
    if mu > 0.0 {
        dynamics.friction = FrictionModel::Coulomb { mu };
    }
    TorsionalModel::new(&g, mesh, &dynamics).unwrap()
}

fn run(method: Method) -> RunOptions {
    RunOptions {
        settle: 0.0,
        duration: 1.0,
        sample_rate: 1e5,
        solver: SolverOptions { method, ..SolverOptions::default() },
    }
}

fn one_second(c: &mut Criterion) {
    let dopri = Method::DormandPrince { rtol: 1e-8, atol: 1e-12 };
    let mut group = c.benchmark_group("paper_1s");
    group.sample_size(10);
    for (name, model, method) in [
        ("healthy_dopri5", paper_model(0.0, false, 0.0), dopri),
        ("cracked35_dopri5", paper_model(0.35, false, 0.0), dopri),
        ("healthy_rk4", paper_model(0.0, false, 0.0), Method::Rk4 { step: 1.0 / (40.0 * 6184.0) }),
        ("pe_cracked35_coulomb_dopri5", paper_model(0.35, true, 0.06), dopri),
    ] {
        let options = run(method);
        let start = std::time::Instant::now();
        let stats = simulate(&model, &options, |s| {
            black_box(s);
        })
        .unwrap();
        let ns = start.elapsed().as_secs_f64() * 1e9 / stats.rhs_calls as f64;
        eprintln!("{name}: {stats}; {ns:.1} ns per RHS call including output");
        group.bench_function(name, |b| {
            b.iter(|| {
                simulate(&model, &options, |s| {
                    black_box(s);
                })
            })
        });
    }
    group.finish();
}

fn one_rhs(c: &mut Criterion) {
    for (name, model) in
        [("rhs_call", paper_model(0.0, false, 0.0)), ("rhs_call_pe_coulomb", paper_model(0.35, true, 0.06))]
    {
        // A state in double contact (θ1 = 0.1 rad), drive flanks in contact.
        let mut y = model.initial_state();
        y[0] = 0.1;
        let ctx = Context { segment: model.segment(0.1), mode: model.initial_mode(0.0, &y) };
        let mut dy = [0.0; 4];
        c.bench_function(name, |b| {
            b.iter(|| {
                model.rhs(0.0, black_box(&y), &ctx, &mut dy);
                black_box(dy)
            })
        });
    }
}

criterion_group!(benches, one_second, one_rhs);
criterion_main!(benches);
