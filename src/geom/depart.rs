//! The departure turn: a path re-begun so that it leaves its start along a given heading, on a
//! circle of the minimum turn radius, then straight on along the tangent to a later vertex
//! (the circle–straight half of a Dubins path).

use super::polyline::{corner_half_tangents_leaving, corner_share};
use super::{Point, Polyline};
use std::f64::consts::TAU;

/// Angular step of the polygonal arc, rad (10°).
const STEP_RAD: f64 = TAU / 36.0;

/// Headings closer than this to the first leg need no turn, rad.
const ALIGNED_RAD: f64 = 1e-3;

/// `path` begun with a turn from `heading_rad` (counter-clockwise from east) at
/// `radius_m`: an arc of 10° chords from the start, then the tangent to the vertex that makes
/// the whole path shortest among those whose turn and leg `admits` accepts (the caller's
/// keep-out and area; the shortest of all when it accepts none), then the rest of `path`. The arc's vertices lie on a circle of radius
/// `radius_m / cos(5°)`, so its chords can be flown at `radius_m` (the fillet criterion).
/// Of the left and right turns the shorter is taken. `path` itself when it already leaves
/// along the heading (within half an arc step, 5°) or no vertex lies outside either turning
/// circle.
pub fn depart(
    path: &Polyline,
    heading_rad: f64,
    radius_m: f64,
    admits: impl Fn(&Polyline) -> bool,
) -> Polyline {
    let p = &path.points;
    if p.len() < 2 || radius_m.is_nan() || radius_m <= 0.0 || !heading_rad.is_finite() {
        return path.clone();
    }
    let start = p[0];
    let first = p[1] - start;
    let off = first.y.atan2(first.x) - heading_rad;
    // Within half an arc step the path already leaves as a departure turn's first chord does
    // (so a path begun with its turn is left as it is).
    if off.cos() > 0.0 && off.sin().abs() < (0.5 * STEP_RAD + ALIGNED_RAD).sin() {
        return path.clone();
    }
    let r = radius_m / (0.5 * STEP_RAD).cos();
    // Length of the path from each vertex on.
    let mut rest_m = vec![0.0; p.len()];
    for j in (0..p.len() - 1).rev() {
        rest_m[j] = rest_m[j + 1] + p[j].distance(p[j + 1]);
    }
    // The vertex to turn towards: the shortest turn, leg and rest of the path whose turn and
    // leg `admits` accepts (else the shortest).
    let rest_m = &rest_m;
    let mut turns: Vec<(Vec<Point>, usize, f64)> = (1..p.len())
        .flat_map(|j| {
            [1.0, -1.0]
                .into_iter()
                .filter_map(move |side| turn(start, heading_rad, r, side, p[j]))
                .map(move |(arc, l)| (arc, j, l + rest_m[j]))
        })
        .collect();
    turns.sort_by(|a, b| a.2.total_cmp(&b.2));
    let admitted: Vec<usize> = (0..turns.len())
        .filter(|&k| {
            let (arc, j, _) = &turns[k];
            let mut leg = arc.clone();
            leg.push(p[*j]);
            admits(&Polyline::new(leg))
        })
        .collect();
    // Of the admitted turns, the shortest whose leg meets the path at a corner that can be
    // flown at `radius_m` [mixed-4558: the shortest admitted leg, 7.5 km, met a vertex 200 m
    // before the next at 62°, a corner for a 166 m radius against 351 m, and the field's only
    // candidate was dropped]; else the shortest admitted.
    let smooth = |&&k: &&usize| {
        let (arc, j, _) = &turns[k];
        joins_smoothly(*arc.last().unwrap_or(&start), p, *j, radius_m)
    };
    let chosen = admitted
        .iter()
        .find(smooth)
        .or(admitted.first())
        .copied()
        .or((!turns.is_empty()).then_some(0));
    chosen
        .map(|k| {
            let (arc, j, _) = turns.swap_remove(k);
            (arc, j)
        })
        .map_or_else(
            || path.clone(),
            |(mut arc, j)| {
                arc.extend_from_slice(&p[j..]);
                arc.dedup();
                Polyline::new(arc)
            },
        )
}

/// The corner at `p[j]` where a leg from `from` meets the rest of `p` can be flown at
/// `radius_m` by the fillet criterion of [`super::flyable_radius`]: the leg holds the whole
/// fillet's tangent (the arc before it ends tangent to it), the segment after shares its
/// length with the corner at `p[j + 1]` in proportion to their demands.
fn joins_smoothly(from: Point, p: &[Point], j: usize, radius_m: f64) -> bool {
    let Some(&next) = p.get(j + 1) else {
        return true;
    };
    let mut local = vec![from, p[j], next];
    local.extend(p.get(j + 2).copied());
    let half_tan = corner_half_tangents_leaving(&local, None);
    let fits = |k: usize| {
        let demand = half_tan[k] + half_tan[k + 1];
        demand <= 1e-12 || local[k].distance(local[k + 1]) / demand >= radius_m * (1.0 - 1e-6)
    };
    fits(0) && fits(1)
}

/// Length of `path`'s departure turn as [`depart`] builds it for `heading_rad` and
/// `radius_m`, m: the leading vertices that lie on one of the two turning circles, and the
/// tangent leg's start; 0 when the path begins with no such turn.
pub fn departure_length(path: &Polyline, heading_rad: f64, radius_m: f64) -> f64 {
    let p = &path.points;
    let (Some(&start), true) = (p.first(), p.len() > 2 && radius_m > 0.0) else {
        return 0.0;
    };
    let r = radius_m / (0.5 * STEP_RAD).cos();
    let normal = Point::new(-heading_rad.sin(), heading_rad.cos());
    let on_arc = |centre: Point| {
        p[1..]
            .iter()
            .take_while(|q| (q.distance(centre) - r).abs() <= 1e-6 * r)
            .count()
    };
    let vertices = on_arc(start + normal * r).max(on_arc(start - normal * r));
    path.segments()
        .take(vertices)
        .map(|(a, b)| a.distance(b))
        .sum()
}

/// The arc from `start` (heading `heading`, turning left for `side` = 1, right for −1) on a
/// circle of radius `r` to the tangent point towards `q`, with its length plus the straight
/// leg; `None` when `q` lies inside the circle.
fn turn(start: Point, heading: f64, r: f64, side: f64, q: Point) -> Option<(Vec<Point>, f64)> {
    let normal = Point::new(-heading.sin(), heading.cos()) * side;
    let centre = start + normal * r;
    let to_q = q - centre;
    let d = to_q.norm();
    if d <= r * (1.0 + 1e-9) {
        return None;
    }
    let (beta, alpha) = (to_q.y.atan2(to_q.x), (r / d).acos());
    // Counter-clockwise motion leaves towards q at β − α, clockwise at β + α.
    let leave = beta - side * alpha;
    let begin = (start - centre).y.atan2((start - centre).x);
    let sweep = (side * (leave - begin)).rem_euclid(TAU);
    let steps = (sweep / STEP_RAD).ceil().max(1.0) as usize;
    let mut arc: Vec<Point> = (0..=steps)
        .map(|k| {
            let a = begin + side * sweep * k as f64 / steps as f64;
            centre + Point::new(a.cos(), a.sin()) * r
        })
        .collect();
    arc[0] = start; // exactly, not up to the round-off of the circle's parametrisation
    let tangent = arc.last().copied().unwrap_or(start);
    Some((arc, sweep * r + tangent.distance(q)))
}

/// Largest angle one chord of a rounded corner turns through, rad (5°).
const FILLET_STEP_RAD: f64 = TAU / 72.0;

/// `path` with every corner rounded by a circular fillet of radius `radius_m`, as the
/// polygon *circumscribed* about the arc (edges tangent to it, each turning at most 5°), so the
/// result passes the fillet criterion of [`super::flyable_radius`] at `radius_m` exactly and
/// lies between the arc and the original corner. Each segment is shared between its two
/// corners in proportion to their demands, as the criterion shares it; a corner that cannot
/// hold the full radius gets the largest that fits. The ends stay where they are. With a
/// start `heading` (unit vector) the turn from it onto the first segment keeps its share of
/// that segment, as [`super::flyable_radius_leaving`] counts it.
pub fn fillet(path: &Polyline, radius_m: f64, heading: Option<Point>) -> Polyline {
    let p = &path.points;
    let n = p.len();
    if n < 3 || radius_m.is_nan() || radius_m <= 0.0 {
        return path.clone();
    }
    let half_tan = corner_half_tangents_leaving(p, heading);
    let share = |j: usize, at: usize| corner_share(p, &half_tan, j, at);
    let mut out = vec![p[0]];
    for i in 1..n - 1 {
        let (u, v) = (p[i] - p[i - 1], p[i + 1] - p[i]);
        let (lu, lv) = (u.norm(), v.norm());
        let turn = u.cross(v).atan2(u.dot(v));
        if half_tan[i] < 1e-12 || lu == 0.0 || lv == 0.0 {
            out.push(p[i]);
            continue;
        }
        let tangent = (radius_m * half_tan[i])
            .min(share(i - 1, i))
            .min(share(i, i));
        let r = tangent / half_tan[i];
        let u = u * (1.0 / lu);
        let side = turn.signum();
        let a = p[i] - u * tangent;
        let normal = Point::new(-u.y, u.x) * side;
        let centre = a + normal * r;
        let begin = (a - centre).y.atan2((a - centre).x);
        let steps = (turn.abs() / FILLET_STEP_RAD).ceil().max(1.0);
        let step = turn.abs() / steps;
        let reach = r / (0.5 * step).cos();
        for k in 0..steps as usize {
            let angle = begin + side * (k as f64 + 0.5) * step;
            out.push(centre + Point::new(angle.cos(), angle.sin()) * reach);
        }
    }
    out.push(p[n - 1]);
    out.dedup();
    Polyline::new(out)
}
