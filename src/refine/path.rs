//! One path refined by a sequence of convex programs (a trust-region method): each program
//! minimises, around the current path x^k, the cost w_L·L + w_E·E with the length exact
//! (second-order cones), the exposure E linearised (its gradient by central differences of
//! the closed form), an optional smoothness term, and
//! - the start, the target and the departure turn fixed;
//! - every segment beyond the tangent half-plane of every keep-out shape near it, built from
//!   the current path's nearest points (so on the current path's side: an accepted step never
//!   crosses a shape, and the path keeps its homotopy class);
//! - each corner's second difference bounded, ‖p_{j+1} − 2p_j + p_{j−1}‖ ≤ h²/R (h the
//!   shorter adjacent segment, R the turn radius to keep, a cone), so turns stay flyable;
//! - a box trust region inside the area.
//!
//! A step is accepted only when the exact checks pass (keep-out with the clearance margin,
//! the same winding about every shape as the seed, the flyable radius up to the entry point)
//! and the true cost falls by at least a tenth of the model's prediction; the trust region
//! grows after good steps and shrinks after rejected ones. The refinement stops when the
//! model predicts less than `tolerance` of the cost from a step inside the trust region (the
//! first-order criterion), when the trust region collapses, or at the iteration limit.

use crate::convex::{self, Coord, Corridor, Frame, Lin, Quadratic, Rows};
use crate::convex::{
    add_box_rows, add_fixed_point_rows, add_keep_out_rows, add_segment_length_cones, ends_fixed,
    fixed_points,
};
use crate::cost::{Radar, segment_exposure_exact};
use crate::field::simplify;
use crate::gate::TURN_MARGIN;
use crate::geom::{
    Circle, Point, Polyline, closest_on_segment, flyable_radius_leaving, same_homotopy,
};
use crate::timing::densify;

/// What refines one path: the world it lives in and the cost it minimises.
pub struct Problem<'a> {
    /// Where the path may go (keep-out with the clearance margin, the area).
    pub corridor: &'a Corridor<'a>,
    /// The radars of the exposure term.
    pub radars: &'a [Radar],
    /// Weight of the length, per m.
    pub per_m: f64,
    /// Weight of the spatial exposure, per m·km⁻⁴.
    pub per_exposure: f64,
    /// Weight of the smoothness term, relative to the seed's cost.
    pub smoothness: f64,
}

/// The vehicle's side of a path.
pub struct Flight {
    /// Initial heading, unit vector (`None`: free).
    pub heading: Option<Point>,
    /// Length of the path's beginning that stays as it is (the departure turn), m.
    pub fixed_start_m: f64,
    /// The target's detection circle: the turn radius is kept up to its first crossing.
    pub entry: Circle,
    /// The radius the refined path must be flyable at up to the entry point, m.
    pub keep_radius_m: f64,
}

impl Flight {
    /// The flight of `seed` for a vehicle with turn radius `r_min_m`: the refined path keeps
    /// the seed's own flyable radius up to the entry point, or [`TURN_MARGIN`] × `r_min_m`
    /// when that is less.
    pub fn new(
        seed: &Polyline,
        heading: Option<Point>,
        fixed_start_m: f64,
        entry: Circle,
        r_min_m: f64,
    ) -> Self {
        let seed_radius = flyable_radius_leaving(&seed.split_at_entry(&entry).0, heading);
        Self {
            heading,
            fixed_start_m,
            entry,
            keep_radius_m: seed_radius.min(TURN_MARGIN * r_min_m),
        }
    }
}

/// Limits of the sequence of programs.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Segments the path is refined over.
    pub segments: usize,
    /// Most programs solved.
    pub max_iterations: usize,
    /// First-order stop: predicted decrease below this fraction of the cost.
    pub tolerance: f64,
}

/// Why the refinement of a path stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The model predicts less than the tolerance from a step inside the trust region.
    Converged,
    /// Rejected steps shrank the trust region below its floor.
    TrustRegion,
    /// The iteration limit was reached.
    IterationLimit,
    /// clarabel solved no program (the seed is kept).
    SolverFailed,
}

impl Stop {
    /// The name used in files: `converged`, `trust_region`, `iteration_limit`,
    /// `solver_failed`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::TrustRegion => "trust_region",
            Self::IterationLimit => "iteration_limit",
            Self::SolverFailed => "solver_failed",
        }
    }
}

/// A refined path and how it was found.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The best path found (the seed when nothing cheaper passed the checks).
    pub path: Polyline,
    /// Convex programs solved.
    pub programs: usize,
    /// Steps accepted.
    pub accepted: usize,
    /// Why it stopped.
    pub stop: Stop,
}

/// Initial trust-region half-width, as a fraction of the seed's length.
const TRUST0: f64 = 0.02;
/// Widest trust region, as a fraction of the seed's length.
const TRUST_MAX: f64 = 0.1;
/// Narrowest trust region before the refinement gives up.
const TRUST_MIN: f64 = 1e-5;
/// A trust region at least this wide (fraction of the seed's length) in which the model
/// promises less than the tolerance counts as first-order stationarity.
const TRUST_STATIONARY: f64 = 1e-3;
/// The corner bound keeps this factor over the radius to keep (the bound is approximate).
const CORNER_SLACK: f64 = 1.1;

/// `seed` refined for `problem` and `flight`; the seed itself when no step is accepted.
pub fn refine_path(
    seed: &Polyline,
    problem: &Problem,
    flight: &Flight,
    limits: &Limits,
) -> Outcome {
    let cost = |p: &Polyline| problem.cost(p);
    let Some(mut x) = start_of(seed, problem, flight, limits.segments) else {
        return Outcome {
            path: seed.clone(),
            programs: 0,
            accepted: 0,
            stop: Stop::Converged,
        };
    };
    let n = x.points.len();
    let fixed = fixed_points(&x, flight.fixed_start_m, flight.heading.is_some());
    let mut out = Outcome {
        path: seed.clone(),
        programs: 0,
        accepted: 0,
        stop: Stop::IterationLimit,
    };
    if fixed + 3 >= n || seed.length() <= 0.0 {
        out.stop = Stop::Converged;
        return out;
    }
    let frame = Frame {
        origin: x.points[0],
        scale: seed.length(),
    };
    let merit0 = cost(seed).max(1e-300);
    let smooth = problem.smoothness * merit0 * (n as f64).powi(2);
    let merit = |p: &Polyline| cost(p) + smooth * bending(p, frame.scale);
    let mut trust = TRUST0;
    let mut solved_any = false;
    for _ in 0..limits.max_iterations {
        out.programs += 1;
        let Some(step) = program(&x, problem, flight, fixed, trust, &frame, smooth) else {
            trust *= 0.3;
            if trust < TRUST_MIN {
                out.stop = Stop::TrustRegion;
                break;
            }
            continue;
        };
        solved_any = true;
        let now = merit(&x);
        let predicted = step.predicted;
        if predicted <= limits.tolerance * now && (step.inside_trust || trust >= TRUST_STATIONARY) {
            out.stop = Stop::Converged;
            break;
        }
        let gain = now - merit(&step.path);
        if gain > 0.1 * predicted && gain > 0.0 && admissible(&step.path, seed, problem, flight) {
            x = step.path;
            out.accepted += 1;
            if gain > 0.75 * predicted {
                trust = (trust * 2.0).min(TRUST_MAX);
            }
        } else {
            trust *= 0.3;
            if trust < TRUST_MIN {
                out.stop = Stop::TrustRegion;
                break;
            }
        }
    }
    if !solved_any {
        out.stop = Stop::SolverFailed;
    }
    if out.accepted > 0 && cost(&x) < cost(seed) {
        let tidy = tidied(&x, fixed, problem.corridor);
        let tidy_ok = admissible(&tidy, seed, problem, flight) && cost(&tidy) < cost(seed);
        out.path = if tidy_ok { tidy } else { x };
    }
    out
}

/// Tolerances tried when a seed has more vertices than half the segments, m.
const SIMPLIFY_M: [f64; 7] = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0];

/// Vertices the refined path keeps within this distance of the dropped ones, m.
const TIDY_M: f64 = 2.0;

/// `x` with the vertices after its fixed start that lie within [`TIDY_M`] of the rest dropped
/// (Douglas–Peucker that never cuts into the keep-out): the programs leave points a few metres
/// apart on straight stretches, and a later stretch, which keeps every vertex, then bends at
/// each of those slivers (a refined candidate needed a 20 m turn radius there).
fn tidied(x: &Polyline, fixed: usize, corridor: &Corridor) -> Polyline {
    let tail = simplify(
        &Polyline::new(x.points[fixed..].to_vec()),
        TIDY_M,
        corridor.keep_out,
    );
    let mut points = x.points[..fixed].to_vec();
    points.extend(tail.points);
    Polyline::new(points)
}

/// The path the programs start from: the seed's section up to its entry point split into
/// about `segments` pieces (every vertex kept), the entry point a vertex, and a straight leg
/// from it to the target (inside the detection circle nothing is flown that the timing
/// measures). With the entry point a vertex of its own, the section's last segment is a whole
/// segment, not the sliver a crossing near a vertex would leave (whose corner no turn radius
/// fits). `None` when the seed has no entry point, too short a section, or the straight leg
/// is not admissible.
fn start_of(
    seed: &Polyline,
    problem: &Problem,
    flight: &Flight,
    segments: usize,
) -> Option<Polyline> {
    seed.first_entry(&flight.entry)?;
    let section = seed.split_at_entry(&flight.entry).0;
    if section.points.len() < 2 {
        return None;
    }
    // A traced streamline has a vertex every few cells: its part after the departure turn is
    // simplified until it has at most half the segments (the programs' size follows the
    // vertices, which densify keeps), then split evenly.
    let length = section.length();
    let fixed_m = flight.fixed_start_m.min(length);
    let head = section.slice(0.0, fixed_m);
    let tail = section.slice(fixed_m, length);
    let tail = SIMPLIFY_M
        .iter()
        .map(|&tol| simplify(&tail, tol, problem.corridor.keep_out))
        .find(|t| t.points.len() <= segments / 2 + 1)
        .unwrap_or(tail);
    let mut joined = head.points;
    joined.extend(tail.points.into_iter().skip(usize::from(fixed_m > 0.0)));
    joined.dedup();
    let mut points = densify(&Polyline::new(joined), segments).points;
    points.push(*seed.points.last()?);
    let x = Polyline::new(points);
    (x.points.len() >= 4 && problem.corridor.admits(&x)).then_some(x)
}

impl Problem<'_> {
    /// w_L·L + w_E·E of `path` (exact length and closed-form exposure).
    pub fn cost(&self, path: &Polyline) -> f64 {
        let exposure: f64 = path.segments().map(|(a, b)| self.exposure(a, b)).sum();
        self.per_m * path.length() + self.per_exposure * exposure
    }

    /// Σ power·∫ ds/d⁴ along a–b (d in km) by the [`GAUSS`] rule.
    fn exposure_gauss(&self, a: Point, b: Point) -> f64 {
        let len = a.distance(b);
        let mut total = 0.0;
        for r in self.radars {
            let at = |t: f64| {
                let d2 = (a + (b - a) * t - r.center).dot(a + (b - a) * t - r.center) * 1e-6;
                1.0 / (d2 * d2)
            };
            total += r.power * GAUSS.iter().map(|&(t, w)| w * at(t)).sum::<f64>();
        }
        total * len
    }

    fn exposure(&self, a: Point, b: Point) -> f64 {
        if self.per_exposure == 0.0 {
            return 0.0;
        }
        self.radars
            .iter()
            .map(|r| r.power * segment_exposure_exact(a, b, r.center))
            .sum()
    }
}

/// Σ‖p_{j+1} − 2p_j + p_{j−1}‖² of `path` in units of `scale`.
fn bending(path: &Polyline, scale: f64) -> f64 {
    path.points
        .windows(3)
        .map(|w| {
            let d = (w[2] - w[1] * 2.0 + w[0]) * (1.0 / scale);
            d.dot(d)
        })
        .sum()
}

/// Every exact check a step must pass: inside the area and out of the keep-out (with its
/// margin), on the seed's side of every shape, flyable up to the entry point.
fn admissible(path: &Polyline, seed: &Polyline, problem: &Problem, flight: &Flight) -> bool {
    let section = path.split_at_entry(&flight.entry).0;
    problem.corridor.admits(path)
        && same_homotopy(seed, path, problem.corridor.keep_out)
        && crate::gate::turn_ok(
            flyable_radius_leaving(&section, flight.heading),
            flight.keep_radius_m,
        )
}

/// A program's solution as a path, with what the model promised.
struct Step {
    path: Polyline,
    /// Model decrease from the current path to this one.
    predicted: f64,
    /// No coordinate moved as far as the trust region allows.
    inside_trust: bool,
}

/// One convex program around `x`; `None` when clarabel does not solve it.
fn program(
    x: &Polyline,
    problem: &Problem,
    flight: &Flight,
    fixed: usize,
    trust: f64,
    frame: &Frame,
    smooth: f64,
) -> Option<Step> {
    let z: Vec<Point> = x.points.iter().map(|&p| frame.to(p)).collect();
    let n = z.len();
    let free = n - 2;
    let segs = n - 1;
    let var_t = |j: usize| 2 * free + j;
    let nvar = 2 * free + segs;
    let coord = ends_fixed(&z);
    let mut lin = Rows::default();
    for (i, &zi) in z.iter().enumerate().take(fixed + 1).skip(1) {
        add_fixed_point_rows(&mut lin, i, zi, &coord);
    }
    // A box of half-width `trust` moves a segment by at most √2·trust: shapes farther away
    // cannot be reached, and leaving their rows out keeps the program small.
    add_keep_out_rows(&mut lin, &z, problem.corridor, 1.5 * trust, frame, &coord);
    add_box_rows(&mut lin, &z, problem.corridor, trust, frame);
    let entry = Circle::new(
        frame.to(flight.entry.center),
        flight.entry.radius / frame.scale,
    );
    add_outside_rows(&mut lin, &z, &entry, &coord);
    let mut soc = Rows::default();
    let mut sizes = Vec::new();
    // The entry vertex (the last before the target) on or inside the detection circle.
    soc.cone_member(Lin {
        terms: Vec::new(),
        constant: entry.radius,
    });
    for (axis, c) in [(0, entry.center.x), (1, entry.center.y)] {
        let mut e = Lin {
            constant: -c,
            ..Lin::default()
        };
        e.add(coord(n - 2, axis), 1.0);
        soc.cone_member(e);
    }
    sizes.push(3);
    add_segment_length_cones(&mut soc, &mut sizes, segs, &var_t, &coord);
    let radius = flight.keep_radius_m * CORNER_SLACK / frame.scale;
    for i in (fixed.max(1))..n - 1 {
        let second = z[i + 1] - z[i] * 2.0 + z[i - 1];
        let h = z[i].distance(z[i - 1]).min(z[i].distance(z[i + 1]));
        let bound = if radius > 0.0 {
            (h * h / radius).max(second.norm())
        } else {
            f64::INFINITY
        };
        if !bound.is_finite() {
            continue;
        }
        soc.cone_member(Lin {
            terms: Vec::new(),
            constant: bound,
        });
        for axis in 0..2 {
            let mut e = Lin::default();
            e.add(coord(i + 1, axis), 1.0);
            e.add(coord(i, axis), -2.0);
            e.add(coord(i - 1, axis), 1.0);
            soc.cone_member(e);
        }
        sizes.push(3);
    }
    let local = exposure_model(&x.points, problem);
    let length_weight = problem.per_m * frame.scale;
    let mut objective = Quadratic::new(nvar);
    for j in 0..segs {
        objective.q[var_t(j)] = length_weight;
    }
    // The exposure's local model in z (p = origin + scale·z): w_E·(s·g·d + ½s²·dᵀHd),
    // d = z − z^k.
    let (w1, w2) = (
        problem.per_exposure * frame.scale,
        problem.per_exposure * frame.scale * frame.scale,
    );
    for (i, (g, h)) in local.iter().enumerate().take(n - 1).skip(1) {
        let (ix, iy) = (2 * (i - 1), 2 * (i - 1) + 1);
        objective.q[ix] += w1 * g.x - w2 * (h[0] * z[i].x + h[1] * z[i].y);
        objective.q[iy] += w1 * g.y - w2 * (h[1] * z[i].x + h[2] * z[i].y);
        objective.add_hessian(ix, iy, [w2 * h[0], w2 * h[1], w2 * h[2]]);
    }
    if smooth > 0.0 {
        for i in 1..n - 1 {
            for axis in 0..2 {
                let mut e = Lin::default();
                e.add(coord(i + 1, axis), 1.0);
                e.add(coord(i, axis), -2.0);
                e.add(coord(i - 1, axis), 1.0);
                objective.square(&e, smooth);
            }
        }
    }
    let sol = convex::solve(objective, &lin, &soc, &sizes, 100, true)?;
    let new: Vec<Point> = (0..n)
        .map(|i| match (coord(i, 0), coord(i, 1)) {
            (Coord::Var(ix), Coord::Var(iy)) if i > fixed => Point::new(sol[ix], sol[iy]),
            _ => z[i],
        })
        .collect();
    // Back in metres; the fixed points exactly as they were (the frame's round trip is not).
    let path = new
        .iter()
        .enumerate()
        .map(|(i, &p)| match coord(i, 0) {
            Coord::Var(_) if i > fixed => frame.from(p),
            _ => x.points[i],
        })
        .collect();
    let model = |w: &[Point]| {
        let length: f64 = w.windows(2).map(|s| s[0].distance(s[1])).sum();
        let exposure: f64 = (1..n - 1)
            .map(|i| {
                let (g, h) = local[i];
                let d = w[i] - z[i];
                w1 * g.dot(d)
                    + 0.5 * w2 * (h[0] * d.x * d.x + 2.0 * h[1] * d.x * d.y + h[2] * d.y * d.y)
            })
            .sum();
        let bend: f64 = w
            .windows(3)
            .map(|s| {
                let d = s[2] - s[1] * 2.0 + s[0];
                d.dot(d)
            })
            .sum();
        length_weight * length + exposure + smooth * bend
    };
    let moved = new
        .iter()
        .zip(&z)
        .map(|(a, b)| (a.x - b.x).abs().max((a.y - b.y).abs()))
        .fold(0.0, f64::max);
    Some(Step {
        predicted: model(&z) - model(&new),
        inside_trust: moved < 0.9 * trust,
        path: Polyline::new(path),
    })
}

/// Every segment of the section before the entry vertex beyond the tangent line of the
/// detection circle `entry` at its nearest point, by half the segment's length or its current
/// gap when that is less (so the crossing stays on the segment into the entry vertex, at least
/// that far from the vertex before it).
fn add_outside_rows(
    lin: &mut Rows,
    z: &[Point],
    entry: &Circle,
    coord: &dyn Fn(usize, usize) -> Coord,
) {
    let n = z.len();
    for j in 0..n.saturating_sub(3) {
        let near = closest_on_segment(entry.center, z[j], z[j + 1]);
        let d = near.distance(entry.center);
        if d == 0.0 {
            continue;
        }
        let normal = (near - entry.center) * (1.0 / d);
        let room = (0.5 * z[j].distance(z[j + 1])).min((d - entry.radius).max(0.0));
        for i in [j, j + 1] {
            if i == 0 {
                continue;
            }
            // normal·p ≥ normal·c + r + room.
            let mut e = Lin {
                constant: normal.dot(entry.center) + entry.radius + room,
                ..Lin::default()
            };
            e.add(coord(i, 0), -normal.x);
            e.add(coord(i, 1), -normal.y);
            lin.le(e);
        }
    }
}

/// The exposure's local model at each vertex: the gradient ∂E/∂p_i (per m) and the 2 × 2
/// Hessian block ∂²E/∂p_i² (per m², projected on the positive semidefinite cone so the
/// program stays convex), by central differences (h = 1 % of the shorter segment) over the
/// two segments at the vertex, each integrated by [`GAUSS`] (smooth, and free of the closed
/// form's trigonometry; the model only has to point the way, the acceptance test uses the
/// closed form); zero at the ends.
fn exposure_model(points: &[Point], problem: &Problem) -> Vec<(Point, [f64; 3])> {
    let n = points.len();
    let mut out = vec![(Point::new(0.0, 0.0), [0.0; 3]); n];
    if problem.per_exposure == 0.0 {
        return out;
    }
    for (i, slot) in out.iter_mut().enumerate().take(n - 1).skip(1) {
        let (prev, at, next) = (points[i - 1], points[i], points[i + 1]);
        let h = 1e-2 * prev.distance(at).min(next.distance(at)).max(1e-3);
        let f = |dx: f64, dy: f64| {
            let p = at + Point::new(dx * h, dy * h);
            problem.exposure_gauss(prev, p) + problem.exposure_gauss(p, next)
        };
        let f0 = f(0.0, 0.0);
        let (fxp, fxm, fyp, fym) = (f(1.0, 0.0), f(-1.0, 0.0), f(0.0, 1.0), f(0.0, -1.0));
        let g = Point::new((fxp - fxm) / (2.0 * h), (fyp - fym) / (2.0 * h));
        let hxx = (fxp - 2.0 * f0 + fxm) / (h * h);
        let hyy = (fyp - 2.0 * f0 + fym) / (h * h);
        let hxy = (f(1.0, 1.0) - f(1.0, -1.0) - f(-1.0, 1.0) + f(-1.0, -1.0)) / (4.0 * h * h);
        *slot = (g, psd([hxx, hxy, hyy]));
    }
    out
}

/// Four-point Gauss–Legendre nodes on [0, 1] and their weights.
const GAUSS: [(f64, f64); 4] = [
    (0.069_431_844_202_973_7, 0.173_927_422_568_726_9),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_1),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_1),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_9),
];

/// The symmetric 2 × 2 matrix [a b; b c] (given as [a, b, c]) with its negative eigenvalues
/// set to zero.
fn psd([a, b, c]: [f64; 3]) -> [f64; 3] {
    let mean = 0.5 * (a + c);
    let radius = (0.25 * (a - c).powi(2) + b * b).sqrt();
    let (l1, l2) = ((mean + radius).max(0.0), (mean - radius).max(0.0));
    if radius == 0.0 {
        return [l1, 0.0, l1];
    }
    // Eigenvector of the larger eigenvalue: (b, l1 − a) or (l1 − c, b), whichever is longer.
    let (ux, uy) = if (mean + radius - a).abs() > (mean + radius - c).abs() {
        (b, mean + radius - a)
    } else {
        (mean + radius - c, b)
    };
    let norm = (ux * ux + uy * uy).sqrt();
    let (ux, uy) = (ux / norm, uy / norm);
    // l1·uuᵀ + l2·vvᵀ with v ⟂ u.
    [
        l1 * ux * ux + l2 * uy * uy,
        (l1 - l2) * ux * uy,
        l1 * uy * uy + l2 * ux * ux,
    ]
}
