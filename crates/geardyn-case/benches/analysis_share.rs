//! The analysis' cost over the integration's (issue 15 part 4: "the analysis must cost at most
//! the integration"), measured as a ratio that a busy machine does not blur: each case runs with
//! and without its analysis, the variants interleaved, and the fastest of N runs of each is
//! kept (the shared 2-core machine's timings drift by ±30 % from minute to minute, the ratio of
//! minima by about ±10 %). `cargo bench -p geardyn-case --bench analysis_share [-- N]`
//! (N = 20 by default); figures in bench/record_cost.md.
//!
//! The ratio is (t_with − t_without)/t_without, t_without the run with `[analysis] enabled =
//! false`: the integration with everything else a run does (the summary, the statistics).

use std::path::Path;
use std::time::Instant;

use geardyn_case::{prepare, simulate, LoadedCase, Prepared};

fn prepared(example: &str, set: &[&str]) -> Prepared {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(example);
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    prepare(&LoadedCase::from_file(path, &set).expect("the shipped example loads")).expect("it prepares")
}

/// The fastest of `runs` runs of each variant, interleaved, in seconds.
fn fastest(variants: &[Prepared], runs: usize) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; variants.len()];
    for _ in 0..runs {
        for (b, p) in best.iter_mut().zip(variants) {
            let start = Instant::now();
            std::hint::black_box(simulate(p).expect("the run succeeds"));
            *b = b.min(start.elapsed().as_secs_f64());
        }
    }
    best
}

fn main() {
    // `cargo bench` passes `--bench`; a number among the arguments is N.
    let runs = std::env::args().skip(1).find_map(|a| a.parse::<usize>().ok()).unwrap_or(20).max(1);
    let cases: [(&str, &str, &[&str]); 2] = [
        ("paper.toml written at 1 MHz", "paper.toml", &["simulation.sample_rate_hz=1000000"]),
        (
            "lateral-torsional.toml, 1 s at 100 kHz",
            "lateral-torsional.toml",
            &["simulation.duration_s=1", "simulation.settle_revolutions=1"],
        ),
    ];
    let variants: [(&str, &[&str]); 3] = [
        ("integration only (analysis.enabled = false)", &["analysis.enabled=false"]),
        ("+ analysis of the DTE", &[]),
        ("+ analysis of the DTE with sensor noise", &["analysis.sensor_noise_rms_m=1e-8"]),
    ];
    println!("fastest of {runs} interleaved runs");
    for (title, example, set) in cases {
        let prepared: Vec<Prepared> =
            variants.iter().map(|(_, extra)| prepared(example, &[set, extra].concat())).collect();
        let best = fastest(&prepared, runs);
        println!("\n{title}");
        for ((name, _), t) in variants.iter().zip(&best) {
            let share = (t - best[0]) / best[0];
            println!("  {name:<46} {:>8.1} ms   analysis / integration {share:.2}", t * 1e3);
        }
    }
}
