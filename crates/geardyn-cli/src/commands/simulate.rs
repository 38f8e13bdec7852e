//! `geardyn simulate CASE [--set ..] [--out DIR] [--plot] [--npy]` (SPEC §7): runs the
//! torsional model and writes DIR/timeseries.csv (+ .npy), DIR/summary.json and, with --plot,
//! DIR/response.{png,svg}. Rows stream to the files; every file is renamed into place only when
//! complete.

use std::io::IsTerminal;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use geardyn::dynamics::{simulate, DynamicsOptions, RunOptions, Sample, TorsionalModel};
use geardyn::geometry::mesh_frequency;
use geardyn::solver::Method;
use geardyn::{Geometry, MeshStiffness, StiffnessOptions, WheelId};

use crate::case::Case;
use crate::commands::geometry::build as build_geometry;
use crate::dynamics_case::dynamics_options;
use crate::error::{CliError, CliResult};
use crate::input::{load_case, LoadedCase};
use crate::output::{check_free_space, print_stdout, timeseries_bytes, write_atomic};
use crate::report::GeometryReport;
use crate::run_analysis::{analyzer_for, RunAnalysis};
use crate::simulate_plot::{response_plot, Traces};
use crate::simulation_case::{run_options, solver_name, RunContext};
use crate::stiffness_report::{default_revolutions, StiffnessReport};
use crate::summary::{DteStats, ForceStats, RunReport, Running, SolverReport, Summary};
use crate::timeseries::{columns, row, CsvWriter, NpyWriter};

/// Command-line switches of `simulate`.
#[derive(Debug, Clone)]
pub struct SimulateArgs {
    /// Output directory.
    pub out: PathBuf,
    /// Write plots.
    pub plot: bool,
    /// Write timeseries.npy.
    pub npy: bool,
}

/// Everything a run needs, built from a case.
pub struct Prepared {
    /// The geometry.
    pub geometry: Geometry,
    /// The model.
    pub model: TorsionalModel,
    /// Duration, sampling, solver.
    pub run: RunOptions,
    /// Pinion teeth with a fault (for plot markers).
    pub faulty_pinion_teeth: Vec<u32>,
    /// The stiffness options the mesh was built from (faults, scaling).
    pub stiffness: StiffnessOptions,
}

/// Builds geometry, stiffness, model and run options of a case.
pub fn prepare(loaded: &LoadedCase, geometry: Geometry) -> CliResult<Prepared> {
    let case = &loaded.case;
    let stiffness = case.stiffness_options(loaded, &geometry)?;
    let faulty_pinion_teeth = stiffness
        .faults
        .iter()
        .filter_map(|f| match f.location() {
            (WheelId::Pinion, tooth) => Some(tooth),
            _ => None,
        })
        .collect();
    let model_error = |context: &str| {
        let context = context.to_string();
        move |source| CliError::Model { context: context.clone(), source }
    };
    let mesh = MeshStiffness::build(&geometry, &stiffness).map_err(model_error("the mesh stiffness"))?;
    let options: DynamicsOptions = dynamics_options(case, &geometry)?;
    let model = TorsionalModel::new(&geometry, mesh, &options).map_err(model_error("the dynamic model"))?;
    let ctx = RunContext {
        pinion_speed: options.speed,
        mesh_frequency: mesh_frequency(geometry.pair.pinion.teeth, options.speed),
        natural_frequency: model.natural_frequency() / std::f64::consts::TAU,
    };
    let run = run_options(&case.simulation, &ctx)?;
    Ok(Prepared { geometry, model, run, faulty_pinion_teeth, stiffness })
}

/// Runs the command.
pub fn run(path: &Path, overrides: &[String], args: &SimulateArgs) -> CliResult<()> {
    let loaded = load_case(path, overrides)?;
    let geometry = build_geometry(&loaded)?;
    let prepared = prepare(&loaded, geometry)?;
    let started = std::time::Instant::now();
    let summary = write_outputs(&loaded.case, &prepared, args)?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut text = format!(
        "geardyn simulate — {}\nwrote {}/timeseries.csv ({} rows × {} columns){}, summary.json{}\n",
        path.display(),
        args.out.display(),
        summary.run.samples,
        summary.run.columns.len(),
        if args.npy { ", timeseries.npy" } else { "" },
        if args.plot { ", response, spectrum and tsa plots (.png, .svg)" } else { "" },
    );
    text.push_str(&format!("solver {}: {}\n", summary.solver.method, summary.solver.stats));
    text.push_str(&format!(
        "DTE mean {:.4} µm, peak-to-peak {:.4} µm; mesh force {:.1} … {:.1} N; dynamic factor {:.4}\n",
        summary.dte_m.mean * 1e6,
        summary.dte_m.peak_to_peak * 1e6,
        summary.mesh_force_n.min,
        summary.mesh_force_n.max,
        summary.dynamic_factor
    ));
    text.push_str(&indicator_line(&summary));
    text.push_str(&format!(
        "{:.3} s simulated in {elapsed:.3} s\n",
        prepared.run.settle + prepared.run.duration
    ));
    print_stdout(&text);
    Ok(())
}

/// One line of the DTE's indicators (or why there are none) for the terminal.
fn indicator_line(summary: &Summary) -> String {
    let warnings = summary.analysis.as_ref().map_or(0, |a| a.warnings.len());
    let notes = if warnings > 0 {
        format!(" ({warnings} note(s) in summary.json → analysis.warnings)")
    } else {
        String::new()
    };
    let Some(i) = &summary.indicators else {
        return format!("indicators omitted{notes}\n");
    };
    let value = |key: &str| match i[key].as_f64() {
        None => "null".to_string(),
        Some(v) if v.abs() < 0.01 => format!("{v:.2e}"),
        Some(v) => format!("{v:.4}"),
    };
    format!(
        "indicators of the DTE (TSA): crest factor {}, kurtosis {}, FM0 {}, FM4 {}, NA4 {}, energy ratio {}{notes}\n",
        value("crest_factor"),
        value("kurtosis"),
        value("fm0"),
        value("fm4"),
        value("na4"),
        value("energy_ratio")
    )
}

/// Runs a prepared case without writing any file and returns its summary (the per-case work of
/// `geardyn sweep`).
pub fn summarize(case: &Case, p: &Prepared) -> CliResult<Summary> {
    run_and_write(case, p, None)
}

fn write_outputs(case: &Case, p: &Prepared, args: &SimulateArgs) -> CliResult<Summary> {
    run_and_write(case, p, Some(args))
}

/// Runs the model; with `args`, streams the time series to its files, then writes the summary
/// and plots. Without, only the summary is computed.
fn run_and_write(case: &Case, p: &Prepared, args: Option<&SimulateArgs>) -> CliResult<Summary> {
    let slots = p.model.mesh.kinematics.slots;
    let names = columns(slots);
    let grid =
        p.run.grid().map_err(|source| CliError::Model { context: "the output grid".into(), source })?;
    let mut csv = match args {
        Some(a) => Some(CsvWriter::create(&a.out.join("timeseries.csv"), &names)?),
        None => None,
    };
    let mut npy = match args {
        Some(a) if a.npy => Some(NpyWriter::create(&a.out.join("timeseries.npy"), grid.count, names.len())?),
        _ => None,
    };
    if let Some(a) = args {
        let estimate = timeseries_bytes(grid.count, names.len(), a.npy);
        check_free_space(&a.out, estimate, "the time series (timeseries.csv/.npy)")?;
    }
    let want_plot = args.is_some_and(|a| a.plot);
    let mut analyzer = analyzer_for(case, p, usize::try_from(grid.count).unwrap_or(0))?;
    let progress = if args.is_some() { progress_bar(grid.count) } else { None };
    let (mut dte, mut force) = (Running::default(), Running::default());
    let mut plot = Traces::default();
    let mut values = Vec::with_capacity(names.len());
    let mut failure: Option<CliError> = None;
    let mut written = 0u64;
    // A write error (disk full, file-size limit) ends the run at once with that error.
    let sink = |s: &Sample| {
        if failure.is_some() {
            return ControlFlow::Break(());
        }
        if csv.is_some() || npy.is_some() {
            row(s, slots, &mut values);
        }
        let result = csv
            .as_mut()
            .map_or(Ok(()), |c| c.write(&values))
            .and_then(|_| npy.as_mut().map_or(Ok(()), |n| n.write(&values)));
        if let Err(e) = result {
            failure = Some(e);
            return ControlFlow::Break(());
        }
        dte.push(s.mesh.dte);
        force.push(s.mesh.mesh_force);
        analyzer.push_sample(s);
        if want_plot {
            plot.t.push(s.t);
            plot.theta1.push(s.theta[0]);
            plot.theta2.push(s.theta[1]);
            plot.dte.push(s.mesh.dte);
            plot.k.push(s.mesh.stiffness);
        }
        written += 1;
        if let Some(bar) = &progress {
            if written % 4096 == 0 {
                bar.set_position(written);
            }
        }
        ControlFlow::Continue(())
    };
    let stats = simulate(&p.model, &p.run, sink)
        .map_err(|source| CliError::Model { context: "the simulation".into(), source })?;
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    if let Some(e) = failure {
        return Err(e);
    }
    if let Some(c) = csv {
        c.commit()?;
    }
    if let Some(n) = npy {
        n.commit()?;
    }
    let analysis = analyzer.finish();
    let summary = make_summary(case, p, stats, &dte, &force, written, names, &analysis);
    if let Some(a) = args {
        let json = serde_json::to_string_pretty(&summary).expect("a summary of finite numbers serialises");
        write_atomic(&a.out.join("summary.json"), format!("{json}\n").as_bytes())?;
        if a.plot {
            response_plot(case, p, &plot, &a.out)?;
            analysis_plots(&analysis, &a.out)?;
        }
    }
    Ok(summary)
}

/// DIR/spectrum.{png,svg} (mesh harmonics and sidebands marked) and DIR/tsa.{png,svg} (the
/// faulty tooth marked) of the run's analysis, when there is one.
fn analysis_plots(run: &RunAnalysis, dir: &Path) -> CliResult<()> {
    let Some(a) = &run.analysis else { return Ok(()) };
    let name = "dte_m";
    for (stem, figure) in [
        ("spectrum", crate::signal_plots::spectrum_figure(a, name)),
        ("tsa", crate::signal_plots::tsa_figure(a, name)),
    ] {
        for ext in ["png", "svg"] {
            crate::plot::save(&figure, &dir.join(format!("{stem}.{ext}")))?;
        }
    }
    Ok(())
}

fn progress_bar(count: u64) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() || count < 200_000 {
        return None;
    }
    let bar = indicatif::ProgressBar::with_draw_target(Some(count), indicatif::ProgressDrawTarget::stderr());
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "simulating {bar:40} {percent:>3}% samples {pos}/{len} eta {eta}",
    ) {
        bar.set_style(style);
    }
    Some(bar)
}

#[allow(clippy::too_many_arguments)]
fn make_summary(
    case: &Case,
    p: &Prepared,
    stats: geardyn::solver::SolverStats,
    dte: &Running,
    force: &Running,
    samples: u64,
    columns: Vec<String>,
    analysis: &RunAnalysis,
) -> Summary {
    let static_force = p.model.static_mesh_force();
    let (rtol, atol, step_s) = match p.run.solver.method {
        Method::DormandPrince { rtol, atol } => (Some(rtol), Some(atol), None),
        Method::Rk4 { step } => (None, None, Some(step)),
    };
    Summary {
        geometry: GeometryReport::new(&p.geometry, p.model.nominal_speed),
        stiffness: stiffness_report(p),
        solver: SolverReport { method: solver_name(&case.simulation).to_string(), rtol, atol, step_s, stats },
        dte_m: DteStats::from(dte),
        mesh_force_n: ForceStats { mean: force.mean(), max: force.max(), min: force.min(), static_force },
        dynamic_factor: force.max() / static_force,
        indicators: analysis.indicators.map(|i| serde_json::to_value(i).expect("indicators serialise")),
        analysis: Some(analysis.summary.clone()),
        run: RunReport {
            settle_s: p.run.settle,
            duration_s: p.run.duration,
            sample_rate_hz: p.run.sample_rate,
            samples,
            natural_frequency_hz: p.model.natural_frequency() / std::f64::consts::TAU,
            damping_coefficient_n_s_per_m: p.model.damping_coefficient,
            columns,
        },
    }
}

/// The `stiffness` object of summary.json: the report of `geardyn stiffness --json` over the span
/// it takes by default (one pinion revolution, or one gear revolution with a gear fault).
fn stiffness_report(p: &Prepared) -> serde_json::Value {
    let faults = &p.stiffness.faults;
    let revolutions = default_revolutions(&p.geometry, faults);
    let report =
        StiffnessReport::new(&p.geometry, &p.model.mesh, faults, revolutions, p.stiffness.mean.is_some());
    serde_json::to_value(report).expect("a report of finite numbers serialises")
}
