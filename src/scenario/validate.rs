//! Validation rules of the file contract. Every broken rule is collected (not just the first),
//! each naming the item, the field, the value and the fix.

use super::Method;
use super::Obstacle;
use super::checks::Checks;
use super::model::{Area, ScenarioFile, Target, Threat, Vehicle};
use crate::error::{Error, Issue, Result, Rule};
use crate::geom::{Point, Polygon, num};
use std::collections::BTreeMap;

/// Largest side of the area, m (10 000 km). Past this, f64 metre coordinates lose the
/// millimetre precision the geometry relies on, and the area is no longer a flat battlefield.
pub const MAX_AREA_EXTENT_M: f64 = 1.0e7;

/// Most cells of a diffusion grid that `[limits] max_grid_cells` may allow (4096²). The field
/// solver keeps about a dozen f64 arrays of this size (~1.6 GB at the limit).
pub const MAX_GRID_CELLS: f64 = 16_777_216.0;

/// Longest id or name, characters.
const MAX_ID_CHARS: usize = 64;
const MAX_NAME_CHARS: usize = 200;

/// Checks every rule; on success returns the obstacles as validated polygons.
pub fn validate(file: &ScenarioFile, origin: &str) -> Result<Vec<Obstacle>> {
    let mut v = Validator {
        checks: Checks {
            issues: super::load::non_finite(file),
        },
        ..Validator::default()
    };
    v.area(&file.area);
    v.counts(file);
    v.ids(file);
    file.vehicles.iter().for_each(|x| v.vehicle(x, &file.area));
    file.targets.iter().for_each(|x| v.target(x, &file.area));
    file.threats.iter().for_each(|x| v.threat(x, &file.area));
    let obstacles = v.obstacles(file);
    v.planner(file);
    v.bounds(file);
    v.limits(file);
    v.text(file);
    v.edges(file);
    v.keep_out(file, &obstacles);
    drop_echoes_of_non_finite(&mut v.checks.issues);
    if v.checks.issues.is_empty() {
        Ok(obstacles)
    } else {
        Err(Error::Invalid {
            origin: origin.to_owned(),
            issues: v.checks.issues,
        })
    }
}

/// A NaN or an infinity breaks every rule that reads it ("danger radius below critical
/// radius inf"); those echoes say nothing the non-finite issue does not, so they go, and
/// every other rule's issue stays.
fn drop_echoes_of_non_finite(issues: &mut Vec<Issue>) {
    if !issues.iter().any(|i| i.rule == Rule::NonFinite) {
        return;
    }
    let echoes = |text: &str| {
        text.split(|c: char| !c.is_ascii_alphanumeric())
            .any(|word| matches!(word, "NaN" | "inf"))
    };
    issues.retain(|i| i.rule == Rule::NonFinite || !(echoes(&i.value) || echoes(&i.problem)));
}

#[derive(Default)]
struct Validator {
    checks: Checks,
    /// The area itself is broken, so "outside the area" would only repeat that.
    area_broken: bool,
}

impl Validator {
    fn positive(&mut self, item: &str, field: &str, value: f64) {
        if value <= 0.0 {
            self.checks.push(
                Rule::NonPositive,
                item,
                field,
                num(value),
                "must be positive",
                "give a length in metres greater than zero",
            );
        }
    }

    fn inside_area(&mut self, item: &str, field: &str, p: Point, area: &Area) {
        if !self.area_broken && !area.contains(p) {
            let problem = format!("lies outside the area {} – {}", area.min_m, area.max_m);
            self.checks.push(
                Rule::OutsideArea,
                item,
                field,
                p.to_string(),
                &problem,
                "move the point inside [area] or enlarge the area",
            );
        }
    }

    fn area(&mut self, area: &Area) {
        if !(area.min_m.x < area.max_m.x && area.min_m.y < area.max_m.y) {
            let value = format!("min {} max {}", area.min_m, area.max_m);
            self.checks.push(
                Rule::AreaOrder,
                "area",
                "min_m/max_m",
                value,
                "is empty: min must be below max on both axes",
                "swap or correct the corners",
            );
        } else if area.width().max(area.height()) > MAX_AREA_EXTENT_M || !area.width().is_finite() {
            let value = format!("{} m × {} m", num(area.width()), num(area.height()));
            let problem = format!("is larger than {MAX_AREA_EXTENT_M} m on a side");
            self.checks.push(
                Rule::AreaTooLarge,
                "area",
                "min_m/max_m",
                value,
                &problem,
                "use metres and a battlefield of at most 10 000 km",
            );
        }
        self.area_broken = !self.checks.issues.is_empty(); // the area is checked first
    }

    fn counts(&mut self, file: &ScenarioFile) {
        if file.vehicles.is_empty() {
            self.checks.push(
                Rule::NoVehicle,
                "scenario",
                "vehicle",
                "[]".into(),
                "has no vehicle",
                "add at least one [[vehicle]] table",
            );
        }
        if file.targets.is_empty() {
            self.checks.push(
                Rule::NoTarget,
                "scenario",
                "target",
                "[]".into(),
                "has no target",
                "add at least one [[target]] table",
            );
        }
    }

    fn ids(&mut self, file: &ScenarioFile) {
        let mut seen: BTreeMap<&str, &str> = BTreeMap::new();
        let all = file
            .vehicles
            .iter()
            .map(|x| ("vehicle", x.id.0.as_str()))
            .chain(file.targets.iter().map(|x| ("target", x.id.0.as_str())))
            .chain(file.threats.iter().map(|x| ("threat", x.id.0.as_str())))
            .chain(file.obstacles.iter().map(|x| ("obstacle", x.id.0.as_str())));
        for (kind, id) in all {
            if id.trim().is_empty() {
                self.checks.push(
                    Rule::DuplicateId,
                    kind,
                    "id",
                    format!("{id:?}"),
                    "is empty",
                    "give every item a short unique id such as \"U1\"",
                );
            } else if let Some(first) = seen.insert(id, kind) {
                let problem = format!("is already the id of a {first}");
                self.checks.push(
                    Rule::DuplicateId,
                    &format!("{kind} {id}"),
                    "id",
                    format!("{id:?}"),
                    &problem,
                    "ids must be unique across vehicles, targets, threats and obstacles",
                );
            }
        }
    }

    fn vehicle(&mut self, x: &Vehicle, area: &Area) {
        let item = format!("vehicle {}", x.id);
        self.inside_area(&item, "start_m", x.start_m, area);
        let s = x.speed_mps;
        if s.min <= 0.0 {
            self.checks.push(
                Rule::SpeedRange,
                &item,
                "speed_mps.min",
                num(s.min),
                "must be positive",
                "give the slowest sustainable speed in m/s",
            );
        } else if s.min > s.max {
            self.checks.push(
                Rule::SpeedRange,
                &item,
                "speed_mps",
                format!("{{ min = {}, max = {} }}", s.min, s.max),
                "has min above max",
                "swap min and max",
            );
        }
        self.positive(&item, "min_turn_radius_m", x.min_turn_radius_m);
        self.positive(&item, "sensor_range_m", x.sensor_range_m);
        if x.start_s < 0.0 {
            self.checks.push(
                Rule::OutOfRange,
                &item,
                "start_s",
                num(x.start_s),
                "is negative",
                "give the departure time in seconds from the common epoch, ≥ 0",
            );
        }
    }

    fn target(&mut self, x: &Target, area: &Area) {
        let item = format!("target {}", x.id);
        self.inside_area(&item, "position_m", x.position_m, area);
        self.positive(&item, "detection_radius_m", x.detection_radius_m);
        if x.priority < 0.0 {
            self.checks.push(
                Rule::OutOfRange,
                &item,
                "priority",
                num(x.priority),
                "is negative",
                "give a relative value ≥ 0",
            );
        }
        if x.team_min == 0 {
            self.checks.push(
                Rule::OutOfRange,
                &item,
                "team_min",
                "0".into(),
                "must be at least 1",
                "set team_min = 1 or more",
            );
        }
        if let Some(max) = x.team_max.filter(|&m| m < x.team_min) {
            let problem = format!("is below team_min = {}", x.team_min);
            self.checks.push(
                Rule::OutOfRange,
                &item,
                "team_max",
                max.to_string(),
                &problem,
                "raise team_max or lower team_min",
            );
        }
    }

    fn threat(&mut self, x: &Threat, area: &Area) {
        let item = format!("threat {}", x.id);
        self.inside_area(&item, "center_m", x.center_m, area);
        self.positive(&item, "critical_radius_m", x.critical_radius_m);
        if x.danger_radius_m < x.critical_radius_m {
            let problem = format!("is below critical_radius_m = {}", x.critical_radius_m);
            self.checks.push(
                Rule::DangerBelowCritical,
                &item,
                "danger_radius_m",
                num(x.danger_radius_m),
                &problem,
                "the danger ring surrounds the critical area: make it at least as large",
            );
        }
        if x.power <= 0.0 {
            self.checks.push(
                Rule::NonPositive,
                &item,
                "power",
                num(x.power),
                "must be positive",
                "give a relative radar power > 0 (1 = nominal)",
            );
        }
        if x.appears_s < 0.0 {
            self.checks.push(
                Rule::OutOfRange,
                &item,
                "appears_s",
                num(x.appears_s),
                "is negative",
                "give the earliest detection time in seconds, ≥ 0",
            );
        }
    }

    fn obstacles(&mut self, file: &ScenarioFile) -> Vec<Obstacle> {
        let mut out = Vec::new();
        for spec in &file.obstacles {
            let item = format!("obstacle {}", spec.id);
            for p in &spec.polygon_m {
                self.inside_area(&item, "polygon_m", *p, &file.area);
            }
            match Polygon::new(spec.polygon_m.clone()) {
                Ok(polygon) => out.push(Obstacle {
                    id: spec.id.clone(),
                    polygon,
                }),
                Err(e) => self.checks.push(
                    Rule::BadPolygon,
                    &item,
                    "polygon_m",
                    format!("{} vertices", spec.polygon_m.len()),
                    &e.to_string(),
                    "list the vertices of a simple polygon in order around its boundary",
                ),
            }
        }
        out
    }

    /// Every drop-out names a vehicle of the scenario.
    fn dropouts(&mut self, file: &ScenarioFile) {
        for d in &file.sim.dropout {
            if !file.vehicles.iter().any(|v| v.id.0 == d.vehicle) {
                self.checks.push(
                    Rule::OutOfRange,
                    "sim.dropout",
                    "vehicle",
                    d.vehicle.clone(),
                    "is not a vehicle of the scenario",
                    "name one of the [[vehicle]] ids",
                );
            }
        }
    }

    /// The options' own rules, then the grid's size against the area and `[limits]`.
    fn planner(&mut self, file: &ScenarioFile) {
        let p = &file.planner;
        self.checks.issues.extend(p.validate());
        self.checks.issues.extend(file.sim.validate());
        self.dropouts(file);
        if self.area_broken {
            return; // no meaningful grid size without an area
        }
        if p.grid_cell_m <= 0.0 {
            self.positive("planner", "grid_cell_m", p.grid_cell_m);
            return;
        }
        let (a, h) = (&file.area, p.grid_cell_m);
        let cells = (a.width() / h).ceil() * (a.height() / h).ceil();
        let max_cells = file.limits.max_grid_cells.min(MAX_GRID_CELLS);
        if cells > max_cells {
            let min_cell = (a.width() * a.height() / max_cells).sqrt().ceil();
            let problem = format!(
                "gives a grid of {cells:.3e} cells, more than [limits] max_grid_cells = {max_cells}"
            );
            let fix = format!("use grid_cell_m = {min_cell} or more");
            self.checks.push(
                Rule::GridTooLarge,
                "planner",
                "grid_cell_m",
                num(h),
                &problem,
                &fix,
            );
        }
    }

    /// Upper (and missing lower) bounds that keep floating point, memory and time sane.
    fn bounds(&mut self, file: &ScenarioFile) {
        for v in &file.vehicles {
            let heading = v.heading_deg.map(|h| ("heading_deg", h, -360.0, 360.0));
            let fields = [
                ("speed_mps.min", v.speed_mps.min, 0.1, 1000.0),
                ("speed_mps.max", v.speed_mps.max, 0.1, 1000.0),
                ("min_turn_radius_m", v.min_turn_radius_m, 0.0, 1e5),
                ("sensor_range_m", v.sensor_range_m, 0.0, 1e6),
                ("start_s", v.start_s, 0.0, 86_400.0),
            ];
            let all: Vec<_> = fields.into_iter().chain(heading).collect();
            self.checks.in_ranges(&format!("vehicle {}", v.id), &all);
        }
        for t in &file.targets {
            let fields = [
                ("detection_radius_m", t.detection_radius_m, 10.0, 1e6),
                ("priority", t.priority, 0.0, 1e6),
                ("team_min", f64::from(t.team_min), 1.0, 1e4),
            ];
            self.checks.in_ranges(&format!("target {}", t.id), &fields);
        }
        for t in &file.threats {
            let fields = [
                ("critical_radius_m", t.critical_radius_m, 0.0, 1e6),
                ("danger_radius_m", t.danger_radius_m, 0.0, 1e6),
                ("power", t.power, 0.0, 1e6),
                ("appears_s", t.appears_s, 0.0, 1e6),
            ];
            self.checks.in_ranges(&format!("threat {}", t.id), &fields);
        }
    }

    /// The work and memory budgets of `[limits]`.
    fn limits(&mut self, file: &ScenarioFile) {
        let l = &file.limits;
        let (nv, nt) = (file.vehicles.len() as f64, file.targets.len() as f64);
        let vertices: usize = file.obstacles.iter().map(|o| o.polygon_m.len()).sum();
        let counts = [
            ("vehicle", nv, l.max_vehicles, "max_vehicles"),
            ("target", nt, l.max_targets, "max_targets"),
            (
                "threat",
                file.threats.len() as f64,
                l.max_threats,
                "max_threats",
            ),
            (
                "obstacle",
                vertices as f64,
                l.max_obstacle_vertices,
                "max_obstacle_vertices",
            ),
        ];
        for (field, n, max, limit) in counts {
            if n > f64::from(max) {
                self.checks.push(
                    Rule::TooMuchWork,
                    "scenario",
                    field,
                    format!("{n} items"),
                    &format!("is more than [limits] {limit} = {max}"),
                    &format!("split the scenario, or raise [limits] {limit}"),
                );
            }
        }
        let p = &file.planner;
        if self.area_broken || p.grid_cell_m <= 0.0 {
            return;
        }
        let a = &file.area;
        let cells = (a.width() / p.grid_cell_m).ceil() * (a.height() / p.grid_cell_m).ceil();
        if cells > file.limits.max_grid_cells.min(MAX_GRID_CELLS) {
            return; // the grid rule already says so
        }
        let steps = f64::from(p.field.snapshot_steps.iter().copied().max().unwrap_or(0));
        let threats = file.threats.len() as f64 + vertices as f64;
        let work = [
            (
                "grid_cell_m",
                cells * nt * (1.0 + nv),
                l.max_field_cell_solves,
                "max_field_cell_solves",
                "grid cells × targets × (1 + vehicles)",
            ),
            (
                "field.snapshot_steps",
                cells * steps * nt,
                l.max_explicit_updates,
                "max_explicit_updates",
                "grid cells × largest snapshot step × targets",
            ),
            (
                "k_paths",
                nv * nt * f64::from(p.k_paths) * threats,
                l.max_roadmap_work,
                "max_roadmap_work",
                "vehicles × targets × k_paths × (threats + obstacle vertices)",
            ),
        ];
        for (field, need, max, limit, what) in work {
            if need > max {
                self.checks.push(
                    Rule::TooMuchWork,
                    "planner",
                    field,
                    format!("{need:.3e} ({what})"),
                    &format!("is more than [limits] {limit} = {max:.3e}"),
                    &format!("coarsen the grid, ask for less, or raise [limits] {limit}"),
                );
            }
        }
    }

    /// Names and ids: printable, short.
    fn text(&mut self, file: &ScenarioFile) {
        let ids = file
            .vehicles
            .iter()
            .map(|x| ("vehicle", &x.id.0))
            .chain(file.targets.iter().map(|x| ("target", &x.id.0)))
            .chain(file.threats.iter().map(|x| ("threat", &x.id.0)))
            .chain(file.obstacles.iter().map(|x| ("obstacle", &x.id.0)));
        let items = std::iter::once(("scenario", &file.name)).chain(ids);
        for (kind, text) in items {
            let (field, max) = if kind == "scenario" {
                ("name", MAX_NAME_CHARS)
            } else {
                ("id", MAX_ID_CHARS)
            };
            let long = text.chars().count() > max;
            if long || text.chars().any(char::is_control) {
                self.checks.push(
                    Rule::BadText,
                    kind,
                    field,
                    format!("{:?}", text.chars().take(40).collect::<String>()),
                    &format!("is longer than {max} characters or holds control characters"),
                    "use a short printable name",
                );
            }
        }
    }

    /// Starts and targets one grid cell or more inside the area's edge (the field's border
    /// cells are held at zero, so nothing there can be reached), and starts outside every
    /// target's detection circle (a vehicle already inside has no approach to time).
    fn edges(&mut self, file: &ScenarioFile) {
        let (a, h) = (&file.area, file.planner.grid_cell_m);
        if self.area_broken || h <= 0.0 {
            return;
        }
        // The field's border cells are held at zero; the roadmap alone has no grid (the
        // simulation's in-flight state, where a vehicle may fly along the edge, is one).
        let gridless = file.planner.method == Method::Voronoi;
        let points = file
            .vehicles
            .iter()
            .map(|v| (format!("vehicle {}", v.id), "start_m", v.start_m))
            .chain(
                file.targets
                    .iter()
                    .map(|t| (format!("target {}", t.id), "position_m", t.position_m)),
            )
            .filter(|_| !gridless);
        for (item, field, p) in points {
            let edge = (p.x - a.min_m.x)
                .min(a.max_m.x - p.x)
                .min(p.y - a.min_m.y)
                .min(a.max_m.y - p.y);
            if a.contains(p) && edge < h {
                self.checks.push(
                    Rule::OnEdge,
                    &item,
                    field,
                    p.to_string(),
                    &format!(
                        "lies {} m from the area's edge, closer than one grid cell ({} m)",
                        num(edge),
                        num(h)
                    ),
                    "move the point inside the area by at least grid_cell_m",
                );
            }
        }
        for v in &file.vehicles {
            for t in file
                .targets
                .iter()
                .filter(|t| t.detection_circle().radius > 0.0)
            {
                if v.start_m.distance(t.position_m) <= t.detection_radius_m {
                    self.checks.push(
                        Rule::InsideDetection,
                        &format!("vehicle {}", v.id),
                        "start_m",
                        v.start_m.to_string(),
                        &format!(
                            "lies inside or on the detection circle of target {} (radius {} m)",
                            t.id,
                            num(t.detection_radius_m)
                        ),
                        "start the vehicle outside every target's detection circle",
                    );
                }
            }
        }
    }

    /// Starts and targets must lie outside critical areas and obstacles, by `[planner]
    /// clearance_m` from the known ones.
    fn keep_out(&mut self, file: &ScenarioFile, obstacles: &[Obstacle]) {
        let points = file
            .vehicles
            .iter()
            .map(|v| (format!("vehicle {}", v.id), "start_m", v.start_m, true))
            .chain(file.targets.iter().map(|t| {
                (
                    format!("target {}", t.id),
                    "position_m",
                    t.position_m,
                    false,
                )
            }));
        let clearance = file.planner.clearance_m;
        for (item, field, p, is_start) in points {
            // A start inside any critical area is impossible; a target only meets known ones.
            for t in file.threats.iter().filter(|t| is_start || t.known) {
                let gap = p.distance(t.center_m) - t.critical_radius_m;
                let problem = if gap < 0.0 {
                    format!(
                        "lies inside the critical area of threat {} (radius {} m)",
                        t.id, t.critical_radius_m
                    )
                } else if t.known && gap < clearance {
                    format!(
                        "lies {gap:.0} m from the critical area of threat {}, nearer than \
                         [planner] clearance_m = {clearance}",
                        t.id
                    )
                } else {
                    continue;
                };
                self.checks.push(
                    Rule::InsideCritical,
                    &item,
                    field,
                    p.to_string(),
                    &problem,
                    "move the point, shrink the radius or lower [planner] clearance_m",
                );
            }
            for o in obstacles {
                let problem = if o.polygon.contains(p) {
                    format!("lies inside obstacle {}", o.id)
                } else if o.polygon.boundary_distance(p) < clearance {
                    format!(
                        "lies {:.0} m from obstacle {}, nearer than [planner] clearance_m = \
                         {clearance}",
                        o.polygon.boundary_distance(p),
                        o.id
                    )
                } else {
                    continue;
                };
                self.checks.push(
                    Rule::InsideObstacle,
                    &item,
                    field,
                    p.to_string(),
                    &problem,
                    "move the point out of the polygon, reshape the obstacle or lower [planner] \
                     clearance_m",
                );
            }
        }
    }
}
