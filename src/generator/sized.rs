//! The suite families: one size knob each, swept by benchmark suites (`coplan suite`).
//!
//! Every draw is rejection-sampled like the campaign families'; when a draw still fails
//! validation after [`ATTEMPTS`] tries, its hazards are thinned (the last threat or obstacle
//! dropped) until it passes, so a draw always ends and always returns a valid scenario. The
//! vehicles and targets alone are valid by construction.

use super::{
    Family, Rng, ThreatShape, balance_teams, bare_file, draw_target, draw_threat_shaped,
    draw_vehicle,
};
use crate::geom::Point;
use crate::rng::mix2;
use crate::scenario::{
    Area, ObstacleId, ObstacleSpec, PlannerOptions, Scenario, ScenarioFile, SpeedRange, Target,
    TargetId, Vehicle, VehicleId,
};

/// Whole draws tried before the hazards are thinned.
const ATTEMPTS: usize = 50;

/// The most grid cells a side of a suite instance's diffusion grid (the cell is chosen from
/// the area): keeps the larger families' field stage within seconds.
const GRID_SIDE: f64 = 400.0;

/// `family` (a sized one) at `size` (in its range) from `seed`.
pub(super) fn generate(family: Family, size: u32, seed: u64) -> Scenario {
    let mut rng = Rng::new(family, mix2(seed, u64::from(size)));
    for _ in 0..ATTEMPTS {
        let file = draw(&mut rng, family, size, seed);
        if let Ok(s) = Scenario::new(file, "generator") {
            return s;
        }
    }
    let mut file = draw(&mut rng, family, size, seed);
    loop {
        if let Ok(s) = Scenario::new(file.clone(), "generator") {
            return s;
        }
        if file.obstacles.pop().is_none() && file.threats.pop().is_none() {
            // Vehicles and targets alone: valid by construction; validation decides anyway.
            return Scenario::new(file, "generator").unwrap_or_else(|_| fallback(family, seed));
        }
    }
}

/// One vehicle and one target in an empty square: the draw of last resort (never reached
/// while the draws below keep their starts and targets apart).
fn fallback(family: Family, seed: u64) -> Scenario {
    let mut file = empty_file(family, 0, seed, 25_000.0);
    file.vehicles
        .push(paper_vehicle(0, Point::new(1_500.0, 1_500.0), 45.0));
    file.targets.push(Target {
        id: TargetId("T1".into()),
        position_m: Point::new(21_000.0, 21_000.0),
        detection_radius_m: 3_000.0,
        priority: 1.0,
        team_min: 1,
        team_max: None,
    });
    Scenario::new(file, "generator").expect("one vehicle and one target far apart are valid")
}

fn draw(rng: &mut Rng, family: Family, size: u32, seed: u64) -> ScenarioFile {
    match family {
        Family::PaperLike => paper_like(rng, size, seed, family),
        Family::DenseThreats => dense_threats(rng, size, seed),
        Family::Walls => walls(rng, size, seed),
        Family::Teams => teams(rng, size, seed),
        Family::Scale => scale(rng, size, seed),
        Family::Popups => popups(rng, size, seed),
        // Not sized (`generate_sized` refuses them): the paper-like draw keeps this total.
        Family::Open | Family::Cluttered | Family::Obstacles | Family::Mixed => {
            paper_like(rng, size.min(100), seed, family)
        }
    }
}

/// A square of `side` m with nothing in it, the planner at a grid of at most
/// [`GRID_SIDE`] cells a side (cells of 100 m where the square allows, coarser on larger ones).
fn empty_file(family: Family, size: u32, seed: u64, side: f64) -> ScenarioFile {
    let planner = PlannerOptions {
        grid_cell_m: (side / GRID_SIDE).max(100.0).ceil(),
        ..PlannerOptions::default()
    };
    let area = Area {
        min_m: Point::new(0.0, 0.0),
        max_m: Point::new(side, side),
    };
    bare_file(format!("{family}-{size}-{seed}"), seed, area, planner)
}

/// A vehicle as the paper's: 50–80 m/s, 400 m turns, 1.5 km sensor.
fn paper_vehicle(i: usize, start_m: Point, heading_deg: f64) -> Vehicle {
    Vehicle {
        id: VehicleId(format!("U{}", i + 1)),
        start_m,
        heading_deg: Some(heading_deg),
        start_s: 0.0,
        speed_mps: SpeedRange {
            min: 50.0,
            max: 80.0,
        },
        min_turn_radius_m: 400.0,
        sensor_range_m: 1_500.0,
    }
}

/// The paper's setting redrawn: 3 vehicles along the lower and left edges of a 25 km square
/// heading for one target near the far corner (a team of all three), and `threats` threats of
/// the paper's equal radii (critical 1 km, danger 2 km) anywhere 1.5 km clear of them.
fn paper_like(rng: &mut Rng, threats: u32, seed: u64, family: Family) -> ScenarioFile {
    let side = 25_000.0;
    let mut file = empty_file(family, threats, seed, side);
    let target = rng.point(
        Point::new(19_000.0, 19_000.0),
        Point::new(22_000.0, 22_000.0),
    );
    let starts = [
        rng.point(Point::new(800.0, 800.0), Point::new(2_500.0, 2_500.0)),
        rng.point(Point::new(6_000.0, 500.0), Point::new(13_000.0, 1_500.0)),
        rng.point(Point::new(500.0, 6_000.0), Point::new(1_500.0, 13_000.0)),
    ];
    for (i, start) in starts.into_iter().enumerate() {
        let d = target - start;
        let heading = d.y.atan2(d.x).to_degrees();
        file.vehicles.push(paper_vehicle(i, start, heading.round()));
    }
    file.targets.push(Target {
        id: TargetId("T1".into()),
        position_m: target,
        detection_radius_m: 3_000.0,
        priority: 1.0,
        team_min: 3,
        team_max: Some(3),
    });
    let shape = ThreatShape {
        critical_m: (1_000.0, 1_000.0),
        danger_factor: (2.0, 2.0),
        clearance_m: 1_500.0,
    };
    add_threats(rng, &mut file, &shape, threats);
    file
}

/// `count` known threats of `shape` anywhere in the area (fewer when the area is full).
fn add_threats(rng: &mut Rng, file: &mut ScenarioFile, shape: &ThreatShape, count: u32) {
    let area = file.area;
    for i in 0..count {
        let drawn = draw_threat_shaped(rng, shape, file, i, false, |rng| {
            rng.point(area.min_m, area.max_m)
        });
        file.threats.extend(drawn);
    }
}

/// Vehicles in the lower band and targets in the upper band of the area, as the campaign's
/// families draw them (`teams`: with team bounds, headings and departure times).
fn fleet(rng: &mut Rng, file: &mut ScenarioFile, family: Family, vehicles: u32, targets: u32) {
    let side = file.area.width();
    let starts = (
        Point::new(0.05 * side, 0.03 * side),
        Point::new(0.95 * side, 0.3 * side),
    );
    let goals = (
        Point::new(0.1 * side, 0.7 * side),
        Point::new(0.9 * side, 0.95 * side),
    );
    for i in 0..targets {
        file.targets.push(draw_target(rng, family, i, goals));
    }
    for i in 0..vehicles {
        file.vehicles.push(draw_vehicle(rng, family, i, starts));
    }
    balance_teams(file);
}

/// The paper's square with `threats` threats of mixed sizes (critical 0.5–1.2 km) only 300 m
/// clear of the 3–6 starts and 1–2 targets: as the count grows, targets get walled in.
fn dense_threats(rng: &mut Rng, threats: u32, seed: u64) -> ScenarioFile {
    let mut file = empty_file(Family::DenseThreats, threats, seed, 25_000.0);
    let (vehicles, targets) = (rng.int(3, 6), rng.int(1, 2));
    fleet(rng, &mut file, Family::DenseThreats, vehicles, targets);
    let shape = ThreatShape {
        critical_m: (500.0, 1_200.0),
        danger_factor: (1.5, 2.0),
        clearance_m: 300.0,
    };
    add_threats(rng, &mut file, &shape, threats);
    file
}

/// 1–3 walls across a 20–30 km square between the starts and the targets, each 300–600 m
/// thick, border to border, with 1–2 gaps of `gap_m` (±20 %); 3–8 threats besides. The
/// vehicles turn at 200–500 m, so gaps under ~1 km are narrower than some turns.
fn walls(rng: &mut Rng, gap_m: u32, seed: u64) -> ScenarioFile {
    let side = rng.range(20_000.0, 30_000.0).round();
    let mut file = empty_file(Family::Walls, gap_m, seed, side);
    let (vehicles, targets) = (rng.int(2, 5), rng.int(1, 2));
    fleet(rng, &mut file, Family::Walls, vehicles, targets);
    let count = rng.int(1, 3);
    for w in 0..count {
        // Walls sit evenly between the bands of starts (below 0.3) and targets (above 0.7).
        let y = side * (0.38 + 0.24 * f64::from(w + 1) / f64::from(count + 1));
        let thick = rng.range(300.0, 600.0).round();
        let gap_count = rng.int(1, 2);
        let gaps = gap_spans(rng, side, f64::from(gap_m), gap_count);
        let mut x0 = 0.0;
        for (k, &(g0, g1)) in gaps
            .iter()
            .chain(std::iter::once(&(side, side)))
            .enumerate()
        {
            if g0 > x0 {
                file.obstacles.push(rectangle(
                    format!("W{}{}", w + 1, char::from(b'a' + k as u8)),
                    (x0, y - thick / 2.0),
                    (g0, y + thick / 2.0),
                ));
            }
            x0 = g1;
        }
    }
    let shape = ThreatShape {
        critical_m: (400.0, 1_000.0),
        danger_factor: (1.3, 2.0),
        clearance_m: 1_500.0,
    };
    let threats = rng.int(3, 8);
    add_threats(rng, &mut file, &shape, threats);
    file
}

/// `count` gaps of about `gap` m across a side of `side` m, 15–85 % of the way along and at
/// least 2 km apart, sorted: (start, end) each, rounded to 1 m.
fn gap_spans(rng: &mut Rng, side: f64, gap: f64, count: u32) -> Vec<(f64, f64)> {
    let mut spans: Vec<(f64, f64)> = Vec::new();
    for _ in 0..count {
        let width = (gap * rng.range(0.8, 1.2)).round();
        let start = rng.range(0.15 * side, 0.85 * side - width).round();
        let clear = spans
            .iter()
            .all(|&(a, b)| start + width + 2_000.0 < a || start > b + 2_000.0);
        if clear {
            spans.push((start, start + width));
        }
    }
    spans.sort_by(|a, b| a.0.total_cmp(&b.0));
    spans
}

/// An axis-aligned rectangle from its lower-left and upper-right corners, m.
fn rectangle(id: String, lo: (f64, f64), hi: (f64, f64)) -> ObstacleSpec {
    ObstacleSpec {
        id: ObstacleId(id),
        polygon_m: [(lo.0, lo.1), (hi.0, lo.1), (hi.0, hi.1), (lo.0, hi.1)]
            .iter()
            .map(|&(x, y)| Point::new(x, y))
            .collect(),
    }
}

/// `vehicles` vehicles and 1–min(10, vehicles/3) targets with team bounds, priorities,
/// headings and departure times on a 25–40 km square, 5–20 threats.
fn teams(rng: &mut Rng, vehicles: u32, seed: u64) -> ScenarioFile {
    let side = rng.range(25_000.0, 40_000.0).round();
    let mut file = empty_file(Family::Teams, vehicles, seed, side);
    // Many pairs: a coarser grid keeps the sink-at-start fields of 50 vehicles in seconds.
    file.planner.grid_cell_m = (side / 160.0).ceil();
    let targets = rng.int(1, (vehicles / 3).clamp(1, 10));
    fleet(rng, &mut file, Family::Teams, vehicles, targets);
    let shape = ThreatShape {
        critical_m: (400.0, 1_500.0),
        danger_factor: (1.3, 2.2),
        clearance_m: 1_500.0,
    };
    let threats = rng.int(5, 20);
    add_threats(rng, &mut file, &shape, threats);
    file
}

/// A square of `side_km` km with 0.04 threats per km² (25 at 25 km, 400 at 100 km), 3–8
/// vehicles, 1–3 targets.
fn scale(rng: &mut Rng, side_km: u32, seed: u64) -> ScenarioFile {
    let side = f64::from(side_km) * 1_000.0;
    let mut file = empty_file(Family::Scale, side_km, seed, side);
    let (vehicles, targets) = (rng.int(3, 8), rng.int(1, 3));
    fleet(rng, &mut file, Family::Scale, vehicles, targets);
    let shape = ThreatShape {
        critical_m: (400.0, 1_500.0),
        danger_factor: (1.3, 2.2),
        clearance_m: 1_000.0,
    };
    let threats = (0.04 * f64::from(side_km * side_km)).round() as u32;
    add_threats(rng, &mut file, &shape, threats);
    file
}

/// A paper-like field of 12 threats and `count` pop-ups centred within 800 m of the straight
/// line from a vehicle's start to the target, 35–75 % of the way, appearing at 0–120 s.
fn popups(rng: &mut Rng, count: u32, seed: u64) -> ScenarioFile {
    let mut file = paper_like(rng, 12, seed, Family::Popups);
    file.name = format!("{}-{count}-{seed}", Family::Popups);
    let target = file.targets[0].position_m;
    let shape = ThreatShape {
        critical_m: (600.0, 1_000.0),
        danger_factor: (1.5, 2.0),
        clearance_m: 1_500.0,
    };
    for i in 0..count {
        let starts: Vec<Point> = file.vehicles.iter().map(|v| v.start_m).collect();
        let drawn = draw_threat_shaped(rng, &shape, &file, i, true, |rng| {
            let start = starts[rng.int(0, starts.len() as u32 - 1) as usize];
            let along = start + (target - start) * rng.range(0.35, 0.75);
            let d = target - start;
            let normal = Point::new(-d.y, d.x) * (1.0 / d.norm());
            let p = along + normal * rng.range(-800.0, 800.0);
            Point::new(p.x.round(), p.y.round())
        });
        file.threats.extend(drawn);
    }
    file
}
