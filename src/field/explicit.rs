//! The unsteady explicit scheme of paper Eq. 6:
//! u_{i+1;r} = u_{i;r} + τ·(a/h²)·Σ_m (u_{i;m} − u_{i;r}) − τ·g·u_{i;r}, 4 neighbours.
//!
//! The paper's step τ = h²/(aM) diverges when g > 0; coplan uses τ = f·h²/(a·M + g·h²),
//! f ∈ (0, 1], which keeps every update a convex combination. With γ = g·h²/a the update is
//! u' = (1 − f)·u + f/(4 + γ)·Σ_m u_m: at f = 1, Jacobi averaging.

use super::grid::Grid;

/// The explicit scheme on one grid, with its two buffers.
///
/// Every interior cell is updated with the same weights (a branch-free, vectorisable row
/// kernel streaming one array in and one out); the fixed cells are then re-imposed from a
/// sparse list, which is far cheaper than weighting every cell by a mask.
#[derive(Debug, Clone)]
pub struct Explicit {
    nx: usize,
    ny: usize,
    /// Weight of the cell's own value, 1 − f.
    self_w: f64,
    /// Weight of each neighbour, f/(4 + γ).
    nbr_w: f64,
    /// Interior fixed cells and their values.
    held: Vec<(usize, f64)>,
    u: Vec<f64>,
    next: Vec<f64>,
    steps: usize,
}

impl Explicit {
    /// Starts from `initial` (fixed cells are taken from the grid). `fraction` is f.
    pub fn new(grid: &Grid, gamma: f64, fraction: f64, initial: &[f64]) -> Self {
        let held = super::multigrid::interior(grid.nx, grid.ny)
            .filter(|&k| grid.fixed[k])
            .map(|k| (k, grid.value[k]))
            .collect();
        let u: Vec<f64> = (0..grid.len())
            .map(|k| {
                if grid.fixed[k] {
                    grid.value[k]
                } else {
                    initial[k]
                }
            })
            .collect();
        Self {
            nx: grid.nx,
            ny: grid.ny,
            self_w: 1.0 - fraction,
            nbr_w: fraction / (4.0 + gamma),
            held,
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

    /// Advances `n` steps.
    pub fn run(&mut self, n: usize) {
        for _ in 0..n {
            self.step();
        }
    }

    /// One step over the interior (the outer ring is fixed by construction).
    pub fn step(&mut self) {
        let (nx, sw, nw) = (self.nx, self.self_w, self.nbr_w);
        for j in 1..self.ny - 1 {
            let row = j * nx;
            let (down, mid, up) = (
                &self.u[row - nx..row],
                &self.u[row..row + nx],
                &self.u[row + nx..row + 2 * nx],
            );
            let out = &mut self.next[row + 1..row + nx - 1];
            // Zipped slices: no bounds checks, so the loop vectorises.
            let cells = mid.windows(3).zip(&down[1..nx - 1]).zip(&up[1..nx - 1]);
            for (o, ((w, s), n)) in out.iter_mut().zip(cells) {
                *o = sw * w[1] + nw * ((w[0] + w[2]) + (s + n));
            }
        }
        for &(k, v) in &self.held {
            self.next[k] = v;
        }
        std::mem::swap(&mut self.u, &mut self.next);
        self.steps += 1;
    }
}
