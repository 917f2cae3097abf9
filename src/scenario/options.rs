//! Planner options (`[planner]`): plain data with documented units and defaults.

use serde::{Deserialize, Serialize};

/// Which candidate-path generator(s) the planner runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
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
#[serde(default, deny_unknown_fields)]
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
}

/// Options of the Voronoi roadmap, `[planner.roadmap]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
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
#[serde(default, deny_unknown_fields)]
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
        }
    }
}
