//! `coplan assign`: candidates from the chosen generator(s), the assignment MILP, its
//! solution and statistics, and exports for other solvers.

use anyhow::{Context, Result, bail};
use coplan::Scenario;
use coplan::assign::{AssignProblem, AssignStatus, assign, build, save_clarabel_json, to_mps};
use coplan::candidates::Candidate;
use coplan::scenario::{AssignOptions, AssignWeights, Objective};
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
    /// Objective (default: the scenario's `planner.assign.objective`).
    #[arg(long, value_enum)]
    pub objective: Option<Objective>,
    /// Weights of length, exposure, vehicles per target, targets attacked: "1,1,1,10".
    #[arg(long)]
    pub weights: Option<String>,
    /// Satisficing: acceptability ≥ Q·rejectability.
    #[arg(long, value_name = "Q")]
    pub satisficing: Option<f64>,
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
}

pub fn run(s: &Scenario, args: &AssignArgs) -> Result<ExitCode> {
    let method = args.method.unwrap_or(s.planner().method);
    let opts = options(s, args)?;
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
    if let Some(note) = result.unproven() {
        eprintln!("coplan: warning: assign: {note}");
    }
    Ok(match result.status {
        AssignStatus::Optimal | AssignStatus::Feasible { .. } => ExitCode::SUCCESS,
        other => super::nothing_usable(format!("assign: {}: {}", other.as_str(), other.meaning())),
    })
}

fn options(s: &Scenario, args: &AssignArgs) -> Result<AssignOptions> {
    let mut o = s.planner().assign.clone();
    if let Some(objective) = args.objective {
        o.objective = objective;
    }
    if let Some(w) = &args.weights {
        let v: Vec<f64> = w
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .with_context(|| format!("--weights {w:?}: give four numbers, e.g. 1,1,1,10"))?;
        if v.len() != 4 || v.iter().any(|x| !x.is_finite() || *x < 0.0) {
            bail!(
                "--weights {w:?}: give four finite weights ≥ 0 (length, exposure, vehicles, targets), e.g. 1,1,1,10"
            );
        }
        o.weights = AssignWeights {
            length: v[0],
            exposure: v[1],
            vehicles: v[2],
            targets: v[3],
        };
    }
    if let Some(q) = args.satisficing {
        if !q.is_finite() || q < 0.0 {
            bail!("--satisficing {q}: give a finite q ≥ 0");
        }
        o.satisficing = Some(q);
    }
    o.timing &= !args.no_timing;
    Ok(o)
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
