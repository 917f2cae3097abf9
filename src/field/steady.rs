//! The steady field: the discrete equation a∇²u − g·u = 0 with the grid's fixed values,
//! solved by conjugate gradients preconditioned with one multigrid W-cycle per iteration.
//!
//! For a free cell r with neighbours m: (4 + γ)·u_r − Σ_free u_m = Σ_fixed u_m, γ = g·h²/a.

use super::duo::{Duo, Shared, on_halves};
use super::grid::Grid;
use super::multigrid::{FLUSH, Level, Multigrid, Real, Scratch, SolveLevel, interior, touched};
use super::wide::stencil_slices;
use super::wide::wide_kernel;
use crate::solve_log::{self, Call, Size, Solver, Verdict};

/// How the steady solve went.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolveStats {
    /// CG iterations, all rounds.
    pub iterations: usize,
    /// Defect-correction rounds (one CG solve each).
    pub rounds: usize,
    /// Final ‖b − A·u‖ / ‖b‖ over the free cells.
    #[serde(with = "crate::json_f64")]
    pub relative_residual: f64,
    /// Final max over free cells of |r_k| / (|A|·|u| + |b|)_k, the componentwise backward error.
    #[serde(with = "crate::json_f64")]
    pub componentwise_residual: f64,
    /// Multigrid levels.
    pub levels: usize,
    /// Mean residual reduction per CG iteration, (Π ‖r_end‖/‖r_start‖ over rounds)^(1/iterations):
    /// 0.1 gains a digit an iteration. 0 when no iteration ran.
    pub convergence_factor: f64,
}

/// The solve record of a finished steady solve to componentwise accuracy `tol`.
fn pcg_call(size: Size, stats: &SolveStats, tol: f64) -> Call {
    let converged = stats.componentwise_residual <= tol;
    let (status, verdict) = if converged {
        ("converged", Verdict::Optimal)
    } else {
        ("tolerance not reached", Verdict::Inexact)
    };
    let iterations = stats.iterations as u64;
    let mut call = Call::new(Solver::PcgMultigrid, size, status, verdict, iterations);
    call.finals.primal_residual = Some(stats.componentwise_residual).filter(|r| r.is_finite());
    call.stop = format!(
        "{} after {} round{}",
        if converged {
            "tolerance"
        } else {
            "round limit"
        },
        stats.rounds,
        if stats.rounds == 1 { "" } else { "s" },
    );
    call
}

/// Most defect-correction rounds; each gains about eight digits where the field is small.
const MAX_ROUNDS: usize = 16;

/// A cell leaves the next round's residual once its backward error is below `tol` by this
/// factor. Dropping cells just under `tol` let the round's corrections push them back over
/// it: rounds ended at 1.00–1.02·tol and paid another round for the last 2 %. [measured] On
/// 52 solves (shipped problems, six cluttered layouts, the 60 km layout, each at h and h/2),
/// with the round targets below: factor 1 → 792 CG iterations but 5 solves in 4 rounds;
/// 10⁻³ → 808, none in more than 3.
const SETTLED: f64 = 1e-3;

/// A round aims at the backward error `tol`·this from the error it starts with (see
/// [`round_reduction`]). [measured] Same 52 solves: 0 (every round reduces ‖r‖ by `tol`) →
/// 986 iterations, 0.01 → 842, 0.1 → 830, 0.3 → 808, 1 → 797 with 4-round solves.
const ROUND_MARGIN: f64 = 0.3;

/// The factor a round's CG reduces ‖r‖ by: `tol` on a residual far from `tol`, less where
/// only the last digits are missing (a round that starts at backward error 10⁻⁶ for
/// `tol` = 10⁻⁸ needs about 2 digits, not 8). The round loop checks every cell afterwards,
/// so this only trades iterations against rounds.
fn round_reduction(backward_error: f64, tol: f64) -> f64 {
    (tol / backward_error * ROUND_MARGIN).clamp(tol, 1.0)
}

/// The smallest grid whose solves take a helper thread when offered one
/// ([`SteadySolver::with_helper`]). [measured, this 2-core VM, paper scenario, steady solve
/// with / without: 250² 0.85–1.15 (no gain: a job a few tens of microseconds long, the
/// coarse levels alone), 500² 0.67–0.79, 1000² 0.62–0.70, 2000² 0.56–0.68.]
pub const HELPER_MIN_CELLS: usize = 400 * 400;

/// Solves for the free cells of `grid` (outer ring fixed) until every cell's equation holds to
/// relative accuracy `tol` (componentwise backward error); returns the whole field.
///
/// A single CG solve to a normwise residual leaves absolute errors of about tol·‖b‖, which
/// swamp the field where it is small: on the paper scenario u is ~10⁻⁷ at the starts, and with
/// g > 0 it falls to 10⁻³⁰ and below. So the solve is repeated on the exactly recomputed
/// residual (defect correction); since that residual is accurate relative to the local values,
/// each round gains digits in the far field until every cell is accurate.
pub fn solve_steady(grid: &Grid, gamma: f64, tol: f64, max_iter: usize) -> (Vec<f64>, SolveStats) {
    SteadySolver::new(grid, gamma)
        .solve(grid, None, tol, max_iter)
        .expect("a grid holds the cells it holds")
}

/// The steady solver of one grid's operator. Its multigrid hierarchy is built once and serves
/// the grid itself and every grid that holds more cells (the sink-at-start fields hold one
/// more): for such a grid the operator is the base one with the extra held cells' rows and
/// columns removed, a principal submatrix, still symmetric positive definite. A solve makes
/// those cells (and the ones its sources cannot reach) inactive on its finest level
/// ([`Multigrid::solve_level`]) and keeps the base hierarchy's coarse levels below it.
/// Exact, and `solve` takes `&self`: one solver serves every thread.
#[derive(Debug)]
pub struct SteadySolver {
    mg: Multigrid,
    /// Free cells of the base grid.
    free: Vec<bool>,
    /// Vectors of finished solves, for the next ones to reuse: a sink or Green's-function
    /// solve then touches no fresh memory. [measured] A fresh 1000² solve page-faults some
    /// 22 000 times, 0.03–0.2 s on this VM.
    spare: std::sync::Mutex<Vec<CgWork>>,
    /// Whether each solve splits the cycle's large levels with a helper thread
    /// ([`SteadySolver::with_helper`]).
    helper: bool,
    /// Solves that had the helper (it serves one solve at a time).
    helped: std::sync::atomic::AtomicUsize,
}

impl SteadySolver {
    /// The solver of `grid`'s free cells with decay γ = g·h²/a.
    pub fn new(grid: &Grid, gamma: f64) -> Self {
        let free: Vec<bool> = grid.fixed.iter().map(|f| !f).collect();
        let mg = Multigrid::new(Level::fine(grid.nx, grid.ny, &free, gamma), 2);
        Self {
            mg,
            free,
            spare: std::sync::Mutex::default(),
            helper: false,
            helped: std::sync::atomic::AtomicUsize::new(0),
        }
    }

    /// How many of this solver's solves so far had a helper thread.
    pub fn helped(&self) -> usize {
        self.helped.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Each solve of this solver runs a helper thread that takes half the rows of the cycle's
    /// large levels (the same values as without it: `Multigrid::fine_cycle`). For a caller
    /// that has a core to spare: the helper spins while it waits.
    /// Only on grids of at least [`HELPER_MIN_CELLS`].
    pub fn with_helper(mut self, on: bool) -> Self {
        self.helper = on && self.free.len() >= HELPER_MIN_CELLS;
        self
    }

    /// Solves `grid` — the solver's grid, or it with more cells held — to componentwise
    /// accuracy `tol`, from `start` (a field on the same cells, e.g. the steady field when
    /// solving its sink field) or from 0. `None` when `grid` is another size or frees a cell
    /// the solver's grid holds.
    pub fn solve(
        &self,
        grid: &Grid,
        start: Option<&[f64]>,
        tol: f64,
        max_iter: usize,
    ) -> Option<(Vec<f64>, SolveStats)> {
        let n = grid.len();
        if n != self.free.len() || start.is_some_and(|u| u.len() != n) {
            return None;
        }
        let free: Vec<bool> = grid.fixed.iter().map(|f| !f).collect();
        if free
            .iter()
            .zip(&self.free)
            .any(|(&now, &base)| now && !base)
        {
            return None;
        }
        let b = rhs(grid, &free);
        self.solve_with(grid, &free, b, start, tol, max_iter)
    }

    /// A·x = e_k on `grid`'s free cells (the Green's function of cell k, which must be free).
    pub fn solve_point(
        &self,
        grid: &Grid,
        k: usize,
        tol: f64,
        max_iter: usize,
    ) -> Option<(Vec<f64>, SolveStats)> {
        let free: Vec<bool> = grid.fixed.iter().map(|f| !f).collect();
        if !free.get(k).copied().unwrap_or(false) {
            return None;
        }
        self.solve_with(grid, &free, vec![(k, 1.0)], None, tol, max_iter)
    }

    /// [`Self::solve_from`] with its solve record filed ([`crate::solve_log`]); a forced
    /// failure returns the zero field with an infinite backward error and no iteration.
    fn solve_with(
        &self,
        grid: &Grid,
        free: &[bool],
        b: Vec<(usize, f64)>,
        start: Option<&[f64]>,
        tol: f64,
        max_iter: usize,
    ) -> Option<(Vec<f64>, SolveStats)> {
        let cells = free.iter().filter(|&&f| f).count() as u64;
        let size = Size {
            variables: cells,
            constraints: cells,
            nonzeros: 5 * cells,
        };
        solve_log::timed(|| {
            if solve_log::forced(Solver::PcgMultigrid) {
                let stats = SolveStats {
                    iterations: 0,
                    rounds: 0,
                    relative_residual: 1.0,
                    componentwise_residual: f64::INFINITY,
                    levels: self.mg.depth(),
                    convergence_factor: 0.0,
                };
                let zero = Some((vec![0.0; grid.len()], stats));
                return (zero, Call::forced(Solver::PcgMultigrid, size));
            }
            let solved = self.solve_from(grid, free, b, start, tol, max_iter);
            let call = solved.as_ref().map_or_else(
                || {
                    Call::new(
                        Solver::PcgMultigrid,
                        size,
                        "not solvable",
                        Verdict::Failed,
                        0,
                    )
                },
                |(_, stats)| pcg_call(size, stats, tol),
            );
            (solved, call)
        })
    }

    fn solve_from(
        &self,
        grid: &Grid,
        free: &[bool],
        b: Vec<(usize, f64)>,
        start: Option<&[f64]>,
        tol: f64,
        max_iter: usize,
    ) -> Option<(Vec<f64>, SolveStats)> {
        let n = grid.len();
        let live = reachable_from_sources(grid.nx, free, &b);
        let fine = self.mg.solve_level(&live);
        let b_norm = b.iter().map(|&(_, v)| v * v).sum::<f64>().sqrt();
        let mut stats = SolveStats {
            iterations: 0,
            rounds: 0,
            relative_residual: 0.0,
            componentwise_residual: 0.0,
            levels: self.mg.depth(),
            convergence_factor: 0.0,
        };
        let mut log_reduction = 0.0;
        let mut x: Vec<f64> = match start {
            Some(u) => u
                .iter()
                .zip(&live)
                .map(|(&v, &l)| if l { v } else { 0.0 })
                .collect(),
            None => touched(n),
        };
        let mut work = self.work(n, grid.nx);
        let mut r = std::mem::take(&mut work.r);
        Self::residual(&fine.natural, &b, &x, &mut r);
        Duo::with(self.helper, |duo| {
            if duo.is_some() {
                self.helped
                    .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            loop {
                if b_norm == 0.0 {
                    x.fill(0.0);
                    break; // nothing drives the field: it is 0 everywhere
                }
                stats.relative_residual = norm(&r) / b_norm;
                stats.componentwise_residual = settle(&fine.natural, &mut r, &x, &b, tol);
                if stats.componentwise_residual <= tol || stats.rounds == MAX_ROUNDS {
                    break;
                }
                stats.rounds += 1;
                // CG restarted from x on the exact residual of the cells that do not yet meet
                // `tol`; it updates x and consumes r.
                let before = norm(&r);
                let reduction = round_reduction(stats.componentwise_residual, tol);
                let cg = self.pcg(duo, &fine, &mut r, &mut x, &mut work, reduction, max_iter);
                stats.iterations += cg;
                log_reduction += (norm(&r) / before).ln();
                Self::residual(&fine.natural, &b, &x, &mut r);
            }
        });
        work.r = r;
        self.spare.lock().map(|mut s| s.push(work)).ok();
        if stats.iterations > 0 && log_reduction.is_finite() {
            stats.convergence_factor = (log_reduction / stats.iterations as f64).exp();
        }
        for (xk, &fixed) in x.iter_mut().zip(&grid.fixed) {
            if fixed {
                *xk = 0.0;
            }
        }
        for (k, v) in grid.nonzero_held() {
            x[k] = v;
        }
        Some((x, stats))
    }

    /// The vectors of a solve: a finished solve's, or new ones. Every kernel writes the
    /// entries it reads before reading them, but for the outer ring, which none writes (so
    /// it stays 0).
    fn work(&self, n: usize, nx: usize) -> CgWork {
        let reused = self.spare.lock().ok().and_then(|mut s| s.pop());
        reused.unwrap_or_else(|| CgWork::new(n, nx, self.mg.scratch()))
    }

    /// r = b − A·x on `fine`'s active cells, 0 elsewhere.
    fn residual(fine: &Level, b: &[(usize, f64)], x: &[f64], r: &mut [f64]) {
        fine.apply(x, r);
        r.iter_mut().for_each(|v| *v = -*v);
        for &(k, v) in b {
            r[k] += v;
        }
    }

    /// Multigrid-preconditioned CG on A·x = b over `fine`'s active cells (the hierarchy's
    /// finest level less the solve's held cells), started from `x` with its residual
    /// `r` = b − A·x, until ‖r‖ drops by the factor `reduction`; updates both in place and
    /// returns the iterations.
    ///
    /// Each iteration streams the long vectors four times: p·Ap; the step x += αp, r −= αAp,
    /// which also gives ‖r‖, max |r| and the cycle's scaled input; r·z; and p = z + βp. The
    /// products A·p are recomputed in both stencil passes rather than stored, and z is read
    /// from the cycle's own single-precision result (z = scale·x_cycle) rather than copied
    /// out: at 1000² CG's f64 traffic fell from ~150 to ~90 MB an iteration.
    #[allow(clippy::too_many_arguments)]
    fn pcg(
        &self,
        duo: Option<&Duo>,
        fine: &SolveLevel,
        r: &mut [f64],
        x: &mut [f64],
        w: &mut CgWork,
        reduction: f64,
        max_iter: usize,
    ) -> usize {
        let (d, inv) = fine
            .natural
            .uniform()
            .expect("CG runs on the uniform finest level");
        let (nx, ny) = (fine.natural.nx, fine.natural.ny);
        let (rr, top) = norm2_and_max(r);
        if top == 0.0 || !top.is_finite() {
            return 0;
        }
        let target = reduction * rr.sqrt();
        // The cycle sees r / scale, a power of two (exact); each iteration takes the scale of
        // the residual the step before left, which is within a digit or two of the current one.
        let mut scale = power_of_two_above(top);
        to_real(1.0 / scale, r, Multigrid::fine_rhs(&mut w.scratch));
        let blocks = Blocks { duo, nx, ny };
        let z = self.mg.fine_cycle(duo, fine, &mut w.scratch);
        let mut rz = blocks.dot_scaled(scale, r, z);
        w.p.fill(0.0);
        blocks.new_direction(0.0, scale, z, &mut w.p);
        for it in 1..=max_iter {
            let alpha = rz / blocks.p_dot_ap(d, &w.p, &mut w.row);
            let b = Multigrid::fine_rhs(&mut w.scratch);
            let (rr, top) = blocks.cg_step(d, inv, alpha, 1.0 / scale, &w.p, x, r, b);
            if rr.sqrt() <= target || !alpha.is_finite() || top == 0.0 {
                return it;
            }
            let z = self.mg.fine_cycle(duo, fine, &mut w.scratch);
            let rz_next = blocks.dot_scaled(scale, r, z);
            let beta = rz_next / rz;
            rz = rz_next;
            blocks.new_direction(beta, scale, z, &mut w.p);
            scale = power_of_two_above(top);
        }
        max_iter
    }
}

/// Scratch vectors of one CG solve.
#[derive(Debug)]
struct CgWork {
    /// The residual.
    r: Vec<f64>,
    /// The search direction.
    p: Vec<f64>,
    /// One row of A·p for each block of rows (see [`Blocks`]).
    row: Vec<f64>,
    /// The cycle's vectors.
    scratch: Scratch,
}

impl CgWork {
    fn new(n: usize, nx: usize, scratch: Scratch) -> Self {
        Self {
            r: touched(n),
            p: touched(n),
            row: touched(2 * nx),
            scratch,
        }
    }
}

/// The componentwise backward error max_k |r_k| / ((|A|·|x|)_k + |b_k|) over the active cells
/// (0/0 counts as 0); zeroes the entries of `r` whose cells meet `tol` with room to spare
/// (backward error ≤ `tol`·[`SETTLED`]).
///
/// Dropping them is what lets a correction round reach the far field: once the cells near
/// the goal hold their equations to rounding (|r_k| ~ 10⁻¹⁶·1000), that noise dominates ‖r‖,
/// and a round that reduces ‖r‖ by `tol` ignores residuals twenty orders smaller where the
/// field is 10⁻²⁶ (a 60 km layout with 100 threats stalled at 2·10⁻⁶ after 16 rounds). The
/// next round's exact residual checks every cell again, the dropped ones included.
fn settle(a: &Level, r: &mut [f64], x: &[f64], b: &[(usize, f64)], tol: f64) -> f64 {
    let (d, _) = a
        .uniform()
        .expect("the backward error is taken on the finest level");
    let (nx, limit) = (a.nx, tol * SETTLED);
    // The rows are swept without b (zero but at a few cells beside the held values): those
    // cells are left out of the sweep and judged here, exactly.
    let sources: Vec<(usize, f64, f64)> = b
        .iter()
        .map(|&(k, b_k)| (k, std::mem::take(&mut r[k]), b_k))
        .collect();
    let mut worst = settle_rows(a.nx, a.ny, d, limit, r, x);
    for (k, r_k, b_k) in sources {
        if r_k == 0.0 {
            continue;
        }
        let [c, w, e, s, n] = stencil_slices(x, nx, k, k + 1);
        let scale = d * c[0].abs() + w[0].abs() + e[0].abs() + s[0].abs() + n[0].abs() + b_k.abs();
        let ratio = r_k.abs() / scale;
        worst = worst.max(ratio);
        r[k] = if ratio <= limit { 0.0 } else { r_k };
    }
    worst
}

wide_kernel! {
    /// [`settle`] on every row of a uniform level of diagonal `d` with b = 0: the largest
    /// |r_k| / (|A|·|x|)_k, and r_k zeroed where that is at most `limit`. x is 0 on inactive
    /// cells, so the unit couplings need no mask; r is 0 there, which counts as ratio 0.
    fn settle_rows(nx: usize, ny: usize, d: f64, limit: f64, r: &mut [f64], x: &[f64]) -> f64 {
        let mut top = [0.0f64; LANES];
        for j in 1..ny - 1 {
            let (k0, k1) = (j * nx + 1, j * nx + nx - 1);
            let [c, w, e, s, n] = stencil_slices(x, nx, k0, k1);
            let r = &mut r[k0..k1];
            for i in 0..k1 - k0 {
                let scale = d * c[i].abs() + w[i].abs() + e[i].abs() + s[i].abs() + n[i].abs();
                let ratio = if r[i] == 0.0 { 0.0 } else { r[i].abs() / scale };
                top[i % LANES] = top[i % LANES].max(ratio);
                if ratio <= limit {
                    r[i] = 0.0;
                }
            }
        }
        top.iter().fold(0.0, |m: f64, &t| m.max(t))
    }
}

/// ‖b − A·u‖ / ‖b‖ of a whole field `u` against the discrete equation (an independent check
/// that does not reuse the solver's own residual).
pub fn relative_residual(grid: &Grid, u: &[f64], gamma: f64) -> f64 {
    let (res2, b2) = cell_residuals(grid, u, gamma).fold((0.0, 0.0), |(r2, b2), c| {
        (r2 + c.residual * c.residual, b2 + c.held * c.held)
    });
    if b2 > 0.0 {
        (res2 / b2).sqrt()
    } else {
        res2.sqrt()
    }
}

/// max over free cells of |r_k| / ((4+γ)|u_k| + Σ|u_m| + |b_k|), the componentwise backward
/// error of a whole field (independent of the solver's own bookkeeping). Small means every
/// cell's equation holds to that relative accuracy, however small the field is there.
pub fn componentwise_residual(grid: &Grid, u: &[f64], gamma: f64) -> f64 {
    cell_residuals(grid, u, gamma)
        .filter(|c| c.residual != 0.0)
        .map(|c| c.residual.abs() / c.scale)
        .fold(0.0, f64::max)
}

/// One free cell's equation evaluated on a whole field (held neighbours at their values).
struct CellResidual {
    /// (4 + γ)·u_k − Σ_m u_m.
    residual: f64,
    /// (4 + γ)·|u_k| + Σ_m |u_m|.
    scale: f64,
    /// Σ of the held neighbours' values (the right-hand side).
    held: f64,
}

/// The equation of every free interior cell, evaluated directly from the grid and the field
/// (independent of the solver's own operator and bookkeeping).
fn cell_residuals<'a>(
    grid: &'a Grid,
    u: &'a [f64],
    gamma: f64,
) -> impl Iterator<Item = CellResidual> + 'a {
    let nx = grid.nx;
    interior(grid.nx, grid.ny)
        .filter(|&k| !grid.fixed[k])
        .map(move |k| {
            let nbrs = [k - 1, k + 1, k - nx, k + nx];
            CellResidual {
                residual: (4.0 + gamma) * u[k] - nbrs.iter().map(|&m| u[m]).sum::<f64>(),
                scale: (4.0 + gamma) * u[k].abs() + nbrs.iter().map(|&m| u[m].abs()).sum::<f64>(),
                held: nbrs
                    .iter()
                    .filter(|&&m| grid.fixed[m])
                    .map(|&m| grid.value(m))
                    .sum(),
            }
        })
}

/// The free cells linked to a source cell (b ≠ 0) by a chain of free 4-neighbours. The others
/// have the exact value 0 and are held there: the coarse levels couple them to live cells
/// across thin walls, so CG would fill them with rounding noise that is large relative to
/// their (zero) values and that no correction round removes (a walled-in target left the
/// componentwise residual at 1 after 16 rounds).
fn reachable_from_sources(nx: usize, free: &[bool], b: &[(usize, f64)]) -> Vec<bool> {
    let mut live = vec![false; free.len()];
    let mut stack: Vec<usize> = b
        .iter()
        .filter(|&&(k, v)| free[k] && v != 0.0)
        .map(|&(k, _)| k)
        .collect();
    for &k in &stack {
        live[k] = true;
    }
    while let Some(k) = stack.pop() {
        // Free cells are interior (the outer ring is held), so all four neighbours exist.
        for m in [k - 1, k + 1, k - nx, k + nx] {
            if free[m] && !live[m] {
                live[m] = true;
                stack.push(m);
            }
        }
    }
    live
}

/// Right-hand side: the fixed neighbours' values, from the few held cells that are not 0, as
/// (cell, value) by increasing cell: nonzero only beside the goal and a sink.
fn rhs(grid: &Grid, free: &[bool]) -> Vec<(usize, f64)> {
    let mut b = std::collections::BTreeMap::new();
    for (k, v) in grid.nonzero_held() {
        for m in grid.neighbours(k) {
            if free[m] {
                *b.entry(m).or_insert(0.0) += v;
            }
        }
    }
    b.into_iter().collect()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// Lanes of the vector reductions: the sums are split into this many partial sums in a fixed
/// order (lane i % `LANES` of each chunk, the remainder from lane 0), so that they vectorise
/// and give the same bits on every machine.
const LANES: usize = 8;

/// Σ a_k·f(b_k) in `LANES` partial sums, accumulated into `acc`.
#[inline(always)]
fn lane_dot<T: Copy>(acc: &mut [f64; LANES], a: &[f64], b: &[T], f: impl Fn(T) -> f64) {
    let (ca, cb) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for l in 0..LANES {
            acc[l] += x[l] * f(y[l]);
        }
    }
    for (l, (x, &y)) in ra.iter().zip(rb).enumerate() {
        acc[l] += x * f(y);
    }
}

/// The lanes added pairwise.
#[inline(always)]
fn lane_sum(acc: [f64; LANES]) -> f64 {
    let [a0, a1, a2, a3, a4, a5, a6, a7] = acc;
    ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7))
}

wide_kernel! {
    /// Σ a_k·b_k.
    fn dot(a: &[f64], b: &[f64]) -> f64 {
        let mut acc = [0.0; LANES];
        lane_dot(&mut acc, a, b, |y| y);
        lane_sum(acc)
    }
}

/// The smallest power of two at or above `v` (> 0): scaling by it is exact.
fn power_of_two_above(v: f64) -> f64 {
    2f64.powi(v.log2().ceil() as i32)
}

/// y in [`Real`], 0 below [`FLUSH`] in magnitude (no subnormal arithmetic in the cycle).
#[inline(always)]
fn scaled_real(y: f64) -> Real {
    if y.abs() < FLUSH { 0.0 } else { y as Real }
}

/// Adds ‖v‖² to `acc` and max |v| to `top` lane by lane, and writes out = v·`factor` in
/// [`Real`] (below [`FLUSH`] as 0).
#[inline(always)]
fn norm_max_real(
    acc: &mut [f64; LANES],
    top: &mut [f64; LANES],
    v: &[f64],
    factor: f64,
    out: &mut [Real],
) {
    let (cv, co) = (v.chunks_exact(LANES), out.chunks_exact_mut(LANES));
    let rv = cv.remainder();
    for (x, o) in cv.zip(co) {
        for l in 0..LANES {
            acc[l] += x[l] * x[l];
            top[l] = top[l].max(x[l].abs());
            o[l] = scaled_real(x[l] * factor);
        }
    }
    let done = v.len() - rv.len();
    for (l, (x, o)) in rv.iter().zip(&mut out[done..]).enumerate() {
        acc[l] += x * x;
        top[l] = top[l].max(x.abs());
        *o = scaled_real(x * factor);
    }
}

wide_kernel! {
    /// (‖v‖², max_k |v_k|).
    fn norm2_and_max(v: &[f64]) -> (f64, f64) {
        let mut acc = [0.0; LANES];
        lane_dot(&mut acc, v, v, |y| y);
        (lane_sum(acc), v.iter().fold(0.0, |m: f64, x| m.max(x.abs())))
    }
}

wide_kernel! {
    /// out = v·factor in [`Real`], entries below [`FLUSH`] in magnitude as 0.
    fn to_real(factor: f64, v: &[f64], out: &mut [Real]) {
        for (o, &x) in out.iter_mut().zip(v) {
            *o = scaled_real(x * factor);
        }
    }
}

/// CG's passes over the finest level in two blocks of rows (`duo::half`: rows
/// 1..ny/2 and ny/2..ny − 1), a helper taking the second when there is a duo. Each block
/// sums apart and the two sums are added at the end whoever ran them, so a solve has the
/// same bits with and without a helper. Every pass writes only its block's rows and reads
/// only vectors nobody writes during it.
struct Blocks<'a> {
    duo: Option<&'a Duo>,
    nx: usize,
    ny: usize,
}

impl Blocks<'_> {
    /// Σ_k r_k·(scale·z_k): r·M·r from the cycle's result z.
    fn dot_scaled(&self, scale: f64, r: &[f64], z: &[Real]) -> f64 {
        let nx = self.nx;
        let [a, b] = on_halves(self.duo, self.ny, |_, j0, j1| {
            dot_scaled(scale, &r[j0 * nx..j1 * nx], &z[j0 * nx..j1 * nx])
        });
        a + b
    }

    /// p = scale·z + β·p (on the interior rows; p stays 0 on the ring rows).
    fn new_direction(&self, beta: f64, scale: f64, z: &[Real], p: &mut [f64]) {
        let (nx, p) = (self.nx, Shared::new(p));
        on_halves(self.duo, self.ny, |_, j0, j1| {
            // SAFETY: each block writes its own rows.
            let p = unsafe { p.write(j0 * nx..j1 * nx) };
            new_direction(beta, scale, &z[j0 * nx..j1 * nx], p)
        });
    }

    /// Σ_k p_k·(A·p)_k on a uniform level of diagonal `d` (`row`: two rows of scratch).
    fn p_dot_ap(&self, d: f64, p: &[f64], row: &mut [f64]) -> f64 {
        let (nx, row) = (self.nx, Shared::new(row));
        let [a, b] = on_halves(self.duo, self.ny, |part, j0, j1| {
            // SAFETY: each block has its own row of scratch.
            let row = unsafe { row.write(part * nx..(part + 1) * nx) };
            p_dot_ap(nx, d, p, row, j0, j1)
        });
        a + b
    }

    /// The CG step (see [`cg_step`]); returns (‖r‖², max |r|).
    #[allow(clippy::too_many_arguments)]
    fn cg_step(
        &self,
        d: f64,
        inv: &[Real],
        alpha: f64,
        inv_scale: f64,
        p: &[f64],
        x: &mut [f64],
        r: &mut [f64],
        b: &mut [Real],
    ) -> (f64, f64) {
        let (x, r, b) = (Shared::new(x), Shared::new(r), Shared::new(b));
        let nx = self.nx;
        let [(r0, t0), (r1, t1)] = on_halves(self.duo, self.ny, |_, j0, j1| {
            cg_step(nx, d, inv, alpha, inv_scale, p, x, r, b, j0, j1)
        });
        (r0 + r1, t0.max(t1))
    }
}

wide_kernel! {
    /// Σ_k r_k·(scale·z_k).
    fn dot_scaled(scale: f64, r: &[f64], z: &[Real]) -> f64 {
        let mut acc = [0.0; LANES];
        lane_dot(&mut acc, r, z, |y| f64::from(y) * scale);
        lane_sum(acc)
    }
}

wide_kernel! {
    /// p = scale·z + β·p.
    fn new_direction(beta: f64, scale: f64, z: &[Real], p: &mut [f64]) {
        p.iter_mut().zip(z).for_each(|(p, &z)| *p = f64::from(z) * scale + beta * *p);
    }
}

wide_kernel! {
    /// Σ_k p_k·(A·p)_k over rows j0..j1 of a uniform level of diagonal `d` (p is 0 on
    /// inactive cells, so their rows add 0 and need no mask). `row` is scratch of one row.
    fn p_dot_ap(nx: usize, d: f64, p: &[f64], row: &mut [f64], j0: usize, j1: usize) -> f64 {
        let mut acc = [0.0; LANES];
        for j in j0..j1 {
            let (k0, k1) = (j * nx + 1, j * nx + nx - 1);
            let [c, w, e, s, n] = stencil_slices(p, nx, k0, k1);
            let ap = &mut row[..k1 - k0];
            for i in 0..k1 - k0 {
                ap[i] = d * c[i] - (w[i] + e[i] + s[i] + n[i]);
            }
            lane_dot(&mut acc, c, ap, |y| y);
        }
        lane_sum(acc)
    }
}

wide_kernel! {
    /// The CG step on rows j0..j1 of a uniform level: x += α·p and r −= α·A·p (A·p 0 on
    /// inactive cells), writing the cycle's next input b = r·`inv_scale` on the way; returns
    /// (‖r‖², max |r|) of those rows. The caller owns rows j0..j1 of x, r and b.
    #[allow(clippy::too_many_arguments)]
    fn cg_step(
        nx: usize,
        d: f64,
        inv: &[Real],
        alpha: f64,
        inv_scale: f64,
        p: &[f64],
        x: Shared<'_, f64>,
        r: Shared<'_, f64>,
        b: Shared<'_, Real>,
        j0: usize,
        j1: usize,
    ) -> (f64, f64) {
        let (mut acc, mut top) = ([0.0; LANES], [0.0; LANES]);
        for j in j0..j1 {
            let (k0, k1) = (j * nx + 1, j * nx + nx - 1);
            let [c, w, e, s, n] = stencil_slices(p, nx, k0, k1);
            let m = &inv[k0..k1];
            // SAFETY: row j, which the caller owns.
            let (x, r, b) = unsafe { (x.write(k0..k1), r.write(k0..k1), b.write(k0..k1)) };
            for i in 0..k1 - k0 {
                let ap = d * c[i] - (w[i] + e[i] + s[i] + n[i]);
                x[i] += alpha * c[i];
                r[i] -= alpha * if m[i] > 0.0 { ap } else { 0.0 };
            }
            // The row is in L1 now: its norm, maximum and scaled copy cost no memory traffic.
            norm_max_real(&mut acc, &mut top, r, inv_scale, b);
        }
        (lane_sum(acc), top.iter().fold(0.0, |m: f64, &t| m.max(t)))
    }
}
