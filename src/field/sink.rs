//! The sink-at-start fields (paper §III.B): each (vehicle, target) pair's steady field with
//! the vehicle's start cell held at −k·u(start), solved one of two exact ways.
//!
//! - **Warm start**: the target's solver from the target's steady field. The two differ by
//!   the sink cell alone, so the first residual is nonzero only beside it; ~0.8 of a fresh
//!   solve per pair.
//! - **Green's functions**, when a scenario has several targets: the target operators A_t
//!   differ only at their goal cells, so one base operator A (border and keep-out held,
//!   every goal free) serves them all. With G_x = A⁻¹e_x, the Green's function of the
//!   target operator at the start s is G_ts = G_s − (G_s(g)/G_g(g))·G_g (zero at the goal
//!   g, and A·G_ts = e_s on every other free cell), and the sink field is
//!   u_t + c·G_ts with c = (v_s − u_t(s))/G_ts(s): it satisfies every equation of the
//!   target's grid off the sink cell and holds v_s there. That is one solve per target (G_g)
//!   and one per vehicle (G_s) instead of one per pair. (A goal inside the keep-out is held in
//!   A already, and then G_ts = G_s.) Each combination is then checked against the pair's
//!   own grid by the target's solver from the combination, which runs correction rounds only
//!   where the superposition's rounding left a cell short of the tolerance (0–1 CG
//!   iterations on the bench scenarios).

use super::{Field, FieldKind, Grid, SolveStats, SteadySolver, max_iterations, sink_grid};
use crate::geom::Point;
use crate::scenario::FieldOptions;

/// How a scenario's sink fields are solved.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SinkRoute {
    /// Each pair's field by its target's solver from the target's steady field.
    #[default]
    WarmStart,
    /// Superposed Green's functions of the base operator, then checked (see the module).
    Green,
}

impl SinkRoute {
    /// The cheaper route for `targets` × `vehicles` pairs. [measured] At 250² (fleet-24x6)
    /// a warm-started pair costs ~0.85 of a fresh solve, a point-source Green's function
    /// ~1.1 (its field spans more orders, so more rounds) and a pair's check ~0.15: the
    /// Green's functions pay when (T + V)·1.1 + T·V·0.15 < T·V·0.85, taken here as
    /// 3·(T + V) < 2·T·V. Never with one target.
    pub fn for_pairs(targets: usize, vehicles: usize) -> Self {
        if 3 * (targets + vehicles) < 2 * targets * vehicles {
            Self::Green
        } else {
            Self::WarmStart
        }
    }

    /// The name used in timings: `warm start` or `green`.
    pub fn label(self) -> &'static str {
        match self {
            Self::WarmStart => "warm start",
            Self::Green => "green",
        }
    }
}

/// One target's part in the sink fields: its grid's solver and steady field.
pub struct TargetField<'a> {
    /// The solver of the target's grid.
    pub solver: &'a SteadySolver,
    /// The target's steady field (its grid included).
    pub steady: &'a Field,
}

/// What solving a sink field cost.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SinkCost {
    /// Fields solved from zero or warm (pair solves, checks and Green's functions).
    pub solves: usize,
    /// Their CG iterations.
    pub iterations: usize,
    /// The part of `iterations` spent checking superposed fields (Green route): what the
    /// superposition's rounding left to correct.
    pub check_iterations: usize,
}

impl SinkCost {
    fn add(&mut self, stats: &SolveStats) {
        self.solves += 1;
        self.iterations += stats.iterations;
    }
}

/// The sink fields of every target of a scenario, by one route.
pub struct SinkSolver {
    route: SinkRoute,
    /// The base operator (Green route only).
    green: Option<Base>,
    /// What building it cost (the goals' Green's functions).
    pub cost: SinkCost,
}

/// The base operator of the Green route: border and keep-out held, every goal free.
struct Base {
    solver: SteadySolver,
    grid: Grid,
    /// Each target's goal cell and its Green's function; `None` where the base holds the
    /// goal cell (then the target's operator is the base one).
    goals: Vec<Option<(usize, Vec<f64>)>>,
}

impl SinkSolver {
    /// The solver of `route` for targets whose grids are `grids` (each its target's
    /// [`super::goal_grid`]) and whose goal cells are `goals`.
    pub fn new(route: SinkRoute, grids: &[&Grid], goals: &[Point], opts: &FieldOptions) -> Self {
        let mut cost = SinkCost::default();
        let green = match (route, grids.first()) {
            (SinkRoute::Green, Some(first)) => {
                let base = base_grid(first, grids, goals);
                let solver = SteadySolver::new(&base, opts.gamma(base.cell_m));
                let goal_fields = goals
                    .iter()
                    .map(|&goal| {
                        let (i, j) = base.cell_of(goal)?;
                        let k = base.index(i, j);
                        let (g, stats) =
                            solver.solve_point(&base, k, opts.tolerance, max_iterations(&base))?;
                        cost.add(&stats);
                        Some((k, g))
                    })
                    .collect();
                Some(Base {
                    solver,
                    grid: base,
                    goals: goal_fields,
                })
            }
            _ => None,
        };
        Self { route, green, cost }
    }

    /// The route taken.
    pub fn route(&self) -> SinkRoute {
        self.route
    }

    /// The sink field of the vehicle starting at `start` for every target (`None` where the
    /// start is held or the steady field is 0 there), and what they cost.
    pub fn fields(
        &self,
        targets: &[TargetField],
        start: Point,
        opts: &FieldOptions,
    ) -> (Vec<Option<Field>>, SinkCost) {
        let mut cost = SinkCost::default();
        let start_green = self
            .green
            .as_ref()
            .and_then(|base| {
                let grid = &base.grid;
                let (i, j) = grid.cell_of(start)?;
                let k = grid.index(i, j);
                let (g, stats) =
                    base.solver
                        .solve_point(grid, k, opts.tolerance, max_iterations(grid))?;
                Some((k, g, stats))
            })
            .map(|(k, g, stats)| {
                cost.add(&stats);
                (k, g)
            });
        let fields = targets
            .iter()
            .enumerate()
            .map(|(t, target)| {
                let steady = target.steady;
                let grid = sink_grid(&steady.grid, &steady.u, start, opts)?;
                let first = start_green
                    .as_ref()
                    .and_then(|(s, g_s)| self.superposed(t, steady, &grid, *s, g_s));
                let from = first.as_deref().unwrap_or(&steady.u);
                let max_iter = max_iterations(&grid);
                let (u, stats) = target
                    .solver
                    .solve(&grid, Some(from), opts.tolerance, max_iter)
                    .expect("a sink grid holds one cell more than its target's");
                cost.add(&stats);
                if first.is_some() {
                    cost.check_iterations += stats.iterations;
                }
                Some(Field {
                    grid,
                    u,
                    kind: FieldKind::Sink,
                })
            })
            .collect();
        (fields, cost)
    }

    /// u_t + c·G_ts on `grid` (target `t`'s grid with the sink at cell `s`), from the start's
    /// Green's function `g_s`; `None` when the combination is not finite.
    fn superposed(
        &self,
        t: usize,
        steady: &Field,
        grid: &Grid,
        s: usize,
        g_s: &[f64],
    ) -> Option<Vec<f64>> {
        let base = self.green.as_ref()?;
        let g_ts: Vec<f64> = match &base.goals[t] {
            Some((g, g_g)) => {
                let f = g_s[*g] / g_g[*g];
                g_s.iter().zip(g_g).map(|(a, b)| a - f * b).collect()
            }
            None => g_s.to_vec(),
        };
        let c = (grid.value(s) - steady.u[s]) / g_ts[s];
        if !c.is_finite() {
            return None;
        }
        let mut u: Vec<f64> = steady.u.iter().zip(&g_ts).map(|(u, g)| u + c * g).collect();
        for (k, (v, &fixed)) in u.iter_mut().zip(&grid.fixed).enumerate() {
            if fixed {
                *v = grid.value(k);
            }
        }
        Some(u)
    }
}

/// The grid of the base operator: `first` (a target's grid) with every goal cell freed that
/// no target's grid holds for another reason (keep-out, border).
fn base_grid(first: &Grid, grids: &[&Grid], goals: &[Point]) -> Grid {
    let mut base = first.clone();
    for (i, j) in goals.iter().filter_map(|&p| first.cell_of(p)) {
        let k = base.index(i, j);
        // A goal cell is held at 0 in the base when some target's grid holds it at 0 (the
        // keep-out or the border, which every target's grid shares), else free.
        if grids.iter().any(|g| g.fixed[k] && g.value(k) == 0.0) {
            base.set(i, j, 0.0);
        } else {
            base.free_cell(k);
        }
    }
    base
}
