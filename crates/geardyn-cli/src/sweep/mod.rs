//! `geardyn sweep CASE --vary KEY=LIST ... --out DIR [--jobs N] [--shard i/N]`: the cartesian
//! product of the variations, run in parallel (rayon) with a progress bar, one result file per
//! case written atomically as it finishes; a re-run skips finished cases; a failing case is
//! recorded with its error and does not stop the sweep; `results.csv` holds one row per case.

pub mod store;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use geardyn_case::CaseError;

use crate::error::{CliError, CliResult};
use crate::limits::{check_jobs, read_text_bounded, MAX_CASE_FILE_BYTES, MAX_SWEEP_CASES};
use crate::output::check_free_space;
use geardyn_case::load::parse_case;
use geardyn_case::schema::Case;
use geardyn_case::sweep::{expand, parse_varies, row_of, PlannedCase, Shard, Vary};
use store::{CaseResult, Manifest, SweepDir};

/// What a sweep runs per case: the summary scalars `(column, value)` or the reason it failed.
pub type Runner<'a> = dyn Fn(&Case, &Path) -> Result<Vec<(String, f64)>, String> + Sync + 'a;

/// A cheap check of one case (build it, do not run it): the sweep stops before running anything
/// when the first and the last case fail it for the same reason.
pub type Preflight<'a> = dyn Fn(&Case, &Path) -> Result<(), CaseError> + Sync + 'a;

/// The options of `geardyn sweep`.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The base case file.
    pub case: PathBuf,
    /// `--set` overrides for every case.
    pub overrides: Vec<String>,
    /// `--vary` options as given.
    pub varies: Vec<String>,
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    pub jobs: Option<usize>,
    /// `--shard i/N` as given.
    pub shard: Option<String>,
}

/// Counts of a finished sweep run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SweepOutcome {
    /// Cases of this shard that ran now and succeeded.
    pub ok: usize,
    /// Cases that ran now and failed.
    pub failed: usize,
    /// Cases skipped because a result was already stored.
    pub skipped: usize,
    /// Rows in the results file.
    pub rows: usize,
    /// Rows of the results file whose case failed (this run or an earlier one).
    pub failed_rows: usize,
    /// The distinct reasons of those failures, in case order.
    pub reasons: Vec<FailureReason>,
    /// The results file.
    pub results: PathBuf,
}

/// Runs (or resumes) a sweep. `columns` are the summary scalars of the results file, in order;
/// the runner returns values for (some of) them.
pub fn run(
    options: &SweepOptions,
    columns: &[&str],
    runner: &Runner,
    preflight: &Preflight,
) -> CliResult<SweepOutcome> {
    let text = read_text_bounded(&options.case, MAX_CASE_FILE_BYTES, "read case file")?;
    parse_case(&text, &options.case, &options.overrides)?; // the base case must be well-formed
    let varies = parse_varies(&options.varies)?;
    check_case_count(&varies)?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = options.jobs.map_or(Ok(cores), |j| check_jobs(j, cores))?;
    let shard = options.shard.as_deref().map(Shard::parse).transpose()?.unwrap_or(Shard::ALL);
    let planned = expand(&varies);
    stop_if_every_case_fails(&text, options, &planned, &varies, preflight)?;
    let manifest = Manifest {
        case_file: options.case.display().to_string(),
        case_text: text.clone(),
        overrides: options.overrides.clone(),
        varies: varies.clone(),
    };
    let store = SweepDir::open(&options.out, &manifest)?;
    let mine: Vec<&PlannedCase> = planned.iter().filter(|c| shard.contains(c.index)).collect();
    let todo: Vec<&PlannedCase> = mine.iter().copied().filter(|c| !store.is_done(&c.id)).collect();
    let skipped = mine.len() - todo.len();
    let estimate = CASE_FILE_BYTES * 2 * todo.len() as u64;
    check_free_space(&options.out, estimate, "the sweep's case files and results.csv")?;

    let progress = indicatif::ProgressBar::new(todo.len() as u64);
    progress.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cases  {elapsed_precise} elapsed, ETA {eta_precise}  {msg}",
        )
        .expect("valid template"),
    );
    let failed = AtomicUsize::new(0);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| CliError::usage(format!("cannot start {jobs} worker threads: {e}")))?;
    pool.install(|| {
        todo.par_iter().try_for_each(|case| {
            let result = run_case(case, &text, options, runner);
            if result.status != "ok" {
                failed.fetch_add(1, Ordering::Relaxed);
                progress.set_message(format!("{} failed", failed.load(Ordering::Relaxed)));
            }
            store.record(&result)?;
            progress.inc(1);
            Ok::<(), CliError>(())
        })
    })?;
    progress.finish_and_clear();
    let (results, rows, failed_rows) = store.assemble(&planned, shard, &varies, columns)?;
    let failed = failed.into_inner();
    let reasons = distinct_reasons(&failed_rows);
    let failed_rows = failed_rows.len();
    Ok(SweepOutcome { ok: todo.len() - failed, failed, skipped, rows, failed_rows, reasons, results })
}

/// One reason some cases of a sweep failed: the error, how many cases gave it, and the first
/// of them (its id and varied values).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FailureReason {
    /// The error message of the `error` column.
    pub error: String,
    /// The cases that failed with it.
    pub cases: usize,
    /// The first of them.
    pub first_id: String,
    /// Its varied `(key, value)` pairs.
    pub first_values: Vec<(String, String)>,
}

/// The distinct errors of failed rows (in the rows' order), each with its first case.
pub fn distinct_reasons(failed: &[CaseResult]) -> Vec<FailureReason> {
    let mut reasons: Vec<FailureReason> = Vec::new();
    for r in failed {
        let error = r.error.clone().unwrap_or_else(|| "(no reason recorded)".into());
        match reasons.iter_mut().find(|x| x.error == error) {
            Some(x) => x.cases += 1,
            None => reasons.push(FailureReason {
                error,
                cases: 1,
                first_id: r.id.clone(),
                first_values: r.values.clone(),
            }),
        }
    }
    reasons
}

/// Most distinct failure reasons a sweep prints (the rest are in the `error` column).
pub const REASONS_SHOWN: usize = 5;

/// The reasons as lines for the terminal, the first [`REASONS_SHOWN`]: `  c000001
/// (key=value): error` with the number of cases that share it.
pub fn reasons_text(reasons: &[FailureReason]) -> String {
    let mut out = String::new();
    for r in reasons.iter().take(REASONS_SHOWN) {
        let values: Vec<String> = r.first_values.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let more = match r.cases {
            1 => String::new(),
            n => format!(" and {} more case{}", n - 1, if n == 2 { "" } else { "s" }),
        };
        out.push_str(&format!(
            "\n  {} ({}){more}: {}",
            r.first_id,
            values.join(", "),
            r.error.trim_end().replace('\n', "; ")
        ));
    }
    if reasons.len() > REASONS_SHOWN {
        out.push_str(&format!(
            "\n  … and {} more distinct reasons in the `error` column",
            reasons.len() - REASONS_SHOWN
        ));
    }
    out
}

/// A generous size of one case's result file (`cases/cNNNNNN.json`: id, values, 24 scalars),
/// bytes; its row in `results.csv` is smaller.
const CASE_FILE_BYTES: u64 = 2048;

/// The product of the value counts must stay within [`MAX_SWEEP_CASES`]; checked (without
/// overflow) before the cases are expanded.
fn check_case_count(varies: &[Vary]) -> CliResult<()> {
    let total = varies.iter().try_fold(1u64, |n, v| n.checked_mul(v.values.len() as u64));
    match total {
        Some(n) if n <= MAX_SWEEP_CASES => Ok(()),
        _ => {
            let counts: Vec<String> =
                varies.iter().map(|v| format!("{} ({})", v.key, v.values.len())).collect();
            Err(CliError::usage(format!(
                "--vary {}: the product is {} cases, more than the {MAX_SWEEP_CASES} a sweep runs at most; \
                 give fewer values, or split the sweep into several --out directories",
                counts.join(" × "),
                total.map_or("more than 2^64".to_string(), |n| n.to_string())
            )))
        }
    }
}

/// Builds the first and the last case (without running them); when both fail for the same
/// reason — the same key, not one the sweep varies, or the same message — every case shares the
/// error, and the sweep stops with it before it runs or writes anything.
fn stop_if_every_case_fails(
    text: &str,
    options: &SweepOptions,
    planned: &[PlannedCase],
    varies: &[Vary],
    preflight: &Preflight,
) -> CliResult<()> {
    let (Some(first), Some(last)) = (planned.first(), planned.last()) else { return Ok(()) };
    let attempt = |c: &PlannedCase| -> Result<(), CaseError> {
        let mut sets = options.overrides.clone();
        sets.extend(c.values.iter().map(|(k, v)| format!("{k}={v}")));
        let case = parse_case(text, &options.case, &sets)?;
        preflight(&case, &options.case)
    };
    let (Err(a), Err(b)) = (attempt(first), attempt(last)) else { return Ok(()) };
    if !same_cause(&a, &b, varies) {
        return Ok(());
    }
    let what = if planned.len() == 1 {
        "the sweep's one case fails"
    } else {
        "every case of the sweep fails the same way (the first and the last were checked)"
    };
    Err(CliError::usage(format!("{what}, so none was run and nothing was written: {}", CliError::from(a))))
}

/// Whether two cases' errors have one cause shared by the whole sweep.
fn same_cause(a: &CaseError, b: &CaseError, varies: &[Vary]) -> bool {
    match (a, b) {
        (CaseError::Invalid(x), CaseError::Invalid(y)) => {
            x.key == y.key && !varies.iter().any(|v| v.key == x.key)
        }
        (CaseError::Override { message: x, .. }, CaseError::Override { message: y, .. }) => x == y,
        _ => a.to_string() == b.to_string(),
    }
}

/// Runs one case; any error (bad combination, solver failure, even a panic) becomes a
/// `failed` result with its message.
fn run_case(case: &PlannedCase, text: &str, options: &SweepOptions, runner: &Runner) -> CaseResult {
    let mut sets = options.overrides.clone();
    sets.extend(case.values.iter().map(|(k, v)| format!("{k}={v}")));
    let outcome = match parse_case(text, &options.case, &sets) {
        Ok(c) => std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| runner(&c, &options.case)))
            .unwrap_or_else(|_| Err("internal error (panic) in this case; please report it".into())),
        Err(e) => Err(e.to_string()),
    };
    row_of(case, outcome)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// A cheap runner: the geometry's contact ratio (fails where the pair cannot mesh).
    fn contact_ratio(case: &Case, _: &Path) -> Result<Vec<(String, f64)>, String> {
        let pair = case.gear_pair().map_err(|e| e.to_string())?;
        let g = geardyn::Geometry::new(&pair).map_err(|e| e.to_string())?;
        Ok(vec![("contact_ratio".into(), g.contact_ratio)])
    }

    /// Every case is built (its gear pair checked) in the preflight.
    fn build(case: &Case, _: &Path) -> Result<(), CaseError> {
        case.gear_pair()?;
        Ok(())
    }

    fn options(out: &Path, shard: Option<&str>) -> SweepOptions {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper.toml");
        SweepOptions {
            case: root,
            overrides: vec![],
            varies: vec!["pinion.teeth=8,12,19,25".into(), "pair.addendum_coef=0.6:1.0:5".into()],
            out: out.to_path_buf(),
            jobs: Some(2),
            shard: shard.map(String::from),
        }
    }

    #[test]
    fn a_sweep_runs_every_case_records_failures_and_resumes_without_rerunning() {
        let dir = tempfile::tempdir().unwrap();
        let calls = Mutex::new(Vec::new());
        let counting = |c: &Case, p: &Path| {
            calls.lock().unwrap().push(c.pinion.teeth);
            contact_ratio(c, p)
        };
        let first = run(&options(dir.path(), None), &["contact_ratio"], &counting, &build).unwrap();
        assert_eq!(first.ok + first.failed, 20);
        assert!(first.failed > 0, "small addenda and 8 teeth cannot mesh: recorded, not fatal");
        assert_eq!(first.rows, 20);
        // "Kill": forget three finished cases, then resume: only those three run again.
        for id in ["c000003", "c000011", "c000019"] {
            std::fs::remove_file(dir.path().join(format!("cases/{id}.json"))).unwrap();
        }
        calls.lock().unwrap().clear();
        let second = run(&options(dir.path(), None), &["contact_ratio"], &counting, &build).unwrap();
        assert_eq!((second.skipped, calls.lock().unwrap().len()), (17, 3));
        let text = std::fs::read_to_string(&second.results).unwrap();
        let ids: Vec<&str> = text.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
        let expected: Vec<String> = (0..20).map(|i| format!("c{i:06}")).collect();
        assert_eq!(ids, expected, "every case once, in order");
        assert!(text.lines().next().unwrap().starts_with("case_id,status,pinion.teeth,pair.addendum_coef,"));
    }

    #[test]
    fn the_distinct_reasons_name_their_first_case_and_count_the_others() {
        let row = |i: usize, v: &str, error: &str| CaseResult {
            index: i,
            id: format!("c{i:06}"),
            values: vec![("operating.speed_rpm".into(), v.into())],
            status: "failed".into(),
            error: Some(error.into()),
            scalars: vec![],
        };
        let failed = [row(0, "-5", "negative"), row(1, "abc", "not a number"), row(2, "-6", "negative")];
        let reasons = distinct_reasons(&failed);
        assert_eq!(reasons.len(), 2);
        assert_eq!((reasons[0].cases, reasons[0].first_id.as_str()), (2, "c000000"));
        let text = reasons_text(&reasons);
        assert_eq!(
            text,
            "\n  c000000 (operating.speed_rpm=-5) and 1 more case: negative\n  c000001 (operating.speed_rpm=abc): not a number"
        );
        let many: Vec<CaseResult> = (0..8).map(|i| row(i, &i.to_string(), &format!("reason {i}"))).collect();
        let text = reasons_text(&distinct_reasons(&many));
        assert_eq!(text.lines().count(), 1 + REASONS_SHOWN + 1, "{text}");
        assert!(text.ends_with("… and 3 more distinct reasons in the `error` column"), "{text}");
    }

    #[test]
    fn shards_split_the_sweep_and_concatenate_to_the_whole() {
        let whole = tempfile::tempdir().unwrap();
        let all = run(&options(whole.path(), None), &["contact_ratio"], &contact_ratio, &build).unwrap();
        let whole_rows: Vec<String> =
            std::fs::read_to_string(&all.results).unwrap().lines().map(String::from).collect();
        let parts = tempfile::tempdir().unwrap();
        let mut merged = Vec::new();
        for i in 0..3 {
            let out = run(
                &options(parts.path(), Some(&format!("{i}/3"))),
                &["contact_ratio"],
                &contact_ratio,
                &build,
            )
            .unwrap();
            let text = std::fs::read_to_string(&out.results).unwrap();
            assert_eq!(text.lines().next().unwrap(), whole_rows[0], "every shard has the same header");
            merged.extend(text.lines().skip(1).map(String::from));
        }
        merged.sort();
        let mut expected = whole_rows[1..].to_vec();
        expected.sort();
        assert_eq!(merged, expected);
    }
}
