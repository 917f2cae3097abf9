//! Aggregation multigrid for the 5-point operator on a masked grid, used as the preconditioner
//! of CG (see `steady.rs`).
//!
//! Each level is a symmetric 5-point stencil on a grid whose outer ring is inactive. A coarse
//! cell aggregates 2 × 2 fine interior cells; its operator is the exact Galerkin product PᵀAP
//! for piecewise-constant P, which stays a 5-point stencil, stays SPD and needs no knowledge
//! of the geometry (discs, polygons, a single goal cell). The V-cycle smooths with red–black
//! Gauss–Seidel, red→black before and black→red after the coarse correction, so the cycle is
//! a symmetric operator and CG may use it. Written by hand: no maintained Rust crate offers
//! geometric or aggregation multigrid for a masked stencil.

/// One level: a symmetric 5-point operator. Matrix row k is
/// diag[k]·x[k] − west[k]·x[k−1] − west[k+1]·x[k+1] − south[k]·x[k−nx] − south[k+nx]·x[k+nx].
#[derive(Debug, Clone)]
pub struct Level {
    /// Cells along x (ring included).
    pub nx: usize,
    /// Cells along y (ring included).
    pub ny: usize,
    /// Diagonal; 0 on inactive cells.
    pub diag: Vec<f64>,
    /// Coupling of cell k with k − 1 (≥ 0).
    pub west: Vec<f64>,
    /// Coupling of cell k with k − nx (≥ 0).
    pub south: Vec<f64>,
    /// 1 / diag on active cells, 0 on inactive ones.
    inv_diag: Vec<f64>,
}

impl Level {
    /// The operator of the free cells of a grid: diag 4 + γ, coupling 1 between free
    /// neighbours. `free[k]` must be false on the outer ring.
    pub fn fine(nx: usize, ny: usize, free: &[bool], gamma: f64) -> Self {
        let n = nx * ny;
        let (mut diag, mut west, mut south) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for k in interior(nx, ny) {
            if free[k] {
                diag[k] = 4.0 + gamma;
                west[k] = f64::from(u8::from(free[k - 1]));
                south[k] = f64::from(u8::from(free[k - nx]));
            }
        }
        Self::from_parts(nx, ny, diag, west, south)
    }

    fn from_parts(nx: usize, ny: usize, diag: Vec<f64>, west: Vec<f64>, south: Vec<f64>) -> Self {
        let inv_diag = diag
            .iter()
            .map(|&d| if d > 0.0 { 1.0 / d } else { 0.0 })
            .collect();
        Self {
            nx,
            ny,
            diag,
            west,
            south,
            inv_diag,
        }
    }

    /// y = A·x (zero on inactive cells).
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        self.rows(|k0, k1| {
            for (k, yk) in y.iter_mut().enumerate().take(k1).skip(k0) {
                *yk = self.row_product(x, k);
            }
        });
    }

    /// res = b − A·x.
    pub fn residual(&self, b: &[f64], x: &[f64], res: &mut [f64]) {
        self.rows(|k0, k1| {
            for (k, rk) in res.iter_mut().enumerate().take(k1).skip(k0) {
                *rk = b[k] - self.row_product(x, k);
            }
        });
    }

    #[inline(always)]
    fn row_product(&self, x: &[f64], k: usize) -> f64 {
        let nx = self.nx;
        self.diag[k] * x[k]
            - self.west[k] * x[k - 1]
            - self.west[k + 1] * x[k + 1]
            - self.south[k] * x[k - nx]
            - self.south[k + nx] * x[k + nx]
    }

    /// Calls `f(first, end)` with the index range of each interior row.
    #[inline(always)]
    fn rows(&self, mut f: impl FnMut(usize, usize)) {
        for j in 1..self.ny - 1 {
            f(j * self.nx + 1, j * self.nx + self.nx - 1);
        }
    }

    /// One Gauss–Seidel half-sweep over the cells of one colour ((i + j) % 2 == colour).
    /// Branch-free: inactive cells have `inv_diag` 0 and stay 0.
    fn relax_colour(&self, b: &[f64], x: &mut [f64], colour: usize) {
        let n = self.nx;
        for j in 1..self.ny - 1 {
            let row = j * n;
            let (below, rest) = x.split_at_mut(row);
            let (cur, above) = rest.split_at_mut(n);
            let (below, above) = (&below[row - n..], &above[..n]);
            let (inv, rhs) = (&self.inv_diag[row..row + n], &b[row..row + n]);
            let (w, s, s_up) = (
                &self.west[row..row + n + 1],
                &self.south[row..row + n],
                &self.south[row + n..row + 2 * n],
            );
            let mut i = 1 + (j + 1 + colour) % 2;
            while i < n - 1 {
                let sum = rhs[i]
                    + w[i] * cur[i - 1]
                    + w[i + 1] * cur[i + 1]
                    + s[i] * below[i]
                    + s_up[i] * above[i];
                cur[i] = inv[i] * sum;
                i += 2;
            }
        }
    }

    /// Red, black, black, red: a symmetric smoothing step.
    fn symmetric_sweep(&self, b: &[f64], x: &mut [f64]) {
        for colour in [0, 1, 1, 0] {
            self.relax_colour(b, x, colour);
        }
    }

    /// The Galerkin coarse level PᵀAP for 2 × 2 aggregation of interior cells.
    fn coarsen(&self) -> Self {
        let (cnx, cny) = (coarse_dim(self.nx), coarse_dim(self.ny));
        let n = cnx * cny;
        let (mut diag, mut west, mut south) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let parent = |k: usize| coarse_index(k, self.nx, cnx);
        for k in interior(self.nx, self.ny) {
            if self.diag[k] == 0.0 {
                continue;
            }
            let pk = parent(k);
            diag[pk] += self.diag[k];
            for (nb, w, into) in [
                (k - 1, self.west[k], &mut west),
                (k - self.nx, self.south[k], &mut south),
            ] {
                if w == 0.0 {
                    continue;
                }
                let pn = parent(nb);
                if pn == pk {
                    diag[pk] -= 2.0 * w;
                } else {
                    into[pk] += w;
                }
            }
        }
        Self::from_parts(cnx, cny, diag, west, south)
    }
}

/// Interior cell indices (everything but the outer ring), row by row.
pub fn interior(nx: usize, ny: usize) -> impl Iterator<Item = usize> {
    (1..ny.saturating_sub(1)).flat_map(move |j| (1..nx.saturating_sub(1)).map(move |i| j * nx + i))
}

fn coarse_dim(n: usize) -> usize {
    (n - 2).div_ceil(2) + 2
}

fn coarse_index(k: usize, nx: usize, cnx: usize) -> usize {
    let (i, j) = (k % nx, k / nx);
    ((j - 1) / 2 + 1) * cnx + (i - 1) / 2 + 1
}

/// Calls `f(fine index, coarse parent index)` for every interior cell of an `nx × ny` level
/// (row by row, without a division per cell).
#[inline(always)]
fn for_each_parent(nx: usize, ny: usize, cnx: usize, mut f: impl FnMut(usize, usize)) {
    for j in 1..ny - 1 {
        let crow = ((j - 1) / 2 + 1) * cnx + 1;
        for i in 1..nx - 1 {
            f(j * nx + i, crow + (i - 1) / 2);
        }
    }
}

/// The hierarchy: every level's operator, built once and shared (read-only) by every solve
/// on the grid and every thread; `precondition` applies one V-cycle with the caller's
/// [`Scratch`].
#[derive(Debug, Clone)]
pub struct Multigrid {
    levels: Vec<Level>,
    /// Red–black sweeps before and after each coarse correction.
    sweeps: usize,
    /// Scale of the coarse correction: piecewise-constant aggregation under-corrects smooth
    /// errors, and scaling keeps the cycle symmetric.
    over_correction: f64,
}

/// Per level below the finest: right-hand side, solution, residual (the finest level works
/// on the caller's vectors and needs only a residual). One per concurrent solve.
#[derive(Debug, Clone)]
pub struct Scratch {
    levels: Vec<[Vec<f64>; 3]>,
}

/// Stop coarsening when the interior is at most this many cells on its longer side.
const COARSEST_SIDE: usize = 4;
/// Coarse-correction scale: on the paper scenario 1.7 cuts CG iterations from 49 to 39
/// (measured over 1.0–2.0 with 1–3 sweeps; 2 sweeps and 1.7 were fastest).
const OVER_CORRECTION: f64 = 1.7;
/// Symmetric sweeps that stand in for an exact solve on the coarsest level.
const COARSEST_SWEEPS: usize = 16;

impl Multigrid {
    /// Builds the hierarchy above `fine`.
    pub fn new(fine: Level, sweeps: usize) -> Self {
        let mut levels = vec![fine];
        while let Some(last) = levels.last() {
            if last.nx.max(last.ny) - 2 <= COARSEST_SIDE {
                break;
            }
            let next = last.coarsen();
            levels.push(next);
        }
        Self {
            levels,
            sweeps,
            over_correction: OVER_CORRECTION,
        }
    }

    /// Scratch vectors for one solve.
    pub fn scratch(&self) -> Scratch {
        let levels = self
            .levels
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let n = l.nx * l.ny;
                let m = if i == 0 { 0 } else { n };
                [vec![0.0; m], vec![0.0; m], vec![0.0; n]]
            })
            .collect();
        Scratch { levels }
    }

    /// The finest level's operator.
    pub fn fine(&self) -> &Level {
        &self.levels[0]
    }

    /// Number of levels.
    pub fn depth(&self) -> usize {
        self.levels.len()
    }

    /// z ≈ A⁻¹·r by one symmetric V-cycle.
    pub fn precondition(&self, scratch: &mut Scratch, r: &[f64], z: &mut [f64]) {
        self.cycle(&mut scratch.levels, 0, r, z);
    }

    /// Level `l` onwards, on the scratch right-hand side and solution of that level.
    fn vcycle(&self, scratch: &mut [[Vec<f64>; 3]], l: usize) {
        let [b, x, _] = &mut scratch[l];
        let (b, mut x) = (std::mem::take(b), std::mem::take(x));
        self.cycle(scratch, l, &b, &mut x);
        scratch[l][0] = b;
        scratch[l][1] = x;
    }

    /// One V-cycle on level `l`: x ≈ A_l⁻¹·b from x = 0. The finest level works on the
    /// caller's vectors, so CG needs no copies.
    fn cycle(&self, scratch: &mut [[Vec<f64>; 3]], l: usize, b: &[f64], x: &mut [f64]) {
        let level = &self.levels[l];
        x.fill(0.0);
        if l + 1 == self.levels.len() {
            for _ in 0..COARSEST_SWEEPS {
                level.symmetric_sweep(b, x);
            }
            return;
        }
        for _ in 0..self.sweeps {
            level.relax_colour(b, x, 0);
            level.relax_colour(b, x, 1);
        }
        let (nx, ny, cnx) = (level.nx, level.ny, self.levels[l + 1].nx);
        {
            let (fine, coarse) = scratch.split_at_mut(l + 1);
            let res = &mut fine[l][2];
            level.residual(b, x, res);
            let coarse_b = &mut coarse[0][0];
            coarse_b.fill(0.0);
            for_each_parent(nx, ny, cnx, |k, p| coarse_b[p] += res[k]);
        }
        self.vcycle(scratch, l + 1);
        let coarse_x = &scratch[l + 1][1];
        let (diag, alpha) = (&level.diag, self.over_correction);
        for_each_parent(nx, ny, cnx, |k, p| {
            if diag[k] > 0.0 {
                x[k] += alpha * coarse_x[p];
            }
        });
        for _ in 0..self.sweeps {
            level.relax_colour(b, x, 1);
            level.relax_colour(b, x, 0);
        }
    }
}
