//! Options of the flight simulation, `[sim]`.

use crate::error::Issue;
use crate::error::Rule;
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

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

/// Who replans after a pop-up threat enters a path's danger area (`[sim] replan_scope`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplanScope {
    /// Paper §IV.B: every flying member of each team with an affected vehicle gets a new
    /// candidate set from where it is (the affected: every replanner's path; the others:
    /// their current path and the plan's global method from where they are), and the timing
    /// stage matches TOT* again over those sets. Default.
    #[default]
    Team,
    /// Only the affected vehicles get a new path (the first the strategy chain finds); the
    /// timing stage re-times their teams with every other member on its current path.
    Affected,
}

impl ReplanScope {
    /// The name used in files: `team`, `affected`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Team => "team",
            Self::Affected => "affected",
        }
    }
}

/// What the team learns of a pop-up threat when it detects it (`[sim] popup_model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PopupModel {
    /// Its critical and danger radii as the file gives them, at once. Default.
    #[default]
    Known,
    /// Paper §III.C: the danger radius is the distance at detection; the critical radius is
    /// estimated from the radar power received over the first `estimate_s` seconds of
    /// observation (every flying vehicle within sensor range samples it every `dt_s`, with
    /// `power_noise_db` of noise); replanning waits for the estimate.
    Paper,
}

impl PopupModel {
    /// The name used in files: `known`, `paper`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Known => "known",
            Self::Paper => "paper",
        }
    }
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
    /// Who replans. Default `team`.
    pub replan_scope: ReplanScope,
    /// What a detection reveals of a pop-up. Default `known`.
    pub popup_model: PopupModel,
    /// Seconds of observation before a pop-up's critical radius is estimated (`paper` model;
    /// 0 to 600). Default 3.
    pub estimate_s: f64,
    /// Standard deviation of each received-power sample, dB (`paper` model; 0 to 20).
    /// Default 1.
    pub power_noise_db: f64,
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
            replan_scope: ReplanScope::Team,
            popup_model: PopupModel::Known,
            estimate_s: 3.0,
            power_noise_db: 1.0,
            chain_masses: 24,
            rediffusion_steps: 400,
            dropout: Vec::new(),
        }
    }
}

impl SimOptions {
    /// Every broken rule of `[sim]` that needs nothing else of the file (that each drop-out
    /// names a vehicle is the scenario validator's).
    pub fn validate(&self) -> Vec<Issue> {
        let item = "sim";
        let mut c = Checks::default();
        for (field, v, fix) in [
            (
                "dt_s",
                self.dt_s,
                "give the sample spacing in seconds, e.g. 0.5",
            ),
            (
                "tracking_length_m",
                self.tracking_length_m,
                "give the path-following length scale in metres, e.g. 150",
            ),
        ] {
            c.range(v > 0.0, item, field, v, "must be positive", fix);
        }
        for (field, v, lo, hi) in [
            ("substeps", self.substeps, 1, 1000),
            ("chain_masses", self.chain_masses, 4, 1000),
            ("rediffusion_steps", self.rediffusion_steps, 1, 1_000_000),
        ] {
            if !(lo..=hi).contains(&v) {
                c.push(
                    Rule::OutOfRange,
                    item,
                    field,
                    v.to_string(),
                    &format!("is outside {lo}..={hi}"),
                    "give a count inside that range",
                );
            }
        }
        for (field, v, fix) in [
            (
                "estimate_s",
                self.estimate_s,
                "give the observation time in seconds, e.g. 3",
            ),
            (
                "power_noise_db",
                self.power_noise_db,
                "give the noise's standard deviation in dB, e.g. 1 (0: exact samples)",
            ),
        ] {
            c.range(v >= 0.0, item, field, v, "is negative", fix);
        }
        for d in &self.dropout {
            c.range(
                d.at_s >= 0.0,
                "sim.dropout",
                "at_s",
                d.at_s,
                "is negative",
                "give a time ≥ 0 in seconds",
            );
            c.in_ranges("sim.dropout", &[("at_s", d.at_s, 0.0, 1e6)]);
        }
        c.in_ranges(
            item,
            &[
                ("dt_s", self.dt_s, 0.01, 10.0),
                ("tracking_length_m", self.tracking_length_m, 0.0, 1e5),
                ("estimate_s", self.estimate_s, 0.0, 600.0),
                ("power_noise_db", self.power_noise_db, 0.0, 20.0),
            ],
        );
        let step = self.dt_s / f64::from(self.substeps.max(1));
        if self.dt_s >= 0.01 && step < 1e-3 {
            c.push(
                Rule::OutOfRange,
                item,
                "substeps",
                self.substeps.to_string(),
                &format!("makes the integration step dt_s/substeps = {step:.2e} s, below 1 ms"),
                "use fewer substeps or a larger dt_s",
            );
        }
        c.issues
    }
}
