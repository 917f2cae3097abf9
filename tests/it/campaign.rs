//! Campaigns over random valid scenarios (the library's generator, every family): every plan
//! that reports ok is checked by the independent twin, and `both` must plan wherever a single
//! method does. CI runs a short campaign; `cargo test --release -- --ignored campaign_long`
//! runs the long one (≥ 2000 scenarios × 3 methods).

use crate::twin::{plan_violations, raster_reachable, track_breaches};
use coplan::Scenario;
use coplan::generator::{Family, generate};
use coplan::plan::plan;
use coplan::scenario::{Method, ScenarioFile};

const METHODS: [Method; 3] = [Method::Field, Method::Voronoi, Method::Both];

/// What a campaign saw.
#[derive(Debug, Default)]
struct Tally {
    scenarios: usize,
    plans_ok: usize,
    /// OK plans that break a hard constraint (must stay 0).
    broken: Vec<String>,
    /// `both` failed where field or voronoi alone planned (must stay 0).
    both_worse: Vec<String>,
    /// Scenarios where some method failed although another planned.
    one_method_failed: Vec<String>,
    /// Of those, the scenarios where the independent 50 m raster also finds every team
    /// reachable: an unjustified exit 2 (target ≤ 1 %).
    unjustified: Vec<String>,
    /// Scenarios no method could plan, with the reasons.
    unplanned: Vec<String>,
    /// Simulated flights of the plans flown: (flown, status ok, without pop-ups, ok
    /// among those).
    flown: [usize; 4],
    /// Track chords inside a known critical area (must stay 0).
    breaches: Vec<String>,
    /// Breaches of a pop-up that was first seen from inside its own critical area (it
    /// appeared on the vehicle, or its critical radius exceeds the sensor range): no plan
    /// can avoid those, so they are counted, not failed.
    unavoidable: Vec<String>,
    /// Simulation statuses that are not ok, for the log.
    sim_failures: Vec<String>,
    /// Flights that failed without a pop-up or drop-out, or without a named reason (must
    /// stay 0).
    sim_unexplained: Vec<String>,
    /// Flown tracks turning tighter than R_min (must stay 0).
    sharp_turns: Vec<String>,
    /// Team members a team-scope replanning left out (must stay 0).
    not_replanned: Vec<String>,
    /// Replannings of teams with two members or more still flying.
    team_replans: usize,
}

fn run(seeds: std::ops::Range<u64>) -> Tally {
    run_with(seeds, &[Method::Voronoi], |_| {})
}

/// The campaign of `run` over other families.
fn run_families(seeds: std::ops::Range<u64>, families: &[Family]) -> Tally {
    run_over(seeds, families, &[Method::Voronoi], |_| {})
}

/// A campaign over the scenarios of `seeds`, each changed by `adjust` before it is planned;
/// the OK plans of the methods `flown` are simulated.
fn run_with(
    seeds: std::ops::Range<u64>,
    flown: &[Method],
    adjust: impl Fn(&mut ScenarioFile),
) -> Tally {
    run_over(seeds, &Family::CAMPAIGN, flown, adjust)
}

/// A campaign over `families` (each at its default size).
fn run_over(
    seeds: std::ops::Range<u64>,
    families: &[Family],
    flown: &[Method],
    adjust: impl Fn(&mut ScenarioFile),
) -> Tally {
    let mut tally = Tally::default();
    for seed in seeds {
        for &family in families {
            let mut file = generate(family, seed).file().clone();
            adjust(&mut file);
            let s = Scenario::new(file, "campaign").expect("an adjusted scenario stays valid");
            tally.scenarios += 1;
            let mut ok = [false; 3];
            let mut why = Vec::new();
            for (k, method) in METHODS.into_iter().enumerate() {
                let p = plan(&s, method);
                let json: serde_json::Value =
                    serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
                ok[k] = p.ok();
                if p.ok() && flown.contains(&method) {
                    fly(&s, &p, &mut tally);
                }
                if p.ok() {
                    tally.plans_ok += 1;
                    let found = plan_violations(&s, &json);
                    tally
                        .broken
                        .extend(found.into_iter().map(|v| format!("{method:?} {v}")));
                } else {
                    why.push(format!("{}: {}", method.as_str(), p.status()));
                }
            }
            if ok.iter().any(|&o| o) && !ok.iter().all(|&o| o) {
                let line = format!("{}: {why:?}", s.name());
                if raster_reachable(&s) {
                    tally.unjustified.push(line.clone());
                }
                tally.one_method_failed.push(line);
            }
            if !ok[2] && (ok[0] || ok[1]) {
                tally.both_worse.push(format!("{}: {why:?}", s.name()));
            }
            if !ok.iter().any(|&o| o) {
                tally.unplanned.push(format!("{}: {why:?}", s.name()));
            }
        }
    }
    tally
}

fn fly(s: &coplan::Scenario, p: &coplan::plan::Plan, tally: &mut Tally) {
    let sim = coplan::sim::simulate(s, p);
    let calm = s.popup_threats().next().is_none() && s.file().sim.dropout.is_empty();
    let ok = sim.status.is_ok();
    for (k, hit) in [true, ok, calm, calm && ok].into_iter().enumerate() {
        tally.flown[k] += usize::from(hit);
    }
    tally.breaches.extend(track_breaches(s, &sim));
    tally
        .sharp_turns
        .extend(crate::twin::sharp_flown_turns(s, &sim));
    if s.file().sim.replan_scope == coplan::scenario::ReplanScope::Team {
        let (gaps, replans) = crate::twin::team_replan_gaps(s, &sim);
        tally.not_replanned.extend(gaps);
        tally.team_replans += replans;
    }
    if sim.status.to_string().contains("breach") {
        let line = format!("{}: {}", s.name(), sim.status);
        if seen_from_inside(s, &sim) {
            tally.unavoidable.push(line);
        } else {
            tally.breaches.push(line);
        }
    }
    if !ok {
        let line = format!("{}: {}", s.name(), sim.status);
        // With no pop-up and no drop-out every team arrives within 1 s; otherwise each
        // problem of the status names a member sent home and why, or is a breach of a pop-up
        // first seen from inside its critical area (one team's returned member excuses no
        // other team's late arrival).
        if calm || !crate::twin::every_problem_explained(&sim) {
            tally.sim_unexplained.push(line.clone());
        }
        tally.sim_failures.push(line);
    }
}

/// Every pop-up named in a breach of `sim`'s status was first detected from inside its
/// critical area (from the detection event's range and the scenario's radius alone), or was
/// never within any vehicle's sensor range before a track entered it ([`unseen_when_entered`]).
fn seen_from_inside(s: &coplan::Scenario, sim: &coplan::sim::Simulation) -> bool {
    let status = sim.status.to_string();
    let breached: Vec<&str> = status
        .split("breach of the critical area of ")
        .skip(1)
        .filter_map(|rest| rest.split(' ').next())
        .collect();
    !breached.is_empty()
        && breached.iter().all(|id| {
            let Some(k) = s.threats().iter().position(|t| t.id.0 == *id) else {
                return false;
            };
            let first = sim.events.iter().find_map(|e| match e.kind {
                coplan::sim::EventKind::PopupDetected {
                    threat, range_m, ..
                } if threat.0 == k => Some(range_m),
                _ => None,
            });
            first.is_some_and(|r| r < s.threats()[k].critical_radius_m)
                || unseen_when_entered(s, sim, k)
        })
}

/// Pop-up `k` was entered by some track before any vehicle could sense it: from its
/// appearance until the first track sample inside its critical area, no detection event names
/// it and every track keeps more than its own vehicle's sensor range (less one sample's
/// flight, so a pass between samples is not missed) from its centre. Only a critical radius
/// wider than the sensor range allows it (cluttered-3390: 1381 m against 1059 m).
fn unseen_when_entered(s: &coplan::Scenario, sim: &coplan::sim::Simulation, k: usize) -> bool {
    let threat = &s.threats()[k];
    let c = threat.center_m;
    let after = |t: f64| t >= threat.appears_s;
    let entered = sim
        .flights
        .iter()
        .filter_map(|f| {
            f.t_s
                .iter()
                .zip(&f.xy_m)
                .find(|&(&t, p)| after(t) && p.distance(c) < threat.critical_radius_m)
                .map(|(&t, _)| t)
        })
        .fold(f64::INFINITY, f64::min);
    let detected = sim.events.iter().any(|e| {
        e.t_s < entered
            && matches!(e.kind, coplan::sim::EventKind::PopupDetected { threat, .. } if threat.0 == k)
    });
    let sensed = sim.flights.iter().any(|f| {
        let v = &s.vehicles()[f.vehicle.0];
        let reach = v.sensor_range_m - v.speed_mps.max * sim.dt_s;
        f.t_s
            .iter()
            .zip(&f.xy_m)
            .any(|(&t, p)| after(t) && t < entered && p.distance(c) <= reach)
    });
    entered.is_finite() && !detected && !sensed
}

fn assert_clean(t: &Tally) {
    assert_hard_constraints(t);
    // An exit 2 where another method planned and the independent raster finds every team
    // reachable is unjustified: at most 1 % of the scenarios.
    assert!(
        t.unjustified.len() * 100 <= t.scenarios,
        "unjustified failures in more than 1 % of the scenarios: {:#?}",
        t.unjustified
    );
}

/// Everything but the rate of unjustified failures: no OK plan or flight breaks a constraint,
/// `both` never does worse than one method, and enough plans succeed to prove something.
fn assert_hard_constraints(t: &Tally) {
    eprintln!(
        "campaign: {} scenarios, {} ok plans, {} unplanned by every method",
        t.scenarios,
        t.plans_ok,
        t.unplanned.len()
    );
    for u in &t.unplanned {
        eprintln!("  unplanned {u}");
    }
    for u in &t.one_method_failed {
        eprintln!("  one method failed {u}");
    }
    let [flown, ok, calm, calm_ok] = t.flown;
    eprintln!(
        "simulated {flown} plans: {ok} ok; without pop-ups {calm_ok} of {calm} ok; {} team replannings",
        t.team_replans
    );
    for f in &t.sim_failures {
        eprintln!("  sim {f}");
    }
    for b in &t.broken {
        eprintln!("  broken {b}");
    }
    eprintln!(
        "broken ok plans {}, both worse {}, one method failed {} ({} unjustified by the raster), breaching flights {} (+ {} seen from inside the pop-up), unexplained flights {}",
        t.broken.len(),
        t.both_worse.len(),
        t.one_method_failed.len(),
        t.unjustified.len(),
        t.breaches.len(),
        t.unavoidable.len(),
        t.sim_unexplained.len()
    );
    let must_be_empty = [
        ("tracks inside critical areas", &t.breaches),
        ("flights that failed", &t.sim_unexplained),
        ("ok plans that break a constraint", &t.broken),
        ("`both` worse than one method", &t.both_worse),
        ("team members left out of a replanning", &t.not_replanned),
        ("flown turns tighter than R_min", &t.sharp_turns),
    ];
    for (what, found) in must_be_empty {
        assert!(found.is_empty(), "{what}: {found:#?}");
    }
    // A campaign whose plans all fail would prove nothing.
    assert!(t.plans_ok * 2 > t.scenarios * METHODS.len(), "{t:#?}");
}

#[test]
fn campaign_random_scenarios_plan_ok_only_when_every_constraint_holds() {
    let t = run(0..20);
    assert_clean(&t);
}

#[test]
fn campaign_over_the_suite_families_keeps_every_hard_constraint() {
    // The benchmark suite's families (walls with narrow gaps, dense threats, 50-vehicle fleets,
    // 100 km fields, pop-ups on the way), each at its default size. Every hard rule holds.
    // The Voronoi roadmap still gives up on a few scenarios that the field and the raster
    // plan: those are listed here, so that a new one fails the test and a fixed one is
    // noticed (remove it from the list).
    // paper-like-20-1 left the list when the last corner before the entry point could be
    // flown straight into the detection circle (`flyable::ease_corners`), paper-like-20-9
    // when a spread entry point could be reached along the approach ring
    // (`timing::redirect_along_ring`).
    const KNOWN_UNJUSTIFIED: [&str; 1] = ["walls-1000-0"];
    let t = run_families(0..10, &Family::SIZED);
    assert_hard_constraints(&t);
    let names: Vec<&str> = t
        .unjustified
        .iter()
        .map(|u| u.split(':').next().unwrap_or(u))
        .collect();
    for n in &names {
        assert!(
            KNOWN_UNJUSTIFIED.contains(n),
            "a new unjustified failure: {:#?}",
            t.unjustified
        );
    }
    for k in KNOWN_UNJUSTIFIED {
        assert!(
            names.contains(&k),
            "{k} plans now: remove it from KNOWN_UNJUSTIFIED"
        );
    }
}

#[test]
fn campaign_with_a_clearance_and_wide_turns_every_plan_keeps_both() {
    // Issue 16's acceptance: 200 random scenarios, clearance_m = 200 m, turn radii spread to
    // 200–800 m. Every OK plan keeps the clearance by the twin's own distances and is flyable
    // by its own fillet test; no plan fails on the turn radius; the field and Voronoi plans
    // are flown, every track turning no tighter than R_min by the samples' own geometry.
    let mut t = run_with(0..40, &[Method::Field, Method::Voronoi], |f| {
        f.planner.clearance_m = 200.0;
        for v in &mut f.vehicles {
            v.min_turn_radius_m = 200.0 + 2.0 * (v.min_turn_radius_m - 200.0);
        }
    });
    // Open: one Voronoi flight, cluttered-29 (U2, alone for T3 after P33, is offered only
    // roadmap paths it cannot turn onto from where it is; timing finds no common time at any
    // relaxed radius; found when one team's returned member stopped excusing another team's
    // late arrival). It arrived 162 s late while TOT* stayed; TOT* now moves to what its
    // track allows, and it arrives 3.8 s late: the time-to-go law steers by the reference's
    // length, shorter than the loop the vehicle flies to turn onto it. Once open, now
    // regressions: mixed-25 (no pop-up; U2 starts 213 m outside its detection circle on a
    // loiter orbit at R_min, drifted 64 m outwards and arrived 19 s early; clean since the
    // law reads the curvature of the segment it is on and a loiter from the start crosses in
    // steeply) and cluttered-28 (field; U4's only offer around P31, a chain of masses, needs
    // a 36 m turn once timed; TOT* stayed and it arrived 6 s late; clean since TOT* moves to
    // what the flown track allows).
    {
        let known = "cluttered-29: T2: not every member arrived (U3 returned: no path around the \
                     pop-up threat); T3: arrived 3.";
        let before = t.sim_unexplained.len();
        t.sim_unexplained.retain(|f| !f.starts_with(known));
        assert!(
            t.sim_unexplained.len() < before,
            "{known}… flies clean now: take it off the known list (failing now: {:#?})",
            t.sim_unexplained
        );
    }
    assert_clean(&t);
    let radius: Vec<&String> = t
        .unplanned
        .iter()
        .chain(&t.one_method_failed)
        .filter(|w| w.contains("turn radius"))
        .collect();
    assert!(
        radius.is_empty(),
        "plans failed on the turn radius: {radius:#?}"
    );
}

#[test]
#[ignore = "long campaign: 2000 scenarios × 3 methods, minutes in release; COPLAN_CAMPAIGN_SEEDS=a..b for others"]
fn campaign_long() {
    let t = run(long_seeds());
    assert_clean(&t);
}

/// The long campaign's seeds: 1000..1400, or `COPLAN_CAMPAIGN_SEEDS=a..b` to explore new ones
/// (a failure found there is kept as a regression test of its own).
fn long_seeds() -> std::ops::Range<u64> {
    let Ok(range) = std::env::var("COPLAN_CAMPAIGN_SEEDS") else {
        return 1000..1400;
    };
    let parsed = range
        .split_once("..")
        .and_then(|(a, b)| Some(a.trim().parse().ok()?..b.trim().parse().ok()?));
    parsed
        .unwrap_or_else(|| panic!("COPLAN_CAMPAIGN_SEEDS={range:?}: give a range, e.g. 2000..2100"))
}

#[test]
fn the_raster_oracle_finds_the_paper_reachable_and_the_walled_target_not() {
    let load = |f: &str| coplan::Scenario::load(&crate::support::problem(f)).unwrap();
    assert!(raster_reachable(&load("paper.toml")));
    assert!(!raster_reachable(&load("walled.toml")));
}

#[test]
fn voronoi_plans_the_campaign_scenarios_with_unflyable_candidates() {
    // Found by the campaign on seeds 7000..7040: the roadmap's candidates for one vehicle were
    // all too sharp for R_min, and timing failed the whole team on them (7016: after 11 s of
    // stretch programs; 7006: no clear approach to the spread entry points). Candidates that
    // no easing makes flyable are now dropped before the assignment, and both plan.
    for (family, seed) in [(Family::Mixed, 7006), (Family::Mixed, 7016)] {
        let s = generate(family, seed);
        let voronoi = plan(&s, Method::Voronoi);
        assert!(voronoi.ok(), "{}: {}", s.name(), voronoi.status());
        let roadmap = &voronoi.stages[0];
        assert!(
            roadmap
                .status
                .text()
                .contains("too sharp for the turn radius"),
            "{}: the dropped candidates are named: {}",
            s.name(),
            roadmap.status
        );
    }
}

#[test]
fn voronoi_plans_the_campaign_scenarios_it_failed() {
    // Found by the campaign on new seeds (7000..7040): the field planned each one, but the
    // roadmap reached no target for some vehicles and the assignment was infeasible. The
    // nodes around the critical areas give those vehicles a way.
    for (family, seed) in [(Family::Cluttered, 7015), (Family::Cluttered, 7022)] {
        let s = generate(family, seed);
        let field = plan(&s, Method::Field);
        assert!(field.ok(), "{}: {}", s.name(), field.status());
        let voronoi = plan(&s, Method::Voronoi);
        assert!(voronoi.ok(), "{}: {}", s.name(), voronoi.status());
    }
}

#[test]
fn a_pop_up_wider_than_the_sensor_range_is_an_unavoidable_breach_and_a_late_one_is_not() {
    // Found by the campaign on seeds 3000..3400. cluttered-3390: P29's critical radius
    // (1381 m) exceeds U4's sensor range (1059 m); U4 passed 1258 m from its centre, inside
    // the critical area and never within sensor range, so no vehicle could have seen it: the
    // campaign counts that breach as unavoidable. mixed-3202: U1 detected P27 1059 m from its
    // centre, 428 m outside its critical area, so that breach is not excused (it stays open:
    // P27 closes the gap to R5, whose critical area U1 was skirting 44 m away, and no turn
    // at U1's 494 m radius clears both; the scanning route hooks back into P27).
    let unseen = generate(Family::Cluttered, 3390);
    let p = plan(&unseen, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let sim = coplan::sim::simulate(&unseen, &p);
    assert!(
        sim.status.to_string().contains("critical area of P29"),
        "{}",
        sim.status
    );
    let k = unseen
        .threats()
        .iter()
        .position(|t| t.id.0 == "P29")
        .unwrap();
    assert!(unseen_when_entered(&unseen, &sim, k));
    assert!(seen_from_inside(&unseen, &sim));
    // The simulator says so too (its status is what the campaign's explanation check reads).
    assert!(crate::twin::every_problem_explained(&sim), "{}", sim.status);
    let late = generate(Family::Mixed, 3202);
    let p = plan(&late, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let sim = coplan::sim::simulate(&late, &p);
    assert!(
        sim.status.to_string().contains("critical area of P27"),
        "{}",
        sim.status
    );
    assert!(!seen_from_inside(&late, &sim), "{}", sim.status);
    assert!(
        !crate::twin::every_problem_explained(&sim),
        "{}",
        sim.status
    );
}

/// The campaign scenario of `family` and `seed`, its Voronoi plan (which must be ok) flown.
fn flown_voronoi(family: Family, seed: u64) -> (Scenario, coplan::sim::Simulation) {
    let s = generate(family, seed);
    let p = plan(&s, Method::Voronoi);
    assert!(p.ok(), "{}: {}", s.name(), p.status());
    let sim = coplan::sim::simulate(&s, &p);
    (s, sim)
}

#[test]
fn a_departure_turn_at_the_minimum_radius_keeps_out_of_the_disc_it_skirts() {
    // Found by the campaign on seeds 3400..3800 (cluttered-3708, Voronoi, no pop-up on its
    // way): U2 leaves heading south on a 204° turn at exactly its 388 m minimum radius,
    // planned 20.8 m outside the known R16. The flight drifted 25 m outwards and entered R16
    // by 4.3 m; leading the reference into the turn keeps it out.
    let (s, sim) = flown_voronoi(Family::Cluttered, 3708);
    assert_eq!(track_breaches(&s, &sim), Vec::<String>::new());
    assert!(sim.status.is_ok(), "{}", sim.status);
}

#[test]
fn a_plan_entering_at_a_vertex_on_the_circle_is_timed_to_that_entry() {
    // Found by the campaign on seeds 3400..3800 (teams-3687, Voronoi): U1's leg ends exactly
    // on T2's detection circle, and the entry was missed to round-off (geom's
    // `a_path_entering_at_a_vertex_on_the_circle_enters_there`): the plan said ok, the twin
    // found U1 arriving at 127.2 s against TOT* 153.6 s.
    crate::twin::planned_clean(&generate(Family::Teams, 3687), Method::Voronoi);
}

#[test]
fn a_loiter_from_the_start_comes_back_in_steeply_enough_to_arrive_on_time() {
    // Found by the campaign on seeds 3000..3400 (mixed-3301, Voronoi): U1 starts 12 m
    // outside its detection circle; its loiter orbit from the start came back in at 1.4°,
    // and 3 m of tracking error crossed the circle 72 m early: arrivals 1.2 s apart (1.85 s
    // before the law led into its turns). A loiter from the start now crosses in at 15° or
    // more, as redirected legs do.
    let (_, sim) = flown_voronoi(Family::Mixed, 3301);
    assert!(sim.status.is_ok(), "{}", sim.status);
}

#[test]
fn a_pop_up_entered_before_anyone_detected_it_is_explained_and_the_track_shows_it() {
    // Found by the campaign on seeds 4200..4600 (mixed-4474, Voronoi): P43 appears at 29 s
    // 4.5 m ahead of U3, whose 1001 m sensor range cannot see its 1283 m critical circle;
    // U12 detects it half a second later, when U3 is 25 m inside, and U3 is sent home. The
    // breach was reported unexplained, and U3's track ended at its last sample, outside.
    let (s, sim) = flown_voronoi(Family::Mixed, 4474);
    let status = sim.status.to_string();
    assert!(
        status.contains("P43 was first detected at 29.5 s, when U3 was already inside"),
        "{status}"
    );
    assert!(crate::twin::every_problem_explained(&sim), "{status}");
    // The campaign's own check, from the tracks and events alone, finds it unavoidable too.
    assert!(seen_from_inside(&s, &sim), "{status}");
    let p43 = s.threats().iter().find(|t| t.id.0 == "P43").unwrap();
    let u3 = sim
        .flights
        .iter()
        .find(|f| s.vehicles()[f.vehicle].id.0 == "U3")
        .unwrap();
    let end = *u3.xy_m.last().unwrap();
    assert!(
        end.distance(p43.center_m) < p43.critical_radius_m,
        "U3's track ends {:.1} m from P43's centre",
        end.distance(p43.center_m)
    );
}

#[test]
fn a_member_whose_replanned_paths_all_cut_the_pop_up_turns_away_from_it_first() {
    // Found by the campaign on seeds 4600..5000 (cluttered-4642, Voronoi): U5 detects P31
    // 1008 m away, 407 m outside its critical circle and 26° right of its heading. Every
    // path the rebuilt roadmap offered went right, round the south of P31, and the turn
    // onto it cut 171 m into the critical area. Offers that first turn away (left) at R_min
    // pass north of it.
    let (s, sim) = flown_voronoi(Family::Cluttered, 4642);
    assert_eq!(track_breaches(&s, &sim), Vec::<String>::new());
    assert!(sim.status.is_ok(), "{}", sim.status);
    let p31 = s.threats().iter().find(|t| t.id.0 == "P31").unwrap();
    let u5 = sim
        .flights
        .iter()
        .find(|f| s.vehicles()[f.vehicle].id.0 == "U5")
        .unwrap();
    let north = u5
        .xy_m
        .iter()
        .filter(|p| (p.x - p31.center_m.x).abs() < 200.0)
        .all(|p| p.y > p31.center_m.y);
    assert!(north, "U5 passes P31 on its north side");
}

#[test]
fn a_breach_of_a_known_threat_is_never_explained_as_unseen() {
    // Found by the campaign on seeds 3400..3800 (mixed-3424, Voronoi): P18 appears in the
    // gap U1 is flying into, between the known R1 (212 m to its left) and R11 (350 m to its
    // right); turning either way at its 421 m radius enters one of them, and U1 turns into
    // R11 by 243 m. The status explained that as "R11 was never detected … no path could
    // have avoided it": R11 is known, on the map from the start. (The breach itself stays
    // open: no cheap test proves that no path avoids all three.)
    let (_, sim) = flown_voronoi(Family::Mixed, 3424);
    let status = sim.status.to_string();
    assert!(status.contains("critical area of R11"), "{status}");
    assert!(!status.contains("R11 was never detected"), "{status}");
    assert!(!crate::twin::every_problem_explained(&sim), "{status}");
}

#[test]
fn a_replanning_times_each_distinct_offer_once() {
    // mixed-3356 (seeds 3000..3400): after P12, U1's rebuilt roadmap offered five identical
    // paths, and timing each ran the same stretch programs: 1338 convex programs in one
    // replanning, 622 with each path offered once.
    let (_, sim) = flown_voronoi(Family::Mixed, 3356);
    // No offer could be timed at R_min, and U1, alone for T1, flew the first: too short for
    // the old TOT* even at v_min, it arrived 2 s early. TOT* now moves to what its track
    // allows.
    assert!(sim.status.is_ok(), "{}", sim.status);
    let programs: u64 = sim
        .solver_log
        .iter()
        .filter(|r| r.stage == "simulation" && r.solver == coplan::solve_log::Solver::ClarabelSocp)
        .map(|r| r.calls)
        .sum();
    // The replanning does time its offers (else this test would prove nothing).
    assert!(
        (100..=700).contains(&programs),
        "{programs} convex programs in the replanning"
    );
}

#[test]
fn a_plan_whose_loiter_grazes_the_detection_circle_is_not_reported_ok() {
    // Found by the campaign on seeds 3000..3400 (mixed-3051, Voronoi): U2, 50 m outside its
    // detection circle between it and a threat, was planned an orbit 1.6 m outside the
    // circle, crossed it in flight and arrived 44 s before TOT*. A plan that reports ok must
    // fly ok; with the orbit's tracking margin there is no such orbit, and timing says so.
    let s = generate(Family::Mixed, 3051);
    let p = plan(&s, Method::Voronoi);
    if p.ok() {
        let sim = coplan::sim::simulate(&s, &p);
        assert!(sim.status.is_ok(), "{}", sim.status);
    } else {
        assert!(p.status().to_string().contains("U2"), "{}", p.status());
    }
}
