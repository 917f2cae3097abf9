//! Planner options (`[planner]`) and the simulation's and budgets' (`[sim]`, `[limits]`):
//! plain data with documented units and defaults, one file per stage. Each options struct
//! checks its own fields (`validate`, as clarabel's settings do); the scenario validator
//! calls them and adds the rules that need more than one part of the file.

mod assign;
mod field;
mod limits;
mod refine;
mod roadmap;
mod sim;
mod timing;

pub use assign::{AssignOptions, AssignWeights, MilpSolver, Objective};
pub use field::FieldOptions;
pub use limits::Limits;
pub use refine::RefineOptions;
pub use roadmap::RoadmapOptions;
pub use sim::{Dropout, PopupModel, ReplanScope, ReplanStrategy, SimOptions};
pub use timing::{StretchMethod, TimingOptions, TotCriterion};

use crate::error::{Issue, Rule};
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

/// Which candidate-path generator(s) the planner runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Diffusion potential field (paper §III), the default.
    #[default]
    Field,
    /// Voronoi roadmap with Yen's k-shortest paths (paper §II).
    Voronoi,
    /// Both generators, candidates pooled.
    Both,
}

impl Method {
    /// The name used in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Field => "field",
            Self::Voronoi => "voronoi",
            Self::Both => "both",
        }
    }
}

/// Options of the planner. Every field is optional in the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlannerOptions {
    /// Candidate generator. Default `field`.
    pub method: Method,
    /// Side of a square cell of the diffusion grid, m. Default 100 (250 × 250 cells on the
    /// paper's 25 km field).
    pub grid_cell_m: f64,
    /// Weight of normalised length against normalised exposure in the path cost (paper
    /// Eq. 3), in [0, 1]. Default 0.5.
    pub lambda: f64,
    /// Number of k-shortest Voronoi paths per (vehicle, target). Default 5.
    pub k_paths: u32,
    /// Smallest distance every planned path keeps from the known critical areas and the
    /// obstacles, m: honoured by both generators, the smoothing, the stretch and the
    /// replanners, and checked exactly by the final gate. Default 0 (the paper's rule: the
    /// critical area's edge may be touched); starts and targets must keep it too.
    pub clearance_m: f64,
    /// Options of the diffusion potential field (`[planner.field]`).
    pub field: FieldOptions,
    /// Options of the Voronoi roadmap (`[planner.roadmap]`).
    pub roadmap: RoadmapOptions,
    /// Options of the refinement of every candidate (`[planner.refine]`).
    pub refine: RefineOptions,
    /// Options of the target assignment (`[planner.assign]`).
    pub assign: AssignOptions,
    /// Options of the simultaneous-arrival stage (`[planner.timing]`).
    pub timing: TimingOptions,
}

impl Default for PlannerOptions {
    fn default() -> Self {
        Self {
            method: Method::Field,
            grid_cell_m: 100.0,
            lambda: 0.5,
            k_paths: 5,
            clearance_m: 0.0,
            field: FieldOptions::default(),
            roadmap: RoadmapOptions::default(),
            refine: RefineOptions::default(),
            assign: AssignOptions::default(),
            timing: TimingOptions::default(),
        }
    }
}

impl PlannerOptions {
    /// Every broken rule of `[planner]` and its stage tables that needs nothing else of the
    /// file (the grid size against the area and `[limits]` is the scenario validator's).
    pub fn validate(&self) -> Vec<Issue> {
        let mut c = Checks::default();
        c.issues.extend(self.field.validate());
        c.issues.extend(self.assign.validate());
        c.issues.extend(self.timing.validate());
        c.issues.extend(self.roadmap.validate());
        c.issues.extend(self.refine.validate());
        c.range(
            (0.0..=1.0).contains(&self.lambda),
            "planner",
            "lambda",
            self.lambda,
            "is outside [0, 1]",
            "λ weighs length against exposure: pick a value from 0 to 1",
        );
        c.range(
            (0.0..=1e5).contains(&self.clearance_m),
            "planner",
            "clearance_m",
            self.clearance_m,
            "is outside [0, 100000]",
            "give the distance in metres every path keeps from critical areas and obstacles (0 for none)",
        );
        if self.k_paths > 1000 {
            c.push(
                Rule::OutOfRange,
                "planner",
                "k_paths",
                self.k_paths.to_string(),
                "is above 1000",
                "ask for at most 1000 paths per vehicle and target",
            );
        }
        c.in_ranges("planner", &[("grid_cell_m", self.grid_cell_m, 0.0, 1e5)]);
        c.issues
    }
}
