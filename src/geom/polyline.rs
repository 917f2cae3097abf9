use super::{Circle, Point, Polygon};
use serde::{Deserialize, Serialize};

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

    /// Some segment passes strictly inside `circle`.
    pub fn hits_circle(&self, circle: &Circle) -> bool {
        self.clearance(circle) < 0.0
    }

    /// Some segment enters `polygon`.
    pub fn hits_polygon(&self, polygon: &Polygon) -> bool {
        self.segments().any(|(a, b)| polygon.segment_hits(a, b))
    }

    /// The first point where the path enters `circle` from outside, with the arc length (m)
    /// flown to reach it; `None` if it never does.
    pub fn first_entry(&self, circle: &Circle) -> Option<(Point, f64)> {
        let mut flown = 0.0;
        for (a, b) in self.segments() {
            if circle.contains(a) {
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
