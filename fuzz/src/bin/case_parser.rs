//! Fuzz target: case text → case → conversions and reports (no run).
fn main() {
    afl::fuzz!(|data: &[u8]| {
        geardyn_fuzz::exercise(data, false);
    });
}
