//! `[simulation]` (SPEC §7, §5.4) → the library's [`RunOptions`]: written duration (seconds or
//! pinion revolutions), settling time, output sample rate, solver. Every bad setting is an
//! [`InvalidKey`] naming the key, the value, the rule and the fix.

use geardyn::dynamics::RunOptions;
use geardyn::solver::{Method, SolverOptions};

use crate::error::InvalidKey;
use crate::schema::{invalid, SimulationSection, SolverName};

/// Written duration when neither `duration_s` nor `revolutions` is given, pinion revolutions.
pub const DEFAULT_REVOLUTIONS: f64 = 4.0;
/// Settling time when `settle_revolutions` is not given, pinion revolutions.
pub const DEFAULT_SETTLE_REVOLUTIONS: f64 = 2.0;
/// Output sample rate when `sample_rate_hz` is not given, Hz.
pub const DEFAULT_SAMPLE_RATE_HZ: f64 = 100_000.0;
/// Most samples a run may write (a guard against a unit slip in duration or rate).
pub const MAX_SAMPLES: f64 = 2e8;

/// Smallest relative tolerance of dopri5: 1e-13 ≈ 450 ε (ε = 2.2e-16), below which the local
/// error estimate is rounding noise (Hairer, Nørsett & Wanner, Solving ODEs I, §II.4).
pub const MIN_RTOL: f64 = 1e-13;
/// Largest absolute tolerance of dopri5 on the state (m along the line of action, and rad), m:
/// one micrometre, the order of the static deflection of a loaded tooth pair.
pub const MAX_ATOL_M: f64 = 1e-6;

/// What the conversion needs to know about the case besides the section.
#[derive(Debug, Clone, Copy)]
pub struct RunContext {
    /// Nominal pinion speed, rad/s.
    pub pinion_speed: f64,
    /// Mesh frequency z1 n1, Hz.
    pub mesh_frequency: f64,
    /// Natural frequency of the mesh mode √(k̄/m_e)/2π, Hz.
    pub natural_frequency: f64,
    /// The last time of an operating profile (s from the first written sample): the written
    /// duration when neither `duration_s` nor `revolutions` is given.
    pub profile_end: Option<f64>,
    /// A motor drive's pull-back rate b/J over 2π (b the slope of its torque line, J the
    /// rigid-body inertia it turns), Hz; 0 without a motor. The integrator must resolve it as
    /// it resolves the mesh mode.
    pub motor_frequency: f64,
}

/// The settling time of a section at the initial pinion speed (rad/s), s (0 for a bad
/// `settle_revolutions`, which [`run_options`] refuses).
pub fn settle_seconds(s: &SimulationSection, pinion_speed: f64) -> f64 {
    let revolutions = s.settle_revolutions.unwrap_or(DEFAULT_SETTLE_REVOLUTIONS);
    let settle = revolutions * std::f64::consts::TAU / pinion_speed;
    if settle.is_finite() && settle >= 0.0 {
        settle
    } else {
        0.0
    }
}

fn positive_key(key: &str, value: f64, fix: &str) -> Result<f64, InvalidKey> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(key, value, "must be a number greater than zero", fix))
    }
}

/// The run options of a `[simulation]` section.
pub fn run_options(s: &SimulationSection, ctx: &RunContext) -> Result<RunOptions, InvalidKey> {
    let revolution = std::f64::consts::TAU / ctx.pinion_speed;
    let duration = match (s.duration_s, s.revolutions) {
        (Some(d), None) => {
            positive_key("simulation.duration_s", d, "give the written duration in seconds, e.g. 0.2")?
        }
        (None, Some(r)) => {
            positive_key("simulation.revolutions", r, "give the written pinion revolutions, e.g. 4")?
                * revolution
        }
        (None, None) => match ctx.profile_end {
            Some(end) if end > 0.0 => end,
            _ => DEFAULT_REVOLUTIONS * revolution,
        },
        (Some(d), Some(r)) => {
            return Err(invalid(
                "simulation.duration_s",
                format!("{d} (with revolutions = {r})"),
                "the written duration is given twice",
                "give either duration_s or revolutions, not both",
            ))
        }
    };
    let settle_rev = s.settle_revolutions.unwrap_or(DEFAULT_SETTLE_REVOLUTIONS);
    if !(settle_rev.is_finite() && settle_rev >= 0.0) {
        return Err(invalid(
            "simulation.settle_revolutions",
            settle_rev,
            "must be zero or a positive number of pinion revolutions",
            "use 0 to write the start-up transient, or e.g. 2 to let it settle",
        ));
    }
    let rate = sample_rate(s, ctx)?;
    if duration * rate > MAX_SAMPLES {
        return Err(invalid(
            "simulation.sample_rate_hz",
            rate,
            &format!(
                "with a written duration of {duration:.4} s it would write more than {MAX_SAMPLES:e} samples"
            ),
            "lower the sample rate or the duration (or split the run)",
        ));
    }
    let solver = SolverOptions { method: method(s, ctx)?, ..SolverOptions::default() };
    let settle = settle_rev * revolution;
    check_work(s, (settle, duration), &solver, ctx)?;
    Ok(RunOptions { settle, duration, sample_rate: rate, solver })
}

/// Steps an adaptive run takes at least per mesh natural period T_n (Dormand–Prince resolves a
/// vibration with ~10–20 steps per period at rtol = 1e-8; 10 is a low estimate).
const MIN_STEPS_PER_NATURAL_PERIOD: f64 = 10.0;

/// A mesh natural frequency above this points to an input slip (gear meshes: 1–20 kHz), Hz.
const MAX_PLAUSIBLE_NATURAL_HZ: f64 = 1e6;

/// The work of a run, estimated before it starts: integrator steps = simulated time / step
/// (RK4), or ≥ [`MIN_STEPS_PER_NATURAL_PERIOD`] per natural period (dopri5). A run whose estimate
/// passes the solver's step limit would grind for minutes and then fail at that limit: it is
/// refused up front, naming the key that drives the work.
fn check_work(
    s: &SimulationSection,
    (settle, duration): (f64, f64),
    solver: &SolverOptions,
    ctx: &RunContext,
) -> Result<(), InvalidKey> {
    let limit = solver.max_steps as f64;
    let total = settle + duration;
    match solver.method {
        Method::Rk4 { step } => {
            let steps = total / step;
            if steps > limit {
                return Err(invalid(
                    "simulation.step_s",
                    step,
                    &format!(
                        "{total:.4} s simulated (settling and written) in steps of {step:e} s is {steps:.2e} RK4 \
                         steps, more than the solver's limit of {limit:e}"
                    ),
                    &format!(
                        "use about T_n/40 = {:.2e} s (T_n the mesh natural period), solver = \"dopri5\", or a shorter run",
                        1.0 / (40.0 * ctx.natural_frequency)
                    ),
                ));
            }
        }
        Method::DormandPrince { .. } => {
            let steps = total * ctx.natural_frequency.max(ctx.motor_frequency) * MIN_STEPS_PER_NATURAL_PERIOD;
            if steps > limit && ctx.motor_frequency > ctx.natural_frequency {
                return Err(invalid(
                    "operating.drive",
                    format!("\"motor\" at {:.4e} rpm", ctx.pinion_speed * 30.0 / std::f64::consts::PI),
                    &format!(
                        "the motor's torque line is so steep at this speed that it pulls the speed back at \
                         {:.2e} Hz (b/J/2π), above the mesh's natural frequency ({:.0} Hz): the run would need at \
                         least {steps:.2e} integrator steps, more than the solver's limit of {limit:e}",
                        ctx.motor_frequency, ctx.natural_frequency
                    ),
                    "use drive = \"speed\" (a prescribed speed) at this speed, raise operating.speed_rpm, or simulate less",
                ));
            }
            if steps > limit {
                let (key, value) = match (settle > duration, s.duration_s.is_some()) {
                    (true, _) => (
                        "simulation.settle_revolutions",
                        format!("{} ({settle:.4} s of settling)", s.settle_revolutions.unwrap_or_default()),
                    ),
                    (false, true) => ("simulation.duration_s", format!("{duration:.4}")),
                    (false, false) => (
                        "simulation.revolutions",
                        format!("{} ({duration:.4} s)", s.revolutions.unwrap_or_default()),
                    ),
                };
                return Err(invalid(
                    key,
                    value,
                    &format!(
                        "the run spans {:.2e} periods of the mesh natural frequency ({:.0} Hz), at least {steps:.2e} \
                         integrator steps, more than the solver's limit of {limit:e}{}",
                        total * ctx.natural_frequency,
                        ctx.natural_frequency,
                        if ctx.natural_frequency > MAX_PLAUSIBLE_NATURAL_HZ {
                            format!(
                                "; a natural frequency √(k̄/m_e)/2π above {MAX_PLAUSIBLE_NATURAL_HZ:.0e} Hz (gear meshes: \
                                 1–20 kHz) points to an inertia too small (pinion/gear.inertia_kgm2, density_kg_m3, \
                                 face_width_mm) or a stiffness too large (stiffness.*)"
                            )
                        } else {
                            String::new()
                        }
                    ),
                    "simulate less (duration_s or revolutions, and settle_revolutions), split the run, or check the \
                     inertias and the stiffness",
                ));
            }
        }
    }
    Ok(())
}

fn sample_rate(s: &SimulationSection, ctx: &RunContext) -> Result<f64, InvalidKey> {
    let rate = s.sample_rate_hz.unwrap_or(DEFAULT_SAMPLE_RATE_HZ);
    let key = "simulation.sample_rate_hz";
    let rate = positive_key(key, rate, "give the output sample rate in Hz, e.g. 100000")?;
    let nyquist = 2.0 * ctx.mesh_frequency;
    if rate < nyquist {
        return Err(invalid(
            key,
            rate,
            &format!(
                "must be at least twice the mesh frequency ({:.1} Hz), {nyquist:.1} Hz, or the mesh vibration aliases",
                ctx.mesh_frequency
            ),
            &format!(
                "use ≥ {:.0} Hz to resolve the mesh natural frequency of {:.0} Hz (e.g. 100000)",
                10.0 * ctx.natural_frequency,
                ctx.natural_frequency
            ),
        ));
    }
    Ok(rate)
}

fn method(s: &SimulationSection, ctx: &RunContext) -> Result<Method, InvalidKey> {
    let period = 1.0 / ctx.natural_frequency;
    match s.solver() {
        SolverName::Dopri5 => {
            if let Some(step) = s.step_s {
                return Err(invalid(
                    "simulation.step_s",
                    step,
                    "is the fixed step of solver = \"rk4\"; the adaptive dopri5 chooses its own steps and would ignore it",
                    "remove step_s (dopri5 is controlled by rtol and atol), or set solver = \"rk4\"",
                ));
            }
            let Method::DormandPrince { rtol: default_rtol, atol: default_atol } =
                SolverOptions::default().method
            else {
                unreachable!("the library's default solver is Dormand–Prince")
            };
            let rtol = s.rtol.unwrap_or(default_rtol);
            if !(MIN_RTOL..1.0).contains(&rtol) {
                return Err(invalid(
                    "simulation.rtol",
                    rtol,
                    &format!(
                        "the relative tolerance must lie in [{MIN_RTOL:e}, 1): below ~500 machine epsilons \
                         double precision cannot meet it and the step size collapses"
                    ),
                    "use e.g. 1e-8 (tighter: 1e-10, looser: 1e-6)",
                ));
            }
            let atol = positive_key(
                "simulation.atol",
                s.atol.unwrap_or(default_atol),
                "give the absolute tolerance in metres along the line of action, e.g. 1e-12",
            )?;
            if atol > MAX_ATOL_M {
                return Err(invalid(
                    "simulation.atol",
                    atol,
                    &format!(
                        "an absolute tolerance above {MAX_ATOL_M:e} m is as large as the tooth deflection it \
                         should resolve (micrometres): the error control would accept any step"
                    ),
                    "use e.g. 1e-12 (about 1e-6 of a typical deflection)",
                ));
            }
            Ok(Method::DormandPrince { rtol, atol })
        }
        SolverName::Rk4 => {
            let step = s.step_s.unwrap_or(period / 40.0);
            let step = positive_key("simulation.step_s", step, "give the RK4 step in seconds, e.g. 2e-6")?;
            if step > period / 4.0 {
                return Err(invalid(
                    "simulation.step_s",
                    step,
                    &format!(
                        "the RK4 step must resolve the mesh natural period T_n = {period:.3e} s (at most T_n/4 = {:.3e} s)",
                        period / 4.0
                    ),
                    &format!("use about T_n/40 = {:.2e} s, or solver = \"dopri5\"", period / 40.0),
                ));
            }
            Ok(Method::Rk4 { step })
        }
    }
}
