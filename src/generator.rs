//! Random valid scenarios from a family and a seed, for property tests and benchmark suites.
//!
//! The same (family, seed) always gives the same scenario, on every machine: the random
//! stream is SplitMix64 written out here (a few lines) rather than a crate's generator, whose
//! streams may change between versions and would silently change every suite's instances.
//! Every draw is rejection-sampled against the validation rules and then validated by
//! [`Scenario::new`], so what [`generate`] returns is always a scenario `check` accepts.
//!
//! Entry points: [`generate`], [`Family`].

use crate::geom::Point;
use crate::rng::{SplitMix64, unit};
use crate::scenario::{
    Area, Limits, ObstacleId, ObstacleSpec, PlannerOptions, Scenario, ScenarioFile, SimOptions,
    SpeedRange, Target, TargetId, Threat, ThreatId, Vehicle, VehicleId,
};
use std::fmt;

/// A family of scenarios: what kind of battlefield is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Family {
    /// Few threats, no obstacles, one or two targets.
    Open,
    /// Many threats of mixed sizes, some close together.
    Cluttered,
    /// Threats and rectangular or convex polygon obstacles.
    Obstacles,
    /// Several targets with team bounds, vehicles departing at different times and with
    /// given headings.
    Teams,
    /// Anything of the above, with pop-up threats.
    Mixed,
}

impl Family {
    /// Every family, in a fixed order.
    pub const ALL: [Family; 5] = [
        Family::Open,
        Family::Cluttered,
        Family::Obstacles,
        Family::Teams,
        Family::Mixed,
    ];

    /// The name used in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Open => "open",
            Self::Cluttered => "cluttered",
            Self::Obstacles => "obstacles",
            Self::Teams => "teams",
            Self::Mixed => "mixed",
        }
    }

    /// The family named `name`, if any.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.as_str() == name)
    }
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The family's own stream of the seed ([`crate::rng`]: fixed and portable).
struct Rng(SplitMix64);

impl Rng {
    fn new(family: Family, seed: u64) -> Self {
        let salt = Family::ALL.iter().position(|f| *f == family).unwrap_or(0) as u64;
        Self(SplitMix64::new(
            seed ^ salt.wrapping_mul(0xA076_1D64_78BD_642F),
        ))
    }

    fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * unit(self.next_u64())
    }

    /// Uniform integer in lo..=hi.
    fn int(&mut self, lo: u32, hi: u32) -> u32 {
        lo + (self.next_u64() % u64::from(hi - lo + 1)) as u32
    }

    fn chance(&mut self, p: f64) -> bool {
        self.range(0.0, 1.0) < p
    }

    /// Rounded to 1 m, so the scenario prints as the numbers it holds.
    fn point(&mut self, lo: Point, hi: Point) -> Point {
        Point::new(
            self.range(lo.x, hi.x).round(),
            self.range(lo.y, hi.y).round(),
        )
    }
}

/// How many of each item a family draws (inclusive ranges).
struct Sizes {
    vehicles: (u32, u32),
    targets: (u32, u32),
    threats: (u32, u32),
    popups: (u32, u32),
    obstacles: (u32, u32),
}

fn sizes(family: Family) -> Sizes {
    match family {
        Family::Open => Sizes {
            vehicles: (1, 4),
            targets: (1, 2),
            threats: (2, 6),
            popups: (0, 0),
            obstacles: (0, 0),
        },
        Family::Cluttered => Sizes {
            vehicles: (1, 12),
            targets: (1, 4),
            threats: (15, 40),
            popups: (0, 2),
            obstacles: (0, 0),
        },
        Family::Obstacles => Sizes {
            vehicles: (1, 5),
            targets: (1, 2),
            threats: (4, 12),
            popups: (0, 1),
            obstacles: (1, 4),
        },
        Family::Teams => Sizes {
            vehicles: (3, 8),
            targets: (2, 4),
            threats: (5, 15),
            popups: (0, 0),
            obstacles: (0, 2),
        },
        Family::Mixed => Sizes {
            vehicles: (1, 12),
            targets: (1, 4),
            threats: (5, 40),
            popups: (1, 3),
            obstacles: (0, 4),
        },
    }
}

/// A random valid scenario of `family` from `seed`, named `<family>-<seed>`.
///
/// Battlefields are 15–30 km squares on a 200 m grid (fast to plan). Vehicles start in the
/// lower third and targets lie in the upper third, so every scenario asks for a crossing;
/// the `Mixed` family places both anywhere, edges included.
pub fn generate(family: Family, seed: u64) -> Scenario {
    let mut rng = Rng::new(family, seed);
    // Rejection sampling at the scenario level as the last resort: a draw that validation
    // refuses (rare: the item draws below already avoid every rule) is drawn again.
    loop {
        let file = draw(&mut rng, family, seed);
        if let Ok(s) = Scenario::new(file, "generator") {
            return s;
        }
    }
}

fn draw(rng: &mut Rng, family: Family, seed: u64) -> ScenarioFile {
    let n = sizes(family);
    let side = rng.range(15_000.0, 30_000.0).round();
    let area = Area {
        min_m: Point::new(0.0, 0.0),
        max_m: Point::new(side, side),
    };
    let mut planner = PlannerOptions {
        grid_cell_m: 200.0,
        ..PlannerOptions::default()
    };
    planner.field.snapshot_steps = vec![400];
    let mut file = ScenarioFile {
        name: format!("{family}-{seed}"),
        seed,
        area,
        vehicles: Vec::new(),
        targets: Vec::new(),
        threats: Vec::new(),
        obstacles: Vec::new(),
        planner,
        sim: SimOptions::default(),
        limits: Limits::default(),
    };
    // Mixed scenarios put starts and targets anywhere, edges and corners included.
    let anywhere = (Point::new(0.0, 0.0), Point::new(side, side));
    let (starts, goals) = if family == Family::Mixed {
        (anywhere, anywhere)
    } else {
        (
            (
                Point::new(0.05 * side, 0.03 * side),
                Point::new(0.95 * side, 0.3 * side),
            ),
            (
                Point::new(0.1 * side, 0.7 * side),
                Point::new(0.9 * side, 0.95 * side),
            ),
        )
    };
    for i in 0..rng.int(n.targets.0, n.targets.1) {
        let target = draw_target(rng, family, i, goals);
        file.targets.push(target);
    }
    for i in 0..rng.int(n.vehicles.0, n.vehicles.1) {
        let vehicle = draw_vehicle(rng, family, i, starts);
        file.vehicles.push(vehicle);
    }
    let (known, popups) = (
        rng.int(n.threats.0, n.threats.1),
        rng.int(n.popups.0, n.popups.1),
    );
    for i in 0..known + popups {
        if let Some(t) = draw_threat(rng, family, &file, i, i >= known) {
            file.threats.push(t);
        }
    }
    for i in 0..rng.int(n.obstacles.0, n.obstacles.1) {
        if let Some(o) = draw_obstacle(rng, family, &file, i) {
            file.obstacles.push(o);
        }
    }
    balance_teams(&mut file);
    file
}

fn draw_target(rng: &mut Rng, family: Family, i: u32, box_: (Point, Point)) -> Target {
    let teams = family == Family::Teams;
    Target {
        id: TargetId(format!("T{}", i + 1)),
        position_m: rng.point(box_.0, box_.1),
        detection_radius_m: rng.range(1_500.0, 3_000.0).round(),
        priority: rng.range(0.5, 2.0).round(),
        team_min: if teams { rng.int(1, 2) } else { 1 },
        team_max: (teams && rng.chance(0.5)).then(|| rng.int(2, 4)),
    }
}

fn draw_vehicle(rng: &mut Rng, family: Family, i: u32, box_: (Point, Point)) -> Vehicle {
    let v_min = rng.range(40.0, 70.0).round();
    let teams = family == Family::Teams;
    Vehicle {
        id: VehicleId(format!("U{}", i + 1)),
        start_m: rng.point(box_.0, box_.1),
        heading_deg: (teams || rng.chance(0.2)).then(|| rng.range(0.0, 360.0).round()),
        start_s: if teams && rng.chance(0.5) {
            rng.range(0.0, 60.0).round()
        } else {
            0.0
        },
        speed_mps: SpeedRange {
            min: v_min,
            max: (v_min * rng.range(1.2, 1.8)).round(),
        },
        min_turn_radius_m: rng.range(200.0, 500.0).round(),
        sensor_range_m: rng.range(1_000.0, 2_500.0).round(),
    }
}

/// A threat whose critical area keeps clear of every start and target (by 1.5 km in the open
/// families, 300 m in the cluttered and mixed ones), or `None` after a few failed draws.
fn draw_threat(
    rng: &mut Rng,
    family: Family,
    file: &ScenarioFile,
    i: u32,
    popup: bool,
) -> Option<Threat> {
    let a = &file.area;
    for _ in 0..20 {
        let centre = rng.point(a.min_m, a.max_m);
        let critical = rng.range(400.0, 1_500.0).round();
        let danger = (critical * rng.range(1.3, 2.2)).round();
        let margin = critical + clearance_m(family);
        let near_start = file
            .vehicles
            .iter()
            .any(|v| v.start_m.distance(centre) < margin);
        let near_goal = file
            .targets
            .iter()
            .any(|t| t.position_m.distance(centre) < margin);
        if near_start || near_goal {
            continue;
        }
        return Some(Threat {
            id: ThreatId(format!("{}{}", if popup { "P" } else { "R" }, i + 1)),
            center_m: centre,
            critical_radius_m: critical,
            danger_radius_m: danger,
            power: rng.range(0.5, 2.0).round().max(1.0),
            known: !popup,
            appears_s: if popup {
                rng.range(0.0, 120.0).round()
            } else {
                0.0
            },
        });
    }
    None
}

/// How far a threat's critical area keeps from starts and targets, m.
fn clearance_m(family: Family) -> f64 {
    match family {
        Family::Cluttered | Family::Mixed => 300.0,
        _ => 1_500.0,
    }
}

/// A rectangle (or a convex pentagon) 0.5–3 km across that keeps 1.5 km from every start
/// and target, or `None` after a few failed draws.
fn draw_obstacle(
    rng: &mut Rng,
    family: Family,
    file: &ScenarioFile,
    i: u32,
) -> Option<ObstacleSpec> {
    let a = &file.area;
    for _ in 0..20 {
        let c = rng.point(
            a.min_m + Point::new(2e3, 2e3),
            a.max_m - Point::new(2e3, 2e3),
        );
        let (w, h) = (rng.range(250.0, 1_500.0), rng.range(250.0, 1_500.0));
        let polygon: Vec<Point> = if rng.chance(0.5) {
            [(-w, -h), (w, -h), (w, h), (-w, h)]
                .iter()
                .map(|&(dx, dy)| Point::new((c.x + dx).round(), (c.y + dy).round()))
                .collect()
        } else {
            let phase = rng.range(0.0, std::f64::consts::TAU);
            (0..5)
                .map(|k| {
                    let th = phase + f64::from(k) * std::f64::consts::TAU / 5.0;
                    Point::new((c.x + w * th.cos()).round(), (c.y + w * th.sin()).round())
                })
                .collect()
        };
        let reach = w.max(h) * std::f64::consts::SQRT_2 + clearance_m(family);
        let near = file
            .vehicles
            .iter()
            .map(|v| v.start_m)
            .chain(file.targets.iter().map(|t| t.position_m))
            .any(|p| p.distance(c) < reach);
        if near {
            continue;
        }
        return Some(ObstacleSpec {
            id: ObstacleId(format!("O{}", i + 1)),
            polygon_m: polygon,
        });
    }
    None
}

/// Team minimums that the fleet can meet together (attack-all is the default).
fn balance_teams(file: &mut ScenarioFile) {
    let fleet = file.vehicles.len() as u32;
    while file.targets.iter().map(|t| t.team_min).sum::<u32>() > fleet {
        match file.targets.iter_mut().find(|t| t.team_min > 1) {
            Some(t) => t.team_min -= 1,
            None => {
                file.targets.pop();
            }
        }
    }
}
