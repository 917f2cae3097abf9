//! Distinct entry points on the target's detection circle (paper §I, §IV.C.3): members of a
//! team cross the circle at points at least a set angle apart, each moved as little as
//! possible from where its path would naturally cross.

use crate::geom::{Circle, KeepOut, Point, Polyline};
use std::f64::consts::TAU;

/// Entry angles (rad, counter-clockwise from east) at least `min_sep` apart on the circle,
/// minimising the squared displacement from `natural`. Exact: in sorted order the constraint
/// θ_{i+1} − θ_i ≥ s becomes "φ_i = θ_i − i·s is non-decreasing", an isotonic regression
/// solved by pool-adjacent-violators; the circle is handled by trying every cut between
/// neighbours and keeping the best layout whose wrap-around gap is also ≥ s. `None` when
/// n·s > 2π.
pub fn spread_angles(natural: &[f64], min_sep: f64) -> Option<Vec<f64>> {
    spread_angles_weighted(natural, &vec![1.0; natural.len()], min_sep)
}

/// [`spread_angles`] minimising the displacements squared and weighted by `weights` (one
/// positive weight per member): a heavy member moves little and the others make room.
pub fn spread_angles_weighted(natural: &[f64], weights: &[f64], min_sep: f64) -> Option<Vec<f64>> {
    let n = natural.len();
    if n <= 1 {
        return Some(natural.to_vec());
    }
    if n as f64 * min_sep > TAU + 1e-12 {
        return None;
    }
    let mut order: Vec<usize> = (0..n).collect();
    let wrapped: Vec<f64> = natural.iter().map(|a| a.rem_euclid(TAU)).collect();
    order.sort_by(|&a, &b| wrapped[a].total_cmp(&wrapped[b]).then(a.cmp(&b)));
    let mut best: Option<(f64, Vec<f64>)> = None;
    for cut in 0..n {
        // Unroll the circle starting at the cut-th member (later ones shifted by 2π).
        let seq: Vec<f64> = (0..n)
            .map(|k| {
                let i = order[(cut + k) % n];
                wrapped[i] + if cut + k >= n { TAU } else { 0.0 }
            })
            .collect();
        let shifted: Vec<f64> = seq
            .iter()
            .enumerate()
            .map(|(k, a)| a - k as f64 * min_sep)
            .collect();
        let w: Vec<f64> = (0..n).map(|k| weights[order[(cut + k) % n]]).collect();
        let fitted = pava(&shifted, &w);
        let theta: Vec<f64> = fitted
            .iter()
            .enumerate()
            .map(|(k, f)| f + k as f64 * min_sep)
            .collect();
        if theta[0] + TAU - theta[n - 1] < min_sep - 1e-12 {
            continue;
        }
        let cost: f64 = theta
            .iter()
            .zip(&seq)
            .zip(&w)
            .map(|((t, a), w)| w * (t - a).powi(2))
            .sum();
        if best.as_ref().is_none_or(|b| cost < b.0 - 1e-15) {
            let mut out = vec![0.0; n];
            for (k, t) in theta.into_iter().enumerate() {
                out[order[(cut + k) % n]] = t.rem_euclid(TAU);
            }
            best = Some((cost, out));
        }
    }
    best.map(|b| b.1)
}

/// Weighted least-squares non-decreasing fit of `y` (pool-adjacent-violators).
fn pava(y: &[f64], w: &[f64]) -> Vec<f64> {
    // (weighted mean, total weight, members)
    let mut blocks: Vec<(f64, f64, usize)> = Vec::new();
    for (&v, &wv) in y.iter().zip(w) {
        blocks.push((v, wv, 1));
        while blocks.len() > 1 && blocks[blocks.len() - 2].0 > blocks[blocks.len() - 1].0 {
            let (b, wb, nb) = blocks.pop().unwrap_or((0.0, 0.0, 0));
            if let Some(last) = blocks.last_mut() {
                let total = last.1 + wb;
                last.0 = (last.0 * last.1 + b * wb) / total;
                last.1 = total;
                last.2 += nb;
            }
        }
    }
    blocks
        .into_iter()
        .flat_map(|(m, _, k)| std::iter::repeat_n(m, k))
        .collect()
}

/// The angle of `p` seen from the circle's centre, rad.
pub fn angle_on(circle: &Circle, p: Point) -> f64 {
    let d = p - circle.center;
    d.y.atan2(d.x)
}

/// Smallest angle at which a redirected leg, or the leg in after a loiter from the start,
/// may cross the detection circle, rad: a leg that grazes it is crossed early by a few metres
/// of tracking error (teams-1067: a tangent leg, 1.05 s early; mixed-3301: a loiter from a
/// start 12 m outside the circle came back in at 1.4°, 3 m off the path, 72 m and 1.1 s
/// early).
const MIN_CROSSING_RAD: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// Whether the leg from `from` to `entry` (a point of `circle`) crosses into it at
/// [`MIN_CROSSING_RAD`] or more.
pub(super) fn crosses_steeply(from: Point, entry: Point, circle: &Circle) -> bool {
    let leg = entry - from;
    let inward = (circle.center - entry) * (1.0 / circle.radius.max(1e-9));
    leg.dot(inward) >= MIN_CROSSING_RAD.sin() * leg.norm()
}

/// `path` redirected to enter `circle` at angle `theta`: it is followed until it first comes
/// within `approach_m` of the circle, then flies straight to the new entry point and on to the
/// centre (the target). `None` when that leg would enter a keep-out region, cross the circle
/// before the new entry point or at less than [`MIN_CROSSING_RAD`].
pub fn redirect(
    path: &Polyline,
    circle: &Circle,
    theta: f64,
    approach_m: f64,
    keep_out: &KeepOut,
) -> Option<Polyline> {
    let approach = Approach::of(path, circle, theta, approach_m)?;
    approach.leg_in(Vec::new(), keep_out)
}

/// How far before the new entry angle [`redirect_along_ring`] leaves the ring for its straight
/// leg in, rad, in the order tried (30°, 45°, 20°, 60°). From a ring at twice the circle's
/// radius R (the default approach) the chords of 20°, 30° and 45° cross the circle at 52°, 36°
/// and 16° from its tangent and the 60° one grazes it; from a ring at 5R the 60° one crosses
/// at 19°, from one at 1.25R only the 20° one is steep enough (22°).
const RING_LEADS_RAD: [f64; 4] = [0.52, 0.79, 0.35, 1.05];

/// Longest step of the polyline that follows the ring, rad: its chords stay within
/// ρ·(1 − cos 5°), 0.4 % of the ring's radius ρ, inside the ring.
const RING_STEP_RAD: f64 = 0.175;

/// [`redirect`] for an entry that no straight leg from the approach ring reaches (a path that
/// comes in along the circle crosses it at a grazing angle, or early): from the point where
/// the path first comes within `approach_m` of the circle it follows that ring, the short way
/// round, to a lead angle before `theta`, then flies straight to the new entry point and on
/// to the centre. The first lead of [`RING_LEADS_RAD`] whose legs pass [`redirect`]'s tests
/// (clear, the circle first crossed at the entry point, at least [`MIN_CROSSING_RAD`]) is
/// taken; `None` when none does, or when the entry is reached without following the ring.
pub fn redirect_along_ring(
    path: &Polyline,
    circle: &Circle,
    theta: f64,
    approach_m: f64,
    keep_out: &KeepOut,
) -> Option<Polyline> {
    let approach = Approach::of(path, circle, theta, approach_m)?;
    let ring_radius = circle.radius + approach_m;
    let from = angle_on(circle, approach.turn);
    // Signed angle from the turn point to the entry, the short way round, in (−π, π].
    let to_go = std::f64::consts::PI - (std::f64::consts::PI - (theta - from)).rem_euclid(TAU);
    RING_LEADS_RAD.iter().find_map(|&lead| {
        let sweep = to_go - lead.copysign(to_go);
        if sweep * to_go <= 0.0 {
            return None;
        }
        let steps = (sweep.abs() / RING_STEP_RAD).ceil().max(1.0) as usize;
        let arc = (1..=steps)
            .map(|k| {
                let angle = from + sweep * k as f64 / steps as f64;
                circle.center + Point::from_angle(angle) * ring_radius
            })
            .collect();
        approach.leg_in(arc, keep_out)
    })
}

/// A path's approach to a new entry point: the path as flown up to its turn point, where it
/// first comes within the approach distance of the circle.
struct Approach<'a> {
    circle: &'a Circle,
    /// The path up to and including the turn point.
    flown: Vec<Point>,
    turn: Point,
    entry: Point,
}

impl<'a> Approach<'a> {
    fn of(path: &Polyline, circle: &'a Circle, theta: f64, approach_m: f64) -> Option<Self> {
        let entry = circle.center + Point::from_angle(theta) * circle.radius;
        let ring = Circle::new(circle.center, circle.radius + approach_m);
        let (turn, flown_m) = path.first_entry(&ring)?;
        let mut flown: Vec<Point> = Vec::new();
        let mut acc = 0.0;
        for (a, b) in path.segments() {
            flown.push(a);
            acc += a.distance(b);
            if acc >= flown_m {
                break;
            }
        }
        flown.push(turn);
        Some(Self {
            circle,
            flown,
            turn,
            entry,
        })
    }

    /// The path flown to the turn point, then through `via` and straight to the entry point
    /// and the centre; `None` when the legs from the turn point enter a keep-out region, the
    /// circle is crossed before the entry point, or the last leg crosses it at less than
    /// [`MIN_CROSSING_RAD`].
    fn leg_in(&self, via: Vec<Point>, keep_out: &KeepOut) -> Option<Polyline> {
        let circle = self.circle;
        let mut legs = vec![self.turn];
        legs.extend(via);
        legs.push(self.entry);
        let from = legs[legs.len() - 2];
        let mut pts = self.flown.clone();
        pts.extend(&legs[1..]);
        pts.push(circle.center);
        pts.dedup();
        let new = Polyline::new(pts);
        let (first, _) = new.first_entry(circle)?;
        let clear = keep_out.path_is_clear(&Polyline::new(legs));
        let steep = crosses_steeply(from, self.entry, circle);
        let at_entry = first.distance(self.entry) <= 1e-6 * circle.radius.max(1.0);
        (at_entry && clear && steep).then_some(new)
    }
}
