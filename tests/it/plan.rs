//! The whole plan: every problem file with every method, plan.json against the contract with
//! invariants checked from the JSON alone (own geometry, not the library's), byte-identical
//! reruns, and the binary on a scenario written here.

use crate::cli::{coplan, tempdir};
use crate::support::all_problems;
use coplan::Scenario;
use coplan::plan::plan;
use coplan::scenario::Method;
use serde_json::Value;
use std::path::Path;

type P = (f64, f64);

fn pt(v: &Value) -> P {
    let a = v.as_array().expect("a point is [x, y]");
    assert_eq!(a.len(), 2, "a point is [x, y]");
    (a[0].as_f64().unwrap(), a[1].as_f64().unwrap())
}

fn dist(a: P, b: P) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Distance from c to segment a–b.
fn seg_dist(c: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((c.0 - a.0) * dx + (c.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    };
    dist(c, (a.0 + t * dx, a.1 + t * dy))
}

fn orient(a: P, b: P, c: P) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Proper crossing of segments a–b and c–d.
fn crosses(a: P, b: P, c: P, d: P) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    o1 * o2 < 0.0 && o3 * o4 < 0.0
}

/// Even-odd point in polygon.
fn inside(p: P, poly: &[P]) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) / (b.1 - a.1) * (b.0 - a.0) {
            inside = !inside;
        }
    }
    inside
}

/// Arc length from the start to the first point inside the circle (c, r).
fn length_to_circle(path: &[P], c: P, r: f64) -> Option<f64> {
    let mut flown = 0.0;
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = dist(a, b);
        if dist(a, c) <= r + 1e-6 {
            return Some(flown);
        }
        if seg_dist(c, a, b) <= r + 1e-6 {
            // Bisect the first parameter inside.
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..80 {
                let m = 0.5 * (lo + hi);
                let q = (a.0 + m * (b.0 - a.0), a.1 + m * (b.1 - a.1));
                if seg_dist(c, a, q) <= r + 1e-6 {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            return Some(flown + hi * len);
        }
        flown += len;
    }
    None
}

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
    let ok = json["status"] == "ok";
    if !ok {
        return;
    }
    let vehicle = |id: &str| s.vehicles().iter().find(|v| v.id.0 == id).unwrap();
    for team in json["teams"].as_array().unwrap() {
        let target = s
            .targets()
            .iter()
            .find(|t| t.id.0 == team["target"].as_str().unwrap())
            .unwrap();
        let tot = team["tot_s"].as_f64().expect("tot_s");
        let members = team["members"].as_array().unwrap();
        assert!(members.len() as u32 >= target.team_min, "{name}: team size");
        for m in members {
            let v = vehicle(m["vehicle"].as_str().unwrap());
            let who = format!("{name} {}", v.id);
            let path: Vec<P> = m["path_m"].as_array().unwrap().iter().map(pt).collect();
            let start = (v.start_m.x, v.start_m.y);
            let goal = (target.position_m.x, target.position_m.y);
            assert!(dist(path[0], start) < 1e-9, "{who}: starts at its vehicle");
            assert!(
                dist(*path.last().unwrap(), goal) < 1e-9,
                "{who}: ends at its target"
            );
            let length: f64 = path.windows(2).map(|w| dist(w[0], w[1])).sum();
            assert!((length - m["length_m"].as_f64().unwrap()).abs() < 1e-6 * length);
            for w in path.windows(2) {
                for t in s.known_threats() {
                    let c = (t.center_m.x, t.center_m.y);
                    assert!(
                        seg_dist(c, w[0], w[1]) >= t.critical_radius_m * (1.0 - 1e-9),
                        "{who}: enters the critical area of {}",
                        t.id
                    );
                }
                for o in s.obstacles() {
                    let poly: Vec<P> = o.polygon.vertices().iter().map(|p| (p.x, p.y)).collect();
                    assert!(!inside(w[0], &poly), "{who}: inside obstacle {}", o.id);
                    for k in 0..poly.len() {
                        let (c, d) = (poly[k], poly[(k + 1) % poly.len()]);
                        assert!(
                            !crosses(w[0], w[1], c, d),
                            "{who}: crosses obstacle {}",
                            o.id
                        );
                    }
                }
            }
            let speed = m["speed_mps"].as_f64().unwrap();
            assert!(
                speed >= v.speed_mps.min * (1.0 - 1e-9) && speed <= v.speed_mps.max * (1.0 + 1e-9),
                "{who}: speed {speed}"
            );
            let arrival = m["arrival_s"].as_f64().unwrap();
            assert!(
                (arrival - tot).abs() <= 0.5,
                "{who}: arrival {arrival} vs TOT* {tot}"
            );
            // Arrival recomputed from the path and the speed alone.
            let to_entry = length_to_circle(&path, goal, target.detection_radius_m).unwrap();
            let flown = v.start_s + to_entry / speed;
            assert!(
                (flown - tot).abs() <= 0.5,
                "{who}: flown arrival {flown} vs {tot}"
            );
            let entry = pt(&m["entry_m"]);
            assert!(
                (dist(entry, goal) - target.detection_radius_m).abs() < 1e-3,
                "{who}: entry"
            );
        }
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
                assert!(!ok, "walled must not plan");
                assert!(status.contains("infeasible"), "{status}");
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

/// The file with its wall times blanked: the `timings_ms` object of JSON files, the last
/// column of the Markdown tables headed "… time (ms)".
fn mask_timings(name: &str, text: &str) -> String {
    if name.ends_with(".json") {
        let mut v: Value = serde_json::from_str(text).unwrap();
        v["timings_ms"] = Value::Null;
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
    assert_same_reports(&a.join("paper"), &b.join("paper"));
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
    let report = dir.join("out").join("fresh");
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
    assert!(String::from_utf8_lossy(&out.stderr).contains("infeasible"));
    let json: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("walled/plan.json")).unwrap())
            .unwrap();
    assert!(
        json["status"]
            .as_str()
            .unwrap()
            .starts_with("assign: infeasible")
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
    let report = dir.join("corridor");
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
        assert!((total - m["total_length_m"].as_f64().unwrap()).abs() < 1e-6);
        let tot = m["teams"][0]["tot_s"].as_f64().unwrap();
        assert!(m["teams"][0]["earliest_tot_s"].as_f64().unwrap() <= tot + 1e-9);
    }
    let md = std::fs::read_to_string(report.join("compare.md")).unwrap();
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
