//! Planner options (`[planner]`): plain data with documented units and defaults.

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
    /// Options of the diffusion potential field (`[planner.field]`).
    pub field: FieldOptions,
    /// Options of the Voronoi roadmap (`[planner.roadmap]`).
    pub roadmap: RoadmapOptions,
    /// Options of the target assignment (`[planner.assign]`).
    pub assign: AssignOptions,
    /// Options of the simultaneous-arrival stage (`[planner.timing]`).
    pub timing: TimingOptions,
}

/// What a team's time over target minimises (`[planner.timing] criterion`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TotCriterion {
    /// Σ of the members' coordination functions (default).
    #[default]
    Sum,
    /// The largest member cost.
    Max,
    /// The earliest time every member can make.
    Earliest,
}

/// How a path too short for TOT* at the slowest speed is lengthened
/// (`[planner.timing] stretch`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StretchMethod {
    /// Sequence of convex programs in clarabel, loiter orbits when that fails (default).
    #[default]
    Convex,
    /// Loiter orbits only.
    Loiter,
    /// Never: a team whose windows do not meet gets a status.
    None,
}

/// Options of the simultaneous-arrival stage, `[planner.timing]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TimingOptions {
    /// What TOT* minimises. Default `sum`.
    pub criterion: TotCriterion,
    /// Smallest angle between two members' entry points on the detection circle, degrees
    /// (≥ 0). Default 20: about 1 km apart on the paper's 3 km circle.
    pub entry_separation_deg: f64,
    /// A member whose entry point moves leaves its path this far outside the detection
    /// circle and flies straight to the new point, m (> 0). Default 3000.
    pub approach_m: f64,
    /// How paths are lengthened. Default `convex`.
    pub stretch: StretchMethod,
    /// Segments of a stretched path. Default 50.
    pub stretch_segments: u32,
}

impl Default for TimingOptions {
    fn default() -> Self {
        Self {
            criterion: TotCriterion::Sum,
            entry_separation_deg: 20.0,
            approach_m: 3000.0,
            stretch: StretchMethod::Convex,
            stretch_segments: 50,
        }
    }
}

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

/// Options of the Voronoi roadmap, `[planner.roadmap]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RoadmapOptions {
    /// Diversity filter: a path sharing more than this fraction of its length with a cheaper
    /// kept path is dropped (Yen is then asked for more paths, up to 4k). In (0, 1]; default 1,
    /// which keeps every path.
    pub max_shared_fraction: f64,
}

impl Default for RoadmapOptions {
    fn default() -> Self {
        Self {
            max_shared_fraction: 1.0,
        }
    }
}

/// Options of the diffusion potential field (paper Eq. 4–7), `[planner.field]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FieldOptions {
    /// Diffusivity a, m²/s (> 0). Default 1. Only the ratio g/a shapes the steady field.
    pub diffusivity_m2ps: f64,
    /// Decay (disintegration) rate g, 1/s (≥ 0). Default 0: the harmonic field.
    pub decay_per_s: f64,
    /// Value held at the goal cell. Default 1000 (paper Eq. 5).
    pub goal_value: f64,
    /// Strength k of the sink-at-start field (> 0): the start cell is held at −k·u(start),
    /// with u(start) the steady field's value there. Default 10. (The paper's absolute −10
    /// against a source of 1000 swamps a field that is ~10⁻⁹ at the start: then at most one
    /// of 16 directions reaches the goal; k = 10 reproduces Fig. 8, most reach, a few stop.)
    pub sink_strength: f64,
    /// Explicit step as a fraction f of the stable step h²/(4a + g·h²), in (0, 1]. Default 1.
    pub time_step_fraction: f64,
    /// Steps of the unsteady scheme at which snapshot fields give extra candidates. Empty: no
    /// snapshots. Default [1000, 3000]: the paper's 5000 and 10 000 (Fig. 7) are, on the paper
    /// scenario's 250² grid, within 132 m and 17 m of the steady streamline (converged), while
    /// 1000 and 3000 steps give routes up to 4.4 km apart (docs/algorithms.md).
    pub snapshot_steps: Vec<u32>,
    /// Gain k of the repulsive term (Eq. 7), dimensionless with distance in danger radii, ≥ 0.
    /// Default 0.25 (the paper finds k ∈ (0, 0.5) works best). 0 disables the repulse candidate.
    pub repulsion_gain: f64,
    /// Initial directions around the start in the sink-at-start field. Default 16; 0 disables.
    pub sink_directions: u32,
    /// Relative residual of the steady solve. Default 1e-8.
    pub tolerance: f64,
    /// Streamline step as a fraction of the cell size. Default 0.5.
    pub step_cells: f64,
    /// Simplification tolerance of streamlines, m: every traced point stays within it.
    /// Default 10.
    pub simplify_m: f64,
}

impl Default for FieldOptions {
    fn default() -> Self {
        Self {
            diffusivity_m2ps: 1.0,
            decay_per_s: 0.0,
            goal_value: 1000.0,
            sink_strength: 10.0,
            time_step_fraction: 1.0,
            snapshot_steps: vec![1000, 3000],
            repulsion_gain: 0.25,
            sink_directions: 16,
            tolerance: 1e-8,
            step_cells: 0.5,
            simplify_m: 10.0,
        }
    }
}

impl FieldOptions {
    /// γ = g·h²/a for cells of side `cell_m`.
    pub fn gamma(&self, cell_m: f64) -> f64 {
        self.decay_per_s * cell_m * cell_m / self.diffusivity_m2ps
    }

    /// The explicit time step τ = f·h²/(4a + g·h²), s.
    pub fn time_step_s(&self, cell_m: f64) -> f64 {
        let h2 = cell_m * cell_m;
        self.time_step_fraction * h2 / (4.0 * self.diffusivity_m2ps + self.decay_per_s * h2)
    }
}

impl Default for PlannerOptions {
    fn default() -> Self {
        Self {
            method: Method::Field,
            grid_cell_m: 100.0,
            lambda: 0.5,
            k_paths: 5,
            field: FieldOptions::default(),
            roadmap: RoadmapOptions::default(),
            assign: AssignOptions::default(),
            timing: TimingOptions::default(),
        }
    }
}

/// How the simulation replans after a pop-up threat enters a path's danger area
/// (`[sim] replan`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplanStrategy {
    /// Chain of masses, then the scanning route, then the global method of the plan
    /// (re-diffusion for the field, the rebuilt roadmap for Voronoi). Default.
    #[default]
    Auto,
    /// Chain of masses only.
    ChainOfMasses,
    /// Scanning route only.
    Scanning,
    /// Re-diffusion of the field only.
    Rediffusion,
    /// Rebuilt Voronoi roadmap only.
    Voronoi,
}

/// A vehicle that leaves the mission at a given time (`[[sim.dropout]]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dropout {
    /// The vehicle's id.
    pub vehicle: String,
    /// When it drops out, s from the common epoch (≥ 0).
    pub at_s: f64,
}

/// Options of the flight simulation, `[sim]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SimOptions {
    /// Sample spacing of the recorded tracks, s (> 0). Default 0.5.
    pub dt_s: f64,
    /// Integration steps per sample (≥ 1). Default 10.
    pub substeps: u32,
    /// Length scale L of the path-following law, m (> 0): lateral errors decay like
    /// (1 + vt/L)·e^(−vt/L). Default 150.
    pub tracking_length_m: f64,
    /// Replanning strategy. Default `auto`.
    pub replan: ReplanStrategy,
    /// Masses of the chain (≥ 4). Default 24.
    pub chain_masses: u32,
    /// Explicit steps of the warm-started re-diffusion (≥ 1). Default 400.
    pub rediffusion_steps: u32,
    /// Vehicles that drop out, and when.
    pub dropout: Vec<Dropout>,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            dt_s: 0.5,
            substeps: 10,
            tracking_length_m: 150.0,
            replan: ReplanStrategy::Auto,
            chain_masses: 24,
            rediffusion_steps: 400,
            dropout: Vec::new(),
        }
    }
}

/// Budgets that stop work before it would exhaust memory or time (`[limits]`). Checked by
/// `check` before anything is allocated; raise one to allow a larger run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Limits {
    /// Most vehicles. Default 200.
    pub max_vehicles: u32,
    /// Most targets. Default 50.
    pub max_targets: u32,
    /// Most threats, known and pop-up. Default 2000.
    pub max_threats: u32,
    /// Most obstacle vertices, all obstacles together. Default 10 000.
    pub max_obstacle_vertices: u32,
    /// Most cells of one diffusion grid. Default 4 194 304 (2048²; about 0.4 GB of solver
    /// arrays).
    pub max_grid_cells: f64,
    /// Most cell-solves of the field method: grid cells × targets × (1 + vehicles), one
    /// steady solve per target and one sink-at-start solve per vehicle and target. Default
    /// 2·10⁷ (about a minute on one core).
    pub max_field_cell_solves: f64,
    /// Most explicit cell updates for the unsteady snapshots: grid cells × the largest
    /// snapshot step × targets. Default 5·10¹⁰ (about 25 s at 2 G updates/s).
    pub max_explicit_updates: f64,
    /// Most roadmap work: vehicles × targets × k_paths × (threats + obstacle vertices).
    /// Default 2·10⁷ (about 20 s).
    pub max_roadmap_work: f64,
    /// Most points of one planned path (loiter orbits and stretched paths included).
    /// Default 100 000.
    pub max_path_points: u32,
    /// Most integration steps of a simulation, over all vehicles. Default 5·10⁷.
    pub max_sim_steps: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_vehicles: 200,
            max_targets: 50,
            max_threats: 2000,
            max_obstacle_vertices: 10_000,
            max_grid_cells: 4_194_304.0,
            max_field_cell_solves: 2e7,
            max_explicit_updates: 5e10,
            max_roadmap_work: 2e7,
            max_path_points: 100_000,
            max_sim_steps: 5e7,
        }
    }
}
