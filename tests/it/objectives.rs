//! `coplan objectives`: every objective optimal and best on its own measure against every
//! other objective's assignment; the satisficing range against enumeration; the timing stage
//! keeping the assignment's paths when asked; the metrics recomputed from the paths.

use crate::assign::{evaluate, for_each_choice, random_problem_of};
use crate::support::xorshift;
use coplan::assign::{AssignProblem, AssignStatus, assign};
use coplan::generator::{Family, generate_sized};
use coplan::objectives::{FrontPoint, Kind, compare, dominates, front, largest_q, terms};
use coplan::plan::{generate_candidates, plan};
use coplan::scenario::{AssignOptions, Method, TargetIx};

/// Acceptability and rejectability of `choice` written out from their definitions (the
/// rewards and the costs of the weighted objective), independently of the library.
fn sides(p: &AssignProblem, o: &AssignOptions, choice: &[Option<usize>]) -> (f64, f64) {
    let (w, sc) = (&o.weights, p.scales());
    let mut a = 0.0;
    for (j, t) in p.targets.iter().enumerate() {
        let n = choice
            .iter()
            .flatten()
            .filter(|&&i| p.options[i].target == TargetIx(j))
            .count();
        if n > 0 {
            a += w.targets * t.priority / sc.priority;
            a += w.vehicles * (1..=n).map(|r| 1.0 / r as f64).sum::<f64>();
        }
    }
    let r = choice
        .iter()
        .flatten()
        .map(|&i| {
            let op = &p.options[i];
            w.length * op.length_m / sc.length + w.exposure * op.exposure / sc.exposure
        })
        .sum();
    (a, r)
}

/// The measure an objective minimises, of any choice; None where the choice breaks that
/// objective's rows (team sizes, windows, and A ≥ q·R for satisficing).
fn measure(p: &AssignProblem, o: &AssignOptions, choice: &[Option<usize>]) -> Option<f64> {
    if let Some(q) = o.satisficing {
        let (a, r) = sides(p, o, choice);
        if a < q * r - 1e-9 * a.abs().max(1.0) {
            return None;
        }
    }
    evaluate(p, o, choice)
}

#[test]
fn every_objective_is_optimal_and_best_on_its_own_measure_on_60_random_scenarios() {
    let mut compared = 0;
    for seed in 0..60u64 {
        let vehicles = 3 + (seed % 6) as u32;
        let s = generate_sized(Family::Teams, Some(vehicles), 7100 + seed).unwrap();
        let method = if seed % 10 == 0 {
            Method::Field
        } else {
            Method::Voronoi
        };
        let set = generate_candidates(&s, method);
        if set.candidates.is_empty() {
            continue;
        }
        let p = AssignProblem::from_candidates(&s, &set.candidates);
        let c = compare(&s, &set.candidates, None);
        assert!(c.runs.len() >= 4, "seed {seed}: {} runs", c.runs.len());
        compared += each_best_on_its_own_measure(&p, &c, &format!("seed {seed}"));
    }
    assert!(compared > 600, "only {compared} comparisons were made");
}

/// Checks that every run of `c` is optimal (or infeasible), that its reported objective is its
/// choice's measure, and that no other run's assignment meeting its rows measures less;
/// returns the comparisons made.
fn each_best_on_its_own_measure(
    p: &AssignProblem,
    c: &coplan::objectives::Comparison,
    what: &str,
) -> usize {
    let mut compared = 0;
    for mine in &c.runs {
        if mine.assignment.status == AssignStatus::Infeasible {
            continue;
        }
        let label = mine.kind.label();
        assert_eq!(
            mine.assignment.status,
            AssignStatus::Optimal,
            "{what}: {label} not optimal"
        );
        let own = measure(p, &mine.options, &mine.assignment.chosen)
            .unwrap_or_else(|| panic!("{what}: {label} breaks its own rows"));
        assert!(
            (own - mine.assignment.objective).abs() <= 1e-6 * own.abs().max(1.0),
            "{what}: {label} reports {} but its choice measures {own}",
            mine.assignment.objective
        );
        for other in &c.runs {
            if let Some(theirs) = measure(p, &mine.options, &other.assignment.chosen) {
                compared += 1;
                assert!(
                    theirs >= own - 1e-6 * own.abs().max(1.0),
                    "{what}: {}'s assignment beats {label} on its own measure: {theirs} < {own}",
                    other.kind.label()
                );
            }
        }
    }
    compared
}

#[test]
fn the_largest_satisficing_level_equals_enumeration() {
    // Dinkelbach's q_max against max A/R over every assignment, on random problems where
    // the targets need not all be attacked (so A varies).
    let mut next = xorshift(0x0b1e_c71e);
    let (mut checked, mut moved) = (0, 0);
    for case in 0..200 {
        let p = random_problem_of(&mut next, 5, 3);
        let o = AssignOptions {
            attack_all: case % 2 == 0,
            timing: case % 3 != 0,
            ..AssignOptions::default()
        };
        let weighted = assign(&p, &o);
        if weighted.status != AssignStatus::Optimal {
            continue;
        }
        let start = terms(&p, &o.weights, &weighted.chosen).ratio();
        if !start.is_finite() {
            continue;
        }
        let best = best_ratio(&p, &o);
        let q = largest_q(&p, &o, start).expect("a finite ratio has a largest q");
        assert!(
            (q - best).abs() <= 1e-7 * best.max(1.0),
            "case {case}: Dinkelbach {q} vs enumeration {best}"
        );
        checked += 1;
        moved += usize::from(q > start * (1.0 + 1e-9));
    }
    assert!(checked > 80, "only {checked} cases checked");
    assert!(
        moved > 20,
        "q_max above the weighted optimum's ratio in only {moved} of {checked} cases"
    );
}

/// max A/R over every feasible choice (A/R with R = 0 left out), by enumeration.
fn best_ratio(p: &AssignProblem, o: &AssignOptions) -> f64 {
    let mut best = f64::NEG_INFINITY;
    for_each_feasible(p, o, |choice| {
        let (a, r) = sides(p, o, choice);
        if r > 0.0 {
            best = best.max(a / r);
        }
    });
    best
}

/// Calls `f` with every choice (an option or none per vehicle) that meets `o`'s rows.
fn for_each_feasible(p: &AssignProblem, o: &AssignOptions, mut f: impl FnMut(&[Option<usize>])) {
    for_each_choice(p, |choice| {
        if evaluate(p, o, choice).is_some() {
            f(choice);
        }
    });
}

#[test]
fn a_satisficing_level_above_the_largest_is_infeasible_and_says_which_is() {
    let s = coplan::Scenario::load(std::path::Path::new("problems/two_targets.toml")).unwrap();
    let set = generate_candidates(&s, Method::Voronoi);
    let first = compare(&s, &set.candidates, None);
    let q_max = first.scale.q_max.expect("two_targets has a largest q");
    let c = compare(&s, &set.candidates, Some(&[q_max * 0.5, q_max * 1.01]));
    assert_eq!(c.infeasible_q, vec![q_max * 1.01]);
    let md = coplan::report::objectives_md(&s, &c);
    assert!(
        md.contains(&format!("the largest feasible q is {q_max:.6}")),
        "{md}"
    );
    // Below q_w the row does not bind: the weighted answer.
    let low = c
        .runs
        .iter()
        .find(|r| r.kind == Kind::Satisficing(q_max * 0.5))
        .unwrap();
    assert_eq!(low.assignment.chosen, c.runs[0].assignment.chosen);
}

#[test]
fn keep_assigned_paths_flies_what_the_assignment_chose() {
    // On every shipped problem and a few generated ones: with the option, every member flies
    // its assigned candidate (or the report says why not); without it, the choices record
    // every difference with a reason.
    let mut files: Vec<coplan::Scenario> = ["paper", "two_targets", "corridor", "obstacle"]
        .iter()
        .map(|n| {
            coplan::Scenario::load(std::path::Path::new(&format!("problems/{n}.toml"))).unwrap()
        })
        .collect();
    files.extend((0..4).map(|seed| generate_sized(Family::Teams, Some(6), 300 + seed).unwrap()));
    let mut differed = 0;
    for s in files {
        for method in [Method::Field, Method::Voronoi] {
            let free = plan(&s, method);
            for c in free.choices(&s) {
                if c.assigned.is_some() && c.flown.is_some() && c.assigned != c.flown {
                    differed += 1;
                    assert!(c.reason.is_some(), "{}: {c:?}", s.name());
                }
            }
            let mut file = s.file().clone();
            file.planner.timing.keep_assigned_paths = true;
            let kept_s = coplan::Scenario::new(file, s.name()).unwrap();
            let kept = plan(&kept_s, method);
            for c in kept.choices(&kept_s) {
                if c.flown.is_some() {
                    assert!(
                        c.assigned == c.flown
                            || c.reason.as_deref().is_some_and(|r| r
                                .contains("keep_assigned_paths")
                                || r.contains("dropped")),
                        "{} {method:?}: {c:?}",
                        s.name()
                    );
                }
            }
        }
    }
    assert!(
        differed > 0,
        "timing never re-picked: the test lost its point"
    );
}

#[test]
fn plan_metrics_match_an_independent_computation_from_the_paths() {
    let s = coplan::Scenario::load(std::path::Path::new("problems/two_targets.toml")).unwrap();
    for method in [Method::Field, Method::Voronoi] {
        let p = plan(&s, method);
        let m = coplan::metrics::plan_metrics(&s, &p.teams);
        let members: Vec<_> = p.teams.iter().flat_map(|t| &t.members).collect();
        let length: f64 = members
            .iter()
            .map(|mm| {
                mm.path
                    .points
                    .windows(2)
                    .map(|w| ((w[1].x - w[0].x).powi(2) + (w[1].y - w[0].y).powi(2)).sqrt())
                    .sum::<f64>()
            })
            .sum();
        assert!((m.total_length_m - length).abs() < 1e-6, "{method:?}");
        // Clearance from the critical discs: the smallest point-to-segment distance to any
        // known threat's centre, less its radius, over every path up to its entry point.
        for (team, tm) in p.teams.iter().zip(&m.teams) {
            let circle = s.targets()[team.target].detection_circle();
            for (mm, mt) in team.members.iter().zip(&tm.members) {
                let to_entry = mm.path.split_at_entry(&circle).0;
                let mut best = f64::INFINITY;
                for t in s.known_threats() {
                    for w in to_entry.points.windows(2) {
                        let (a, b, c) = (w[0], w[1], t.center_m);
                        let (dx, dy) = (b.x - a.x, b.y - a.y);
                        let len2 = dx * dx + dy * dy;
                        let u = if len2 > 0.0 {
                            (((c.x - a.x) * dx + (c.y - a.y) * dy) / len2).clamp(0.0, 1.0)
                        } else {
                            0.0
                        };
                        let (px, py) = (a.x + u * dx, a.y + u * dy);
                        let d =
                            ((c.x - px).powi(2) + (c.y - py).powi(2)).sqrt() - t.critical_radius_m;
                        best = best.min(d);
                    }
                }
                let got = mt.clearance_critical_m.unwrap_or(f64::INFINITY);
                assert!(
                    (got - best).abs() < 1e-6,
                    "{method:?} {}: {got} vs {best}",
                    mt.vehicle
                );
                assert!(got > 0.0, "a flown path enters a critical area");
                // Flight time from the path to its entry point and the member's speed.
                let to_entry_m: f64 = to_entry
                    .points
                    .windows(2)
                    .map(|w| ((w[1].x - w[0].x).powi(2) + (w[1].y - w[0].y).powi(2)).sqrt())
                    .sum();
                let flight = to_entry_m / mm.speed_mps;
                assert!(
                    (mt.flight_time_s - flight).abs() < 1e-6 * flight,
                    "{method:?} {}: {} vs {flight}",
                    mt.vehicle,
                    mt.flight_time_s
                );
            }
            let arrivals: Vec<f64> = team.members.iter().map(|mm| mm.arrival_s).collect();
            let spread = arrivals.iter().cloned().fold(f64::MIN, f64::max)
                - arrivals.iter().cloned().fold(f64::MAX, f64::min);
            assert!((tm.arrival_spread_s - spread).abs() < 1e-9);
        }
    }
}

#[test]
fn no_assignment_dominates_a_front_point_on_random_instances() {
    // Brute force over every assignment of small random problems: no feasible assignment is
    // better in (total length, total exposure, reward) than a reported point, and the
    // reported points do not dominate one another.
    // The second stream found a weighted point (length weight 1) tied in length with an
    // assignment of less exposure, before each point was polished by Benson's test: the
    // MILP's tie-breaking tolerance had swallowed the 10⁻⁴ exposure weight.
    let (mut points, mut instances) = (0, 0);
    for (stream, seed) in [0xf0_0f_f0u64, 0x0abc_0ff1].into_iter().enumerate() {
        let mut next = xorshift(seed);
        for case in 120 * stream..120 * (stream + 1) {
            let mut p = random_problem_of(&mut next, 5, 2);
            // Continuous exposures, so that the front has more than one point.
            for o in &mut p.options {
                o.exposure = (next() % 1000) as f64 / 100.0;
            }
            let o = AssignOptions {
                attack_all: case % 2 == 0,
                ..AssignOptions::default()
            };
            let f = front(&p, &o, 6);
            if f.is_empty() {
                continue;
            }
            instances += 1;
            points += f.len();
            for (i, a) in f.iter().enumerate() {
                for (j, b) in f.iter().enumerate() {
                    assert!(
                        i == j || !dominates(a, b),
                        "case {case}: reported points {i} and {j}"
                    );
                }
            }
            for_each_feasible(&p, &o, |choice| {
                let sum = |g: fn(&coplan::assign::AssignOption) -> f64| -> f64 {
                    choice.iter().flatten().map(|&i| g(&p.options[i])).sum()
                };
                let any = FrontPoint {
                    how: String::new(),
                    chosen: choice.to_vec(),
                    length_m: sum(|x| x.length_m),
                    exposure: sum(|x| x.exposure),
                    reward: sides(&p, &o, choice).0,
                };
                for r in &f {
                    assert!(
                        !dominates(&any, r),
                        "case {case}: {choice:?} dominates the front point {} ({:?})",
                        r.how,
                        r.chosen
                    );
                }
            });
        }
    }
    assert!(instances > 100, "only {instances} instances had a front");
    assert!(
        points > 2 * instances,
        "{points} points on {instances} fronts: too few to test"
    );
}

#[test]
fn an_interval_is_students() {
    use coplan::objectives::Interval;
    let i = Interval::of(&[1.0, 2.0, 3.0, 4.0]);
    // mean 2.5, s = √(5/3), t(0.975, 3) = 3.182: 3.182·s/2.
    assert!((i.mean - 2.5).abs() < 1e-12);
    assert!((i.half_width - 3.182 * (5.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-9);
    assert_eq!(Interval::of(&[7.0]).half_width, 0.0);
}

#[test]
fn the_folder_aggregate_recomputes_from_the_runs() {
    use coplan::objectives::{MEASURES, aggregate, measure};
    let items: Vec<(String, coplan::objectives::Comparison)> = (0..8)
        .map(|seed| {
            let s = generate_sized(Family::Teams, Some(5), 900 + seed).unwrap();
            let set = generate_candidates(&s, Method::Voronoi);
            (s.name().to_owned(), compare(&s, &set.candidates, None))
        })
        .collect();
    let a = aggregate(&items);
    assert_eq!(a.instances.len() + a.skipped.len(), items.len());
    assert!(a.instances.len() >= 5, "{:?}", a.skipped);
    let counted: Vec<&coplan::objectives::Comparison> = items
        .iter()
        .filter(|(n, _)| a.instances.contains(n))
        .map(|(_, c)| c)
        .collect();
    for (o, summary) in a.objectives.iter().enumerate() {
        for k in 0..MEASURES.len() {
            let pick = |c: &coplan::objectives::Comparison, i: usize| {
                // The three objective functions, then the last satisficing level.
                let r = if i < 3 {
                    &c.runs[i]
                } else {
                    c.runs.last().unwrap()
                };
                measure(r, k).unwrap()
            };
            let v: Vec<f64> = counted.iter().map(|c| pick(c, o)).collect();
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            assert!((summary.mean[k].mean - mean).abs() < 1e-9 * mean.abs().max(1.0));
            let d: Vec<f64> = counted.iter().map(|c| pick(c, o) - pick(c, 0)).collect();
            let dm = d.iter().sum::<f64>() / d.len() as f64;
            assert!((summary.vs_weighted[k].mean - dm).abs() < 1e-9 * dm.abs().max(1.0));
            let best = counted
                .iter()
                .filter(|c| {
                    (0..4).all(|j| pick(c, o) <= pick(c, j) + 1e-9 * pick(c, j).abs().max(1.0))
                })
                .count() as f64
                / counted.len() as f64;
            assert!(
                (summary.best_share[k] - best).abs() < 1e-12,
                "{} {k}",
                summary.objective
            );
        }
    }
}

#[test]
fn objectives_cli_writes_every_objective_optimal_and_the_front() {
    use crate::cli::{coplan, tempdir};
    use crate::support::{problem, report_of};
    let dir = tempdir();
    coplan()
        .args([
            "objectives",
            "problems/two_targets.toml",
            "--method",
            "voronoi",
        ])
        .args(["--sweep", "length,exposure", "--steps", "5", "-o"])
        .arg(&dir)
        .assert()
        .success();
    let report = report_of(&dir, Some(&problem("two_targets.toml")));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("objectives.json")).unwrap())
            .unwrap();
    let runs = json["runs"].as_array().unwrap();
    let names: Vec<&str> = runs
        .iter()
        .map(|r| r["objective"].as_str().unwrap())
        .collect();
    assert_eq!(&names[..3], ["weighted", "minmax-length", "minmax-arrival"]);
    assert!(names[3].starts_with("satisficing q="), "{names:?}");
    for r in runs {
        assert_eq!(r["status"], "optimal", "{}", r["objective"]);
        assert_eq!(r["timed"], true);
    }
    assert_eq!(json["coplan_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(json["scenario_sha256"].as_str().unwrap().len(), 64);
    let md = std::fs::read_to_string(report.join("objectives.md")).unwrap();
    assert!(
        md.contains("| minmax-arrival |") && md.contains("## Satisficing"),
        "{md}"
    );
    let front: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("front.json")).unwrap()).unwrap();
    assert!(!front["front"].as_array().unwrap().is_empty());
    for f in ["objectives.svg", "front.svg"] {
        roxmltree::Document::parse(&std::fs::read_to_string(report.join(f)).unwrap()).unwrap();
    }
}

#[test]
fn objectives_cli_aggregates_a_folder() {
    use crate::cli::{coplan, tempdir};
    let scenarios = tempdir();
    for seed in 0..4 {
        let s = generate_sized(Family::Teams, Some(4), 40 + seed).unwrap();
        std::fs::write(
            scenarios.join(format!("t{seed}.toml")),
            toml::to_string(s.file()).unwrap(),
        )
        .unwrap();
    }
    let out = tempdir();
    coplan()
        .arg("objectives")
        .arg(&scenarios)
        .args(["--method", "voronoi", "-o"])
        .arg(&out)
        .assert()
        .success();
    let name = scenarios
        .file_name()
        .unwrap()
        .to_string_lossy()
        .into_owned();
    let summary = out.join(format!("{name}-objectives"));
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(summary.join("objectives-summary.json")).unwrap(),
    )
    .unwrap();
    let a = &json["aggregate"];
    let counted = a["instances"].as_array().unwrap().len();
    assert_eq!(counted + a["skipped"].as_array().unwrap().len(), 4);
    assert_eq!(a["objectives"].as_array().unwrap().len(), 4);
    let md = std::fs::read_to_string(summary.join("objectives-summary.md")).unwrap();
    assert!(md.contains("| weighted |"), "{md}");
}

#[test]
fn bad_override_and_sweep_flags_are_named() {
    use crate::cli::coplan;
    for (args, needle) in [
        (vec!["plan", "--lambda", "1.5"], "--lambda 1.5"),
        (vec!["compare", "--lambdas", "0,2"], "--lambdas"),
        (vec!["objectives", "--sweep", "length,time"], "--sweep"),
        (vec!["objectives", "--q", "-1"], "--q"),
        (vec!["assign", "--weights", "1,1"], "--weights"),
        (vec!["plan", "--satisficing", "nan"], "--satisficing"),
    ] {
        let out = coplan().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn two_targets_and_a_ten_by_three_scenario_get_every_objective_optimal_and_best_on_its_own() {
    let s = generate_sized(Family::Teams, Some(10), 0).unwrap();
    assert_eq!((s.vehicles().len(), s.targets().len()), (10, 3));
    for method in [Method::Field, Method::Voronoi] {
        let set = generate_candidates(&s, method);
        let c = compare(&s, &set.candidates, None);
        for r in &c.runs {
            assert!(
                r.ok(),
                "{method:?} {}: {}",
                r.kind.label(),
                r.assignment.status.as_str()
            );
        }
    }
}

#[test]
fn the_lambda_sweep_replans_at_each_lambda_and_never_reports_tot_before_the_earliest() {
    // At λ = 0 the Voronoi plan's redirected entry points once made TOT* (402.3 s) earlier
    // than the "earliest possible" TOT on the candidates (404.2 s): the earliest now counts
    // the flown paths too.
    let s = coplan::Scenario::paper().unwrap();
    let points = coplan::sweep::lambda_sweep(&s, &[0.0, 0.5, 1.0]).unwrap();
    for p in &points {
        for m in &p.methods {
            assert!(m.ok, "λ {} {}", p.lambda, m.method);
            for (tot, earliest) in m.tot_s.iter().zip(&m.earliest_tot_s) {
                let (tot, earliest) = (tot.unwrap(), earliest.unwrap());
                assert!(
                    earliest <= tot + 1e-9,
                    "λ {} {}: {earliest} > {tot}",
                    p.lambda,
                    m.method
                );
            }
        }
    }
    // The sweep's λ = 0.5 is the scenario's own λ: the same plans as `plan`.
    for (m, method) in points[1]
        .methods
        .iter()
        .zip([Method::Field, Method::Voronoi])
    {
        let direct = plan(&s, method);
        assert_eq!(
            m.tot_s,
            direct.teams.iter().map(|t| t.tot_s).collect::<Vec<_>>()
        );
        assert!((m.total_length_m - direct.flown_length_m()).abs() < 1e-9);
    }
}

#[test]
fn the_objectives_suite_manifest_loads_with_one_configuration_per_objective() {
    let path = std::path::Path::new("problems/suite/objectives.toml");
    let suite = coplan::suite::Suite::load(path).unwrap();
    let runs = suite.runs();
    assert_eq!(runs.len(), 36 * 4);
    let names: Vec<&str> = suite
        .manifest
        .configurations
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(
        names,
        [
            "weighted",
            "minmax-length",
            "minmax-arrival",
            "weighted-kept"
        ]
    );
}

#[test]
fn a_team_too_crowded_to_spread_is_capped_and_the_assignment_solved_again() {
    // The objectives suite's teams-25-2 under min-max arrival: 13 members for T1, whose
    // entry points could not be spread 20° apart, failed the plan; the assignment is now
    // solved again with the team capped until the timing stage can spread it. (Since
    // redirections may follow the approach ring, 13 entries 20° apart can be reached there;
    // at 30° apart no circle holds 13, so the cap is still what makes the plan.)
    let s = generate_sized(Family::Teams, Some(25), 2).unwrap();
    let mut file = s.file().clone();
    file.planner.assign.objective = coplan::scenario::Objective::MinmaxArrival;
    file.planner.timing.entry_separation_deg = 30.0;
    let s = coplan::Scenario::new(file, s.name()).unwrap();
    let p = plan(&s, Method::Voronoi);
    assert!(p.ok(), "{}", p.status());
    let assign = p
        .stages
        .iter()
        .find(|st| st.name == coplan::plan::StageName::Assign)
        .unwrap();
    assert!(
        assign
            .notes
            .iter()
            .any(|n| n.contains("the teams capped: T1 from 13 to")),
        "{:?}",
        assign.notes
    );
    for t in &p.teams {
        let target = &s.targets()[t.target];
        assert!(t.members.len() as u32 >= target.team_min);
    }
}
