use super::{Point, point_segment_distance};

/// A disc: centre and radius in metres. Used for critical and danger areas and detection
/// circles. All queries are exact closed forms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre, m.
    pub center: Point,
    /// Radius, m.
    pub radius: f64,
}

impl Circle {
    /// A circle from centre and radius (m).
    pub const fn new(center: Point, radius: f64) -> Self {
        Self { center, radius }
    }

    /// `p` lies strictly inside the disc.
    pub fn contains(&self, p: Point) -> bool {
        p.distance(self.center) < self.radius
    }

    /// `p` lies on the circle to within `rel` of its radius (of 1 m for a smaller circle):
    /// a point computed on it, up to round-off.
    pub fn on_boundary(&self, p: Point, rel: f64) -> bool {
        (p.distance(self.center) - self.radius).abs() <= rel * self.radius.max(1.0)
    }

    /// Signed clearance of segment `a`–`b` from the disc, m: distance from the centre to the
    /// segment minus the radius (negative when the segment enters the disc).
    pub fn segment_clearance(&self, a: Point, b: Point) -> f64 {
        point_segment_distance(self.center, a, b) - self.radius
    }

    /// The segment `a`–`b` passes strictly inside the disc. Touching the boundary is allowed.
    pub fn segment_hits(&self, a: Point, b: Point) -> bool {
        self.segment_clearance(a, b) < 0.0
    }

    /// Parameters `t ∈ [0, 1]` (ascending) at which the segment `a + t(b − a)` crosses the
    /// circle, from the quadratic |a + t·d − c|² = r².
    pub fn segment_crossings(&self, a: Point, b: Point) -> Vec<f64> {
        let d = b - a;
        let f = a - self.center;
        let qa = d.dot(d);
        if qa == 0.0 {
            return Vec::new();
        }
        let qb = 2.0 * f.dot(d);
        let qc = f.dot(f) - self.radius * self.radius;
        let disc = qb * qb - 4.0 * qa * qc;
        if disc < 0.0 {
            return Vec::new();
        }
        let sq = disc.sqrt();
        // Numerically stable roots (avoid cancellation in −b ± √disc).
        let q = -0.5 * (qb + qb.signum() * sq);
        let mut roots = if q == 0.0 {
            vec![0.0]
        } else {
            vec![q / qa, qc / q]
        };
        roots.retain(|t| (0.0..=1.0).contains(t));
        roots.sort_by(f64::total_cmp);
        roots.dedup();
        roots
    }
}
