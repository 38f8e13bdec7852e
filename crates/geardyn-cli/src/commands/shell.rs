//! `geardyn completions SHELL` and `geardyn man [--out DIR]`: shell completions and roff man
//! pages generated from the clap definitions, so they follow every command and option.

use std::path::Path;

use clap_complete::Shell;

use crate::error::CliResult;
use crate::output::{io_error, print_stdout, shown, write_atomic};

/// Prints the completion script of `shell` for `cmd` (the whole `geardyn` command).
pub fn completions(shell: Shell, mut cmd: clap::Command) -> CliResult<()> {
    let mut script = Vec::new();
    clap_complete::generate(shell, &mut cmd, "geardyn", &mut script);
    print_stdout(&String::from_utf8_lossy(&script));
    Ok(())
}

/// Prints the man page geardyn(1), or with `out` writes it and one page per command
/// (geardyn-simulate(1), …) into that directory.
pub fn man(mut cmd: clap::Command, out: Option<&Path>) -> CliResult<()> {
    cmd = cmd.disable_help_subcommand(true);
    cmd.build();
    let Some(dir) = out else {
        let roff = render(&clap_mangen::Man::new(cmd), Path::new("geardyn.1"))?;
        print_stdout(&String::from_utf8_lossy(&roff));
        return Ok(());
    };
    let mut pages = vec![cmd.clone()];
    pages.extend(cmd.get_subcommands().filter(|s| !s.is_hide_set()).cloned());
    let mut names = Vec::new();
    for page in pages {
        let man = clap_mangen::Man::new(page);
        let file = man.get_filename();
        let path = dir.join(&file);
        write_atomic(&path, &render(&man, &path)?)?;
        names.push(file);
    }
    print_stdout(&format!("wrote {} ({})\n", shown(dir, &names[0]), names[1..].join(", ")));
    Ok(())
}

/// The roff text of a page (`path` names it in an error).
fn render(man: &clap_mangen::Man, path: &Path) -> CliResult<Vec<u8>> {
    let mut roff = Vec::new();
    man.render(&mut roff).map_err(|source| io_error("render the man page", path, source))?;
    Ok(roff)
}
