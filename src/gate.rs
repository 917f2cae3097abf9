//! The final gate: the one exact check of a path against everything a plan must never break
//! — it starts at the vehicle and ends at its target, stays in the area, never enters a
//! critical area or an obstacle, can be flown at the vehicle's minimum turn radius up to the
//! entry point, and is flown at a speed inside the vehicle's envelope.
//!
//! Every path that leaves the library as part of an OK plan or an OK replanning has passed
//! [`check_path`] (plan, timing) or [`check_route`] (simulation: replanned paths and the
//! flown tracks). The tests keep an independent twin that shares no code with this module.
//!
//! Tolerances: geometry is exact up to [`TOUCH_M`] (a path may touch a critical circle or an
//! obstacle edge, and round-off of a micrometre is not a breach); speeds up to a relative
//! 1e-9; the turn radius up to a relative 1e-6.
//!
//! Entry points: [`Hazards`], [`check_path`], [`check_route`], [`Violation`].

use crate::geom::{
    Circle, KeepOut, Point, Polyline, Shape, flyable_radius_leaving, point_segment_distance,
};
use crate::scenario::{ObstacleId, Scenario, TargetIx, ThreatId, VehicleIx};
use std::collections::BTreeSet;
use std::fmt;

/// Round-off allowed in every geometric test, m.
pub const TOUCH_M: f64 = 1e-6;

/// Clearance a reshaped path keeps from every critical area it does not already come closer
/// to, m: a vehicle tracking a path deviates from it by up to ~6 m (measured over the
/// campaigns), and must not graze the critical area the path runs along. Stretched sections
/// and departure turns keep it; the gate itself asks only that a path not enter.
pub const TRACKING_MARGIN_M: f64 = 20.0;

/// Stretched and rounded paths turn at this multiple of the minimum turn radius where they
/// have room: a path that turns at exactly the minimum leaves the tracking law no authority to
/// correct an error, and the vehicle cuts inside the curve (arriving early). The gate itself asks
/// only for the minimum.
pub const TURN_MARGIN: f64 = 1.2;

/// One broken hard constraint.
#[derive(Debug, Clone, PartialEq)]
pub enum Violation {
    /// A vertex is not a finite number.
    NotFinite,
    /// The path has no segment.
    Empty,
    /// The path does not start where it should, m away.
    WrongStart {
        /// Distance from the expected start, m.
        off_m: f64,
    },
    /// The path does not end at the target, m away.
    WrongEnd {
        /// Distance from the target, m.
        off_m: f64,
    },
    /// The path has more points than `[limits] max_path_points`.
    TooManyPoints {
        /// Its points.
        points: usize,
        /// The limit.
        max: u32,
    },
    /// A vertex lies outside the area.
    OutsideArea {
        /// The vertex, m.
        at: Point,
    },
    /// A segment enters a critical area this deep, m.
    CriticalArea {
        /// The threat.
        threat: ThreatId,
        /// Depth of the deepest point inside the disc, m.
        depth_m: f64,
        /// The deepest point, m.
        at: Point,
    },
    /// A segment enters an obstacle.
    Obstacle {
        /// The obstacle.
        obstacle: ObstacleId,
        /// The first vertex of the offending segment, m.
        at: Point,
    },
    /// A segment comes nearer than `[planner] clearance_m` to a critical area or an
    /// obstacle (without entering it).
    Clearance {
        /// What it comes near, e.g. `critical area of R1` or `obstacle O1`.
        of: String,
        /// Its smallest distance, m.
        clearance_m: f64,
        /// The clearance asked for, m.
        wanted_m: f64,
    },
    /// The section up to the entry point cannot be flown at the minimum turn radius.
    TurnRadius {
        /// Largest radius it can be flown with, m.
        radius_m: f64,
        /// The vehicle's minimum turn radius, m.
        min_m: f64,
    },
    /// The speed is outside the vehicle's envelope.
    Speed {
        /// The planned speed, m/s.
        speed_mps: f64,
        /// Slowest speed, m/s.
        min: f64,
        /// Fastest speed, m/s.
        max: f64,
    },
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite => write!(f, "a vertex is not a finite number"),
            Self::Empty => write!(f, "the path has no segment"),
            Self::WrongStart { off_m } => {
                write!(f, "the path starts {off_m:.1} m from the vehicle")
            }
            Self::WrongEnd { off_m } => write!(f, "the path ends {off_m:.1} m from the target"),
            Self::TooManyPoints { points, max } => write!(
                f,
                "the path has {points} points, more than [limits] max_path_points = {max}"
            ),
            Self::OutsideArea { at } => write!(f, "the path leaves the area at {at}"),
            Self::CriticalArea {
                threat,
                depth_m,
                at,
            } => write!(
                f,
                "the path enters the critical area of {threat} by {depth_m:.1} m at {at}"
            ),
            Self::Obstacle { obstacle, at } => {
                write!(f, "the path crosses obstacle {obstacle} from {at}")
            }
            Self::Clearance {
                of,
                clearance_m,
                wanted_m,
            } => write!(
                f,
                "the path passes {clearance_m:.1} m from the {of}, nearer than [planner] \
                 clearance_m = {wanted_m}"
            ),
            Self::TurnRadius { radius_m, min_m } => write!(
                f,
                "the path needs a turn radius of {radius_m:.0} m, below the minimum {min_m:.0} m"
            ),
            Self::Speed {
                speed_mps,
                min,
                max,
            } => write!(
                f,
                "the speed {speed_mps:.2} m/s is outside the envelope [{min}, {max}] m/s"
            ),
        }
    }
}

/// What a path must stay out of: the area, the critical areas of the threats it knows of,
/// and the obstacles.
#[derive(Debug, Clone)]
pub struct Hazards<'a> {
    scenario: &'a Scenario,
    /// Indices (in `scenario.threats()`) of the threats whose critical areas are keep-out.
    threats: Vec<usize>,
    /// Their critical areas (in the order of `threats`) and the obstacles, indexed.
    keep_out: KeepOut,
}

impl<'a> Hazards<'a> {
    /// The hazards of the initial plan: the known threats and the obstacles, with the
    /// clearance `[planner] clearance_m`.
    pub fn known(scenario: &'a Scenario) -> Self {
        Self::of_known(scenario, scenario.known_keep_out())
    }

    /// The hazards a flown track is checked against: the known critical areas and obstacles
    /// themselves (tracking may eat into the clearance, never into these).
    pub fn flown(scenario: &'a Scenario) -> Self {
        Self::of_known(scenario, scenario.known_keep_out_bare())
    }

    fn of_known(scenario: &'a Scenario, keep_out: KeepOut) -> Self {
        let threats = (0..scenario.threats().len())
            .filter(|&t| scenario.threats()[t].known)
            .collect();
        Self {
            scenario,
            threats,
            keep_out,
        }
    }

    fn critical(&self) -> impl Iterator<Item = (&ThreatId, Circle)> + '_ {
        self.threats.iter().map(|&t| {
            let threat = &self.scenario.threats()[t];
            (&threat.id, threat.critical_circle())
        })
    }

    /// Every shape whose bounding box some segment of `path` meets, in order (discs first).
    fn near(&self, path: &Polyline) -> BTreeSet<Shape> {
        let single = (path.points.len() == 1).then(|| (path.points[0], path.points[0]));
        path.segments()
            .chain(single)
            .flat_map(|(a, b)| self.keep_out.near_segment(a, b))
            .collect()
    }
}

/// Checks the route `path` alone: finite, inside the area, out of every critical area and
/// obstacle of `hazards`. Every violation found is returned (empty: the route is clear).
pub fn check_route(hazards: &Hazards, path: &Polyline) -> Vec<Violation> {
    if path.points.iter().any(|p| !p.is_finite()) {
        return vec![Violation::NotFinite];
    }
    let mut out = Vec::new();
    let max = hazards.scenario.file().limits.max_path_points;
    if path.points.len() > max as usize {
        out.push(Violation::TooManyPoints {
            points: path.points.len(),
            max,
        });
    }
    let area = hazards.scenario.area();
    // The area is convex: vertices inside keep every segment inside.
    if let Some(&at) = path.points.iter().find(|p| {
        p.x < area.min_m.x - TOUCH_M
            || p.y < area.min_m.y - TOUCH_M
            || p.x > area.max_m.x + TOUCH_M
            || p.y > area.max_m.y + TOUCH_M
    }) {
        out.push(Violation::OutsideArea { at });
    }
    // The broad phase names the shapes a segment may enter; the closed forms decide, in the
    // order of the scenario (threats, then obstacles).
    let margin = hazards.keep_out.margin_m();
    for shape in hazards.near(path) {
        let (of, clearance) = match shape {
            Shape::Circle(i) => {
                let threat = &hazards.scenario.threats()[hazards.threats[i]];
                let circle = threat.critical_circle();
                if let Some(v) = deepest_entry(path, &circle) {
                    out.push(Violation::CriticalArea {
                        threat: threat.id.clone(),
                        depth_m: v.0,
                        at: v.1,
                    });
                    continue;
                }
                (
                    format!("critical area of {}", threat.id),
                    path.clearance(&circle),
                )
            }
            Shape::Polygon(o) => {
                let o = &hazards.scenario.obstacles()[o];
                if let Some((a, _)) = path.segments().find(|&(a, b)| o.polygon.segment_hits(a, b)) {
                    out.push(Violation::Obstacle {
                        obstacle: o.id.clone(),
                        at: a,
                    });
                    continue;
                }
                let clearance = path
                    .segments()
                    .map(|(a, b)| o.polygon.segment_distance(a, b))
                    .fold(f64::INFINITY, f64::min);
                (format!("obstacle {}", o.id), clearance)
            }
        };
        if clearance < margin - TOUCH_M {
            out.push(Violation::Clearance {
                of,
                clearance_m: clearance,
                wanted_m: margin,
            });
        }
    }
    out
}

/// A test for a new beginning of `original` (a departure turn and its leg): it passes
/// [`check_route`] and keeps [`TRACKING_MARGIN_M`] from every critical area of `hazards`,
/// or as much as `original` itself keeps when that is less.
pub fn clear_as(hazards: &Hazards, original: &Polyline) -> impl Fn(&Polyline) -> bool {
    let clearance = |p: &Polyline| {
        hazards
            .critical()
            .map(|(_, c)| p.clearance(&c))
            .fold(f64::INFINITY, f64::min)
    };
    let wanted = clearance(original).min(TRACKING_MARGIN_M);
    move |p: &Polyline| check_route(hazards, p).is_empty() && clearance(p) >= wanted - TOUCH_M
}

/// The deepest point of `path` inside `circle` and its depth, when deeper than [`TOUCH_M`].
fn deepest_entry(path: &Polyline, circle: &Circle) -> Option<(f64, Point)> {
    let single = path.points.len() == 1;
    let segs = path
        .segments()
        .chain(single.then(|| (path.points[0], path.points[0])));
    segs.map(|(a, b)| {
        let depth = circle.radius - point_segment_distance(circle.center, a, b);
        (depth, crate::geom::closest_on_segment(circle.center, a, b))
    })
    .filter(|(d, _)| *d > TOUCH_M)
    .max_by(|x, y| x.0.total_cmp(&y.0))
}

/// A path flyable with radius `radius_m` meets the minimum `min_m` (up to a relative 1e-6 of
/// round-off: a path rounded at exactly the minimum radius passes).
pub fn turn_ok(radius_m: f64, min_m: f64) -> bool {
    radius_m >= min_m * (1.0 - 1e-6)
}

/// `path` can be flown at `min_m` up to its first entry into `circle`, leaving in `heading`
/// (a unit vector; `None`: free): [`turn_ok`] for the section the vehicle flies to its
/// target (after the entry the attack run is not ours to shape).
pub fn flyable_to_entry(
    path: &Polyline,
    circle: &Circle,
    heading: Option<Point>,
    min_m: f64,
) -> bool {
    turn_ok(
        flyable_radius_leaving(&path.split_at_entry(circle).0, heading),
        min_m,
    )
}

/// Checks a planned member path: it starts at vehicle `vehicle`'s start, ends at target
/// `target`, passes [`check_route`], is flyable at the minimum turn radius up to its first
/// crossing of the detection circle (from the vehicle's initial heading, when it has one), and `speed_mps` lies in the vehicle's envelope.
pub fn check_path(
    hazards: &Hazards,
    vehicle: VehicleIx,
    target: TargetIx,
    path: &Polyline,
    speed_mps: f64,
) -> Vec<Violation> {
    let s = hazards.scenario;
    let (v, t) = (&s.vehicles()[vehicle], &s.targets()[target]);
    let (Some(&first), Some(&last)) = (path.points.first(), path.points.last()) else {
        return vec![Violation::Empty];
    };
    let mut out = check_route(hazards, path);
    if out.contains(&Violation::NotFinite) {
        return out;
    }
    let ends = [
        (first.distance(v.start_m), true),
        (last.distance(t.position_m), false),
    ];
    for (off_m, start) in ends {
        if off_m > TOUCH_M.max(1e-9 * off_m.abs()) {
            out.push(if start {
                Violation::WrongStart { off_m }
            } else {
                Violation::WrongEnd { off_m }
            });
        }
    }
    let section = path.split_at_entry(&t.detection_circle()).0;
    let radius_m = flyable_radius_leaving(&section, v.heading());
    if !turn_ok(radius_m, v.min_turn_radius_m) {
        out.push(Violation::TurnRadius {
            radius_m,
            min_m: v.min_turn_radius_m,
        });
    }
    let (min, max) = (v.speed_mps.min, v.speed_mps.max);
    let slack = 1e-9 * max;
    if !(speed_mps >= min - slack && speed_mps <= max + slack) {
        out.push(Violation::Speed {
            speed_mps,
            min,
            max,
        });
    }
    out
}
