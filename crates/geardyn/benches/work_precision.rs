//! Work–precision of the integrators on the case of `bench/paper-compare.toml` (the seed's
//! pair, potential-energy stiffness scaled to 4.621106e8 N/m, pinion tooth 0 reduced by 35 %,
//! Coulomb μ = 0.06 with the exact direction, 130 N m motor at 1200 rpm, from the static
//! equilibrium), over 0.2 s at 100 kHz output: for RK4 at several steps and DOPRI5 at several
//! tolerances, the error max|ΔDTE|/max|DTE| on the output grid against DOPRI5 at rtol 1e-12,
//! the wall time (best of 5, in process, the library alone) and the RHS calls — the way the
//! SciML benchmarks compare solvers. A second reference, RK4 at T_n/1280 (another method),
//! bounds the reference's own error.
//!
//! `cargo bench -p geardyn --bench work_precision` writes `bench/work_precision.csv`,
//! `bench/work_precision.md` and the reference DTE (`bench/out/work_precision/reference_dte.f64`);
//! `bench/work_precision.sh` adds SciPy's DOP853 and the plot.

use std::fmt::Write as _;
use std::time::Instant;

use geardyn::dynamics::{simulate, DynamicsOptions, RunOptions, TorsionalModel};
use geardyn::friction::FrictionModel;
use geardyn::solver::{Method, SolverOptions, SolverStats};
use geardyn::{
    Fault, GearPair, Geometry, MeshStiffness, StiffnessModel, StiffnessOptions, ToothForm, WheelId,
};

/// Simulated (and compared) duration, s.
const DURATION: f64 = 0.2;

/// The case of bench/paper-compare.toml.
fn compare_case() -> TorsionalModel {
    let g = Geometry::new(&GearPair::seed_table1()).unwrap();
    let faults = vec![Fault::StiffnessReduction { wheel: WheelId::Pinion, tooth: 0, fraction: 0.35 }];
    let stiffness = StiffnessOptions {
        model: StiffnessModel::PotentialEnergy { fillet_foundation: true, tooth_form: ToothForm::Classic },
        mean: Some(4.621106e8),
        faults,
    };
    let mesh = MeshStiffness::build(&g, &stiffness).unwrap();
    let speed = 1200.0 * std::f64::consts::PI / 30.0;
    let options = DynamicsOptions {
        friction: FrictionModel::Coulomb { mu: 0.06 },
        ..DynamicsOptions::motor(speed, 130.0, g.gear_ratio)
    };
    TorsionalModel::new(&g, mesh, &options).unwrap()
}

/// DTE on the grid, the solver statistics and the best wall time of `repeats` runs, s.
fn run(model: &TorsionalModel, method: Method, repeats: usize) -> (Vec<f64>, SolverStats, f64) {
    let options = RunOptions {
        settle: 0.0,
        duration: DURATION,
        sample_rate: 1e5,
        solver: SolverOptions { method, ..SolverOptions::default() },
    };
    let mut best = f64::INFINITY;
    let mut out = (Vec::new(), SolverStats::default());
    for _ in 0..repeats {
        let mut dte = Vec::with_capacity(20_001);
        let start = Instant::now();
        let stats = simulate(model, &options, |s| dte.push(s.mesh.dte)).unwrap();
        best = best.min(start.elapsed().as_secs_f64());
        out = (dte, stats);
    }
    (out.0, out.1, best)
}

/// max|a − b| / max|b|.
fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

fn main() {
    // `cargo bench` passes --bench; any other argument is ignored.
    let model = compare_case();
    let tn = std::f64::consts::TAU / model.natural_frequency();
    let dopri = |rtol: f64| Method::DormandPrince { rtol, atol: 1e-6 * rtol };
    let (reference, ref_stats, _) = run(&model, dopri(1e-12), 1);
    let (rk4_reference, rk4_ref_stats, _) = run(&model, Method::Rk4 { step: tn / 1280.0 }, 1);
    let reference_error = relative_error(&rk4_reference, &reference);
    eprintln!("reference DOPRI5 rtol 1e-12: {ref_stats}");
    eprintln!("RK4 at T_n/1280: {rk4_ref_stats}; differs from the reference by {reference_error:.1e}");

    let mut cases: Vec<(String, String, Method)> = Vec::new();
    for n in [10.0, 20.0, 40.0, 80.0, 160.0, 320.0] {
        cases.push(("rk4".into(), format!("h = T_n/{n}"), Method::Rk4 { step: tn / n }));
    }
    for e in 4..=11 {
        let rtol = 10f64.powi(-e);
        cases.push(("dopri5".into(), format!("rtol 1e-{e}"), dopri(rtol)));
    }
    let mut csv = String::from("solver,setting,error,wall_s,rhs_calls,steps,rejected_steps\n");
    let mut md = String::new();
    let _ = writeln!(md, "# Work–precision of geardyn's integrators (bench/work_precision.sh)\n");
    let _ = writeln!(
        md,
        "Case `bench/paper-compare.toml` over {DURATION} s ({} samples at 100 kHz): the seed's pair, \
         potential-energy stiffness, 35 % crack, Coulomb μ = 0.06 (exact sign), 1200 rpm. Error = \
         max|ΔDTE|/max|DTE| on the output grid against DOPRI5 at rtol 1e-12 (which RK4 at T_n/1280, \
         T_n = {:.1} µs the mesh natural period, matches to {reference_error:.1e}). Wall time: best of 5, \
         in process, the library alone (`cargo bench -p geardyn --bench work_precision`). DOPRI5 \
         atol = 1e-6·rtol m.\n",
        reference.len(),
        tn * 1e6
    );
    let _ = writeln!(
        md,
        "| solver | setting | error | wall time | RHS calls | steps (rejected) | ns per RHS call |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|");
    for (solver, setting, method) in cases {
        let (dte, stats, wall) = run(&model, method, 5);
        let error = relative_error(&dte, &reference);
        let ns = wall * 1e9 / stats.rhs_calls as f64;
        eprintln!("{solver} {setting}: error {error:.2e}, {:.2} ms, {stats}", wall * 1e3);
        let _ = writeln!(
            csv,
            "{solver},{setting},{error:e},{wall:e},{},{},{}",
            stats.rhs_calls, stats.steps, stats.rejected_steps
        );
        let _ = writeln!(
            md,
            "| {solver} | {setting} | {error:.2e} | {:.2} ms | {} | {} ({}) | {ns:.0} |",
            wall * 1e3,
            stats.rhs_calls,
            stats.steps,
            stats.rejected_steps
        );
    }
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../bench");
    std::fs::write(format!("{dir}/work_precision.csv"), csv).unwrap();
    std::fs::write(format!("{dir}/work_precision.md"), &md).unwrap();
    // The reference DTE for the SciPy points (raw little-endian f64, one per grid sample).
    std::fs::create_dir_all(format!("{dir}/out/work_precision")).unwrap();
    let bytes: Vec<u8> = reference.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(format!("{dir}/out/work_precision/reference_dte.f64"), bytes).unwrap();
    print!("{md}");
}
