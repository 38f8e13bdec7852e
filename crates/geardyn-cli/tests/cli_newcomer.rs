//! A newcomer's first commands (issue 18): written paths printed as the user typed the folder
//! (no `out//timeseries.csv`), `simulate` without `--plot` saying how to get the pictures, and
//! the written files of `stiffness`, `compare --plot` named on stdout; `--version` with the commit;
//! shell completions and man pages generated from the clap definitions.

mod common;
use common::*;

/// `simulate` of the paper case, one revolution, into `out` (a folder given as typed).
fn quick_simulate(out: &str, extra: &[&str]) -> String {
    let mut args = vec![
        "simulate",
        "examples/paper.toml",
        "--out",
        out,
        "--set",
        "simulation.revolutions=1",
        "--set",
        "simulation.settle_revolutions=1",
    ];
    args.extend_from_slice(extra);
    ok(&args)
}

#[test]
fn simulate_with_a_trailing_slash_prints_single_separators_and_the_plot_hint() {
    let dir = tempfile::tempdir().unwrap();
    let out = format!("{}/", dir.path().display());
    let text = quick_simulate(&out, &[]);
    assert!(!text.contains("//"), "doubled separator in:\n{text}");
    let expected = format!("wrote {}/timeseries.csv (", dir.path().display());
    assert!(text.contains(&expected), "expected `{expected}` in:\n{text}");
    let last = text.lines().last().unwrap();
    assert!(last.contains("--plot"), "the last line must say how to get the plots: {last}");
    assert!(last.contains(&format!("{}/response.png", dir.path().display())), "{last}");
}

#[test]
fn simulate_with_plot_drops_the_hint_and_writes_the_pictures() {
    let dir = tempfile::tempdir().unwrap();
    let out = format!("{}//", dir.path().display());
    let text = quick_simulate(&out, &["--plot"]);
    assert!(!text.contains("//"), "{text}");
    assert!(!text.contains("add --plot"), "{text}");
    for file in ["response.png", "spectrum.png", "tsa.png"] {
        assert!(dir.path().join(file).is_file(), "{file} missing");
    }
}

#[test]
fn stiffness_names_the_files_it_wrote_without_doubled_separators() {
    let dir = tempfile::tempdir().unwrap();
    let plot = format!("{}//k.png", dir.path().display());
    let csv = format!("{}/k.csv", dir.path().display());
    let text = ok(&["stiffness", "examples/paper.toml", "--plot", &plot, "--out", &csv]);
    let expected = format!("wrote {csv}, {}/k.png", dir.path().display());
    assert!(text.contains(&expected), "expected `{expected}` in:\n{text}");
    assert!(dir.path().join("k.png").is_file());
}

#[test]
fn compare_plot_is_named_as_typed() {
    let dir = tempfile::tempdir().unwrap();
    let run = format!("{}/run/", dir.path().display());
    quick_simulate(&run, &[]);
    let plot = format!("{}//compare.png", dir.path().display());
    let text = ok(&["compare", &run, &run, "--plot", &plot]);
    let expected = format!("wrote {}/compare.png", dir.path().display());
    assert!(text.contains(&expected), "expected `{expected}` in:\n{text}");
}

#[test]
fn version_names_the_package_version_and_a_commit() {
    let text = ok(&["--version"]);
    assert!(text.starts_with(&format!("geardyn {} (commit ", env!("CARGO_PKG_VERSION"))), "{text}");
    let commit = text.trim().rsplit_once("(commit ").unwrap().1.trim_end_matches(')');
    let hash = commit.trim_end_matches("-dirty");
    let is_hash = hash.len() >= 7 && hash.chars().all(|c| c.is_ascii_hexdigit());
    assert!(is_hash || commit == "unknown", "not a short hash or `unknown`: {commit}");
}

#[test]
fn completions_for_every_shell_know_the_commands() {
    let bash = ok(&["completions", "bash"]);
    assert!(bash.contains("simulate") && bash.contains("compare"), "{bash}");
    assert!(bash.contains("complete "), "not a bash completion script");
    for shell in ["zsh", "fish"] {
        assert!(ok(&["completions", shell]).contains("simulate"), "{shell}");
    }
    let e = geardyn(&["completions", "tcsh"]);
    assert_eq!(e.status.code(), Some(2), "an unknown shell is a usage error");
}

#[test]
fn the_man_page_is_roff_with_every_command() {
    let page = ok(&["man"]);
    assert!(page.contains(".TH"), "no .TH title line:\n{page}");
    assert!(page.contains("simulate") && page.contains("stiffness"), "{page}");
    let dir = tempfile::tempdir().unwrap();
    let text = ok(&["man", "--out", dir.path().to_str().unwrap()]);
    assert!(text.starts_with("wrote "), "{text}");
    for file in ["geardyn.1", "geardyn-simulate.1", "geardyn-compare.1"] {
        let roff = std::fs::read_to_string(dir.path().join(file)).unwrap();
        assert!(roff.contains(".TH"), "{file}");
    }
}
