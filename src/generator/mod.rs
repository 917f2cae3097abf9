//! Random valid scenarios from a family and a seed, for property tests and benchmark suites.
//!
//! The same (family, seed) always gives the same scenario, on every machine: the random
//! stream is SplitMix64 written out here (a few lines) rather than a crate's generator, whose
//! streams may change between versions and would silently change every suite's instances.
//! Every draw is rejection-sampled against the validation rules and then validated by
//! [`Scenario::new`], so what [`generate`] returns is always a scenario `check` accepts.
//!
//! Two kinds of family: the campaign families ([`Family::CAMPAIGN`]: sizes drawn at random,
//! for property tests) and the suite families ([`Family::SIZED`]: one size knob that a
//! benchmark suite sweeps, such as the number of threats or the width of a wall's gaps; see
//! `sized.rs`). Entry points: [`generate`], [`generate_sized`], [`Family`].

mod sized;

use crate::geom::Point;
use crate::rng::{SplitMix64, unit};
use crate::scenario::{
    Area, Limits, ObstacleId, ObstacleSpec, PlannerOptions, Scenario, ScenarioFile, SimOptions,
    SpeedRange, Target, TargetId, Threat, ThreatId, Vehicle, VehicleId,
};
use std::fmt;

/// A family of scenarios: what kind of battlefield is drawn.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum Family {
    /// Few threats, no obstacles, one or two targets.
    Open,
    /// Many threats of mixed sizes, some close together.
    Cluttered,
    /// Threats and rectangular or convex polygon obstacles.
    Obstacles,
    /// Several targets with team bounds, priorities, vehicles departing at different times
    /// and with given headings; size (optional): the number of vehicles, 3–50, with 1–10
    /// targets.
    Teams,
    /// Anything of the above, with pop-up threats.
    Mixed,
    /// The paper's 25 km square, 3 vehicles, 1 target; size: the number of threats.
    PaperLike,
    /// The paper's square crowded with threats of mixed sizes; size: the number of threats
    /// (from ~150 targets start to be walled in).
    DenseThreats,
    /// Polygon walls across the field with gaps; size: the gaps' width, m (below ~2 turn
    /// radii a gap is narrower than a turn).
    Walls,
    /// Large battlefields at a fixed threat density; size: the square's side, km.
    Scale,
    /// A paper-like field with pop-up threats on or near the straight start–target lines,
    /// where the plans pass; size: the number of pop-ups.
    Popups,
}

impl Family {
    /// Every family, in a fixed order (a family's place salts its random stream: new
    /// families go at the end).
    pub const ALL: [Family; 10] = [
        Family::Open,
        Family::Cluttered,
        Family::Obstacles,
        Family::Teams,
        Family::Mixed,
        Family::PaperLike,
        Family::DenseThreats,
        Family::Walls,
        Family::Scale,
        Family::Popups,
    ];

    /// The families drawn without a size: the random-scenario campaigns' (their streams are
    /// fixed; the regression tests name their seeds).
    pub const CAMPAIGN: [Family; 5] = [
        Family::Open,
        Family::Cluttered,
        Family::Obstacles,
        Family::Teams,
        Family::Mixed,
    ];

    /// The families with a size knob, for benchmark suites.
    pub const SIZED: [Family; 6] = [
        Family::PaperLike,
        Family::DenseThreats,
        Family::Walls,
        Family::Teams,
        Family::Scale,
        Family::Popups,
    ];

    /// The sizes the family takes: (smallest, default, largest), in the unit its docs name;
    /// `None` for a family drawn without a size.
    pub fn size_range(self) -> Option<(u32, u32, u32)> {
        match self {
            Self::PaperLike => Some((0, 20, 100)),
            Self::DenseThreats => Some((10, 60, 300)),
            Self::Walls => Some((100, 1000, 5000)),
            Self::Teams => Some((3, 10, 50)),
            Self::Scale => Some((25, 50, 100)),
            Self::Popups => Some((0, 1, 3)),
            Self::Open | Self::Cluttered | Self::Obstacles | Self::Mixed => None,
        }
    }

    /// The name used in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Open => "open",
            Self::Cluttered => "cluttered",
            Self::Obstacles => "obstacles",
            Self::Teams => "teams",
            Self::Mixed => "mixed",
            Self::PaperLike => "paper-like",
            Self::DenseThreats => "dense-threats",
            Self::Walls => "walls",
            Self::Scale => "scale",
            Self::Popups => "popups",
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
pub(crate) struct Rng(SplitMix64);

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
    pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * unit(self.next_u64())
    }

    /// Uniform integer in lo..=hi.
    pub(crate) fn int(&mut self, lo: u32, hi: u32) -> u32 {
        lo + (self.next_u64() % u64::from(hi - lo + 1)) as u32
    }

    pub(crate) fn chance(&mut self, p: f64) -> bool {
        self.range(0.0, 1.0) < p
    }

    /// Rounded to 1 m, so the scenario prints as the numbers it holds.
    pub(crate) fn point(&mut self, lo: Point, hi: Point) -> Point {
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

/// The item counts of a campaign family (`None` for a sized family).
fn campaign_sizes(family: Family) -> Option<Sizes> {
    Some(match family {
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
        Family::PaperLike
        | Family::DenseThreats
        | Family::Walls
        | Family::Scale
        | Family::Popups => return None,
    })
}

/// A random valid scenario of `family` from `seed`, named `<family>-<seed>` (a sized family
/// at its default size: [`generate_sized`]).
///
/// Campaign battlefields are 15–30 km squares on a 200 m grid (fast to plan). Vehicles start
/// in the lower third and targets lie in the upper third, so every scenario asks for a
/// crossing; the `Mixed` family places both anywhere, edges included.
pub fn generate(family: Family, seed: u64) -> Scenario {
    let Some(n) = campaign_sizes(family) else {
        let default = family.size_range().map_or(0, |(_, d, _)| d);
        return sized::generate(family, default, seed);
    };
    let mut rng = Rng::new(family, seed);
    // Rejection sampling at the scenario level as the last resort: a draw that validation
    // refuses (rare: the item draws below already avoid every rule) is drawn again.
    loop {
        let file = draw(&mut rng, family, &n, seed);
        if let Ok(s) = Scenario::new(file, "generator") {
            return s;
        }
    }
}

/// A random valid scenario of `family` at `size` from `seed`, named
/// `<family>-<size>-<seed>`; `size` `None` is [`generate`]. The same triple gives the same
/// scenario on every machine. An error names a size outside the family's range, or a size
/// given to a family drawn without one.
pub fn generate_sized(family: Family, size: Option<u32>, seed: u64) -> Result<Scenario, String> {
    let Some(size) = size else {
        return Ok(generate(family, seed));
    };
    match family.size_range() {
        None => Err(format!(
            "family `{family}` takes no size (sized families: {})",
            Family::SIZED.map(|f| f.as_str()).join(", ")
        )),
        Some((lo, _, hi)) if !(lo..=hi).contains(&size) => Err(format!(
            "family `{family}`: size {size} is outside {lo}..={hi}; pick a size in that range"
        )),
        Some(_) => Ok(sized::generate(family, size, seed)),
    }
}

fn draw(rng: &mut Rng, family: Family, n: &Sizes, seed: u64) -> ScenarioFile {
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
    let mut file = bare_file(format!("{family}-{seed}"), seed, area, planner);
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

/// A scenario file with nothing on its battlefield yet: default simulation options and limits.
pub(crate) fn bare_file(
    name: String,
    seed: u64,
    area: Area,
    planner: PlannerOptions,
) -> ScenarioFile {
    ScenarioFile {
        name,
        seed,
        area,
        vehicles: Vec::new(),
        targets: Vec::new(),
        threats: Vec::new(),
        obstacles: Vec::new(),
        planner,
        sim: SimOptions::default(),
        limits: Limits::default(),
    }
}

pub(crate) fn draw_target(rng: &mut Rng, family: Family, i: u32, box_: (Point, Point)) -> Target {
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

pub(crate) fn draw_vehicle(rng: &mut Rng, family: Family, i: u32, box_: (Point, Point)) -> Vehicle {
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
    let shape = ThreatShape {
        critical_m: (400.0, 1_500.0),
        danger_factor: (1.3, 2.2),
        clearance_m: clearance_m(family),
    };
    let area = file.area;
    draw_threat_shaped(rng, &shape, file, i, popup, |rng| {
        rng.point(area.min_m, area.max_m)
    })
}

/// The threats a family draws: critical radius, danger radius over critical (uniform
/// ranges), and how far the critical area keeps from every start and target, m.
pub(crate) struct ThreatShape {
    pub critical_m: (f64, f64),
    pub danger_factor: (f64, f64),
    pub clearance_m: f64,
}

/// A threat of `shape` centred where `centre` draws, clear of every start and target, or
/// `None` after a few failed draws. Pop-ups (`popup`) appear at 0–120 s.
pub(crate) fn draw_threat_shaped(
    rng: &mut Rng,
    shape: &ThreatShape,
    file: &ScenarioFile,
    i: u32,
    popup: bool,
    mut centre: impl FnMut(&mut Rng) -> Point,
) -> Option<Threat> {
    for _ in 0..20 {
        let centre = centre(rng);
        let critical = rng.range(shape.critical_m.0, shape.critical_m.1).round();
        let danger = (critical * rng.range(shape.danger_factor.0, shape.danger_factor.1)).round();
        let margin = critical + shape.clearance_m;
        let near_start = file
            .vehicles
            .iter()
            .any(|v| v.start_m.distance(centre) < margin);
        let near_goal = file
            .targets
            .iter()
            .any(|t| t.position_m.distance(centre) < margin);
        if near_start || near_goal || !file.area.contains(centre) {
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
pub(crate) fn draw_obstacle(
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
pub(crate) fn balance_teams(file: &mut ScenarioFile) {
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
