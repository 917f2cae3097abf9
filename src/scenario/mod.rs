//! The problem: area, vehicles, targets, threats (known and pop-up), obstacles and planner
//! options, loaded from TOML or JSON and validated once; a [`Scenario`] is immutable and
//! always valid.
//!
//! Entry points: [`Scenario::load`], [`Scenario::from_str_as`], [`Scenario::paper`].

mod ids;
mod load;
mod model;
mod options;
mod validate;

pub use ids::{ObstacleId, TargetId, ThreatId, VehicleId};
pub use load::Format;
pub use model::{Area, ObstacleSpec, ScenarioFile, SpeedRange, Target, Threat, Vehicle};
pub use options::{
    AssignOptions, AssignWeights, Dropout, FieldOptions, Limits, Method, MilpSolver, Objective,
    PlannerOptions, ReplanStrategy, RoadmapOptions, SimOptions, StretchMethod, TimingOptions,
    TotCriterion,
};
pub use validate::{MAX_AREA_EXTENT_M, MAX_GRID_CELLS};

use crate::error::Result;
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
        Self::new(load::parse(text, format, origin)?, origin)
    }

    /// The built-in paper scenario.
    pub fn paper() -> Result<Self> {
        Self::from_str_as(PAPER_TOML, Format::Toml, "built-in paper scenario")
    }

    /// The scenario as written (defaults filled in).
    pub fn file(&self) -> &ScenarioFile {
        &self.file
    }

    /// Name (report titles, output folders).
    pub fn name(&self) -> &str {
        &self.file.name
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

    /// The hard keep-out of the initial plan: critical areas of the known threats, obstacles.
    pub fn known_keep_out(&self) -> crate::geom::KeepOut {
        crate::geom::KeepOut {
            circles: self.known_threats().map(Threat::critical_circle).collect(),
            polygons: self.obstacles.iter().map(|o| o.polygon.clone()).collect(),
        }
    }

    /// The configured drop-outs as (vehicle index, time s), in file order.
    pub fn sim_dropouts(&self) -> Vec<(usize, f64)> {
        self.file
            .sim
            .dropout
            .iter()
            .filter_map(|d| {
                let v = self.vehicles().iter().position(|v| v.id.0 == d.vehicle)?;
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
