//! The solver log: every optimiser call recorded, counted against the optimisers' own
//! counters; a forced failure of each optimiser seen on the console, in the Markdown and in
//! the JSON; TOT* explained and checked against a scan of the coordination functions.

use super::cli::{coplan, tempdir};
use super::support::all_problems;
use coplan::prelude::*;
use coplan::solve_log::{SolveRecord, Solver, Verdict, forcing};
use coplan::timing::coordination_cost;
use serde_json::Value;

/// The records of `log` by `solver` in `stage`.
fn of<'a>(log: &'a [SolveRecord], stage: &str, solver: Solver) -> Vec<&'a SolveRecord> {
    log.iter()
        .filter(|r| r.stage == stage && r.solver == solver)
        .collect()
}

fn calls(records: &[&SolveRecord]) -> u64 {
    records.iter().map(|r| r.calls).sum()
}

fn iterations(records: &[&SolveRecord]) -> u64 {
    records.iter().map(|r| r.iterations).sum()
}

/// Every record of `log` agrees with the counts the optimisers keep themselves: the field's
/// steady solves and sink fields, the refinement's programs, the assignment's LP iterations
/// and its one search per round, one TOT* search on the candidates and one on the chosen
/// paths per timed team, and a convex stretch's programs.
fn assert_log_matches_counters(name: &str, p: &Plan) {
    let log = p.solver_log();
    for r in &log {
        assert!(
            !r.status.is_empty() && r.calls > 0 && !r.stops.is_empty(),
            "{name}: {r:?}"
        );
        assert_eq!(r.calls, r.statuses.values().sum::<u64>(), "{name}: {r:?}");
    }
    if let Some(f) = &p.field {
        let pcg = of(&log, "field", Solver::PcgMultigrid);
        let steady: Vec<&SolveRecord> = pcg
            .iter()
            .copied()
            .filter(|r| r.subject != "sink fields")
            .collect();
        assert_eq!(steady.len(), f.steady_stats.len(), "{name}: one per target");
        let kept = f
            .steady_stats
            .iter()
            .map(|s| s.iterations as u64)
            .sum::<u64>();
        // A pair without a path makes the stage try a finer grid: every grid's solves are
        // logged, the stats keep the grid kept.
        let retried = calls(&steady) > steady.len() as u64;
        if retried {
            assert!(iterations(&steady) > kept, "{name}: steady iterations");
        } else {
            assert_eq!(iterations(&steady), kept, "{name}: steady iterations");
        }
        let sinks: Vec<&SolveRecord> = pcg
            .iter()
            .copied()
            .filter(|r| r.subject == "sink fields")
            .collect();
        let sink_solves = f.timings.sink_solves as u64;
        let sink_iterations = f.timings.sink_iterations as u64;
        if retried {
            assert!(calls(&sinks) >= sink_solves, "{name}: sink solves");
        } else {
            assert_eq!(calls(&sinks), sink_solves, "{name}: sink solves");
            assert_eq!(
                iterations(&sinks),
                sink_iterations,
                "{name}: sink iterations"
            );
        }
    }
    let programs: usize = p
        .candidates
        .iter()
        .filter_map(|c| c.refinement.as_ref())
        .map(|r| r.programs)
        .sum();
    let refine = of(&log, "refine", Solver::ClarabelSocp);
    assert!(
        calls(&refine) as usize >= programs,
        "{name}: {} clarabel calls for {programs} programs of the kept candidates",
        calls(&refine)
    );
    if let Some(a) = &p.assignment {
        let lp = of(&log, "assign", Solver::ClarabelLp);
        assert_eq!(iterations(&lp), a.lp_iterations, "{name}: LP iterations");
        let searches = of(&log, "assign", Solver::Bnb);
        assert!(calls(&searches) >= 1, "{name}: the search is recorded");
        assert_eq!(searches.len(), 1, "{name}: one record for the search");
    }
    let tot = of(&log, "timing", Solver::TotEnumeration);
    let timed = p.teams.iter().filter(|t| t.tot_s.is_some()).count() as u64;
    assert!(
        calls(&tot) >= 2 * timed,
        "{name}: two TOT* searches per timed team"
    );
    let convex: usize = p
        .teams
        .iter()
        .flat_map(|t| &t.members)
        .map(|m| match m.stretch {
            coplan::timing::StretchUsed::Convex { solves } => solves,
            _ => 0,
        })
        .sum();
    let socp = of(&log, "timing", Solver::ClarabelSocp);
    assert!(
        calls(&socp) as usize >= convex,
        "{name}: {} clarabel calls for {convex} stretch programs flown",
        calls(&socp)
    );
}

#[test]
fn on_every_shipped_problem_the_solver_log_counts_every_optimiser_call() {
    for path in all_problems() {
        let s = Scenario::load(&path).unwrap();
        let name = path.display().to_string();
        let p = plan(&s, Method::Both);
        assert_log_matches_counters(&name, &p);
        let log = p.solver_log();
        let ran = |stage: &str| p.stages.iter().any(|st| st.name.as_str() == stage);
        assert!(
            !of(&log, "field", Solver::PcgMultigrid).is_empty(),
            "{name}: field solves"
        );
        if ran("assign") {
            assert!(!of(&log, "assign", Solver::Bnb).is_empty(), "{name}");
        }
        if ran("timing") {
            assert!(
                !of(&log, "timing", Solver::TotEnumeration).is_empty(),
                "{name}"
            );
        }
        // The JSON holds the same records, each with its status.
        let json: Value = serde_json::from_str(&coplan::report::plan_json(&s, &p)).unwrap();
        let records = json["solver_log"].as_array().expect("solver_log");
        assert_eq!(records.len(), log.len(), "{name}");
        for (r, j) in log.iter().zip(records) {
            assert_eq!(j["status"].as_str(), Some(r.status.as_str()), "{name}");
            assert_eq!(j["solver"].as_str(), Some(r.solver.as_str()), "{name}");
            assert_eq!(j["calls"].as_u64(), Some(r.calls), "{name}");
        }
    }
}

#[test]
fn refined_plans_and_replanned_flights_log_their_programs() {
    let s = Scenario::paper().unwrap().with_refinement(true).unwrap();
    let p = plan(&s, Method::Voronoi);
    assert_log_matches_counters("paper refined", &p);
    let log = p.solver_log();
    assert!(calls(&of(&log, "refine", Solver::ClarabelSocp)) > 0);
    let sim = simulate(&s, &p);
    let by = |solver| {
        sim.solver_log
            .iter()
            .filter(|r| r.solver == solver && r.subject.starts_with("P1 at "))
            .count()
    };
    // The chain of masses: L-BFGS inside a bisection on the strength, at the pop-up.
    assert!(
        by(Solver::Lbfgs) > 0 && by(Solver::Bisection) > 0,
        "{:#?}",
        sim.solver_log
    );
    let json: Value = serde_json::from_str(&coplan::report::sim_json(&s, &sim)).unwrap();
    assert_eq!(
        json["solver_log"].as_array().map(Vec::len),
        Some(sim.solver_log.len())
    );
}

/// What to run for a forced failure of `solver`: the command and where its record lands.
fn forced_run(solver: Solver) -> (&'static [&'static str], &'static str, &'static str) {
    match solver {
        Solver::PcgMultigrid => (&["plan", "--method", "field"], "summary.md", "plan.json"),
        Solver::ClarabelSocp => (
            &["plan", "--method", "voronoi", "--refine"],
            "summary.md",
            "plan.json",
        ),
        Solver::Lbfgs | Solver::Bisection => {
            (&["simulate", "--method", "voronoi"], "sim.md", "sim.json")
        }
        _ => (&["plan", "--method", "voronoi"], "summary.md", "plan.json"),
    }
}

#[test]
fn a_forced_failure_of_each_optimiser_shows_on_the_console_in_the_markdown_and_the_json() {
    use clap::ValueEnum as _;
    for &solver in Solver::value_variants() {
        if solver == Solver::Highs {
            continue; // only in a build with the feature; the same code path as bnb
        }
        let dir = tempdir();
        let (args, md, json) = forced_run(solver);
        let out = coplan()
            .args(args)
            .args(["--force-failure", solver.as_str(), "-o"])
            .arg(&dir)
            .output()
            .unwrap();
        let console = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        let line = format!("{solver} failed in");
        let lines: Vec<&str> = console.lines().filter(|l| l.contains(&line)).collect();
        assert!(
            lines.iter().any(|l| l.contains("forced failure")),
            "{solver}: no console line: {console}"
        );
        // The one report folder (its name depends on the options, `--refine` among them).
        let folders: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        let [folder] = folders.as_slice() else {
            panic!("{solver}: one report folder expected, got {folders:?}: {console}");
        };
        let text = std::fs::read_to_string(folder.join(md)).unwrap();
        let row = text
            .lines()
            .find(|l| l.starts_with('|') && l.contains(&format!("| {solver} |")))
            .unwrap_or_else(|| panic!("{solver}: no row in {md}"));
        assert!(
            row.contains("forced failure") && row.contains("| failed |"),
            "{row}"
        );
        let v: Value =
            serde_json::from_str(&std::fs::read_to_string(folder.join(json)).unwrap()).unwrap();
        let failed = v["solver_log"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["solver"] == solver.as_str() && r["verdict"] == "failed")
            .unwrap_or_else(|| panic!("{solver}: no failed record in {json}"));
        assert_eq!(
            failed["statuses"]["forced failure"].as_u64(),
            failed["calls"].as_u64()
        );
    }
}

#[test]
fn forcing_is_scoped_to_its_own_call() {
    let s = Scenario::paper().unwrap();
    let forced = forcing(&[Solver::Bnb], || plan(&s, Method::Voronoi));
    assert!(!forced.ok(), "{}", forced.status());
    let free = plan(&s, Method::Voronoi);
    assert!(free.ok(), "{}", free.status());
    let bnb = of(&free.solver_log(), "assign", Solver::Bnb)[0].clone();
    assert_eq!(
        (bnb.verdict, bnb.status.as_str()),
        (Verdict::Optimal, "Optimal")
    );
    let assign = free
        .stages
        .iter()
        .find(|s| s.name.as_str() == "assign")
        .unwrap();
    assert!(assign.notes.iter().all(|n| !n.starts_with("solver:")));
}

#[test]
fn tot_star_is_explained_and_no_time_on_a_fine_scan_beats_it() {
    for path in all_problems() {
        let s = Scenario::load(&path).unwrap();
        let p = plan(&s, Method::Both);
        for t in p.teams.iter().filter(|t| t.tot_s.is_some()) {
            let why = t.tot.as_ref().expect("a timed team is explained");
            let name = format!("{} {}", path.display(), s.targets()[t.target].id);
            let phi = |theta: f64| -> Option<f64> {
                t.coordination
                    .iter()
                    .map(|m| coordination_cost(m, t.exposure_weight, theta).map(|c| c.1))
                    .sum()
            };
            // Σφ at TOT* is the members' φ there (the default criterion).
            let at = phi(why.tot_s).expect("every member can arrive at TOT*");
            assert!(
                (at - why.value).abs() <= 1e-9 * at.abs(),
                "{name}: {at} vs {}",
                why.value
            );
            let members: f64 = why.phi.iter().sum();
            assert!((members - why.value).abs() <= 1e-9 * at.abs(), "{name}");
            // No time on a scan of 20 000 points across the windows costs less.
            let lo = why
                .windows_s
                .iter()
                .map(|w| w.0)
                .fold(f64::INFINITY, f64::min);
            let hi = why
                .windows_s
                .iter()
                .map(|w| w.1.unwrap_or(w.0 * 3.0))
                .fold(0.0, f64::max);
            for k in 0..=20_000 {
                let theta = lo + (hi - lo) * f64::from(k) / 20_000.0;
                if let Some(v) = phi(theta) {
                    assert!(v >= why.value - 1e-9 * v.abs(), "{name}: {v} at {theta} s");
                }
            }
            // The runner-ups are other times, no better, best first.
            for pair in why.runners_up.windows(2) {
                assert!(pair[0].1 <= pair[1].1, "{name}");
            }
            for &(theta, v) in &why.runners_up {
                assert!(theta != why.tot_s && v >= why.value, "{name}");
                assert!((phi(theta).unwrap() - v).abs() <= 1e-9 * v.abs(), "{name}");
            }
            // Each window: a member can arrive just inside it and not just before it.
            for (m, w) in t.coordination.iter().zip(&why.windows_s) {
                let cost = |theta| coordination_cost(m, t.exposure_weight, theta);
                assert!(
                    cost(w.0 + 1e-6).is_some() && cost(w.0 - 1e-3).is_none(),
                    "{name}"
                );
                if let Some(latest) = w.1 {
                    assert!(cost(latest - 1e-6).is_some() && cost(latest + 1e-3).is_none());
                }
            }
        }
        let svg = coplan::report::tot_svg(&s, &p);
        let marked = p
            .teams
            .iter()
            .filter_map(|t| t.tot.as_ref())
            .map(|w| w.runners_up.len())
            .sum::<usize>();
        assert_eq!(
            svg.matches(">runner-up ").count(),
            marked,
            "{}",
            path.display()
        );
    }
}
