use super::{Circle, Point, Polygon, Polyline};
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Vector;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhNode};
use parry2d_f64::query::Ray;

/// Padding of every shape's bounding box, m: the broad phase must never drop a shape that
/// the exact narrow phase would report, whatever the round-off of the box–segment test.
const BOX_PAD_M: f64 = 1e-3;

/// Everything a path must never enter: critical discs and obstacle polygons. Shared by every
/// path generator and by the final checks.
///
/// Queries run in two phases: parry's bounding-volume hierarchy over every disc and polygon
/// finds the shapes whose (padded) bounding boxes a segment or point meets, and the exact
/// closed forms ([`Circle`]) and parry's polygon tests ([`Polygon`]) decide on those alone.
/// The answer is the linear scan's ([`KeepOut::scan_segment_hits`]), in O(log n) per query.
///
/// A keep-out may carry a clearance margin ([`KeepOut::with_margin`]): every disc is grown by
/// it and a polygon keeps out every point closer than it, so a path clear of the keep-out
/// keeps at least the margin from every shape (exact distances, no offset polygons).
#[derive(Debug, Clone, Default)]
pub struct KeepOut {
    /// The discs, grown by the margin.
    circles: Vec<Circle>,
    polygons: Vec<Polygon>,
    /// Clearance every path keeps from the shapes, m (0: none).
    margin_m: f64,
    /// Leaf `i` is circle `i` for `i < circles.len()`, else polygon `i − circles.len()`.
    index: Bvh,
}

/// One keep-out shape, by its index in [`KeepOut::circles`] or [`KeepOut::polygons`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Shape {
    /// A critical disc.
    Circle(usize),
    /// An obstacle polygon.
    Polygon(usize),
}

impl KeepOut {
    /// The keep-out of `circles` and `polygons`, indexed for queries.
    pub fn new(circles: Vec<Circle>, polygons: Vec<Polygon>) -> Self {
        Self::with_margin(circles, polygons, 0.0)
    }

    /// The keep-out of `circles` and `polygons` and every point within `margin_m` of them.
    pub fn with_margin(circles: Vec<Circle>, polygons: Vec<Polygon>, margin_m: f64) -> Self {
        let circles = circles.into_iter().map(|c| grown(c, margin_m)).collect();
        Self::indexed(circles, polygons, margin_m)
    }

    fn indexed(circles: Vec<Circle>, polygons: Vec<Polygon>, margin_m: f64) -> Self {
        let boxes: Vec<Aabb> = circles
            .iter()
            .map(circle_box)
            .chain(polygons.iter().map(|p| polygon_box(p, margin_m)))
            .collect();
        let index = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        Self {
            circles,
            polygons,
            margin_m,
            index,
        }
    }

    /// This keep-out with `extra` discs added after its own (grown by the same margin).
    pub fn with_circles(self, extra: impl IntoIterator<Item = Circle>) -> Self {
        let mut circles = self.circles;
        circles.extend(extra.into_iter().map(|c| grown(c, self.margin_m)));
        Self::indexed(circles, self.polygons, self.margin_m)
    }

    /// The clearance margin, m.
    pub fn margin_m(&self) -> f64 {
        self.margin_m
    }

    /// The critical discs grown by the margin, in the order they were given.
    pub fn circles(&self) -> &[Circle] {
        &self.circles
    }

    /// The obstacle polygons, in the order they were given.
    pub fn polygons(&self) -> &[Polygon] {
        &self.polygons
    }

    fn shape(&self, leaf: u32) -> Shape {
        let i = leaf as usize;
        match i.checked_sub(self.circles.len()) {
            None => Shape::Circle(i),
            Some(p) => Shape::Polygon(p),
        }
    }

    /// The shapes whose padded bounding box the segment `a`–`b` meets (broad phase, in the
    /// hierarchy's order).
    pub fn near_segment(&self, a: Point, b: Point) -> impl Iterator<Item = Shape> + '_ {
        let ray = Ray::new(vector(a), vector(b - a));
        self.index
            .leaves(move |node: &BvhNode| node.cast_ray(&ray, 1.0) <= 1.0)
            .map(|leaf| self.shape(leaf))
    }

    /// The shapes whose padded bounding box contains `p` (broad phase).
    fn near_point(&self, p: Point) -> impl Iterator<Item = Shape> + '_ {
        self.near_segment(p, p)
    }

    fn shape_hits(&self, shape: Shape, a: Point, b: Point) -> bool {
        match shape {
            Shape::Circle(i) => self.circles[i].segment_hits(a, b),
            Shape::Polygon(i) => self.polygon_hits(&self.polygons[i], a, b),
        }
    }

    fn polygon_hits(&self, polygon: &Polygon, a: Point, b: Point) -> bool {
        polygon.segment_hits(a, b)
            || (self.margin_m > 0.0 && polygon.segment_distance(a, b) < self.margin_m)
    }

    /// `p` lies strictly inside some keep-out region (or nearer than the margin).
    pub fn contains(&self, p: Point) -> bool {
        self.near_point(p).any(|s| match s {
            Shape::Circle(i) => self.circles[i].contains(p),
            Shape::Polygon(i) => {
                let o = &self.polygons[i];
                o.contains(p) || (self.margin_m > 0.0 && o.boundary_distance(p) < self.margin_m)
            }
        })
    }

    /// The segment `a`–`b` enters some keep-out region (exact geometry).
    pub fn segment_hits(&self, a: Point, b: Point) -> bool {
        self.near_segment(a, b).any(|s| self.shape_hits(s, a, b))
    }

    /// The first shape (discs before polygons, each in order) that the segment `a`–`b`
    /// enters, if any.
    pub fn first_hit(&self, a: Point, b: Point) -> Option<Shape> {
        self.near_segment(a, b)
            .filter(|&s| self.shape_hits(s, a, b))
            .min()
    }

    /// The linear scan over every shape that [`KeepOut::segment_hits`] replaces: the
    /// reference for its tests and its benchmark.
    pub fn scan_segment_hits(&self, a: Point, b: Point) -> bool {
        self.circles.iter().any(|c| c.segment_hits(a, b))
            || self.polygons.iter().any(|o| self.polygon_hits(o, a, b))
    }

    /// No segment of `path` enters any keep-out region.
    pub fn path_is_clear(&self, path: &Polyline) -> bool {
        path.segments().all(|(a, b)| !self.segment_hits(a, b))
    }

    /// Smallest clearance of `path` from the (grown) critical circles, m (+∞ when there are
    /// none). A minimum over every disc: no broad phase prunes it.
    pub fn circle_clearance(&self, path: &Polyline) -> f64 {
        self.circles
            .iter()
            .map(|c| path.clearance(c))
            .fold(f64::INFINITY, f64::min)
    }

    /// Smallest distance of `path` from the shapes themselves (the margin not counted), m:
    /// negative inside a disc, 0 when it enters a polygon, +∞ with no shapes. A minimum over
    /// every shape.
    pub fn clearance(&self, path: &Polyline) -> f64 {
        let single = (path.points.len() == 1).then(|| (path.points[0], path.points[0]));
        let from_polygons = path
            .segments()
            .chain(single)
            .flat_map(|(a, b)| self.polygons.iter().map(move |o| o.segment_distance(a, b)))
            .fold(f64::INFINITY, f64::min);
        (self.circle_clearance(path) + self.margin_m).min(from_polygons)
    }
}

fn vector(p: Point) -> Vector {
    Vector::new(p.x, p.y)
}

fn padded(min: Point, max: Point) -> Aabb {
    let pad = Point::new(BOX_PAD_M, BOX_PAD_M);
    Aabb::new(vector(min - pad), vector(max + pad))
}

fn circle_box(c: &Circle) -> Aabb {
    let r = Point::new(c.radius, c.radius);
    padded(c.center - r, c.center + r)
}

fn grown(c: Circle, margin_m: f64) -> Circle {
    Circle::new(c.center, c.radius + margin_m)
}

fn polygon_box(p: &Polygon, margin_m: f64) -> Aabb {
    let v = p.vertices();
    let m = Point::new(margin_m, margin_m);
    let fold = |f: fn(f64, f64) -> f64, start: f64| {
        v.iter().fold(Point::new(start, start), |m, q| {
            Point::new(f(m.x, q.x), f(m.y, q.y))
        })
    };
    padded(
        fold(f64::min, f64::INFINITY) - m,
        fold(f64::max, f64::NEG_INFINITY) + m,
    )
}
