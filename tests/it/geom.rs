//! Geometry cross-checked against independent closed forms and dense sampling.

use coplan::geom::{
    Circle, KeepOut, Point, Polygon, Polyline, Shape, point_segment_distance, smoothness,
    winding_number,
};
use proptest::prelude::*;

fn pt() -> impl Strategy<Value = Point> {
    (-1000.0..1000.0f64, -1000.0..1000.0f64).prop_map(|(x, y)| Point::new(x, y))
}

/// Independent segment–segment test by orientation signs (proper crossings and touching).
fn segments_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    (d1 * d2 <= 0.0) && (d3 * d4 <= 0.0)
}

/// Independent even–odd ray cast.
fn ray_cast_contains(poly: &[Point], p: Point) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// A random star-shaped (hence simple) polygon around `c`.
fn star_polygon() -> impl Strategy<Value = Vec<Point>> {
    (pt(), prop::collection::vec(50.0..400.0f64, 3..12)).prop_map(|(c, radii)| {
        let n = radii.len();
        radii
            .iter()
            .enumerate()
            .map(|(i, r)| c + Point::from_angle(std::f64::consts::TAU * i as f64 / n as f64) * *r)
            .collect()
    })
}

/// A keep-out of up to 60 discs and 6 polygons, with the segments to ask it about: random
/// ones, axis-parallel ones, points, and tangents and chords ending on a disc's boundary (the
/// cases where a broad phase's box test and the exact test are closest).
fn keep_out_and_queries() -> impl Strategy<Value = (KeepOut, Vec<(Point, Point)>)> {
    let discs = prop::collection::vec((pt(), 1.0..150.0f64), 0..60);
    let polygons = prop::collection::vec(star_polygon(), 0..6);
    let queries = prop::collection::vec((pt(), pt(), 0..5u8, 0.0..std::f64::consts::TAU), 1..40);
    (discs, polygons, queries).prop_map(|(discs, polygons, queries)| {
        let circles: Vec<Circle> = discs.iter().map(|&(c, r)| Circle::new(c, r)).collect();
        let segments = queries
            .into_iter()
            .enumerate()
            .map(|(i, (a, b, kind, angle))| {
                let on = circles.get(i % circles.len().max(1)).copied();
                match (kind, on) {
                    (1, _) => (a, Point::new(b.x, a.y)),
                    (2, _) => (a, a),
                    (3, Some(c)) => {
                        // A tangent at a boundary point, both ways from it.
                        let touch = c.center + Point::from_angle(angle) * c.radius;
                        let along = Point::from_angle(angle + std::f64::consts::FRAC_PI_2);
                        (touch - along * 300.0, touch + along * 300.0)
                    }
                    (4, Some(c)) => (a, c.center + Point::from_angle(angle) * c.radius),
                    _ => (a, b),
                }
            })
            .collect();
        let polygons = polygons
            .into_iter()
            .map(|p| Polygon::new(p).unwrap())
            .collect();
        (KeepOut::new(circles, polygons), segments)
    })
}

/// Independent winding number: the signed angles the loop's edges subtend at `p`, summed.
fn angle_sum_winding(points: &[Point], p: Point) -> i64 {
    let n = points.len();
    let total: f64 = (0..n)
        .map(|k| {
            let (a, b) = (points[k] - p, points[(k + 1) % n] - p);
            a.cross(b).atan2(a.dot(b))
        })
        .sum();
    (total / std::f64::consts::TAU).round() as i64
}

/// A closed loop on a coarse integer lattice (so vertices and edges often lie exactly on
/// the horizontal through the query point), possibly self-crossing and winding several times.
fn lattice_loop() -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec((-6i32..=6, -6i32..=6), 3..24).prop_map(|v| {
        v.into_iter()
            .map(|(x, y)| Point::new(x.into(), y.into()))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn winding_number_matches_the_angle_sum(points in lattice_loop(), qx in -7i32..=7, qy in -7i32..=7, half in any::<bool>()) {
        // Off the lattice in x by half a unit when `half` (never on a vertex then), and the
        // query skipped when it lies on the loop, where neither definition applies.
        let p = Point::new(f64::from(qx) + if half { 0.5 } else { 0.0 }, f64::from(qy));
        let n = points.len();
        let on_loop = (0..n).any(|k| point_segment_distance(p, points[k], points[(k + 1) % n]) < 1e-9);
        prop_assume!(!on_loop);
        prop_assert_eq!(winding_number(&points, p), angle_sum_winding(&points, p));
    }

    #[test]
    fn keep_out_broad_phase_answers_as_the_linear_scan((keep_out, segments) in keep_out_and_queries()) {
        for (a, b) in segments {
            prop_assert_eq!(keep_out.segment_hits(a, b), keep_out.scan_segment_hits(a, b));
            let first = keep_out
                .circles()
                .iter()
                .position(|c| c.segment_hits(a, b))
                .map(Shape::Circle)
                .or_else(|| {
                    keep_out.polygons().iter().position(|o| o.segment_hits(a, b)).map(Shape::Polygon)
                });
            prop_assert_eq!(keep_out.first_hit(a, b), first);
            let inside = keep_out.circles().iter().any(|c| c.contains(a))
                || keep_out.polygons().iter().any(|o| o.contains(a));
            prop_assert_eq!(keep_out.contains(a), inside);
        }
    }

    #[test]
    fn polygon_containment_matches_ray_cast(poly in star_polygon(), p in pt()) {
        let polygon = Polygon::new(poly.clone()).unwrap();
        prop_assert_eq!(polygon.contains(p), ray_cast_contains(&poly, p));
    }

    #[test]
    fn segment_polygon_matches_closed_form(poly in star_polygon(), a in pt(), b in pt()) {
        let polygon = Polygon::new(poly.clone()).unwrap();
        let n = poly.len();
        let expected = ray_cast_contains(&poly, a) || ray_cast_contains(&poly, b)
            || (0..n).any(|i| segments_cross(a, b, poly[i], poly[(i + 1) % n]));
        prop_assert_eq!(polygon.segment_hits(a, b), expected);
    }

    #[test]
    fn segment_polygon_distance_matches_sampling(poly in star_polygon(), a in pt(), b in pt(), margin in 0.0..300.0f64) {
        // The closed form (nearest pair at an endpoint) against parry's point-to-boundary
        // distance sampled along the segment; then the keep-out's margin test against both.
        let polygon = Polygon::new(poly).unwrap();
        let n = 4_000;
        let step = a.distance(b) / n as f64;
        let samples = (0..=n).map(|i| a + (b - a) * (i as f64 / n as f64));
        let sampled = samples
            .map(|p| if polygon.contains(p) { 0.0 } else { polygon.boundary_distance(p) })
            .fold(f64::INFINITY, f64::min);
        let exact = polygon.segment_distance(a, b);
        prop_assert!(exact <= sampled + 1e-9, "{exact} vs sampled {sampled}");
        prop_assert!(sampled - exact <= step + 1e-9, "{exact} vs sampled {sampled}");
        let keep_out = KeepOut::with_margin(Vec::new(), vec![polygon], margin);
        if (sampled - margin).abs() > step + 1e-6 {
            prop_assert_eq!(keep_out.segment_hits(a, b), sampled < margin);
            prop_assert_eq!(keep_out.segment_hits(a, b), keep_out.scan_segment_hits(a, b));
        }
    }

    #[test]
    fn circle_clearance_matches_sampling(c in pt(), r in 1.0..500.0f64, a in pt(), b in pt()) {
        let circle = Circle::new(c, r);
        let n = 20_000;
        let sampled = (0..=n).map(|i| (a + (b - a) * (i as f64 / n as f64)).distance(c))
            .fold(f64::INFINITY, f64::min) - r;
        let exact = circle.segment_clearance(a, b);
        // Sampling can only overestimate the true minimum, by at most half a step.
        prop_assert!(exact <= sampled + 1e-9);
        prop_assert!(sampled - exact <= a.distance(b) / n as f64);
    }

    #[test]
    fn circle_crossings_lie_on_the_circle(c in pt(), r in 1.0..500.0f64, a in pt(), b in pt()) {
        let circle = Circle::new(c, r);
        for t in circle.segment_crossings(a, b) {
            let p = a + (b - a) * t;
            prop_assert!((p.distance(c) - r).abs() < 1e-6 * r.max(1.0));
        }
        // The segment reaches inside iff its clearance is negative; then it crosses unless
        // both endpoints are inside.
        let ends_inside = circle.contains(a) && circle.contains(b);
        if circle.segment_hits(a, b) && !ends_inside {
            prop_assert!(!circle.segment_crossings(a, b).is_empty());
        }
    }
}

#[test]
fn bow_tie_is_rejected_square_is_accepted() {
    let sq: Vec<Point> = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
        .map(Point::from)
        .to_vec();
    assert!((Polygon::new(sq).unwrap().area() - 1.0).abs() < 1e-12);
    let bow: Vec<Point> = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]
        .map(Point::from)
        .to_vec();
    assert!(Polygon::new(bow).is_err());
    // A spike folding back along its own edge.
    let fold: Vec<Point> = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]]
        .map(Point::from)
        .to_vec();
    assert!(Polygon::new(fold).is_err());
}

#[test]
fn polygon_boundary_distance_closed_form() {
    let sq: Vec<Point> = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]
        .map(Point::from)
        .to_vec();
    let p = Polygon::new(sq).unwrap();
    assert!((p.boundary_distance(Point::new(3.0, 4.0)) - 3.0).abs() < 1e-12);
    assert!((p.boundary_distance(Point::new(13.0, 14.0)) - 5.0).abs() < 1e-12);
}

#[test]
fn a_path_entering_at_a_vertex_on_the_circle_enters_there() {
    // teams-3687 (campaign seeds 3400..3800): U1's leg ends on T2's detection circle (the
    // entry point, computed on it) and goes on to the target. The circle's quadratic put
    // both crossings an ulp outside [0, 1], so the first entry was missed, the whole 11.8 km
    // path was timed as the section to the entry, and the plan said ok with U1 due 26 s
    // after it would arrive.
    let circle = Circle::new(Point::new(5986.0, 14324.0), 2027.0);
    let entry = Point::new(6752.5578649207855, 12447.535761137962);
    let path = Polyline::new(vec![
        Point::new(1897.1871051398134, 4736.842131677556),
        entry,
        circle.center,
    ]);
    let (at, flown) = path
        .first_entry(&circle)
        .expect("the path enters the circle");
    assert!(at.distance(entry) < 1e-6, "{at:?}");
    let leg = path.points[0].distance(entry);
    assert!(
        (flown - leg).abs() < 1e-6,
        "{flown} m flown, the leg is {leg} m"
    );
    assert_eq!(path.split_at_entry(&circle).0.points.last(), Some(&at));
}

#[test]
fn polyline_length_and_first_entry() {
    let path = Polyline::new(vec![
        Point::new(0.0, 0.0),
        Point::new(30.0, 0.0),
        Point::new(30.0, 40.0),
    ]);
    assert_eq!(path.length(), 70.0);
    let (p, s) = path
        .first_entry(&Circle::new(Point::new(30.0, 40.0), 10.0))
        .unwrap();
    assert!((p.distance(Point::new(30.0, 30.0))) < 1e-9 && (s - 60.0).abs() < 1e-9);
    assert!(
        path.first_entry(&Circle::new(Point::new(100.0, 100.0), 5.0))
            .is_none()
    );
    assert_eq!(
        point_segment_distance(
            Point::new(15.0, 5.0),
            Point::new(0.0, 0.0),
            Point::new(30.0, 0.0)
        ),
        5.0
    );
}

#[test]
fn smoothness_of_a_corner_an_arc_and_a_line_by_closed_forms() {
    // A right-angle corner between 1 km legs: 90° of turning, curvature (π/2)/1 km, and the
    // fillet R·tan(45°) = 1 km fits: radius 1000 m.
    let corner = Polyline::new(vec![
        Point::new(0.0, 0.0),
        Point::new(1000.0, 0.0),
        Point::new(1000.0, 1000.0),
    ]);
    let c = smoothness(&corner);
    assert!((c.total_turning_deg - 90.0).abs() < 1e-9);
    assert!((c.max_curvature_per_km - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    assert!((c.flyable_radius_m - 1000.0).abs() < 1e-6);
    // Half a circle of radius 2 km in 180 chords: 179 turns of 1°, curvature 1/R to the
    // chord's second order, fillet radius ≈ R.
    let r = 2000.0;
    let arc = Polyline::new(
        (0..=180)
            .map(|k| Point::from_angle(f64::from(k).to_radians()) * r)
            .collect(),
    );
    let a = smoothness(&arc);
    assert!((a.total_turning_deg - 179.0).abs() < 1e-6, "{a:?}");
    assert!((a.max_curvature_per_km - 0.5).abs() < 0.5 * 1e-4, "{a:?}");
    assert!((a.flyable_radius_m - r).abs() < 1e-3 * r, "{a:?}");
    let line = smoothness(&Polyline::new(vec![
        Point::new(0.0, 0.0),
        Point::new(5.0, 0.0),
    ]));
    assert_eq!(
        (line.total_turning_deg, line.max_curvature_per_km),
        (0.0, 0.0)
    );
    assert!(line.flyable_radius_m.is_infinite());
}

/// A roadmap-like approach: a long leg east to a node 126 m outside the detection circle,
/// then a 70° turn to the target. No easing rounds that corner at R = 400 m (its next
/// segment is 126 m), so `ease_corners` carries the leg straight on into the circle: the
/// section is then straight, enters the circle on the leg's line and ends at the target. With
/// a keep-out disc on that line it may not (no leg of the result enters the keep-out).
#[test]
fn ease_corners_flies_straight_into_the_circle_when_the_last_corner_cannot_be_rounded() {
    use coplan::flyable::ease_corners;
    let (start, node, target) = (
        Point::new(0.0, 0.0),
        Point::new(9000.0, 250.0),
        Point::new(10_000.0, 3000.0),
    );
    let circle = Circle::new(target, 2800.0);
    let path = Polyline::new(vec![start, node, target]);
    let r_min = 400.0;
    // By hand: the node's corner needs R·tan(35°) of a 126 m segment.
    assert!(node.distance(target) - 2800.0 < 130.0);
    let eased = ease_corners(&path, r_min, &circle, &KeepOut::new(Vec::new(), Vec::new()));
    let section = eased.split_at_entry(&circle).0;
    let entry = *section.points.last().unwrap();
    assert_eq!(*eased.points.last().unwrap(), target);
    assert!((entry.distance(target) - 2800.0).abs() < 1e-6, "{entry:?}");
    // Every section point on the line start–node (so no corner before the entry point).
    let along = (node - start) * (1.0 / node.distance(start));
    for p in &section.points {
        assert!(
            (*p - start).cross(along).abs() < 1e-6,
            "{p:?} off the leg's line"
        );
    }
    assert!(entry.x > node.x, "the leg goes on past the node");

    // A disc sitting on that line, clear of the original path: the straight entry is refused.
    let blocker = Circle::new(Point::new(9300.0, 230.0), 60.0);
    let keep_out = KeepOut::new(vec![blocker], Vec::new());
    assert!(!keep_out.segment_hits(start, node) && !keep_out.segment_hits(node, target));
    let eased = ease_corners(&path, r_min, &circle, &keep_out);
    for (a, b) in eased.segments() {
        assert!(
            !keep_out.segment_hits(a, b),
            "{a:?}–{b:?} enters the keep-out"
        );
    }
}
