//! Flying a path: the flyable reference (every corner rounded by a circular fillet, sampled
//! densely with its curvature), unicycle kinematics with the turn rate bounded by v/R_min, and
//! a path-following law (the constant-speed path-following form of algorithms.md §8).
//!
//! Law: with e the signed lateral error (left positive), θe the heading error and κ the
//! reference curvature, ω = v·κ − v·(e/L² + 2·sin θe/L), saturated at v/R_min. On a straight
//! line the linearised errors obey e'' + (2v/L)e' + (v/L)²e = 0, critically damped:
//! e(t) = (e₀ + (v·e₀/L + e₀′)·t)·e^(−vt/L) — the closed form the tests check.

use crate::geom::{KeepOut, Point, Polyline, corner_half_tangents, corner_share};
use nalgebra::{Isometry2, Point2, Rotation2, UnitComplex, Vector2};

/// A densely sampled flyable reference: points, headings, curvatures, arc lengths.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Reference {
    /// Samples, m.
    pub points: Vec<Point>,
    /// Heading at each sample, rad.
    pub heading: Vec<f64>,
    /// Signed curvature at each sample, 1/m (left turns positive).
    pub curvature: Vec<f64>,
    /// Arc length from the first sample, m.
    pub s: Vec<f64>,
}

/// Arc sample spacing of the fillets, m.
const ARC_STEP_M: f64 = 10.0;

impl Reference {
    /// `path` with each corner rounded by a fillet of radius `radius_m` (smaller where the
    /// adjacent segments cannot hold it: at most half of each is used).
    pub fn new(path: &Polyline, radius_m: f64) -> Self {
        Self::clear_of(path, radius_m, &KeepOut::default(), None)
    }

    /// Like [`Reference::new`], but a fillet that would cut into `keep_out` (a fillet lies
    /// inside its corner, where the obstacle a path bends around usually is) is halved until
    /// it does not, down to the sharp corner. With the vehicle's `heading` (rad) at the
    /// path's start, the straight piece from the start to the first fillet carries the
    /// curvature that turns the heading onto it over its length: a departure turn's first
    /// chord leaves 5° off the heading, and a reference straight there let the law turn at
    /// under half its rate, fall outside the turn and never catch up while the turn went on
    /// at the minimum radius [cluttered-3708: 25 m outwards over a 204° turn, 4 m into a
    /// critical area the path cleared by 21 m].
    pub fn clear_of(
        path: &Polyline,
        radius_m: f64,
        keep_out: &KeepOut,
        heading: Option<f64>,
    ) -> Self {
        let p = &path.points;
        let mut out = Builder::default();
        if p.len() < 2 {
            out.push(p.first().copied().unwrap_or_default(), 0.0, 0.0);
            return out.finish();
        }
        let dir = |a: Point, b: Point| {
            let d = b - a;
            d * (1.0 / d.norm().max(1e-12))
        };
        // Each segment is shared between its two corners in proportion to their demands, as
        // the turn check (`geom::flyable_radius`) shares it, so a path that passes that
        // check gets fillets of the full radius.
        let half_tan = corner_half_tangents(p);
        let share = |j: usize, at: usize| corner_share(p, &half_tan, j, at);
        let mut cursor = p[0];
        // The curvature of the first straight piece (to `to`, along `u`), 1/m.
        let lead_in = |to: Point, u: Point| {
            let d = p[0].distance(to);
            let kappa = heading.filter(|_| d > 1e-9).map_or(0.0, |h| {
                let from = Point::from_angle(h);
                from.cross(u).atan2(from.dot(u)) / d
            });
            if kappa.abs() * radius_m <= 1.0 + 1e-6 {
                kappa
            } else {
                0.0
            }
        };
        for i in 1..p.len() {
            let u_in = dir(p[i - 1], p[i]);
            let kappa = |to: Point| if i == 1 { lead_in(to, u_in) } else { 0.0 };
            if i + 1 == p.len() {
                out.line(cursor, p[i], u_in, kappa(p[i]));
                break;
            }
            let u_out = dir(p[i], p[i + 1]);
            let turn = u_in.cross(u_out).atan2(u_in.dot(u_out));
            if turn.abs() < 1e-9 {
                continue;
            }
            let half_tan = (0.5 * turn.abs()).tan();
            let room = share(i - 1, i).min(share(i, i));
            let mut tangent = (radius_m * half_tan).min(room).min(cursor.distance(p[i]));
            for _ in 0..8 {
                let arc = arc_points(p[i] - u_in * tangent, u_in, turn, tangent / half_tan);
                if Polyline::new(arc)
                    .segments()
                    .all(|(a, b)| !keep_out.segment_hits(a, b))
                {
                    break;
                }
                tangent *= 0.5;
            }
            let a = p[i] - u_in * tangent;
            let b = p[i] + u_out * tangent;
            out.line(cursor, a, u_in, kappa(a));
            out.arc(a, u_in, turn, tangent / half_tan);
            cursor = b;
        }
        out.finish()
    }

    /// Total arc length, m.
    pub fn length(&self) -> f64 {
        self.s.last().copied().unwrap_or(0.0)
    }

    /// As a polyline.
    pub fn polyline(&self) -> Polyline {
        Polyline::new(self.points.clone())
    }

    /// The nearest sample to `p` at or after `from` within `window` samples: its index.
    pub fn progress(&self, p: Point, from: usize, window: usize) -> usize {
        let end = (from + window).min(self.points.len());
        (from..end)
            .min_by(|&a, &b| {
                self.points[a]
                    .distance(p)
                    .total_cmp(&self.points[b].distance(p))
            })
            .unwrap_or(from)
    }
}

#[derive(Default)]
struct Builder {
    r: Vec<(Point, f64, f64)>,
}

impl Builder {
    fn push(&mut self, p: Point, heading: f64, curvature: f64) {
        if self.r.last().is_some_and(|l| l.0.distance(p) < 1e-9) {
            self.r.pop();
        }
        self.r.push((p, heading, curvature));
    }

    /// Samples a straight piece every ARC_STEP_M (so progress search stays local), with the
    /// curvature `kappa` (1/m) the law is to fly it with (0 but for a lead-in turn).
    fn line(&mut self, a: Point, b: Point, u: Point, kappa: f64) {
        let heading = u.y.atan2(u.x);
        let n = ((a.distance(b) / ARC_STEP_M).ceil() as usize).max(1);
        for k in 0..=n {
            self.push(a + (b - a) * (k as f64 / n as f64), heading, kappa);
        }
    }

    /// An arc from `a` leaving along `u`, turning by `turn` rad on radius `r`.
    fn arc(&mut self, a: Point, u: Point, turn: f64, r: f64) {
        let h0 = u.y.atan2(u.x);
        let pts = arc_points(a, u, turn, r);
        let n = pts.len() - 1;
        for (k, p) in pts.into_iter().enumerate() {
            self.push(p, h0 + turn * k as f64 / n as f64, turn.signum() / r);
        }
    }

    fn finish(self) -> Reference {
        let mut s = Vec::with_capacity(self.r.len());
        let mut acc = 0.0;
        for (k, r) in self.r.iter().enumerate() {
            if k > 0 {
                acc += self.r[k - 1].0.distance(r.0);
            }
            s.push(acc);
        }
        Reference {
            points: self.r.iter().map(|r| r.0).collect(),
            heading: self.r.iter().map(|r| r.1).collect(),
            curvature: self.r.iter().map(|r| r.2).collect(),
            s,
        }
    }
}

/// Samples (every ARC_STEP_M, at least 3) of the arc from `a` leaving along `u`, turning by
/// `turn` rad on radius `r`.
pub(super) fn arc_points(a: Point, u: Point, turn: f64, r: f64) -> Vec<Point> {
    let normal = Point::new(-u.y, u.x) * turn.signum();
    let centre = a + normal * r;
    let start = (a - centre).y.atan2((a - centre).x);
    let n = ((r * turn.abs() / ARC_STEP_M).ceil() as usize).max(2);
    (0..=n)
        .map(|k| centre + Point::from_angle(start + turn * k as f64 / n as f64) * r)
        .collect()
}

/// A unicycle's state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pose {
    /// Position, m.
    pub at: Point,
    /// Heading, rad counter-clockwise from east.
    pub heading: f64,
}

/// The path-following law's turn rate (rad/s) at `pose`, speed `v`, against `reference`
/// around sample `k`, with length scale `l_m` and turn-rate bound v/`r_min_m`.
pub fn turn_rate(
    pose: Pose,
    v: f64,
    reference: &Reference,
    k: usize,
    l_m: f64,
    r_min_m: f64,
) -> f64 {
    let (e, theta_e, kappa) = errors(pose, reference, k);
    let omega = v * kappa - v * (e / (l_m * l_m) + 2.0 * theta_e.sin() / l_m);
    let bound = v / r_min_m;
    omega.clamp(-bound, bound)
}

/// Signed lateral error (m, left of the path positive), heading error (rad) and reference
/// curvature at sample `k`'s segment.
pub fn errors(pose: Pose, reference: &Reference, k: usize) -> (f64, f64, f64) {
    let n = reference.points.len();
    let q = &reference.points;
    // The segment the pose is on: sample k's own, or the one into k while the pose has not
    // reached k (progress picks the nearest sample, up to half a sample ahead; reading the
    // next segment's curvature there dropped a fillet's curvature to the 0 of the short
    // straight after it, every 10° of a departure turn, and the vehicle drifted outwards).
    let behind = k > 0 && k + 1 < n && (pose.at - q[k]).dot(q[k + 1] - q[k]) < 0.0;
    let (i, j) = if k + 1 < n && !behind {
        (k, k + 1)
    } else {
        (k.saturating_sub(1), k)
    };
    let (a, b) = (reference.points[i], reference.points[j]);
    // The segment's frame: origin a, x along a→b. The lateral error is the pose's y in it
    // (the same for every foot point on the segment's line), the heading error its angle.
    let d = b - a;
    let frame = Isometry2::new(a.into(), d.y.atan2(d.x));
    let local = frame.inverse_transform_point(&Point2::from(Vector2::from(pose.at)));
    let theta_e = (frame.rotation.inverse() * UnitComplex::new(pose.heading)).angle();
    (local.y, theta_e, reference.curvature[i])
}

/// The track a vehicle leaving `pose` flies along `reference` under the path-following law
/// (length scale `l_m`, turns no tighter than `r_min_m`): its positions every `step_m` of
/// flight, until `done` holds for one or after `flight_m` of flight. The law's geometry does
/// not depend on the speed (the turn rate and its bound both scale with v), so this is the
/// simulated track at any speed profile, up to the step.
pub fn dry_run(
    pose: Pose,
    reference: &Reference,
    l_m: f64,
    r_min_m: f64,
    flight_m: f64,
    step_m: f64,
    done: impl Fn(Point) -> bool,
) -> Vec<Point> {
    let (mut pose, mut k) = (pose, 0);
    let mut track = vec![pose.at];
    let mut flown = 0.0;
    while flown < flight_m && !done(pose.at) {
        k = reference.progress(pose.at, k, 40);
        let omega = turn_rate(pose, 1.0, reference, k, l_m, r_min_m);
        pose = step(pose, 1.0, omega, step_m);
        flown += step_m;
        track.push(pose.at);
    }
    track
}

/// One exact unicycle step of `h` seconds at speed `v` and turn rate `omega`.
pub fn step(pose: Pose, v: f64, omega: f64, h: f64) -> Pose {
    let psi = pose.heading;
    let turn = omega * h;
    // The displacement in the body frame (x ahead, y left): a chord of the turn circle,
    // (r·sin Δ, r·(1 − cos Δ)) with 1 − cos Δ = 2·sin²(Δ/2) (no cancellation for small Δ).
    let ahead = if omega.abs() < 1e-12 {
        Vector2::new(v * h, 0.0)
    } else {
        let r = v / omega;
        Vector2::new(r * turn.sin(), 2.0 * r * (0.5 * turn).sin().powi(2))
    };
    Pose {
        at: pose.at + Point::from(Rotation2::new(psi) * ahead),
        heading: wrap(psi + turn),
    }
}

/// An angle in (−π, π].
pub fn wrap(a: f64) -> f64 {
    let t = a.rem_euclid(std::f64::consts::TAU);
    if t > std::f64::consts::PI {
        t - std::f64::consts::TAU
    } else {
        t
    }
}
