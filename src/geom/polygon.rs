use super::Point;
use parry2d_f64::math::Vector;
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::Polyline as ParryPolyline;
use parry2d_f64::utils::{point_in_poly2d, segments_intersection2d};

/// Tolerance (m) for parry's segment intersection; far below any meaningful distance here.
const EPS_M: f64 = 1e-9;

/// A simple (non-self-intersecting) polygon, m. Built only through [`Polygon::new`], which
/// rejects degenerate and self-intersecting rings, so every query can trust its input.
#[derive(Debug, Clone)]
pub struct Polygon {
    vertices: Vec<Point>,
    ring: Vec<Vector>,
    boundary: ParryPolyline,
}

/// Why a vertex list is not a simple polygon.
#[derive(Debug, Clone, PartialEq)]
pub enum PolygonError {
    /// Fewer than three vertices.
    TooFewVertices(usize),
    /// A coordinate is NaN or infinite.
    NonFinite,
    /// Zero enclosed area (all vertices collinear or repeated).
    ZeroArea,
    /// Edges `i` and `j` cross or touch, although they are not neighbours.
    SelfIntersecting(usize, usize),
}

impl std::fmt::Display for PolygonError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooFewVertices(n) => write!(f, "has {n} vertices; a polygon needs at least 3"),
            Self::NonFinite => write!(f, "has a non-finite coordinate"),
            Self::ZeroArea => write!(f, "encloses zero area"),
            Self::SelfIntersecting(i, j) => write!(
                f,
                "is self-intersecting: edge {i} (vertices {i}–{}) meets edge {j}",
                i + 1
            ),
        }
    }
}

impl Polygon {
    /// A simple polygon from its vertices (either orientation; the ring closes itself).
    pub fn new(vertices: Vec<Point>) -> Result<Self, PolygonError> {
        if vertices.len() < 3 {
            return Err(PolygonError::TooFewVertices(vertices.len()));
        }
        if !vertices.iter().all(|p| p.is_finite()) {
            return Err(PolygonError::NonFinite);
        }
        let ring: Vec<Vector> = vertices.iter().map(|p| Vector::new(p.x, p.y)).collect();
        if let Some((i, j)) = first_self_intersection(&ring) {
            return Err(PolygonError::SelfIntersecting(i, j));
        }
        if signed_area(&vertices) == 0.0 {
            return Err(PolygonError::ZeroArea);
        }
        let n = ring.len() as u32;
        let indices = (0..n).map(|i| [i, (i + 1) % n]).collect();
        let boundary = ParryPolyline::new(ring.clone(), Some(indices));
        Ok(Self {
            vertices,
            ring,
            boundary,
        })
    }

    /// The vertices as given.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// Enclosed area, m² (positive).
    pub fn area(&self) -> f64 {
        signed_area(&self.vertices).abs()
    }

    /// `p` lies strictly inside (parry's winding test).
    pub fn contains(&self, p: Point) -> bool {
        point_in_poly2d(Vector::new(p.x, p.y), &self.ring)
    }

    /// Distance from `p` to the polygon's boundary, m.
    pub fn boundary_distance(&self, p: Point) -> f64 {
        self.boundary
            .distance_to_local_point(Vector::new(p.x, p.y), false)
    }

    /// Distance from the segment `a`–`b` to the polygon, m: 0 when it enters, else the
    /// smallest distance between it and an edge (closed form: for two disjoint segments the
    /// nearest pair has an endpoint of one of them).
    pub fn segment_distance(&self, a: Point, b: Point) -> f64 {
        if self.segment_hits(a, b) {
            return 0.0;
        }
        let point = |v: Vector| Point::new(v.x, v.y);
        self.edges()
            .map(|(c, d)| {
                let (c, d) = (point(c), point(d));
                [
                    super::point_segment_distance(a, c, d),
                    super::point_segment_distance(b, c, d),
                    super::point_segment_distance(c, a, b),
                    super::point_segment_distance(d, a, b),
                ]
                .into_iter()
                .fold(f64::INFINITY, f64::min)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The segment `a`–`b` enters the polygon: an endpoint inside, or a crossing of an edge.
    pub fn segment_hits(&self, a: Point, b: Point) -> bool {
        if self.contains(a) || self.contains(b) {
            return true;
        }
        if a.distance(b) <= EPS_M {
            // A point outside enters nothing (parry's segment test reports a degenerate
            // segment far from every edge as crossing it: a vehicle waiting at its start
            // "crossed" an obstacle 6 km away).
            return false;
        }
        let (va, vb) = (Vector::new(a.x, a.y), Vector::new(b.x, b.y));
        self.edges()
            .any(|(c, d)| segments_intersection2d(va, vb, c, d, EPS_M).is_some())
    }

    fn edges(&self) -> impl Iterator<Item = (Vector, Vector)> + '_ {
        let n = self.ring.len();
        (0..n).map(move |i| (self.ring[i], self.ring[(i + 1) % n]))
    }
}

/// Shoelace formula, m² (positive for counter-clockwise rings).
fn signed_area(v: &[Point]) -> f64 {
    let n = v.len();
    0.5 * (0..n).map(|i| v[i].cross(v[(i + 1) % n])).sum::<f64>()
}

/// The first pair of non-adjacent edges that meet, or adjacent edges that fold back onto each
/// other. O(n²): obstacle polygons have tens of vertices, and this runs once per scenario.
fn first_self_intersection(ring: &[Vector]) -> Option<(usize, usize)> {
    let n = ring.len();
    let edge = |i: usize| (ring[i], ring[(i + 1) % n]);
    for i in 0..n {
        for j in (i + 1)..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            let ((a, b), (c, d)) = (edge(i), edge(j));
            let hit = segments_intersection2d(a, b, c, d, EPS_M);
            let bad = match hit {
                None => false,
                // Neighbours share one vertex; any more contact means they overlap.
                Some(parry2d_f64::utils::SegmentsIntersection::Point { .. }) => !adjacent,
                Some(_) => true,
            };
            if bad {
                return Some((i, j));
            }
        }
    }
    None
}
