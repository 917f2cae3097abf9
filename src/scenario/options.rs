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
}

impl Default for PlannerOptions {
    fn default() -> Self {
        Self {
            method: Method::Field,
            grid_cell_m: 100.0,
            lambda: 0.5,
            k_paths: 5,
        }
    }
}
