//! Options of the Voronoi roadmap, `[planner.roadmap]`.

use crate::error::Issue;
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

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

impl RoadmapOptions {
    /// Every broken rule of `[planner.roadmap]`.
    pub fn validate(&self) -> Vec<Issue> {
        let mut c = Checks::default();
        let share = self.max_shared_fraction;
        c.range(
            share > 0.0 && share <= 1.0,
            "planner.roadmap",
            "max_shared_fraction",
            share,
            "is outside (0, 1]",
            "give the largest fraction of a path's length it may share with a cheaper one (1 keeps all)",
        );
        c.issues
    }
}
