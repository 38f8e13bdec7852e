//! `geardyn dataset SPEC.toml --out DIR [--jobs N] [--shard i/N]` (SPEC §9): the records of
//! the spec run in parallel (rayon) through the library's pipeline, one work item per unit of
//! records that share an integration ([`geardyn_case::dataset::Dataset::integration_units`],
//! [`geardyn_case::dataset::Dataset::run_records`]), with a progress bar in records per second; the
//! records of each chunk go to one Parquet file, written atomically when the chunk is complete
//! (its rows in record order, so the bytes are the same for any `--jobs`); a re-run skips the
//! finished chunks; `--shard i/N` runs the chunks c ≡ i (mod N).

pub mod store;

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use geardyn_case::dataset::plan::chunk_of;
use geardyn_case::dataset::{Dataset, PlannedRecord, Record};
use geardyn_case::sweep::Shard;

use crate::error::{CliError, CliResult};
use crate::limits::check_jobs;
use crate::output::check_free_space;
use store::DatasetDir;

/// The options of `geardyn dataset`.
#[derive(Debug, Clone)]
pub struct DatasetOptions {
    /// The spec file.
    pub spec: PathBuf,
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    pub jobs: Option<usize>,
    /// `--shard i/N` as given.
    pub shard: Option<String>,
}

/// What a run did, with the time of each stage summed over the worker threads.
#[derive(Debug, Clone)]
pub struct DatasetOutcome {
    /// Records of this shard run now.
    pub ran: u64,
    /// Records of this shard skipped (their chunk was written before).
    pub skipped: u64,
    /// Chunk files of this shard now in the folder.
    pub chunks: u64,
    /// Wall time of the run.
    pub wall: Duration,
    /// Thread time in prepare + integration.
    pub integration: Duration,
    /// Thread time in the sensor (signal and noise).
    pub sensor: Duration,
    /// Thread time in the analysis.
    pub analysis: Duration,
    /// Thread time encoding and writing Parquet.
    pub writing: Duration,
    /// The folder of the Parquet files.
    pub data: PathBuf,
}

/// Per-stage thread time, nanoseconds.
#[derive(Default)]
struct Clock {
    integration: AtomicU64,
    sensor: AtomicU64,
    analysis: AtomicU64,
    writing: AtomicU64,
}

fn add(a: &AtomicU64, d: Duration) {
    a.fetch_add(d.as_nanos() as u64, Ordering::Relaxed);
}

fn read(a: &AtomicU64) -> Duration {
    Duration::from_nanos(a.load(Ordering::Relaxed))
}

/// Runs (or resumes) a data set.
pub fn run(options: &DatasetOptions) -> CliResult<DatasetOutcome> {
    let ds = Dataset::from_file(&options.spec)?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = options.jobs.map_or(Ok(cores), |j| check_jobs(j, cores))?;
    let shard = options.shard.as_deref().map(Shard::parse).transpose()?.unwrap_or(Shard::ALL);
    let samples = ds.preflight()?;
    let per_chunk = ds.spec.records_per_chunk;
    let store = DatasetDir::open(&options.out, &ds.manifest())?;
    let mine: Vec<&PlannedRecord> =
        ds.records.iter().filter(|r| shard.contains(chunk_of(r.index, per_chunk) as usize)).collect();
    let todo: Vec<&PlannedRecord> =
        mine.iter().copied().filter(|r| !store.is_done(chunk_of(r.index, per_chunk))).collect();
    let skipped = (mine.len() - todo.len()) as u64;
    check_free_space(&options.out, todo.len() as u64 * (samples * 4 + 2048), "the data set's Parquet files")?;
    let mut expected: HashMap<u64, usize> = HashMap::new();
    for r in &todo {
        *expected.entry(chunk_of(r.index, per_chunk)).or_default() += 1;
    }
    let progress = indicatif::ProgressBar::new(todo.len() as u64);
    progress.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} records  {per_sec}  {elapsed_precise} elapsed, ETA {eta_precise}",
        )
        .expect("valid template"),
    );
    let pending: Mutex<HashMap<u64, Vec<Record>>> = Mutex::new(HashMap::new());
    let clock = Clock::default();
    let start = Instant::now();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| CliError::usage(format!("cannot start {jobs} worker threads: {e}")))?;
    // One work item per integration: the records of one physical case that differ only in
    // their noise are integrated once (Dataset::integration_units).
    let units = ds.integration_units(&todo, jobs);
    pool.install(|| {
        units.par_iter().try_for_each(|unit| {
            for record in ds.run_records(unit)? {
                add(&clock.integration, record.times.integration);
                add(&clock.sensor, record.times.sensor);
                add(&clock.analysis, record.times.analysis);
                let c = chunk_of(record.planned.index, per_chunk);
                let complete = {
                    let mut p = pending.lock().unwrap_or_else(|e| e.into_inner());
                    let records = p.entry(c).or_default();
                    records.push(record);
                    (records.len() == expected[&c]).then(|| p.remove(&c).unwrap_or_default())
                };
                if let Some(mut records) = complete {
                    let t = Instant::now();
                    records.sort_by_key(|r| r.planned.index);
                    store.write_chunk(c, &ds.encode(&records))?;
                    add(&clock.writing, t.elapsed());
                }
                progress.inc(1);
            }
            Ok::<(), CliError>(())
        })
    })?;
    progress.finish_and_clear();
    let chunks = (0..(ds.records.len() as u64).div_ceil(u64::from(per_chunk)))
        .filter(|&c| shard.contains(c as usize) && store.is_done(c))
        .count() as u64;
    Ok(DatasetOutcome {
        ran: todo.len() as u64,
        skipped,
        chunks,
        wall: start.elapsed(),
        integration: read(&clock.integration),
        sensor: read(&clock.sensor),
        analysis: read(&clock.analysis),
        writing: read(&clock.writing),
        data: options.out.join("data"),
    })
}
