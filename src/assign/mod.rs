//! Target assignment (who attacks what) as a MILP over the candidate table: LP relaxations in
//! clarabel, exact branch and bound, Beard & McLain's four objectives, bottleneck and
//! satisficing variants, and export to MPS and clarabel's JSON for other solvers.
//!
//! Entry points: [`AssignProblem::from_candidates`], [`assign`], [`to_mps`].

mod bnb;
mod export;
#[cfg(feature = "highs")]
mod highs;
mod lp;
mod milp;
mod model;
mod threshold;

pub use bnb::{BnbLimit, BnbResult, BnbSettings, BnbStatus, FailureInjection, branch_and_bound};
pub use export::to_mps;
#[cfg(feature = "highs")]
pub use highs::solve_highs;
pub use lp::{LpAccuracy, LpOutcome, save_clarabel_json, solve_lp, solve_lp_with};
pub use milp::{Milp, Row, Sense};
pub use model::{AssignModel, AssignOption, AssignProblem, AssignTarget, Scales, build};
pub use threshold::{Bottleneck, threshold_search};

use crate::candidates::Candidate;
use crate::scenario::{AssignOptions, MilpSolver, Scenario, TargetIx, VehicleIx};
use crate::solve_log::{self, Size, Solver, Verdict};
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

/// How the assignment went.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum AssignStatus {
    /// Proven optimal.
    Optimal,
    /// A feasible assignment, stopped at a limit with this relative gap to the bound.
    Feasible {
        /// (objective − bound) / max(|objective|, 1).
        gap: f64,
    },
    /// No assignment satisfies the constraints (team sizes, windows, attack-all).
    Infeasible,
    /// Stopped at a limit without any feasible assignment.
    Limit,
    /// The LP relaxation failed numerically.
    NumericalFailure,
    /// The chosen solver is not in this build ([`MilpSolver::Highs`] without the cargo
    /// feature `highs`; scenario validation rejects that, a hand-built `AssignOptions` may not).
    Unavailable,
}

impl BnbLimit {
    /// The option that sets it: `node_limit`, `time_limit_s`.
    pub fn option(&self) -> &'static str {
        match self {
            Self::Nodes => "node_limit",
            Self::Time => "time_limit_s",
        }
    }
}

impl AssignStatus {
    /// The name used in files: `optimal`, `feasible`, `infeasible`, `limit`, `numerical`,
    /// `unavailable`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Optimal => "optimal",
            Self::Feasible { .. } => "feasible",
            Self::Infeasible => "infeasible",
            Self::Limit => "limit",
            Self::NumericalFailure => "numerical",
            Self::Unavailable => "unavailable",
        }
    }

    /// What the status means for a reader, in one sentence.
    pub fn meaning(&self) -> &'static str {
        match self {
            Self::Optimal => "proven optimal",
            Self::Feasible { .. } => "feasible, not proven optimal",
            Self::Infeasible => {
                "no assignment meets the team sizes, the time windows and the attack rules \
                 with these candidates"
            }
            Self::Limit => {
                "stopped at a limit before any feasible assignment; raise [planner.assign] \
                 node_limit or time_limit_s"
            }
            Self::NumericalFailure => "the LP relaxation failed numerically",
            Self::Unavailable => "the chosen MILP solver is not in this build",
        }
    }
}

/// The assignment and the solver's statistics.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Assignment {
    /// How it went.
    pub status: AssignStatus,
    /// For each vehicle, the index of its option in the problem (None: not sent).
    pub chosen: Vec<Option<usize>>,
    /// Objective value (true costs).
    #[serde(with = "crate::json_f64")]
    pub objective: f64,
    /// Best lower bound.
    #[serde(with = "crate::json_f64")]
    pub bound: f64,
    /// Relative gap.
    #[serde(with = "crate::json_f64")]
    pub gap: f64,
    /// Branch-and-bound nodes.
    pub nodes: usize,
    /// Clarabel iterations, all LPs.
    pub lp_iterations: u64,
    /// Nodes whose LP could not be settled even at strict accuracy, kept in the bound
    /// unexplored (an assignment with any is never `Optimal`).
    pub unresolved: usize,
    /// The limit that stopped the search, if one did.
    pub stopped_by: Option<BnbLimit>,
    /// Wall time, ms (not deterministic).
    pub wall_ms: f64,
}

/// One kept assignment instance (`instances/assign/NAME.json`, beside `NAME.mps`): the
/// problem in plain data and the options it is solved under, so coplan's solver (which
/// needs the model's structure for its threshold search) and any MPS reader solve the same
/// model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AssignInstance {
    /// Its name (the MPS `NAME`).
    pub name: String,
    /// The objective, weights, limits and solver.
    pub options: AssignOptions,
    /// The problem.
    pub problem: AssignProblem,
}

impl AssignInstance {
    /// The model as free MPS, exactly as `coplan assign --export-mps` writes it.
    pub fn mps(&self) -> String {
        to_mps(&build(&self.problem, &self.options).milp, &self.name)
    }

    /// The same problem under `objective`, named `NAME-OBJECTIVE` (`mixed-7-minmax-length`).
    pub fn with_objective(&self, objective: crate::scenario::Objective) -> Self {
        Self {
            name: format!("{}-{}", self.name, objective.as_str()),
            options: AssignOptions {
                objective,
                ..self.options.clone()
            },
            problem: self.problem.clone(),
        }
    }

    /// Solves it with `solver`.
    pub fn solve(&self, solver: MilpSolver) -> Assignment {
        assign(
            &self.problem,
            &AssignOptions {
                solver,
                ..self.options.clone()
            },
        )
    }
}

impl Assignment {
    /// For a feasible assignment not proven optimal: the gap, why, and how to do better
    /// (`feasible, not proven optimal (gap 0.412 %): stopped at the node_limit (20000 nodes);
    /// raise [planner.assign] node_limit`). `None` for any other status.
    pub fn unproven(&self) -> Option<String> {
        let AssignStatus::Feasible { gap } = self.status else {
            return None;
        };
        let why = match self.stopped_by {
            Some(limit) => format!(
                "stopped at the {0} ({1} nodes); raise [planner.assign] {0}",
                limit.option(),
                self.nodes
            ),
            None => format!("{} node LP(s) clarabel could not settle", self.unresolved),
        };
        Some(format!(
            "feasible, not proven optimal (gap {:.3} %): {why}",
            gap * 100.0
        ))
    }
}

impl AssignProblem {
    /// The problem of a scenario's candidate table: one option per candidate (in table
    /// order), windows at the detection circle shifted by each vehicle's departure time and
    /// open-ended when `[planner.timing] stretch` lets paths be lengthened.
    pub fn from_candidates(scenario: &Scenario, candidates: &[Candidate]) -> Self {
        let stretch = scenario.planner().timing.stretch != crate::scenario::StretchMethod::None;
        let latest = |t: f64| if stretch { f64::INFINITY } else { t };
        let v_index = |c: &Candidate| scenario.vehicles().iter().position(|v| v.id == c.vehicle);
        let t_index = |c: &Candidate| scenario.targets().iter().position(|t| t.id == c.target);
        let options = candidates
            .iter()
            .filter_map(|c| {
                let (vi, ti) = (v_index(c)?, t_index(c)?);
                let depart = scenario.vehicles()[vi].start_s;
                Some(AssignOption {
                    vehicle: VehicleIx(vi),
                    target: TargetIx(ti),
                    length_m: c.length_m,
                    exposure: c.exposure,
                    window_s: [
                        depart + c.window.earliest_s,
                        latest(depart + c.window.latest_s),
                    ],
                })
            })
            .collect();
        let n = scenario.vehicles().len();
        let targets = scenario
            .targets()
            .iter()
            .map(|t| AssignTarget {
                priority: t.priority,
                team_min: t.team_min,
                team_max: t.team_max.unwrap_or(n as u32),
                excluded: Vec::new(),
            })
            .collect();
        Self {
            vehicles: n,
            targets,
            options,
        }
    }
}

/// Solves the assignment of `problem` under `opts`.
pub fn assign(problem: &AssignProblem, opts: &AssignOptions) -> Assignment {
    assign_capped(problem, opts, &[])
}

/// An extra row of the model (an ε-constraint, or a bound kept while polishing a point).
#[derive(Debug, Clone, PartialEq)]
pub enum Cap {
    /// Σ_o `per_option[o]`·x_o ≤ `at_most`, e.g. total length ≤ ε.
    Options {
        /// Row name in the model (and in MPS).
        name: String,
        /// One coefficient per option of the problem.
        per_option: Vec<f64>,
        /// The right-hand side.
        at_most: f64,
    },
    /// Acceptability (the model's rewards: targets attacked, team slots) at least this.
    RewardAtLeast(f64),
}

/// [`assign`] with extra rows `caps` in the model.
pub fn assign_capped(problem: &AssignProblem, opts: &AssignOptions, caps: &[Cap]) -> Assignment {
    let t0 = Instant::now();
    let mut model = build(problem, opts);
    for cap in caps {
        match cap {
            Cap::Options {
                name,
                per_option,
                at_most,
            } => {
                let coeffs = model
                    .x
                    .iter()
                    .zip(per_option)
                    .filter(|(_, a)| **a != 0.0)
                    .map(|(&x, &a)| (x, a))
                    .collect();
                model
                    .milp
                    .row(name.clone(), coeffs, milp::Sense::Le, *at_most);
            }
            Cap::RewardAtLeast(floor) => model::reward_floor_row(&mut model, *floor),
        }
    }
    let settings = BnbSettings {
        node_limit: opts.node_limit as usize,
        time_limit: opts.time_limit_s.map_or(Duration::MAX, |t| {
            Duration::try_from_secs_f64(t).unwrap_or(Duration::MAX)
        }),
        ..BnbSettings::default()
    };
    let Some(r) = solve(&model, opts, &settings) else {
        return Assignment {
            status: AssignStatus::Unavailable,
            chosen: vec![None; problem.vehicles],
            objective: f64::INFINITY,
            bound: f64::NEG_INFINITY,
            gap: f64::INFINITY,
            nodes: 0,
            lp_iterations: 0,
            unresolved: 0,
            stopped_by: None,
            wall_ms: t0.elapsed().as_secs_f64() * 1e3,
        };
    };
    let chosen = (0..problem.vehicles)
        .map(|v| {
            let x = r.x.as_ref()?;
            (0..problem.options.len())
                .find(|&i| problem.options[i].vehicle == VehicleIx(v) && x[model.x[i]] > 0.5)
        })
        .collect();
    let gap = if r.x.is_some() {
        (r.objective - r.bound).max(0.0) / r.objective.abs().max(1.0)
    } else {
        f64::INFINITY
    };
    let status = match r.status {
        BnbStatus::Optimal => AssignStatus::Optimal,
        BnbStatus::Infeasible => AssignStatus::Infeasible,
        BnbStatus::FeasibleAtLimit => AssignStatus::Feasible { gap },
        BnbStatus::LimitNoSolution => AssignStatus::Limit,
        BnbStatus::NumericalFailure => AssignStatus::NumericalFailure,
    };
    Assignment {
        status,
        chosen,
        objective: r.objective,
        bound: r.bound,
        gap,
        nodes: r.nodes,
        lp_iterations: r.lp_iterations,
        unresolved: r.unresolved,
        stopped_by: r.stopped_by,
        wall_ms: t0.elapsed().as_secs_f64() * 1e3,
    }
}

/// The model solved by the chosen solver; `None` when that solver is not in this build.
fn solve(model: &AssignModel, opts: &AssignOptions, settings: &BnbSettings) -> Option<BnbResult> {
    let solver = match opts.solver {
        MilpSolver::Coplan => Solver::Bnb,
        MilpSolver::Highs => Solver::Highs,
    };
    let m = &model.milp;
    let size = Size {
        variables: m.len() as u64,
        constraints: m.rows.len() as u64,
        nonzeros: m.rows.iter().map(|r| r.coeffs.len() as u64).sum(),
    };
    solve_log::timed(|| {
        if solve_log::forced(solver) {
            let failed = BnbResult::nothing(BnbStatus::NumericalFailure);
            return (Some(failed), solve_log::Call::forced(solver, size));
        }
        let r = solve_milp(model, opts, settings);
        let call = r.as_ref().map_or_else(
            || solve_log::Call::new(solver, size, "not in this build", Verdict::Failed, 0),
            |r| milp_call(solver, size, r),
        );
        (r, call)
    })
}

/// The solve record of a finished search.
fn milp_call(solver: Solver, size: Size, r: &BnbResult) -> solve_log::Call {
    let verdict = match r.status {
        BnbStatus::Optimal | BnbStatus::Infeasible => Verdict::Optimal,
        BnbStatus::FeasibleAtLimit => Verdict::Inexact,
        BnbStatus::LimitNoSolution | BnbStatus::NumericalFailure => Verdict::Failed,
    };
    let status = format!("{:?}", r.status);
    let mut call = solve_log::Call::new(solver, size, &status, verdict, r.nodes as u64);
    call.finals.objective = r.x.is_some().then_some(r.objective);
    call.finals.bound = r.bound.is_finite().then_some(r.bound);
    call.stop = match (r.stopped_by, r.status) {
        (Some(BnbLimit::Nodes), _) => "node limit".into(),
        (Some(BnbLimit::Time), _) => "time limit".into(),
        (None, BnbStatus::Optimal) => "gap closed".into(),
        (None, BnbStatus::Infeasible) => "proven infeasible".into(),
        (None, _) => "root LP failed".into(),
    };
    call
}

/// [`solve`] without its record.
fn solve_milp(
    model: &AssignModel,
    opts: &AssignOptions,
    settings: &BnbSettings,
) -> Option<BnbResult> {
    match opts.solver {
        MilpSolver::Coplan => {
            // Min-max objectives by threshold search (exact, and far fewer nodes), the plain
            // search when a sub-search cannot be proven. Satisficing ties the terms together,
            // so not there.
            let threshold = model
                .bottleneck
                .as_ref()
                .filter(|_| opts.satisficing.is_none())
                .and_then(|b| threshold::threshold_search(&model.milp, b, settings));
            Some(threshold.unwrap_or_else(|| branch_and_bound(&model.milp, settings)))
        }
        #[cfg(feature = "highs")]
        MilpSolver::Highs => Some(highs::solve_highs(&model.milp, settings)),
        #[cfg(not(feature = "highs"))]
        MilpSolver::Highs => None,
    }
}
