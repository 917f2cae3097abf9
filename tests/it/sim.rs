//! The simulation: the tracking law against its closed form, the paper's pop-up with both
//! methods, the danger check, chain of masses against the scanning route, drop-outs, a
//! property test over random scenarios, determinism and the binary's files.

use crate::cli::{coplan, tempdir};
use crate::support::{report_of, xorshift};
use coplan::Scenario;
use coplan::geom::{Circle, KeepOut, Point, Polyline, point_segment_distance};
use coplan::plan::plan;
use coplan::scenario::{Format, Method, PopupModel, ScenarioFile, VehicleIx};
use coplan::sim::replan::scanning_route;
use coplan::sim::track::{Pose, Reference, errors, step, turn_rate};
use coplan::sim::{EventKind, Simulation, simulate};

#[test]
fn the_path_following_law_decays_like_its_closed_form() {
    let reference = Reference::new(
        &Polyline::new(vec![Point::new(0.0, 0.0), Point::new(50_000.0, 0.0)]),
        400.0,
    );
    let (v, l, e0, h) = (50.0, 150.0, 1.0, 0.005);
    let mut pose = Pose {
        at: Point::new(0.0, e0),
        heading: 0.0,
    };
    let mut k = 0;
    let mut t = 0.0;
    for check in [1.0, 2.0, 5.0, 10.0] {
        while t < check - 1e-9 {
            k = reference.progress(pose.at, k, 40);
            let w = turn_rate(pose, v, &reference, k, l, 400.0);
            pose = step(pose, v, w, h);
            t += h;
        }
        let want = e0 * (1.0 + v * t / l) * (-v * t / l).exp();
        let (e, _, _) = errors(pose, &reference, k);
        assert!(
            (e - want).abs() < 2e-3 * e0,
            "t = {t}: e = {e}, closed form {want}"
        );
    }
}

#[test]
fn a_departure_turn_at_the_minimum_radius_is_flown_on_its_path() {
    // A vehicle leaving east is to turn back west at exactly its minimum radius (the
    // departure turn `depart` builds: 10° chords whose corners need exactly R_min). Flown
    // from its heading, the track stays within a few metres of the turn (2 m). Without the
    // heading the reference starts with a straight half chord 5° off it, the law turns at
    // under half its rate there and never catches up: 22 m outwards [cluttered-3708: 4 m
    // into a critical area the path cleared by 21 m]. (Before the law read the curvature
    // of the segment the vehicle is on, 29 m even with the heading.)
    let r_min = 400.0;
    let far = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(-20_000.0, 1_000.0)]);
    let path = coplan::geom::depart(&far, 0.0, r_min, |_| true);
    assert!(
        coplan::geom::flyable_radius_leaving(&path, Some(Point::new(1.0, 0.0)))
            >= r_min * (1.0 - 1e-6)
    );
    let pose = Pose {
        at: path.points[0],
        heading: 0.0,
    };
    let drift = |heading: Option<f64>| {
        let reference = Reference::clear_of(&path, r_min, &KeepOut::default(), heading);
        let track =
            coplan::sim::track::dry_run(pose, &reference, 150.0, r_min, 3.5 * r_min, 1.0, |_| {
                false
            });
        track
            .iter()
            .map(|&p| path.distance_to(p))
            .fold(0.0_f64, f64::max)
    };
    let (led, unled) = (drift(Some(0.0)), drift(None));
    assert!(led < 5.0, "led into the turn: {led:.1} m off the path");
    assert!(
        unled > 15.0,
        "the test sees the drift it guards against: {unled:.1} m"
    );
}

#[test]
fn exact_unicycle_step_stays_on_its_circle() {
    let mut pose = Pose {
        at: Point::new(0.0, 0.0),
        heading: 0.0,
    };
    // v = 50, ω = 0.125: radius 400 around (0, 400).
    for _ in 0..1000 {
        pose = step(pose, 50.0, 0.125, 0.05);
        assert!((pose.at.distance(Point::new(0.0, 400.0)) - 400.0).abs() < 1e-9);
    }
}

fn paper() -> Scenario {
    Scenario::load(&crate::support::problem("paper.toml")).unwrap()
}

/// No sample chord of any track enters any critical area (pop-ups included), checked with
/// the threats' own numbers; 1 m for the arc between samples.
fn assert_no_breach(s: &Scenario, sim: &Simulation) {
    for f in &sim.flights {
        for w in f.xy_m.windows(2) {
            for t in s.threats() {
                let d = point_segment_distance(t.center_m, w[0], w[1]);
                assert!(
                    d >= t.critical_radius_m - 1.0,
                    "{} {}: {} m inside the critical area of {}",
                    s.name(),
                    s.vehicles()[f.vehicle].id,
                    t.critical_radius_m - d,
                    t.id
                );
            }
        }
    }
    assert!(
        sim.min_clearance_m.iter().all(|&c| c >= 0.0),
        "{:?}",
        sim.min_clearance_m
    );
}

/// Every flown track turns no tighter than its vehicle's minimum radius: the circle through
/// each three consecutive samples (Menger curvature 4·area / product of the sides, computed
/// here from the samples alone) has a radius ≥ R_min, within 1 % for the sampling. And the
/// cross-track distance the simulation reports is that of the samples from the plan.
fn assert_flown_within_turn_radius(s: &Scenario, sim: &Simulation) {
    assert_eq!(crate::twin::sharp_flown_turns(s, sim), Vec::<String>::new());
    for f in &sim.flights {
        let ct = f.cross_track();
        assert!(ct.rms_m() <= ct.max_m && ct.max_m.is_finite());
        if f.initial_path == f.path && ct.samples > 0 {
            // Not replanned: every sample followed the initial plan. The simulation measures
            // the samples taken while flying (all but an arrival's last one).
            let distances: Vec<f64> = f
                .xy_m
                .iter()
                .map(|&p| {
                    f.path
                        .points
                        .windows(2)
                        .map(|w| point_segment_distance(p, w[0], w[1]))
                        .fold(f64::INFINITY, f64::min)
                })
                .collect();
            let worst = |d: &[f64]| d.iter().copied().fold(0.0, f64::max);
            assert!(ct.max_m <= worst(&distances), "{:?}", ct);
            assert!(
                ct.max_m >= worst(&distances[..distances.len() - 1]),
                "{ct:?}"
            );
        }
    }
}

fn assert_simultaneous(s: &Scenario, sim: &Simulation) {
    for t in &sim.teams {
        let arrivals: Vec<f64> = t
            .members
            .iter()
            .filter_map(|&m| sim.flights[m].arrival_s)
            .collect();
        assert_eq!(
            arrivals.len(),
            t.members.len(),
            "{}: everyone arrives",
            s.name()
        );
        let lo = arrivals.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = arrivals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(hi - lo <= 1.0, "{}: arrivals {arrivals:?}", s.name());
        assert!(
            (lo - t.tot_s).abs() <= 1.0,
            "{}: TOT* {} vs {arrivals:?}",
            s.name(),
            t.tot_s
        );
    }
}

#[test]
fn the_paper_popup_is_detected_and_replanned_around_with_both_methods() {
    let s = paper();
    for method in [Method::Field, Method::Voronoi] {
        let p = plan(&s, method);
        let sim = simulate(&s, &p);
        assert!(sim.status.is_ok(), "{}: {}", sim.status, method.as_str());
        let detected = sim
            .events
            .iter()
            .find_map(|e| match e.kind {
                EventKind::PopupDetected { range_m, .. } => Some(range_m),
                _ => None,
            })
            .expect("the pop-up is detected");
        assert!(detected <= 1500.0 && detected > 1400.0, "{detected}");
        // §IV.B: only U1's path enters the danger area, yet every member gets a new
        // candidate set and TOT* is matched again (the team's final TOT* is the event's).
        let (vehicles, tot_s) = sim
            .events
            .iter()
            .find_map(|e| match &e.kind {
                EventKind::Replanned {
                    vehicles, tot_s, ..
                } => Some((vehicles, tot_s)),
                _ => None,
            })
            .expect("replanning runs");
        assert_eq!(vehicles.len(), 3, "{}: {vehicles:?}", method.as_str());
        assert_eq!(tot_s[0].1, sim.teams[0].tot_s);
        let planned = p.teams[0].tot_s.unwrap();
        assert!(
            tot_s[0].1 != planned,
            "{}: TOT* stayed {planned}",
            method.as_str()
        );
        assert_eq!(
            crate::twin::team_replan_gaps(&s, &sim).0,
            Vec::<String>::new()
        );
        assert_no_breach(&s, &sim);
        assert_simultaneous(&s, &sim);
        assert_flown_within_turn_radius(&s, &sim);
        // The replanned path keeps out of the pop-up's danger area from detection on.
        let popup = s.threats().iter().find(|t| !t.known).unwrap();
        for f in &sim.flights {
            let clear = f
                .xy_m
                .iter()
                .all(|p| p.distance(popup.center_m) >= popup.danger_radius_m - 50.0);
            assert!(
                clear,
                "{} flies into the danger area",
                s.vehicles()[f.vehicle].id
            );
        }
    }
}

fn with_popup_at(s: &Scenario, at: Point) -> Scenario {
    let mut file: ScenarioFile = s.file().clone();
    let popup = file.threats.iter_mut().find(|t| !t.known).unwrap();
    popup.center_m = at;
    Scenario::new(file, "moved").unwrap()
}

#[test]
fn a_popup_beside_every_path_is_detected_but_causes_no_replanning() {
    let s = paper();
    let p = plan(&s, Method::Voronoi);
    let paths: Vec<Polyline> = p.teams[0].members.iter().map(|m| m.path.clone()).collect();
    let popup = s.threats().iter().find(|t| !t.known).unwrap().clone();
    let keep_out = s.known_keep_out();
    // 1350 m beside U1's path: inside the 1500 m sensor range, outside the 1200 m danger ring.
    let u1 = &paths[0];
    let spot = (1..200)
        .map(|k| u1.length() * f64::from(k) / 200.0)
        .flat_map(|s_m| {
            let (a, b) = (u1.point_at(s_m), u1.point_at(s_m + 1.0));
            let n = Point::new(-(b - a).y, (b - a).x) * (1.0 / a.distance(b));
            [a + n * 1350.0, a - n * 1350.0]
        })
        .find(|c| {
            paths.iter().all(|p| {
                p.segments()
                    .all(|(a, b)| point_segment_distance(*c, a, b) >= popup.danger_radius_m + 100.0)
            }) && keep_out
                .circles()
                .iter()
                .all(|k| k.center.distance(*c) > k.radius + popup.critical_radius_m)
                && c.distance(s.targets()[0].position_m)
                    > s.targets()[0].detection_radius_m + 1600.0
        })
        .expect("a spot beside the path");
    let moved = with_popup_at(&s, spot);
    let sim = simulate(&moved, &plan(&moved, Method::Voronoi));
    let kinds: Vec<&str> = sim.events.iter().map(|e| e.kind.name()).collect();
    assert!(kinds.contains(&"popup_detected"), "{kinds:?}");
    assert!(kinds.contains(&"no_replan_needed"), "{kinds:?}");
    assert!(!kinds.contains(&"replanned"), "{kinds:?}");
    assert!(sim.status.is_ok(), "{}", sim.status);
}

#[test]
fn chain_of_masses_is_never_longer_than_the_scanning_route_and_clears_the_danger_area() {
    let mut next = xorshift(0xc4a1_0001);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut both = 0;
    for case in 0..60 {
        let s = crate::support::threat_ahead(&mut unit, false);
        let popup = s.threats()[0].clone();
        let keep_out = KeepOut::new(vec![popup.critical_circle()], Vec::new());
        let rest = crate::support::rest_ahead();
        let pose = Pose {
            at: Point::new(4000.0, 0.0),
            heading: 0.0,
        };
        let chain = crate::support::chain_ahead(&popup, &keep_out);
        let scan = scanning_route(pose, &rest, &popup, &keep_out, 300.0);
        if let Some(c) = &chain {
            assert!(
                c.clearance(&Circle::new(popup.center_m, popup.danger_radius_m)) >= -1e-6,
                "case {case}: the chain stays in the danger area"
            );
            assert!(keep_out.path_is_clear(c));
        }
        if let (Some(c), Some(sc)) = (&chain, &scan) {
            both += 1;
            assert!(
                c.length() <= sc.length() + 1e-6,
                "case {case}: chain {} vs scanning {}",
                c.length(),
                sc.length()
            );
        }
    }
    assert!(both >= 40, "only {both} of 60 cases had both routes");
}

fn dropout_case(team_min: u32) -> Scenario {
    let mut file = paper().file().clone();
    file.targets[0].team_min = team_min;
    file.sim.dropout = vec![coplan::scenario::Dropout {
        vehicle: "U3".into(),
        at_s: 100.0,
    }];
    Scenario::new(file, "dropout").unwrap()
}

#[test]
fn a_dropout_retimes_the_rest_or_sends_them_home_with_a_status() {
    let s = dropout_case(2);
    let sim = simulate(&s, &plan(&s, Method::Voronoi));
    assert!(sim.events.iter().any(|e| matches!(
        e.kind,
        EventKind::DroppedOut {
            vehicle: VehicleIx(2)
        }
    )));
    // Two members are enough: the rest (reassigned with the vehicle left at its start when
    // the plan did not need it) still arrive together.
    assert!(sim.status.is_ok(), "{}: {:?}", sim.status, sim.events);
    assert!(sim.flights[2].arrival_s.is_none());
    assert_simultaneous(&s, &sim);
    assert!(sim.teams[0].members.len() >= 2);
    assert_no_breach(&s, &sim);

    let s = dropout_case(3);
    let sim = simulate(&s, &plan(&s, Method::Voronoi));
    let returned = sim
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::Returned { .. }))
        .count();
    assert_eq!(returned, 2, "{:?}", sim.events);
    assert!(sim.status.to_string().contains("T1"), "{}", sim.status);
}

/// A random layout: 6–10 threats in a 20 km square, 2–3 vehicles in the south-west, one
/// target in the north-east.
fn random_scenario(unit: &mut dyn FnMut() -> f64) -> String {
    let mut text =
        String::from("name = \"random\"\n[area]\nmin_m = [0.0, 0.0]\nmax_m = [20000.0, 20000.0]\n");
    let n_vehicles = 2 + (unit() * 2.0) as usize;
    let starts = [(1000.0, 1000.0), (5000.0, 800.0), (800.0, 6000.0)];
    for (k, s) in starts.iter().enumerate().take(n_vehicles) {
        text += &format!(
            "[[vehicle]]\nid = \"V{k}\"\nstart_m = [{}, {}]\nspeed_mps = {{ min = 45.0, max = 75.0 }}\nmin_turn_radius_m = 300.0\nsensor_range_m = 1500.0\n",
            s.0, s.1
        );
    }
    text += &format!(
        "[[target]]\nid = \"T\"\nposition_m = [17000.0, 17000.0]\ndetection_radius_m = 2000.0\nteam_min = {n_vehicles}\n"
    );
    let mut placed: Vec<(f64, f64, f64)> = Vec::new();
    while placed.len() < 6 + (unit() * 5.0) as usize {
        let (x, y, r) = (
            3000.0 + 13000.0 * unit(),
            3000.0 + 13000.0 * unit(),
            500.0 + 500.0 * unit(),
        );
        let far = placed
            .iter()
            .all(|p| (p.0 - x).hypot(p.1 - y) > p.2 + r + 1500.0)
            && (17000.0 - x).hypot(17000.0 - y) > 2000.0 + r + 500.0
            && starts.iter().all(|s| (s.0 - x).hypot(s.1 - y) > r + 500.0);
        if far {
            placed.push((x, y, r));
        }
    }
    for (k, (x, y, r)) in placed.iter().enumerate() {
        text += &format!(
            "[[threat]]\nid = \"R{k}\"\ncenter_m = [{x}, {y}]\ncritical_radius_m = {r}\ndanger_radius_m = {}\n",
            2.0 * r
        );
    }
    text
}

#[test]
fn random_popups_along_random_paths_never_cause_a_breach() {
    let mut next = xorshift(0x51a1_0001);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut flown = 0;
    for case in 0..40 {
        let base = random_scenario(&mut unit);
        let Ok(s) = Scenario::from_str_as(&base, Format::Toml, "random") else {
            continue;
        };
        // Every fourth case flies a field plan (its paths hug the critical areas closer).
        let method = if case % 4 == 0 {
            Method::Field
        } else {
            Method::Voronoi
        };
        let p = plan(&s, method);
        if !p.ok() {
            continue;
        }
        // A pop-up somewhere along a random member's path, up to 900 m to the side.
        let members = &p.teams[0].members;
        let path = &members[(unit() * members.len() as f64) as usize % members.len()].path;
        let at = path.point_at(path.length() * (0.2 + 0.5 * unit()));
        let centre = at + Point::from_angle(unit() * std::f64::consts::TAU) * (900.0 * unit());
        let (critical, danger) = (400.0 + 300.0 * unit(), 1000.0 + 200.0 * unit());
        let text = format!(
            "{base}[[threat]]\nid = \"P\"\ncenter_m = [{}, {}]\ncritical_radius_m = {critical}\ndanger_radius_m = {danger}\nknown = false\n",
            centre.x, centre.y
        );
        let Ok(s) = Scenario::from_str_as(&text, Format::Toml, "random-popup") else {
            continue; // the pop-up landed on a start or inside another threat
        };
        let p = plan(&s, method);
        if !p.ok() {
            continue;
        }
        let sim = simulate(&s, &p);
        flown += 1;
        assert_no_breach(&s, &sim);
        assert_flown_within_turn_radius(&s, &sim);
        if sim.status.is_ok() {
            assert_simultaneous(&s, &sim);
        } else {
            assert!(
                sim.status.to_string().contains("T:"),
                "case {case}: {}",
                sim.status
            );
        }
    }
    assert!(flown >= 25, "only {flown} cases flown");
}

#[test]
fn same_scenario_same_sim_json_apart_from_wall_times() {
    let s = paper();
    let p = plan(&s, Method::Field);
    let texts: Vec<String> = (0..2)
        .map(|_| {
            let mut v: serde_json::Value =
                serde_json::from_str(&coplan::report::sim_json(&s, &simulate(&s, &p))).unwrap();
            crate::support::without_wall_times(&mut v);
            v.to_string()
        })
        .collect();
    assert_eq!(texts[0], texts[1]);
}

#[test]
fn simulate_writes_the_contract_files() {
    let dir = tempdir();
    let out = coplan()
        .args(["simulate", "--method", "voronoi", "-o"])
        .arg(&dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    let report = report_of(&dir, None);
    for f in ["sim.json", "sim.md", "sim.svg", "sim-anim.svg"] {
        assert!(report.join(f).is_file(), "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("sim.json")).unwrap()).unwrap();
    let dt = json["dt_s"].as_f64().unwrap();
    let s = paper();
    let md = std::fs::read_to_string(report.join("sim.md")).unwrap();
    assert!(md.contains("## Smoothness and tracking"), "{md}");
    for track in json["tracks"].as_array().unwrap() {
        let (rms, max) = (
            track["cross_track_rms_m"].as_f64().unwrap(),
            track["cross_track_max_m"].as_f64().unwrap(),
        );
        assert!(0.0 <= rms && rms <= max, "{rms} {max}");
        let r_min = s.vehicles()[0].min_turn_radius_m;
        let kappa = track["flown_max_curvature_per_km"].as_f64().unwrap();
        assert!(kappa <= 1.01 * 1000.0 / r_min, "{kappa}");
    }
    for track in json["tracks"].as_array().unwrap() {
        let t: Vec<f64> = track["t_s"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(
            t.windows(2)
                .all(|w| w[1] - w[0] <= dt + 1e-9 && w[1] > w[0])
        );
        let xy = track["xy_m"].as_array().unwrap();
        assert_eq!(xy.len(), t.len());
        // arrival_s: the first sample inside the detection circle is at it.
        let target = s
            .targets()
            .iter()
            .find(|x| x.id.0 == track["target"].as_str().unwrap())
            .unwrap();
        let arrival = track["arrival_s"].as_f64().unwrap();
        let inside: Vec<f64> = t
            .iter()
            .zip(xy)
            .filter(|(_, p)| {
                let p = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
                (p.0 - target.position_m.x).hypot(p.1 - target.position_m.y)
                    < target.detection_radius_m
            })
            .map(|(t, _)| *t)
            .collect();
        assert_eq!(inside.len(), 1, "the track ends on arrival");
        assert!((inside[0] - arrival).abs() < 1e-9);
    }
    let kinds: Vec<&str> = json["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["kind"].as_str().unwrap())
        .collect();
    assert!(
        kinds.contains(&"popup_detected") && kinds.contains(&"replanned"),
        "{kinds:?}"
    );
    let svg = std::fs::read_to_string(report.join("sim.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    assert!(
        doc.descendants()
            .any(|n| n.attribute("class") == Some("detection"))
    );
    let anim = std::fs::read_to_string(report.join("sim-anim.svg")).unwrap();
    let doc = roxmltree::Document::parse(&anim).unwrap();
    // Without SMIL a marker stands where its cx/cy put it: at its vehicle's start, which is
    // also where its (relative) motion path begins, never at the figure's corner.
    let markers: Vec<_> = doc
        .descendants()
        .filter(|n| n.children().any(|c| c.has_tag_name("animateMotion")))
        .collect();
    assert!(!markers.is_empty());
    for m in markers {
        let at = |a: &str| {
            m.attribute(a)
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(0.0)
        };
        assert!(
            at("cx") > 1.0 && at("cy") > 1.0,
            "{:?}",
            m.attributes().collect::<Vec<_>>()
        );
        let motion = m
            .children()
            .find(|c| c.has_tag_name("animateMotion"))
            .unwrap();
        assert!(motion.attribute("path").unwrap().starts_with("M0.0,0.0"));
    }
}

#[test]
fn random_popups_in_the_tight_paper_layout_never_cause_a_breach() {
    let s = paper();
    let mut next = xorshift(0x9a9e_0001);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut flown = 0;
    for method in [Method::Voronoi, Method::Field] {
        // The plan ignores pop-ups, so one plan serves every placement.
        let p = plan(&s, method);
        for case in 0..12 {
            let members = &p.teams[0].members;
            let path = &members[case % members.len()].path;
            let at = path.point_at(path.length() * (0.15 + 0.6 * unit()));
            let centre = at + Point::from_angle(unit() * std::f64::consts::TAU) * (900.0 * unit());
            let moved = with_popup_at(&s, centre);
            let sim = simulate(&moved, &p);
            flown += 1;
            assert_no_breach(&moved, &sim);
            if sim.status.is_ok() {
                assert_simultaneous(&moved, &sim);
            } else {
                assert!(
                    sim.status.to_string().contains("T1"),
                    "{} case {case}: {}",
                    method.as_str(),
                    sim.status
                );
            }
        }
    }
    assert_eq!(flown, 24);
}

#[test]
fn every_replanning_strategy_clears_the_paper_popup_with_both_methods() {
    use coplan::scenario::ReplanStrategy;
    let base = paper();
    for method in [Method::Field, Method::Voronoi] {
        let p = plan(&base, method);
        for (strategy, name) in [
            (ReplanStrategy::ChainOfMasses, "chain_of_masses"),
            (ReplanStrategy::Scanning, "scanning"),
            (ReplanStrategy::Rediffusion, "rediffusion"),
            (ReplanStrategy::Voronoi, "voronoi"),
        ] {
            // Only the affected vehicle replans, so the strategy alone shows.
            let mut file = base.file().clone();
            file.sim.replan = strategy;
            file.sim.replan_scope = coplan::scenario::ReplanScope::Affected;
            let s = Scenario::new(file, "strategy").unwrap();
            let sim = simulate(&s, &p);
            let used: Vec<String> = sim
                .events
                .iter()
                .filter_map(|e| match &e.kind {
                    EventKind::Replanned { strategy, .. } => Some(strategy.to_string()),
                    _ => None,
                })
                .collect();
            assert_eq!(used, [name], "{} {name}", method.as_str());
            assert!(
                sim.status.is_ok(),
                "{}: {} {name}",
                sim.status,
                method.as_str()
            );
            assert_no_breach(&s, &sim);
            assert_simultaneous(&s, &sim);
        }
    }
}

#[test]
fn replanning_with_refinement_clears_the_paper_popup_and_keeps_the_team_simultaneous() {
    use coplan::scenario::ReplanStrategy;
    let base = paper();
    for method in [Method::Field, Method::Voronoi] {
        // The plan is the same as without refinement: only the replanned paths are refined.
        let p = plan(&base, method);
        for strategy in [ReplanStrategy::ChainOfMasses, ReplanStrategy::Scanning] {
            let mut file = base.file().clone();
            file.sim.replan = strategy;
            file.sim.replan_scope = coplan::scenario::ReplanScope::Affected;
            file.planner.refine.enabled = true;
            let s = Scenario::new(file, "refined replanning").unwrap();
            let sim = simulate(&s, &p);
            assert!(
                sim.events.iter().any(|e| e.kind.name() == "replanned"),
                "{} {strategy:?}: no replanning",
                method.as_str()
            );
            assert!(
                sim.status.is_ok(),
                "{}: {} {strategy:?}",
                sim.status,
                method.as_str()
            );
            assert_no_breach(&s, &sim);
            assert_simultaneous(&s, &sim);
        }
    }
}

#[test]
fn every_problem_flies_with_both_methods_without_a_breach() {
    for path in crate::support::all_problems() {
        let s = Scenario::load(&path).unwrap();
        for method in [Method::Field, Method::Voronoi] {
            let p = plan(&s, method);
            if !p.ok() {
                assert_eq!(s.name(), "walled", "{}", p.status());
                continue;
            }
            let sim = simulate(&s, &p);
            assert!(
                sim.status.is_ok(),
                "{}: {} {}",
                sim.status,
                s.name(),
                method.as_str()
            );
            assert_no_breach(&s, &sim);
            assert_simultaneous(&s, &sim);
            // A detection is always followed by its danger check.
            for (k, e) in sim.events.iter().enumerate() {
                if matches!(e.kind, EventKind::PopupDetected { .. }) {
                    assert_eq!(sim.events[k + 1].kind.name(), "danger_check");
                }
            }
        }
    }
}

#[test]
fn team_replanning_on_random_popups_replans_every_member_and_keeps_them_together() {
    // Issue 16: generated team scenarios with a pop-up near a path of a team of two or more;
    // every replanning gives every flying member of the affected teams a path (from the
    // event log alone); at least 50 team replannings are flown clean (no track breach, each
    // team within 1 s of TOT* or the status naming the member sent home), and the failures
    // are the two known ones at most.
    let (clean, failed) = random_team_popups(PopupModel::Known);
    assert!(clean >= 50, "only {clean} clean team replannings");
    // Once failed, now regressions: teams-5063 (U6's only offer out of the danger area, a
    // chain of masses doubling back, was flown 588 m into the known R9: offers are now
    // filtered by the tracking law's own track first) and teams-5112 (no common time over
    // the offers out of the danger area; the flyable ones are now tried too).
    assert!(failed.is_empty(), "{failed:#?}");
}

#[test]
fn with_the_paper_popup_model_random_popups_are_estimated_and_flown_around() {
    // The same scenarios with `popup_model = "paper"`: the team keeps flying for estimate_s
    // while it samples the radar, then plans with the estimated radii. Every replanning
    // still reaches every member; at least 50 are flown clean.
    let (clean, failed) = random_team_popups(PopupModel::Paper);
    assert!(clean >= 50, "only {clean} clean team replannings");
    // Once failed, now a regression: teams-5103 (U3, alone for T2, arrived 5.2 s after
    // TOT*: its only offer out of the danger area, a chain of masses, needed a 40 m turn once
    // timed).
    // And teams-5095: after the reference began to lead into departure turns, the tracks
    // before the pop-up moved by metres, the replanning picked other paths and U1 arrived
    // 6.3 s before U2 (TOT* 235.1 s); clean again since the entry at a vertex on the circle
    // is found and a loiter from the start crosses in steeply.
    // And teams-5094, its own test below.
    assert!(failed.is_empty(), "{failed:#?}");
}

#[test]
fn a_team_timed_at_a_relaxed_radius_is_matched_again_when_its_tracks_cannot_meet() {
    // teams-5094 with the pop-up the test above gave it (Voronoi, the paper's pop-up model).
    // After P's estimate at 37 s, U5 (not departed until 58 s) was timed at a radius below
    // its R_min for an escape corner; its loiter at that radius, flown wider, made its track
    // 0.9 km longer than its path, and it arrived at T4 8.7 s after U6. A match whose
    // members' tracks cannot make one time is now a timing failure, and the next offer sets
    // are tried.
    let mut file = coplan::generator::generate(coplan::generator::Family::Teams, 5094)
        .file()
        .clone();
    file.threats.push(coplan::scenario::Threat {
        id: coplan::scenario::ThreatId("P".into()),
        center_m: Point::new(13428.530193372762, 7705.694523283558),
        critical_radius_m: 651.0,
        danger_radius_m: 1127.0,
        power: 1.0,
        known: false,
        appears_s: 0.0,
    });
    file.sim.popup_model = PopupModel::Paper;
    let s = Scenario::new(file, "teams-5094 with P").unwrap();
    let p = plan(&s, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let sim = simulate(&s, &p);
    let replanned = sim
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::Replanned { .. }))
        .count();
    assert!(replanned >= 1, "the pop-up must be replanned around");
    assert!(sim.status.is_ok(), "{}", sim.status);
    assert!(simultaneous(&sim), "{}", sim.status);
    assert!(crate::twin::track_breaches(&s, &sim).is_empty());
}

/// The random team pop-ups of the two tests above flown with `model`: the team replannings
/// flown clean, and the scenarios that were not (with their status). Every replanning must
/// reach every flying member of the affected teams.
fn random_team_popups(model: PopupModel) -> (usize, Vec<String>) {
    use coplan::generator::{Family, generate};
    let mut next = xorshift(0x7ea3_0001);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let (mut clean, mut failed) = (0, Vec::new());
    for seed in 0..120u64 {
        let base = generate(Family::Teams, 5000 + seed);
        let method = if seed % 4 == 0 {
            Method::Field
        } else {
            Method::Voronoi
        };
        let p = plan(&base, method);
        let Some(team) = p.teams.iter().find(|t| t.members.len() >= 2) else {
            continue;
        };
        let member =
            &team.members[(unit() * team.members.len() as f64) as usize % team.members.len()];
        let at = member
            .path
            .point_at(member.length_to_entry_m * (0.3 + 0.3 * unit()));
        let centre = at + Point::from_angle(unit() * std::f64::consts::TAU) * (600.0 * unit());
        let mut file = base.file().clone();
        file.threats.push(coplan::scenario::Threat {
            id: coplan::scenario::ThreatId("P".into()),
            center_m: centre,
            critical_radius_m: (400.0 + 300.0 * unit()).round(),
            danger_radius_m: (1000.0 + 200.0 * unit()).round(),
            power: 1.0,
            known: false,
            appears_s: 0.0,
        });
        file.sim.popup_model = model;
        let Ok(s) = Scenario::new(file, "team pop-up") else {
            continue; // on a start, a target or another threat
        };
        let sim = simulate(&s, &p);
        if model == PopupModel::Paper {
            assert_estimates_follow_detections(&s, &sim);
        }
        let (gaps, n) = crate::twin::team_replan_gaps(&s, &sim);
        assert_eq!(gaps, Vec::<String>::new());
        if n == 0 {
            continue;
        }
        let breaches = crate::twin::track_breaches(&s, &sim);
        let together = sim.status.is_ok() && simultaneous(&sim);
        let named = crate::twin::every_problem_explained(&sim);
        if breaches.is_empty() && (together || named) {
            clean += n;
        } else {
            failed.push(format!(
                "{}: {}; twin: {breaches:?}; arrivals {:?}, TOT* {:?}",
                s.name(),
                sim.status,
                sim.flights.iter().map(|f| f.arrival_s).collect::<Vec<_>>(),
                sim.teams.iter().map(|t| t.tot_s).collect::<Vec<_>>()
            ));
        }
    }
    eprintln!(
        "{}: {clean} team replannings flown clean; failed: {failed:#?}",
        model.as_str()
    );
    (clean, failed)
}

/// Under the `paper` model every detection is followed, `estimate_s` later, by one estimate
/// whose danger radius is the detection range and whose critical radius lies within the
/// estimator's reach of the truth; no danger check comes before it.
fn assert_estimates_follow_detections(s: &Scenario, sim: &Simulation) {
    let o = &s.file().sim;
    for (i, e) in sim.events.iter().enumerate() {
        let EventKind::PopupDetected {
            threat, range_m, ..
        } = e.kind
        else {
            continue;
        };
        let estimate = sim.events[i + 1..].iter().find_map(|x| match x.kind {
            EventKind::PopupEstimated {
                threat: k,
                samples,
                critical_radius_m,
                danger_radius_m,
            } if k == threat => Some((x.t_s, samples, critical_radius_m, danger_radius_m)),
            _ => None,
        });
        let Some((t_s, samples, critical, danger)) = estimate else {
            // The simulation may end (every vehicle arrived) before the estimate is due.
            assert!(
                sim.events
                    .last()
                    .is_none_or(|l| l.t_s < e.t_s + o.estimate_s + o.dt_s)
            );
            continue;
        };
        assert!(t_s >= e.t_s + o.estimate_s - 1e-9 && t_s <= e.t_s + o.estimate_s + o.dt_s);
        let early_check = sim.events[i + 1..]
            .iter()
            .take_while(|x| x.t_s < t_s)
            .any(|x| matches!(x.kind, EventKind::DangerCheck { threat: k, .. } if k == threat));
        assert!(
            !early_check,
            "{}: a danger check before the estimate",
            s.name()
        );
        let truth = &s.threats()[threat];
        // The estimate's raise, give or take six standard errors of a mean of samples in dB.
        let se_db = o.power_noise_db / (samples.max(1) as f64).sqrt();
        let raise = coplan::sim::sensing::ESTIMATE_Z * se_db;
        let off_db = 20.0 * (critical / truth.critical_radius_m).log10();
        // The estimate is cut short of a target or start it would swallow.
        let nearest = s.targets().iter().map(|t| t.position_m);
        let nearest = nearest
            .chain(s.vehicles().iter().map(|v| v.start_m))
            .map(|p| p.distance(truth.center_m))
            .fold(f64::INFINITY, f64::min);
        let cut = (nearest - s.file().planner.clearance_m - 1.0).max(1.0);
        assert!(
            samples == 0
                || (off_db - raise).abs() <= 6.0 * se_db + 1e-9
                || (critical - cut).abs() < 1e-6,
            "{}: estimate {critical:.0} m for {:.0} m from {samples} samples",
            s.name(),
            truth.critical_radius_m
        );
        assert!((danger - range_m.max(critical)).abs() < 1e-9);
    }
}

/// Every team's members all arrived, within 1 s of each other and of TOT*.
fn simultaneous(sim: &Simulation) -> bool {
    sim.teams.iter().all(|t| {
        let arrivals: Vec<f64> = t
            .members
            .iter()
            .filter_map(|&m| sim.flights[m].arrival_s)
            .collect();
        let lo = arrivals.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = arrivals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        arrivals.len() == t.members.len() && hi - lo <= 1.0 && (lo - t.tot_s).abs() <= 1.0
    })
}

#[test]
fn the_power_estimate_is_exact_without_noise_and_covers_the_truth_as_often_as_claimed() {
    use coplan::sim::sensing::{ESTIMATE_Z, estimate_critical_radius, sample};
    let mut next = xorshift(0x5e_0005);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    // Without noise: the radar equation inverted exactly, from any distances.
    for _ in 0..200 {
        let truth = 100.0 + 3000.0 * unit();
        let samples: Vec<_> = (0..1 + (unit() * 10.0) as usize)
            .map(|_| sample(truth, 50.0 + 20_000.0 * unit(), 0.0))
            .collect();
        let r = estimate_critical_radius(&samples, 0.0).unwrap();
        assert!((r / truth - 1.0).abs() < 1e-12, "{r} for {truth}");
    }
    assert_eq!(estimate_critical_radius(&[], 1.0), None);
    // With Gaussian noise (drawn here by Box–Muller on the test's own generator): raised by
    // Z standard errors, the estimate covers the truth with probability Φ(Z) = 0.977.
    let (sigma, n, trials) = (1.5, 8, 4000);
    let mut covered = 0;
    for _ in 0..trials {
        let truth = 700.0;
        let samples: Vec<_> = (0..n)
            .map(|_| {
                let g =
                    (-2.0 * (1.0 - unit()).ln()).sqrt() * (std::f64::consts::TAU * unit()).cos();
                sample(truth, 1000.0 + 500.0 * unit(), sigma * g)
            })
            .collect();
        covered += usize::from(estimate_critical_radius(&samples, sigma).unwrap() >= truth);
    }
    let share = covered as f64 / trials as f64;
    assert_eq!(ESTIMATE_Z, 2.0);
    // 0.977 ± 4.5 binomial standard deviations (0.0024).
    assert!((share - 0.977).abs() < 0.011, "covered {share}");
}

#[test]
fn the_simulated_radar_noise_is_standard_normal() {
    // The hash-driven normal numbers the simulation draws its noise from.
    let draws: Vec<f64> = (0..20_000u64)
        .map(|k| coplan::rng::normal(coplan::rng::mix2(7, k)))
        .collect();
    let n = draws.len() as f64;
    let mean = draws.iter().sum::<f64>() / n;
    let var = draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    let within_1 = draws.iter().filter(|x| x.abs() <= 1.0).count() as f64 / n;
    assert!(
        mean.abs() < 0.03 && (var - 1.0).abs() < 0.04,
        "{mean} {var}"
    );
    assert!((within_1 - 0.6827).abs() < 0.015, "{within_1}");
}

#[test]
fn with_the_paper_popup_model_the_paper_popup_is_estimated_then_flown_around() {
    // §III.C: the danger radius is the range at detection, the critical radius is estimated
    // from the power received over estimate_s; the team replans only then, every member, and
    // still arrives together without a breach of the true critical area.
    for (method, noise) in [
        (Method::Field, 1.0),
        (Method::Voronoi, 1.0),
        (Method::Field, 0.0),
    ] {
        let mut file = paper().file().clone();
        file.sim.popup_model = PopupModel::Paper;
        file.sim.power_noise_db = noise;
        let s = Scenario::new(file, "paper").unwrap();
        let sim = simulate(&s, &plan(&s, method));
        assert!(sim.status.is_ok(), "{}: {}", method.as_str(), sim.status);
        assert_estimates_follow_detections(&s, &sim);
        let (critical, danger) = sim
            .events
            .iter()
            .find_map(|e| match e.kind {
                EventKind::PopupEstimated {
                    critical_radius_m,
                    danger_radius_m,
                    ..
                } => Some((critical_radius_m, danger_radius_m)),
                _ => None,
            })
            .expect("the pop-up is estimated");
        if noise == 0.0 {
            assert!((critical - 700.0).abs() < 1e-9, "{critical}");
        }
        assert!(danger > 1400.0 && danger <= 1500.0, "{danger}");
        let replanned = sim.events.iter().find_map(|e| match &e.kind {
            EventKind::Replanned { vehicles, .. } => Some(vehicles.len()),
            _ => None,
        });
        assert_eq!(replanned, Some(3), "{}", method.as_str());
        assert_no_breach(&s, &sim);
        assert_simultaneous(&s, &sim);
    }
}

#[test]
fn campaign_flights_that_arrived_off_their_tot_now_arrive_on_it() {
    // The long campaign's flights that the verdict's TOT* rule first caught (a lone member
    // re-timed without success, 6–109 s late, reported `ok` before): its offers are now
    // filtered by their flown track first, so the vehicle is not left with a path it can only
    // fly through a critical area or at a turn it cannot make.
    use coplan::generator::{Family, generate};
    for (family, seed) in [
        (Family::Obstacles, 1090),
        (Family::Cluttered, 1179),
        (Family::Mixed, 1202),
        (Family::Cluttered, 1380),
    ] {
        let s = generate(family, seed);
        let sim = simulate(&s, &plan(&s, Method::Voronoi));
        assert!(sim.status.is_ok(), "{}: {}", s.name(), sim.status);
        assert!(simultaneous(&sim), "{}", s.name());
        assert_no_breach(&s, &sim);
    }
}
