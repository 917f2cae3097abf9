//! The diffusion potential field (paper §III.A–B): the scenario rasterised onto a grid, the
//! steady field by multigrid-preconditioned CG, the unsteady explicit scheme (Eq. 6) with
//! snapshots, streamlines with the repulsive term (Eq. 7), the sink-at-start field, and the
//! candidate paths they give.
//!
//! Entry points: [`generate`] (all candidates of a scenario), [`goal_grid`],
//! [`steady_field`], [`snapshot_fields`], [`Tracer`]; for replanning [`rediffuse`] and
//! [`replan_paths`].

mod candidates;
mod compact;
mod duo;
mod explicit;
mod grid;
mod multigrid;
mod packed;
mod simplify;
mod sink;
mod steady;
mod trace;
mod wide;

pub use candidates::{FieldCandidates, FieldTimings, PairResult, PairStatus, generate};
pub use explicit::Explicit;
pub use grid::Grid;
pub use simplify::simplify;
pub use sink::{SinkCost, SinkRoute, SinkSolver, TargetField};
pub use steady::{
    HELPER_MIN_CELLS, SolveStats, SteadySolver, componentwise_residual, relative_residual,
    solve_steady,
};
pub use trace::{Repulsor, TraceEnd, TraceParams, Tracer, sink_starts};

use crate::geom::{Point, Polyline};
use crate::progress::{Meter, Task};
use crate::scenario::{FieldOptions, Scenario, Target};

/// Which field a set of values is.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum FieldKind {
    /// The steady state.
    Steady,
    /// The unsteady field after `step` explicit steps (physical time `time_s`).
    Snapshot {
        /// Explicit steps from u = 0.
        step: u32,
        /// step·τ, s.
        time_s: f64,
    },
    /// The steady field with a sink at a vehicle's start.
    Sink,
}

impl FieldKind {
    /// The name used in exports: `steady`, `step:5000`, `sink`.
    pub fn label(&self) -> String {
        match self {
            Self::Steady => "steady".into(),
            Self::Snapshot { step, .. } => format!("step:{step}"),
            Self::Sink => "sink".into(),
        }
    }
}

/// A field on its grid.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Field {
    /// The grid (fixed cells and their values).
    pub grid: Grid,
    /// One value per cell, row-major.
    #[serde(with = "packed::values")]
    pub u: Vec<f64>,
    /// What it is.
    pub kind: FieldKind,
}

/// The grid of a scenario for one target: border and known keep-out fixed at 0, the goal cell
/// at `goal_value`.
pub fn goal_grid(scenario: &Scenario, target: &Target) -> Grid {
    let area = scenario.area();
    let h = scenario.planner().grid_cell_m;
    let nx = ((area.width() / h).ceil() as usize).max(3);
    let ny = ((area.height() / h).ceil() as usize).max(3);
    let mut grid = Grid::with_border(nx, ny, h, area.min_m);
    grid.fix_keep_out(&scenario.known_keep_out());
    if let Some((i, j)) = grid.cell_of(target.position_m) {
        grid.set(i, j, scenario.planner().field.goal_value);
    }
    grid
}

/// The steady field of `grid`.
pub fn steady_field(grid: &Grid, opts: &FieldOptions) -> (Field, SolveStats) {
    let solver = SteadySolver::new(grid, opts.gamma(grid.cell_m));
    steady_field_with(&solver, grid, None, opts).expect("the solver of the grid itself")
}

/// The steady field of `grid` by `solver` (built for `grid`, or for a grid that holds fewer
/// cells: the sink field's grid by its target's solver), from `start` or from 0; `None` when
/// the solver does not fit the grid.
pub fn steady_field_with(
    solver: &SteadySolver,
    grid: &Grid,
    start: Option<&[f64]>,
    opts: &FieldOptions,
) -> Option<(Field, SolveStats)> {
    let (u, stats) = solver.solve(grid, start, opts.tolerance, max_iterations(grid))?;
    let field = Field {
        grid: grid.clone(),
        u,
        kind: FieldKind::Steady,
    };
    Some((field, stats))
}

/// The CG iterations one correction round of a steady solve on `grid` may take.
fn max_iterations(grid: &Grid) -> usize {
    50 + grid.nx.max(grid.ny)
}

/// Unsteady fields of `grid` after each of `steps` explicit steps from u = 0 (one run).
pub fn snapshot_fields(grid: &Grid, opts: &FieldOptions, steps: &[u32]) -> Vec<Field> {
    let mut sorted = steps.to_vec();
    sorted.sort_unstable();
    sorted.dedup();
    let tau = opts.time_step_s(grid.cell_m);
    let zeros = vec![0.0; grid.len()];
    let mut scheme = Explicit::new(
        grid,
        opts.gamma(grid.cell_m),
        opts.time_step_fraction,
        &zeros,
    );
    let meter = sorted
        .last()
        .map(|&last| Meter::start(Task::UnsteadySteps, last.into()));
    sorted
        .into_iter()
        .map(|step| {
            scheme.run(step as usize - scheme.steps().min(step as usize));
            if let Some(m) = &meter {
                m.set(step.into(), String::new);
            }
            let kind = FieldKind::Snapshot {
                step,
                time_s: f64::from(step) * tau,
            };
            Field {
                grid: grid.clone(),
                u: scheme.field().to_vec(),
                kind,
            }
        })
        .collect()
}

/// Paper Eq. 8: the fewest explicit steps after which the unsteady field from u = 0 is nonzero
/// at every one of `starts` — each start's distance from the goal in steps between free
/// 4-neighbours (the scheme moves the front one cell a step), the largest of them. Starts on
/// held cells or cut off from the goal do not count; `None` when none counts.
///
/// Necessary, not sufficient: at L steps the value at the start is of order (1/4)^L of the
/// goal's, below f64's range once L passes ~500, so a snapshot just past the bound can still
/// yield no streamline.
pub fn snapshot_bound(grid: &Grid, starts: &[Point]) -> Option<u32> {
    let mut distance = vec![u32::MAX; grid.len()];
    let mut queue = std::collections::VecDeque::new();
    for (k, _) in grid.nonzero_held() {
        distance[k] = 0;
        queue.push_back(k);
    }
    while let Some(k) = queue.pop_front() {
        for m in grid.neighbours(k) {
            if !grid.fixed[m] && distance[m] == u32::MAX {
                distance[m] = distance[k] + 1;
                queue.push_back(m);
            }
        }
    }
    starts
        .iter()
        .filter_map(|&p| grid.cell_of(p).map(|(i, j)| distance[grid.index(i, j)]))
        .filter(|&d| d != u32::MAX && d > 0)
        .max()
}

/// `steps` with every step below `bound` (Eq. 8) raised to it, as long as the raised run
/// stays within `max_step`; duplicates merged, in increasing order. Returns the steps and a
/// note per step changed (or left below the bound), naming `target`.
pub fn raise_snapshot_steps(
    steps: &[u32],
    bound: Option<u32>,
    max_step: u32,
    target: &str,
) -> (Vec<u32>, Vec<String>) {
    let mut notes = Vec::new();
    let mut out: Vec<u32> = steps
        .iter()
        .map(|&step| match bound {
            Some(b) if step < b && b <= max_step => {
                notes.push(format!(
                    "target {target}: snapshot step {step} raised to {b}, the fewest steps \
                     after which the unsteady field reaches every start (Eq. 8)"
                ));
                b
            }
            Some(b) if step < b => {
                notes.push(format!(
                    "target {target}: snapshot step {step} is below the {b} steps the unsteady \
                     field needs to reach every start (Eq. 8), and raising it would pass \
                     [limits] max_explicit_updates: it gives no candidate for the farthest starts"
                ));
                step
            }
            _ => step,
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    (out, notes)
}

/// `grid` with the cell of `start` held at −k·u(start), u the steady field of `grid` (see
/// [`FieldOptions::sink_strength`]). `None` when the steady field is 0 at the start.
pub fn sink_grid(grid: &Grid, steady_u: &[f64], start: Point, opts: &FieldOptions) -> Option<Grid> {
    let (i, j) = grid.cell_of(start)?;
    let u_start = steady_u[grid.index(i, j)];
    if u_start <= 0.0 || grid.fixed[grid.index(i, j)] {
        return None;
    }
    let mut g = grid.clone();
    g.set(i, j, -opts.sink_strength * u_start);
    Some(g)
}

/// Re-diffusion after a pop-up threat (paper §III.C): the unsteady scheme warm-started from
/// `previous` on the grid of `scenario` (whose keep-out now holds the pop-up as a zero
/// region) with a sink at each of `sinks` (held at −k·u_previous there), run `steps` explicit
/// steps. The change is local, so a few hundred steps move the field where it matters.
pub fn rediffuse(
    scenario: &Scenario,
    target: &Target,
    previous: &Field,
    sinks: &[Point],
    steps: u32,
) -> Field {
    let opts = &scenario.planner().field;
    let mut grid = goal_grid(scenario, target);
    for &p in sinks {
        if let Some((i, j)) = grid.cell_of(p) {
            let k = grid.index(i, j);
            let u = previous.u.get(k).copied().unwrap_or(0.0);
            if !grid.fixed[k] && u > 0.0 {
                grid.set(i, j, -opts.sink_strength * u);
            }
        }
    }
    let mut scheme = Explicit::new(
        &grid,
        opts.gamma(grid.cell_m),
        opts.time_step_fraction,
        &previous.u,
    );
    scheme.run(steps as usize);
    Field {
        u: scheme.field().to_vec(),
        grid,
        kind: FieldKind::Snapshot {
            step: steps,
            time_s: f64::from(steps) * opts.time_step_s(scenario.planner().grid_cell_m),
        },
    }
}

/// Paths from `start` to `goal` in `field`: the streamline from `start` and, when `start`
/// holds a sink, the streamlines leaving it along `sink_directions` directions; each
/// simplified and verified clear of `scenario`'s keep-out. Shortest first.
pub fn replan_paths(
    scenario: &Scenario,
    field: &Field,
    start: Point,
    goal: Point,
) -> Vec<Polyline> {
    let opts = &scenario.planner().field;
    let keep_out = scenario.known_keep_out();
    let h = field.grid.cell_m;
    let tracer = Tracer::new(&field.grid, &field.u, &keep_out, &[]);
    let params = TraceParams::plain(opts, h);
    let firsts = std::iter::once(start).chain(sink_starts(start, opts.sink_directions.max(1), h));
    let mut out: Vec<Polyline> = firsts
        .filter_map(|first| {
            tracer
                .trace(start, first, goal, &params)
                .into_path(opts.simplify_m, &keep_out)
        })
        .collect();
    out.sort_by(|a, b| a.length().total_cmp(&b.length()));
    out
}
