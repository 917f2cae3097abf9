//! One test per validation rule of the file contract: each rejected with the field named.

use crate::support::{BASE, assert_single, base_file, issues};
use coplan::geom::Point;
use coplan::scenario::{Format, ObstacleSpec, Scenario};
use coplan::{Error, Rule};

fn parse_err(text: &str) -> String {
    match Scenario::from_str_as(text, Format::Toml, "t") {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn base_is_valid() {
    Scenario::from_str_as(BASE, Format::Toml, "base").unwrap();
}

#[test]
fn area_min_not_below_max() {
    let mut f = base_file();
    f.area.max_m.y = f.area.min_m.y;
    assert_single(f, Rule::AreaOrder, "min_m/max_m");
}

#[test]
fn area_too_large() {
    let mut f = base_file();
    f.area.max_m.x = 1e308;
    assert_single(f, Rule::AreaTooLarge, "min_m/max_m");
}

#[test]
fn no_vehicle() {
    let mut f = base_file();
    f.vehicles.clear();
    assert_single(f, Rule::NoVehicle, "vehicle");
}

#[test]
fn no_target() {
    let mut f = base_file();
    f.targets.clear();
    assert_single(f, Rule::NoTarget, "target");
}

#[test]
fn non_finite_numbers_named_by_path() {
    for bad in ["nan", "inf", "-inf", "+nan"] {
        let text = BASE.replace(
            "critical_radius_m = 800.0",
            &format!("critical_radius_m = {bad}"),
        );
        let Err(Error::Invalid { issues, .. }) = Scenario::from_str_as(&text, Format::Toml, "t")
        else {
            panic!("{bad} accepted");
        };
        assert_eq!(issues.len(), 1);
        assert_eq!(issues[0].rule, Rule::NonFinite);
        assert_eq!(issues[0].field, "threat[0].critical_radius_m");
    }
    let text = BASE.replace("start_m = [1000.0, 1000.0]", "start_m = [1000.0, nan]");
    let msg = parse_err(&text);
    assert!(msg.contains("vehicle[0].start_m[1]"), "{msg}");
}

type Mutation = fn(&mut coplan::scenario::ScenarioFile);

#[test]
fn zero_or_negative_radii() {
    let cases: [(Mutation, &str); 4] = [
        (
            |f| f.threats[0].critical_radius_m = 0.0,
            "critical_radius_m",
        ),
        (
            |f| f.targets[0].detection_radius_m = -5.0,
            "detection_radius_m",
        ),
        (
            |f| f.vehicles[0].min_turn_radius_m = 0.0,
            "min_turn_radius_m",
        ),
        (|f| f.vehicles[0].sensor_range_m = -1.0, "sensor_range_m"),
    ];
    for (mutate, field) in cases {
        let mut f = base_file();
        mutate(&mut f);
        let found = issues(f);
        assert!(
            found
                .iter()
                .any(|i| i.rule == Rule::NonPositive && i.field == field),
            "{field}: {found:#?}"
        );
    }
}

#[test]
fn danger_below_critical() {
    let mut f = base_file();
    f.threats[0].danger_radius_m = 500.0;
    assert_single(f, Rule::DangerBelowCritical, "danger_radius_m");
}

#[test]
fn speed_min_above_max() {
    let mut f = base_file();
    f.vehicles[0].speed_mps.min = 70.0;
    assert_single(f, Rule::SpeedRange, "speed_mps");
}

#[test]
fn speed_min_not_positive() {
    let mut f = base_file();
    f.vehicles[0].speed_mps.min = 0.0;
    assert_single(f, Rule::SpeedRange, "speed_mps.min");
}

#[test]
fn duplicate_ids() {
    let mut f = base_file();
    f.threats[0].id = "U1".into();
    let i = assert_single(f, Rule::DuplicateId, "id");
    assert!(i.problem.contains("vehicle"), "{i}");
}

#[test]
fn empty_id() {
    let mut f = base_file();
    f.targets[0].id = "".into();
    assert_single(f, Rule::DuplicateId, "id");
}

#[test]
fn point_outside_area() {
    let mut f = base_file();
    f.targets[0].position_m = Point::new(12000.0, 9000.0);
    assert_single(f, Rule::OutsideArea, "position_m");
}

#[test]
fn huge_coordinates_outside_area() {
    let mut f = base_file();
    f.vehicles[0].start_m = Point::new(1e308, 1e308);
    assert_single(f, Rule::OutsideArea, "start_m");
}

#[test]
fn start_inside_critical_area() {
    let mut f = base_file();
    f.vehicles[0].start_m = Point::new(5200.0, 5100.0);
    let i = assert_single(f, Rule::InsideCritical, "start_m");
    assert!(i.problem.contains("R1"), "{i}");
}

#[test]
fn target_inside_critical_area() {
    let mut f = base_file();
    f.targets[0].position_m = Point::new(4500.0, 5000.0);
    assert_single(f, Rule::InsideCritical, "position_m");
}

#[test]
fn start_inside_obstacle() {
    let mut f = base_file();
    f.vehicles[0].start_m = Point::new(2500.0, 6500.0);
    let i = assert_single(f, Rule::InsideObstacle, "start_m");
    assert!(i.problem.contains("O1"), "{i}");
}

#[test]
fn self_intersecting_polygon() {
    let mut f = base_file();
    // A bow tie: edges 0 and 2 cross.
    f.obstacles[0].polygon_m = vec![
        [2000.0, 6000.0],
        [3000.0, 7000.0],
        [3000.0, 6000.0],
        [2000.0, 7000.0],
    ]
    .into_iter()
    .map(Point::from)
    .collect();
    let i = assert_single(f, Rule::BadPolygon, "polygon_m");
    assert!(i.problem.contains("self-intersecting"), "{i}");
}

#[test]
fn degenerate_polygons() {
    for poly in [
        vec![[1.0, 1.0], [2.0, 2.0]],
        vec![[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]],
    ] {
        let mut f = base_file();
        f.obstacles = vec![ObstacleSpec {
            id: "O2".into(),
            polygon_m: poly.into_iter().map(Point::from).collect(),
        }];
        assert_single(f, Rule::BadPolygon, "polygon_m");
    }
}

#[test]
fn grid_too_large_names_the_cell_to_use() {
    let mut f = base_file();
    f.area.max_m = Point::new(1e6, 1e6);
    f.targets[0].position_m = Point::new(9000.0, 9000.0);
    f.planner.grid_cell_m = 1.0; // 10⁶ × 10⁶ cells
    let i = assert_single(f.clone(), Rule::GridTooLarge, "grid_cell_m");
    // √(10¹² m² / 4 194 304 cells) = 488.3 m with the default [limits] max_grid_cells.
    assert!(i.fix.contains("grid_cell_m = 489"), "{i}");
    // A raised limit moves the advice (up to the hard ceiling of 4096² cells).
    f.limits.max_grid_cells = 16_777_216.0;
    let i = assert_single(f, Rule::GridTooLarge, "grid_cell_m");
    assert!(i.fix.contains("grid_cell_m = 245"), "{i}");
}

#[test]
fn grid_cell_not_positive() {
    let mut f = base_file();
    f.planner.grid_cell_m = 0.0;
    assert_single(f, Rule::NonPositive, "grid_cell_m");
}

#[test]
fn lambda_outside_unit_interval() {
    let mut f = base_file();
    f.planner.lambda = 1.5;
    assert_single(f, Rule::OutOfRange, "lambda");
}

#[test]
fn team_bounds() {
    let mut f = base_file();
    f.targets[0].team_min = 3;
    f.targets[0].team_max = Some(2);
    assert_single(f, Rule::OutOfRange, "team_max");
    let mut f = base_file();
    f.targets[0].team_min = 0;
    assert_single(f, Rule::OutOfRange, "team_min");
}

#[test]
fn negative_priority_power_and_times() {
    let mut f = base_file();
    f.targets[0].priority = -1.0;
    assert_single(f, Rule::OutOfRange, "priority");
    let mut f = base_file();
    f.threats[0].power = 0.0;
    assert_single(f, Rule::NonPositive, "power");
    let mut f = base_file();
    f.threats[0].appears_s = -3.0;
    assert_single(f, Rule::OutOfRange, "appears_s");
    let mut f = base_file();
    f.vehicles[0].start_s = -3.0;
    assert_single(f, Rule::OutOfRange, "start_s");
}

#[test]
fn k_paths_too_many() {
    let mut f = base_file();
    f.planner.k_paths = 5000;
    assert_single(f, Rule::OutOfRange, "k_paths");
}

#[test]
fn unknown_keys_are_rejected() {
    let msg = parse_err(&BASE.replace("critical_radius_m = 800.0", "critical_radius = 800.0"));
    assert!(msg.contains("critical_radius"), "{msg}");
    let msg = parse_err(&format!("{BASE}\n[planner]\nlamda = 0.3\n"));
    assert!(msg.contains("lamda"), "{msg}");
}

#[test]
fn every_problem_is_reported_at_once() {
    let mut f = base_file();
    f.vehicles[0].speed_mps.min = -1.0;
    f.threats[0].danger_radius_m = 1.0;
    f.planner.lambda = -0.1;
    assert_eq!(issues(f).len(), 3);
}

#[test]
fn garbage_and_empty_text_are_parse_errors() {
    for text in [
        "",
        "   \n",
        "this is = = not toml",
        "[area\nmin_m = 3",
        "name = 1",
    ] {
        match Scenario::from_str_as(text, Format::Toml, "t") {
            Err(Error::Parse { message, .. }) => assert!(!message.is_empty()),
            other => panic!("{text:?}: {other:?}"),
        }
    }
    match Scenario::from_str_as(
        "{\"name\": \"x\", \"area\": {\"min_m\": [0, 0], \"max_m\": [1e400, 1]}}",
        Format::Json,
        "t",
    ) {
        Err(Error::Parse { .. }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn json_is_the_same_structure() {
    let s = Scenario::from_str_as(BASE, Format::Toml, "t").unwrap();
    let json = serde_json::to_string(s.file()).unwrap();
    let back = Scenario::from_str_as(&json, Format::Json, "t").unwrap();
    assert_eq!(back.file(), s.file());
}

#[test]
fn field_and_roadmap_options_out_of_range() {
    let mut f = base_file();
    f.planner.field.time_step_fraction = 1.5;
    assert_single(f, Rule::OutOfRange, "time_step_fraction");
    let mut f = base_file();
    f.planner.field.decay_per_s = -1.0;
    assert_single(f, Rule::OutOfRange, "decay_per_s");
    let mut f = base_file();
    f.planner.field.sink_strength = 0.0;
    assert_single(f, Rule::OutOfRange, "sink_strength");
    let mut f = base_file();
    f.planner.roadmap.max_shared_fraction = 0.0;
    assert_single(f, Rule::OutOfRange, "max_shared_fraction");
}

#[test]
fn timing_options_out_of_range() {
    let mut f = base_file();
    f.planner.timing.entry_separation_deg = 200.0;
    assert_single(f, Rule::OutOfRange, "entry_separation_deg");
    let mut f = base_file();
    f.planner.timing.approach_m = 0.0;
    assert_single(f, Rule::OutOfRange, "approach_m");
    let mut f = base_file();
    f.planner.timing.stretch_segments = 2;
    assert_single(f, Rule::OutOfRange, "stretch_segments");
    let msg = parse_err(&format!(
        "{BASE}\n[planner.timing]\nstretch = \"elastic\"\n"
    ));
    assert!(msg.contains("stretch") && msg.contains("convex"), "{msg}");
}

#[test]
fn sim_options_out_of_range() {
    let mut f = base_file();
    f.sim.dt_s = 0.0;
    assert_single(f, Rule::OutOfRange, "dt_s");
    let mut f = base_file();
    f.sim.chain_masses = 2;
    assert_single(f, Rule::OutOfRange, "chain_masses");
    let mut f = base_file();
    f.sim.dropout = vec![coplan::scenario::Dropout {
        vehicle: "U9".into(),
        at_s: 10.0,
    }];
    let i = assert_single(f, Rule::OutOfRange, "vehicle");
    assert!(i.value.contains("U9"));
    let mut f = base_file();
    f.sim.dropout = vec![coplan::scenario::Dropout {
        vehicle: "U1".into(),
        at_s: -1.0,
    }];
    assert_single(f, Rule::OutOfRange, "at_s");
    let mut f = base_file();
    f.sim.estimate_s = -3.0;
    let i = assert_single(f, Rule::OutOfRange, "estimate_s");
    assert!(i.fix.contains("seconds"), "{}", i.fix);
    let mut f = base_file();
    f.sim.power_noise_db = 25.0;
    assert_single(f, Rule::OutOfRange, "power_noise_db");
    let msg = parse_err(&format!("{BASE}\n[sim]\npopup_model = \"psychic\"\n"));
    assert!(
        msg.contains("popup_model") || msg.contains("psychic"),
        "{msg}"
    );
    let msg = parse_err(&format!("{BASE}\n[sim]\nreplan = \"teleport\"\n"));
    assert!(msg.contains("replan") || msg.contains("teleport"), "{msg}");
}

#[test]
fn every_unknown_key_and_every_broken_rule_is_reported_at_once() {
    // Two typos in a vehicle, one in [planner], a NaN and a negative radius: five issues in
    // one message, the keys with their line and column and their item's id, no echo of the
    // NaN in other rules.
    let text = BASE
        .replace(
            "sensor_range_m = 1500.0",
            "sensor_range_m = 1500.0\nsensr = 3\nspeeed = 2",
        )
        .replace("critical_radius_m = 800.0", "critical_radius_m = nan")
        .replace("detection_radius_m = 1000.0", "detection_radius_m = -5.0")
        + "\n[planner]\nlambdaa = 0.3\n";
    let Err(Error::Invalid { issues, .. }) = Scenario::from_str_as(&text, Format::Toml, "t") else {
        panic!("accepted");
    };
    let line_of = |needle: &str| 1 + text[..text.find(needle).unwrap()].matches('\n').count();
    let unknown: Vec<_> = issues
        .iter()
        .filter(|i| i.rule == Rule::UnknownKey)
        .collect();
    assert_eq!(unknown.len(), 3, "{issues:#?}");
    for (item, key) in [
        ("vehicle U1", "sensr"),
        ("vehicle U1", "speeed"),
        ("planner", "lambdaa"),
    ] {
        let i = unknown
            .iter()
            .find(|i| i.item == item && i.field == key)
            .unwrap_or_else(|| panic!("{item} {key}: {issues:#?}"));
        let at = format!("line {}, column 1", line_of(&format!("{key} =")));
        assert!(i.value.contains(&at), "{i:?} should say {at}");
    }
    assert!(
        unknown
            .iter()
            .any(|i| i.fix.contains("did you mean `lambda`"))
    );
    assert!(issues.iter().any(|i| i.rule == Rule::NonFinite));
    assert!(
        issues
            .iter()
            .any(|i| i.rule == Rule::NonPositive && i.field == "detection_radius_m")
    );
    assert_eq!(issues.len(), 5, "{issues:#?}");
}

#[test]
fn a_misspelt_required_key_is_named_with_the_missing_one() {
    let text = BASE.replace("sensor_range_m = 1500.0", "sensor_rnage_m = 1500.0");
    let msg = parse_err(&text);
    assert!(msg.contains("missing field `sensor_range_m`"), "{msg}");
    assert!(
        msg.contains("sensor_rnage_m") && msg.contains("line 12"),
        "{msg}"
    );
}

#[test]
fn a_model_built_in_code_with_nan_is_rejected_by_path() {
    // TOML is not the only way in: Scenario::new on a model holding NaN or infinity names
    // the field, as a file would.
    let mut f = base_file();
    f.threats[0].power = f64::NAN;
    f.vehicles[0].start_m = Point::new(1000.0, f64::INFINITY);
    let found = issues(f);
    let paths: Vec<&str> = found
        .iter()
        .filter(|i| i.rule == Rule::NonFinite)
        .map(|i| i.field.as_str())
        .collect();
    assert!(paths.contains(&"threat[0].power"), "{found:#?}");
    assert!(paths.contains(&"vehicle[0].start_m[1]"), "{found:#?}");
}

#[test]
fn thousands_of_unknown_keys_are_each_reported_at_their_line() {
    // One parse of the document serves every key (each key used to reparse the whole text:
    // 7.5 s for 5000 keys, quadratic in the file); lines are found by the table of line starts.
    let keys = 2000;
    let extra: String = (0..keys).map(|k| format!("zz{k} = {k}\n")).collect();
    let text = BASE.replacen("[area]", &format!("{extra}[area]"), 1);
    let Err(Error::Invalid { issues, .. }) = Scenario::from_str_as(&text, Format::Toml, "t") else {
        panic!("accepted");
    };
    let first_line = 1 + text[..text.find("zz0 =").unwrap()].matches('\n').count();
    let mut found = 0;
    for i in issues.iter().filter(|i| i.rule == Rule::UnknownKey) {
        let k: usize = i.field.trim_start_matches("zz").parse().unwrap();
        let at = format!("line {}, column 1", first_line + k);
        assert!(i.value.contains(&at), "{i:?} should say {at}");
        found += 1;
    }
    assert_eq!(found, keys);
}

#[test]
fn every_options_struct_validates_itself() {
    use coplan::scenario::{
        AssignOptions, FieldOptions, PlannerOptions, RoadmapOptions, SimOptions, TimingOptions,
    };
    // Defaults are valid, table by table.
    assert_eq!(PlannerOptions::default().validate(), []);
    assert_eq!(SimOptions::default().validate(), []);
    // One broken field gives one issue naming its table and field, without a scenario.
    let cases: Vec<(Vec<coplan::Issue>, &str, &str)> = vec![
        (
            FieldOptions {
                tolerance: 0.5,
                ..FieldOptions::default()
            }
            .validate(),
            "planner.field",
            "tolerance",
        ),
        (
            AssignOptions {
                time_limit_s: Some(-1.0),
                ..AssignOptions::default()
            }
            .validate(),
            "planner.assign",
            "time_limit_s",
        ),
        (
            TimingOptions {
                stretch_segments: 3,
                ..TimingOptions::default()
            }
            .validate(),
            "planner.timing",
            "stretch_segments",
        ),
        (
            RoadmapOptions {
                max_shared_fraction: 0.0,
            }
            .validate(),
            "planner.roadmap",
            "max_shared_fraction",
        ),
        (
            SimOptions {
                chain_masses: 2,
                ..SimOptions::default()
            }
            .validate(),
            "sim",
            "chain_masses",
        ),
        (
            PlannerOptions {
                lambda: 1.5,
                ..PlannerOptions::default()
            }
            .validate(),
            "planner",
            "lambda",
        ),
    ];
    for (issues, item, field) in cases {
        assert_eq!(issues.len(), 1, "{item}.{field}: {issues:?}");
        assert_eq!(
            (issues[0].item.as_str(), issues[0].field.as_str()),
            (item, field)
        );
        assert_eq!(issues[0].rule, Rule::OutOfRange);
    }
}

#[test]
fn a_point_of_three_or_one_numbers_is_rejected_in_toml_and_json() {
    // AFL found the TOML reader taking the first two of [5000, 1, 5000.0] (a typo for
    // [5000.1, 5000.0]) and dropping the third: a threat moved to y = 1 m without a word.
    for (written, count) in [("[5000, 1, 5000.0]", 3), ("[5000.0]", 1)] {
        let text = BASE.replace(
            "center_m = [5000.0, 5000.0]",
            &format!("center_m = {written}"),
        );
        assert_ne!(text, BASE);
        let msg = parse_err(&text);
        assert!(msg.contains("center_m = "), "the line is shown: {msg}");
        assert!(
            msg.contains(&format!("two numbers [x, y] in metres, found {count}")),
            "{msg}"
        );
        let mut json: serde_json::Value =
            serde_json::to_value(toml::from_str::<toml::Value>(BASE).unwrap()).unwrap();
        json["threat"][0]["center_m"] = serde_json::from_str(written).unwrap();
        let Err(e) = Scenario::from_str_as(&json.to_string(), Format::Json, "t") else {
            panic!("JSON accepted {written}");
        };
        assert!(e.to_string().contains(&format!("found {count}")), "{e}");
    }
}
