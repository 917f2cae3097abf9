//! The unsteady explicit scheme of paper Eq. 6:
//! u_{i+1;r} = u_{i;r} + τ·(a/h²)·Σ_m (u_{i;m} − u_{i;r}) − τ·g·u_{i;r}, 4 neighbours.
//!
//! The paper's step τ = h²/(aM) diverges when g > 0; coplan uses τ = f·h²/(a·M + g·h²),
//! f ∈ (0, 1], which keeps every update a convex combination. With γ = g·h²/a the update is
//! u' = (1 − f)·u + f/(4 + γ)·Σ_m u_m: at f = 1, Jacobi averaging.

use super::grid::Grid;

/// The explicit scheme on one grid, with its two buffers.
///
/// The free cells of each row form a few runs between held cells; the kernel streams each run
/// (contiguous slices, so the loop vectorises) and never writes a held cell, whose value both
/// buffers carry from the start. No mask, no re-imposed list, and no work on held cells.
#[derive(Debug, Clone)]
pub struct Explicit {
    nx: usize,
    /// Weight of the cell's own value, 1 − f.
    self_w: f64,
    /// Weight of each neighbour, f/(4 + γ).
    nbr_w: f64,
    /// Index ranges [first, end) of consecutive free interior cells, row by row.
    runs: Vec<(usize, usize)>,
    /// Row j's runs are `runs[row_runs[j]..row_runs[j + 1]]`.
    row_runs: Vec<usize>,
    u: Vec<f64>,
    next: Vec<f64>,
    steps: usize,
}

impl Explicit {
    /// Starts from `initial` (fixed cells are taken from the grid). `fraction` is f.
    pub fn new(grid: &Grid, gamma: f64, fraction: f64, initial: &[f64]) -> Self {
        let u: Vec<f64> = (0..grid.len())
            .map(|k| {
                if grid.fixed[k] {
                    grid.value(k)
                } else {
                    initial[k]
                }
            })
            .collect();
        let (runs, row_runs) = free_runs(grid);
        Self {
            nx: grid.nx,
            self_w: 1.0 - fraction,
            nbr_w: fraction / (4.0 + gamma),
            runs,
            row_runs,
            next: u.clone(),
            u,
            steps: 0,
        }
    }

    /// The current field.
    pub fn field(&self) -> &[f64] {
        &self.u
    }

    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Advances `n` steps, up to `STEPS_PER_PASS` per pass over the grid (see
    /// [`wavefront`]): the same arithmetic as single steps, with the grid streamed from memory
    /// once per pass instead of once per step.
    pub fn run(&mut self, n: usize) {
        let mut left = n;
        while left > 0 {
            let depth = left.min(STEPS_PER_PASS);
            wavefront(
                &self.runs,
                &self.row_runs,
                self.nx,
                self.self_w,
                self.nbr_w,
                depth,
                &mut self.u,
                &mut self.next,
            );
            if depth % 2 == 1 {
                std::mem::swap(&mut self.u, &mut self.next);
            }
            self.steps += depth;
            left -= depth;
        }
    }

    /// One step over the interior (the outer ring is fixed by construction).
    pub fn step(&mut self) {
        let rows = self.row_runs.len() - 1;
        let all = &self.runs[self.row_runs[0]..self.row_runs[rows]];
        let (sw, nw) = (self.self_w, self.nbr_w);
        one_step(all, self.nx, sw, nw, &self.u, &mut self.next);
        std::mem::swap(&mut self.u, &mut self.next);
        self.steps += 1;
    }
}

/// next = (1 − f)·u + f/(4 + γ)·Σ neighbours of u over the cells of `runs`.
#[inline(always)]
fn relax_runs(runs: &[(usize, usize)], nx: usize, sw: f64, nw: f64, u: &[f64], next: &mut [f64]) {
    for &(k0, k1) in runs {
        let m = k1 - k0;
        let out = &mut next[k0..k1];
        let [centre, west, east, south, north] = super::wide::stencil_slices(u, nx, k0, k1);
        // Equal-length slices: no bounds checks, so the loop vectorises.
        for i in 0..m {
            out[i] = sw * centre[i] + nw * ((west[i] + east[i]) + (south[i] + north[i]));
        }
    }
}

super::wide::wide_kernel! {
    /// One explicit step from `u` into `next` over `runs`.
    fn one_step(runs: &[(usize, usize)], nx: usize, sw: f64, nw: f64, u: &[f64], next: &mut [f64]) {
        relax_runs(runs, nx, sw, nw, u, next);
    }
}

/// Steps per pass of [`Explicit::run`]: the wavefront touches `STEPS_PER_PASS` + 2 rows of
/// both buffers (160 KB at 1000 cells a row), which stay in the core's L2 cache.
const STEPS_PER_PASS: usize = 8;

super::wide::wide_kernel! {
    /// `depth` explicit steps in one pass, alternating `u` → `next` → `u` …: the result is in
    /// `u` when `depth` is even and in `next` when it is odd. Step s (from 0) of row j runs at
    /// front j + s, after step s − 1 of rows j − 1, j and j + 1 (fronts j + s − 2 … j + s,
    /// the last one earlier in the same front) and before step s + 1 overwrites any row it
    /// reads (fronts j + s … j + s + 2, later in the same front or after).
    #[allow(clippy::too_many_arguments)]
    fn wavefront(
        runs: &[(usize, usize)],
        row_runs: &[usize],
        nx: usize,
        sw: f64,
        nw: f64,
        depth: usize,
        u: &mut [f64],
        next: &mut [f64],
    ) {
        let row = |j: usize| &runs[row_runs[j]..row_runs[j + 1]];
        let last = row_runs.len().saturating_sub(2);
        for front in 1..last + depth {
            for s in 0..depth.min(front) {
                let j = front - s;
                if j > last {
                    continue;
                }
                if s % 2 == 0 {
                    relax_runs(row(j), nx, sw, nw, u, next);
                } else {
                    relax_runs(row(j), nx, sw, nw, next, u);
                }
            }
        }
    }
}

/// The runs of consecutive free interior cells as index ranges [first, end), and where each
/// row's runs begin (rows 0 and ny − 1, the ring, have none; one entry more than rows).
fn free_runs(grid: &Grid) -> (Vec<(usize, usize)>, Vec<usize>) {
    let mut runs = Vec::new();
    let mut row_runs = vec![0];
    for j in 0..grid.ny {
        let row = j * grid.nx;
        let mut start = None;
        let interior_row = j > 0 && j + 1 < grid.ny;
        for i in 1..grid.nx {
            let k = row + i;
            let free = interior_row && i + 1 < grid.nx && !grid.fixed[k];
            match (free, start) {
                (true, None) => start = Some(k),
                (false, Some(s)) => {
                    runs.push((s, k));
                    start = None;
                }
                _ => {}
            }
        }
        row_runs.push(runs.len());
    }
    (runs, row_runs)
}
