//! Reading scenario text: file → UTF-8 text → TOML/JSON → [`ScenarioFile`].
//!
//! Unknown keys are collected, not fatal at the first (serde_ignored), so that a file's every
//! mistake is reported at once; non-finite numbers are found in the model by path
//! ([`non_finite`]), for files and for models built in code alike.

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

/// Parses scenario text into the file model. Text that is not a scenario at all (not TOML or
/// JSON, a value of the wrong type, a missing key) is an error; the rest is returned as
/// issues beside the model, so that the caller reports them with the validation rules, all
/// at once: every unknown key (with its line and column in TOML, and its item's id) and every
/// array written where a table belongs. Non-finite numbers are left to validation.
pub fn parse(text: &str, format: Format, origin: &str) -> Result<(ScenarioFile, Vec<Issue>)> {
    if text.trim().is_empty() {
        return Err(parse_error(
            origin,
            "the file is empty; a scenario needs at least `name`, `[area]`, one `[[vehicle]]` and one `[[target]]` (see docs/scenario-format.md)".into(),
        ));
    }
    let mut unknown: Vec<String> = Vec::new();
    let mut note = |path: serde_ignored::Path| unknown.push(path.to_string());
    let (parsed, document) = match format {
        Format::Toml => {
            let table: toml::Table =
                toml::from_str(text).map_err(|e| parse_error(origin, e.to_string()))?;
            let document =
                serde_json::to_value(&table).map_err(|e| parse_error(origin, e.to_string()))?;
            let de = toml::de::Deserializer::parse(text)
                .map_err(|e| parse_error(origin, e.to_string()))?;
            let parsed = serde_ignored::deserialize(de, &mut note).map_err(|e| e.to_string());
            (parsed, document)
        }
        // JSON cannot spell NaN or infinity, and serde_json rejects out-of-range numbers.
        Format::Json => {
            let document: serde_json::Value =
                serde_json::from_str(text).map_err(|e| parse_error(origin, e.to_string()))?;
            let parsed =
                serde_ignored::deserialize(document.clone(), &mut note).map_err(|e| e.to_string());
            (parsed, document)
        }
    };
    // Built once for every unknown key: a file may hold thousands of them.
    let positions = (format == Format::Toml).then(|| TomlPositions::new(text));
    let locate = |key: &str| positions.as_ref().and_then(|p| p.of(key));
    let file: ScenarioFile = match parsed {
        Ok(file) => file,
        Err(message) if unknown.is_empty() => return Err(parse_error(origin, message)),
        // A misspelt required key is both unknown and missing: name the unknown ones too.
        Err(message) => {
            let keys: Vec<String> = unknown
                .iter()
                .map(|k| match locate(k) {
                    Some((line, column)) => format!("`{k}` (line {line}, column {column})"),
                    None => format!("`{k}`"),
                })
                .collect();
            let message = format!("{message}\nunknown key(s): {}", keys.join(", "));
            return Err(parse_error(origin, message));
        }
    };
    let model = serde_json::to_value(&file).map_err(|e| parse_error(origin, e.to_string()))?;
    let mut issues: Vec<Issue> = unknown
        .iter()
        .map(|path| unknown_key(&file, &model, path, locate(path)))
        .collect();
    find_positional(&document, &model, "", &mut issues);
    Ok((file, issues))
}

/// The issue of an unknown key at `path` (serde_ignored's dotted path, e.g.
/// `vehicle.0.sensr`): its item named by id where it has one, and where it stands.
/// `model` is `file` as JSON, for the nearest known key.
fn unknown_key(
    file: &ScenarioFile,
    model: &serde_json::Value,
    path: &str,
    at: Option<(usize, usize)>,
) -> Issue {
    let parts: Vec<&str> = path.split('.').collect();
    let index = parts.get(1).and_then(|i| i.parse::<usize>().ok());
    let id = match (parts[0], index) {
        ("vehicle", Some(i)) => file.vehicles.get(i).map(|v| v.id.to_string()),
        ("target", Some(i)) => file.targets.get(i).map(|t| t.id.to_string()),
        ("threat", Some(i)) => file.threats.get(i).map(|t| t.id.to_string()),
        ("obstacle", Some(i)) => file.obstacles.get(i).map(|o| o.id.to_string()),
        _ => None,
    };
    let (item, key) = match id {
        Some(id) => (format!("{} {id}", parts[0]), parts[2..].join(".")),
        None if parts.len() > 1 => (
            parts[..parts.len() - 1].join("."),
            parts[parts.len() - 1].into(),
        ),
        None => ("scenario".into(), path.to_owned()),
    };
    let place = at.map_or(String::new(), |(line, column)| {
        format!(" (line {line}, column {column})")
    });
    let last = parts[parts.len() - 1];
    let fix = match closest_key(model, &parts[..parts.len() - 1], last) {
        Some(known) => format!("did you mean `{known}`? (docs/scenario-format.md lists every key)"),
        None => "check the spelling against docs/scenario-format.md, or remove it".into(),
    };
    Issue {
        rule: Rule::UnknownKey,
        item,
        field: key,
        value: format!("written{place}"),
        problem: "is not a key of the scenario format".into(),
        fix,
    }
}

/// The key of `model`'s table at `parent` nearest to `key` in spelling (an edit distance of
/// at most a third of its length), for a "did you mean" hint.
fn closest_key(model: &serde_json::Value, parent: &[&str], key: &str) -> Option<String> {
    let mut value = model;
    for part in parent {
        value = match part.parse::<usize>() {
            Ok(i) => value.get(i)?,
            Err(_) => value.get(*part)?,
        };
    }
    let known = value.as_object()?;
    known
        .keys()
        .map(|k| (strsim::levenshtein(k, key), k))
        .filter(|(d, _)| *d <= key.chars().count().div_ceil(3))
        .min()
        .map(|(_, k)| k.clone())
}

/// Where the keys of a TOML text stand: its document with spans and the offset of every
/// line, parsed once and asked for each unknown key.
struct TomlPositions<'t> {
    root: Option<toml::Spanned<toml::de::DeTable<'t>>>,
    /// Byte offset of the start of each line.
    line_starts: Vec<usize>,
    text: &'t str,
}

impl<'t> TomlPositions<'t> {
    fn new(text: &'t str) -> Self {
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        Self {
            root: toml::de::DeTable::parse(text).ok(),
            line_starts,
            text,
        }
    }

    /// Line and column (1-based) of the key at dotted `path`, found by walking the document:
    /// `[[vehicle]]` tables by index, others by key.
    fn of(&self, path: &str) -> Option<(usize, usize)> {
        use toml::de::DeValue;
        let mut table = self.root.as_ref()?.get_ref();
        let mut parts = path.split('.').peekable();
        while let Some(part) = parts.next() {
            let (key, value) = table.get_key_value(part)?;
            if parts.peek().is_none() {
                return Some(self.line_column(key.span().start));
            }
            let mut value = value.get_ref();
            if let DeValue::Array(items) = value {
                let i: usize = parts.next()?.parse().ok()?;
                value = items.get(i)?.get_ref();
                parts.peek()?; // a path never ends at an array element's index
            }
            let DeValue::Table(inner) = value else {
                return None;
            };
            table = inner;
        }
        None
    }

    /// 1-based line and column of byte `offset`.
    fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&start| start <= offset);
        let start = self.line_starts[line - 1];
        let column = self
            .text
            .get(start..offset)
            .map_or(0, |t| t.chars().count())
            + 1;
        (line, column)
    }
}

/// serde fills a struct from an array by position (`speed_mps = [80, 90]` would read as
/// min = 80, max = 90, and `planner = []` as all defaults), which hides mistakes: every place
/// where the model holds a table must be written as a table.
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

/// Every number of `file` that is NaN or infinite, by its dotted path (`threat[0].power`):
/// TOML accepts `nan` and `inf`, serde passes them on, and a model built in code may hold
/// them, so validation checks the model itself.
pub fn non_finite(file: &ScenarioFile) -> Vec<Issue> {
    let mut issues = Vec::new();
    if let Ok(value) = toml::Value::try_from(file) {
        find_non_finite(&value, "", &mut issues);
    }
    issues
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
