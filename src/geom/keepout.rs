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
#[derive(Debug, Clone, Default)]
pub struct KeepOut {
    circles: Vec<Circle>,
    polygons: Vec<Polygon>,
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
        let boxes: Vec<Aabb> = circles
            .iter()
            .map(circle_box)
            .chain(polygons.iter().map(polygon_box))
            .collect();
        let index = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        Self {
            circles,
            polygons,
            index,
        }
    }

    /// This keep-out with `extra` discs added after its own.
    pub fn with_circles(self, extra: impl IntoIterator<Item = Circle>) -> Self {
        let mut circles = self.circles;
        circles.extend(extra);
        Self::new(circles, self.polygons)
    }

    /// The critical discs, in the order they were given.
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
            Shape::Polygon(i) => self.polygons[i].segment_hits(a, b),
        }
    }

    /// `p` lies strictly inside some keep-out region.
    pub fn contains(&self, p: Point) -> bool {
        self.near_point(p).any(|s| match s {
            Shape::Circle(i) => self.circles[i].contains(p),
            Shape::Polygon(i) => self.polygons[i].contains(p),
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
            || self.polygons.iter().any(|o| o.segment_hits(a, b))
    }

    /// No segment of `path` enters any keep-out region.
    pub fn path_is_clear(&self, path: &Polyline) -> bool {
        path.segments().all(|(a, b)| !self.segment_hits(a, b))
    }

    /// Smallest clearance of `path` from the critical circles, m (+∞ when there are none).
    /// A minimum over every disc: no broad phase prunes it.
    pub fn circle_clearance(&self, path: &Polyline) -> f64 {
        self.circles
            .iter()
            .map(|c| path.clearance(c))
            .fold(f64::INFINITY, f64::min)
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

fn polygon_box(p: &Polygon) -> Aabb {
    let v = p.vertices();
    let fold = |f: fn(f64, f64) -> f64, start: f64| {
        v.iter().fold(Point::new(start, start), |m, q| {
            Point::new(f(m.x, q.x), f(m.y, q.y))
        })
    };
    padded(
        fold(f64::min, f64::INFINITY),
        fold(f64::max, f64::NEG_INFINITY),
    )
}
