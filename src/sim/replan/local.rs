//! The local replanners around a pop-up threat (paper §III.C, Bortoff 2000; algorithms.md §7):
//! the chain of masses (equilibrium as the minimiser of its energy, by argmin's L-BFGS) and
//! the scanning route. Every path here is a vehicle's remaining path: its first point is where
//! the vehicle is now.

use super::Input;
use crate::candidates::resample;
use crate::gate::TRACKING_MARGIN_M;
use crate::geom::{Circle, KeepOut, Point, Polyline};
use crate::scenario::Threat;
use crate::sim::track::Pose;
use crate::solve_log::{self, Call, Size, Solver, Verdict};
use argmin::core::{CostFunction, Error, Executor, Gradient, State};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::quasinewton::LBFGS;

/// The arc lengths (m) where `path` first enters and last leaves `circle`; `None` when it
/// never enters. A path ending inside leaves at its end.
pub fn span_inside(path: &Polyline, circle: &Circle) -> Option<(f64, f64)> {
    let mut first = None;
    let mut last = None;
    let mut flown = 0.0;
    for (a, b) in path.segments() {
        let len = a.distance(b);
        if circle.segment_hits(a, b) {
            let ts = circle.segment_crossings(a, b);
            let t_in = if circle.contains(a) {
                0.0
            } else {
                ts.first().copied().unwrap_or(0.0)
            };
            let t_out = if circle.contains(b) {
                1.0
            } else {
                ts.last().copied().unwrap_or(1.0)
            };
            first.get_or_insert(flown + t_in * len);
            last = Some(flown + t_out * len);
        }
        flown += len;
    }
    Some((first?, last?))
}

/// The energy of the chain in km: springs (k_s/2)Σ‖x_{i+1} − x_i‖² plus Σ_i Σ_j c_j/‖x_i − r_j‖⁴;
/// the ends are fixed, the parameters are the interior masses (x, y interleaved, km) in one
/// nalgebra vector, argmin's nalgebra backend doing L-BFGS's vector algebra.
type Masses = nalgebra::DVector<f64>;

struct Chain {
    a: Point,
    b: Point,
    spring: f64,
    /// (centre in km, strength c).
    repellers: Vec<(Point, f64)>,
}

impl Chain {
    fn node(&self, x: &Masses, i: usize, n: usize) -> Point {
        if i == 0 {
            self.a
        } else if i == n {
            self.b
        } else {
            Point::new(x[2 * (i - 1)], x[2 * (i - 1) + 1])
        }
    }
}

impl CostFunction for Chain {
    type Param = Masses;
    type Output = f64;
    fn cost(&self, x: &Masses) -> Result<f64, Error> {
        let n = x.len() / 2 + 1;
        let mut e = 0.0;
        for i in 0..n {
            let d = self.node(x, i + 1, n) - self.node(x, i, n);
            e += 0.5 * self.spring * d.dot(d);
        }
        for i in 1..n {
            let p = self.node(x, i, n);
            for &(r, c) in &self.repellers {
                let d2 = (p - r).dot(p - r).max(1e-12);
                e += c / (d2 * d2);
            }
        }
        Ok(e)
    }
}

impl Gradient for Chain {
    type Param = Masses;
    type Gradient = Masses;
    fn gradient(&self, x: &Masses) -> Result<Masses, Error> {
        let n = x.len() / 2 + 1;
        let mut g = Masses::zeros(x.len());
        for i in 1..n {
            let p = self.node(x, i, n);
            let spring = (p * 2.0 - self.node(x, i - 1, n) - self.node(x, i + 1, n)) * self.spring;
            let mut f = spring;
            for &(r, c) in &self.repellers {
                let d = p - r;
                let d2 = d.dot(d).max(1e-12);
                // ∂/∂p c·(d·d)⁻² = −4c·d/(d·d)³
                f = f + d * (-4.0 * c / (d2 * d2 * d2));
            }
            g[2 * (i - 1)] = f.x;
            g[2 * (i - 1) + 1] = f.y;
        }
        Ok(g)
    }
}

/// The chain of masses for `input`: its remaining path bent round the pop-up, the chain's
/// ends no nearer the vehicle than two minimum turn radii.
pub(super) fn chain(input: &Input) -> Option<Polyline> {
    let threats: Vec<Threat> = input.world.known_threats().cloned().collect();
    let masses = input.world.file().sim.chain_masses as usize;
    let lead_m = 2.0 * input.r_min_m();
    chain_of_masses(
        &input.rest,
        input.popup,
        &threats,
        input.keep_out,
        masses,
        lead_m,
    )
}

/// The scanning route for `input`, its turns a little wider than the minimum: drawn as
/// chords, an arc at exactly R_min fails the timing stage's turn check (392 m for 400 m on the
/// paper pop-up).
pub(super) fn scan(input: &Input) -> Option<Polyline> {
    let r = SCAN_TURN_MARGIN * input.r_min_m();
    scanning_route(input.pose, &input.rest, input.popup, input.keep_out, r)
}

/// Radius of the scanning route's turns, as a multiple of the minimum turn radius.
const SCAN_TURN_MARGIN: f64 = 1.05;

/// Chain of masses: the section of `path` from three danger radii before it enters the
/// pop-up's danger area (but no nearer the vehicle than `lead_m`, so the vehicle is not asked
/// to turn on the spot) to three after it leaves becomes `masses` equal pieces, ends fixed,
/// pushed out by every threat within reach (the pop-up ten times harder: a higher priority).
/// The repulsion doubles from weak until the equilibrium clears the pop-up's danger area and
/// every critical area of `keep_out`, then is bisected down to the weakest that still clears:
/// the least deformed chain. `None` when none clears.
pub fn chain_of_masses(
    path: &Polyline,
    popup: &Threat,
    threats: &[Threat],
    keep_out: &KeepOut,
    masses: usize,
    lead_m: f64,
) -> Option<Polyline> {
    let danger = popup.danger_circle();
    let (s_in, s_out) = span_inside(path, &danger)?;
    // Ends three danger radii out (or where the vehicle is): room for a taut detour.
    let margin = 3.0 * danger.radius;
    let s_a = (s_in - margin).max(lead_m.min(0.5 * s_in));
    let s_b = (s_out + margin).min(path.length());
    let section = path.slice(s_a, s_b);
    let (a, b) = (path.point_at(s_a), path.point_at(s_b));
    if danger.contains(a) || danger.contains(b) {
        return None; // an end inside the danger area cannot be cleared with fixed ends
    }
    let km = |p: Point| (p - a) * 1e-3;
    let m = |q: Point| a + q * 1e3;
    let n = masses.max(4);
    let init: Vec<Point> = resample(&section, n)
        .into_iter()
        .map(|p| push_out(p, &danger, b - a))
        .collect();
    let reach = section.length() + 3.0 * danger.radius;
    let near: Vec<&Threat> = threats
        .iter()
        .filter(|t| t.center_m.distance(a).min(t.center_m.distance(b)) < reach)
        .collect();
    let x0 = Masses::from_iterator(
        2 * (n - 1),
        init[1..n].iter().flat_map(|p| [km(*p).x, km(*p).y]),
    );
    let r_km = danger.radius * 1e-3;
    // The weakest chain that clears would skim the other critical areas it bends towards; it
    // keeps the tracking margin from them (or the section's own clearance, when less).
    let others: Vec<Circle> = threats
        .iter()
        .filter(|t| t.id != popup.id)
        .map(Threat::critical_circle)
        .collect();
    let clearance = |p: &Polyline| {
        others
            .iter()
            .map(|c| p.clearance(c))
            .fold(f64::INFINITY, f64::min)
    };
    let keep_m = clearance(&section).min(TRACKING_MARGIN_M);
    let equilibrium = |strength: f64, x: Masses| -> Option<(Masses, Option<Polyline>)> {
        let chain = Chain {
            a: km(a),
            b: km(b),
            spring: 1.0,
            repellers: near
                .iter()
                .map(|t| {
                    let priority = if t.id == popup.id { 10.0 } else { 1.0 };
                    (km(t.center_m), priority * t.power * strength)
                })
                .collect(),
        };
        let x = minimise(chain, x)?;
        let pts: Vec<Point> = std::iter::once(a)
            .chain(x.as_slice().chunks(2).map(|c| m(Point::new(c[0], c[1]))))
            .chain(std::iter::once(b))
            .collect();
        let line = Polyline::new(pts);
        let clear = line.clearance(&danger) >= 0.0
            && keep_out.path_is_clear(&line)
            && clearance(&line) >= keep_m;
        Some((x, clear.then_some(line)))
    };
    // Double the repulsion from weak until the chain clears, then bisect (in log scale)
    // between the last two strengths: the least deformed chain that clears.
    let search = |steps: &mut u64| -> Option<(f64, Polyline)> {
        let mut strength = 1e-3 * r_km.powi(4);
        let (mut x, mut found) = (x0, None);
        for _ in 0..24 {
            *steps += 1;
            let (next, line) = equilibrium(strength, x)?;
            x = next;
            if let Some(line) = line {
                found = Some((strength, x.clone(), line));
                break;
            }
            strength *= 2.0;
        }
        let (mut hi, mut x_hi, mut best) = found?;
        let mut lo = hi / 2.0;
        for _ in 0..4 {
            *steps += 1;
            let mid = (lo * hi).sqrt();
            match equilibrium(mid, x_hi.clone())? {
                (xm, Some(line)) => (hi, x_hi, best) = (mid, xm, line),
                _ => lo = mid,
            }
        }
        Some((hi, best))
    };
    let size = Size {
        variables: 1,
        constraints: 1,
        nonzeros: 0,
    };
    let best = solve_log::timed(|| {
        if solve_log::forced(Solver::Bisection) {
            return (None, Call::forced(Solver::Bisection, size));
        }
        let mut steps = 0;
        let found = search(&mut steps);
        let (status, verdict) = match found {
            Some(_) => ("cleared", Verdict::Optimal),
            None => ("no clearing strength", Verdict::Failed),
        };
        let mut call = Call::new(Solver::Bisection, size, status, verdict, steps);
        call.finals.objective = found.as_ref().map(|f| f.0);
        call.stop = if found.is_some() {
            "four halvings of the bracket".into()
        } else {
            "no chain cleared".into()
        };
        (found.map(|f| f.1), call)
    })?;
    Some(join(
        &path.slice(0.0, s_a),
        &best,
        &path.slice(s_b, f64::INFINITY),
    ))
}

/// A point inside `danger` moved radially to just outside it (the centre itself sideways of
/// `chord`), so the minimisation starts on the right side of the threat.
fn push_out(p: Point, danger: &Circle, chord: Point) -> Point {
    let d = p - danger.center;
    if d.norm() >= danger.radius {
        return p;
    }
    let dir = if d.norm() > 1e-6 {
        d * (1.0 / d.norm())
    } else {
        Point::new(-chord.y, chord.x) * (1.0 / chord.norm().max(1e-12))
    };
    danger.center + dir * (1.05 * danger.radius)
}

/// The chain's equilibrium from `x0` by L-BFGS (at most 200 steps), with its solve record.
fn minimise(chain: Chain, x0: Masses) -> Option<Masses> {
    let size = Size {
        variables: x0.len() as u64,
        constraints: 0,
        nonzeros: 0,
    };
    solve_log::timed(|| {
        if solve_log::forced(Solver::Lbfgs) {
            return (None, Call::forced(Solver::Lbfgs, size));
        }
        let failed = |why: &str| {
            (
                None,
                Call::new(Solver::Lbfgs, size, why, Verdict::Failed, 0),
            )
        };
        let Ok(solver) = LBFGS::new(MoreThuenteLineSearch::new(), 7).with_tolerance_grad(1e-10)
        else {
            return failed("bad settings");
        };
        let Ok(res) = Executor::new(chain, solver)
            .configure(|s| s.param(x0).max_iters(200))
            .run()
        else {
            return failed("error");
        };
        let state = res.state();
        let reason = match state.get_termination_status() {
            argmin::core::TerminationStatus::Terminated(r) => r.text().to_string(),
            argmin::core::TerminationStatus::NotTerminated => "not terminated".to_string(),
        };
        let verdict = match state.get_termination_reason() {
            Some(argmin::core::TerminationReason::SolverConverged) => Verdict::Optimal,
            Some(argmin::core::TerminationReason::MaxItersReached) => Verdict::Inexact,
            _ if state.get_best_param().is_some() => Verdict::Inexact,
            _ => Verdict::Failed,
        };
        let mut call = Call::new(Solver::Lbfgs, size, &reason, verdict, state.get_iter());
        call.finals.objective = Some(state.get_best_cost());
        call.finals.gradient_norm = state.get_gradient().map(|g| g.norm());
        (state.get_best_param().cloned(), call)
    })
}

/// Three polylines end to end (shared joints once).
fn join(a: &Polyline, b: &Polyline, c: &Polyline) -> Polyline {
    let mut pts = a.points.clone();
    pts.extend_from_slice(&b.points);
    pts.extend_from_slice(&c.points);
    pts.dedup_by(|p, q| p.distance(*q) < 1e-9);
    Polyline::new(pts)
}

/// Scanning route (paper Fig. 10): from `pose`, turn left or right at `r_min_m` by 10°, 20°, …
/// then fly straight — to the local goal A on the old path (one danger radius past where it
/// leaves the pop-up's danger area, or the path's end if nearer) when that line of sight clears
/// every critical area and the pop-up's danger area, else along the danger boundary (at 1.02
/// radii, 10° steps) until a boundary point sees A. The shorter clear side wins; from A on the
/// old path. `None` when neither side clears.
pub fn scanning_route(
    pose: Pose,
    path: &Polyline,
    popup: &Threat,
    keep_out: &KeepOut,
    r_min_m: f64,
) -> Option<Polyline> {
    let danger = popup.danger_circle();
    let (_, s_out) = span_inside(path, &danger)?;
    let s_goal = (s_out + danger.radius).min(path.length());
    let goal = path.point_at(s_goal);
    let rest = path.slice(s_goal, f64::INFINITY);
    let sees = |p: Point, q: Point| !keep_out.segment_hits(p, q) && !danger.segment_hits(p, q);
    let mut best: Option<Polyline> = None;
    for side in [1.0, -1.0] {
        let Some(route) = scan_side(pose, side, &danger, goal, r_min_m, keep_out, &sees) else {
            continue;
        };
        let full = join(&route, &Polyline::new(vec![goal]), &rest);
        if keep_out.path_is_clear(&full) && best.as_ref().is_none_or(|b| full.length() < b.length())
        {
            best = Some(full);
        }
    }
    best
}

/// One side of the scan: the arc, then straight or along the boundary, up to (not incl.) A.
fn scan_side(
    pose: Pose,
    side: f64,
    danger: &Circle,
    goal: Point,
    r_min_m: f64,
    keep_out: &KeepOut,
    sees: &dyn Fn(Point, Point) -> bool,
) -> Option<Polyline> {
    let centre =
        pose.at + Point::from_angle(pose.heading + side * std::f64::consts::FRAC_PI_2) * r_min_m;
    let start_angle = pose.heading - side * std::f64::consts::FRAC_PI_2;
    let mut arc = vec![pose.at];
    for k in 1..=18 {
        let a = start_angle + side * (k as f64 * 10f64.to_radians());
        let end = centre + Point::from_angle(a) * r_min_m;
        let last = *arc.last()?;
        if keep_out.segment_hits(last, end) || danger.segment_hits(last, end) {
            return None;
        }
        arc.push(end);
        if sees(end, goal) {
            return Some(Polyline::new(arc));
        }
        // Along the danger boundary on this side, from the boundary point nearest the arc end.
        if let Some(mut around) = follow_boundary(end, side, danger, goal, keep_out, sees) {
            let mut pts = arc.clone();
            pts.append(&mut around);
            return Some(Polyline::new(pts));
        }
    }
    None
}

/// Boundary points from the one nearest `from` around `danger` in the turning sense `side`,
/// until one sees `goal`; `None` if none does within a full turn or the first is not visible.
fn follow_boundary(
    from: Point,
    side: f64,
    danger: &Circle,
    goal: Point,
    keep_out: &KeepOut,
    sees: &dyn Fn(Point, Point) -> bool,
) -> Option<Vec<Point>> {
    let r = 1.02 * danger.radius;
    let d = from - danger.center;
    let a0 = d.y.atan2(d.x);
    // Turning left around the threat goes clockwise around its centre, and vice versa.
    let sense = -side;
    let first = danger.center + Point::from_angle(a0) * r;
    if !sees(from, first) {
        return None;
    }
    let mut pts = vec![first];
    for k in 1..=36 {
        let p = danger.center + Point::from_angle(a0 + sense * (k as f64 * 10f64.to_radians())) * r;
        let last = *pts.last()?;
        if keep_out.segment_hits(last, p) {
            return None;
        }
        pts.push(p);
        if sees(p, goal) {
            return Some(pts);
        }
    }
    None
}
