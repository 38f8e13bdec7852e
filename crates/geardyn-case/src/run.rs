//! Model → run: integrates a [`Prepared`] case, streams every output sample to an observer (the
//! CLI's CSV/NPY writers and plots, the Python module's recorder), and returns the [`Run`]: the
//! summary (solver statistics, DTE and force statistics, dynamic factor, indicators) and the
//! signal analysis. Statistics are accumulated while the samples stream past, so a run's memory
//! does not grow with its duration unless the observer keeps the samples.

use geardyn::dynamics::{simulate as integrate_model, Sample};
use geardyn::solver::{Method, SolverStats};

use crate::analysis::{analyzer_for, RunAnalysis};
use crate::channels::{row, Channel};
use crate::error::{CaseError, CaseResult};
use crate::geometry::GeometryReport;
use crate::pipeline::Prepared;
use crate::stiffness_report::{default_revolutions, StiffnessReport};
use crate::summary::{DteStats, ForceStats, RunReport, Running, SolverReport, Summary};

/// A finished run: its summary and its signal analysis.
#[derive(Debug)]
pub struct Run {
    /// `summary.json`.
    pub summary: Summary,
    /// The analysis of the record (spectra, TSA, indicators) for plots; its settings and
    /// diagnostics are in `summary.analysis`.
    pub analysis: RunAnalysis,
}

/// Why an observed run stopped: the case or the solver, or the observer itself.
#[derive(Debug)]
pub enum RunError<E> {
    /// The model or the solver failed.
    Case(CaseError),
    /// The observer returned an error (e.g. a write failed); the run stopped observing then.
    Observer(E),
}

impl<E> From<CaseError> for RunError<E> {
    fn from(e: CaseError) -> Self {
        RunError::Case(e)
    }
}

/// Runs a prepared case and returns its summary and analysis, keeping no samples.
pub fn simulate(p: &Prepared) -> CaseResult<Run> {
    simulate_observed(p, |_| Ok::<(), std::convert::Infallible>(())).map_err(|e| match e {
        RunError::Case(e) => e,
        RunError::Observer(never) => match never {},
    })
}

/// Runs a prepared case, handing every output sample (uniform in time) to `observe` in order.
/// After the observer's first error no more samples are handed to it, and that error is
/// returned when the integration ends.
pub fn simulate_observed<E>(
    p: &Prepared,
    mut observe: impl FnMut(&Sample) -> Result<(), E>,
) -> Result<Run, RunError<E>> {
    let count = p.sample_count()?;
    let mut analyzer = analyzer_for(&p.case, p, usize::try_from(count).unwrap_or(0))?;
    let (mut dte, mut force) = (Running::default(), Running::default());
    let mut failure: Option<E> = None;
    let mut written = 0u64;
    let sink = |s: &Sample| {
        if failure.is_some() {
            return;
        }
        if let Err(e) = observe(s) {
            failure = Some(e);
            return;
        }
        dte.push(s.mesh.dte);
        force.push(s.mesh.mesh_force);
        analyzer.push_sample(s);
        written += 1;
    };
    let stats = integrate_model(&p.model, &p.run, sink).map_err(CaseError::model("the simulation"))?;
    if let Some(e) = failure {
        return Err(RunError::Observer(e));
    }
    let analysis = analyzer.finish();
    let summary = make_summary(p, stats, &dte, &force, written, &analysis);
    Ok(Run { summary, analysis })
}

/// Every channel of a run in memory, column by column (what the Python module returns).
#[derive(Debug, Clone)]
pub struct Recording {
    /// The channels, in column order.
    pub channels: Vec<Channel>,
    /// One vector of samples per channel.
    pub data: Vec<Vec<f64>>,
}

impl Recording {
    /// The samples of the channel `name`.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.channels.iter().position(|c| c.name == name).map(|i| self.data[i].as_slice())
    }
}

/// Runs a prepared case and keeps every channel in memory.
pub fn simulate_recorded(p: &Prepared) -> CaseResult<(Run, Recording)> {
    let channels = p.channels();
    let slots = p.model.mesh.kinematics.slots;
    let capacity = usize::try_from(p.sample_count()?).unwrap_or(0);
    let mut data: Vec<Vec<f64>> = channels.iter().map(|_| Vec::with_capacity(capacity)).collect();
    let mut values = Vec::with_capacity(channels.len());
    let run = simulate_observed(p, |s| {
        row(s, slots, &mut values);
        for (column, v) in data.iter_mut().zip(&values) {
            column.push(*v);
        }
        Ok::<(), std::convert::Infallible>(())
    })
    .map_err(|e| match e {
        RunError::Case(e) => e,
        RunError::Observer(never) => match never {},
    })?;
    Ok((run, Recording { channels, data }))
}

fn make_summary(
    p: &Prepared,
    stats: SolverStats,
    dte: &Running,
    force: &Running,
    samples: u64,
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
        solver: SolverReport {
            method: p.case.simulation.solver().as_str().to_string(),
            rtol,
            atol,
            step_s,
            stats,
        },
        dte_m: DteStats::from(dte),
        mesh_force_n: ForceStats { mean: force.mean(), max: force.max(), min: force.min(), static_force },
        dynamic_factor: force.max() / static_force,
        indicators: analysis.indicators,
        analysis: Some(analysis.summary.clone()),
        run: RunReport {
            settle_s: p.run.settle,
            duration_s: p.run.duration,
            sample_rate_hz: p.run.sample_rate,
            samples,
            natural_frequency_hz: p.model.natural_frequency() / std::f64::consts::TAU,
            damping_coefficient_n_s_per_m: p.model.damping_coefficient,
            columns: p.channels().into_iter().map(|c| c.name).collect(),
        },
    }
}

/// The `stiffness` object of summary.json: the report of `geardyn stiffness --json` over the span
/// it takes by default (one pinion revolution, or one gear revolution with a gear fault).
fn stiffness_report(p: &Prepared) -> StiffnessReport {
    let faults = &p.stiffness.faults;
    let revolutions = default_revolutions(&p.geometry, faults);
    let form = p.case.stiffness.tooth_form();
    StiffnessReport::new(&p.geometry, &p.model.mesh, faults, revolutions, p.stiffness.mean.is_some(), form)
}
