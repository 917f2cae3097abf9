//! Path stretching to a required length by a sequence of convex programs in clarabel
//! (algorithms.md §6), and loiter insertion as the fallback.
//!
//! Both "length ≥ L*" and "outside a circle" are non-convex. Around the current iterate x^k
//! each subproblem is convex and an *inner* approximation, so every solution is truly
//! feasible:
//! - ‖p_{j+1} − p_j‖ ≤ t_j (second-order cones) and Σ t_j ≤ L*(1 + ε): the true length is at
//!   most L*(1 + ε);
//! - Σ u_j·(p_{j+1} − p_j) + s ≥ L* with u_j the unit direction of segment j at x^k: by
//!   Cauchy–Schwarz the true length is at least the linearised one, so s = 0 proves ≥ L*;
//! - both free endpoints of each segment on the far side of the tangent line of every nearby
//!   circle (the line through the point of the circle nearest the segment): the segment then
//!   stays out of the disc; for polygons the line separates the nearest points, exact for
//!   convex polygons and verified for the others;
//! - a box trust region around x^k, intersected with the battlefield;
//! - objective: smoothness Σ‖p_{j+1} − 2p_j + p_{j−1}‖², closeness to x^k, and a penalty on s.
//!
//! A straight seed never lengthens (the linearised length is constant along a line), so the
//! seed gets a small sine detour on whichever side is clear. Iteration stops on the true
//! length. Coordinates are scaled by L* so the solver sees numbers of order one.

use super::entry::crosses_steeply;
pub use crate::convex::Corridor;
use crate::convex::{
    self, Coord, Frame, Lin, Quadratic, Rows, add_box_rows, add_fixed_point_rows,
    add_keep_out_rows, add_segment_length_cones, ends_fixed, fixed_points,
};
use crate::gate::TRACKING_MARGIN_M;
pub use crate::geom::flyable_radius;
use crate::geom::flyable_radius_leaving;
use crate::geom::{Circle, Point, Polyline};
use std::ops::RangeInclusive;

/// Solves without a 1 % gain in the flyable radius after which smoothing stops.
const STALL_SOLVES: usize = 8;

/// Settings of the sequence of convex programs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StretchSettings {
    /// Segments of the reshaped section (the paper-scale default 50).
    pub segments: usize,
    /// Accepted relative excess of the length over L* (the upper cone bound), default 5e-4.
    pub tolerance: f64,
    /// Most subproblems solved.
    pub max_solves: usize,
    /// Initial trust-region half-width as a fraction of L*.
    pub trust: f64,
    /// Turn radius the result should be flyable at, m (0: none). Once the length is reached,
    /// further subproblems smooth the section until [`flyable_radius`] reaches it or
    /// `max_solves` runs out; the caller checks the result.
    pub min_turn_radius_m: f64,
    /// The vehicle's heading at the start (unit vector; `None`: free). With a heading the
    /// section's first segment stays as it is (it leaves the start the way the departure turn
    /// does, which a reshaped section would not), and the turn from the heading onto it counts
    /// in the flyable radius.
    pub start_heading: Option<Point>,
    /// Length of the section's beginning that stays as it is, m (the departure turn, which a
    /// reshaped section would fly at a radius the vehicle cannot). Default 0.
    pub fixed_start_m: f64,
    /// Turn radius below which a result is of no use to the caller, m (the vehicle's minimum;
    /// 0: none). When no curve of the required length at that curvature joins the ends, the
    /// stretch fails at once ([`StretchFailure::CurvatureBound`]) instead of running its
    /// convex programs.
    pub useless_below_radius_m: f64,
}

impl Default for StretchSettings {
    fn default() -> Self {
        Self {
            segments: 50,
            tolerance: 5e-4,
            max_solves: 60,
            trust: 0.03,
            min_turn_radius_m: 0.0,
            start_heading: None,
            fixed_start_m: 0.0,
            useless_below_radius_m: 0.0,
        }
    }
}

/// A reshaped section and how it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct Stretched {
    /// The new section, same endpoints, m.
    pub path: Polyline,
    /// Convex subproblems solved.
    pub solves: usize,
}

/// Why no section of the required length was found.
#[derive(Debug, Clone, PartialEq)]
pub enum StretchFailure {
    /// The required length is below the straight-line distance between the ends.
    TooShort,
    /// The starting section is not admissible.
    InfeasibleStart,
    /// The subproblems stopped making progress (last true length, m).
    Stalled(f64),
    /// No curve of the required length with curvature ≤ 1/R joins the ends: by Schur's
    /// comparison theorem such a curve of length L ≤ 2πR spans a chord ≥ 2R·sin(L/2R), and the
    /// ends are closer than that. Decided before any convex program is solved.
    CurvatureBound,
}

impl StretchFailure {
    /// Why, in a report's words.
    pub fn text(&self) -> String {
        match self {
            Self::TooShort => "the length aimed at is below the distance between the ends".into(),
            Self::InfeasibleStart => "the section to stretch is not admissible".into(),
            Self::Stalled(l) => format!("the programs stopped making progress at {l:.0} m"),
            Self::CurvatureBound => {
                "no curve of that length within the turn radius joins the ends".into()
            }
        }
    }
}

/// `section` reshaped, endpoints fixed, to a length in [L*, L*(1 + tolerance)] inside
/// `corridor`. A section already longer than that is shortened the same way (the bounds are
/// symmetric), which also serves to smooth a path at its own length.
pub fn stretch(
    section: &Polyline,
    target_m: f64,
    corridor: &Corridor,
    settings: &StretchSettings,
) -> Result<Stretched, StretchFailure> {
    let (Some(&a), Some(&b)) = (section.points.first(), section.points.last()) else {
        return Err(StretchFailure::InfeasibleStart);
    };
    if target_m < a.distance(b) {
        return Err(StretchFailure::TooShort);
    }
    if section.points.len() < 2 || a == b {
        // A section that is one point (a start on the detection circle) has nothing to bend.
        return Err(StretchFailure::InfeasibleStart);
    }
    let mut x = densify(section, settings.segments);
    if !corridor.admits(&x) {
        return Err(StretchFailure::InfeasibleStart);
    }
    let fixed = fixed_points(&x, settings.fixed_start_m, settings.start_heading.is_some());
    let r = settings.useless_below_radius_m;
    if beyond_curvature_bound(&x, fixed, target_m, settings.tolerance, r) {
        return Err(StretchFailure::CurvatureBound);
    }
    if x.length() < target_m {
        x = seed_detour(&x, target_m, corridor, fixed);
    }
    let frame = Frame {
        origin: a,
        scale: target_m,
    };
    let mut trust = settings.trust;
    let done = |x: &Polyline| {
        within(x, target_m, settings.tolerance)
            && flyable_radius_leaving(x, settings.start_heading) >= settings.min_turn_radius_m
    };
    // Smoothing at the length reached stops when the flyable radius has not grown by 1 %
    // over STALL_SOLVES solves (the paper pop-up's in-flight candidates spent 60 solves,
    // 0.6–0.8 s each, gaining nothing after the first few).
    let (mut best_radius, mut stalled) = (0.0f64, 0);
    let mut solves = 0;
    for solve in 1..=settings.max_solves {
        if solve > 1 && done(&x) {
            return Ok(Stretched {
                path: x,
                solves: solve - 1,
            });
        }
        solves = solve;
        match subproblem(&x, corridor, settings, fixed, trust, &frame) {
            Some(next) if corridor.admits(&next) => {
                x = next;
                trust = (trust * 1.5).min(0.25);
            }
            _ => trust *= 0.5,
        }
        if trust < 1e-6 {
            break;
        }
        if within(&x, target_m, settings.tolerance) {
            let radius = flyable_radius_leaving(&x, settings.start_heading);
            if radius > best_radius * 1.01 {
                (best_radius, stalled) = (radius, 0);
            } else {
                stalled += 1;
                if stalled >= STALL_SOLVES {
                    break;
                }
            }
        }
    }
    if within(&x, target_m, settings.tolerance) {
        return Ok(Stretched { path: x, solves });
    }
    Err(StretchFailure::Stalled(x.length()))
}

/// Whether the part of `x` after its first `fixed` segments (which stay as they are) cannot be
/// reshaped to make the whole as long as the accepted band [target, target·(1 + tol)] at
/// curvature ≤ 1/`radius_m`. By Schur's comparison theorem a curve of length L ≤ 2πR and
/// curvature ≤ 1/R spans a chord ≥ f(L) = 2R·sin(L/2R); f is concave there, so over the band
/// it is least at an end, and the ends of the free part must be at least that far apart.
/// A necessary condition only: false proves nothing.
fn beyond_curvature_bound(
    x: &Polyline,
    fixed: usize,
    target_m: f64,
    tol: f64,
    radius_m: f64,
) -> bool {
    let (Some(&from), Some(&to)) = (x.points.get(fixed), x.points.last()) else {
        return false;
    };
    let fixed_m: f64 = x.segments().take(fixed).map(|(a, b)| a.distance(b)).sum();
    let (low_m, high_m) = (target_m - fixed_m, target_m * (1.0 + tol) - fixed_m);
    let full_turn = 2.0 * std::f64::consts::PI * radius_m;
    if radius_m <= 0.0 || low_m <= 0.0 || high_m >= full_turn {
        return false;
    }
    let chord = |l: f64| 2.0 * radius_m * (l / (2.0 * radius_m)).sin();
    let least_chord = chord(low_m).min(chord(high_m));
    from.distance(to) < least_chord * (1.0 - 1e-9) - 1e-6
}

fn within(path: &Polyline, target_m: f64, tol: f64) -> bool {
    let l = path.length();
    l >= target_m * (1.0 - 1e-9) && l <= target_m * (1.0 + tol)
}

/// The polyline with every segment split into equal pieces, about `segments` in all, keeping
/// every original vertex (so no corner is cut).
pub fn densify(path: &Polyline, segments: usize) -> Polyline {
    let total = path.length();
    let mut pts = Vec::new();
    for (a, b) in path.segments() {
        let pieces = if total > 0.0 {
            ((segments as f64 * a.distance(b) / total).round() as usize).max(1)
        } else {
            1
        };
        pts.extend((0..pieces).map(|k| a + (b - a) * (k as f64 / pieces as f64)));
    }
    pts.extend(path.points.last().copied());
    pts.dedup();
    Polyline::new(pts)
}

/// A sine detour of the interior points, on the first clear side and amplitude, that adds
/// part of the missing length; the section itself when none is clear. Points 1..=`fixed`
/// stay where they are.
fn seed_detour(x: &Polyline, target_m: f64, corridor: &Corridor, fixed: usize) -> Polyline {
    let n = x.points.len();
    if n < 3 {
        return x.clone();
    }
    let (a, b) = (x.points[0], x.points[n - 1]);
    let chord = b - a;
    let d = chord.norm().max(1e-9);
    let normal = Point::new(-chord.y / d, chord.x / d);
    let total = x.length();
    let missing = (target_m - total).max(0.0);
    // A half-sine of amplitude h over the chord adds about (πh)²/(4D): aim at half the gap.
    let h0 = (2.0 * d / std::f64::consts::PI) * (0.5 * missing / d).sqrt();
    let mut flown = 0.0;
    let fractions: Vec<f64> = std::iter::once(0.0)
        .chain(x.segments().map(|(p, q)| {
            flown += p.distance(q);
            flown / total.max(1e-9)
        }))
        .collect();
    for scale in [1.0, 0.5, 0.25, 0.1, 0.03] {
        for side in [1.0, -1.0] {
            let mut pts: Vec<Point> = x
                .points
                .iter()
                .zip(&fractions)
                .map(|(p, f)| *p + normal * (side * scale * h0 * (std::f64::consts::PI * f).sin()))
                .collect();
            (pts[0], pts[n - 1]) = (a, b); // the ends stay exactly where they were
            pts[1..=fixed].copy_from_slice(&x.points[1..=fixed]);

            let cand = Polyline::new(pts);
            if corridor.admits(&cand) {
                return cand;
            }
        }
    }
    x.clone()
}

const W_SMOOTH: f64 = 1.0;
const W_CLOSE: f64 = 0.1;
const W_SLACK: f64 = 100.0;

/// One convex subproblem around `x`; the new section (m), or `None` when clarabel fails.
fn subproblem(
    x: &Polyline,
    corridor: &Corridor,
    settings: &StretchSettings,
    fixed: usize,
    trust: f64,
    frame: &Frame,
) -> Option<Polyline> {
    let tol = settings.tolerance;
    let z: Vec<Point> = x.points.iter().map(|&p| frame.to(p)).collect();
    let n = z.len(); // waypoints; free ones are 1..n−1
    let free = n - 2;
    let segs = n - 1;
    let var_t = |j: usize| 2 * free + j;
    let var_s = 2 * free + segs;
    let nvar = var_s + 1;
    let coord = ends_fixed(&z);
    let mut lin = Rows::default();
    // Σ t_j ≤ 1 + tol (lengths in units of L*).
    let mut sum_t = Lin::default();
    for j in 0..segs {
        sum_t.terms.push((var_t(j), 1.0));
    }
    sum_t.constant = -(1.0 + tol);
    lin.le(sum_t);
    // 1 − Σ u_j·Δp_j − s ≤ 0.
    let mut lengthen = Lin {
        constant: 1.0,
        ..Lin::default()
    };
    for j in 0..segs {
        let d = z[j + 1] - z[j];
        let u = d * (1.0 / d.norm().max(1e-15));
        for (axis, ua) in [(0, u.x), (1, u.y)] {
            lengthen.add(coord(j + 1, axis), -ua);
            lengthen.add(coord(j, axis), ua);
        }
    }
    lengthen.terms.push((var_s, -1.0));
    lin.le(lengthen);
    lin.le(Lin {
        terms: vec![(var_s, -1.0)],
        constant: 0.0,
    });
    for (i, &zi) in z.iter().enumerate().take(fixed + 1).skip(1) {
        add_fixed_point_rows(&mut lin, i, zi, &coord);
    }
    add_keep_out_rows(&mut lin, &z, corridor, 4.0 * trust, frame, &coord);
    if n - 2 > fixed {
        add_entry_rows(&mut lin, &z, corridor, frame, &coord);
    }
    add_box_rows(&mut lin, &z, corridor, trust, frame);
    let mut soc = Rows::default();
    let mut sizes = Vec::with_capacity(segs);
    add_segment_length_cones(&mut soc, &mut sizes, segs, &var_t, &coord);
    let objective = objective(&z, nvar, var_s, &coord);
    let sol = &convex::solve(objective, &lin, &soc, &sizes, 100, false)?;
    // The fixed points exactly as they were (the solver holds them only within MARGIN).
    let pts = (0..n)
        .map(|i| match (coord(i, 0), coord(i, 1)) {
            (Coord::Var(ix), Coord::Var(iy)) if i > fixed => {
                frame.from(Point::new(sol[ix], sol[iy]))
            }
            _ => x.points[i],
        })
        .collect();
    Some(Polyline::new(pts))
}

/// Smallest angle at which the section's last segment may cross an avoided circle it ends on,
/// rad: a section reshaped against the detection circle would otherwise end along it, and a
/// few metres of tracking error cross it early (teams-1067 arrived 1.05 s early).
const MIN_ENTRY_CROSSING: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// The last free waypoint inside the wedge, around the outward normal at the section's end,
/// of the directions that cross the avoided circle the section ends on at
/// [`MIN_ENTRY_CROSSING`] or more (or no less steeply than now): two half-planes, so the
/// program stays convex.
fn add_entry_rows(
    lin: &mut Rows,
    z: &[Point],
    corridor: &Corridor,
    frame: &Frame,
    coord: &dyn Fn(usize, usize) -> Coord,
) {
    let n = z.len();
    let (end, last) = (z[n - 1], z[n - 2]);
    for c in &corridor.avoid {
        let (centre, r) = (frame.to(c.center), c.radius / frame.scale);
        let out = end - centre;
        if (out.norm() - r).abs() > 1e-6 * r.max(1e-12) {
            continue;
        }
        let normal = out * (1.0 / out.norm());
        let leg = last - end;
        // Half-angle of the wedge from the normal: 90° − the crossing angle, or as wide as
        // the current leg already is.
        let now = leg.dot(normal).clamp(-leg.norm(), leg.norm()) / leg.norm().max(1e-15);
        let half = (std::f64::consts::FRAC_PI_2 - MIN_ENTRY_CROSSING).max(now.acos());
        if half >= std::f64::consts::FRAC_PI_2 {
            continue; // the leg already runs along or into the circle: nothing to keep
        }
        for sign in [1.0, -1.0] {
            // (p − end)·a ≥ 0 with a the normal turned by ±(90° − half).
            let t = sign * (std::f64::consts::FRAC_PI_2 - half);
            let a = Point::new(
                normal.x * t.cos() - normal.y * t.sin(),
                normal.x * t.sin() + normal.y * t.cos(),
            );
            let mut e = Lin {
                constant: end.dot(a),
                ..Lin::default()
            };
            e.add(coord(n - 2, 0), -a.x);
            e.add(coord(n - 2, 1), -a.y);
            lin.le(e);
        }
    }
}

/// ½xᵀPx + qᵀx for smoothness, closeness to the iterate and the slack penalty.
fn objective(
    z: &[Point],
    nvar: usize,
    var_s: usize,
    coord: &dyn Fn(usize, usize) -> Coord,
) -> Quadratic {
    let mut objective = Quadratic::new(nvar);
    let n = z.len();
    for (i, zi) in z.iter().enumerate().take(n - 1).skip(1) {
        for axis in 0..2 {
            let mut e = Lin::default();
            e.add(coord(i + 1, axis), 1.0);
            e.add(coord(i, axis), -2.0);
            e.add(coord(i - 1, axis), 1.0);
            objective.square(&e, W_SMOOTH * (n as f64).powi(2));
            let mut c = Lin::default();
            c.add(coord(i, axis), 1.0);
            c.constant = -if axis == 0 { zi.x } else { zi.y };
            objective.square(&c, W_CLOSE);
        }
    }
    objective.q[var_s] = W_SLACK;
    objective
}

/// Most whole turns of one loiter orbit (36 points each).
pub const MAX_LOITER_TURNS: f64 = 100.0;

/// Sides of a loiter orbit's regular polygon.
const SIDES: usize = 36;

/// Length of one whole turn of the smallest loiter orbit at `min_radius_m`, m: the regular
/// 36-gon whose corners can be flown at that radius.
pub fn loiter_turn_m(min_radius_m: f64) -> f64 {
    let half = std::f64::consts::PI / SIDES as f64;
    2.0 * SIDES as f64 * half.tan() * min_radius_m
}

/// `path` with a loiter orbit inserted that adds a length within `extra_m` (m; the smallest
/// orbit that does): whole turns of a regular 36-gon (radius ≥ `min_radius_m`/cos(π/36) so
/// its corners can be flown at the minimum turn radius), tangent to the path at the first
/// vertex or segment midpoint where the orbit is clear of `corridor` and where the orbit's
/// joins leave the path flyable (from the start `heading`, a unit vector, when given) at the
/// minimum radius, or at the path's own radius when that is less. Failing that, for a
/// vehicle with no heading, an orbit ([`orbit_from_start`]) or an arc ([`arc_from_start`])
/// through the start. `None` when nothing fits.
pub fn insert_loiter(
    path: &Polyline,
    extra_m: RangeInclusive<f64>,
    min_radius_m: f64,
    heading: Option<Point>,
    corridor: &Corridor,
) -> Option<Polyline> {
    let (lo, hi) = (*extra_m.start(), *extra_m.end());
    if !(lo > 0.0 && hi >= lo) {
        return None;
    }
    let keep_radius = flyable_radius_leaving(path, heading).min(min_radius_m) * (1.0 - 1e-6);
    let per_turn_unit = 2.0 * SIDES as f64 * (std::f64::consts::PI / SIDES as f64).sin();
    // A hair above the radius whose corners are flown at exactly the minimum, against
    // round-off.
    let r_min = min_radius_m / (std::f64::consts::PI / SIDES as f64).cos() * (1.0 + 1e-9);
    // At most MAX_LOITER_TURNS whole turns: a longer wait widens the orbit instead of
    // repeating it (a slow vehicle would otherwise expand millions of orbit points). First
    // the orbit that adds the least length (widened to reach it exactly), then the smallest
    // orbit with as many turns as the band allows (it fits where a wide one does not).
    let one_turn = loiter_turn_m(min_radius_m) * (1.0 + 1e-9);
    let exact = (lo / one_turn).floor().min(MAX_LOITER_TURNS);
    let most = (hi / one_turn).floor().min(MAX_LOITER_TURNS);
    let orbits = [
        (exact, lo / (exact * per_turn_unit)),
        (most, (lo / (most * per_turn_unit)).max(r_min)),
    ];
    let on_path = orbits
        .into_iter()
        .filter(|&(turns, _)| turns >= 1.0)
        .find_map(|(turns, r)| orbit_on_path(path, turns, r, heading, keep_radius, corridor));
    on_path.or_else(|| {
        // Failing a place on the path: a vehicle free to start in any direction may begin
        // on an orbit or an arc through its start (a start near its target leaves no room
        // ahead).
        let fit = Fit {
            base_m: path.length(),
            lo,
            hi,
            keep_radius,
            margin_m: corridor
                .keep_out
                .circle_clearance(path)
                .min(TRACKING_MARGIN_M),
            avoid_margin_m: clearance_before_entry(path, &corridor.avoid).min(ORBIT_ENTRY_MARGIN_M),
            corridor,
        };
        heading
            .is_none()
            .then(|| {
                orbit_from_start(path, r_min, &fit).or_else(|| arc_from_start(path, r_min, &fit))
            })
            .flatten()
    })
}

/// `path` with `turns` whole turns of the regular 36-gon of radius `r` inserted, tangent to
/// the path at the first segment midpoint or vertex where the orbit is clear of `corridor`
/// and the path stays flyable at `keep_radius` (from `heading`, when given).
fn orbit_on_path(
    path: &Polyline,
    turns: f64,
    r: f64,
    heading: Option<Point>,
    keep_radius: f64,
    corridor: &Corridor,
) -> Option<Polyline> {
    for (k, (a, b)) in path.segments().enumerate() {
        let dir = b - a;
        let len = dir.norm();
        if len == 0.0 {
            continue;
        }
        let u = dir * (1.0 / len);
        let left = Point::new(-u.y, u.x);
        for at in [a + dir * 0.5, b] {
            for side in [1.0, -1.0] {
                let centre = at + left * (side * r);
                let orbit = Circle::new(centre, r);
                if !orbit_clear(&orbit, corridor) {
                    continue;
                }
                let start = (at - centre).y.atan2((at - centre).x);
                let mut pts: Vec<Point> = path.points[..=k].to_vec();
                pts.push(at);
                for step in 1..=(SIDES * turns as usize) {
                    let ang = start + side * std::f64::consts::TAU * step as f64 / SIDES as f64;
                    pts.push(centre + Point::from_angle(ang) * r);
                }
                pts.extend_from_slice(&path.points[k + 1..]);
                pts.dedup();
                let looped = Polyline::new(pts);
                if flyable_radius_leaving(&looped, heading) >= keep_radius {
                    return Some(looped);
                }
            }
        }
    }
    None
}

/// What a loiter from the start must satisfy.
struct Fit<'a> {
    /// Length of the path without it, m.
    base_m: f64,
    /// Least length to add, m.
    lo: f64,
    /// Most length to add, m.
    hi: f64,
    /// Smallest turn radius the result may need, m.
    keep_radius: f64,
    /// Least clearance from the critical areas, m: [`TRACKING_MARGIN_M`], or the path's own
    /// when that is less.
    margin_m: f64,
    /// Least clearance from the avoided discs before the last segment (which ends on the
    /// detection circle), m: [`ORBIT_ENTRY_MARGIN_M`], or the path's own when that is less.
    avoid_margin_m: f64,
    corridor: &'a Corridor<'a>,
}

impl Fit<'_> {
    /// `looped` adds a length in [lo, hi] (to round-off: the added length jumps where an arc
    /// wraps from 2π to 0, so a bisection there finds no root), `corridor` admits it with
    /// `margin_m` from the critical areas, and it can be flown at `keep_radius` (no heading
    /// at the start).
    fn admits(&self, looped: &Polyline) -> bool {
        let added = looped.length() - self.base_m;
        let tol = 1e-6 * self.hi.max(1.0);
        added >= self.lo - tol
            && added <= self.hi + tol
            && self.corridor.admits(looped)
            && self.corridor.keep_out.circle_clearance(looped) >= self.margin_m - 1e-6
            && clearance_before_entry(looped, &self.corridor.avoid) >= self.avoid_margin_m - 1e-6
            && enters_steeply(looped, &self.corridor.avoid)
            && flyable_radius_leaving(looped, None) >= self.keep_radius
    }
}

/// Whether the last segment of `path` crosses each disc of `avoid` that it ends on (the
/// detection circle, at the entry point) steeply enough ([`crosses_steeply`]).
fn enters_steeply(path: &Polyline, avoid: &[Circle]) -> bool {
    let [.., from, entry] = path.points.as_slice() else {
        return true;
    };
    avoid
        .iter()
        .filter(|c| c.on_boundary(*entry, 1e-6))
        .all(|c| crosses_steeply(*from, *entry, c))
}

/// Least clearance of `path` from the discs `avoid`, m, up to its last segment (the one that
/// ends on the detection circle, at the entry point) or, for one segment, at its start.
fn clearance_before_entry(path: &Polyline, avoid: &[Circle]) -> f64 {
    let head = &path.points[..path.points.len().saturating_sub(1).max(1)];
    let before = Polyline::new(head.to_vec());
    avoid
        .iter()
        .map(|c| {
            before
                .clearance(c)
                .min(head[0].distance(c.center) - c.radius)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Where [`orbit_from_start`] may put its circle's centre: the angle from straight behind
/// the start (the direction away from the path's second point), rad, in the order tried.
const START_ORBIT_OFFSETS: [f64; 9] = [0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0];

/// `path` begun on an orbit through its start, for a vehicle with no initial heading: the
/// vehicle flies `A` = 2πk + α around the circle (36 equal chords per turn begun, every chord
/// ≤ 10°) and leaves it on the tangent to the path's second point. The centre lies behind the
/// start at one of [`START_ORBIT_OFFSETS`] (so the circle reaches little ahead, where a start
/// near its target has no room); for each, the most whole turns k whose smallest circle
/// (radius `r_min`) adds at most `fit.hi`, at that radius when it adds at least `fit.lo`,
/// else at the radius (by bisection) that adds `fit.lo`. The first that `fit` admits.
fn orbit_from_start(path: &Polyline, r_min: f64, fit: &Fit) -> Option<Polyline> {
    let (&s, &b) = (path.points.first()?, path.points.get(1)?);
    let away = s - b;
    if away.norm() == 0.0 {
        return None;
    }
    let behind = away.y.atan2(away.x);
    let max_turns = (fit.hi / (std::f64::consts::TAU * r_min))
        .floor()
        .min(MAX_LOITER_TURNS);
    for offset in START_ORBIT_OFFSETS {
        for side in [1.0, -1.0] {
            let orbit =
                |r: f64, turns: f64| start_orbit_path(path, behind + offset, r, side, turns);
            let added = |r: f64, turns: f64| orbit(r, turns).map(|p| p.length() - fit.base_m);
            let Some((turns, at_min)) = (0..=max_turns as usize).rev().find_map(|k| {
                let k = k as f64;
                added(r_min, k).filter(|&a| a <= fit.hi).map(|a| (k, a))
            }) else {
                continue;
            };
            let r = if at_min >= fit.lo {
                r_min
            } else {
                let r_max = r_min + fit.lo;
                if added(r_max, turns).is_none_or(|a| a < fit.lo) {
                    continue;
                }
                let short = at_min - fit.lo;
                bisect(
                    |r| added(r, turns).map_or(f64::NAN, |a| a - fit.lo),
                    r_min,
                    r_max,
                    short,
                )
            };
            if let Some(p) = orbit(r, turns).filter(|p| fit.admits(p)) {
                return Some(p);
            }
        }
    }
    None
}

/// `path` begun on an arc of the circle of radius `r` through its start, for a vehicle
/// with no initial heading: less than one turn (so shorter waits than
/// [`orbit_from_start`]'s), its centre swept around the start (sampled at
/// [`START_ORBIT_SAMPLES`] angles) and each sign change of the added length minus `fit.lo`
/// bisected. Of the solutions that `fit` admits, the one whose circle reaches least far
/// ahead.
fn arc_from_start(path: &Polyline, r: f64, fit: &Fit) -> Option<Polyline> {
    let (&s, &b) = (path.points.first()?, path.points.get(1)?);
    let ahead = b - s;
    if ahead.norm() == 0.0 {
        return None;
    }
    let ahead = ahead * (1.0 / ahead.norm());
    let angle_of = |j: usize| std::f64::consts::TAU * j as f64 / START_ORBIT_SAMPLES as f64;
    let mut found: Vec<(f64, Polyline)> = Vec::new();
    for side in [1.0, -1.0] {
        let orbit = |angle: f64| start_orbit_path(path, angle, r, side, 0.0);
        let short = |angle: f64| orbit(angle).map(|p| p.length() - fit.base_m - fit.lo);
        for j in 0..START_ORBIT_SAMPLES {
            let (lo, hi) = (angle_of(j), angle_of(j + 1));
            let (Some(f_lo), Some(f_hi)) = (short(lo), short(hi)) else {
                continue;
            };
            if f_lo.signum() == f_hi.signum() {
                continue;
            }
            let angle = bisect(|a| short(a).unwrap_or(f64::NAN), lo, hi, f_lo);
            if let Some(looped) = orbit(angle).filter(|p| fit.admits(p)) {
                found.push((Point::from_angle(angle).dot(ahead), looped));
            }
        }
    }
    found
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, p)| p)
}

/// Centre angles sampled by [`arc_from_start`].
const START_ORBIT_SAMPLES: usize = 72;

/// The root of `f` in [`lo`, `hi`] (where `f(lo)` = `f_lo` and `f(hi)` has the other sign) by
/// bisection to machine precision.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, f_lo: f64) -> f64 {
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let f_mid = f(mid);
        if f_mid.is_nan() {
            break;
        }
        if f_mid.signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// `path` with its start replaced by an orbit: centre at the start + `r`·(cos `angle`,
/// sin `angle`), flown counter-clockwise (`side` = 1) or clockwise (−1) for `turns` whole
/// turns and the arc to the tangent point towards the path's second point, in 36 equal
/// chords per turn begun. `None` when that point lies inside the orbit.
fn start_orbit_path(
    path: &Polyline,
    angle: f64,
    r: f64,
    side: f64,
    turns: f64,
) -> Option<Polyline> {
    let (s, b) = (path.points[0], path.points[1]);
    let centre = s + Point::from_angle(angle) * r;
    let to_b = b - centre;
    let d = to_b.norm();
    if d <= r {
        return None;
    }
    let tau = std::f64::consts::TAU;
    let from = angle + std::f64::consts::PI;
    let exit = to_b.y.atan2(to_b.x) - side * (r / d).acos();
    let arc = (side * (exit - from)).rem_euclid(tau) + turns * tau;
    let chords = 36 * (turns as usize + 1);
    let mut points: Vec<Point> = (0..=chords)
        .map(|j| centre + Point::from_angle(from + side * arc * j as f64 / chords as f64) * r)
        .collect();
    points[0] = s;
    points.extend_from_slice(&path.points[1..]);
    points.dedup();
    Some(Polyline::new(points))
}

/// How far a loiter orbit keeps outside the detection circle (an avoided disc), m: the
/// tracking error of a flown orbit is a few metres [found by the campaign: mixed-3051's orbit,
/// 1.6 m outside the circle, was crossed in flight 44 s before TOT*]. Less than the keep-out
/// [`TRACKING_MARGIN_M`]: crossing the circle early costs time, not safety, and with 20 m
/// mixed-1073's orbit no longer fitted at 1.2 R_min and the one at R_min drifted 34 m (an
/// arrival 1.9 s early).
const ORBIT_ENTRY_MARGIN_M: f64 = 5.0;

/// The whole orbit lies in the area, [`TRACKING_MARGIN_M`] from every keep-out region (an
/// orbit is flown near the minimum radius, where the tracking law drifts outwards: a campaign
/// orbit without the margin was flown 12 m into a critical area) and
/// [`ORBIT_ENTRY_MARGIN_M`] outside every avoided disc.
fn orbit_clear(orbit: &Circle, corridor: &Corridor) -> bool {
    let (c, r) = (orbit.center, orbit.radius);
    let kept = r + TRACKING_MARGIN_M;
    c.x - r >= corridor.area_min.x
        && c.y - r >= corridor.area_min.y
        && c.x + r <= corridor.area_max.x
        && c.y + r <= corridor.area_max.y
        && corridor
            .keep_out
            .circles()
            .iter()
            .all(|k| c.distance(k.center) >= kept + k.radius)
        && corridor
            .avoid
            .iter()
            .all(|k| c.distance(k.center) >= r + k.radius + ORBIT_ENTRY_MARGIN_M)
        && corridor
            .keep_out
            .polygons()
            .iter()
            .all(|p| !p.contains(c) && p.boundary_distance(c) >= kept)
}
