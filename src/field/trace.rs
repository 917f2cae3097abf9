//! Streamlines: steepest ascent of a field from a start to the goal (paper §III.A), with the
//! optional repulsive term of Eq. 7 inside danger rings.
//!
//! The direction at a point is the bilinear interpolation of the centred-difference gradient,
//! normalised, so a field whose values are tiny far from the goal (g > 0 gives 10⁻³⁰ and less)
//! is followed as surely as a strong one. Steps are classical RK4 of fixed length; every step
//! is checked against the exact keep-out geometry, never against grid cells.

use super::grid::Grid;
use crate::geom::{KeepOut, Point, Polyline};

/// A threat's danger ring as the repulsive term sees it.
#[derive(Debug, Clone, Copy)]
pub struct Repulsor {
    /// Threat centre, m.
    pub center: Point,
    /// Danger radius, m: the term acts only inside it.
    pub danger_radius_m: f64,
    /// Relative radar power (scales the term).
    pub power: f64,
}

/// How a streamline ended.
#[derive(Debug, Clone, PartialEq)]
pub enum TraceEnd {
    /// It reached the goal; the polyline ends exactly at the goal.
    Reached(Polyline),
    /// The gradient vanished (a local maximum, a flat or not-yet-reached region).
    Stalled(Point),
    /// Every step, however short, would enter a keep-out region.
    Blocked(Point),
    /// It wandered for the maximum number of steps without arriving.
    StepLimit(Point),
}

/// Parameters of one trace.
#[derive(Debug, Clone, Copy)]
pub struct TraceParams {
    /// Step length, m.
    pub step_m: f64,
    /// Gain k of the repulsive term, dimensionless (distance measured in danger radii).
    pub repulsion_gain: f64,
    /// The trace has arrived when within this distance of the goal, m.
    pub arrive_m: f64,
}

impl TraceParams {
    /// The planner's trace on cells of side `cell_m`: steps of `step_cells` cells, arrival
    /// within one cell, no repulsion.
    pub fn plain(opts: &crate::scenario::FieldOptions, cell_m: f64) -> Self {
        Self {
            step_m: opts.step_cells * cell_m,
            repulsion_gain: 0.0,
            arrive_m: cell_m,
        }
    }
}

impl TraceEnd {
    /// The path of a trace that reached its goal, simplified within `tol_m` and verified clear
    /// of `keep_out`; `None` otherwise.
    pub fn into_path(self, tol_m: f64, keep_out: &KeepOut) -> Option<Polyline> {
        let TraceEnd::Reached(path) = self else {
            return None;
        };
        let simple = super::simplify(&path, tol_m, keep_out);
        keep_out.path_is_clear(&simple).then_some(simple)
    }
}

/// The first points of the `n` sink-field traces: 1.5 cells from `start` in equal directions
/// counter-clockwise from east (the sink cell itself has no gradient to follow).
pub fn sink_starts(start: Point, n: u32, cell_m: f64) -> impl Iterator<Item = Point> {
    (0..n).map(move |d| {
        start
            + Point::from_angle(std::f64::consts::TAU * f64::from(d) / f64::from(n))
                * (1.5 * cell_m)
    })
}

/// A field ready for tracing: its gradient at the cell centres.
pub struct Tracer<'a> {
    grid: &'a Grid,
    grad: Vec<Point>,
    keep_out: &'a KeepOut,
    repulsors: &'a [Repulsor],
}

impl<'a> Tracer<'a> {
    /// Prepares `u` (one value per cell of `grid`) for tracing.
    pub fn new(
        grid: &'a Grid,
        u: &[f64],
        keep_out: &'a KeepOut,
        repulsors: &'a [Repulsor],
    ) -> Self {
        Self {
            grid,
            grad: centred_gradient(grid, u),
            keep_out,
            repulsors,
        }
    }

    /// Traces from `start` (the path's first point is `origin`, which may differ from `start`
    /// for sink-field traces that leave along a small circle) toward `goal`.
    pub fn trace(&self, origin: Point, start: Point, goal: Point, p: &TraceParams) -> TraceEnd {
        let h = self.grid.cell_m;
        let mut pts = vec![origin];
        if start != origin {
            if self.keep_out.segment_hits(origin, start) {
                return TraceEnd::Blocked(origin);
            }
            pts.push(start);
        }
        let max_steps = 10 * (self.grid.nx + self.grid.ny) * (h / p.step_m).ceil() as usize;
        let mut here = start;
        let mut checkpoint = start;
        for n in 1..=max_steps {
            if here.distance(goal) <= p.arrive_m {
                if self.keep_out.segment_hits(here, goal) {
                    return TraceEnd::Blocked(here);
                }
                pts.push(goal);
                return TraceEnd::Reached(Polyline::new(pts));
            }
            let Some(next) = self.safe_step(here, p) else {
                return TraceEnd::Blocked(here);
            };
            let Some(next) = next else {
                return TraceEnd::Stalled(here);
            };
            pts.push(next);
            here = next;
            // A stationary point: less than two cells of progress in 100 steps.
            if n % 100 == 0 {
                if here.distance(checkpoint) < 2.0 * h {
                    return TraceEnd::Stalled(here);
                }
                checkpoint = here;
            }
        }
        TraceEnd::StepLimit(here)
    }

    /// One RK4 step whose segment stays out of every keep-out region, halving the step when
    /// needed. `None` when blocked; `Some(None)` when the direction field vanishes.
    fn safe_step(&self, here: Point, p: &TraceParams) -> Option<Option<Point>> {
        let mut len = p.step_m;
        for _ in 0..8 {
            let Some(next) = self.rk4(here, len, p.repulsion_gain) else {
                return Some(None);
            };
            if !self.keep_out.segment_hits(here, next) {
                return Some(Some(next));
            }
            len *= 0.5;
        }
        None
    }

    fn rk4(&self, x: Point, s: f64, k: f64) -> Option<Point> {
        let k1 = self.direction(x, k)?;
        let k2 = self.direction(x + k1 * (0.5 * s), k)?;
        let k3 = self.direction(x + k2 * (0.5 * s), k)?;
        let k4 = self.direction(x + k3 * s, k)?;
        Some(x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (s / 6.0))
    }

    /// Unit ascent direction at `x`: ∇u plus the repulsion of every danger ring containing `x`.
    fn direction(&self, x: Point, gain: f64) -> Option<Point> {
        let g = self.gradient(x)?;
        let mag = g.norm();
        let active = if gain > 0.0 { self.repulsors } else { &[] };
        let push = active.iter().fold(Point::default(), |acc, r| {
            let away = x - r.center;
            let d = away.norm();
            if d >= r.danger_radius_m || d == 0.0 {
                return acc;
            }
            // Eq. 7, F = k·‖∇u‖/d⁴ away from the threat, with d in danger radii.
            acc + away * (gain * r.power * mag * (r.danger_radius_m / d).powi(4) / d)
        });
        let v = g + push;
        let n = v.norm();
        (n > 0.0 && n.is_finite()).then(|| v * (1.0 / n))
    }

    /// Bilinear interpolation of the cell-centre gradient; `None` off the grid or where it is 0.
    fn gradient(&self, x: Point) -> Option<Point> {
        let gr = self.grid;
        let fx = (x.x - gr.origin.x) / gr.cell_m - 0.5;
        let fy = (x.y - gr.origin.y) / gr.cell_m - 0.5;
        if !(fx >= 0.0 && fy >= 0.0 && fx <= (gr.nx - 1) as f64 && fy <= (gr.ny - 1) as f64) {
            return None;
        }
        let (i, j) = ((fx as usize).min(gr.nx - 2), (fy as usize).min(gr.ny - 2));
        let (tx, ty) = (fx - i as f64, fy - j as f64);
        let k = gr.index(i, j);
        let g = self.grad[k] * ((1.0 - tx) * (1.0 - ty))
            + self.grad[k + 1] * (tx * (1.0 - ty))
            + self.grad[k + gr.nx] * ((1.0 - tx) * ty)
            + self.grad[k + gr.nx + 1] * (tx * ty);
        (g.x != 0.0 || g.y != 0.0).then_some(g)
    }
}

/// Centred differences at every interior cell centre (one-sided on the outer ring).
fn centred_gradient(grid: &Grid, u: &[f64]) -> Vec<Point> {
    let (nx, ny, h) = (grid.nx, grid.ny, grid.cell_m);
    let mut g = vec![Point::default(); grid.len()];
    for j in 0..ny {
        for i in 0..nx {
            let k = j * nx + i;
            let (w, e) = (
                if i > 0 { k - 1 } else { k },
                if i + 1 < nx { k + 1 } else { k },
            );
            let (s, n) = (
                if j > 0 { k - nx } else { k },
                if j + 1 < ny { k + nx } else { k },
            );
            let dx = (e - w) as f64;
            let dy = ((n - s) / nx) as f64;
            g[k] = Point::new((u[e] - u[w]) / (dx * h), (u[n] - u[s]) / (dy * h));
        }
    }
    g
}
