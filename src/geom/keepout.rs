use super::{Circle, Point, Polygon, Polyline};

/// Everything a path must never enter: critical discs and obstacle polygons. Shared by every
/// path generator and by the final checks.
#[derive(Debug, Clone, Default)]
pub struct KeepOut {
    /// Critical areas.
    pub circles: Vec<Circle>,
    /// Obstacles.
    pub polygons: Vec<Polygon>,
}

impl KeepOut {
    /// `p` lies strictly inside some keep-out region.
    pub fn contains(&self, p: Point) -> bool {
        self.circles.iter().any(|c| c.contains(p)) || self.polygons.iter().any(|o| o.contains(p))
    }

    /// The segment `a`–`b` enters some keep-out region (exact geometry).
    pub fn segment_hits(&self, a: Point, b: Point) -> bool {
        self.circles.iter().any(|c| c.segment_hits(a, b))
            || self.polygons.iter().any(|o| o.segment_hits(a, b))
    }

    /// No segment of `path` enters any keep-out region.
    pub fn path_is_clear(&self, path: &Polyline) -> bool {
        path.segments().all(|(a, b)| !self.segment_hits(a, b))
    }

    /// Smallest clearance of `path` from the critical circles, m (+∞ when there are none).
    pub fn circle_clearance(&self, path: &Polyline) -> f64 {
        self.circles
            .iter()
            .map(|c| path.clearance(c))
            .fold(f64::INFINITY, f64::min)
    }
}
