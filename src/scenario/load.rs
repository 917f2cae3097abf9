//! Reading scenario text: file → UTF-8 text → TOML/JSON → [`ScenarioFile`].
//!
//! TOML accepts `nan` and `inf`, and serde passes them on silently, so every number in the
//! document is checked for finiteness here, by path, before the typed model sees it.

use super::model::ScenarioFile;
use crate::error::{Error, Issue, Result, Rule};
use std::path::Path;

/// Largest scenario file read, bytes. A scenario is a few kilobytes; this keeps a mistaken
/// path (a disk image, a log) from being read into memory.
const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// Text format of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// TOML (the usual format).
    Toml,
    /// JSON with the same structure.
    Json,
}

/// Reads a file as UTF-8 text and picks the format by its extension.
pub fn read(path: &Path) -> Result<(String, Format)> {
    let io = |source| Error::Io {
        path: path.to_owned(),
        source,
    };
    let size = std::fs::metadata(path).map_err(io)?.len();
    let origin = path.display().to_string();
    if size > MAX_FILE_BYTES {
        return Err(parse_error(
            &origin,
            format!(
                "file is {size} bytes; a scenario is at most {MAX_FILE_BYTES} bytes — is this the right file?"
            ),
        ));
    }
    let bytes = std::fs::read(path).map_err(io)?;
    let text = String::from_utf8(bytes).map_err(|e| {
        parse_error(
            &origin,
            format!(
                "not UTF-8 text (invalid byte at offset {}); a scenario is a TOML or JSON text file",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    Ok((text, if is_json { Format::Json } else { Format::Toml }))
}

/// Parses scenario text into the file model, rejecting non-finite numbers by path.
pub fn parse(text: &str, format: Format, origin: &str) -> Result<ScenarioFile> {
    if text.trim().is_empty() {
        return Err(parse_error(
            origin,
            "the file is empty; a scenario needs at least `name`, `[area]`, one `[[vehicle]]` and one `[[target]]` (see docs/scenario-format.md)".into(),
        ));
    }
    let (file, document): (ScenarioFile, serde_json::Value) = match format {
        Format::Toml => parse_toml(text, origin)?,
        // JSON cannot spell NaN or infinity, and serde_json rejects out-of-range numbers.
        Format::Json => {
            let document: serde_json::Value =
                serde_json::from_str(text).map_err(|e| parse_error(origin, e.to_string()))?;
            let file = serde_json::from_value(document.clone())
                .map_err(|e| parse_error(origin, e.to_string()))?;
            (file, document)
        }
    };
    tables_are_tables(&file, &document, origin)?;
    Ok(file)
}

/// serde fills a struct from an array by position (`speed_mps = [80, 90]` would read as
/// min = 80, max = 90, and `planner = []` as all defaults), which hides mistakes: every place
/// where the model holds a table must be written as a table.
fn tables_are_tables(
    file: &ScenarioFile,
    document: &serde_json::Value,
    origin: &str,
) -> Result<()> {
    let model = serde_json::to_value(file).map_err(|e| parse_error(origin, e.to_string()))?;
    let mut issues = Vec::new();
    find_positional(document, &model, "", &mut issues);
    if issues.is_empty() {
        Ok(())
    } else {
        Err(Error::Invalid {
            origin: origin.to_owned(),
            issues,
        })
    }
}

fn find_positional(
    written: &serde_json::Value,
    model: &serde_json::Value,
    path: &str,
    issues: &mut Vec<Issue>,
) {
    use serde_json::Value::{Array, Object};
    match (written, model) {
        (Array(_), Object(_)) => issues.push(Issue {
            rule: Rule::NotATable,
            item: "scenario".into(),
            field: path.to_owned(),
            value: "an array".into(),
            problem: "must be a table, not an array".into(),
            fix: "name the keys, e.g. speed_mps = { min = 50.0, max = 70.0 } or a [section]".into(),
        }),
        (Array(w), Array(m)) => {
            for (i, (w, m)) in w.iter().zip(m).enumerate() {
                find_positional(w, m, &format!("{path}[{i}]"), issues);
            }
        }
        (Object(w), Object(m)) => {
            for (k, w) in w {
                if let Some(m) = m.get(k) {
                    let sub = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    find_positional(w, m, &sub, issues);
                }
            }
        }
        _ => {}
    }
}

fn parse_toml(text: &str, origin: &str) -> Result<(ScenarioFile, serde_json::Value)> {
    let table: toml::Table =
        toml::from_str(text).map_err(|e| parse_error(origin, e.to_string()))?;
    let mut issues = Vec::new();
    find_non_finite(&toml::Value::Table(table.clone()), "", &mut issues);
    if !issues.is_empty() {
        return Err(Error::Invalid {
            origin: origin.to_owned(),
            issues,
        });
    }
    let document = serde_json::to_value(&table).map_err(|e| parse_error(origin, e.to_string()))?;
    let file = toml::Value::Table(table)
        .try_into()
        .map_err(|e: toml::de::Error| parse_error(origin, e.to_string()))?;
    Ok((file, document))
}

/// Records every float in `value` that is NaN or infinite, with its dotted path.
fn find_non_finite(value: &toml::Value, path: &str, issues: &mut Vec<Issue>) {
    match value {
        toml::Value::Float(f) if !f.is_finite() => issues.push(Issue {
            rule: Rule::NonFinite,
            item: "scenario".into(),
            field: path.to_owned(),
            value: f.to_string(),
            problem: "is not a finite number".into(),
            fix: "write a finite value in the field's unit".into(),
        }),
        toml::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                find_non_finite(v, &format!("{path}[{i}]"), issues);
            }
        }
        toml::Value::Table(t) => {
            for (k, v) in t {
                let sub = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                find_non_finite(v, &sub, issues);
            }
        }
        _ => {}
    }
}

fn parse_error(origin: &str, message: String) -> Error {
    Error::Parse {
        origin: origin.to_owned(),
        message,
    }
}
