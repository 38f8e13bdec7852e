//! Fuzz target: the whole pipeline with a short run.
fn main() {
    afl::fuzz!(|data: &[u8]| {
        geardyn_fuzz::exercise(data, true);
    });
}
