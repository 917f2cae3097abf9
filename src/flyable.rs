//! Candidates as the vehicle can fly them, before the assignment sees their lengths: corners
//! too sharp for the turn radius eased away, then the departure turn from the initial heading.
//!
//! A Voronoi path turns at every vertex of the diagram, and two corners a few hundred metres
//! apart cannot both be rounded at a turn radius of 400 m; the timing stage would reject
//! every such candidate. Easing removes vertices (Douglas–Peucker that never cuts into the
//! keep-out) with a tolerance that grows in steps of the turn radius until the section up to
//! the entry point is flyable. Entry point: [`make_flyable`].

use crate::candidates::{Candidate, normalise_costs};
use crate::field::simplify;
use crate::gate::{Hazards, TURN_MARGIN, check_route, clear_as, flyable_to_entry, turn_ok};
use crate::geom::{Circle, KeepOut, Polyline, depart, departure_length, flyable_radius};
use crate::scenario::{Scenario, Vehicle};

/// Easing tolerances tried, in multiples of the minimum turn radius (the smallest first, so a
/// path is moved no further than it must be).
const EASE_STEPS: [f64; 5] = [0.25, 0.5, 1.0, 2.0, 4.0];

/// Every candidate eased ([`ease_corners`]) and begun with its departure turn ([`depart`])
/// when its vehicle has a `heading_deg`, so lengths, arrival windows and the timing see the
/// path the vehicle can fly. A candidate whose changed path leaves the area or enters a
/// keep-out is dropped, and so is one whose section up to the entry point still cannot be
/// flown at the vehicle's minimum turn radius: those are returned. Costs are normalised
/// again within each (vehicle, target) set.
pub fn make_flyable(scenario: &Scenario, candidates: &mut Vec<Candidate>) -> Vec<Candidate> {
    let hazards = Hazards::known(scenario);
    let keep_out = scenario.known_keep_out();
    let radars = scenario.known_radars();
    let mut changed = false;
    let mut unflyable = Vec::new();
    candidates.retain_mut(|c| {
        let vehicle = scenario.vehicles().iter().find(|v| v.id == c.vehicle);
        let target = scenario.targets().iter().find(|t| t.id == c.target);
        let (Some(v), Some(t)) = (vehicle, target) else {
            return true;
        };
        let circle = t.detection_circle();
        let path = flown_from_start(v, &c.path, &circle, &keep_out, &hazards);
        if !flyable_to_entry(&path, &circle, v.heading(), v.min_turn_radius_m) {
            // No easing rounds it at the turn radius: the candidate goes, not its team.
            changed = true;
            unflyable.push(c.clone());
            return false;
        }
        if path == c.path {
            return true;
        }
        changed = true;
        if !check_route(&hazards, &path).is_empty() {
            return false;
        }
        *c = Candidate::new(v, t, c.source, path, &radars);
        true
    });
    if changed {
        let lambda = scenario.planner().lambda;
        // Each generator's candidates of a pair stand together, normalised as generated.
        for set in candidates.chunk_by_mut(|a, b| a.vehicle == b.vehicle && a.target == b.target) {
            normalise_costs(set, lambda);
        }
    }
    unflyable
}

/// `path` eased for `v`'s turn radius, then begun with the turn from its heading (clear of
/// `hazards`).
fn flown_from_start(
    v: &Vehicle,
    path: &Polyline,
    circle: &Circle,
    keep_out: &KeepOut,
    hazards: &Hazards,
) -> Polyline {
    let eased = ease_corners(path, v.min_turn_radius_m, circle, keep_out);
    depart_as_flown(v, &eased, &clear_as(hazards, &eased))
}

/// Departure-turn radii tried, in multiples of the minimum turn radius: with room to spare
/// first (a turn at exactly the minimum leaves the tracking law no authority, and the
/// vehicle cuts inside it and arrives early), then the minimum.
const DEPART_RADII: [f64; 2] = [TURN_MARGIN, 1.0];

/// `path` begun with `v`'s departure turn ([`depart`]) at the first radius of
/// [`DEPART_RADII`] whose turn and leg `admits` accepts; `path` itself when `v` has no
/// heading.
pub fn depart_as_flown(
    v: &Vehicle,
    path: &Polyline,
    admits: &dyn Fn(&Polyline) -> bool,
) -> Polyline {
    let Some(h) = v.heading_deg else {
        return path.clone();
    };
    let turned = |k: f64| depart(path, h.to_radians(), k * v.min_turn_radius_m, admits);
    DEPART_RADII
        .iter()
        .map(|&k| turned(k))
        .find(|p| admits(p))
        .unwrap_or_else(|| turned(1.0))
}

/// `path` without the departure turn [`depart_as_flown`] put at its start: the start joined
/// straight to the vertex the turn's leg aims at; `None` when it begins with no turn. (A path
/// changed after its first few metres, as a redirected approach is, is begun with a whole
/// new turn from this.)
pub fn without_departure(v: &Vehicle, path: &Polyline) -> Option<Polyline> {
    let turn_m = departure_of(v, path);
    if turn_m <= 0.0 {
        return None;
    }
    let rest = path.slice(turn_m, f64::INFINITY);
    let mut points = vec![*path.points.first()?];
    points.extend_from_slice(rest.points.get(1..)?);
    (points.len() >= 2).then(|| Polyline::new(points))
}

/// Length of the departure turn [`depart_as_flown`] put at the start of `path`, m (0: none).
pub fn departure_of(v: &Vehicle, path: &Polyline) -> f64 {
    v.heading_deg.map_or(0.0, |h| {
        departure_from(path, h.to_radians(), v.min_turn_radius_m)
    })
}

/// Length of the departure turn at the start of `path` for a vehicle leaving at
/// `heading_rad` with turn radius `r_min_m` (the longest over [`DEPART_RADII`]), m.
pub fn departure_from(path: &Polyline, heading_rad: f64, r_min_m: f64) -> f64 {
    DEPART_RADII
        .iter()
        .map(|&k| departure_length(path, heading_rad, k * r_min_m))
        .fold(0.0, f64::max)
}

/// `path` unchanged when its section up to the first crossing of `circle` can be flown at
/// `radius_m`; otherwise the first of its easings ([`EASE_STEPS`]) that can be rounded at
/// [`TURN_MARGIN`] × `radius_m`, or failing that the easing that allows the largest radius,
/// when it beats the path's own. (Easing moves a Voronoi path off its maximum-clearance
/// edges, so a path that can be flown is left alone.)
pub fn ease_corners(
    path: &Polyline,
    radius_m: f64,
    circle: &Circle,
    keep_out: &KeepOut,
) -> Polyline {
    let wanted = radius_m * TURN_MARGIN;
    let radius_of = |p: &Polyline| flyable_radius(&p.split_at_entry(circle).0);
    let own = radius_of(path);
    if turn_ok(own, radius_m) {
        return path.clone();
    }
    let mut best = (own, path.clone());
    let mut tried = vec![path.clone()];
    for step in EASE_STEPS {
        let eased = simplify(path, step * radius_m, keep_out);
        let r = radius_of(&eased);
        if r >= wanted {
            return eased;
        }
        if r > best.0 {
            best = (r, eased.clone());
        }
        tried.push(eased);
    }
    // The corner no easing rounds is often the last before the entry point: a roadmap node
    // a few hundred metres outside the detection circle, where the path turns towards the
    // target (paper-like-20-1: 132 m before the circle, a 70° turn). Flying straight on
    // into the circle instead puts that turn at the entry point, which is not flown.
    for p in &tried {
        let Some(entered) = straight_entry(p, circle, keep_out) else {
            continue;
        };
        let r = radius_of(&entered);
        if r >= wanted {
            return entered;
        }
        if r > best.0 {
            best = (r, entered);
        }
    }
    best.1
}

/// `path` with its approach to `circle` straightened: its section up to the entry point ends
/// with the segment into its last vertex before the circle carried straight on until it
/// crosses the circle, then a straight leg to the path's end (the target). `None` when that
/// line misses the circle, a new leg enters the keep-out, or the path has no such vertex.
fn straight_entry(path: &Polyline, circle: &Circle, keep_out: &KeepOut) -> Option<Polyline> {
    let section = path.split_at_entry(circle).0.points;
    let n = section.len();
    if n < 3 {
        return None;
    }
    let (from, last) = (section[n - 3], section[n - 2]);
    let length = from.distance(last);
    if length <= 0.0 || circle.contains(last) {
        return None;
    }
    // Far enough along the line to pass through the circle whatever its size.
    let reach = last.distance(circle.center) + circle.radius;
    let ahead = last + (last - from) * (reach / length);
    let t = *circle.segment_crossings(last, ahead).first()?;
    let entry = last + (ahead - last) * t;
    let end = *path.points.last()?;
    if keep_out.segment_hits(last, entry) || keep_out.segment_hits(entry, end) {
        return None;
    }
    let mut points = section[..n - 1].to_vec();
    points.extend([entry, end]);
    points.dedup();
    Some(Polyline::new(points))
}
