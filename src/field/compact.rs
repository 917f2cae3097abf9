//! The coarse levels of the multigrid in red–black order: each colour's cells stored apart,
//! row by row, so that a half-sweep, a residual or a transfer reads and writes unit-stride
//! rows the compiler vectorises. [measured] In natural order the relaxation of every second
//! cell ran scalar (12 instructions a cell on the coarse levels), and the coarse levels of
//! the W-cycle relax as many rows per iteration as the finest one.
//!
//! Cell (i, j) of an nx × ny level has colour c = (i + j) mod 2 and lives at slot
//! c·ny·h + j·h + ⌊i/2⌋ (h = ⌈nx/2⌉ rounded up to a multiple of 8 slots a row and colour). Its north and south neighbours
//! (the other colour, same i) are at the other colour's slot ± h; west and east at slots
//! s − 1, s when i is even and s, s + 1 when i is odd. Slots outside the interior have zero
//! coefficients and stay 0. Every kernel does the arithmetic of the natural-order one in the
//! same order, so the cycle's result is unchanged bit for bit.

use super::multigrid::{Level, Real, wavefront};
use super::wide::wide_kernel;

/// A coarse level's 5-point operator in red–black order (see the module docs).
#[derive(Debug, Clone)]
pub struct Compact {
    /// Cells along x (ring included).
    pub nx: usize,
    /// Cells along y (ring included).
    pub ny: usize,
    /// Slots per row and colour: ⌈nx/2⌉ rounded up to a multiple of 8.
    h: usize,
    /// Diagonal.
    diag: Vec<Real>,
    /// 1 / diagonal on active cells, 0 elsewhere.
    inv: Vec<Real>,
    /// Couplings with the west, east, south and north neighbours (≥ 0).
    west: Vec<Real>,
    east: Vec<Real>,
    south: Vec<Real>,
    north: Vec<Real>,
}

/// Where the west and east neighbours of a row's cells of one colour start in the other
/// colour's row: one slot before when the cells have even i.
#[inline(always)]
fn west_offset(colour: usize, j: usize) -> usize {
    usize::from((colour + j) % 2 == 0)
}

impl Compact {
    /// Vector length of this level (both colours, ring included).
    pub fn len(&self) -> usize {
        2 * self.ny * self.h
    }

    /// The slot of cell (i, j).
    fn slot(&self, i: usize, j: usize) -> usize {
        ((i + j) % 2) * self.ny * self.h + j * self.h + i / 2
    }

    /// The operator of a natural-order level, reordered.
    pub fn new(level: &Level) -> Self {
        let (nx, ny) = (level.nx, level.ny);
        // Whole vectors of 8: no scalar remainder loops on the short rows of coarse levels.
        let h = nx.div_ceil(2).next_multiple_of(8);
        let mut out = Self {
            nx,
            ny,
            h,
            diag: vec![0.0; 2 * ny * h],
            inv: vec![0.0; 2 * ny * h],
            west: vec![0.0; 2 * ny * h],
            east: vec![0.0; 2 * ny * h],
            south: vec![0.0; 2 * ny * h],
            north: vec![0.0; 2 * ny * h],
        };
        for j in 1..ny - 1 {
            for i in 1..nx - 1 {
                let (k, s) = (j * nx + i, out.slot(i, j));
                let d = level.diag(k);
                out.diag[s] = d as Real;
                out.inv[s] = if d > 0.0 { (1.0 / d) as Real } else { 0.0 };
                out.west[s] = level.west(k) as Real;
                out.east[s] = level.west(k + 1) as Real;
                out.south[s] = level.south(k) as Real;
                out.north[s] = level.south(k + nx) as Real;
            }
        }
        out
    }

    /// The slots of row j of `colour`.
    #[inline(always)]
    fn row(&self, colour: usize, j: usize) -> std::ops::Range<usize> {
        let start = colour * self.ny * self.h + j * self.h;
        start..start + self.h
    }

    /// `count` Gauss–Seidel sweeps from colour `first` (the same row order as the finest
    /// level's, one wavefront), in one vector-width dispatch. `from_zero`: x is taken as 0
    /// whatever it holds (its first colour is inv·b, and every cell of the other colour is
    /// written before it is read).
    pub fn sweeps(&self, b: &[Real], x: &mut [Real], first: usize, count: usize, from_zero: bool) {
        compact_sweeps(self, b, x, first, count, from_zero);
    }

    /// Gauss–Seidel on row j's cells of `colour`; `zero`: with the neighbours taken as 0.
    #[inline(always)]
    fn relax_row(&self, b: &[Real], x: &mut [Real], j: usize, colour: usize, zero: bool) {
        let (h, half) = (self.h, self.ny * self.h);
        let mine = self.row(colour, j);
        let (lo, hi) = x.split_at_mut(half);
        let (cur, other) = if colour == 0 { (lo, &*hi) } else { (hi, &*lo) };
        let o = j * h - west_offset(colour, j);
        let (xw, xe) = (&other[o..o + h], &other[o + 1..o + 1 + h]);
        let (xs, xn) = (&other[j * h - h..j * h], &other[j * h + h..j * h + 2 * h]);
        let cur = &mut cur[j * h..j * h + h];
        let (rhs, inv) = (&b[mine.clone()], &self.inv[mine.clone()]);
        let (cw, ce) = (&self.west[mine.clone()], &self.east[mine.clone()]);
        let (cs, cn) = (&self.south[mine.clone()], &self.north[mine]);
        if zero {
            for s in 0..h {
                cur[s] = inv[s] * rhs[s];
            }
            return;
        }
        for s in 0..h {
            let sum = rhs[s] + cw[s] * xw[s] + ce[s] * xe[s] + cs[s] * xs[s] + cn[s] * xn[s];
            cur[s] = inv[s] * sum;
        }
    }

    /// Red, black, black, red: a symmetric smoothing step.
    pub fn symmetric_sweep(&self, b: &[Real], x: &mut [Real]) {
        self.sweeps(b, x, 0, 1, false);
        self.sweeps(b, x, 1, 1, false);
    }

    /// res = b − A·x on the interior rows.
    pub fn residual(&self, b: &[Real], x: &[Real], res: &mut [Real]) {
        compact_residual(self, b, x, res);
    }
}

wide_kernel! {
    /// [`Compact::sweeps`].
    fn compact_sweeps(
        level: &Compact,
        b: &[Real],
        x: &mut [Real],
        first: usize,
        count: usize,
        from_zero: bool,
    ) {
        wavefront!(level.ny, first, count, |j, colour, sweep| {
            let zero = from_zero && sweep == 0 && colour == first;
            level.relax_row(b, x, j, colour, zero)
        });
    }
}

wide_kernel! {
    /// [`Compact::residual`].
    fn compact_residual(level: &Compact, b: &[Real], x: &[Real], res: &mut [Real]) {
        let (h, half) = (level.h, level.ny * level.h);
        for colour in 0..2 {
            let (own, other) = if colour == 0 { (0, half) } else { (half, 0) };
            for j in 1..level.ny - 1 {
                let mine = level.row(colour, j);
                let o = other + j * h - west_offset(colour, j);
                let (xw, xe) = (&x[o..o + h], &x[o + 1..o + 1 + h]);
                let at = other + j * h;
                let (xs, xn) = (&x[at - h..at], &x[at + h..at + 2 * h]);
                let xc = &x[own + j * h..own + j * h + h];
                let (dg, rhs) = (&level.diag[mine.clone()], &b[mine.clone()]);
                let (cw, ce) = (&level.west[mine.clone()], &level.east[mine.clone()]);
                let (cs, cn) = (&level.south[mine.clone()], &level.north[mine.clone()]);
                let out = &mut res[mine];
                for s in 0..h {
                    let ax = dg[s] * xc[s] - cw[s] * xw[s] - ce[s] * xe[s] - cs[s] * xs[s]
                        - cn[s] * xn[s];
                    out[s] = rhs[s] - ax;
                }
            }
        }
    }
}

/// Writes a natural-order row of `level` (nx cells) into its compact row j.
#[inline(always)]
fn pack_row(level: &Compact, j: usize, natural: &[Real], v: &mut [Real]) {
    for colour in 0..2 {
        let p = (colour + j) % 2; // i of the row's first cell of this colour
        let row = &mut v[level.row(colour, j)];
        for (s, slot) in row.iter_mut().enumerate() {
            *slot = natural.get(2 * s + p).copied().unwrap_or(0.0);
        }
    }
}

/// Reads compact row j of `level` into natural order (nx cells).
#[inline(always)]
fn unpack_row(level: &Compact, j: usize, v: &[Real], natural: &mut [Real]) {
    for colour in 0..2 {
        let p = (colour + j) % 2;
        let row = &v[level.row(colour, j)];
        for (s, &value) in row.iter().enumerate() {
            if let Some(cell) = natural.get_mut(2 * s + p) {
                *cell = value;
            }
        }
    }
}

wide_kernel! {
    /// coarse_b = Pᵀ·res from the finest level (natural order, nx wide): each interior
    /// coarse cell the sum of its 2 × 2 fine cells, in the order of the natural-order kernel.
    pub fn restrict_from_natural(nx: usize, res: &[Real], coarse: &Compact, coarse_b: &mut [Real]) {
        let mut row = vec![0.0; coarse.nx];
        for cj in 1..coarse.ny - 1 {
            let (lower, upper) = ((2 * cj - 1) * nx, 2 * cj * nx);
            let (lo, up) = (&res[lower..lower + nx], &res[upper..upper + nx]);
            let (lo, up) = (lo[1..].chunks_exact(2), up[1..].chunks_exact(2));
            for ((out, l), u) in row[1..coarse.nx - 1].iter_mut().zip(lo).zip(up) {
                *out = ((l[0] + l[1]) + u[0]) + u[1];
            }
            pack_row(coarse, cj, &row, coarse_b);
        }
    }
}

wide_kernel! {
    /// coarse_b = Pᵀ·res from a compact level: in fine row 2cj − 1 (odd) cells 2ci − 1 and
    /// 2ci are colour 0 at slot ci − 1 and colour 1 at slot ci; in row 2cj (even) colour 1 at
    /// ci − 1 and colour 0 at ci.
    pub fn restrict_compact(fine: &Compact, res: &[Real], coarse: &Compact, coarse_b: &mut [Real]) {
        let mut row = vec![0.0; coarse.nx];
        let n = coarse.nx - 2; // interior coarse cells: slots 0..n − 1 and 1..n
        for cj in 1..coarse.ny - 1 {
            let (y1, y2) = (2 * cj - 1, 2 * cj);
            let (a, b) = (&res[fine.row(0, y1)], &res[fine.row(1, y1)]);
            let (c, d) = (&res[fine.row(1, y2)], &res[fine.row(0, y2)]);
            let (a, b, c, d) = (&a[..n], &b[1..=n], &c[..n], &d[1..=n]);
            let out = &mut row[1..=n];
            for s in 0..n {
                out[s] = ((a[s] + b[s]) + c[s]) + d[s];
            }
            pack_row(coarse, cj, &row, coarse_b);
        }
    }
}

wide_kernel! {
    /// x += α·P·coarse_x on the finest level's active cells (natural order, `inv` its 1/diag).
    #[allow(clippy::too_many_arguments)]
    pub fn prolong_to_natural(
        nx: usize,
        ny: usize,
        alpha: Real,
        inv: &[Real],
        coarse: &Compact,
        coarse_x: &[Real],
        x: &mut [Real],
    ) {
        let mut c = vec![0.0; coarse.nx];
        for j in 1..ny - 1 {
            let cj = (j - 1) / 2 + 1;
            if j % 2 == 1 {
                unpack_row(coarse, cj, coarse_x, &mut c);
            }
            let row = j * nx;
            super::multigrid::prolong_row(alpha, &c, &inv[row..row + nx], &mut x[row..row + nx]);
        }
    }
}

wide_kernel! {
    /// x += α·P·coarse_x on a compact level's active cells: the cells of colour c in row j
    /// start at i = p = (c + j) mod 2, and slot s (i = 2s + p) takes coarse cell s + p of the
    /// coarse row in natural order.
    pub fn prolong_compact(
        fine: &Compact,
        alpha: Real,
        coarse: &Compact,
        coarse_x: &[Real],
        x: &mut [Real],
    ) {
        let h = fine.h;
        let mut c = vec![0.0; coarse.nx.max(h + 1)];
        for j in 1..fine.ny - 1 {
            let cj = (j - 1) / 2 + 1;
            if j % 2 == 1 {
                unpack_row(coarse, cj, coarse_x, &mut c[..coarse.nx]);
            }
            for colour in 0..2 {
                let p = (colour + j) % 2;
                let mine = fine.row(colour, j);
                let (inv, cv) = (&fine.inv[mine.clone()], &c[p..p + h]);
                let x = &mut x[mine];
                for s in 0..h {
                    x[s] += if inv[s] > 0.0 { alpha * cv[s] } else { 0.0 };
                }
            }
        }
    }
}
