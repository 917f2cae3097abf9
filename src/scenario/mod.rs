//! The problem: area, vehicles, targets, threats (known and pop-up), obstacles and planner
//! options, loaded from TOML or JSON and validated once; a [`Scenario`] is immutable and
//! always valid.
//!
//! Entry points: [`Scenario::load`], [`Scenario::from_str_as`], [`Scenario::paper`].

mod checks;
mod ids;
mod load;
mod model;
mod options;
mod validate;

pub use ids::{ObstacleId, TargetId, TargetIx, ThreatId, ThreatIx, VehicleId, VehicleIx};
pub use load::Format;
pub use model::{Area, ObstacleSpec, ScenarioFile, SpeedRange, Target, Threat, Vehicle};
pub use options::{
    AssignOptions, AssignWeights, Dropout, FieldOptions, Limits, Method, MilpSolver, Objective,
    PlannerOptions, PopupModel, RefineOptions, ReplanScope, ReplanStrategy, RoadmapOptions,
    SimOptions, StretchMethod, TimingOptions, TotCriterion,
};
pub use validate::{MAX_AREA_EXTENT_M, MAX_GRID_CELLS};

use crate::error::{Error, Result};
use crate::geom::Polygon;
use std::path::Path;

/// The paper's scenario (problems/paper.toml), built into the binary as the default.
pub const PAPER_TOML: &str = include_str!("../../problems/paper.toml");

/// A validated scenario. Only [`Scenario::new`] and the loaders build one.
#[derive(Debug, Clone)]
pub struct Scenario {
    file: ScenarioFile,
    obstacles: Vec<Obstacle>,
}

/// A validated obstacle: its id and its simple polygon.
#[derive(Debug, Clone)]
pub struct Obstacle {
    /// Id from the file.
    pub id: ObstacleId,
    /// The polygon, m.
    pub polygon: Polygon,
}

impl Scenario {
    /// Validates `file`; `origin` names its source in error messages.
    pub fn new(file: ScenarioFile, origin: &str) -> Result<Self> {
        let obstacles = validate::validate(&file, origin)?;
        Ok(Self { file, obstacles })
    }

    /// Loads a `.toml` or `.json` file (by extension; anything else is read as TOML).
    pub fn load(path: &Path) -> Result<Self> {
        let (text, format) = load::read(path)?;
        Self::from_str_as(&text, format, &path.display().to_string())
    }

    /// Parses and validates scenario text.
    pub fn from_str_as(text: &str, format: Format, origin: &str) -> Result<Self> {
        let (file, mut issues) = load::parse(text, format, origin)?;
        match Self::new(file, origin) {
            Ok(s) if issues.is_empty() => Ok(s),
            Ok(_) => Err(Error::Invalid {
                origin: origin.to_owned(),
                issues,
            }),
            Err(Error::Invalid { issues: rules, .. }) => {
                issues.extend(rules);
                Err(Error::Invalid {
                    origin: origin.to_owned(),
                    issues,
                })
            }
            Err(other) => Err(other),
        }
    }

    /// The built-in paper scenario.
    pub fn paper() -> Result<Self> {
        Self::from_str_as(PAPER_TOML, Format::Toml, "built-in paper scenario")
    }

    /// The scenario as written (defaults filled in).
    pub fn file(&self) -> &ScenarioFile {
        &self.file
    }

    /// This scenario with `[planner.refine] enabled` set to `enabled`, the rest as it is.
    pub fn with_refinement(&self, enabled: bool) -> Result<Self> {
        let mut file = self.file.clone();
        file.planner.refine.enabled = enabled;
        Self::new(file, &self.file.name)
    }

    /// Name (report titles, output folders).
    pub fn name(&self) -> &str {
        &self.file.name
    }

    /// SHA-256 of the scenario's canonical form, in hex: its file with every default filled
    /// in, as compact JSON in the fields' declared order. Two scenarios that plan alike (the
    /// same TOML with other comments, spacing or key order, or its JSON) share it; any change
    /// of a value, the name included, changes it.
    pub fn content_hash(&self) -> String {
        use sha2::Digest as _;
        let canonical = serde_json::to_vec(&self.file).expect("a scenario file serialises");
        sha2::Sha256::digest(canonical)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }

    /// The folder name of this scenario's reports: its name with every character but ASCII
    /// letters, digits, `-`, `_` and `.` replaced by `_` (leading dots dropped, so it cannot
    /// leave its parent), then `-` and the first 8 hex digits of [`Self::content_hash`], so
    /// that two scenarios of one name never share a report folder.
    pub fn report_folder(&self) -> String {
        let safe: String = self
            .name()
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let safe = safe.trim_start_matches('.');
        let stem = if safe.is_empty() { "scenario" } else { safe };
        format!("{stem}-{}", &self.content_hash()[..8])
    }

    /// The battlefield rectangle.
    pub fn area(&self) -> &Area {
        &self.file.area
    }

    /// The vehicles.
    pub fn vehicles(&self) -> &[Vehicle] {
        &self.file.vehicles
    }

    /// The targets.
    pub fn targets(&self) -> &[Target] {
        &self.file.targets
    }

    /// All threats, known and pop-up.
    pub fn threats(&self) -> &[Threat] {
        &self.file.threats
    }

    /// Threats known before take-off.
    pub fn known_threats(&self) -> impl Iterator<Item = &Threat> {
        self.file.threats.iter().filter(|t| t.known)
    }

    /// Pop-up threats.
    pub fn popup_threats(&self) -> impl Iterator<Item = &Threat> {
        self.file.threats.iter().filter(|t| !t.known)
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Planner options.
    pub fn planner(&self) -> &PlannerOptions {
        &self.file.planner
    }

    /// The hard keep-out of the initial plan: critical areas of the known threats, obstacles,
    /// and every point within `[planner] clearance_m` of them.
    pub fn known_keep_out(&self) -> crate::geom::KeepOut {
        self.known_keep_out_with(self.file.planner.clearance_m)
    }

    /// What a flight must never enter: the known critical areas and obstacles themselves
    /// (no clearance margin; tracking may eat into the margin, never into these).
    pub fn known_keep_out_bare(&self) -> crate::geom::KeepOut {
        self.known_keep_out_with(0.0)
    }

    fn known_keep_out_with(&self, margin_m: f64) -> crate::geom::KeepOut {
        crate::geom::KeepOut::with_margin(
            self.known_threats().map(Threat::critical_circle).collect(),
            self.obstacles.iter().map(|o| o.polygon.clone()).collect(),
            margin_m,
        )
    }

    /// The configured drop-outs as (vehicle index, time s), in file order.
    pub fn sim_dropouts(&self) -> Vec<(VehicleIx, f64)> {
        self.file
            .sim
            .dropout
            .iter()
            .filter_map(|d| {
                let v = VehicleIx(self.vehicles().iter().position(|v| v.id.0 == d.vehicle)?);
                Some((v, d.at_s))
            })
            .collect()
    }

    /// Radars of the known threats, as exposure sees them.
    pub fn known_radars(&self) -> Vec<crate::cost::Radar> {
        self.known_threats()
            .map(|t| crate::cost::Radar {
                center: t.center_m,
                power: t.power,
            })
            .collect()
    }
}
