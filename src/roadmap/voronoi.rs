//! The Voronoi diagram of a set of sites, clipped to a rectangle, from spade's Delaunay
//! triangulation (the dual: Voronoi vertices are circumcentres of Delaunay faces, and each
//! Delaunay edge between two inner faces gives the Voronoi edge between their circumcentres).
//!
//! Four far-away bounding sites make every relevant Voronoi edge finite and handle fewer than
//! three sites, collinear and duplicate sites: the triangulation is never degenerate.

use crate::geom::Point;
use crate::scenario::Area;
use spade::{DelaunayTriangulation, Point2, Triangulation};

/// A Voronoi edge clipped to the area: its endpoints and the two sites it separates.
#[derive(Debug, Clone, PartialEq)]
pub struct VoronoiEdge {
    /// Endpoints, m (inside or on the border of the area).
    pub ends: [Point; 2],
    /// Whether each end is a true Voronoi vertex (`true`) or a cut at the area border.
    pub is_vertex: [bool; 2],
    /// Indices (into the site list) of the two sites, or `None` for a bounding site.
    pub sites: [Option<usize>; 2],
}

/// Vertices (circumcentres inside the area, with their three sites) and clipped edges.
#[derive(Debug, Clone, Default)]
pub struct VoronoiDiagram {
    /// Voronoi vertices inside the area and the three sites equidistant from each (always
    /// real sites).
    pub vertices: Vec<(Point, [Option<usize>; 3])>,
    /// Clipped edges.
    pub edges: Vec<VoronoiEdge>,
}

/// The Voronoi diagram of `sites` clipped to `area`. Non-finite sites are ignored (validation
/// rejects them before this is reached); duplicate sites count once.
pub fn voronoi_diagram(sites: &[Point], area: &Area) -> VoronoiDiagram {
    let mut t: DelaunayTriangulation<Point2<f64>> = DelaunayTriangulation::new();
    let mut site_of = Vec::new(); // spade vertex index → site index (None: bounding site)
    let span = area.width().max(area.height());
    let centre = (area.min_m + area.max_m) * 0.5;
    let far = 10.0 * span;
    for (dx, dy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        insert(
            &mut t,
            &mut site_of,
            centre + Point::new(dx * far, dy * far),
            None,
        );
    }
    for (i, s) in sites.iter().enumerate() {
        insert(&mut t, &mut site_of, *s, Some(i));
    }
    let mut diagram = VoronoiDiagram::default();
    for face in t.inner_faces() {
        let c = face.circumcenter();
        let p = Point::new(c.x, c.y);
        let [a, b, d] = face.vertices().map(|v| site_of[v.fix().index()]);
        // Only vertices of the sites' own diagram (with no sites, the bounding sites meet at
        // the centre).
        if area.contains(p) && a.is_some() && b.is_some() && d.is_some() {
            diagram.vertices.push((p, [a, b, d]));
        }
    }
    for edge in t.undirected_edges() {
        let d = edge.as_directed();
        let (Some(f1), Some(f2)) = (d.face().as_inner(), d.rev().face().as_inner()) else {
            continue; // a hull edge of the bounding sites: its ray lies far outside the area
        };
        let (c1, c2) = (f1.circumcenter(), f2.circumcenter());
        let (p1, p2) = (Point::new(c1.x, c1.y), Point::new(c2.x, c2.y));
        if let Some((q1, q2)) = clip_segment(p1, p2, area) {
            if q1.distance(q2) > 1e-9 * span {
                let sites = [
                    site_of[d.from().fix().index()],
                    site_of[d.to().fix().index()],
                ];
                diagram.edges.push(VoronoiEdge {
                    ends: [q1, q2],
                    is_vertex: [q1 == p1, q2 == p2],
                    sites,
                });
            }
        }
    }
    diagram
}

fn insert(
    t: &mut DelaunayTriangulation<Point2<f64>>,
    site_of: &mut Vec<Option<usize>>,
    p: Point,
    site: Option<usize>,
) {
    if let Ok(handle) = t.insert(Point2::new(p.x, p.y)) {
        let i = handle.index();
        if i == site_of.len() {
            site_of.push(site);
        } // else a duplicate: the earlier site keeps the vertex
    }
}

/// Liang–Barsky: the part of segment `a`–`b` inside `area`, if any.
fn clip_segment(a: Point, b: Point, area: &Area) -> Option<(Point, Point)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let checks = [
        (-d.x, a.x - area.min_m.x),
        (d.x, area.max_m.x - a.x),
        (-d.y, a.y - area.min_m.y),
        (d.y, area.max_m.y - a.y),
    ];
    for (p, q) in checks {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    // Cut ends are clamped onto the border: the parametric point can miss it by an ulp.
    let onto = |p: Point| {
        Point::new(
            p.x.clamp(area.min_m.x, area.max_m.x),
            p.y.clamp(area.min_m.y, area.max_m.y),
        )
    };
    (t0 <= t1).then(|| {
        let pa = if t0 > 0.0 { onto(a + d * t0) } else { a };
        let pb = if t1 < 1.0 { onto(a + d * t1) } else { b };
        (pa, pb)
    })
}
