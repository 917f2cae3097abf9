//! Planar geometry in the battlefield frame (x east, y north, metres).
//!
//! Circles use exact closed forms; polygons go through parry (`parry2d-f64`), whose
//! glam-based types stay inside this module so the rest of coplan sees only [`Point`].
//!
//! Entry points: [`Point`], [`Circle`], [`Polygon`], [`Polyline`].

mod circle;
mod depart;
mod homotopy;
mod keepout;
mod point;
mod polygon;
mod polyline;

pub use circle::Circle;
pub use depart::{depart, departure_length, fillet};
pub use homotopy::{interior_point, same_homotopy, winding_number};
pub use keepout::{KeepOut, Shape};
pub use point::{Point, num};
pub use polygon::{Polygon, PolygonError};
pub use polyline::{
    Polyline, Smoothness, corner_half_tangents, corner_share, flyable_radius,
    flyable_radius_leaving, smoothness,
};

/// Distance from `p` to the segment `a`–`b`, in metres (closed form).
pub fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    p.distance(closest_on_segment(p, a, b))
}

/// The point of segment `a`–`b` nearest to `p`.
pub fn closest_on_segment(p: Point, a: Point, b: Point) -> Point {
    let ab = b - a;
    let len2 = ab.dot(ab);
    if len2 == 0.0 {
        return a;
    }
    let t = ((p - a).dot(ab) / len2).clamp(0.0, 1.0);
    a + ab * t
}
