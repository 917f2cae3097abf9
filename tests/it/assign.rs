//! The assignment MILP against brute-force enumeration and the Hungarian algorithm; statuses;
//! weights moving the answer the way the objective says; the MPS export.

use crate::support::xorshift;
use coplan::assign::{
    AssignOption, AssignProblem, AssignStatus, AssignTarget, BnbSettings, BnbStatus,
    FailureInjection, assign, branch_and_bound, build, to_mps,
};
use coplan::scenario::{AssignOptions, AssignWeights, MilpSolver, Objective, TargetIx, VehicleIx};

/// A random instance: 2–6 vehicles, 1–3 targets, 0–3 candidates per pair; lengths drawn from
/// a small set so exact ties are common.
fn random_problem(next: &mut impl FnMut() -> u64) -> AssignProblem {
    random_problem_of(next, 6, 3)
}

/// A random instance of 2–`max_vehicles` vehicles and 1–`max_targets` targets.
pub fn random_problem_of(
    next: &mut impl FnMut() -> u64,
    max_vehicles: u64,
    max_targets: u64,
) -> AssignProblem {
    let vehicles = 2 + (next() % (max_vehicles - 1)) as usize;
    let n_targets = 1 + (next() % max_targets) as usize;
    let mut targets: Vec<AssignTarget> = (0..n_targets)
        .map(|_| {
            let team_min = 1 + (next() % 2) as u32;
            AssignTarget {
                priority: 1.0 + (next() % 3) as f64,
                team_min,
                team_max: team_min + (next() % 3) as u32,
                excluded: Vec::new(),
            }
        })
        .collect();
    let mut options = Vec::new();
    for v in 0..vehicles {
        for t in 0..n_targets {
            for _ in 0..(next() % 4) {
                let length_m = 1000.0 * (10 + next() % 6) as f64;
                let depart = 20.0 * (next() % 3) as f64;
                options.push(AssignOption {
                    vehicle: VehicleIx(v),
                    target: TargetIx(t),
                    length_m,
                    exposure: (next() % 4) as f64,
                    window_s: [depart + length_m / 80.0, depart + length_m / 50.0],
                });
            }
        }
    }
    // Every other target keeps U1 and U2 from being teamed there (no draws from `next`, so
    // the rest of each instance is as before).
    for (t, target) in targets.iter_mut().enumerate() {
        if (vehicles + t) % 2 == 0 {
            target.excluded.push(vec![VehicleIx(0), VehicleIx(1)]);
        }
    }
    AssignProblem {
        vehicles,
        targets,
        options,
    }
}

/// The `case`-th instance of a random campaign: with and without attack-all and timing.
fn random_case(
    next: &mut impl FnMut() -> u64,
    case: u64,
    objective: Objective,
) -> (AssignProblem, AssignOptions) {
    let p = random_problem(next);
    let opts = AssignOptions {
        objective,
        attack_all: case % 3 != 0,
        timing: case % 4 != 0,
        ..AssignOptions::default()
    };
    (p, opts)
}

/// The objective of one choice per vehicle (None: not sent), or None when infeasible —
/// written from the model's definition, independently of the MILP.
pub fn evaluate(p: &AssignProblem, o: &AssignOptions, choice: &[Option<usize>]) -> Option<f64> {
    let (w, sc) = (&o.weights, p.scales());
    let mut total = 0.0;
    for (j, t) in p.targets.iter().enumerate() {
        let members: Vec<&AssignOption> = choice
            .iter()
            .flatten()
            .map(|&i| &p.options[i])
            .filter(|op| op.target == TargetIx(j))
            .collect();
        let n = members.len() as u32;
        if n == 0 {
            if o.attack_all {
                return None;
            }
            continue;
        }
        if n < t.team_min || n > t.team_max {
            return None;
        }
        let teamed =
            |set: &Vec<VehicleIx>| set.iter().all(|v| members.iter().any(|m| m.vehicle == *v));
        if t.excluded.iter().any(teamed) {
            return None;
        }
        let (lo, hi) = members.iter().fold((f64::MIN, f64::MAX), |(l, h), m| {
            (l.max(m.window_s[0]), h.min(m.window_s[1]))
        });
        if o.timing && lo > hi {
            return None;
        }
        total -= w.vehicles * (1..=n).map(|r| 1.0 / f64::from(r)).sum::<f64>();
        total -= w.targets * t.priority / sc.priority;
    }
    for &i in choice.iter().flatten() {
        total += w.exposure * p.options[i].exposure / sc.exposure;
    }
    let values = choice.iter().flatten().map(|&i| match o.objective {
        Objective::Weighted | Objective::MinmaxLength => p.options[i].length_m / sc.length,
        Objective::MinmaxArrival => p.options[i].window_s[0] / sc.arrival,
    });
    total += w.length
        * match o.objective {
            Objective::Weighted => values.sum::<f64>(),
            _ => values.fold(0.0, f64::max),
        };
    Some(total)
}

/// The best objective over every choice, by enumeration.
pub fn brute_force(p: &AssignProblem, o: &AssignOptions) -> Option<f64> {
    let mut best: Option<f64> = None;
    for_each_choice(p, |choice| {
        if let Some(val) = evaluate(p, o, choice) {
            best = Some(best.map_or(val, |b: f64| b.min(val)));
        }
    });
    best
}

/// Calls `f` with every choice of at most one option per vehicle (None: not sent).
pub fn for_each_choice(p: &AssignProblem, mut f: impl FnMut(&[Option<usize>])) {
    let per_vehicle: Vec<Vec<Option<usize>>> = (0..p.vehicles)
        .map(|v| {
            std::iter::once(None)
                .chain(
                    (0..p.options.len())
                        .filter(|&i| p.options[i].vehicle == VehicleIx(v))
                        .map(Some),
                )
                .collect()
        })
        .collect();
    let mut idx = vec![0usize; p.vehicles];
    loop {
        let choice: Vec<Option<usize>> = idx
            .iter()
            .enumerate()
            .map(|(v, &k)| per_vehicle[v][k])
            .collect();
        f(&choice);
        let mut v = 0;
        loop {
            if v == p.vehicles {
                return;
            }
            idx[v] += 1;
            if idx[v] < per_vehicle[v].len() {
                break;
            }
            idx[v] = 0;
            v += 1;
        }
    }
}

#[test]
fn equals_brute_force_on_300_random_instances() {
    let mut next = xorshift(0x5eed_0001);
    let mut infeasible = 0;
    for case in 0..300 {
        let (p, opts) = random_case(&mut next, case, Objective::Weighted);
        let a = assign(&p, &opts);
        match brute_force(&p, &opts) {
            None => {
                infeasible += 1;
                assert_eq!(a.status, AssignStatus::Infeasible, "case {case}: {p:?}");
            }
            Some(best) => {
                assert_eq!(a.status, AssignStatus::Optimal, "case {case}");
                assert!(
                    (a.objective - best).abs() <= 1e-3,
                    "case {case}: MILP {} vs brute force {best}",
                    a.objective
                );
                let chosen_value =
                    evaluate(&p, &opts, &a.chosen).expect("the MILP's choice is feasible");
                assert!(
                    (chosen_value - a.objective).abs() <= 1e-6,
                    "case {case}: reported {} vs its own choice {chosen_value}",
                    a.objective
                );
            }
        }
    }
    assert!(
        infeasible > 10 && infeasible < 200,
        "{infeasible} infeasible cases: the generator lost its variety"
    );
}

#[test]
fn min_max_objectives_by_threshold_search_equal_brute_force_and_the_plain_search() {
    // The threshold search (exact by its interval proofs) against enumeration and against the
    // plain branch and bound on the bottleneck model, on 300 instances of each objective.
    let mut next = xorshift(0x5eed_0b07);
    for objective in [Objective::MinmaxLength, Objective::MinmaxArrival] {
        let mut feasible = 0;
        for case in 0..300 {
            let (p, opts) = random_case(&mut next, case, objective);
            let a = assign(&p, &opts);
            let plain = branch_and_bound(&build(&p, &opts).milp, &BnbSettings::default());
            match brute_force(&p, &opts) {
                None => {
                    assert_eq!(a.status, AssignStatus::Infeasible, "{objective:?} {case}");
                    assert_eq!(plain.status, BnbStatus::Infeasible, "{objective:?} {case}");
                }
                Some(best) => {
                    feasible += 1;
                    assert_eq!(a.status, AssignStatus::Optimal, "{objective:?} {case}");
                    assert!(
                        (a.objective - best).abs() <= 1e-6 * best.abs().max(1.0),
                        "{objective:?} {case}: threshold {} vs brute force {best}",
                        a.objective
                    );
                    assert!(
                        (plain.objective - best).abs() <= 1e-6 * best.abs().max(1.0),
                        "{objective:?} {case}: plain {} vs brute force {best}",
                        plain.objective
                    );
                    let own = evaluate(&p, &opts, &a.chosen).expect("its choice is feasible");
                    assert!((own - a.objective).abs() <= 1e-6, "{objective:?} {case}");
                }
            }
        }
        assert!(feasible > 100, "{objective:?}: {feasible} feasible cases");
    }
}

#[test]
fn node_lps_that_fail_at_random_never_give_a_wrong_optimal() {
    // The search used to drop a node whose LP failed (`_ => continue`) and could still end
    // "optimal". Failing 20–60 % of the node LPs at random, every "optimal" must equal brute
    // force, "infeasible" must be true, and the bound must never pass the true optimum.
    let mut next = xorshift(0x5eed_0013);
    let (mut unsettled, mut optimal) = (0, 0);
    for case in 0..300 {
        let (p, opts) = random_case(&mut next, case, Objective::Weighted);
        let best = brute_force(&p, &opts);
        let milp = build(&p, &opts).milp;
        let settings = BnbSettings {
            inject_failures: Some(FailureInjection {
                seed: case,
                rate: [0.2, 0.4, 0.6][case as usize % 3],
            }),
            ..BnbSettings::default()
        };
        let r = branch_and_bound(&milp, &settings);
        unsettled += usize::from(r.unresolved > 0);
        match (r.status, best) {
            (BnbStatus::Optimal, Some(b)) => {
                optimal += 1;
                assert_eq!(r.unresolved, 0, "case {case}");
                assert!(
                    (r.objective - b).abs() <= 1e-3,
                    "case {case}: {} vs {b}",
                    r.objective
                );
            }
            (BnbStatus::Optimal, None) => panic!("case {case}: optimal on an infeasible problem"),
            (BnbStatus::Infeasible, Some(b)) => panic!("case {case}: infeasible, optimum {b}"),
            (BnbStatus::FeasibleAtLimit, Some(b)) => {
                assert!(r.unresolved > 0, "case {case}: no limit was reached");
                assert!(r.objective >= b - 1e-3, "case {case}: beats brute force");
                assert!(
                    r.bound <= b + 1e-3,
                    "case {case}: bound {} above {b}",
                    r.bound
                );
            }
            (BnbStatus::FeasibleAtLimit, None) => panic!("case {case}: a point on nothing"),
            (_, Some(b)) => assert!(r.bound <= b + 1e-3, "case {case}: bound {}", r.bound),
            _ => {}
        }
    }
    // The injection must bite, and must not make every search fail.
    assert!(
        unsettled >= 10 && optimal > 50,
        "{unsettled} unsettled, {optimal} optimal"
    );
}

#[test]
fn equals_kuhn_munkres_on_200_one_to_one_instances() {
    let mut next = xorshift(0x5eed_0002);
    for case in 0..200 {
        let n = 2 + (next() % 5) as usize;
        let costs: Vec<Vec<i64>> = (0..n)
            .map(|_| (0..n).map(|_| 100 + (next() % 900) as i64).collect())
            .collect();
        let options = (0..n)
            .flat_map(|v| (0..n).map(move |t| (v, t)))
            .map(|(v, t)| AssignOption {
                vehicle: VehicleIx(v),
                target: TargetIx(t),
                length_m: costs[v][t] as f64,
                exposure: 0.0,
                window_s: [0.0, 1.0],
            })
            .collect();
        let targets = (0..n)
            .map(|_| AssignTarget {
                priority: 1.0,
                team_min: 1,
                team_max: 1,
                excluded: Vec::new(),
            })
            .collect();
        let p = AssignProblem {
            vehicles: n,
            targets,
            options,
        };
        let opts = AssignOptions {
            weights: AssignWeights {
                length: 1.0,
                exposure: 0.0,
                vehicles: 0.0,
                targets: 10.0,
            },
            timing: false,
            ..AssignOptions::default()
        };
        let a = assign(&p, &opts);
        assert_eq!(a.status, AssignStatus::Optimal);
        let ours: i64 = a
            .chosen
            .iter()
            .map(|c| p.options[c.unwrap()].length_m as i64)
            .sum();
        let m = pathfinding::matrix::Matrix::from_rows(costs.clone()).unwrap();
        let (hungarian, _) = pathfinding::kuhn_munkres::kuhn_munkres_min(&m);
        assert_eq!(ours, hungarian, "case {case}: {costs:?}");
    }
}

fn option(
    vehicle: usize,
    target: usize,
    length_m: f64,
    exposure: f64,
    window_s: [f64; 2],
) -> AssignOption {
    AssignOption {
        vehicle: VehicleIx(vehicle),
        target: TargetIx(target),
        length_m,
        exposure,
        window_s,
    }
}

#[test]
fn infeasible_instances_are_a_status() {
    // team_min larger than the fleet.
    let p = AssignProblem {
        vehicles: 3,
        targets: vec![AssignTarget {
            priority: 1.0,
            team_min: 4,
            team_max: 5,
            excluded: Vec::new(),
        }],
        options: (0..3)
            .map(|v| option(v, 0, 10_000.0, 1.0, [125.0, 200.0]))
            .collect(),
    };
    assert_eq!(
        assign(&p, &AssignOptions::default()).status,
        AssignStatus::Infeasible
    );
    // Windows that cannot meet.
    let p = AssignProblem {
        vehicles: 2,
        targets: vec![AssignTarget {
            priority: 1.0,
            team_min: 2,
            team_max: 2,
            excluded: Vec::new(),
        }],
        options: vec![
            option(0, 0, 8000.0, 1.0, [100.0, 120.0]),
            option(1, 0, 16_000.0, 1.0, [200.0, 220.0]),
        ],
    };
    assert_eq!(
        assign(&p, &AssignOptions::default()).status,
        AssignStatus::Infeasible
    );
    // The same without timing is feasible.
    let no_timing = AssignOptions {
        timing: false,
        ..AssignOptions::default()
    };
    assert_eq!(assign(&p, &no_timing).status, AssignStatus::Optimal);
}

fn totals(p: &AssignProblem, a: &coplan::assign::Assignment) -> (f64, usize) {
    let exposure = a
        .chosen
        .iter()
        .flatten()
        .map(|&i| p.options[i].exposure)
        .sum();
    let mut attacked: Vec<TargetIx> = a
        .chosen
        .iter()
        .flatten()
        .map(|&i| p.options[i].target)
        .collect();
    attacked.sort_unstable();
    attacked.dedup();
    (exposure, attacked.len())
}

#[test]
fn weights_move_the_answer_the_way_the_objective_says() {
    let mut next = xorshift(0x5eed_0003);
    for case in 0..100 {
        let p = random_problem(&mut next);
        let base = AssignOptions {
            attack_all: false,
            ..AssignOptions::default()
        };
        let with = |w: AssignWeights| {
            assign(
                &p,
                &AssignOptions {
                    weights: w,
                    ..base.clone()
                },
            )
        };
        let (lo, hi) = (
            with(AssignWeights {
                exposure: 0.5,
                ..base.weights
            }),
            with(AssignWeights {
                exposure: 5.0,
                ..base.weights
            }),
        );
        assert!(
            totals(&p, &hi).0 <= totals(&p, &lo).0 + 1e-9,
            "case {case}: more exposure weight raised exposure"
        );
        let (few, many) = (
            with(AssignWeights {
                targets: 0.1,
                ..base.weights
            }),
            with(AssignWeights {
                targets: 20.0,
                ..base.weights
            }),
        );
        assert!(
            totals(&p, &many).1 >= totals(&p, &few).1,
            "case {case}: more target weight lowered targets attacked"
        );
    }
}

#[test]
fn symmetric_fleet_ties_give_an_integral_optimum() {
    // Three identical vehicles, three identical targets: an interior-point LP returns 1/3
    // everywhere; the perturbation and branching must still give a one-to-one assignment.
    let options = (0..3)
        .flat_map(|v| (0..3).map(move |t| option(v, t, 10_000.0, 1.0, [125.0, 200.0])))
        .collect();
    let targets = (0..3)
        .map(|_| AssignTarget {
            priority: 1.0,
            team_min: 1,
            team_max: 1,
            excluded: Vec::new(),
        })
        .collect();
    let p = AssignProblem {
        vehicles: 3,
        targets,
        options,
    };
    let a = assign(&p, &AssignOptions::default());
    assert_eq!(a.status, AssignStatus::Optimal);
    let mut t: Vec<TargetIx> = a
        .chosen
        .iter()
        .map(|c| p.options[c.unwrap()].target)
        .collect();
    t.sort_unstable();
    assert_eq!(t, [0, 1, 2].map(TargetIx));
}

#[test]
fn mps_export_is_well_formed() {
    let mut next = xorshift(0x5eed_0004);
    let p = random_problem(&mut next);
    let model = build(&p, &AssignOptions::default());
    let mps = to_mps(&model.milp, "test");
    assert!(mps.starts_with("NAME test\nROWS\n N obj\n") && mps.ends_with("ENDATA\n"));
    let rows = mps
        .lines()
        .skip_while(|l| *l != "ROWS")
        .skip(2)
        .take_while(|l| *l != "COLUMNS")
        .count();
    assert_eq!(rows, model.milp.rows.len());
    let binaries = mps.lines().filter(|l| l.starts_with(" BV ")).count();
    let m = &model.milp;
    let zero_one = (0..m.len())
        .filter(|&j| m.integer[j] && m.lower[j] == 0.0 && m.upper[j] == 1.0)
        .count();
    assert_eq!(binaries, zero_one);
    // Integer variables held at 1 (attack_all) keep both bounds.
    let held = (0..m.len())
        .filter(|&j| m.integer[j] && m.lower[j] == 1.0)
        .count();
    assert_eq!(
        mps.lines().filter(|l| l.starts_with(" LO bnd y")).count(),
        held
    );
}

#[test]
fn a_search_stopped_by_its_node_limit_says_so_and_repeats_exactly() {
    // A min-max assignment stopped by a node limit after its first feasible assignment and
    // before the proof: it is "feasible" with the limit named, never "ok" or "optimal", and
    // the same input gives the same plan.json (the default has no wall-time limit).
    use coplan::plan::plan_with;
    use coplan::scenario::{Method, Objective};
    let s = coplan::Scenario::load(&crate::support::problem("two_targets.toml")).unwrap();
    let at_limit = |node_limit| AssignOptions {
        objective: Objective::MinmaxArrival,
        node_limit,
        ..s.planner().assign.clone()
    };
    let opts = (1..200)
        .map(at_limit)
        .find(|o| {
            let p = plan_with(&s, Method::Voronoi, o);
            matches!(p.assignment.unwrap().status, AssignStatus::Feasible { .. })
        })
        .expect("some node limit stops the search between a feasible assignment and the proof");
    let p = plan_with(&s, Method::Voronoi, &opts);
    let a = p.assignment.as_ref().unwrap();
    assert!(
        matches!(a.status, AssignStatus::Feasible { .. }),
        "{:?}",
        a.status
    );
    assert_eq!(a.stopped_by, Some(coplan::assign::BnbLimit::Nodes));
    let stage = p
        .stages
        .iter()
        .find(|st| st.name == coplan::plan::StageName::Assign)
        .unwrap();
    assert!(stage.ok(), "a feasible assignment is still timed");
    assert!(
        matches!(&stage.status, coplan::plan::StageStatus::Partial(why) if why.starts_with("feasible") && why.contains("node_limit")),
        "{}",
        stage.status
    );
    let json = |p: &coplan::plan::Plan| {
        let v: serde_json::Value = serde_json::from_str(&coplan::report::plan_json(&s, p)).unwrap();
        let mut v = v;
        crate::support::without_wall_times(&mut v);
        v
    };
    let first = json(&p);
    assert_eq!(first["assignment"]["stopped_by"], "node_limit");
    assert_eq!(first, json(&plan_with(&s, Method::Voronoi, &opts)));
}

/// The kept instance set: `instances/assign/optima.csv` (instance, problem, objective,
/// optimum by HiGHS, HiGHS's nodes) beside PROBLEM.json and INSTANCE.mps.
fn kept_instances() -> Vec<(coplan::assign::AssignInstance, f64)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("instances/assign");
    let csv = std::fs::read_to_string(dir.join("optima.csv")).expect("instances/assign/optima.csv");
    let mut problems = std::collections::BTreeMap::new();
    csv.lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            let base = problems.entry(f[1].to_owned()).or_insert_with(|| {
                let text = std::fs::read_to_string(dir.join(format!("{}.json", f[1]))).unwrap();
                serde_json::from_str::<coplan::assign::AssignInstance>(&text).unwrap()
            });
            let instance = base.with_objective(Objective::parse(f[2]).expect(f[2]));
            assert_eq!(instance.name, f[0]);
            let mps = std::fs::read_to_string(dir.join(format!("{}.mps", f[0]))).unwrap();
            assert!(
                instance.mps() == mps,
                "{}.mps is not the model of {}.json: re-create the set (instances/assign/README.md)",
                f[0],
                f[1]
            );
            (instance, f[3].parse::<f64>().unwrap())
        })
        .collect()
}

#[test]
fn the_kept_instance_set_is_the_models_coplan_solves_and_their_optima_hold() {
    // Every MPS file of the set is byte for byte the model of its JSON problem, and coplan's
    // solver proves the optimum HiGHS recorded for it (to 1e-6 relative), on ≥ 50 instances
    // of every objective.
    let kept = kept_instances();
    for objective in Objective::ALL {
        let n = kept
            .iter()
            .filter(|(i, _)| i.options.objective == objective)
            .count();
        assert!(n >= 50, "{}: only {n} kept instances", objective.as_str());
    }
    for (instance, optimum) in &kept {
        let a = instance.solve(MilpSolver::Coplan);
        assert_eq!(a.status, AssignStatus::Optimal, "{}", instance.name);
        assert!(
            (a.objective - optimum).abs() <= 1e-6 * optimum.abs().max(1.0),
            "{}: coplan {} vs HiGHS {optimum}",
            instance.name,
            a.objective
        );
    }
}

#[test]
fn an_instance_round_trips_through_json_with_its_open_ended_windows() {
    let mut next = xorshift(0x5eed_0a50);
    let mut problem = random_problem(&mut next);
    problem.options[0].window_s[1] = f64::INFINITY;
    let instance = coplan::assign::AssignInstance {
        name: "round-trip".into(),
        options: AssignOptions::default(),
        problem,
    };
    let text = serde_json::to_string(&instance).unwrap();
    assert!(
        text.contains("null"),
        "an infinite end is written as null: {text}"
    );
    let back: coplan::assign::AssignInstance = serde_json::from_str(&text).unwrap();
    assert_eq!(back, instance);
}

#[cfg(not(feature = "highs"))]
#[test]
fn highs_in_a_build_without_the_feature_is_a_status_not_a_wrong_answer() {
    let mut next = xorshift(0x5eed_0a51);
    let p = random_problem(&mut next);
    let opts = AssignOptions {
        solver: MilpSolver::Highs,
        ..AssignOptions::default()
    };
    let a = assign(&p, &opts);
    assert_eq!(a.status, AssignStatus::Unavailable);
    assert!(a.chosen.iter().all(Option::is_none));
}

/// coplan's solver and HiGHS on `cases` random instances of `objective` (larger than brute
/// force can take: up to 12 vehicles and 4 targets, satisficing on every fifth).
#[cfg(feature = "highs")]
fn both_solvers_agree(objective: Objective, seed: u64, cases: u64) {
    let mut next = xorshift(seed);
    let mut proven = 0;
    for case in 0..cases {
        let p = random_problem_of(&mut next, 12, 4);
        let opts = AssignOptions {
            objective,
            attack_all: case % 3 != 0,
            timing: case % 4 != 0,
            satisficing: (case % 5 == 0).then_some(0.5),
            ..AssignOptions::default()
        };
        let ours = assign(&p, &opts);
        let highs = assign(
            &p,
            &AssignOptions {
                solver: MilpSolver::Highs,
                ..opts.clone()
            },
        );
        let what = format!("{} case {case}", objective.as_str());
        assert_eq!(ours.status, highs.status, "{what}: {p:?}");
        if ours.status == AssignStatus::Optimal {
            proven += 1;
            let scale = highs.objective.abs().max(1.0);
            assert!(
                (ours.objective - highs.objective).abs() <= 1e-6 * scale,
                "{what}: coplan {} vs HiGHS {}",
                ours.objective,
                highs.objective
            );
        }
    }
    assert!(
        proven >= cases / 2,
        "{what}: only {proven} feasible",
        what = objective.as_str()
    );
}

#[cfg(feature = "highs")]
#[test]
fn coplan_and_highs_agree_on_300_random_weighted_instances() {
    both_solvers_agree(Objective::Weighted, 0x5eed_4001, 300);
}

#[cfg(feature = "highs")]
#[test]
fn coplan_and_highs_agree_on_300_random_minmax_length_instances() {
    both_solvers_agree(Objective::MinmaxLength, 0x5eed_4002, 300);
}

#[cfg(feature = "highs")]
#[test]
fn coplan_and_highs_agree_on_300_random_minmax_arrival_instances() {
    both_solvers_agree(Objective::MinmaxArrival, 0x5eed_4003, 300);
}
