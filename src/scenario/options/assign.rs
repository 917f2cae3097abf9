//! Options of the target assignment, `[planner.assign]`.

use crate::error::Issue;
use crate::error::Rule;
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

/// The assignment objective (`[planner.assign] objective`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// Beard & McLain's four weighted terms: group length, group exposure, vehicles per
    /// target, targets attacked (default).
    #[default]
    Weighted,
    /// The group-length term replaced by the longest member path (bottleneck).
    MinmaxLength,
    /// The group-length term replaced by the latest earliest-arrival (bottleneck).
    MinmaxArrival,
}

impl Objective {
    /// Every objective, in a fixed order.
    pub const ALL: [Objective; 3] = [
        Objective::Weighted,
        Objective::MinmaxLength,
        Objective::MinmaxArrival,
    ];

    /// The name used in files and on the command line: `weighted`, `minmax-length`,
    /// `minmax-arrival`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Weighted => "weighted",
            Self::MinmaxLength => "minmax-length",
            Self::MinmaxArrival => "minmax-arrival",
        }
    }

    /// The objective of that name.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.as_str() == name)
    }
}

/// The solver of the assignment MILP (`[planner.assign] solver`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum MilpSolver {
    /// coplan's own branch and bound over clarabel LPs, with the threshold search for the
    /// min-max objectives (default).
    #[default]
    Coplan,
    /// HiGHS, the reference solver, on the same model: only in a build with the cargo
    /// feature `highs` (scenario validation says so otherwise).
    Highs,
}

impl MilpSolver {
    /// The name used in files and on the command line: `coplan`, `highs`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Coplan => "coplan",
            Self::Highs => "highs",
        }
    }

    /// Whether this build can run it (`highs` needs the cargo feature of that name).
    pub fn available(&self) -> bool {
        match self {
            Self::Coplan => true,
            Self::Highs => cfg!(feature = "highs"),
        }
    }
}

/// Weights of the four objective terms (dimensionless; each term is normalised).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AssignWeights {
    /// Group path length Σ L / L̄ (L̄ the longest candidate). Default 1.
    pub length: f64,
    /// Group exposure Σ E / Ē (Ē the largest candidate exposure). Default 1.
    pub exposure: f64,
    /// Vehicles per target: reward Σ_m Σ_{r ≤ n_m} 1/r (diminishing). Default 1.
    pub vehicles: f64,
    /// Targets attacked: reward Σ priority·y / Σ priority. Default 10.
    pub targets: f64,
}

impl Default for AssignWeights {
    fn default() -> Self {
        Self {
            length: 1.0,
            exposure: 1.0,
            vehicles: 1.0,
            targets: 10.0,
        }
    }
}

/// Options of the target assignment, `[planner.assign]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AssignOptions {
    /// The objective. Default `weighted`.
    pub objective: Objective,
    /// The term weights.
    pub weights: AssignWeights,
    /// Every target must be attacked (a SEAD mission strikes all its targets). Default true;
    /// false lets the targets-attacked term decide.
    pub attack_all: bool,
    /// Timing compatibility: a team's time over target must lie in every member's arrival
    /// window. Default true.
    pub timing: bool,
    /// Satisficing: acceptability ≥ q·rejectability (Beard & McLain). Default none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub satisficing: Option<f64>,
    /// Branch-and-bound node limit. Default 20 000.
    pub node_limit: u32,
    /// Branch-and-bound wall-time limit, s. Default none: the node limit alone stops the
    /// search, so the same input gives the same assignment on every machine.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_limit_s: Option<f64>,
    /// The MILP solver. Default `coplan`.
    pub solver: MilpSolver,
}

impl Default for AssignOptions {
    fn default() -> Self {
        Self {
            objective: Objective::Weighted,
            weights: AssignWeights::default(),
            attack_all: true,
            timing: true,
            satisficing: None,
            node_limit: 20_000,
            time_limit_s: None,
            solver: MilpSolver::Coplan,
        }
    }
}

impl AssignOptions {
    /// Every broken rule of `[planner.assign]`.
    pub fn validate(&self) -> Vec<Issue> {
        let item = "planner.assign";
        let mut c = Checks::default();
        let w = &self.weights;
        for (field, v) in [
            ("weights.length", w.length),
            ("weights.exposure", w.exposure),
            ("weights.vehicles", w.vehicles),
            ("weights.targets", w.targets),
        ] {
            c.range(v >= 0.0, item, field, v, "is negative", "give a weight ≥ 0");
        }
        if let Some(q) = self.satisficing {
            c.range(
                q >= 0.0,
                item,
                "satisficing",
                q,
                "is negative",
                "give q ≥ 0 (acceptability ≥ q·rejectability)",
            );
        }
        if let Some(limit) = self.time_limit_s {
            c.range(
                limit > 0.0,
                item,
                "time_limit_s",
                limit,
                "must be positive",
                "give a time limit in seconds, or leave it out for none",
            );
        }
        if !self.solver.available() {
            c.push(
                Rule::NotBuilt,
                item,
                "solver",
                format!("{:?}", self.solver.as_str()),
                "is not in this build of coplan",
                "build with `cargo build --release --features highs` (needs cmake, a C++ compiler \
                 and libclang), or use solver = \"coplan\"",
            );
        }
        c.in_ranges(
            item,
            &[
                ("weights.length", w.length, 0.0, 1e6),
                ("weights.exposure", w.exposure, 0.0, 1e6),
                ("weights.vehicles", w.vehicles, 0.0, 1e6),
                ("weights.targets", w.targets, 0.0, 1e6),
                ("satisficing", self.satisficing.unwrap_or(0.0), 0.0, 1e6),
                ("time_limit_s", self.time_limit_s.unwrap_or(1.0), 0.0, 1e6),
            ],
        );
        c.issues
    }
}
