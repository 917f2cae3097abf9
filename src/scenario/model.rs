//! The scenario as written in a file (see docs/scenario-format.md). Field names carry units.

use super::ids::{ObstacleId, TargetId, ThreatId, VehicleId};
use super::options::{Limits, PlannerOptions, SimOptions};
use crate::geom::{Circle, Point};
use serde::{Deserialize, Serialize};

/// One planning problem: the battlefield and everything in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioFile {
    /// Name used in report titles and output folders.
    pub name: String,
    /// Seed of every random choice in planning and simulation. Default 0.
    #[serde(default)]
    pub seed: u64,
    /// The battlefield rectangle.
    pub area: Area,
    /// The vehicles (at least one).
    #[serde(default, rename = "vehicle")]
    pub vehicles: Vec<Vehicle>,
    /// The targets (at least one).
    #[serde(default, rename = "target")]
    pub targets: Vec<Target>,
    /// Known and pop-up threats.
    #[serde(default, rename = "threat")]
    pub threats: Vec<Threat>,
    /// Real obstacles (simple polygons, hard keep-out).
    #[serde(default, rename = "obstacle")]
    pub obstacles: Vec<ObstacleSpec>,
    /// Planner options.
    #[serde(default)]
    pub planner: PlannerOptions,
    /// Simulation options (`[sim]`).
    #[serde(default)]
    pub sim: SimOptions,
    /// Work and memory budgets (`[limits]`).
    #[serde(default)]
    pub limits: Limits,
}

/// The battlefield rectangle, m; origin at the lower-left corner by convention.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Area {
    /// Lower-left corner, m.
    pub min_m: Point,
    /// Upper-right corner, m.
    pub max_m: Point,
}

impl Area {
    /// Width (x extent), m.
    pub fn width(&self) -> f64 {
        self.max_m.x - self.min_m.x
    }

    /// Height (y extent), m.
    pub fn height(&self) -> f64 {
        self.max_m.y - self.min_m.y
    }

    /// `p` lies in the closed rectangle.
    pub fn contains(&self, p: Point) -> bool {
        (self.min_m.x..=self.max_m.x).contains(&p.x) && (self.min_m.y..=self.max_m.y).contains(&p.y)
    }
}

/// Speed envelope, m/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedRange {
    /// Slowest sustainable speed, m/s (> 0).
    pub min: f64,
    /// Fastest speed, m/s (≥ min).
    pub max: f64,
}

/// An unmanned air vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Unique id.
    pub id: VehicleId,
    /// Start position, m.
    pub start_m: Point,
    /// Initial heading, degrees counter-clockwise from east. Default: toward its first
    /// waypoint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<f64>,
    /// Departure time from the common epoch, s. Default 0.
    #[serde(default)]
    pub start_s: f64,
    /// Speed envelope, m/s.
    pub speed_mps: SpeedRange,
    /// Minimum turn radius, m (> 0).
    pub min_turn_radius_m: f64,
    /// Range within which pop-up threats are detected and shared, m (> 0).
    pub sensor_range_m: f64,
}

impl Vehicle {
    /// The initial heading as a unit vector, when the scenario gives one.
    pub fn heading(&self) -> Option<Point> {
        self.heading_deg.map(|h| Point::from_angle(h.to_radians()))
    }
}

/// A defended target the team must reach at one time over target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Target {
    /// Unique id.
    pub id: TargetId,
    /// Position, m.
    pub position_m: Point,
    /// Radius of the target's detection circle, which the team crosses at TOT*, m (> 0).
    pub detection_radius_m: f64,
    /// Relative value for the "targets attacked" objective (≥ 0). Default 1.
    #[serde(default = "one")]
    pub priority: f64,
    /// Smallest team worth sending (≥ 1). Default 1.
    #[serde(default = "one_u32")]
    pub team_min: u32,
    /// Largest useful team (≥ team_min). Default: no limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub team_max: Option<u32>,
}

impl Target {
    /// The detection circle.
    pub fn detection_circle(&self) -> Circle {
        Circle::new(self.position_m, self.detection_radius_m)
    }
}

/// A radar threat with a critical (never entered) and a danger (less dangerous) ring.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Threat {
    /// Unique id.
    pub id: ThreatId,
    /// Radar position, m.
    pub center_m: Point,
    /// Radius of the critical area, m (> 0): hard keep-out.
    pub critical_radius_m: f64,
    /// Radius of the danger area, m (≥ critical radius): repulsion, exposure counted.
    pub danger_radius_m: f64,
    /// Relative radar power (> 0): scales exposure and repulsion. Default 1.
    #[serde(default = "one")]
    pub power: f64,
    /// `false` for a pop-up threat, hidden from the initial plan. Default `true`.
    #[serde(default = "yes")]
    pub known: bool,
    /// Pop-up only: earliest time it can be detected, s (≥ 0). Default 0.
    #[serde(default)]
    pub appears_s: f64,
}

impl Threat {
    /// The critical area.
    pub fn critical_circle(&self) -> Circle {
        Circle::new(self.center_m, self.critical_radius_m)
    }

    /// The danger area.
    pub fn danger_circle(&self) -> Circle {
        Circle::new(self.center_m, self.danger_radius_m)
    }
}

/// A real obstacle as written in the file: a simple polygon, m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObstacleSpec {
    /// Unique id.
    pub id: ObstacleId,
    /// Vertices in order (either orientation), m.
    pub polygon_m: Vec<Point>,
}

fn one() -> f64 {
    1.0
}

fn one_u32() -> u32 {
    1
}

fn yes() -> bool {
    true
}
