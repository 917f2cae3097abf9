use super::{Circle, Point, Polygon};
use serde::{Deserialize, Serialize};

/// Vertices closer than this are one vertex, m: a round-off segment of 1e-12 m has no
/// direction, and a corner measured against it is meaningless.
const SAME_POINT_M: f64 = 1e-6;

/// An open path of straight segments, m. Serialised as `[[x, y], ...]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Polyline {
    /// The vertices in flight order.
    pub points: Vec<Point>,
}

impl Polyline {
    /// A polyline through `points`.
    pub fn new(points: Vec<Point>) -> Self {
        Self { points }
    }

    /// Consecutive vertex pairs.
    pub fn segments(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        self.points.windows(2).map(|w| (w[0], w[1]))
    }

    /// Total length, m.
    pub fn length(&self) -> f64 {
        self.segments().map(|(a, b)| a.distance(b)).sum()
    }

    /// Smallest signed clearance from `circle` over all segments, m (negative: it enters).
    /// `+∞` for a path with fewer than two points.
    pub fn clearance(&self, circle: &Circle) -> f64 {
        self.segments()
            .map(|(a, b)| circle.segment_clearance(a, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// Distance from `p` to the nearest point of the path, m (+∞ without a segment).
    pub fn distance_to(&self, p: Point) -> f64 {
        self.segments()
            .map(|(a, b)| super::point_segment_distance(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// Some segment passes strictly inside `circle`.
    pub fn hits_circle(&self, circle: &Circle) -> bool {
        self.clearance(circle) < 0.0
    }

    /// Some segment enters `polygon`.
    pub fn hits_polygon(&self, polygon: &Polygon) -> bool {
        self.segments().any(|(a, b)| polygon.segment_hits(a, b))
    }

    /// The point at arc length `s_m` from the start (clamped to the ends).
    pub fn point_at(&self, s_m: f64) -> Point {
        let mut flown = 0.0;
        for (a, b) in self.segments() {
            let len = a.distance(b);
            if flown + len >= s_m && len > 0.0 {
                let t = (s_m - flown) / len;
                // Vertices exactly, not re-interpolated.
                return if t <= 0.0 {
                    a
                } else if t >= 1.0 {
                    b
                } else {
                    a + (b - a) * t
                };
            }
            flown += len;
        }
        self.points.last().copied().unwrap_or_default()
    }

    /// The part between arc lengths `from_m` and `to_m` (clamped), with its end points
    /// interpolated and every vertex in between kept.
    pub fn slice(&self, from_m: f64, to_m: f64) -> Polyline {
        let total = self.length();
        let from_m = from_m.clamp(0.0, total);
        let to_m = to_m.min(total).max(from_m);
        let mut pts = vec![self.point_at(from_m)];
        let mut acc = 0.0;
        for (a, b) in self.segments() {
            acc += a.distance(b);
            if acc > from_m && acc < to_m {
                pts.push(b);
            }
        }
        // The last vertex exactly when the slice runs to the end (not re-interpolated).
        let end = if to_m >= total {
            self.points.last().copied().unwrap_or_default()
        } else {
            self.point_at(to_m)
        };
        pts.push(end);
        Polyline::new(distinct(pts))
    }

    /// The path split where it first enters `circle`: the section up to the crossing and the
    /// rest from it, both holding the crossing point exactly. No crossing: the whole path and
    /// its last point.
    pub fn split_at_entry(&self, circle: &Circle) -> (Polyline, Polyline) {
        let Some((entry, flown)) = self.first_entry(circle) else {
            return (
                self.clone(),
                Polyline::new(self.points.last().copied().into_iter().collect()),
            );
        };
        let (mut head, mut tail) = (self.slice(0.0, flown), self.slice(flown, f64::INFINITY));
        // The crossing itself, exactly, at the seam.
        if let Some(last) = head.points.last_mut() {
            *last = entry;
        }
        if let Some(first) = tail.points.first_mut() {
            *first = entry;
        }
        (head, tail)
    }

    /// The first point where the path enters `circle` from outside, with the arc length (m)
    /// flown to reach it; `None` if it never does.
    pub fn first_entry(&self, circle: &Circle) -> Option<(Point, f64)> {
        // A vertex on the circle to round-off (an entry point computed on it) whose next
        // segment goes inside is an entry, though the quadratic's roots can both fall an ulp
        // outside [0, 1] there [teams-3687: the entry missed, the whole path timed as the
        // section to it, the vehicle due 26 s after it would arrive].
        let mut flown = 0.0;
        for (a, b) in self.segments() {
            if circle.contains(a)
                || (circle.on_boundary(a, 1e-9) && circle.contains(a + (b - a) * 0.5))
            {
                return Some((a, flown));
            }
            if let Some(&t) = circle.segment_crossings(a, b).first() {
                return Some((a + (b - a) * t, flown + a.distance(b) * t));
            }
            flown += a.distance(b);
        }
        None
    }
}

/// The largest turn radius (m) with which `path` can be flown by rounding each corner with a
/// circular fillet: a corner turning by α needs R·tan(α/2) of both adjacent segments, and
/// each segment must hold the demands of its two ends. +∞ for a straight path.
pub fn flyable_radius(path: &Polyline) -> f64 {
    flyable_radius_leaving(path, None)
}

/// [`flyable_radius`] of a vehicle that starts along `heading` (a unit vector; `None`: any):
/// the turn from the heading onto the first segment is one more corner, at the start, that
/// only the first segment can hold.
pub fn flyable_radius_leaving(path: &Polyline, heading: Option<Point>) -> f64 {
    let p = &distinct(path.points.clone());
    if p.len() < 2 {
        return f64::INFINITY;
    }
    let half_tan = corner_half_tangents_leaving(p, heading);
    (0..p.len() - 1)
        .map(|j| {
            let demand = half_tan[j] + half_tan[j + 1];
            if demand <= 1e-12 {
                f64::INFINITY
            } else {
                p[j].distance(p[j + 1]) / demand
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// How smooth a path is (paper §IV.C-2), from its geometry alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smoothness {
    /// Σ of the absolute turn at every vertex, degrees.
    pub total_turning_deg: f64,
    /// The largest discrete curvature: the turn at a vertex over the mean length of its two
    /// segments, 1/km (0 for a straight path). For a densely sampled smooth curve this is its
    /// curvature; a sharp corner between long legs shows as a large value.
    pub max_curvature_per_km: f64,
    /// [`flyable_radius`], m (+∞ for a straight path).
    pub flyable_radius_m: f64,
}

/// The [`Smoothness`] of `path`.
pub fn smoothness(path: &Polyline) -> Smoothness {
    let p = distinct(path.points.clone());
    let (mut total, mut max_curvature) = (0.0_f64, 0.0_f64);
    for w in p.windows(3) {
        let (u, v) = (w[1] - w[0], w[2] - w[1]);
        let turn = u.cross(v).atan2(u.dot(v)).abs();
        total += turn;
        let mean_m = 0.5 * (u.norm() + v.norm());
        max_curvature = max_curvature.max(turn / mean_m * 1000.0);
    }
    Smoothness {
        total_turning_deg: total.to_degrees(),
        max_curvature_per_km: max_curvature,
        flyable_radius_m: flyable_radius(path),
    }
}

/// `points` without a vertex within [`SAME_POINT_M`] of the one kept before it.
fn distinct(mut points: Vec<Point>) -> Vec<Point> {
    points.dedup_by(|later, kept| kept.distance(*later) <= SAME_POINT_M);
    points
}

/// tan(α/2) at every vertex of `p`, α the turn there (0 at the two ends): a fillet of radius
/// R at a vertex uses R·tan(α/2) of each neighbouring segment.
pub fn corner_half_tangents(p: &[Point]) -> Vec<f64> {
    corner_half_tangents_leaving(p, None)
}

/// [`corner_half_tangents`] of a path flown from `heading` (a unit vector): the first vertex
/// is then a corner too, the turn from the heading onto the first segment.
pub fn corner_half_tangents_leaving(p: &[Point], heading: Option<Point>) -> Vec<f64> {
    let n = p.len();
    let half_tan = |u: Point, v: Point| (0.5 * u.cross(v).atan2(u.dot(v)).abs()).tan();
    (0..n)
        .map(|i| match (i, heading) {
            (0, Some(h)) if n > 1 => half_tan(h, p[1] - p[0]),
            _ if i == 0 || i + 1 >= n => 0.0,
            _ => half_tan(p[i] - p[i - 1], p[i + 1] - p[i]),
        })
        .collect()
}

/// The part of segment `j`–`j + 1` of `p` that the corner at vertex `at` (`j` or `j + 1`)
/// may use for its fillet: the segment shared between its two corners in proportion to their
/// demands `half_tan` (from [`corner_half_tangents`]), as [`flyable_radius`] shares it.
pub fn corner_share(p: &[Point], half_tan: &[f64], j: usize, at: usize) -> f64 {
    let total = half_tan[j] + half_tan[j + 1];
    let len = p[j].distance(p[j + 1]);
    if total > 0.0 {
        len * half_tan[at] / total
    } else {
        len
    }
}
