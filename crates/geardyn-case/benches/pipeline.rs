//! Speed of the pipeline on the paper case (examples/paper.toml: 0.1 s settling + 0.2 s written
//! at 100 kHz, DOPRI5): what the CLI and the Python module each call, without their edges.
//! `cargo bench -p geardyn-case --bench pipeline`; bench/python_overhead.py compares the figures
//! with the CLI process and `geardyn.simulate` (bench/python.md).

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use geardyn_case::{prepare, simulate, simulate_recorded, LoadedCase};

fn paper() -> LoadedCase {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper.toml");
    LoadedCase::from_file(path, &[]).expect("the shipped example loads")
}

fn pipeline(c: &mut Criterion) {
    let case = paper();
    let mut group = c.benchmark_group("paper.toml");
    group.sample_size(20);
    group.bench_function("prepare", |b| b.iter(|| prepare(black_box(&case)).unwrap()));
    group.bench_function("prepare + simulate (summary only)", |b| {
        b.iter(|| simulate(&prepare(black_box(&case)).unwrap()).unwrap())
    });
    group.bench_function("prepare + simulate_recorded (every channel in memory)", |b| {
        b.iter(|| simulate_recorded(&prepare(black_box(&case)).unwrap()).unwrap())
    });
    group.finish();
}

criterion_group!(benches, pipeline);
criterion_main!(benches);
