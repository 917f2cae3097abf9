//! Options of the diffusion potential field, `[planner.field]`.

use crate::error::Issue;
use crate::error::Rule;
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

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

impl FieldOptions {
    /// Every broken rule of `[planner.field]`.
    pub fn validate(&self) -> Vec<Issue> {
        let item = "planner.field";
        let mut c = Checks::default();
        let checks: [(&str, f64, bool, &str); 8] = [
            (
                "diffusivity_m2ps",
                self.diffusivity_m2ps,
                self.diffusivity_m2ps > 0.0,
                "give a diffusivity > 0 in m²/s",
            ),
            (
                "decay_per_s",
                self.decay_per_s,
                self.decay_per_s >= 0.0,
                "give a decay rate ≥ 0 in 1/s",
            ),
            (
                "goal_value",
                self.goal_value,
                self.goal_value > 0.0,
                "the goal must hold a positive value (paper: 1000)",
            ),
            (
                "sink_strength",
                self.sink_strength,
                self.sink_strength > 0.0,
                "give a sink strength > 0 (10 is a good start)",
            ),
            (
                "time_step_fraction",
                self.time_step_fraction,
                self.time_step_fraction > 0.0 && self.time_step_fraction <= 1.0,
                "pick a fraction in (0, 1]; above 1 the explicit scheme diverges",
            ),
            (
                "repulsion_gain",
                self.repulsion_gain,
                self.repulsion_gain >= 0.0,
                "give a gain ≥ 0 (0.25 is a good start)",
            ),
            (
                "tolerance",
                self.tolerance,
                self.tolerance > 0.0 && self.tolerance <= 1e-2,
                "pick a relative residual in (0, 0.01]",
            ),
            (
                "step_cells",
                self.step_cells,
                self.step_cells > 0.0 && self.step_cells <= 2.0,
                "pick a step of 0.1 to 2 cells",
            ),
        ];
        for (field, value, ok, fix) in checks {
            c.range(ok, item, field, value, "is out of range", fix);
        }
        c.range(
            self.simplify_m >= 0.0,
            item,
            "simplify_m",
            self.simplify_m,
            "is negative",
            "give a tolerance ≥ 0 in metres",
        );
        if self.sink_directions > 360 {
            c.push(
                Rule::OutOfRange,
                item,
                "sink_directions",
                self.sink_directions.to_string(),
                "is above 360",
                "ask for at most 360 directions",
            );
        }
        if let Some(&big) = self.snapshot_steps.iter().find(|&&s| s > 10_000_000) {
            c.push(
                Rule::OutOfRange,
                item,
                "snapshot_steps",
                big.to_string(),
                "is above 10 000 000 steps",
                "the steady field is the limit of long runs: ask for fewer steps",
            );
        }
        c.in_ranges(
            item,
            &[
                ("diffusivity_m2ps", self.diffusivity_m2ps, 0.0, 1e9),
                ("decay_per_s", self.decay_per_s, 0.0, 1e3),
                ("goal_value", self.goal_value, 0.0, 1e9),
                ("sink_strength", self.sink_strength, 0.0, 1e6),
                ("repulsion_gain", self.repulsion_gain, 0.0, 100.0),
                ("simplify_m", self.simplify_m, 0.0, 1e5),
            ],
        );
        c.issues
    }
}
