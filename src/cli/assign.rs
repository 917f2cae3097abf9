//! `coplan assign`: candidates from the chosen generator(s), the assignment MILP, its
//! solution and statistics, and exports for other solvers.

use anyhow::{Context, Result};
use coplan::Scenario;
use coplan::assign::{AssignProblem, AssignStatus, assign, build, save_clarabel_json, to_mps};
use coplan::candidates::Candidate;
use coplan::scenario::AssignOptions;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `coplan assign`.
#[derive(clap::Args)]
pub struct AssignArgs {
    /// Scenario file (.toml or .json); omitted: the built-in paper scenario.
    pub scenario: Option<PathBuf>,
    /// Candidate generator(s) (default: the scenario's `planner.method`).
    #[arg(long, value_enum)]
    pub method: Option<coplan::scenario::Method>,
    /// The MILP solver (default: the scenario's `planner.assign.solver`); `highs` needs a
    /// build with `--features highs`.
    #[arg(long, value_enum)]
    pub solver: Option<coplan::scenario::MilpSolver>,
    /// Ignore timing compatibility.
    #[arg(long)]
    pub no_timing: bool,
    /// Write the MILP as free MPS.
    #[arg(long)]
    pub export_mps: Option<PathBuf>,
    /// Write the root LP relaxation in clarabel's JSON problem format.
    #[arg(long)]
    pub export_json: Option<PathBuf>,
    /// Write the solution as JSON: status, objective, bound, gap, nodes, LP iterations, wall
    /// time, and every vehicle's target and candidate.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: super::overrides::Overrides,
}

pub fn run(s: &Scenario, args: &AssignArgs) -> Result<ExitCode> {
    let method = args.method.unwrap_or(s.planner().method);
    super::check_json_arg(args.json.as_deref())?;
    let opts = options(s, args);
    let candidates = coplan::plan::generate_candidates(s, method).candidates;
    let problem = AssignProblem::from_candidates(s, &candidates);
    let result = assign(&problem, &opts);
    outln!(
        "assignment ({} candidates, method {}, objective {}, solver {}): {}",
        candidates.len(),
        method.as_str(),
        opts.objective.as_str(),
        opts.solver.as_str(),
        result.status.as_str()
    );
    print_choice(s, &problem, &candidates, &result.chosen);
    outln!(
        "objective {:.6}  bound {:.6}  {}  nodes {}  LP iterations {}  unresolved {}  wall {:.1} ms",
        result.objective,
        result.bound,
        coplan::report::gap_text(result.gap),
        result.nodes,
        result.lp_iterations,
        result.unresolved,
        result.wall_ms
    );
    let model = build(&problem, &opts);
    if let Some(path) = &args.export_mps {
        super::write_file(path, &to_mps(&model.milp, s.name()))?;
        outln!("wrote {}", path.display());
    }
    if let Some(path) = &args.export_json {
        let mut f = std::fs::File::create(path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        save_clarabel_json(&model.milp, &mut f)
            .with_context(|| format!("cannot write {}", path.display()))?;
        outln!("wrote {}", path.display());
    }
    if let Some(path) = &args.json {
        super::write_file(
            path,
            &solution_json(s, &opts, &problem, &candidates, &result),
        )?;
        outln!("wrote {}", path.display());
    }
    if let Some(note) = result.unproven() {
        eprintln!("coplan: warning: assign: {note}");
    }
    Ok(match result.status {
        AssignStatus::Optimal | AssignStatus::Feasible { .. } => ExitCode::SUCCESS,
        other => super::nothing_usable(format!("assign: {}: {}", other.as_str(), other.meaning())),
    })
}

fn options(s: &Scenario, args: &AssignArgs) -> AssignOptions {
    let mut o = s.planner().assign.clone();
    o.timing &= !args.no_timing;
    o
}

fn print_choice(s: &Scenario, p: &AssignProblem, cands: &[Candidate], chosen: &[Option<usize>]) {
    for (v, choice) in chosen.iter().enumerate() {
        let id = &s.vehicles()[v].id;
        match choice {
            None => outln!("  {id}: not sent"),
            Some(i) => {
                let (o, c) = (&p.options[*i], &cands[*i]);
                outln!(
                    "  {id} → {}: {}  {:.2} km  exposure {:.4}  window [{:.1}, {:.1}] s",
                    s.targets()[o.target].id,
                    c.source,
                    o.length_m / 1000.0,
                    o.exposure,
                    o.window_s[0],
                    o.window_s[1]
                );
            }
        }
    }
}

/// The solution as JSON, with the effective options, the coplan version and the scenario's
/// hash; the wall time is the one field that varies between runs.
fn solution_json(
    s: &Scenario,
    opts: &AssignOptions,
    p: &AssignProblem,
    cands: &[Candidate],
    a: &coplan::assign::Assignment,
) -> String {
    use serde_json::{Value, json};
    let finite = |v: f64| if v.is_finite() { json!(v) } else { Value::Null };
    let vehicles: Vec<Value> = a
        .chosen
        .iter()
        .enumerate()
        .map(|(v, c)| {
            json!({
                "vehicle": s.vehicles()[v].id.to_string(),
                "target": c.map(|i| s.targets()[p.options[i].target].id.to_string()),
                "candidate": c,
                "source": c.map(|i| cands[i].source.to_string()),
                "length_m": c.map(|i| p.options[i].length_m),
                "exposure": c.map(|i| p.options[i].exposure),
            })
        })
        .collect();
    let v = json!({
        "scenario": s.name(),
        "assign_options": opts,
        "status": a.status.as_str(),
        "objective": finite(a.objective),
        "bound": finite(a.bound),
        "gap": finite(a.gap),
        "nodes": a.nodes,
        "lp_iterations": a.lp_iterations,
        "unresolved_nodes": a.unresolved,
        "stopped_by": a.stopped_by.map(|l| l.option()),
        "vehicles": vehicles,
        "wall_ms": a.wall_ms,
    });
    let v = coplan::report::with_provenance(s, v);
    coplan::report::pretty_json(&v)
}
