//! `geardyn stiffness CASE [--set ..] [--out k.csv] [--json] [--plot k.png|k.svg] [--crack-table]
//! [--revolutions R]` (SPEC §7).
//!
//! - Default: a readable table of the report; `--json`: the [`StiffnessReport`] object.
//! - `--out`: CSV over the span, `theta1_rad,k_n_per_m,pairs,k_slot0_n_per_m,…` (one column per
//!   pair slot, 0 when the slot is empty), 256 rows per mesh period, written atomically.
//! - `--plot`: k(θ1) in N/µm against the pinion angle in degrees over the span, single-contact
//!   zones shaded, healthy and faulty curves together when the case has faults.
//! - Span: `--revolutions R` pinion revolutions; by default one pinion revolution, or, when a
//!   fault sits on the gear, ⌈z2/z1⌉ pinion revolutions so that every gear tooth engages once
//!   (a faulty gear tooth need not meet the pinion in its first revolution).
//! - `--crack-table`: crack depth 0.5 … 4 mm → largest stiffness reduction, for the case's first
//!   root crack (its wheel, tooth, angle) or else pinion tooth 0 at 45°.

use std::fmt::Write as _;
use std::path::Path;

use geardyn::{Geometry, MeshStiffness, StiffnessOptions};

use crate::error::CliResult;
use crate::output::{print_stdout, write_atomic, wrote};
use crate::plot::{save, Band, Figure, Panel, Series};
use geardyn_case::stiffness_report::{
    stiffness_analysis, StiffnessAnalysis, StiffnessCurve, StiffnessReport, SAMPLES_PER_PERIOD,
};

/// Command-line options of `geardyn stiffness`.
#[derive(Debug, Clone, Default)]
pub struct StiffnessArgs {
    /// Print JSON.
    pub json: bool,
    /// CSV output.
    pub out: Option<std::path::PathBuf>,
    /// Plot output.
    pub plot: Option<std::path::PathBuf>,
    /// Add the crack table.
    pub crack_table: bool,
    /// Span in pinion revolutions.
    pub revolutions: Option<f64>,
    /// Plot of the generated tooth.
    pub tooth_plot: Option<std::path::PathBuf>,
}

/// Runs the command.
pub fn run(path: &Path, overrides: &[String], args: &StiffnessArgs) -> CliResult<()> {
    let loaded = geardyn_case::load::load_case(path, overrides)?;
    if loaded.case.is_train() {
        return train(path, &loaded, args);
    }
    let StiffnessAnalysis { geometry, options, mesh, report, revolutions } =
        stiffness_analysis(&loaded, args.revolutions, args.crack_table)?;
    if let Some(out) = &args.out {
        write_atomic(out, csv(&StiffnessCurve::sample(&mesh, revolutions)).as_bytes())?;
    }
    if let Some(plot) = &args.plot {
        save(&figure(&geometry, &mesh, &options, &report), plot)?;
    }
    if let Some(file) = &args.tooth_plot {
        save(&crate::plot::tooth::tooth_figure(&geometry, &options.faults)?, file)?;
    }
    if args.json {
        let text = serde_json::to_string_pretty(&report).expect("a report of finite numbers serialises");
        print_stdout(&format!("{text}\n"));
    } else {
        let files = wrote(&[args.out.as_deref(), args.plot.as_deref()]);
        print_stdout(&format!("geardyn stiffness — {}\n\n{}{files}", path.display(), to_text(&report)));
    }
    Ok(())
}

/// The CSV text of the curve (k to 7 digits, θ1 to 1e-9 rad).
fn csv(curve: &StiffnessCurve) -> String {
    let mut out = curve.column_names().join(",");
    out.push('\n');
    for (i, theta) in curve.theta1_rad.iter().enumerate() {
        let _ = write!(out, "{theta:.9},{:.6e},{}", curve.k_n_per_m[i], curve.pairs[i]);
        for slot in &curve.slots {
            let _ = write!(out, ",{:.6e}", slot[i]);
        }
        out.push('\n');
    }
    out
}

/// k(θ1) over the span, N/µm against degrees, single contact shaded.
fn figure(
    geometry: &Geometry,
    mesh: &MeshStiffness,
    options: &StiffnessOptions,
    report: &StiffnessReport,
) -> Figure {
    let kin = mesh.kinematics;
    let revs = report.revolution_span_pinion_revolutions;
    let n = ((revs * f64::from(kin.teeth[0])).round() as usize).max(1) * SAMPLES_PER_PERIOD;
    let span = revs * 2.0 * std::f64::consts::PI;
    let theta: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64 * span).collect();
    let deg: Vec<f64> = theta.iter().map(|t| t.to_degrees()).collect();
    let faulty = !options.faults.is_empty();
    let pairs: Vec<usize> = theta.iter().map(|t| mesh.contacts(*t).len).collect();
    let healthy: Vec<f64> = theta.iter().map(|t| mesh.healthy_mesh_stiffness(*t) * 1e-6).collect();
    let mut series = zone_pieces(&deg, &healthy, &pairs, if faulty { "healthy" } else { "" }, 0);
    if faulty {
        let k: Vec<f64> = theta.iter().map(|t| mesh.mesh_stiffness(*t) * 1e-6).collect();
        series.extend(zone_pieces(&deg, &k, &pairs, "with faults", 1));
    }
    // Single contact: from the exit of the leaving pair, (ε − 1) φ after an entry, to the next entry.
    let phi = kin.angular_pitch;
    let single_from = (geometry.contact_ratio - 1.0).fract() * phi;
    let periods = (span / phi).ceil() as usize;
    let bands = (0..periods)
        .map(|j| {
            let a = (j as f64 * phi + single_from).to_degrees();
            let b = ((j + 1) as f64 * phi).min(span).to_degrees();
            Band { x: (a, b), color: 2, label: "single-pair contact".into() }
        })
        .filter(|b| b.x.0 < b.x.1)
        .collect();
    let what =
        if revs == 1.0 { "one pinion revolution".to_string() } else { format!("{revs} pinion revolutions") };
    let mut title = format!("Mesh stiffness k(θ₁), {} model, over {what}", report.model);
    if faulty {
        title.push_str(&format!(" — {}", report.faults.join("; ")));
    }
    let model_is_scaled =
        options.mean.map(|m| format!(", scaled to mean {:.1} N/µm", m * 1e-6)).unwrap_or_default();
    let y_range = Some(headroom(&series));
    Figure {
        title: format!("{title}{model_is_scaled}"),
        panels: vec![Panel {
            x_label: "pinion angle θ₁ (deg)".into(),
            y_label: "k (N/µm)".into(),
            series,
            bands,
            markers: vec![],
            x_range: Some((0.0, span.to_degrees())),
            y_range,
            legend: Default::default(),
        }],
        size: Some((1400, 560)),
    }
}

/// y range of the curves with room above for the legend.
fn headroom(series: &[Series]) -> (f64, f64) {
    let all = series.iter().flat_map(|s| s.y.iter().copied());
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let pad = (hi - lo).max(1e-3 * hi.abs()).max(1e-9);
    (lo - 0.06 * pad, hi + 0.22 * pad)
}

/// A curve cut into one series per contact zone (where the number of pairs changes), joined
/// by two-point series across each jump: a thick bitmap polyline draws miter spikes where it
/// turns back on itself at a jump, a lone segment has no joint. Only the first piece carries the
/// legend label.
fn zone_pieces(x: &[f64], y: &[f64], pairs: &[usize], label: &str, color: usize) -> Vec<Series> {
    let mut pieces: Vec<Series> = Vec::new();
    for i in 0..x.len() {
        if i == 0 || pairs[i] != pairs[i - 1] {
            let label = if pieces.is_empty() { label.to_string() } else { String::new() };
            pieces.push(Series { label, x: vec![], y: vec![], color, stems: false });
        }
        let piece = pieces.last_mut().expect("a piece was started");
        piece.x.push(x[i]);
        piece.y.push(y[i]);
    }
    let jumps: Vec<Series> = pieces
        .windows(2)
        .map(|w| {
            let (a, b) = (&w[0], &w[1]);
            let (xa, ya) = (a.x[a.x.len() - 1], a.y[a.y.len() - 1]);
            Series { label: String::new(), x: vec![xa, b.x[0]], y: vec![ya, b.y[0]], color, stems: false }
        })
        .collect();
    pieces.extend(jumps);
    pieces
}

/// The readable table.
fn to_text(r: &StiffnessReport) -> String {
    let mut t = String::new();
    let um = |v: f64| v * 1e-6;
    let _ = writeln!(
        t,
        "model                         {}{}",
        r.model,
        if r.scaled_to_mean { " (scaled to the given mean)" } else { "" }
    );
    let _ = writeln!(t, "\nhealthy mesh, one mesh period          N/µm");
    for (name, v) in [
        ("mean", r.mean_n_per_m),
        ("max", r.max_n_per_m),
        ("min", r.min_n_per_m),
        ("mean in single contact", r.single_contact_mean_n_per_m),
        ("mean in double contact", r.double_contact_mean_n_per_m),
    ] {
        let _ = writeln!(t, "  {name:<28} {:>10.2}", um(v));
    }
    let _ = writeln!(t, "\nwith faults, {} pinion revolution(s)", r.revolution_span_pinion_revolutions);
    for (name, v) in [
        ("mean", r.revolution_mean_n_per_m),
        ("max", r.revolution_max_n_per_m),
        ("min", r.revolution_min_n_per_m),
    ] {
        let _ = writeln!(t, "  {name:<28} {:>10.2}", um(v));
    }
    let _ = writeln!(t, "  {:<28} {:>10.2} %", "largest reduction", r.max_reduction_percent);
    for f in &r.faults {
        let _ = writeln!(t, "  fault: {f}");
    }
    for e in &r.fault_effects {
        let _ = writeln!(
            t,
            "  effect of {}: over {:.3}–{:.3} mm of the path, pair stiffness −{:.1} % (mean −{:.1} %), mesh stiffness \
             −{:.1} % at most, down to {:.2} N/µm",
            e.fault,
            e.extent_mm[0],
            e.extent_mm[1],
            e.pair_reduction_max_percent,
            e.pair_reduction_mean_percent,
            e.mesh_reduction_max_percent,
            um(e.mesh_min_n_per_m)
        );
    }
    let _ = writeln!(t, "\nreferences                             N/µm");
    let _ = writeln!(t, "  {:<36} {:>10.2}", "Hertz contact k_h", um(r.hertz_n_per_m));
    let _ = writeln!(t, "  {:<36} {:>10.2}", "ISO 6336-1 c′·b (single pair)", um(r.iso6336_c_prime_n_per_m));
    let _ = writeln!(t, "  {:<36} {:>10.2}", "ISO 6336-1 c_γα·b (mesh mean)", um(r.iso6336_c_gamma_n_per_m));
    if let Some(pe) = &r.potential_energy {
        let _ = writeln!(
            t,
            "  {:<36} {:>10.2} / {:.2} / {:.2}",
            "potential energy mean / max / min",
            um(pe.mean_n_per_m),
            um(pe.max_n_per_m),
            um(pe.min_n_per_m)
        );
    }
    if let Some(ct) = &r.crack_table {
        let _ = writeln!(
            t,
            "\ncrack table: {} tooth {}, crack at {:.1}° (model holds to {:.2} mm)",
            ct.wheel, ct.tooth, ct.angle_deg, ct.max_depth_mm
        );
        let _ = writeln!(t, "  depth (mm)   largest reduction (%)   single-contact reduction (%)");
        for row in &ct.rows {
            let _ = writeln!(
                t,
                "  {:>10.1}   {:>21.2}   {:>28.2}",
                row.depth_mm, row.max_reduction_percent, row.single_contact_reduction_percent
            );
        }
    }
    for w in &r.warnings {
        let _ = writeln!(t, "\nwarning: {w}");
    }
    t
}

/// `stiffness` of a gear train: each mesh's report (JSON keyed by mesh, or a table per mesh).
fn train(path: &Path, loaded: &geardyn_case::LoadedCase, args: &StiffnessArgs) -> CliResult<()> {
    if args.out.is_some() || args.plot.is_some() || args.tooth_plot.is_some() {
        return Err(crate::error::CliError::from(geardyn_case::CaseError::Usage(
            "--out, --plot and --tooth-plot write one mesh's curve: for a gear train pick the mesh's pair \
             (or use --json, which reports every mesh)"
                .into(),
        )));
    }
    let reports = geardyn_case::train::per_mesh(loaded, |sub| {
        Ok(stiffness_analysis(sub, args.revolutions, args.crack_table)?.report)
    })?;
    let heading = format!("geardyn stiffness — {} (gear train)", path.display());
    crate::output::print_per_mesh(&heading, &reports, args.json, to_text);
    Ok(())
}
