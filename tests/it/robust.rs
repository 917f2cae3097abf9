//! Regression tests for the defects found on scenarios we did not write (random campaigns,
//! mutated files, a new user's mistakes): each test is named after the defect it keeps fixed.

use crate::cli::{coplan, tempdir};
use crate::support::{BASE, assert_single, base_file, issues, report_of};
use crate::twin::{plan_violations, planned_clean};
use coplan::generator::{Family, generate};
use coplan::geom::{Point, Polyline};
use coplan::plan::plan;
use coplan::scenario::{Format, Method};
use coplan::{Error, Rule, Scenario};

fn parse(text: &str) -> coplan::Result<Scenario> {
    Scenario::from_str_as(text, Format::Toml, "test")
}

/// The error text of a scenario that must be refused.
fn refused(text: &str) -> String {
    match parse(text) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted:\n{text}"),
    }
}

#[test]
fn redirected_approach_across_an_obstacle_is_never_ok() {
    // Found by the campaign with the gate switched off: U2's redirected leg crossed O1.
    let s = generate(Family::Teams, 1349);
    for method in [Method::Voronoi, Method::Both] {
        let p = plan(&s, method);
        let json = serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
        if p.ok() {
            assert_eq!(plan_violations(&s, &json), Vec::<String>::new());
        }
    }
}

#[test]
fn start_inside_a_detection_circle_is_rejected_not_a_capacity_overflow() {
    let mut f = base_file();
    f.vehicles[0].start_m = Point::new(8500.0, 8500.0);
    let i = assert_single(f, Rule::InsideDetection, "start_m");
    assert!(i.problem.contains("T1"), "{i}");
}

#[test]
fn stretching_a_one_point_section_fails_cleanly() {
    let corridor = coplan::timing::Corridor {
        keep_out: &Default::default(),
        avoid: Vec::new(),
        area_min: Point::new(0.0, 0.0),
        area_max: Point::new(1e4, 1e4),
    };
    let one = Polyline::new(vec![Point::new(5.0, 5.0)]);
    let settings = coplan::timing::StretchSettings::default();
    assert!(coplan::timing::stretch(&one, 100.0, &corridor, &settings).is_err());
}

#[test]
fn assign_time_limit_of_1e20_is_rejected_not_a_duration_panic() {
    let mut f = base_file();
    f.planner.assign.time_limit_s = Some(1e20);
    assert_single(f, Rule::OutOfRange, "time_limit_s");
}

#[test]
fn sim_dt_of_1e_300_is_rejected_not_an_endless_loop() {
    let mut f = base_file();
    f.sim.dt_s = 1e-300;
    assert_single(f, Rule::OutOfRange, "dt_s");
}

#[test]
fn sim_integration_step_below_a_millisecond_is_rejected() {
    let mut f = base_file();
    f.sim.dt_s = 0.01;
    f.sim.substeps = 1000;
    assert_single(f, Rule::OutOfRange, "substeps");
}

#[test]
fn field_snapshot_flag_obeys_the_step_cap() {
    let out = coplan()
        .args(["field", "--snapshot", "4294967295", "-o"])
        .arg(tempdir().join("f.svg"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("snapshot_steps"), "{err}");
}

#[test]
fn a_vehicle_at_1e_4_mps_is_rejected_not_a_4_gb_loiter() {
    let mut f = base_file();
    f.vehicles[0].speed_mps.min = 1e-4;
    f.vehicles[0].speed_mps.max = 2e-4;
    let found = issues(f);
    assert!(
        found.iter().any(|i| i.field == "speed_mps.min"),
        "{found:#?}"
    );
}

#[test]
fn a_loiter_orbit_for_a_very_long_wait_stays_a_few_thousand_points() {
    let corridor = coplan::timing::Corridor {
        keep_out: &Default::default(),
        avoid: Vec::new(),
        area_min: Point::new(-1e9, -1e9),
        area_max: Point::new(1e9, 1e9),
    };
    let path = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(10_000.0, 0.0)]);
    // 10⁷ m of waiting at R = 200 m would be ~8000 turns, 290 000 points, expanded naively.
    let p = coplan::timing::insert_loiter(&path, 1e7..=1e7, 200.0, None, &corridor).expect("fits");
    assert!(p.points.len() <= 36 * 100 + 4, "{} points", p.points.len());
    let added = p.length() - path.length();
    assert!((added - 1e7).abs() < 1e-3 * 1e7, "added {added} m");
}

#[test]
fn a_departure_after_a_day_is_rejected_not_a_762k_point_path() {
    let mut f = base_file();
    f.vehicles[0].start_s = 1e6;
    assert_single(f, Rule::OutOfRange, "start_s");
}

#[test]
fn a_4096_squared_grid_is_refused_by_the_default_memory_limit() {
    let mut f = base_file();
    f.area.max_m = Point::new(409_600.0, 409_600.0);
    f.planner.grid_cell_m = 100.0;
    assert_single(f, Rule::GridTooLarge, "grid_cell_m");
}

#[test]
fn ten_thousand_vehicles_or_a_100k_threat_field_stop_before_work() {
    let fleet = |n: usize| -> Vec<coplan::scenario::Vehicle> {
        let v = base_file().vehicles[0].clone();
        (0..n)
            .map(|k| coplan::scenario::Vehicle {
                id: format!("V{k}").as_str().into(),
                ..v.clone()
            })
            .collect()
    };
    let mut f = base_file();
    f.vehicles = fleet(10_000);
    let found = issues(f);
    assert!(
        found
            .iter()
            .any(|i| i.rule == Rule::TooMuchWork && i.field == "vehicle"),
        "{found:#?}"
    );
    let mut f = base_file();
    f.area.max_m = Point::new(1e6, 1e6);
    f.planner.grid_cell_m = 500.0; // 4·10⁶ cells: inside the grid limit, too much work
    f.vehicles = fleet(20);
    let found = issues(f);
    assert!(
        found
            .iter()
            .any(|i| i.rule == Rule::TooMuchWork && i.fix.contains("max_field_cell_solves")),
        "{found:#?}"
    );
}

#[test]
fn positional_arrays_in_place_of_tables_are_rejected() {
    let speed = BASE.replace(
        "speed_mps = { min = 40.0, max = 60.0 }",
        "speed_mps = [40.0, 60.0]",
    );
    let e = refused(&speed);
    assert!(
        e.contains("speed_mps") && e.contains("must be a table"),
        "{e}"
    );
    let field = format!("{BASE}\n[planner]\nfield = [1, 2]\n");
    let e = refused(&field);
    assert!(e.contains("planner.field"), "{e}");
    let planner = format!("{BASE}\nplanner = []\n");
    let e = refused(&planner);
    assert!(e.contains("planner"), "{e}");
    // JSON too.
    let json = serde_json::json!({
        "name": "j", "area": {"min_m": [0, 0], "max_m": [1e4, 1e4]},
        "vehicle": [{"id": "U1", "start_m": [1000, 1000], "speed_mps": [40, 60],
                     "min_turn_radius_m": 300, "sensor_range_m": 1500}],
        "target": [{"id": "T1", "position_m": [9000, 9000], "detection_radius_m": 1000}]
    });
    let e = Scenario::from_str_as(&json.to_string(), Format::Json, "j").unwrap_err();
    assert!(e.to_string().contains("speed_mps"), "{e}");
}

#[test]
fn unbounded_weights_priority_power_satisficing_are_rejected() {
    let mut f = base_file();
    f.planner.assign.weights.length = 1e308;
    f.planner.assign.satisficing = Some(1e308);
    f.targets[0].priority = 1e308;
    f.threats[0].power = 1e308;
    let found = issues(f);
    for field in ["weights.length", "satisficing", "priority", "power"] {
        assert!(
            found.iter().any(|i| i.field == field),
            "{field}: {found:#?}"
        );
    }
}

#[test]
fn sim_dt_of_100_s_is_rejected_not_members_that_never_arrive() {
    let mut f = base_file();
    f.sim.dt_s = 100.0;
    assert_single(f, Rule::OutOfRange, "dt_s");
}

#[test]
fn a_detection_radius_of_1e_300_is_rejected_not_coincident_entries() {
    let mut f = base_file();
    f.targets[0].detection_radius_m = 1e-300;
    assert_single(f, Rule::OutOfRange, "detection_radius_m");
}

#[test]
fn ids_with_nul_bytes_and_huge_names_are_rejected_briefly() {
    let mut f = base_file();
    f.vehicles[0].id = "U\u{0}1".into();
    assert_single(f, Rule::BadText, "id");
    let mut f = base_file();
    f.name = "x".repeat(100_000);
    let i = assert_single(f, Rule::BadText, "name");
    assert!(
        i.to_string().len() < 400,
        "the message echoes the whole name"
    );
}

#[test]
fn starts_and_targets_on_the_area_edge_are_rejected_by_check() {
    let mut f = base_file();
    f.vehicles[0].start_m = Point::new(0.0, 1000.0);
    assert_single(f, Rule::OnEdge, "start_m");
    let mut f = base_file();
    f.targets[0].position_m = Point::new(9000.0, 10_000.0);
    f.targets[0].detection_radius_m = 500.0;
    assert_single(f, Rule::OnEdge, "position_m");
}

#[test]
fn a_scenario_name_with_path_separators_stays_inside_the_output_folder() {
    let dir = tempdir();
    let out = dir.join("out");
    let file = dir.join("s.toml");
    std::fs::write(
        &file,
        BASE.replace("name = \"base\"", "name = \"../../escaped\""),
    )
    .unwrap();
    let st = coplan()
        .arg("plan")
        .arg(&file)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(
        st.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    assert!(!dir.join("escaped").exists() && !dir.parent().unwrap().join("escaped").exists());
    let inside: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(inside.len(), 1, "{inside:?}");
    assert!(inside[0].join("plan.json").exists());
}

#[test]
fn switching_method_removes_the_old_field_figure_and_a_failed_simulate_its_old_sim_files() {
    let dir = tempdir();
    let file = dir.join("s.toml");
    std::fs::write(&file, BASE).unwrap();
    let run = |args: &[&str]| {
        coplan()
            .args(args)
            .arg(&file)
            .arg("-o")
            .arg(&dir)
            .output()
            .unwrap()
    };
    let report = report_of(&dir, Some(&file));
    assert!(run(&["plan", "--method", "field"]).status.success());
    assert!(report.join("field.svg").exists());
    assert!(run(&["plan", "--method", "voronoi"]).status.success());
    assert!(!report.join("field.svg").exists(), "stale field.svg");
    assert!(report.join("roadmap.svg").exists());
    assert!(run(&["simulate"]).status.success());
    assert!(report.join("sim.json").exists());
    // A scenario of the same name that cannot be planned (team_min above the fleet) has a
    // folder of its own: its failed simulate writes no sim files and leaves the first alone.
    let blocked = BASE.replace(
        "position_m = [9000.0, 9000.0]",
        "position_m = [9000.0, 9000.0]\nteam_min = 2",
    );
    std::fs::write(&file, &blocked).unwrap();
    let blocked_report = report_of(&dir, Some(&file));
    assert_ne!(blocked_report, report, "another scenario, another folder");
    assert_eq!(run(&["simulate"]).status.code(), Some(2));
    assert!(!blocked_report.join("sim.json").exists());
    assert!(
        report.join("sim.json").exists(),
        "a scenario of the same name must not touch the first one's report"
    );
}

#[test]
fn two_scenarios_of_one_name_never_share_a_report_folder() {
    // Copies of one file with another λ: same `name`, different content, so different
    // folders; the same content written differently (comments, spacing, JSON) shares one.
    let dir = tempdir();
    let (a, b, c) = (dir.join("a.toml"), dir.join("b.toml"), dir.join("c.toml"));
    std::fs::write(&a, BASE).unwrap();
    std::fs::write(&b, format!("{BASE}\n[planner]\nlambda = 0.3\n")).unwrap();
    std::fs::write(&c, format!("# the same scenario\n\n{BASE}")).unwrap();
    let (ra, rb, rc) = (
        report_of(&dir, Some(&a)),
        report_of(&dir, Some(&b)),
        report_of(&dir, Some(&c)),
    );
    let d = dir.join("d.json");
    let parsed = Scenario::load(&a).unwrap();
    std::fs::write(&d, serde_json::to_string(parsed.file()).unwrap()).unwrap();
    assert_ne!(ra, rb);
    assert_eq!(ra, rc);
    assert_eq!(ra, report_of(&dir, Some(&d)), "the same scenario as JSON");
    for f in [&a, &b] {
        let o = coplan()
            .arg("plan")
            .arg(f)
            .arg("-o")
            .arg(&dir)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let json = |r: &std::path::Path| std::fs::read_to_string(r.join("plan.json")).unwrap();
    assert!(
        json(&ra) != json(&rb),
        "the second plan overwrote the first"
    );
}

#[test]
fn json_flag_naming_a_folder_is_refused_before_computing() {
    let dir = tempdir();
    let out = coplan()
        .args(["plan", "--json"])
        .arg(&dir)
        .arg("-o")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is a folder"));
    assert!(
        !dir.join("out").exists(),
        "the report was written before the refusal"
    );
}

#[test]
fn writing_to_a_full_device_is_an_error() {
    if !std::path::Path::new("/dev/full").exists() {
        return;
    }
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_coplan"))
        .arg("check")
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("standard output"));
}

#[test]
fn a_popup_that_appears_after_the_mission_is_never_a_breach() {
    // A pop-up right on the straight route, appearing long after everyone has arrived.
    let text = BASE.replace(
        "[[obstacle]]",
        "[[threat]]\nid = \"P1\"\ncenter_m = [3000.0, 3000.0]\ncritical_radius_m = 400.0\ndanger_radius_m = 600.0\nknown = false\nappears_s = 900000.0\n\n[[obstacle]]",
    );
    let s = parse(&text).unwrap();
    let p = plan(&s, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let sim = coplan::sim::simulate(&s, &p);
    assert!(!sim.status.to_string().contains("breach"), "{}", sim.status);
}

#[test]
fn every_rejection_names_item_field_and_fix() {
    // A sample of the new rules; each message is the one a user reads.
    let mut f = base_file();
    f.vehicles[0].start_s = 1e9;
    f.sim.dt_s = 1e3;
    match Scenario::new(f, "t") {
        Err(Error::Invalid { issues, .. }) => {
            for i in issues {
                assert!(
                    !i.item.is_empty() && !i.field.is_empty() && !i.fix.is_empty(),
                    "{i}"
                );
            }
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_late_departure_is_sampled_every_dt_while_it_waits() {
    let text = BASE.replace(
        "sensor_range_m = 1500.0",
        "sensor_range_m = 1500.0\nstart_s = 30.0",
    );
    let s = parse(&text).unwrap();
    let p = plan(&s, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let sim = coplan::sim::simulate(&s, &p);
    let f = &sim.flights[0];
    for w in f.t_s.windows(2) {
        assert!(w[1] - w[0] <= sim.dt_s + 1e-9, "gap {w:?}");
    }
    for (t, xy) in f.t_s.iter().zip(&f.xy_m) {
        if *t <= 30.0 {
            assert_eq!(
                *xy,
                s.vehicles()[0].start_m,
                "moved before departure at {t} s"
            );
        }
    }
    assert!(f.arrival_s.is_some_and(|a| a > 30.0));
}

#[test]
fn a_vehicle_facing_away_from_its_route_still_arrives_with_its_team() {
    // U2 starts facing away from the target; timing used to ignore heading_deg and U2 arrived
    // late after turning round on the spot.
    let text = BASE.replace(
        "[[target]]",
        "[[vehicle]]\nid = \"U2\"\nstart_m = [3000.0, 1000.0]\nheading_deg = 225.0\nspeed_mps = { min = 40.0, max = 60.0 }\nmin_turn_radius_m = 400.0\nsensor_range_m = 1500.0\n\n[[target]]",
    ).replace("detection_radius_m = 1000.0", "detection_radius_m = 1000.0\nteam_min = 2");
    let s = parse(&text).unwrap();
    for method in [Method::Field, Method::Voronoi] {
        let p = plan(&s, method);
        assert!(p.ok(), "{}", p.status());
        let json = serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
        assert_eq!(plan_violations(&s, &json), Vec::<String>::new());
        let sim = coplan::sim::simulate(&s, &p);
        assert!(sim.status.is_ok(), "{}: {method:?}", sim.status);
        let arrivals: Vec<f64> = sim.flights.iter().filter_map(|f| f.arrival_s).collect();
        assert_eq!(arrivals.len(), 2);
        assert!((arrivals[0] - arrivals[1]).abs() <= 1.0, "{arrivals:?}");
    }
}

#[test]
fn a_zero_length_segment_far_from_an_obstacle_does_not_cross_it() {
    // Found by the flown-track gate: samples of a vehicle waiting at its start.
    let square = coplan::geom::Polygon::new(vec![
        Point::new(9541.0, 9241.0),
        Point::new(12421.0, 9241.0),
        Point::new(12421.0, 10965.0),
        Point::new(9541.0, 10965.0),
    ])
    .unwrap();
    let p = Point::new(9962.0, 2735.0);
    assert!(!square.segment_hits(p, p));
    let inside = Point::new(10000.0, 10000.0);
    assert!(square.segment_hits(inside, inside));
}

#[test]
fn a_round_off_vertex_at_the_entry_point_is_not_a_zero_radius_corner() {
    // Found by the long campaign (mixed-1031, voronoi): slicing a path at its entry point
    // left a second vertex 1e-12 m from the first, and the "corner" against that segment
    // of no direction made every candidate unflyable.
    let (a, b) = (Point::new(0.0, 0.0), Point::new(1000.0, 0.0));
    let c = Point::new(1000.0 + 1e-12, -1e-12);
    let sharp = Polyline::new(vec![a, b, c]);
    assert_eq!(coplan::geom::flyable_radius(&sharp), f64::INFINITY);
    let slice = Polyline::new(vec![a, b, Point::new(1000.0, 500.0)]).slice(0.0, 1000.0 + 1e-13);
    assert_eq!(slice.points.len(), 2, "{slice:?}");
    let s = generate(Family::Mixed, 1031);
    let p = plan(&s, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let json = serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
    assert_eq!(plan_violations(&s, &json), Vec::<String>::new());
}

/// The flight of `s`'s Voronoi plan, which must be OK.
fn voronoi_flight(s: &Scenario) -> coplan::sim::Simulation {
    let p = plan(s, Method::Voronoi);
    assert!(p.ok(), "{}: {}", s.name(), p.status());
    coplan::sim::simulate(s, &p)
}

/// Plans `s` with `method`, checks it with the twin, flies it and returns the arrival spread
/// of every team, s.
fn planned_and_flown(s: &Scenario, method: Method) -> Vec<f64> {
    arrival_spreads(s, &planned_clean(s, method))
}

/// Flies `p` (which must fly ok) and returns the arrival spread of every team, s.
fn arrival_spreads(s: &Scenario, p: &coplan::plan::Plan) -> Vec<f64> {
    let sim = coplan::sim::simulate(s, p);
    assert!(
        sim.status.is_ok(),
        "{}: {} {:?}",
        sim.status,
        s.name(),
        p.method
    );
    sim.teams
        .iter()
        .map(|t| {
            let a: Vec<f64> = t
                .members
                .iter()
                .filter_map(|&m| sim.flights[m].arrival_s)
                .collect();
            let hi = a.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            hi - a.iter().copied().fold(f64::INFINITY, f64::min)
        })
        .collect()
}

#[test]
fn a_stretched_section_keeps_the_departure_turn_not_a_start_the_vehicle_cannot_fly() {
    // Found by the campaign (mixed-1, voronoi): the convex stretch reshaped U1's departure
    // turn, so the path left its start opposite to heading_deg, the gate (which ignored the
    // heading) passed it, and in flight U1 circled near its start until t_max.
    let s = generate(Family::Mixed, 1);
    for method in [Method::Voronoi, Method::Field] {
        assert!(planned_and_flown(&s, method).iter().all(|&d| d <= 1.0));
    }
    // The gate counts the turn from the heading onto the first leg.
    let v = &s.vehicles()[0];
    let away = Polyline::new(vec![v.start_m, v.start_m - v.heading().unwrap() * 1000.0]);
    let turn = coplan::geom::flyable_radius_leaving(&away, v.heading());
    assert!(turn < 1e-3, "a reversal at the start needs radius {turn}");
}

#[test]
fn a_redirection_from_inside_the_departure_turn_begins_a_whole_new_turn() {
    // Found by the campaign on seeds 3400..3800 (mixed-3569, Voronoi): U5 starts 3.1 km from
    // T2's detection circle, inside the 3 km approach ring plus its turn, and its entry was
    // moved to spread it from U1's. The redirection kept the first three chords of U5's
    // departure turn and then flew straight to the new entry: a 66° corner after 4 m, which
    // needs a 3 m radius against U5's 360 m, and no method planned T2. Redirected from the
    // path without its turn, the leg begins with a whole new turn.
    let s = generate(Family::Mixed, 3569);
    assert!(
        planned_and_flown(&s, Method::Voronoi)
            .iter()
            .all(|&d| d <= 1.0)
    );
    // Taking the turn off joins the start straight to the vertex the turn's leg aims at.
    let v = s.vehicles().iter().find(|v| v.id.0 == "U5").unwrap();
    let far = v.start_m + Point::new(0.0, 4000.0);
    let straight = Polyline::new(vec![v.start_m, far]);
    let turned = coplan::flyable::depart_as_flown(v, &straight, &|_| true);
    assert!(turned.points.len() > 3, "heading 342° turns towards north");
    let back = coplan::flyable::without_departure(v, &turned).expect("a turn to take off");
    assert_eq!(back.points, straight.points);
    assert_eq!(coplan::flyable::without_departure(v, &straight), None);
}

#[test]
fn a_vehicle_that_cannot_wait_for_its_team_is_assigned_again() {
    // Found by the campaign on seeds 3400..3800: the other method planned each one, but this
    // one's assignment teamed a vehicle that cannot arrive late with one that must (mixed-3790,
    // field: U4 starts 203 m from T3's detection circle, heading into it, and no turn at its
    // 326 m radius keeps out for the 63 s its team mate needs), and timing failed the plan.
    // The assignment is now solved again with such a vehicle's windows closed at their
    // unstretched ends, and the plan sends it alone.
    for (family, seed, method) in [
        (Family::Mixed, 3790, Method::Field),
        (Family::Mixed, 3417, Method::Voronoi),
        (Family::Mixed, 3664, Method::Voronoi),
    ] {
        let s = generate(family, seed);
        let p = planned_clean(&s, method);
        assert!(arrival_spreads(&s, &p).iter().all(|&d| d <= 1.0));
        let assign = p
            .stages
            .iter()
            .find(|st| st.name.as_str() == "assign")
            .unwrap();
        assert!(
            assign.notes.iter().any(|n| n.contains("late enough")),
            "{}: {:?}",
            s.name(),
            assign.notes
        );
    }
}

#[test]
fn a_team_at_its_minimum_whose_entries_cannot_be_spread_is_assigned_other_members() {
    // Found by the campaigns: the other method planned each one, but this one's assignment
    // teamed two vehicles whose candidates all come in the same way, the team was at its
    // team_min of 2 (no cap helps), and timing failed the plan (teams-4432 on seeds
    // 4200..4600, field: U1 and U5 at T2; teams-3500 on 3400..3800, Voronoi: U1 and U2 at
    // T2). The assignment is now solved again with that pair kept apart.
    for (seed, method, pair) in [
        (4432, Method::Field, ["U1", "U5"]),
        (3500, Method::Voronoi, ["U1", "U2"]),
    ] {
        let s = generate(Family::Teams, seed);
        let p = planned_clean(&s, method);
        let t2 = p
            .teams
            .iter()
            .find(|t| s.targets()[t.target].id.0 == "T2")
            .unwrap();
        let ids: Vec<&str> = t2
            .members
            .iter()
            .map(|m| s.vehicles()[m.vehicle].id.0.as_str())
            .collect();
        assert!(
            !pair.iter().all(|v| ids.contains(v)),
            "{}: T2 is {ids:?}",
            s.name()
        );
        let assign = p
            .stages
            .iter()
            .find(|st| st.name.as_str() == "assign")
            .unwrap();
        let wanted = format!("{} and {} at T2", pair[0], pair[1]);
        assert!(
            assign.notes.iter().any(|n| n.contains(&wanted)),
            "{}: {:?}",
            s.name(),
            assign.notes
        );
    }
}

#[test]
fn a_short_stretch_after_a_departure_turn_is_found_not_given_up() {
    // Found by the campaign (mixed-8): with the departure turn pinned, the stretch nudged
    // its fixed points within the solver's tolerance and the turn fell 0.4 m below the
    // minimum radius; the loiter fallback was longer than the wait. No method planned.
    let s = generate(Family::Mixed, 8);
    for method in [Method::Voronoi, Method::Field, Method::Both] {
        assert!(planned_and_flown(&s, method).iter().all(|&d| d <= 1.0));
    }
}

#[test]
fn a_departure_turn_that_loops_round_is_not_taken_when_a_short_one_exists() {
    // The departure used to turn towards the first path vertex it could reach: for a vehicle
    // facing away, a 320° loop, and depart again after a redirection made a second loop.
    let v = Point::new(3000.0, 1000.0);
    let path = Polyline::new(vec![
        v,
        Point::new(2940.0, 1140.0),
        Point::new(2300.0, 2000.0),
    ]);
    let turned = coplan::geom::depart(&path, 225f64.to_radians(), 400.0, |_| true);
    assert!(
        turned.length() < path.length() + 2.0 * 400.0,
        "{}",
        turned.length()
    );
    let again = coplan::geom::depart(&turned, 225f64.to_radians(), 400.0, |_| true);
    assert_eq!(again, turned, "a path begun with its turn is left as it is");
}

#[test]
fn a_departure_leg_meets_the_path_at_a_corner_the_vehicle_can_turn() {
    // Found by the campaign on seeds 4200..4600 (mixed-4558, field): U1 starts 304 m below
    // the area's top edge heading 105° and must loop left to its streamline, which runs
    // south-west. The shortest departure leg clear of the hazards (7.5 km) met the
    // streamline 200 m before its next vertex at 62°, a corner for a 166 m radius against
    // U1's 351 m, and the field's only candidate was dropped. The departure now prefers a
    // leg whose corner can be flown.
    planned_clean(&generate(Family::Mixed, 4558), Method::Field);
}

#[test]
fn a_shallow_approach_to_the_entry_point_does_not_arrive_early() {
    // Found by the campaign (teams-11, mixed-8): the flown reference rounded the corner at
    // the entry point, crossed the detection circle before it and arrived 1.1–1.3 s early;
    // a departure turn at exactly the minimum radius was cut short the same way.
    for (family, seed) in [(Family::Teams, 11), (Family::Mixed, 8)] {
        let spreads = planned_and_flown(&generate(family, seed), Method::Voronoi);
        assert!(spreads.iter().all(|&d| d <= 1.0), "{spreads:?}");
    }
}

#[test]
fn a_start_beside_its_target_that_must_wait_loiters_at_a_later_tot() {
    // Found by the long campaign (mixed-1385, mixed-1029, mixed-1052, mixed-1108,
    // mixed-1115): a member starting a few hundred metres from its detection circle had to
    // wait less than one loiter orbit; the convex stretch gave a 10–20 m hairpin, no orbit
    // fitted ahead of the start, and the team failed on the turn radius. The team now moves
    // TOT* to when the member can fly a whole orbit, placed behind its start.
    for seed in [1385, 1029, 1052, 1108, 1115] {
        let s = generate(Family::Mixed, seed);
        planned_clean(&s, Method::Voronoi);
    }
    let spreads = planned_and_flown(&generate(Family::Mixed, 1385), Method::Voronoi);
    assert!(spreads.iter().all(|&d| d <= 1.0), "{spreads:?}");
}

#[test]
fn a_spread_entry_outside_the_area_or_blocked_pins_that_member_and_spreads_the_others() {
    // Found by the long campaign: the spread sent mixed-1074's U6 to an entry point outside
    // the area (the detection circle crosses the edge) and teams-1330's U2 to one it could
    // not approach; the team failed although the other members could make room.
    for (family, seed) in [(Family::Mixed, 1074), (Family::Teams, 1330)] {
        let s = generate(family, seed);
        planned_clean(&s, Method::Voronoi);
    }
}

#[test]
fn a_replanned_roadmap_path_too_sharp_to_fly_is_not_flown_through_an_obstacle() {
    // Found by the long campaign (obstacles-1047): after a pop-up, the simulator took the
    // shortest path of the rebuilt roadmap, whose 150° corner 143 m from obstacle O2 needed
    // a 177 m turn radius (minimum 360 m); U2 cut the corner through O2. The roadmap's
    // paths are now eased like the plan's candidates and the first flyable one is flown.
    // Since the roadmap has nodes around the critical areas, U1 takes the target by a path
    // the pop-up does not touch; without U1, U2 flies the route of the finding again.
    let mut file = generate(Family::Obstacles, 1047).file().clone();
    file.vehicles.retain(|v| v.id.0 != "U1");
    let s = Scenario::new(file, "obstacles-1047 without U1").unwrap();
    let sim = voronoi_flight(&s);
    assert!(
        sim.events
            .iter()
            .any(|e| matches!(e.kind, coplan::sim::EventKind::Replanned { .. })),
        "the pop-up forces a replanning"
    );
    assert_eq!(crate::twin::track_breaches(&s, &sim), Vec::<String>::new());
    assert!(sim.status.is_ok(), "{}", sim.status);
}

#[test]
fn a_loiter_orbit_keeps_the_tracking_margin_and_is_flown_clear() {
    // Found by the long campaign (mixed-1053, -1073, -1260): orbits at exactly the minimum
    // radius placed tangent to a critical area were flown 12 m into it (the tracking law
    // drifts outwards at R_min), and arrivals spread over 1.4–2 s. Orbits now keep 20 m and
    // are flown at 1.2 R_min where they fit.
    for seed in [1053, 1073, 1260] {
        let s = generate(Family::Mixed, seed);
        let spreads = planned_and_flown(&s, Method::Voronoi);
        assert!(
            spreads.iter().all(|&d| d <= 1.0),
            "{}: {spreads:?}",
            s.name()
        );
    }
}

#[test]
fn a_gap_narrower_than_the_field_cells_margin_is_planned_on_a_finer_grid() {
    // Found by the campaign (cluttered-19, mixed-5): at the 200 m cell the rasterised
    // margins closed the gaps the Voronoi roadmap flew through, the field found no path for
    // some pairs and gave up; the field stage now halves the cell while that helps. On seeds
    // 3400..3800, mixed-3543, cluttered-3647 and cluttered-3694: one target's gaps stayed shut
    // at 100 m and the search stopped there; a halving that gains nothing no longer stops the
    // next, and 50 m opens them.
    for (family, seed, cell) in [
        (Family::Cluttered, 19, 100),
        (Family::Mixed, 5, 100),
        (Family::Mixed, 3543, 50),
        (Family::Cluttered, 3647, 50),
        (Family::Cluttered, 3694, 50),
    ] {
        let s = generate(family, seed);
        let p = plan(&s, Method::Field);
        assert!(p.ok(), "{}: {}", s.name(), p.status());
        let field = p
            .stages
            .iter()
            .find(|st| st.name == coplan::plan::StageName::Field)
            .unwrap();
        assert!(
            field
                .status
                .text()
                .contains(&format!("grid refined to {cell} m")),
            "{}",
            field.status
        );
        let json = serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
        assert_eq!(plan_violations(&s, &json), Vec::<String>::new());
    }
}

#[test]
fn a_popup_that_appears_on_a_vehicle_is_a_named_unavoidable_breach() {
    // Found by the campaign (cluttered-0, voronoi): P27 appeared at 57 s 455 m from U1,
    // inside its 532 m critical radius. The breach is real and reported, and says why no
    // plan could have avoided it. (Since the roadmap has nodes around the critical areas, the
    // plan differs; P27 is moved to 455 m from where the first vehicle still flying at 57 s
    // then is.)
    let s = generate(Family::Cluttered, 0);
    let flown = voronoi_flight(&s);
    let (who, at) = flown
        .flights
        .iter()
        .find_map(|f| {
            let k = f.t_s.iter().position(|&t| t >= 57.0)?;
            Some((&s.vehicles()[f.vehicle].id, f.xy_m[k]))
        })
        .expect("a vehicle flies past 57 s");
    let mut file = s.file().clone();
    let p27 = file.threats.iter_mut().find(|t| t.id.0 == "P27").unwrap();
    assert_eq!((p27.critical_radius_m, p27.appears_s), (532.0, 57.0));
    p27.center_m = at + Point::new(0.0, 455.0);
    let s = Scenario::new(file, "cluttered-0 with P27 on a vehicle").unwrap();
    let sim = voronoi_flight(&s);
    let status = sim.status.to_string();
    assert!(
        status.contains("breach of the critical area of P27")
            && status.contains("P27 appeared 45")
            && status.contains(&format!("m from {who}, inside its 532 m critical radius")),
        "{status}"
    );
}

#[test]
fn a_stretched_section_crosses_the_detection_circle_steeply_enough_to_arrive_on_time() {
    // Found by the long campaign after the tangent roadmap (teams-1067): the convex stretch
    // pressed U3's section against the detection circle, which it then met tangentially; a
    // few metres of tracking error crossed it 1.05 s early. The last leg now keeps crossing
    // at 15° or more.
    let spreads = planned_and_flown(&generate(Family::Teams, 1067), Method::Voronoi);
    assert!(spreads.iter().all(|&d| d <= 1.0), "{spreads:?}");
}

#[test]
fn a_replanned_path_round_a_popup_keeps_room_for_the_tracking_error() {
    // Found by the long campaign after the tangent roadmap (mixed-1395): the rebuilt roadmap's
    // shortest path ran along P26's ring 1 % of the radius outside it, and U1 flew 9.3 m
    // into the critical area. Ring chords now keep 1 % + 40 m.
    let s = generate(Family::Mixed, 1395);
    let sim = voronoi_flight(&s);
    assert_eq!(crate::twin::track_breaches(&s, &sim), Vec::<String>::new());
    assert!(sim.status.is_ok(), "{}", sim.status);
}
