//! Shared fixtures for the integration tests.

use coplan::scenario::{Format, ScenarioFile};
use coplan::{Error, Issue, Rule, Scenario};
use std::path::PathBuf;

/// A small valid scenario every validation test mutates: one rule broken at a time.
pub const BASE: &str = r#"
name = "base"
[area]
min_m = [0.0, 0.0]
max_m = [10000.0, 10000.0]

[[vehicle]]
id = "U1"
start_m = [1000.0, 1000.0]
speed_mps = { min = 40.0, max = 60.0 }
min_turn_radius_m = 300.0
sensor_range_m = 1500.0

[[target]]
id = "T1"
position_m = [9000.0, 9000.0]
detection_radius_m = 1000.0

[[threat]]
id = "R1"
center_m = [5000.0, 5000.0]
critical_radius_m = 800.0
danger_radius_m = 1500.0

[[obstacle]]
id = "O1"
polygon_m = [[2000.0, 6000.0], [3000.0, 6000.0], [3000.0, 7000.0], [2000.0, 7000.0]]
"#;

/// The base scenario as a file model, to be mutated.
pub fn base_file() -> ScenarioFile {
    coplan::scenario::Scenario::from_str_as(BASE, Format::Toml, "base")
        .expect("base scenario is valid")
        .file()
        .clone()
}

/// The validation issues of a (mutated) file model; panics if it is valid.
pub fn issues(file: ScenarioFile) -> Vec<Issue> {
    match Scenario::new(file, "test") {
        Err(Error::Invalid { issues, .. }) => issues,
        Err(e) => panic!("expected validation issues, got {e}"),
        Ok(_) => panic!("expected validation issues, scenario was accepted"),
    }
}

/// Asserts that exactly one rule is broken, by the given field, and the message names it.
pub fn assert_single(file: ScenarioFile, rule: Rule, field: &str) -> Issue {
    let found = issues(file);
    assert_eq!(found.len(), 1, "expected one issue, got {found:#?}");
    let issue = found.into_iter().next().unwrap();
    assert_eq!(issue.rule, rule, "{issue}");
    assert_eq!(issue.field, field, "{issue}");
    let text = issue.to_string();
    assert!(
        text.contains(field) && !issue.fix.is_empty(),
        "message must name the field and the fix: {text}"
    );
    issue
}

/// Path of a file in problems/.
/// The report folder that `plan`, `simulate` and `compare` write for the scenario in `file`
/// (the built-in paper scenario for `None`) under `dir`.
pub fn report_of(dir: &std::path::Path, file: Option<&std::path::Path>) -> PathBuf {
    let s = match file {
        Some(f) => Scenario::load(f).unwrap(),
        None => Scenario::paper().unwrap(),
    };
    dir.join(s.report_folder())
}

pub fn problem(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("problems")
        .join(name)
}

/// Every scenario file in problems/, sorted.
pub fn all_problems() -> Vec<PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(problem(""))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

/// A seeded xorshift generator for reproducible random test cases.
pub fn xorshift(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    }
}

/// One vehicle flying east along y = 0 from x = 1 km to a target at x = 23 km, and a threat
/// across its way at x = 12 km, `offset_m` off the line, a pop-up unless `known`; radii drawn
/// from `unit` (critical 0.5–1 km, danger 1.4–2.2 × critical, |offset| < 0.8 × danger).
pub fn threat_ahead(unit: &mut impl FnMut() -> f64, known: bool) -> Scenario {
    let critical = 500.0 + 500.0 * unit();
    let danger = critical * (1.4 + 0.8 * unit());
    let offset = (2.0 * unit() - 1.0) * 0.8 * danger;
    let file = format!(
        r#"
name = "threat-ahead"
[area]
min_m = [0.0, -10000.0]
max_m = [24000.0, 10000.0]
[[vehicle]]
id = "U1"
start_m = [1000.0, 0.0]
speed_mps = {{ min = 50.0, max = 80.0 }}
min_turn_radius_m = 300.0
sensor_range_m = 1500.0
[[target]]
id = "T1"
position_m = [23000.0, 0.0]
detection_radius_m = 1000.0
[[threat]]
id = "P"
center_m = [12000.0, {offset}]
critical_radius_m = {critical}
danger_radius_m = {danger}
known = {known}
"#
    );
    Scenario::from_str_as(&file, Format::Toml, "threat-ahead").expect("valid")
}

/// The rest of [`threat_ahead`]'s flight from (4 km, 0): east to the target.
pub fn rest_ahead() -> coplan::geom::Polyline {
    use coplan::geom::{Point, Polyline};
    Polyline::new(vec![Point::new(4000.0, 0.0), Point::new(23000.0, 0.0)])
}

/// The chain of masses (24 masses, 600 m lead) round `popup`, the threat of a
/// [`threat_ahead`] scenario, on the rest of the flight from (4 km, 0).
pub fn chain_ahead(
    popup: &coplan::scenario::Threat,
    keep_out: &coplan::geom::KeepOut,
) -> Option<coplan::geom::Polyline> {
    let threats = std::slice::from_ref(popup);
    coplan::sim::replan::chain_of_masses(&rest_ahead(), popup, threats, keep_out, 24, 600.0)
}

/// A JSON report with every wall time taken out: `timings_ms`, and `wall_ms` / `slowest_ms`
/// wherever they appear (stages, events, the solver log). The rest is deterministic.
pub fn without_wall_times(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(map) => {
            for key in ["timings_ms", "wall_ms", "slowest_ms"] {
                map.remove(key);
            }
            map.values_mut().for_each(without_wall_times);
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(without_wall_times),
        _ => {}
    }
}
