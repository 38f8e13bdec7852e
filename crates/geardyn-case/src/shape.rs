//! Sections must be tables (issue 16, class 3). serde reads a struct from a sequence too, by
//! position, so `pinion = [19, 0.0, 20.0]` would fill `teeth`, `profile_shift`, `face_width_mm`
//! in field order and `--set simulation=[]` would pass as an empty section. After a case is read,
//! its text's tree is compared with the case's own shape: every section given as anything but a
//! table (and every `[[fault]]` entry that is not a table) is refused, naming the key.

use toml::{Table, Value};

use crate::error::{CaseError, CaseResult, InvalidKey};

/// Checks that `given` (the tree as written, overrides applied) has a table wherever the case's
/// own tree `reference` has one.
pub fn check_sections(given: &Table, reference: &Table) -> CaseResult<()> {
    check_table(given, reference, "")
}

fn check_table(given: &Table, reference: &Table, prefix: &str) -> CaseResult<()> {
    for (key, value) in given {
        let path = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
        match (reference.get(key), value) {
            (Some(Value::Table(r)), Value::Table(g)) => check_table(g, r, &path)?,
            (Some(Value::Table(_)), other) => return Err(not_a_table(&path, other, false)),
            (Some(Value::Array(r)), Value::Array(items)) if r.iter().all(Value::is_table) => {
                for (i, item) in items.iter().enumerate() {
                    match (item, r.get(i)) {
                        (Value::Table(g), Some(Value::Table(rt))) => {
                            check_table(g, rt, &format!("{path}.{i}"))?
                        }
                        (Value::Table(_), _) => {}
                        (other, _) => return Err(not_a_table(&format!("{path}.{i}"), other, true)),
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}

fn not_a_table(path: &str, value: &Value, entry: bool) -> CaseError {
    let (rule, fix) = if entry {
        (
            format!("`{path}` is an entry of a list of tables, given as {}", a_type(value)),
            "write each entry as a [[fault]] table of `key = value` lines".to_string(),
        )
    } else {
        (
            format!("`{path}` is a section, given as {} (values are not read by position)", a_type(value)),
            format!(
                "write it as a [{path}] table of `key = value` lines, e.g. [{path}] then one key per line"
            ),
        )
    };
    CaseError::Invalid(InvalidKey { key: path.to_string(), value: value.to_string(), rule, fix })
}

/// "an array", "a string", … of a value.
fn a_type(value: &Value) -> String {
    let t = value.type_str();
    let article = if t.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" };
    format!("{article} {t}")
}
