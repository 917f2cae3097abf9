//! Work and memory budgets, `[limits]`.

use serde::{Deserialize, Serialize};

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
