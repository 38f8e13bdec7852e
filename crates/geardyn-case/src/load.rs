//! Reading a case (a file, TOML text or any serde value) and applying `key.path=value`
//! overrides (the CLI's `--set`, Python's `Case.with_set`).
//!
//! The file is parsed straight into [`Case`] first, so that every schema error (unknown key,
//! wrong type, bad model name) carries the parser's line, column and caret. Overrides are then
//! applied to the TOML tree and the result is deserialised again, so they obey exactly the
//! same schema; their errors name the `--set` argument instead of a line.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::{Table, Value};

use crate::error::{CaseError, CaseResult};
use crate::limits::{read_text_bounded, MAX_CASE_FILE_BYTES};
use crate::schema::Case;
use crate::shape::check_sections;

/// Pairs of keys of which a case gives at most one (SPEC §7). An override of one of them
/// replaces the other when the other came from the case itself, so
/// `--set simulation.duration_s=0.05` works on a file that sets `revolutions`.
pub const EXCLUSIVE_KEYS: &[(&str, &str)] = &[
    ("simulation.duration_s", "simulation.revolutions"),
    ("lubricant.dynamic_viscosity_mpa_s", "lubricant.kinematic_viscosity_mm2_s"),
    ("sensor.noise_snr_db", "sensor.noise_rms"),
    ("operating.speed_rpm", "operating.speed_profile"),
    ("operating.torque_nm", "operating.load_profile"),
];

/// A case and where it came from: the path names it in messages, and files the case names
/// (`[stiffness] file`) are taken relative to the path's directory.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedCase {
    /// The case after overrides.
    pub case: Case,
    /// The case file's path (for a case made from text or a value: a name for messages, whose
    /// directory relative files are read from).
    pub path: PathBuf,
}

impl LoadedCase {
    /// Reads a case file, applies the overrides in order (each `key.path=value`, as `--set`)
    /// and checks the result against the schema.
    pub fn from_file(path: impl AsRef<Path>, overrides: &[String]) -> CaseResult<LoadedCase> {
        load_case(path.as_ref(), overrides)
    }

    /// A case from TOML text; `path` names it in messages and anchors relative files.
    pub fn from_toml(text: &str, path: impl Into<PathBuf>, overrides: &[String]) -> CaseResult<LoadedCase> {
        let path = path.into();
        let case = parse_case(text, &path, overrides)?;
        Ok(LoadedCase { case, path })
    }

    /// A case from any serde value with the keys of SPEC §7 (e.g. a Python dict through JSON).
    pub fn from_value(value: serde_json::Value, path: impl Into<PathBuf>) -> CaseResult<LoadedCase> {
        let path = path.into();
        let parse = |message: String| CaseError::Parse { path: path.clone(), message: with_hint(&message) };
        let table: Table = Table::try_from(without_nulls(value)).map_err(|e| parse(e.to_string()))?;
        let case = Case::deserialize(Value::Table(table.clone())).map_err(|e| parse(e.to_string()))?;
        check_sections(&table, &case_table(&case))?;
        Ok(LoadedCase { case, path })
    }

    /// A new case with `key.path=value` overrides applied, exactly as `--set` applies them.
    pub fn with_set(&self, overrides: &[String]) -> CaseResult<LoadedCase> {
        let case = apply_overrides(self.to_table(), &self.path, overrides)?;
        Ok(LoadedCase { case, path: self.path.clone() })
    }

    /// A new case with typed overrides (key path, value), as `--set` with that value.
    pub fn with_values(&self, values: &[(String, serde_json::Value)]) -> CaseResult<LoadedCase> {
        let mut table = self.to_table();
        let mut given = Vec::new();
        for (key, value) in values {
            let arg = format!("{key}={value}");
            let value =
                to_toml_value(value).map_err(|message| CaseError::Override { arg: arg.clone(), message })?;
            set_key(&mut table, &arg, key, value, &mut given)?;
            // Checked after each value, as `--set`: the error names the one that broke it.
            check_schema(&table, &arg)?;
        }
        let case = deserialize_overridden(
            table,
            &values.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>(),
        )?;
        Ok(LoadedCase { case, path: self.path.clone() })
    }

    /// The case as a TOML table (every key, defaults included).
    pub fn to_table(&self) -> Table {
        case_table(&self.case)
    }

    /// The case as TOML text (every key, defaults included); it reads back to the same case.
    pub fn to_toml(&self) -> String {
        toml::to_string(&self.case).expect("a case of finite numbers and strings is TOML")
    }

    /// The case as a JSON value (every key, defaults included).
    pub fn to_value(&self) -> serde_json::Value {
        serde_json::to_value(&self.case).expect("a case serialises")
    }

    /// A path named in the case file, taken relative to the case file's directory.
    pub fn resolve(&self, relative: &str) -> PathBuf {
        self.path.parent().unwrap_or(Path::new(".")).join(relative)
    }
}

/// A JSON value with every `null` member removed (a key not given: TOML has no null).
fn without_nulls(value: serde_json::Value) -> serde_json::Value {
    use serde_json::Value as J;
    match value {
        J::Object(map) => J::Object(
            map.into_iter().filter(|(_, v)| !v.is_null()).map(|(k, v)| (k, without_nulls(v))).collect(),
        ),
        J::Array(items) => J::Array(items.into_iter().map(without_nulls).collect()),
        other => other,
    }
}

/// A case as a TOML table.
fn case_table(case: &Case) -> Table {
    match Value::try_from(case) {
        Ok(Value::Table(t)) => t,
        _ => unreachable!("a case serialises to a TOML table"),
    }
}

/// A JSON value as a TOML value (null has no TOML form).
fn to_toml_value(v: &serde_json::Value) -> Result<Value, String> {
    if v.is_null() {
        return Err("None/null is not a value; remove the key from the overrides instead".into());
    }
    Value::try_from(v).map_err(|e| e.to_string())
}

/// Reads `path`, applies the overrides in order and checks the result against the schema.
pub fn load_case(path: &Path, overrides: &[String]) -> CaseResult<LoadedCase> {
    let text = read_text_bounded(path, MAX_CASE_FILE_BYTES, "read case file")?;
    let case = parse_case(&text, path, overrides)?;
    Ok(LoadedCase { case, path: path.to_path_buf() })
}

/// Parses case text (see [`load_case`]); `path` only names the source in errors.
pub fn parse_case(text: &str, path: &Path, overrides: &[String]) -> CaseResult<Case> {
    let parse_error = |e: toml::de::Error| CaseError::Parse {
        path: path.to_path_buf(),
        message: with_hint(&e.to_string()),
    };
    let mut table: Table = toml::from_str(text).map_err(parse_error)?;
    let case: Case = if fold_wheel_tables(&mut table)
        .map_err(|message| CaseError::Parse { path: path.to_path_buf(), message })?
    {
        Case::deserialize(Value::Table(table.clone()))
            .map_err(|e| CaseError::Parse { path: path.to_path_buf(), message: with_hint(&e.to_string()) })?
    } else {
        toml::from_str(text).map_err(parse_error)?
    };
    if overrides.is_empty() {
        check_sections(&table, &case_table(&case))?;
        return Ok(case);
    }
    apply_overrides(table, path, overrides)
}

/// The sub-tables a train's wheel takes under its own name (SPEC §5.5: `[p2.errors]`,
/// `[p2.modification]`, as `[pinion.errors]` for a pair).
const WHEEL_TABLES: [&str; 2] = ["errors", "modification"];

/// The index of the `[[wheel]]` named `name` in a case's TOML tree.
fn wheel_index(table: &Table, name: &str) -> Option<usize> {
    let wheels = table.get("wheel")?.as_array()?;
    wheels.iter().position(|w| w.get("name").and_then(Value::as_str) == Some(name))
}

/// Moves each top-level `[<wheel name>]` table of `errors`/`modification` sub-tables into that
/// `[[wheel]]` entry; true when one moved. A sub-table given both ways is an error.
fn fold_wheel_tables(table: &mut Table) -> Result<bool, String> {
    let named: Vec<(String, usize)> = table
        .iter()
        .filter(|(_, v)| {
            v.as_table()
                .is_some_and(|t| !t.is_empty() && t.keys().all(|k| WHEEL_TABLES.contains(&k.as_str())))
        })
        .filter_map(|(k, _)| Some((k.clone(), wheel_index(table, k)?)))
        .collect();
    for (name, i) in &named {
        let Some(Value::Table(sub)) = table.remove(name) else { continue };
        let Some(Value::Table(wheel)) = table.get_mut("wheel").and_then(|w| w.as_array_mut()?.get_mut(*i))
        else {
            continue;
        };
        for (key, value) in sub {
            if wheel.contains_key(&key) {
                return Err(format!(
                    "`[{name}.{key}]` and the [[wheel]] entry named \"{name}\" both give `{key}`\nkeep one of them"
                ));
            }
            wheel.insert(key, value);
        }
    }
    Ok(!named.is_empty())
}

/// `<wheel name>.errors.…` / `<wheel name>.modification.…` of a train as `wheel.<i>.…`.
fn wheel_key_path(table: &Table, path: &str) -> Option<String> {
    let (name, rest) = path.split_once('.')?;
    let sub = rest.split('.').next()?;
    if table.contains_key(name) || !WHEEL_TABLES.contains(&sub) {
        return None;
    }
    Some(format!("wheel.{}.{rest}", wheel_index(table, name)?))
}

/// Applies `key.path=value` overrides to a case's TOML tree, checking the schema after each.
fn apply_overrides(mut table: Table, _path: &Path, overrides: &[String]) -> CaseResult<Case> {
    let mut given = Vec::new();
    for arg in overrides {
        apply_override_tracked(&mut table, arg, &mut given)?;
        check_schema(&table, arg)?;
    }
    deserialize_overridden(table, overrides)
}

/// The schema check after one override `arg`; its error names that override.
fn check_schema(table: &Table, arg: &str) -> CaseResult<()> {
    Case::deserialize(Value::Table(table.clone())).map(|_| ()).map_err(|e| CaseError::Override {
        arg: arg.to_string(),
        message: with_hint(&e.to_string().replace('\n', " ")),
    })
}

fn deserialize_overridden(table: Table, overrides: &[String]) -> CaseResult<Case> {
    let case = Case::deserialize(Value::Table(table.clone()))
        .map_err(|e| CaseError::Override { arg: overrides.join(" "), message: with_hint(&e.to_string()) })?;
    check_sections(&table, &case_table(&case))?;
    Ok(case)
}

/// The parser's message and what to do about it.
fn with_hint(message: &str) -> String {
    let message = message.trim_end();
    let hint = if message.contains("unknown field") {
        "check the spelling of the key (every key is shown in `geardyn examples paper.toml`)"
    } else if message.contains("unknown variant") {
        "use one of the names listed"
    } else {
        "fix the value at that place"
    };
    format!("{message}\n{hint}")
}

/// Applies one `key.path=value` to the TOML tree. The value is read as a TOML value
/// (`3`, `0.5`, `true`, `"text"`, `[1, 2]`); anything that is not one is taken as a bare
/// string, so `--set stiffness.model=rectangular` needs no quotes. In an array of tables
/// (`[[fault]]`) a numeric segment picks the element: `--set fault.0.fraction=0.2`.
pub fn apply_override(table: &mut Table, arg: &str) -> CaseResult<()> {
    apply_override_tracked(table, arg, &mut Vec::new())
}

/// [`apply_override`], with the key paths overridden so far in `given` (for [`EXCLUSIVE_KEYS`]).
fn apply_override_tracked(table: &mut Table, arg: &str, given: &mut Vec<String>) -> CaseResult<()> {
    let fail = |message: String| CaseError::Override { arg: arg.to_string(), message };
    let (path, raw) =
        arg.split_once('=').ok_or_else(|| fail("expected KEY=VALUE, e.g. --set pinion.teeth=19".into()))?;
    set_key(table, arg, path.trim(), parse_value(raw.trim()), given)
}

/// Sets the key `path` (dotted, numeric segments index arrays of tables) to `value`; a key of
/// an [`EXCLUSIVE_KEYS`] pair removes its partner unless the partner was overridden too.
fn set_key(
    table: &mut Table,
    arg: &str,
    path: &str,
    value: Value,
    given: &mut Vec<String>,
) -> CaseResult<()> {
    let fail = |message: String| CaseError::Override { arg: arg.to_string(), message };
    let aliased = wheel_key_path(table, path);
    let path = aliased.as_deref().unwrap_or(path);
    let keys: Vec<&str> = path.split('.').collect();
    if keys.iter().any(|k| k.is_empty()) {
        return Err(fail(format!("`{path}` is not a key path; write section.key, e.g. pinion.teeth")));
    }
    for (a, b) in EXCLUSIVE_KEYS {
        let partner = if path == *a {
            Some(b)
        } else if path == *b {
            Some(a)
        } else {
            None
        };
        if let Some(partner) = partner.filter(|p| !given.iter().any(|g| g == *p)) {
            let (section, key) = partner.split_once('.').expect("exclusive keys are section.key");
            if let Some(Value::Table(t)) = table.get_mut(section) {
                t.remove(key);
            }
        }
    }
    given.push(path.to_string());
    let mut node = table;
    let mut i = 0;
    while i + 1 < keys.len() {
        let here = keys[..=i].join(".");
        if !node.contains_key(keys[i]) && keys.get(i + 1).is_some_and(|k| k.parse::<usize>().is_ok()) {
            return Err(fail(format!(
                "the case has no `{here}` entries to index; add a [[{here}]] table to the case file first"
            )));
        }
        let entry = node.entry(keys[i].to_string()).or_insert_with(|| Value::Table(Table::new()));
        let kind = entry.type_str();
        let index_follows = i + 2 < keys.len();
        node = match entry {
            Value::Table(t) => {
                i += 1;
                t
            }
            Value::Array(items) if index_follows => {
                i += 2;
                descend_array(items, &here, keys[i - 1]).map_err(fail)?
            }
            Value::Array(_) => {
                return Err(fail(format!(
                    "`{here}` is a list of tables; name an entry and a key, e.g. {here}.0.KEY"
                )))
            }
            _ => return Err(fail(format!("`{here}` is a {kind} value, not a section"))),
        };
    }
    node.insert(keys[keys.len() - 1].to_string(), value);
    Ok(())
}

/// The element of an array of tables picked by the next key segment (an index).
fn descend_array<'a>(items: &'a mut [Value], here: &str, index: &str) -> Result<&'a mut Table, String> {
    let n = items.len();
    let i: usize = index
        .parse()
        .map_err(|_| format!("`{here}` is a list of {n} tables; pick one by index, e.g. {here}.0.KEY"))?;
    match items.get_mut(i) {
        Some(Value::Table(t)) => Ok(t),
        Some(_) => Err(format!("`{here}.{i}` is not a table")),
        None => Err(format!("`{here}` has {n} entries (indices 0–{}); there is no {i}", n.saturating_sub(1))),
    }
}

/// A TOML value if the text is one, else the text as a string.
fn parse_value(raw: &str) -> Value {
    format!("v = {raw}")
        .parse::<Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(raw.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> LoadedCase {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper-crack-35.toml");
        LoadedCase::from_file(path, &[]).unwrap()
    }

    #[test]
    fn to_value_and_to_toml_read_back_to_the_same_case() {
        let case = paper();
        let value = case.to_value();
        assert!(value["pinion"]["inertia_kgm2"].is_null(), "an optional key that is not given is null");
        assert_eq!(LoadedCase::from_value(value, &case.path).unwrap(), case);
        assert_eq!(LoadedCase::from_toml(&case.to_toml(), &case.path, &[]).unwrap(), case);
    }

    #[test]
    fn an_override_error_names_its_key_path() {
        let e = paper().with_set(&["pinion.teeht=3".into()]).unwrap_err();
        assert_eq!(e.key(), Some("pinion.teeht"), "{e}");
        let e = paper().with_set(&["pinion.teeth".into()]).unwrap_err();
        assert_eq!(e.key(), Some("pinion.teeth"), "{e}");
        let e = paper().with_values(&[("fault.0.fraction".into(), serde_json::json!("x"))]).unwrap_err();
        assert_eq!(e.key(), Some("fault.0.fraction"), "{e}");
    }
}
