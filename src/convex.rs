//! Building blocks of the sequences of convex programs that reshape paths (the stretch of the
//! timing stage and the refinement of candidates): a scaled frame, linear rows and
//! second-order-cone members, the keep-out half-planes from the nearest points, the trust
//! region, the quadratic objective's assembly and one clarabel solve.
//!
//! Written here rather than taken from a crate: clarabel takes a sparse conic form, and no
//! well-kept crate builds one from geometric constraints on polylines.

use crate::gate::TRACKING_MARGIN_M;
use crate::geom::{Circle, KeepOut, Point, Polyline, closest_on_segment};
use crate::scenario::Area;
use crate::solve_log::{self, Call, Finals, Size, Solver, Verdict};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use std::collections::BTreeMap;

/// Where a reshaped section may go.
#[derive(Debug, Clone)]
pub struct Corridor<'a> {
    /// Hard keep-out (critical areas, obstacles).
    pub keep_out: &'a KeepOut,
    /// Further discs the section's interior must not enter (the target's detection circle,
    /// which the section may only touch at its fixed end).
    pub avoid: Vec<Circle>,
    /// Lower-left corner of the battlefield, m.
    pub area_min: Point,
    /// Upper-right corner of the battlefield, m.
    pub area_max: Point,
}

impl<'a> Corridor<'a> {
    /// `keep_out` and the discs `avoid` inside the battlefield `area`.
    pub fn in_area(keep_out: &'a KeepOut, avoid: Vec<Circle>, area: &Area) -> Self {
        Self {
            keep_out,
            avoid,
            area_min: area.min_m,
            area_max: area.max_m,
        }
    }

    pub(crate) fn circles(&self) -> impl Iterator<Item = &Circle> {
        self.keep_out.circles().iter().chain(&self.avoid)
    }

    /// `path` stays in the battlefield and out of every keep-out region and avoided disc
    /// (exact geometry).
    pub fn admits(&self, path: &Polyline) -> bool {
        let inside = |p: &Point| {
            p.x >= self.area_min.x - 1e-9
                && p.y >= self.area_min.y - 1e-9
                && p.x <= self.area_max.x + 1e-9
                && p.y <= self.area_max.y + 1e-9
        };
        path.points.iter().all(inside)
            && self.keep_out.path_is_clear(path)
            && self.avoid.iter().all(|c| path.clearance(c) >= -1e-6)
    }
}

/// Scaled coordinates: z = (p − origin)/scale.
pub(crate) struct Frame {
    /// The point that maps to 0, m.
    pub(crate) origin: Point,
    /// Metres per unit.
    pub(crate) scale: f64,
}

impl Frame {
    pub(crate) fn to(&self, p: Point) -> Point {
        (p - self.origin) * (1.0 / self.scale)
    }
    pub(crate) fn from(&self, z: Point) -> Point {
        self.origin + z * self.scale
    }
}

/// A coordinate of a waypoint: a variable (free interior point) or a constant (fixed end).
#[derive(Clone, Copy)]
pub(crate) enum Coord {
    Var(usize),
    Const(f64),
}

/// A linear expression Σ aᵢxᵢ + c.
#[derive(Default, Clone)]
pub(crate) struct Lin {
    pub(crate) terms: Vec<(usize, f64)>,
    pub(crate) constant: f64,
}

impl Lin {
    pub(crate) fn add(&mut self, c: Coord, a: f64) {
        match c {
            Coord::Var(i) => self.terms.push((i, a)),
            Coord::Const(v) => self.constant += a * v,
        }
    }
}

/// Rows of Ax + s = b in one cone block.
#[derive(Default)]
pub(crate) struct Rows {
    pub(crate) rows: Vec<Lin>,
    pub(crate) rhs: Vec<f64>,
}

impl Rows {
    /// e ≤ 0 (non-negative cone: s = −e ≥ 0).
    pub(crate) fn le(&mut self, e: Lin) {
        self.rhs.push(-e.constant);
        self.rows.push(e);
    }
    /// s = e in a second-order cone: rows −e with b = constant.
    pub(crate) fn cone_member(&mut self, e: Lin) {
        self.rhs.push(e.constant);
        let neg = Lin {
            terms: e.terms.iter().map(|&(i, a)| (i, -a)).collect(),
            constant: 0.0,
        };
        self.rows.push(neg);
    }
}

/// Clearance kept from a tangent line, in frame units.
pub(crate) const MARGIN: f64 = 1e-7;

/// How many interior points of the densified section `x`, from the first, stay where they
/// are: those within `fixed_start_m` of the start and the one after, and with a start heading
/// at least the first (so the section leaves the way it did). Never the last interior point.
pub(crate) fn fixed_points(x: &Polyline, fixed_start_m: f64, heading: bool) -> usize {
    let interior = x.points.len().saturating_sub(2);
    let mut flown = 0.0;
    let within = x
        .segments()
        .take_while(|(a, b)| {
            flown += a.distance(*b);
            flown <= fixed_start_m * (1.0 + 1e-9)
        })
        .count();
    // The first point past the fixed length too: the segment leaving the fixed part keeps
    // its direction, so no corner forms where the fixed part ends.
    let past = if within > 0 { within + 1 } else { 0 };
    let first = usize::from(heading);
    past.max(first).min(interior.saturating_sub(1))
}

/// Waypoint `i` kept at `zi` (within [`MARGIN`], room for the interior-point method).
pub(crate) fn add_fixed_point_rows(
    lin: &mut Rows,
    i: usize,
    zi: Point,
    coord: &dyn Fn(usize, usize) -> Coord,
) {
    for (axis, v) in [(0, zi.x), (1, zi.y)] {
        for sign in [1.0, -1.0] {
            // sign·(p − v) − MARGIN ≤ 0
            let mut e = Lin {
                constant: -sign * v - MARGIN,
                ..Lin::default()
            };
            e.add(coord(i, axis), sign);
            lin.le(e);
        }
    }
}

/// Tangent half-planes: for each segment and each circle or polygon within `reach` (frame
/// units) of it, both free endpoints beyond the line through the obstacle's nearest point.
pub(crate) fn add_keep_out_rows(
    lin: &mut Rows,
    z: &[Point],
    corridor: &Corridor,
    reach: f64,
    frame: &Frame,
    coord: &dyn Fn(usize, usize) -> Coord,
) {
    let n = z.len();
    let mut half_plane = |j: usize, normal: Point, offset: f64| {
        // normal·p ≥ offset + MARGIN for the free endpoints of segment j.
        for i in [j, j + 1] {
            if i == 0 || i == n - 1 {
                continue;
            }
            let mut e = Lin {
                constant: offset + MARGIN,
                ..Lin::default()
            };
            e.add(coord(i, 0), -normal.x);
            e.add(coord(i, 1), -normal.y);
            lin.le(e);
        }
    };
    for circle in corridor.circles() {
        let c = frame.to(circle.center);
        let r = circle.radius / frame.scale;
        for j in 0..n - 1 {
            let near = closest_on_segment(c, z[j], z[j + 1]);
            let d = near.distance(c);
            if d - r > reach || d == 0.0 {
                continue;
            }
            let normal = (near - c) * (1.0 / d);
            half_plane(j, normal, normal.dot(c) + r + margin(d - r, frame));
        }
    }
    for polygon in corridor.keep_out.polygons() {
        let verts: Vec<Point> = polygon.vertices().iter().map(|&v| frame.to(v)).collect();
        for j in 0..n - 1 {
            let Some((on_seg, on_poly)) = nearest_pair(z[j], z[j + 1], &verts) else {
                continue;
            };
            let d = on_seg.distance(on_poly);
            if d > reach || d == 0.0 {
                continue;
            }
            let normal = (on_seg - on_poly) * (1.0 / d);
            half_plane(j, normal, normal.dot(on_poly) + margin(d, frame));
        }
    }
}

/// The extra offset of a keep-out half-plane, in frame units: [`TRACKING_MARGIN_M`], or
/// the segment's current clearance `gap` when that is less (so the iterate stays feasible).
fn margin(gap: f64, frame: &Frame) -> f64 {
    (TRACKING_MARGIN_M / frame.scale).min(gap.max(0.0))
}

/// The nearest points of segment a–b and the polygon boundary through `verts`.
fn nearest_pair(a: Point, b: Point, verts: &[Point]) -> Option<(Point, Point)> {
    let m = verts.len();
    (0..m)
        .flat_map(|k| {
            let (c, d) = (verts[k], verts[(k + 1) % m]);
            [
                (a, closest_on_segment(a, c, d)),
                (b, closest_on_segment(b, c, d)),
                (closest_on_segment(c, a, b), c),
                (closest_on_segment(d, a, b), d),
            ]
        })
        .min_by(|x, y| x.0.distance(x.1).total_cmp(&y.0.distance(y.1)))
}

/// The layout of both programs over the points `z`: the two ends are constants, the interior
/// point i's coordinate `axis` is variable 2·(i − 1) + axis.
pub(crate) fn ends_fixed(z: &[Point]) -> impl Fn(usize, usize) -> Coord + '_ {
    let n = z.len();
    move |i: usize, axis: usize| {
        if i == 0 || i == n - 1 {
            Coord::Const(if axis == 0 { z[i].x } else { z[i].y })
        } else {
            Coord::Var(2 * (i - 1) + axis)
        }
    }
}

/// One second-order cone of three rows per segment j of `segs`: t_j ≥ ‖z_{j+1} − z_j‖, with
/// t_j the variable `var_t(j)`; the cones' sizes go to `sizes`.
pub(crate) fn add_segment_length_cones(
    soc: &mut Rows,
    sizes: &mut Vec<usize>,
    segs: usize,
    var_t: &dyn Fn(usize) -> usize,
    coord: &dyn Fn(usize, usize) -> Coord,
) {
    for j in 0..segs {
        soc.cone_member(Lin {
            terms: vec![(var_t(j), 1.0)],
            constant: 0.0,
        });
        for axis in 0..2 {
            let mut e = Lin::default();
            e.add(coord(j + 1, axis), 1.0);
            e.add(coord(j, axis), -1.0);
            soc.cone_member(e);
        }
        sizes.push(3);
    }
}

/// Trust region ∩ battlefield as bounds on each free coordinate.
pub(crate) fn add_box_rows(
    lin: &mut Rows,
    z: &[Point],
    corridor: &Corridor,
    trust: f64,
    frame: &Frame,
) {
    let (lo, hi) = (frame.to(corridor.area_min), frame.to(corridor.area_max));
    for (i, p) in z.iter().enumerate().take(z.len() - 1).skip(1) {
        for (axis, v, l, h) in [(0, p.x, lo.x, hi.x), (1, p.y, lo.y, hi.y)] {
            let var = 2 * (i - 1) + axis;
            let upper = (v + trust).min(h);
            let lower = (v - trust).max(l);
            lin.le(Lin {
                terms: vec![(var, 1.0)],
                constant: -upper,
            });
            lin.le(Lin {
                terms: vec![(var, -1.0)],
                constant: lower,
            });
        }
    }
}

/// ½xᵀPx + qᵀx, built from squared linear expressions and linear terms; P kept as its upper
/// triangle, summed per (row, column) (each term touches a few variables, so P is sparse).
pub(crate) struct Quadratic {
    entries: BTreeMap<(usize, usize), f64>,
    /// The linear part q.
    pub(crate) q: Vec<f64>,
}

impl Quadratic {
    /// The zero objective over `nvar` variables.
    pub(crate) fn new(nvar: usize) -> Self {
        Self {
            entries: BTreeMap::new(),
            q: vec![0.0; nvar],
        }
    }

    /// Adds w·e² (e = Σ aᵢxᵢ + c).
    pub(crate) fn square(&mut self, e: &Lin, w: f64) {
        for &(i, a) in &e.terms {
            for &(j, b) in e.terms.iter().filter(|t| t.0 >= i) {
                *self.entries.entry((i, j)).or_insert(0.0) += 2.0 * w * a * b;
            }
            self.q[i] += 2.0 * w * a * e.constant;
        }
    }

    /// Adds ½·[x_i x_j]·[a b; b c]·[x_i x_j]ᵀ (`h` = [a, b, c], i < j).
    pub(crate) fn add_hessian(&mut self, i: usize, j: usize, [a, b, c]: [f64; 3]) {
        *self.entries.entry((i, i)).or_insert(0.0) += a;
        *self.entries.entry((i, j)).or_insert(0.0) += b;
        *self.entries.entry((j, j)).or_insert(0.0) += c;
    }

    /// P (upper triangle, as clarabel expects) and q.
    pub(crate) fn into_parts(self) -> (CscMatrix<f64>, Vec<f64>) {
        let nvar = self.q.len();
        let (mut ri, mut ci, mut vals) = (Vec::new(), Vec::new(), Vec::new());
        for ((i, j), v) in self.entries.into_iter().filter(|e| e.1 != 0.0) {
            ri.push(i);
            ci.push(j);
            vals.push(v);
        }
        (
            CscMatrix::new_from_triplets(nvar, nvar, ri, ci, vals),
            self.q,
        )
    }
}

/// Solves min ½xᵀPx + qᵀx subject to `lin` (non-negative cone) and `soc` (second-order cones
/// of the sizes `soc_sizes`, in order) with clarabel; the solution when clarabel reports it
/// solved (or almost solved). `loose`: a proposal the caller checks exactly (the refinement),
/// solved to four digits; otherwise clarabel's defaults (the stretch).
pub(crate) fn solve(
    objective: Quadratic,
    lin: &Rows,
    soc: &Rows,
    soc_sizes: &[usize],
    max_iter: u32,
    loose: bool,
) -> Option<Vec<f64>> {
    let nvar = objective.q.len();
    let (p, q) = objective.into_parts();
    let (mut ri, mut ci, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    for (r, row) in lin.rows.iter().chain(&soc.rows).enumerate() {
        for &(c, a) in &row.terms {
            ri.push(r);
            ci.push(c);
            vals.push(a);
        }
    }
    let b: Vec<f64> = lin.rhs.iter().chain(&soc.rhs).copied().collect();
    let a = CscMatrix::new_from_triplets(b.len(), nvar, ri, ci, vals);
    let mut cones = vec![SupportedConeT::NonnegativeConeT(lin.rows.len())];
    cones.extend(
        soc_sizes
            .iter()
            .map(|&k| SupportedConeT::SecondOrderConeT(k)),
    );
    let mut settings = DefaultSettings {
        verbose: false,
        max_iter,
        ..DefaultSettings::default()
    };
    if loose {
        // A proposal whose step the caller checks exactly: four digits suffice (the
        // first-order stop asks for 10⁻³ of the cost), and without iterative refinement and
        // presolve (no infinite bounds here) a program of ~80 variables and ~400 rows takes
        // 1.3 ms instead of 2.3 [measured on the paper scenario, 96 programs, same paths].
        settings.tol_gap_abs = 1e-4;
        settings.tol_gap_rel = 1e-4;
        settings.tol_feas = 1e-4;
        settings.iterative_refinement_enable = false;
        settings.presolve_enable = false;
    }
    let size = Size {
        variables: nvar as u64,
        constraints: b.len() as u64,
        nonzeros: a.nnz() as u64,
    };
    solve_log::timed(|| {
        if solve_log::forced(Solver::ClarabelSocp) {
            return (None, Call::forced(Solver::ClarabelSocp, size));
        }
        let Ok(mut solver) = DefaultSolver::new(&p, &q, &a, &b, &cones, settings) else {
            let call = Call::new(
                Solver::ClarabelSocp,
                size,
                "setup failed",
                Verdict::Failed,
                0,
            );
            return (None, call);
        };
        solver.solve();
        let status = solver.solution.status;
        let verdict = match status {
            SolverStatus::Solved => Verdict::Optimal,
            SolverStatus::AlmostSolved => Verdict::Inexact,
            _ => Verdict::Failed,
        };
        let mut call = Call::new(
            Solver::ClarabelSocp,
            size,
            &format!("{status:?}"),
            verdict,
            u64::from(solver.info.iterations),
        );
        call.finals = clarabel_finals(&solver.info);
        call.stop = clarabel_stop(status).to_string();
        let x = (verdict != Verdict::Failed).then(|| solver.solution.x.clone());
        (x, call)
    })
}

/// The objective and residuals clarabel ended with.
pub(crate) fn clarabel_finals(info: &clarabel::solver::DefaultInfo<f64>) -> Finals {
    Finals {
        objective: Some(info.cost_primal),
        primal_residual: Some(info.res_primal),
        dual_residual: Some(info.res_dual),
        ..Finals::default()
    }
}

/// Why clarabel stopped, in a report's words.
pub(crate) fn clarabel_stop(status: SolverStatus) -> &'static str {
    match status {
        SolverStatus::Solved => "tolerance",
        SolverStatus::AlmostSolved => "reduced tolerance",
        SolverStatus::MaxIterations => "iteration limit",
        SolverStatus::MaxTime => "time limit",
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => "infeasible",
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => "unbounded",
        _ => "numerical failure",
    }
}
