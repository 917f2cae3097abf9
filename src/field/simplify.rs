//! Douglas–Peucker simplification that never cuts into a keep-out region.
//!
//! Written by hand: the simplifiers in the `geo` ecosystem know nothing of our keep-out set,
//! and a shortcut across a critical disc's edge is exactly what must not happen.

use crate::geom::{KeepOut, Polyline, point_segment_distance};

/// Removes vertices while every dropped point stays within `tol_m` of the result and no new
/// segment enters `keep_out`. Endpoints are kept.
pub fn simplify(path: &Polyline, tol_m: f64, keep_out: &KeepOut) -> Polyline {
    let pts = &path.points;
    if pts.len() <= 2 {
        return path.clone();
    }
    let mut keep = vec![false; pts.len()];
    keep[0] = true;
    keep[pts.len() - 1] = true;
    let mut stack = vec![(0, pts.len() - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (far, dist) = (a + 1..b)
            .map(|k| (k, point_segment_distance(pts[k], pts[a], pts[b])))
            .fold((a + 1, -1.0), |m, x| if x.1 > m.1 { x } else { m });
        if dist > tol_m || keep_out.segment_hits(pts[a], pts[b]) {
            keep[far] = true;
            stack.push((a, far));
            stack.push((far, b));
        }
    }
    Polyline::new(
        pts.iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(p, _)| *p)
            .collect(),
    )
}
