//! Validation rules of the file contract. Every broken rule is collected (not just the first),
//! each naming the item, the field, the value and the fix.

use super::Obstacle;
use super::model::{Area, ScenarioFile, Target, Threat, Vehicle};
use super::options::FieldOptions;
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
        issues: super::load::non_finite(file),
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
    drop_echoes_of_non_finite(&mut v.issues);
    if v.issues.is_empty() {
        Ok(obstacles)
    } else {
        Err(Error::Invalid {
            origin: origin.to_owned(),
            issues: v.issues,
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
    issues: Vec<Issue>,
    /// The area itself is broken, so "outside the area" would only repeat that.
    area_broken: bool,
}

impl Validator {
    fn push(
        &mut self,
        rule: Rule,
        item: &str,
        field: &str,
        value: String,
        problem: &str,
        fix: &str,
    ) {
        self.issues.push(Issue {
            rule,
            item: item.to_owned(),
            field: field.to_owned(),
            value,
            problem: problem.to_owned(),
            fix: fix.to_owned(),
        });
    }

    fn positive(&mut self, item: &str, field: &str, value: f64) {
        if value <= 0.0 {
            self.push(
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
            self.push(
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
            self.push(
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
            self.push(
                Rule::AreaTooLarge,
                "area",
                "min_m/max_m",
                value,
                &problem,
                "use metres and a battlefield of at most 10 000 km",
            );
        }
        self.area_broken = !self.issues.is_empty(); // the area is checked first
    }

    fn counts(&mut self, file: &ScenarioFile) {
        if file.vehicles.is_empty() {
            self.push(
                Rule::NoVehicle,
                "scenario",
                "vehicle",
                "[]".into(),
                "has no vehicle",
                "add at least one [[vehicle]] table",
            );
        }
        if file.targets.is_empty() {
            self.push(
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
                self.push(
                    Rule::DuplicateId,
                    kind,
                    "id",
                    format!("{id:?}"),
                    "is empty",
                    "give every item a short unique id such as \"U1\"",
                );
            } else if let Some(first) = seen.insert(id, kind) {
                let problem = format!("is already the id of a {first}");
                self.push(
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
            self.push(
                Rule::SpeedRange,
                &item,
                "speed_mps.min",
                num(s.min),
                "must be positive",
                "give the slowest sustainable speed in m/s",
            );
        } else if s.min > s.max {
            self.push(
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
            self.push(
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
            self.push(
                Rule::OutOfRange,
                &item,
                "priority",
                num(x.priority),
                "is negative",
                "give a relative value ≥ 0",
            );
        }
        if x.team_min == 0 {
            self.push(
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
            self.push(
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
            self.push(
                Rule::DangerBelowCritical,
                &item,
                "danger_radius_m",
                num(x.danger_radius_m),
                &problem,
                "the danger ring surrounds the critical area: make it at least as large",
            );
        }
        if x.power <= 0.0 {
            self.push(
                Rule::NonPositive,
                &item,
                "power",
                num(x.power),
                "must be positive",
                "give a relative radar power > 0 (1 = nominal)",
            );
        }
        if x.appears_s < 0.0 {
            self.push(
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
                Err(e) => self.push(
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

    fn field_options(&mut self, f: &FieldOptions) {
        let item = "planner.field";
        let checks: [(&str, f64, bool, &str); 8] = [
            (
                "diffusivity_m2ps",
                f.diffusivity_m2ps,
                f.diffusivity_m2ps > 0.0,
                "give a diffusivity > 0 in m²/s",
            ),
            (
                "decay_per_s",
                f.decay_per_s,
                f.decay_per_s >= 0.0,
                "give a decay rate ≥ 0 in 1/s",
            ),
            (
                "goal_value",
                f.goal_value,
                f.goal_value > 0.0,
                "the goal must hold a positive value (paper: 1000)",
            ),
            (
                "sink_strength",
                f.sink_strength,
                f.sink_strength > 0.0,
                "give a sink strength > 0 (10 is a good start)",
            ),
            (
                "time_step_fraction",
                f.time_step_fraction,
                f.time_step_fraction > 0.0 && f.time_step_fraction <= 1.0,
                "pick a fraction in (0, 1]; above 1 the explicit scheme diverges",
            ),
            (
                "repulsion_gain",
                f.repulsion_gain,
                f.repulsion_gain >= 0.0,
                "give a gain ≥ 0 (0.25 is a good start)",
            ),
            (
                "tolerance",
                f.tolerance,
                f.tolerance > 0.0 && f.tolerance <= 1e-2,
                "pick a relative residual in (0, 0.01]",
            ),
            (
                "step_cells",
                f.step_cells,
                f.step_cells > 0.0 && f.step_cells <= 2.0,
                "pick a step of 0.1 to 2 cells",
            ),
        ];
        for (field, value, ok, fix) in checks {
            if !ok {
                self.push(
                    Rule::OutOfRange,
                    item,
                    field,
                    num(value),
                    "is out of range",
                    fix,
                );
            }
        }
        if f.simplify_m < 0.0 {
            self.push(
                Rule::OutOfRange,
                item,
                "simplify_m",
                num(f.simplify_m),
                "is negative",
                "give a tolerance ≥ 0 in metres",
            );
        }
        if f.sink_directions > 360 {
            self.push(
                Rule::OutOfRange,
                item,
                "sink_directions",
                f.sink_directions.to_string(),
                "is above 360",
                "ask for at most 360 directions",
            );
        }
        if let Some(&big) = f.snapshot_steps.iter().find(|&&s| s > 10_000_000) {
            self.push(
                Rule::OutOfRange,
                item,
                "snapshot_steps",
                big.to_string(),
                "is above 10 000 000 steps",
                "the steady field is the limit of long runs: ask for fewer steps",
            );
        }
    }

    fn assign_options(&mut self, a: &super::options::AssignOptions) {
        let w = &a.weights;
        for (field, v) in [
            ("weights.length", w.length),
            ("weights.exposure", w.exposure),
            ("weights.vehicles", w.vehicles),
            ("weights.targets", w.targets),
        ] {
            if v < 0.0 {
                self.push(
                    Rule::OutOfRange,
                    "planner.assign",
                    field,
                    num(v),
                    "is negative",
                    "give a weight ≥ 0",
                );
            }
        }
        if let Some(q) = a.satisficing.filter(|q| *q < 0.0) {
            self.push(
                Rule::OutOfRange,
                "planner.assign",
                "satisficing",
                num(q),
                "is negative",
                "give q ≥ 0 (acceptability ≥ q·rejectability)",
            );
        }
        if let Some(limit) = a.time_limit_s.filter(|&t| t <= 0.0) {
            self.push(
                Rule::OutOfRange,
                "planner.assign",
                "time_limit_s",
                num(limit),
                "must be positive",
                "give a time limit in seconds, or leave it out for none",
            );
        }
        if !a.solver.available() {
            self.push(
                Rule::NotBuilt,
                "planner.assign",
                "solver",
                format!("{:?}", a.solver.as_str()),
                "is not in this build of coplan",
                "build with `cargo build --release --features highs` (needs cmake, a C++ compiler \
                 and libclang), or use solver = \"coplan\"",
            );
        }
    }

    fn sim_options(&mut self, file: &ScenarioFile) {
        let o = &file.sim;
        let item = "sim";
        for (field, v, fix) in [
            (
                "dt_s",
                o.dt_s,
                "give the sample spacing in seconds, e.g. 0.5",
            ),
            (
                "tracking_length_m",
                o.tracking_length_m,
                "give the path-following length scale in metres, e.g. 150",
            ),
        ] {
            if v <= 0.0 {
                self.push(
                    Rule::OutOfRange,
                    item,
                    field,
                    num(v),
                    "must be positive",
                    fix,
                );
            }
        }
        for (field, v, lo, hi) in [
            ("substeps", o.substeps, 1, 1000),
            ("chain_masses", o.chain_masses, 4, 1000),
            ("rediffusion_steps", o.rediffusion_steps, 1, 1_000_000),
        ] {
            if !(lo..=hi).contains(&v) {
                self.push(
                    Rule::OutOfRange,
                    item,
                    field,
                    v.to_string(),
                    &format!("is outside {lo}..={hi}"),
                    "give a count inside that range",
                );
            }
        }
        for d in &o.dropout {
            if !file.vehicles.iter().any(|v| v.id.0 == d.vehicle) {
                self.push(
                    Rule::OutOfRange,
                    "sim.dropout",
                    "vehicle",
                    d.vehicle.clone(),
                    "is not a vehicle of the scenario",
                    "name one of the [[vehicle]] ids",
                );
            }
            if d.at_s < 0.0 {
                self.push(
                    Rule::OutOfRange,
                    "sim.dropout",
                    "at_s",
                    num(d.at_s),
                    "is negative",
                    "give a time ≥ 0 in seconds",
                );
            }
        }
    }

    fn timing_options(&mut self, t: &super::options::TimingOptions) {
        let item = "planner.timing";
        if !(0.0..180.0).contains(&t.entry_separation_deg) {
            self.push(
                Rule::OutOfRange,
                item,
                "entry_separation_deg",
                num(t.entry_separation_deg),
                "is outside [0, 180)",
                "give the smallest angle between entry points in degrees, e.g. 20",
            );
        }
        if t.approach_m <= 0.0 {
            self.push(
                Rule::OutOfRange,
                item,
                "approach_m",
                num(t.approach_m),
                "must be positive",
                "give the distance outside the detection circle where a member turns to its entry point, m",
            );
        }
        if !(4..=2000).contains(&t.stretch_segments) {
            self.push(
                Rule::OutOfRange,
                item,
                "stretch_segments",
                t.stretch_segments.to_string(),
                "is outside 4..=2000",
                "give the number of segments of a stretched path, e.g. 50",
            );
        }
    }

    fn planner(&mut self, file: &ScenarioFile) {
        let p = &file.planner;
        self.field_options(&p.field);
        self.assign_options(&p.assign);
        self.timing_options(&p.timing);
        self.sim_options(file);
        let share = p.roadmap.max_shared_fraction;
        if !(share > 0.0 && share <= 1.0) {
            self.push(Rule::OutOfRange, "planner.roadmap", "max_shared_fraction", num(share), "is outside (0, 1]",
                "give the largest fraction of a path's length it may share with a cheaper one (1 keeps all)");
        }
        if !(0.0..=1.0).contains(&p.lambda) {
            self.push(
                Rule::OutOfRange,
                "planner",
                "lambda",
                num(p.lambda),
                "is outside [0, 1]",
                "λ weighs length against exposure: pick a value from 0 to 1",
            );
        }
        if p.k_paths > 1000 {
            self.push(
                Rule::OutOfRange,
                "planner",
                "k_paths",
                p.k_paths.to_string(),
                "is above 1000",
                "ask for at most 1000 paths per vehicle and target",
            );
        }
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
            self.push(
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
            self.in_ranges(&format!("vehicle {}", v.id), &all);
        }
        for t in &file.targets {
            let fields = [
                ("detection_radius_m", t.detection_radius_m, 10.0, 1e6),
                ("priority", t.priority, 0.0, 1e6),
                ("team_min", f64::from(t.team_min), 1.0, 1e4),
            ];
            self.in_ranges(&format!("target {}", t.id), &fields);
        }
        for t in &file.threats {
            let fields = [
                ("critical_radius_m", t.critical_radius_m, 0.0, 1e6),
                ("danger_radius_m", t.danger_radius_m, 0.0, 1e6),
                ("power", t.power, 0.0, 1e6),
                ("appears_s", t.appears_s, 0.0, 1e6),
            ];
            self.in_ranges(&format!("threat {}", t.id), &fields);
        }
        let p = &file.planner;
        let (a, f, o) = (&p.assign, &p.field, &file.sim);
        self.in_ranges("planner", &[("grid_cell_m", p.grid_cell_m, 0.0, 1e5)]);
        self.in_ranges(
            "planner.assign",
            &[
                ("weights.length", a.weights.length, 0.0, 1e6),
                ("weights.exposure", a.weights.exposure, 0.0, 1e6),
                ("weights.vehicles", a.weights.vehicles, 0.0, 1e6),
                ("weights.targets", a.weights.targets, 0.0, 1e6),
                ("satisficing", a.satisficing.unwrap_or(0.0), 0.0, 1e6),
                ("time_limit_s", a.time_limit_s.unwrap_or(1.0), 0.0, 1e6),
            ],
        );
        self.in_ranges(
            "planner.field",
            &[
                ("diffusivity_m2ps", f.diffusivity_m2ps, 0.0, 1e9),
                ("decay_per_s", f.decay_per_s, 0.0, 1e3),
                ("goal_value", f.goal_value, 0.0, 1e9),
                ("sink_strength", f.sink_strength, 0.0, 1e6),
                ("repulsion_gain", f.repulsion_gain, 0.0, 100.0),
                ("simplify_m", f.simplify_m, 0.0, 1e5),
            ],
        );
        let approach = p.timing.approach_m;
        self.in_ranges("planner.timing", &[("approach_m", approach, 0.0, 1e6)]);
        self.in_ranges(
            "sim",
            &[
                ("dt_s", o.dt_s, 0.01, 10.0),
                ("tracking_length_m", o.tracking_length_m, 0.0, 1e5),
            ],
        );
        for d in &o.dropout {
            self.in_ranges("sim.dropout", &[("at_s", d.at_s, 0.0, 1e6)]);
        }
        let step = o.dt_s / f64::from(o.substeps.max(1));
        if o.dt_s >= 0.01 && step < 1e-3 {
            self.push(
                Rule::OutOfRange,
                "sim",
                "substeps",
                o.substeps.to_string(),
                &format!("makes the integration step dt_s/substeps = {step:.2e} s, below 1 ms"),
                "use fewer substeps or a larger dt_s",
            );
        }
    }

    /// Each `(field, value, lo, hi)` of `item` inside [lo, hi]. Values ≤ 0 already have their
    /// own rule (positive, at least 1), so only positive values below `lo` are reported here.
    fn in_ranges(&mut self, item: &str, fields: &[(&str, f64, f64, f64)]) {
        for &(field, v, lo, hi) in fields {
            if v > hi || (v < lo && v > 0.0) {
                self.push(
                    Rule::OutOfRange,
                    item,
                    field,
                    num(v),
                    &format!("is outside [{}, {}]", num(lo), num(hi)),
                    "give a value inside that range (docs/scenario-format.md gives every field's range)",
                );
            }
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
                self.push(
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
                self.push(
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
                self.push(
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
        let points = file
            .vehicles
            .iter()
            .map(|v| (format!("vehicle {}", v.id), "start_m", v.start_m))
            .chain(
                file.targets
                    .iter()
                    .map(|t| (format!("target {}", t.id), "position_m", t.position_m)),
            );
        for (item, field, p) in points {
            let edge = (p.x - a.min_m.x)
                .min(a.max_m.x - p.x)
                .min(p.y - a.min_m.y)
                .min(a.max_m.y - p.y);
            if a.contains(p) && edge < h {
                self.push(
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
                    self.push(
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

    /// Starts and targets must lie outside critical areas and obstacles.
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
        for (item, field, p, is_start) in points {
            // A start inside any critical area is impossible; a target only meets known ones.
            for t in file.threats.iter().filter(|t| is_start || t.known) {
                if t.critical_circle().contains(p) {
                    let problem = format!(
                        "lies inside the critical area of threat {} (radius {} m)",
                        t.id, t.critical_radius_m
                    );
                    self.push(
                        Rule::InsideCritical,
                        &item,
                        field,
                        p.to_string(),
                        &problem,
                        "move the point or shrink the radius",
                    );
                }
            }
            for o in obstacles.iter().filter(|o| o.polygon.contains(p)) {
                let problem = format!("lies inside obstacle {}", o.id);
                self.push(
                    Rule::InsideObstacle,
                    &item,
                    field,
                    p.to_string(),
                    &problem,
                    "move the point out of the polygon or reshape the obstacle",
                );
            }
        }
    }
}
