//! The kept assignment instances and coplan's solver against HiGHS on them, in one process.
//!
//! ```sh
//! # re-create the set (scenarios from `coplan generate`, the plan's candidate tables, three
//! # objectives; each optimum proven by HiGHS):
//! cargo run --release --features highs --example assign_instances -- write instances/assign
//! # time both solvers on every instance of the set, check the optima, print the ratios:
//! cargo run --release --features highs --example assign_instances -- compare instances/assign
//! ```
//!
//! `compare` solves each instance with each solver three times, alternating, and keeps the
//! median wall time (model build included on both sides); it prints the shifted geometric
//! mean (shift 10 ms) per objective and their ratio, and exits 1 when an optimum differs from
//! the other solver's or from `optima.csv` by more than 1e-6 relative.

use coplan::assign::{AssignInstance, AssignProblem, AssignStatus, Assignment};
use coplan::generator::{Family, generate};
use coplan::scenario::{Method, MilpSolver, Objective};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

/// Instances kept per objective.
const PER_OBJECTIVE: usize = 50;
const FAMILIES: [Family; 3] = [Family::Mixed, Family::Teams, Family::Cluttered];
const OBJECTIVES: [Objective; 3] = Objective::ALL;
const SHIFT_MS: f64 = 10.0;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["write", dir] => write(Path::new(dir)),
        ["compare", dir] => compare(Path::new(dir)),
        _ => Err("usage: assign_instances write|compare DIR".into()),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("assign_instances: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Generates scenarios seed by seed until every objective has [`PER_OBJECTIVE`] instances
/// that HiGHS proves optimal; writes SCENARIO.json (the problem, once for all objectives),
/// SCENARIO-OBJECTIVE.mps and optima.csv.
fn write(dir: &Path) -> Result<ExitCode, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut kept: BTreeMap<&str, usize> = BTreeMap::new();
    let mut csv = String::from("instance,problem,objective,optimum,highs_nodes\n");
    for seed in 0u64.. {
        let wanted: Vec<Objective> = OBJECTIVES
            .into_iter()
            .filter(|o| kept.get(o.as_str()).copied().unwrap_or(0) < PER_OBJECTIVE)
            .collect();
        if wanted.is_empty() {
            break;
        }
        let family = FAMILIES[(seed % 3) as usize];
        let s = generate(family, seed);
        let plan = coplan::plan::plan(&s, Method::Both);
        let base = AssignInstance {
            name: format!("{family}-{seed}"),
            options: s.planner().assign.clone(),
            problem: AssignProblem::from_candidates(&s, &plan.candidates),
        };
        let mut used = false;
        for objective in wanted {
            let instance = base.with_objective(objective);
            let highs = instance.solve(MilpSolver::Highs);
            if highs.status != AssignStatus::Optimal {
                continue; // no candidate, or a walled-in target: nothing to compare
            }
            save(&dir.join(format!("{}.mps", instance.name)), &instance.mps())?;
            let _ = writeln!(
                csv,
                "{},{},{},{:?},{}",
                instance.name,
                base.name,
                objective.as_str(),
                highs.objective,
                highs.nodes
            );
            *kept.entry(objective.as_str()).or_default() += 1;
            used = true;
        }
        if used {
            let json = serde_json::to_string(&base).map_err(|e| e.to_string())?;
            save(&dir.join(format!("{}.json", base.name)), &(json + "\n"))?;
        }
    }
    save(&dir.join("optima.csv"), &csv)?;
    println!(
        "wrote {} instances to {}",
        kept.values().sum::<usize>(),
        dir.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn save(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The median wall time of three solves, ms, and the last result.
fn timed(instance: &AssignInstance, solver: MilpSolver) -> (f64, Assignment) {
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..3 {
        let t0 = Instant::now();
        let a = instance.solve(solver);
        times.push(t0.elapsed().as_secs_f64() * 1e3);
        last = Some(a);
    }
    times.sort_by(f64::total_cmp);
    (times[1], last.expect("three solves"))
}

fn shifted_geomean(times: &[f64]) -> f64 {
    let logs: f64 = times.iter().map(|t| (t + SHIFT_MS).ln()).sum();
    (logs / times.len() as f64).exp() - SHIFT_MS
}

fn agree(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1.0)
}

/// Times both solvers on every instance of `dir`.
fn compare(dir: &Path) -> Result<ExitCode, String> {
    let mut times: BTreeMap<&str, (Vec<f64>, Vec<f64>)> = BTreeMap::new();
    let mut bad = 0;
    for kept in read_optima(dir)? {
        let instance = kept.load(dir)?;
        let (t_ours, ours) = timed(&instance, MilpSolver::Coplan);
        let (t_highs, highs) = timed(&instance, MilpSolver::Highs);
        let proven = ours.status == AssignStatus::Optimal && highs.status == AssignStatus::Optimal;
        if !proven
            || !agree(ours.objective, highs.objective)
            || !agree(ours.objective, kept.optimum)
        {
            bad += 1;
            println!(
                "{}: coplan {} {:.9}, HiGHS {} {:.9}, kept optimum {:.9}",
                instance.name,
                ours.status.as_str(),
                ours.objective,
                highs.status.as_str(),
                highs.objective,
                kept.optimum
            );
        }
        for key in [kept.objective.as_str(), "all"] {
            let entry = times.entry(key).or_default();
            entry.0.push(t_ours);
            entry.1.push(t_highs);
        }
    }
    println!(
        "objective        instances   coplan (ms)   HiGHS (ms)   ratio   (shifted geometric means, shift 10 ms)"
    );
    for (objective, (ours, highs)) in &times {
        let (a, b) = (shifted_geomean(ours), shifted_geomean(highs));
        println!(
            "{objective:<16} {:>9} {a:>13.2} {b:>12.2} {:>7.2}",
            ours.len(),
            a / b
        );
    }
    println!("{bad} instance(s) disagree or are unproven");
    Ok(if bad == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// One line of optima.csv.
struct Kept {
    problem: String,
    objective: Objective,
    optimum: f64,
}

impl Kept {
    fn load(&self, dir: &Path) -> Result<AssignInstance, String> {
        let path = dir.join(format!("{}.json", self.problem));
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let base: AssignInstance =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(base.with_objective(self.objective))
    }
}

/// optima.csv: instance, problem, objective, optimum, HiGHS's nodes.
fn read_optima(dir: &Path) -> Result<Vec<Kept>, String> {
    let path = dir.join("optima.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    text.lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            let objective = f.get(2).and_then(|o| Objective::parse(o));
            let optimum = f.get(3).and_then(|v| v.parse::<f64>().ok());
            match (f.get(1), objective, optimum) {
                (Some(problem), Some(objective), Some(optimum)) => Ok(Kept {
                    problem: problem.to_string(),
                    objective,
                    optimum,
                }),
                _ => Err(format!("{}: bad line {line:?}", path.display())),
            }
        })
        .collect()
}
