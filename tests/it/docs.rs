//! The examples in docs/scenario-format.md and docs/contract.md parse and validate, so the
//! docs cannot drift.

use coplan::Scenario;
use coplan::scenario::Format;

fn code_blocks(doc: &str, lang: &str) -> Vec<String> {
    let fence = format!("```{lang}");
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in doc.lines() {
        match &mut current {
            None if line.trim_start() == fence => current = Some(String::new()),
            Some(b) if line.trim_start() == "```" => {
                blocks.push(std::mem::take(b));
                current = None;
            }
            Some(b) => {
                b.push_str(line);
                b.push('\n');
            }
            None => {}
        }
    }
    blocks
}

#[test]
fn scenario_format_examples_are_valid() {
    let doc = include_str!("../../docs/scenario-format.md");
    let toml = code_blocks(doc, "toml");
    let json = code_blocks(doc, "json");
    assert!(
        toml.len() >= 2 && !json.is_empty(),
        "the doc lost its examples"
    );
    for (i, t) in toml.iter().enumerate() {
        Scenario::from_str_as(t, Format::Toml, &format!("toml example {i}"))
            .unwrap_or_else(|e| panic!("{e}"));
    }
    for (i, j) in json.iter().enumerate() {
        Scenario::from_str_as(j, Format::Json, &format!("json example {i}"))
            .unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn the_contracts_scenario_example_is_valid() {
    let doc = include_str!("../../docs/contract.md");
    let toml = code_blocks(doc, "toml");
    assert_eq!(toml.len(), 1, "the contract lost its scenario example");
    Scenario::from_str_as(&toml[0], Format::Toml, "contract example")
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn paper_scenario_matches_its_description() {
    let s = Scenario::paper().unwrap();
    assert_eq!((s.area().width(), s.area().height()), (25_000.0, 25_000.0));
    assert_eq!(s.planner().grid_cell_m, 100.0);
    assert_eq!(s.vehicles().len(), 3);
    assert_eq!(s.targets().len(), 1);
    assert_eq!(s.known_threats().count(), 20);
    assert_eq!(s.popup_threats().count(), 1);
    let first = &s.known_threats().next().unwrap();
    assert!(
        s.known_threats()
            .all(|t| t.critical_radius_m == first.critical_radius_m
                && t.danger_radius_m == first.danger_radius_m
                && t.power == first.power)
    );
    assert!(s.vehicles().iter().all(|v| v.sensor_range_m == 1500.0));
}
