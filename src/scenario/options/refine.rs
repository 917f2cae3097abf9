//! Options of the candidate refinement, `[planner.refine]`.

use crate::error::{Issue, Rule};
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

/// Options of the refinement of every candidate by a sequence of convex programs
/// (`[planner.refine]`, docs/algorithms.md "Refinement").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RefineOptions {
    /// Refine the candidates; false (the default, until refinement is fast enough to keep
    /// on: docs/algorithms.md) keeps the generators' paths as they are.
    pub enabled: bool,
    /// Most convex programs solved per candidate. Default 12.
    pub max_iterations: u32,
    /// Weight of the smoothness term Σ‖p_{j+1} − 2p_j + p_{j−1}‖² against the cost, ≥ 0
    /// (dimensionless: the term is scaled by the seed's cost and the number of points). It
    /// also keeps the points evenly spaced, without which they bunch up along the path and
    /// its corners grow too sharp to fly. Default 1e-3.
    pub smoothness: f64,
    /// First-order stop: the refinement ends when the convex model around the current path
    /// predicts a decrease of the cost below this fraction of it. In (0, 0.1]; default 1e-3.
    pub tolerance: f64,
    /// Segments the path is refined over (every vertex of the seed is kept, long segments
    /// are split so there are about this many; a seed with more vertices than half of them is
    /// simplified first). Default 24.
    pub segments: u32,
    /// Refine one seed per homotopy class of each set (one generator's candidates of one
    /// vehicle and target): the cheapest; the other seeds of its class, which pass every
    /// keep-out shape on the same side, are left out (refined, they mostly end as
    /// near-duplicates of it, and its refined path costs no more than any of them).
    /// Default true; false refines every seed.
    pub one_per_class: bool,
}

impl Default for RefineOptions {
    fn default() -> Self {
        Self {
            enabled: false,
            max_iterations: 12,
            smoothness: 1e-3,
            tolerance: 1e-3,
            segments: 24,
            one_per_class: true,
        }
    }
}

impl RefineOptions {
    /// Every broken rule of `[planner.refine]`.
    pub fn validate(&self) -> Vec<Issue> {
        let item = "planner.refine";
        let mut c = Checks::default();
        if !(1..=1000).contains(&self.max_iterations) {
            c.push(
                Rule::OutOfRange,
                item,
                "max_iterations",
                self.max_iterations.to_string(),
                "is outside 1..=1000",
                "give the most convex programs per candidate, e.g. 12 (enabled = false turns refinement off)",
            );
        }
        if !(4..=500).contains(&self.segments) {
            c.push(
                Rule::OutOfRange,
                item,
                "segments",
                self.segments.to_string(),
                "is outside 4..=500",
                "give the number of segments a path is refined over, e.g. 24",
            );
        }
        c.range(
            self.tolerance > 0.0 && self.tolerance <= 0.1,
            item,
            "tolerance",
            self.tolerance,
            "is outside (0, 0.1]",
            "give the relative predicted decrease at which refinement stops, e.g. 0.001",
        );
        c.range(
            self.smoothness >= 0.0 && self.smoothness <= 1e3,
            item,
            "smoothness",
            self.smoothness,
            "is outside [0, 1000]",
            "give the weight of the smoothness term, 0 for none",
        );
        c.issues
    }
}
