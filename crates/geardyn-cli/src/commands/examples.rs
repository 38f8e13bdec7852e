//! `geardyn examples [NAME]`.

use std::path::Path;

use crate::case::examples::EXAMPLES;
use crate::error::{CliError, CliResult};
use crate::output::print_stdout;
use geardyn_case::load::parse_case;

/// Lists the examples with their one-line description, or prints the one named.
pub fn run(name: Option<&str>) -> CliResult<()> {
    match name {
        None => {
            let mut out =
                String::from("Shipped example cases (in examples/; `geardyn examples NAME` prints one):\n");
            for (file, text) in EXAMPLES {
                let case = parse_case(text, Path::new(file), &[])?;
                let description = case.description.unwrap_or_default();
                out.push_str(&format!("  examples/{file:<24} {description}\n"));
            }
            print_stdout(&out);
            Ok(())
        }
        Some(wanted) => {
            let wanted = wanted.trim_start_matches("examples/");
            let found =
                EXAMPLES.iter().find(|(file, _)| *file == wanted || file.trim_end_matches(".toml") == wanted);
            match found {
                Some((_, text)) => {
                    print_stdout(text);
                    Ok(())
                }
                None => Err(CliError::usage(format!(
                    "there is no example `{wanted}`; run `geardyn examples` for the list"
                ))),
            }
        }
    }
}
