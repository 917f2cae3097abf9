//! Which side of every keep-out shape a path passes: two paths with the same ends are in one
//! homotopy class of the plane punctured at the shapes when the closed loop of one and the
//! other reversed winds around no shape (winding number 0 about a point inside each).

use super::{KeepOut, Point, Polygon, Polyline};

/// Winding number of the closed loop through `points` (last joined to first) about `p`, by
/// counting the loop's signed crossings of the ray from `p` towards +x (Sunday's crossing
/// rule: an edge going up with `p` on its left counts +1, one going down with `p` on its
/// right −1, each edge half-open in y so a vertex on the ray counts once). Only comparisons
/// and the sign of one cross product per crossing edge: no trigonometry, and exact whenever
/// that sign is (the sum of atan2 angles it replaces cost ~4 % of a fleet plan's CPU). `p`
/// must not lie on the loop.
pub fn winding_number(points: &[Point], p: Point) -> i64 {
    let n = points.len();
    let mut winding = 0;
    for k in 0..n {
        let (a, b) = (points[k], points[(k + 1) % n]);
        let side = (b - a).cross(p - a);
        if a.y <= p.y {
            if b.y > p.y && side > 0.0 {
                winding += 1;
            }
        } else if b.y <= p.y && side < 0.0 {
            winding -= 1;
        }
    }
    winding
}

/// A point strictly inside `polygon`: the centroid of its vertices when inside, else the
/// centroid of the first triangle of the fan from vertex 0 that is (an ear's always is, so
/// one exists for a simple polygon unless every fan triangle's centroid falls outside, when
/// the grid of its bounding box is searched); `None` only for a degenerate polygon.
pub fn interior_point(polygon: &Polygon) -> Option<Point> {
    let v = polygon.vertices();
    let n = v.len() as f64;
    let mean = v.iter().fold(Point::new(0.0, 0.0), |s, &p| s + p) * (1.0 / n);
    let fan = (1..v.len().saturating_sub(1)).map(|i| (v[0] + v[i] + v[i + 1]) * (1.0 / 3.0));
    let (lo, hi) = v.iter().fold((v[0], v[0]), |(lo, hi), p| {
        (
            Point::new(lo.x.min(p.x), lo.y.min(p.y)),
            Point::new(hi.x.max(p.x), hi.y.max(p.y)),
        )
    });
    let grid = (0..32 * 32).map(|k| {
        let (i, j) = ((k % 32) as f64 + 0.5, (k / 32) as f64 + 0.5);
        Point::new(
            lo.x + (hi.x - lo.x) * i / 32.0,
            lo.y + (hi.y - lo.y) * j / 32.0,
        )
    });
    std::iter::once(mean)
        .chain(fan)
        .chain(grid)
        .find(|&p| polygon.contains(p) && polygon.boundary_distance(p) > 0.0)
}

/// `a` and `b` (same ends, both clear of `keep_out`) pass every disc and polygon of
/// `keep_out` on the same side: the loop `a` then `b` reversed winds around none of them.
pub fn same_homotopy(a: &Polyline, b: &Polyline, keep_out: &KeepOut) -> bool {
    let mut loop_points = a.points.clone();
    loop_points.extend(b.points.iter().rev().skip(1));
    let inside = keep_out
        .circles()
        .iter()
        .map(|c| Some(c.center))
        .chain(keep_out.polygons().iter().map(interior_point));
    inside
        .flatten()
        .all(|p| winding_number(&loop_points, p) == 0)
}
