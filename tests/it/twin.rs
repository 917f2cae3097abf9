//! The gate's independent twin: a small checker of plans and flights that shares no code with
//! the planner (its own geometry on plain tuples, the scenario's input values and the plan's
//! JSON only). Returns every broken hard constraint in words, so campaigns can count them.

use coplan::Scenario;
use serde_json::Value;

pub type P = (f64, f64);

pub fn pt(v: &Value) -> P {
    let a = v.as_array().expect("a point is [x, y]");
    assert_eq!(a.len(), 2, "a point is [x, y]");
    (a[0].as_f64().unwrap(), a[1].as_f64().unwrap())
}

pub fn dist(a: P, b: P) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Distance from c to segment a–b.
pub fn seg_dist(c: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((c.0 - a.0) * dx + (c.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    };
    dist(c, (a.0 + t * dx, a.1 + t * dy))
}

fn orient(a: P, b: P, c: P) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Proper crossing of segments a–b and c–d.
fn crosses(a: P, b: P, c: P, d: P) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    o1 * o2 < 0.0 && o3 * o4 < 0.0
}

/// Even-odd point in polygon.
fn inside(p: P, poly: &[P]) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) / (b.1 - a.1) * (b.0 - a.0) {
            inside = !inside;
        }
    }
    inside
}

/// Arc length from the start to the first point inside the circle (c, r).
pub fn length_to_circle(path: &[P], c: P, r: f64) -> Option<f64> {
    let mut flown = 0.0;
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = dist(a, b);
        if dist(a, c) <= r + 1e-6 {
            return Some(flown);
        }
        if seg_dist(c, a, b) <= r + 1e-6 {
            // Bisect the first parameter inside.
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..80 {
                let m = 0.5 * (lo + hi);
                let q = (a.0 + m * (b.0 - a.0), a.1 + m * (b.1 - a.1));
                if seg_dist(c, a, q) <= r + 1e-6 {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            return Some(flown + hi * len);
        }
        flown += len;
    }
    None
}

/// `s` planned by `method`, asserted OK and clean by [`plan_violations`] on its plan.json.
pub fn planned_clean(s: &Scenario, method: coplan::scenario::Method) -> coplan::plan::Plan {
    let p = coplan::plan::plan(s, method);
    assert!(p.ok(), "{} {method:?}: {}", s.name(), p.status());
    let json: Value = serde_json::from_str(&coplan::report::plan_json(s, &p)).unwrap();
    assert_eq!(
        plan_violations(s, &json),
        Vec::<String>::new(),
        "{}",
        s.name()
    );
    p
}

/// Every hard constraint an OK plan.json breaks: paths start at their vehicle and end at their
/// target, stay in the area, out of every known critical area and obstacle by `[planner]
/// clearance_m`, are flyable at the minimum turn radius to the entry point, at a speed in the
/// envelope, and arrive at TOT* (from the path and the speed alone, within 0.5 s).
pub fn plan_violations(s: &Scenario, json: &Value) -> Vec<String> {
    let name = s.name();
    let mut out = Vec::new();
    let vehicle = |id: &str| s.vehicles().iter().find(|v| v.id.0 == id).unwrap();
    for team in json["teams"].as_array().unwrap() {
        let target = s
            .targets()
            .iter()
            .find(|t| t.id.0 == team["target"].as_str().unwrap())
            .unwrap();
        let tot = team["tot_s"].as_f64().unwrap_or(f64::NAN);
        let members = team["members"].as_array().unwrap();
        if (members.len() as u32) < target.team_min {
            out.push(format!("{name} {}: team smaller than team_min", target.id));
        }
        for m in members {
            let v = vehicle(m["vehicle"].as_str().unwrap());
            let who = format!("{name} {}", v.id);
            let path: Vec<P> = m["path_m"].as_array().unwrap().iter().map(pt).collect();
            let mut bad = |what: String| out.push(format!("{who}: {what}"));
            for what in path_violations(s, v, target, &path) {
                bad(what);
            }
            let speed = m["speed_mps"].as_f64().unwrap();
            if !(speed >= v.speed_mps.min * (1.0 - 1e-9) && speed <= v.speed_mps.max * (1.0 + 1e-9))
            {
                bad(format!("speed {speed} outside the envelope"));
            }
            let goal = (target.position_m.x, target.position_m.y);
            let Some(to_entry) = length_to_circle(&path, goal, target.detection_radius_m) else {
                continue;
            };
            let flown = v.start_s + to_entry / speed;
            if (flown - tot).abs() > 0.5 {
                bad(format!("flown arrival {flown:.2} s vs TOT* {tot:.2} s"));
            }
        }
    }
    out
}

/// Every hard constraint `path` (vehicle `v` to `target`) breaks, speed and timing aside: it
/// starts at the vehicle and ends at the target, stays in the area, out of every known
/// critical area and obstacle by `[planner] clearance_m`, and is flyable at the minimum turn
/// radius up to its entry point.
pub fn path_violations(
    s: &Scenario,
    v: &coplan::scenario::Vehicle,
    target: &coplan::scenario::Target,
    path: &[P],
) -> Vec<String> {
    let mut out = Vec::new();
    let mut bad = |what: String| out.push(what);
    let (lo, hi) = (s.area().min_m, s.area().max_m);
    let start = (v.start_m.x, v.start_m.y);
    let goal = (target.position_m.x, target.position_m.y);
    if dist(path[0], start) > 1e-6 {
        bad("does not start at its vehicle".into());
    }
    if dist(*path.last().unwrap(), goal) > 1e-6 {
        bad("does not end at its target".into());
    }
    for &p in path {
        if p.0 < lo.x - 1e-6 || p.1 < lo.y - 1e-6 || p.0 > hi.x + 1e-6 || p.1 > hi.y + 1e-6 {
            bad(format!("leaves the area at {p:?}"));
        }
    }
    let clearance = s.planner().clearance_m;
    for w in path.windows(2) {
        for t in s.known_threats() {
            let c = (t.center_m.x, t.center_m.y);
            let gap = seg_dist(c, w[0], w[1]) - t.critical_radius_m;
            if gap < -1e-6 {
                bad(format!(
                    "enters the critical area of {} by {:.3} m",
                    t.id, -gap
                ));
            } else if gap < clearance - 1e-6 {
                bad(format!(
                    "passes {gap:.3} m from the critical area of {}",
                    t.id
                ));
            }
        }
        for o in s.obstacles() {
            let poly: Vec<P> = o.polygon.vertices().iter().map(|p| (p.x, p.y)).collect();
            let edges = || (0..poly.len()).map(|k| (poly[k], poly[(k + 1) % poly.len()]));
            let cut = inside(w[0], &poly) || edges().any(|(c, d)| crosses(w[0], w[1], c, d));
            // Two disjoint segments are nearest at an endpoint of one of them.
            let gap = edges()
                .map(|(c, d)| {
                    seg_dist(w[0], c, d)
                        .min(seg_dist(w[1], c, d))
                        .min(seg_dist(c, w[0], w[1]))
                })
                .fold(f64::INFINITY, f64::min);
            if cut {
                bad(format!("crosses obstacle {}", o.id));
            } else if gap < clearance - 1e-6 {
                bad(format!("passes {gap:.3} m from obstacle {}", o.id));
            }
        }
    }
    let Some(to_entry) = length_to_circle(path, goal, target.detection_radius_m) else {
        bad("never reaches the detection circle".into());
        return out;
    };
    let heading = v
        .heading_deg
        .map(|h| (h.to_radians().cos(), h.to_radians().sin()));
    let radius = fillet_radius(path, to_entry, heading);
    if radius < v.min_turn_radius_m * (1.0 - 1e-6) {
        bad(format!(
            "needs a turn radius of {radius:.1} m before its entry point (minimum {})",
            v.min_turn_radius_m
        ));
    }
    out
}

/// The largest radius with which a circular fillet at every corner fits, over the path up to
/// arc length `upto`: a corner turning by α uses R·tan(α/2) of each neighbouring segment. With
/// a start `heading` (unit vector), the turn from it onto the first segment is a corner too.
fn fillet_radius(path: &[P], upto: f64, heading: Option<P>) -> f64 {
    // Cut the path at `upto` (the entry point), so the corner there does not count.
    let mut pts = vec![path[0]];
    let mut flown = 0.0;
    for w in path.windows(2) {
        let len = dist(w[0], w[1]);
        if flown + len >= upto {
            let f = if len > 0.0 { (upto - flown) / len } else { 0.0 };
            pts.push((
                w[0].0 + f * (w[1].0 - w[0].0),
                w[0].1 + f * (w[1].1 - w[0].1),
            ));
            break;
        }
        pts.push(w[1]);
        flown += len;
    }
    // Vertices a micrometre apart are one (a segment of round-off has no direction).
    pts.dedup_by(|b, a| dist(*a, *b) <= 1e-6);
    let n = pts.len();
    let use_at = |i: usize| -> f64 {
        let before = match (i, heading) {
            (0, Some(h)) if n > 1 => h,
            _ if i == 0 || i + 1 >= n => return 0.0,
            _ => (pts[i].0 - pts[i - 1].0, pts[i].1 - pts[i - 1].1),
        };
        let (u, v) = (before, (pts[i + 1].0 - pts[i].0, pts[i + 1].1 - pts[i].1));
        let turn = (u.0 * v.1 - u.1 * v.0).atan2(u.0 * v.0 + u.1 * v.1).abs();
        (turn / 2.0).tan()
    };
    (0..n.saturating_sub(1))
        .map(|j| {
            let need = use_at(j) + use_at(j + 1);
            if need <= 1e-12 {
                f64::INFINITY
            } else {
                dist(pts[j], pts[j + 1]) / need
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// Every chord of a simulated track that enters a known threat's critical area.
pub fn track_breaches(s: &Scenario, sim: &coplan::sim::Simulation) -> Vec<String> {
    let mut out = Vec::new();
    for f in &sim.flights {
        let id = &s.vehicles()[f.vehicle].id;
        for w in f.xy_m.windows(2) {
            let (a, b) = ((w[0].x, w[0].y), (w[1].x, w[1].y));
            for t in s.known_threats() {
                let depth = t.critical_radius_m - seg_dist((t.center_m.x, t.center_m.y), a, b);
                if depth > 1e-6 {
                    out.push(format!(
                        "{} {id}: track enters {} by {depth:.1} m",
                        s.name(),
                        t.id
                    ));
                }
            }
        }
    }
    out
}

/// Side of the reachability raster's cells, m.
const RASTER_M: f64 = 50.0;

/// An independent existence test for a plan, ignoring turn radius and timing: on a 50 m
/// raster whose free cells lie wholly outside every known critical area and obstacle (grown by
/// `[planner] clearance_m`), every
/// target can be reached (4-connected, from the cell of the start) by at least `team_min`
/// distinct vehicles. `true` means a path around the keep-out exists for every team; a
/// planner that then gives up is not justified by geometry.
pub fn raster_reachable(s: &Scenario) -> bool {
    let (lo, hi) = (s.area().min_m, s.area().max_m);
    let nx = ((hi.x - lo.x) / RASTER_M).ceil() as usize;
    let ny = ((hi.y - lo.y) / RASTER_M).ceil() as usize;
    // A free cell lies wholly outside the keep-out grown by the clearance.
    let half_diag = RASTER_M * std::f64::consts::FRAC_1_SQRT_2 + s.planner().clearance_m;
    let centre = |i: usize, j: usize| {
        (
            lo.x + (i as f64 + 0.5) * RASTER_M,
            lo.y + (j as f64 + 0.5) * RASTER_M,
        )
    };
    let polys: Vec<Vec<P>> = s
        .obstacles()
        .iter()
        .map(|o| o.polygon.vertices().iter().map(|p| (p.x, p.y)).collect())
        .collect();
    let free: Vec<bool> = (0..nx * ny)
        .map(|k| {
            let c = centre(k % nx, k / nx);
            let clear_of_threats = s
                .known_threats()
                .all(|t| dist(c, (t.center_m.x, t.center_m.y)) > t.critical_radius_m + half_diag);
            let clear_of_obstacles = polys.iter().all(|poly| {
                !inside(c, poly)
                    && (0..poly.len())
                        .all(|e| seg_dist(c, poly[e], poly[(e + 1) % poly.len()]) > half_diag)
            });
            clear_of_threats && clear_of_obstacles
        })
        .collect();
    let cell_of = |p: P| {
        let i = (((p.0 - lo.x) / RASTER_M) as usize).min(nx - 1);
        let j = (((p.1 - lo.y) / RASTER_M) as usize).min(ny - 1);
        j * nx + i
    };
    let reached_from = |start: usize| {
        let mut seen = vec![false; nx * ny];
        let mut queue = std::collections::VecDeque::from([start]);
        seen[start] = true;
        while let Some(k) = queue.pop_front() {
            let (i, j) = (k % nx, k / nx);
            let next = [
                (i > 0).then(|| k - 1),
                (i + 1 < nx).then(|| k + 1),
                (j > 0).then(|| k - nx),
                (j + 1 < ny).then(|| k + nx),
            ];
            for n in next.into_iter().flatten() {
                if free[n] && !seen[n] {
                    seen[n] = true;
                    queue.push_back(n);
                }
            }
        }
        seen
    };
    let reach: Vec<Vec<bool>> = s
        .vehicles()
        .iter()
        .map(|v| reached_from(cell_of((v.start_m.x, v.start_m.y))))
        .collect();
    s.targets().iter().all(|t| {
        let goal = (t.position_m.x, t.position_m.y);
        let inside_circle: Vec<usize> = (0..nx * ny)
            .filter(|&k| free[k] && dist(centre(k % nx, k / nx), goal) < t.detection_radius_m)
            .collect();
        let vehicles = reach
            .iter()
            .filter(|seen| inside_circle.iter().any(|&k| seen[k]))
            .count();
        vehicles as u32 >= t.team_min
    })
}

/// Every team member that a team-scope replanning left out, from the event log alone: after
/// a danger check naming some vehicles, the replanning at the same time must give a path to
/// every member of their teams still flying then (not arrived, not sent home or dropped out
/// before or at that time). Also counts the replannings of teams with two members or more
/// still flying.
pub fn team_replan_gaps(s: &Scenario, sim: &coplan::sim::Simulation) -> (Vec<String>, usize) {
    use coplan::sim::EventKind;
    let (mut gaps, mut teams_replanned) = (Vec::new(), 0);
    for (i, e) in sim.events.iter().enumerate() {
        let EventKind::DangerCheck { vehicles: hit, .. } = &e.kind else {
            continue;
        };
        let replanned = sim.events[i + 1..]
            .iter()
            .take_while(|r| r.t_s == e.t_s)
            .find_map(|r| match &r.kind {
                EventKind::Replanned { vehicles, .. } => Some(vehicles),
                _ => None,
            });
        let Some(replanned) = replanned else {
            continue;
        };
        let gone = |v| {
            sim.events[..i].iter().chain(sim.events[i + 1..].iter().take_while(|r| r.t_s == e.t_s)).any(|r| {
                matches!(&r.kind, EventKind::Returned { vehicle, .. } | EventKind::DroppedOut { vehicle } if *vehicle == v)
            })
        };
        for team in sim
            .teams
            .iter()
            .filter(|t| t.members.iter().any(|m| hit.contains(m)))
        {
            let flying: Vec<_> = team
                .members
                .iter()
                .copied()
                .filter(|&m| sim.flights[m.0].arrival_s.is_none_or(|a| a > e.t_s) && !gone(m))
                .collect();
            teams_replanned += usize::from(flying.len() >= 2);
            for m in flying.into_iter().filter(|m| !replanned.contains(m)) {
                gaps.push(format!(
                    "{}: {} (team {}) not replanned at {:.1} s",
                    s.name(),
                    s.vehicles()[m.0].id,
                    s.targets()[team.target.0].id,
                    e.t_s
                ));
            }
        }
    }
    (gaps, teams_replanned)
}

/// Every turn of every flown track tighter than its vehicle's minimum radius (1 % for the
/// sampling): the radius of the circle through each three consecutive samples, from the
/// samples alone.
pub fn sharp_flown_turns(s: &Scenario, sim: &coplan::sim::Simulation) -> Vec<String> {
    let mut found = Vec::new();
    for f in &sim.flights {
        let r_min = s.vehicles()[f.vehicle.0].min_turn_radius_m;
        for w in f.xy_m.windows(3) {
            let (a, b, c) = (
                w[0].distance(w[1]),
                w[1].distance(w[2]),
                w[0].distance(w[2]),
            );
            if a < 1e-6 || b < 1e-6 {
                continue; // a vehicle waiting at its start
            }
            // Twice the triangle's area; the circumscribed circle's curvature is 4·area/(abc).
            let area2 = (w[1] - w[0]).cross(w[2] - w[0]).abs();
            let curvature = 2.0 * area2 / (a * b * c);
            if curvature > 1.01 / r_min {
                found.push(format!(
                    "{}: {} turns at radius {:.1} m < R_min {r_min} m",
                    s.name(),
                    s.vehicles()[f.vehicle.0].id,
                    1.0 / curvature
                ));
                break;
            }
        }
    }
    found
}

/// Every problem in `sim`'s status names a member sent home and why ("returned: …"), or is a
/// breach the simulation itself found unavoidable (the pop-up appeared inside the vehicle's
/// reach: "no path could have avoided it"). The problems are the status's "; "-separated
/// parts.
pub fn every_problem_explained(sim: &coplan::sim::Simulation) -> bool {
    let status = sim.status.to_string();
    !sim.status.is_ok()
        && status
            .split("; ")
            .all(|p| p.contains("returned:") || p.contains("no path could have avoided it"))
}
