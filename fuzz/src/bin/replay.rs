//! Runs the pipeline target on files (a finding from `fuzz/out/*/crashes/`) without AFL:
//! `cargo run --release --bin replay -- FILE...`.
fn main() {
    for path in std::env::args().skip(1) {
        let data = std::fs::read(&path).expect("a readable input file");
        eprintln!("{path}");
        geardyn_fuzz::exercise(&data, true);
    }
}
