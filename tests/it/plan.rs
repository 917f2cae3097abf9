//! The whole plan: every problem file with every method, plan.json against the contract with
//! invariants checked from the JSON alone (own geometry, not the library's), byte-identical
//! reruns, and the binary on a scenario written here.

use crate::cli::{coplan, tempdir};
use crate::support::{all_problems, problem, report_of};
use crate::twin::{plan_violations, pt};
use coplan::Scenario;
use coplan::plan::plan;
use coplan::scenario::Method;
use serde_json::Value;
use std::path::Path;

/// Checks a plan.json against the contract and the plan's invariants, using only the JSON and
/// the scenario's input values.
pub fn check_plan_json(s: &Scenario, json: &Value) {
    let name = s.name();
    assert_eq!(json["scenario"], name);
    for key in ["method", "status"] {
        assert!(json[key].is_string(), "{name}: {key}");
    }
    for key in ["teams", "unassigned", "candidates"] {
        assert!(json[key].is_array(), "{name}: {key}");
    }
    assert!(json["assignment"].is_object() || json["assignment"].is_null());
    let timings = json["timings_ms"].as_object().expect("timings_ms");
    for key in ["field", "roadmap", "assign", "timing", "total"] {
        assert!(
            timings[key].as_f64().unwrap() >= 0.0,
            "{name}: timings_ms.{key}"
        );
    }
    for c in json["candidates"].as_array().unwrap() {
        for key in ["vehicle", "target", "source"] {
            assert!(c[key].is_string(), "{name}: candidate {key}");
        }
        for key in ["length_m", "exposure", "cost"] {
            assert!(c[key].as_f64().is_some(), "{name}: candidate {key}");
        }
        let w = pt(&c["tot_window_s"]);
        assert!(w.0 <= w.1, "{name}: window {w:?}");
    }
    if json["status"] == "ok" {
        let found = plan_violations(s, json);
        assert!(found.is_empty(), "{name}: {found:#?}");
    }
}

fn plan_value(s: &Scenario, method: Method) -> (bool, String, Value) {
    let p = plan(s, method);
    let text = coplan::report::plan_json(s, &p);
    (
        p.ok(),
        p.status(),
        serde_json::from_str(&text).expect("plan.json parses"),
    )
}

#[test]
fn every_problem_with_every_method_is_ok_or_says_why() {
    for path in all_problems() {
        let s = Scenario::load(&path).unwrap();
        for method in [Method::Field, Method::Voronoi, Method::Both] {
            let (ok, status, json) = plan_value(&s, method);
            if s.name() == "walled" {
                // The generators fail (no path for U1), so the assignment does not run.
                assert!(!ok, "walled must not plan");
                assert!(status.contains("no path for U1→T1"), "{status}");
                let stages = json["stages"].as_array().unwrap();
                assert!(stages.iter().all(|st| st["ok"] == false), "{stages:?}");
                assert!(
                    !stages.iter().any(|st| st["name"] == "assign"),
                    "{stages:?}"
                );
            } else {
                assert!(ok, "{} {}: {status}", s.name(), method.as_str());
            }
            check_plan_json(&s, &json);
        }
    }
}

/// Every file of two report folders, identical apart from the wall times.
fn assert_same_reports(a: &Path, b: &Path) {
    let mut names: Vec<String> = std::fs::read_dir(a)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert!(names.len() >= 6, "{names:?}");
    for n in names {
        let (x, y) = (
            std::fs::read_to_string(a.join(&n)).unwrap(),
            std::fs::read_to_string(b.join(&n)).unwrap(),
        );
        let (x, y) = (mask_timings(&n, &x), mask_timings(&n, &y));
        assert!(x == y, "{n} differs between runs");
    }
}

/// The file with its wall times blanked: `timings_ms` and every `wall_ms` / `slowest_ms` of
/// JSON files, the last column of the Markdown tables headed "… time (ms)".
fn mask_timings(name: &str, text: &str) -> String {
    if name.ends_with(".json") {
        let mut v: Value = serde_json::from_str(text).unwrap();
        crate::support::without_wall_times(&mut v);
        return v.to_string();
    }
    if !name.ends_with(".md") {
        return text.to_string();
    }
    let mut timed = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.contains("time (ms) |") {
            timed = true;
        } else if !line.starts_with('|') {
            timed = false;
        }
        let row = line.trim_end_matches('|');
        match row.rfind('|') {
            Some(cut) if timed => out.push(format!("{}| masked |", &row[..cut])),
            _ => out.push(line.to_string()),
        }
    }
    out.join("\n")
}

#[test]
fn plan_twice_gives_identical_files_apart_from_timings() {
    let (a, b) = (tempdir(), tempdir());
    for dir in [&a, &b] {
        coplan()
            .args(["plan", "--method", "both", "-o"])
            .arg(dir)
            .assert()
            .success();
    }
    assert_same_reports(&report_of(&a, None), &report_of(&b, None));
}

const FRESH: &str = r#"
name = "fresh"
[area]
min_m = [0.0, 0.0]
max_m = [20000.0, 16000.0]

[[vehicle]]
id = "A"
start_m = [1000.0, 1000.0]
speed_mps = { min = 45.0, max = 75.0 }
min_turn_radius_m = 350.0
sensor_range_m = 1500.0

[[vehicle]]
id = "B"
start_m = [1500.0, 14000.0]
start_s = 20.0
speed_mps = { min = 50.0, max = 70.0 }
min_turn_radius_m = 350.0
sensor_range_m = 1500.0

[[vehicle]]
id = "C"
start_m = [9000.0, 1000.0]
speed_mps = { min = 40.0, max = 60.0 }
min_turn_radius_m = 350.0
sensor_range_m = 1500.0

[[target]]
id = "X"
position_m = [17000.0, 9000.0]
detection_radius_m = 2500.0
team_min = 3

[[threat]]
id = "S1"
center_m = [7000.0, 6000.0]
critical_radius_m = 1300.0
danger_radius_m = 2600.0

[[threat]]
id = "S2"
center_m = [12000.0, 11000.0]
critical_radius_m = 1000.0
danger_radius_m = 2000.0

[[threat]]
id = "S3"
center_m = [12500.0, 4000.0]
critical_radius_m = 900.0
danger_radius_m = 1800.0

[[obstacle]]
id = "ridge"
polygon_m = [[4000.0, 9000.0], [6500.0, 9500.0], [6000.0, 11500.0], [3800.0, 10800.0]]

[planner]
method = "both"
"#;

#[test]
fn the_binary_plans_a_scenario_written_here_and_the_json_holds() {
    let dir = tempdir();
    let file = dir.join("fresh.toml");
    std::fs::write(&file, FRESH).unwrap();
    let json_file = dir.join("plan-copy.json");
    let out = coplan()
        .arg("plan")
        .arg(&file)
        .arg("-o")
        .arg(dir.join("out"))
        .arg("--json")
        .arg(&json_file)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("TOT*"), "{stdout}");
    let report = report_of(&dir.join("out"), Some(&file));
    for f in [
        "plan.json",
        "summary.md",
        "map.svg",
        "field.svg",
        "roadmap.svg",
        "tot.svg",
        "candidates.csv",
    ] {
        assert!(report.join(f).is_file(), "missing {f}");
    }
    let text = std::fs::read_to_string(report.join("plan.json")).unwrap();
    assert_eq!(text, std::fs::read_to_string(&json_file).unwrap());
    let json: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(json["status"], "ok");
    let s = Scenario::from_str_as(FRESH, coplan::scenario::Format::Toml, "fresh").unwrap();
    check_plan_json(&s, &json);
    assert_eq!(json["teams"][0]["members"].as_array().unwrap().len(), 3);
    // The CSV has one row per candidate of the JSON.
    let csv = std::fs::read_to_string(report.join("candidates.csv")).unwrap();
    assert_eq!(
        csv.lines().count() - 1,
        json["candidates"].as_array().unwrap().len()
    );
    for f in ["map.svg", "tot.svg"] {
        let svg = std::fs::read_to_string(report.join(f)).unwrap();
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}

#[test]
fn walled_target_exits_2_with_the_reason() {
    let dir = tempdir();
    let out = coplan()
        .args(["plan", "problems/walled.toml", "--method", "voronoi", "-o"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("roadmap: no path for U1→T1"), "{err}");
    let json: Value = serde_json::from_str(
        &std::fs::read_to_string(report_of(&dir, Some(&problem("walled.toml"))).join("plan.json"))
            .unwrap(),
    )
    .unwrap();
    assert!(
        json["status"]
            .as_str()
            .unwrap()
            .starts_with("roadmap: no path for U1→T1")
    );
}

#[test]
fn compare_writes_both_methods_side_by_side() {
    let dir = tempdir();
    coplan()
        .args(["compare", "problems/corridor.toml", "-o"])
        .arg(&dir)
        .assert()
        .success();
    let report = report_of(&dir, Some(&problem("corridor.toml")));
    let json: Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("compare.json")).unwrap())
            .unwrap();
    let methods: Vec<&str> = json["methods"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["method"].as_str().unwrap())
        .collect();
    assert_eq!(methods, ["field", "voronoi"]);
    for m in json["methods"].as_array().unwrap() {
        let total: f64 = m["vehicles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v["length_m"].as_f64().unwrap())
            .sum();
        assert!((total - m["metrics"]["total_length_m"].as_f64().unwrap()).abs() < 1e-6);
        // Each member's cost is on the scale compare.json states: its pair's min–max over
        // both methods' candidates, so within [0, 1] and recomputable from it.
        let lambda = json["lambda"].as_f64().unwrap();
        for v in m["vehicles"].as_array().unwrap() {
            let pair = json["cost_scale"]["pairs"]
                .as_array()
                .unwrap()
                .iter()
                .find(|p| p["vehicle"] == v["vehicle"] && p["target"] == v["target"])
                .expect("every member's pair is on the shared scale");
            let hat = |x: f64, lo: &str, hi: &str| {
                let (lo, hi) = (pair[lo].as_f64().unwrap(), pair[hi].as_f64().unwrap());
                if hi > lo { (x - lo) / (hi - lo) } else { 0.0 }
            };
            let l = v["candidate_length_m"].as_f64().unwrap();
            let e = v["candidate_exposure"].as_f64().unwrap();
            let cost = v["cost_shared"].as_f64().unwrap();
            assert!((-1e-9..=1.0 + 1e-9).contains(&cost), "{cost}");
            let expected = lambda * hat(l, "length_min_m", "length_max_m")
                + (1.0 - lambda) * hat(e, "exposure_min", "exposure_max");
            assert!((cost - expected).abs() < 1e-12, "{cost} vs {expected}");
        }
        let tot = m["teams"][0]["tot_s"].as_f64().unwrap();
        assert!(m["teams"][0]["earliest_tot_s"].as_f64().unwrap() <= tot + 1e-9);
        // Smoothness of the paths to their entry points: made flyable before the
        // assignment, so no fillet radius below the smallest R_min.
        let s = Scenario::load(&problem("corridor.toml")).unwrap();
        let r_min = s
            .vehicles()
            .iter()
            .map(|v| v.min_turn_radius_m)
            .fold(f64::INFINITY, f64::min);
        assert!(m["total_turning_deg"].as_f64().unwrap() >= 0.0);
        assert!(m["max_curvature_per_km"].as_f64().unwrap() >= 0.0);
        if let Some(r) = m["min_flyable_radius_m"].as_f64() {
            assert!(r >= r_min - 1e-6, "{r} < {r_min}");
        }
    }
    let md = std::fs::read_to_string(report.join("compare.md")).unwrap();
    assert!(md.contains("## Smoothness\n"), "{md}");
    assert!(
        md.contains("| field |") && md.contains("| voronoi |"),
        "{md}"
    );
    let svg = std::fs::read_to_string(report.join("compare.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    for id in ["windows-field", "windows-voronoi"] {
        assert!(
            doc.descendants().any(|n| n.attribute("id") == Some(id)),
            "{id}"
        );
    }
}

#[test]
fn the_binary_exits_0_on_every_problem_but_the_walled_one() {
    let dir = tempdir();
    for path in all_problems() {
        let out = coplan()
            .args(["plan", "--method", "voronoi", "-o"])
            .arg(&dir)
            .arg(&path)
            .output()
            .unwrap();
        let walled = path.ends_with("walled.toml");
        assert_eq!(
            out.status.code(),
            Some(if walled { 2 } else { 0 }),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn each_vehicle_has_one_colour_in_every_figure_of_a_report() {
    // The first stroke after each vehicle's own element: its flown path in map.svg, its
    // coordination function in tot.svg, its best roadmap path in roadmap.svg, its track in
    // sim.svg. One colour per vehicle across the four, and a different one per vehicle.
    // two_targets.toml: the second team's members are not the first vehicles, so a colour
    // by position in the team would differ from the colour by vehicle.
    for s in [
        Scenario::paper().unwrap(),
        Scenario::load(&problem("two_targets.toml")).unwrap(),
    ] {
        colours_agree_across_figures(&s);
    }
}

fn colours_agree_across_figures(s: &Scenario) {
    let p = plan(s, Method::Both);
    assert!(p.ok(), "{}", p.status());
    let sim = coplan::sim::simulate(s, &p);
    let mut files = coplan::report::plan_files(s, &p);
    files.extend(coplan::report::sim_files(s, &sim));
    let svg = |name: &str| &files.iter().find(|f| f.0 == name).unwrap().1;
    let stroke_after = |text: &str, marker: &str| -> String {
        let at = text
            .find(marker)
            .unwrap_or_else(|| panic!("{marker} missing"));
        let rest = &text[at..];
        let s = rest.find("stroke=\"").expect("a stroke") + 8;
        rest[s..s + rest[s..].find('"').unwrap()].to_string()
    };
    let mut seen = std::collections::BTreeSet::new();
    for m in p.teams.iter().flat_map(|t| &t.members) {
        let id = &s.vehicles()[m.vehicle].id;
        let colours = [
            stroke_after(svg("map.svg"), &format!("<g id=\"plan-{id}\"")),
            stroke_after(svg("tot.svg"), &format!("<title>φ of {id}</title>")),
            stroke_after(svg("roadmap.svg"), &format!("<g id=\"candidate-{id}-")),
            stroke_after(svg("sim.svg"), &format!("<g id=\"flown-{id}\"")),
        ];
        assert!(
            colours.iter().all(|c| *c == colours[0]),
            "{id}: {colours:?}"
        );
        assert!(
            seen.insert(colours[0].clone()),
            "{id} shares {}",
            colours[0]
        );
    }
}

#[test]
fn compare_figure_names_its_vehicle_rows_and_keeps_tot_labels_apart() {
    // Vehicle ids on the y axis (not −0.5…4.5), and two teams' TOT* labels on two text rows.
    let dir = tempdir();
    coplan()
        .args(["compare", "problems/two_targets.toml", "-o"])
        .arg(&dir)
        .assert()
        .success();
    let report = report_of(&dir, Some(&problem("two_targets.toml")));
    let svg = std::fs::read_to_string(report.join("compare.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let texts: Vec<(String, String)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            (
                n.text().unwrap_or("").to_string(),
                n.attribute("y").unwrap_or("").to_string(),
            )
        })
        .collect();
    let s = Scenario::load(&problem("two_targets.toml")).unwrap();
    for v in s.vehicles() {
        assert!(
            texts.iter().any(|(t, _)| *t == v.id.0),
            "no axis label {}",
            v.id
        );
    }
    assert!(
        !texts.iter().any(|(t, _)| t == "-0.5" || t == "0.5"),
        "{texts:?}"
    );
    let tot_rows: std::collections::BTreeSet<&str> = texts
        .iter()
        .filter(|(t, _)| t.starts_with("TOT* "))
        .map(|(_, y)| y.as_str())
        .collect();
    assert!(tot_rows.len() >= 2, "TOT* labels on one row: {texts:?}");
}

#[test]
fn every_figure_of_a_failed_plan_says_so_in_words_and_an_ok_plan_has_no_notice() {
    let notices = |s: &Scenario| -> Vec<(&'static str, String)> {
        let p = plan(s, Method::Both);
        let mut files = coplan::report::plan_files(s, &p);
        let plans = [p.clone()];
        files.push(("compare.svg", coplan::report::compare_svg(s, &plans)));
        files
            .into_iter()
            .filter(|(name, _)| name.ends_with(".svg"))
            .map(|(name, text)| {
                let doc = roxmltree::Document::parse(&text).unwrap();
                let words: Vec<String> = doc
                    .descendants()
                    .filter(|n| n.attribute("class") == Some("notice"))
                    .filter_map(|n| n.text().map(str::to_string))
                    .collect();
                (name, words.join(" | "))
            })
            .collect()
    };
    let walled = Scenario::load(&problem("walled.toml")).unwrap();
    for (name, words) in notices(&walled) {
        assert!(!words.is_empty(), "{name} of walled.toml says nothing");
        assert!(words.contains("no "), "{name}: {words}");
    }
    for (name, words) in notices(&Scenario::paper().unwrap()) {
        assert!(words.is_empty(), "{name} of an OK plan: {words}");
    }
}

#[test]
fn a_clearance_keeps_every_path_that_far_from_threats_and_obstacles_and_is_reported() {
    // Without it, the obstacle's paths pass 110 m from the ridge and the paper's Voronoi plan
    // 42 m from a critical area; with 300 m every member keeps 300 m (the twin measures it
    // with its own geometry) and plan.json reports each member's clearance.
    for name in ["obstacle.toml", "paper.toml"] {
        let s = Scenario::load(&problem(name)).unwrap();
        let mut file = s.file().clone();
        file.planner.clearance_m = 300.0;
        let wide = Scenario::new(file, "clearance").unwrap();
        for method in [Method::Field, Method::Voronoi] {
            let clearances = |s: &Scenario| {
                let p = plan(s, method);
                assert!(p.ok(), "{name} {method:?}: {}", p.status());
                let json: Value = serde_json::from_str(&coplan::report::plan_json(s, &p)).unwrap();
                assert_eq!(plan_violations(s, &json), Vec::<String>::new());
                json["teams"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .flat_map(|t| t["members"].as_array().unwrap().clone())
                    .map(|m| m["clearance_m"].as_f64().unwrap())
                    .fold(f64::INFINITY, f64::min)
            };
            let (before, after) = (clearances(&s), clearances(&wide));
            assert!(after >= 300.0 - 1e-6, "{name} {method:?}: {after}");
            if name == "obstacle.toml" || method == Method::Voronoi {
                assert!(before < 300.0, "{name} {method:?}: {before}");
            }
        }
    }
}

#[test]
fn a_start_nearer_than_the_clearance_is_refused_with_the_distance_and_the_fix() {
    let s = Scenario::load(&problem("paper.toml")).unwrap();
    let mut file = s.file().clone();
    let threat = file.threats.iter().find(|t| t.known).unwrap().clone();
    let start = threat.center_m + coplan::geom::Point::new(threat.critical_radius_m + 150.0, 0.0);
    file.vehicles[0].start_m = start;
    file.planner.clearance_m = 200.0;
    let err = Scenario::new(file.clone(), "near").unwrap_err().to_string();
    assert!(
        err.contains("start_m")
            && err.contains(&format!(
                "150 m from the critical area of threat {}",
                threat.id
            ))
            && err.contains("clearance_m = 200")
            && err.contains("lower [planner] clearance_m"),
        "{err}"
    );
    file.planner.clearance_m = 100.0;
    assert!(Scenario::new(file, "near").is_ok());
}

#[test]
fn coplan_report_redraws_every_file_of_a_saved_plan_or_flight_byte_for_byte() {
    let runs: [(&[&str], &str); 5] = [
        (&["plan", "--method", "both"], "plan.json"),
        (
            &["plan", "problems/two_targets.toml", "--method", "both"],
            "plan.json",
        ),
        (
            &[
                "plan",
                "problems/obstacle.toml",
                "--method",
                "voronoi",
                "--refine",
            ],
            "plan.json",
        ),
        // A plan that is not OK is re-drawn as it was, failure and all.
        (
            &["plan", "--method", "voronoi", "--force-failure", "bnb"],
            "plan.json",
        ),
        // A flight: the pop-up, the replanning and the arrivals.
        (&["simulate", "--method", "voronoi"], "sim.json"),
    ];
    for (args, saved) in runs {
        let (planned, redrawn) = (tempdir(), tempdir());
        coplan()
            .args(args)
            .arg("-o")
            .arg(&planned)
            .output()
            .unwrap();
        let folders: Vec<_> = std::fs::read_dir(&planned)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        let [folder] = folders.as_slice() else {
            panic!("{args:?}: one report folder expected, got {folders:?}");
        };
        coplan()
            .arg("report")
            .arg(folder.join(saved))
            .arg("-o")
            .arg(&redrawn)
            .assert()
            .success();
        let mut names: Vec<String> = std::fs::read_dir(folder)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        let markdown = if saved == "plan.json" {
            "summary.md"
        } else {
            "sim.md"
        };
        assert!(names.contains(&markdown.to_string()), "{args:?}: {names:?}");
        for name in &names {
            let a = std::fs::read(folder.join(name)).unwrap();
            let b = std::fs::read(redrawn.join(name))
                .unwrap_or_else(|_| panic!("{args:?}: {name} not re-drawn"));
            assert!(a == b, "{args:?}: {name} differs after coplan report");
        }
        let extra = std::fs::read_dir(&redrawn).unwrap().count();
        assert_eq!(extra, names.len(), "{args:?}: the same files and no more");
    }
}

#[test]
fn coplan_report_names_what_is_wrong_with_a_file_it_cannot_read() {
    let dir = tempdir();
    let old = dir.join("plan.json");
    std::fs::write(
        &old,
        r#"{"scenario": "paper", "method": "field", "status": "ok"}"#,
    )
    .unwrap();
    let out = coplan().arg("report").arg(&old).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("no `archive` key"), "{stderr}");
    std::fs::write(&old, "not json").unwrap();
    let out = coplan().arg("report").arg(&old).output().unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a plan.json"));
}
