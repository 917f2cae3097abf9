//! Aggregation multigrid for the 5-point operator on a masked grid, used as the preconditioner
//! of CG (see `steady.rs`).
//!
//! Each level is a symmetric 5-point stencil on a grid whose outer ring is inactive. A coarse
//! cell aggregates 2 × 2 fine interior cells; its operator is the exact Galerkin product PᵀAP
//! for piecewise-constant P, which stays a 5-point stencil, stays SPD and needs no knowledge
//! of the geometry (discs, polygons, a single goal cell). The cycle smooths with red–black
//! Gauss–Seidel, red→black before and black→red after the coarse correction, and solves each
//! coarse level by two cycles of the next (a W-cycle), so the cycle is a symmetric operator
//! that CG may use. The W-cycle is what makes the convergence independent of the grid: a
//! piecewise-constant coarse space loses a constant factor per level, which one V-cycle
//! compounds over the 7–10 levels and two cycles per level do not (on the paper scenario,
//! 39 → 16 CG iterations at 250² and 49 → 14 at 1000², at ~15 % more work per iteration).
//! Written by hand: no maintained Rust crate offers geometric or aggregation multigrid for a
//! masked stencil.
//!
//! [`Level`] is an operator in natural order: the finest one serves CG (products, the
//! backward error) and every level is built in it (the Galerkin product); the cycle runs on
//! the same operators reordered red–black ([`Compact`]), where its kernels vectorise.

use super::compact::{Compact, prolong_on, restrict_on};
use super::duo::Duo;
use super::wide::{stencil_slices, wide_kernel};

/// The precision of the cycle: every level's coefficients and vectors. CG itself runs in
/// f64 and hands the cycle its residual scaled by a power of two, so that single precision
/// only limits how well the cycle approximates A⁻¹ (about seven digits, far finer than the
/// one digit a cycle gains), never the accuracy of the solution; it halves the bytes every
/// sweep moves. Below [`FLUSH`] the scaled residual is taken as 0 (no subnormal arithmetic).
pub type Real = f32;

/// Scaled residual entries below this are 0 to the cycle: 2⁻¹⁰⁰ ≈ 8·10⁻³¹ keeps the cycle's
/// values some 10⁷ above f32's subnormal range. CG still sees them, and the next correction
/// round, scaled anew, reaches them.
pub const FLUSH: f64 = 7.888609052210118e-31;

/// One level: a symmetric 5-point operator. Matrix row k is
/// diag(k)·x[k] − west(k)·x[k−1] − west(k+1)·x[k+1] − south(k)·x[k−nx] − south(k+nx)·x[k+nx].
#[derive(Debug, Clone)]
pub struct Level {
    /// Cells along x (ring included).
    pub nx: usize,
    /// Cells along y (ring included).
    pub ny: usize,
    /// Diagonal; 0 on inactive cells. Empty on a uniform level (see `uniform_diag`).
    diag: Vec<Real>,
    /// Coupling of cell k with k − 1 (≥ 0). Empty on a uniform level.
    west: Vec<Real>,
    /// Coupling of cell k with k − nx (≥ 0). Empty on a uniform level.
    south: Vec<Real>,
    /// 1 / diag on active cells, 0 on inactive ones.
    inv_diag: Vec<Real>,
    /// `Some(d)` when every active cell has diagonal d and coupling 1 with each active
    /// neighbour (the finest level). Its kernels then read only the vectors and `inv_diag`
    /// (two or three arrays instead of five or six), which is exact for vectors that are 0 on
    /// the inactive cells: every vector CG and the cycle hand to this level. It stores no
    /// diagonal or couplings (24 MB saved at 1000²): they follow from which cells are active.
    uniform_diag: Option<f64>,
}

impl Level {
    /// The operator of the free cells of a grid: diag 4 + γ, coupling 1 between free
    /// neighbours. `free[k]` must be false on the outer ring.
    pub fn fine(nx: usize, ny: usize, free: &[bool], gamma: f64) -> Self {
        let d = 4.0 + gamma;
        let mut inv_diag = vec![0.0; nx * ny];
        for k in interior(nx, ny) {
            if free[k] {
                inv_diag[k] = (1.0 / d) as Real;
            }
        }
        Self {
            nx,
            ny,
            diag: Vec::new(),
            west: Vec::new(),
            south: Vec::new(),
            inv_diag,
            uniform_diag: Some(d),
        }
    }

    /// This uniform level with only the cells `keep` active (a subset of its own): the
    /// operator's principal submatrix on them. `None` on a coarse level.
    pub fn restricted(&self, keep: &[bool]) -> Option<Self> {
        self.uniform_diag?;
        let inv_diag = self
            .inv_diag
            .iter()
            .zip(keep)
            .map(|(&inv, &k)| if k { inv } else { 0.0 })
            .collect();
        Some(Self {
            nx: self.nx,
            ny: self.ny,
            diag: Vec::new(),
            west: Vec::new(),
            south: Vec::new(),
            inv_diag,
            uniform_diag: self.uniform_diag,
        })
    }

    /// The diagonal of a uniform level (every active cell's), and 1/diag per cell (0 on the
    /// inactive ones): all that its kernels read.
    pub fn uniform(&self) -> Option<(f64, &[Real])> {
        Some((self.uniform_diag?, &self.inv_diag))
    }

    /// Whether cell k is active (not held).
    #[inline(always)]
    fn active(&self, k: usize) -> bool {
        self.inv_diag[k] > 0.0
    }

    /// Diagonal of row k (0 on inactive cells).
    #[inline(always)]
    pub fn diag(&self, k: usize) -> f64 {
        match self.uniform_diag {
            Some(d) if self.active(k) => d,
            Some(_) => 0.0,
            None => f64::from(self.diag[k]),
        }
    }

    /// Coupling of cell k with k − 1.
    #[inline(always)]
    pub fn west(&self, k: usize) -> f64 {
        match self.uniform_diag {
            Some(_) => f64::from(u8::from(self.active(k) && self.active(k - 1))),
            None => f64::from(self.west[k]),
        }
    }

    /// Coupling of cell k with k − nx.
    #[inline(always)]
    pub fn south(&self, k: usize) -> f64 {
        match self.uniform_diag {
            Some(_) => f64::from(u8::from(self.active(k) && self.active(k - self.nx))),
            None => f64::from(self.south[k]),
        }
    }

    /// A coarse level from its operator, computed in f64 and stored in [`Real`].
    fn from_parts(nx: usize, ny: usize, diag: &[f64], west: &[f64], south: &[f64]) -> Self {
        let real = |v: &[f64]| v.iter().map(|&c| c as Real).collect::<Vec<_>>();
        let inv_diag = diag
            .iter()
            .map(|&d| if d > 0.0 { (1.0 / d) as Real } else { 0.0 })
            .collect();
        Self {
            nx,
            ny,
            diag: real(diag),
            west: real(west),
            south: real(south),
            inv_diag,
            uniform_diag: None,
        }
    }

    /// y = A·x (zero on inactive cells) in f64, for CG: the finest level's operator.
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        let d = self
            .uniform_diag
            .expect("CG runs on the finest level, which is uniform");
        uniform_product(self.nx, self.ny, d, &self.inv_diag, x, y);
    }

    /// The next coarser level, unless this one is the coarsest (interior at most
    /// [`COARSEST_SIDE`] cells on its longer side).
    fn coarsen_if_large(&self) -> Option<Self> {
        (self.nx.max(self.ny) - 2 > COARSEST_SIDE).then(|| self.coarsen())
    }

    /// The Galerkin coarse level PᵀAP for 2 × 2 aggregation of interior cells.
    fn coarsen(&self) -> Self {
        let (cnx, cny) = (coarse_dim(self.nx), coarse_dim(self.ny));
        let n = cnx * cny;
        let (mut diag, mut west, mut south) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        // Cell (i, j) has parent ((i − 1)/2 + 1, (j − 1)/2 + 1): its west neighbour shares
        // it when i is even, its south neighbour when j is even.
        for j in 1..self.ny - 1 {
            let crow = ((j - 1) / 2 + 1) * cnx;
            for i in 1..self.nx - 1 {
                let k = j * self.nx + i;
                if !self.active(k) {
                    continue;
                }
                let pk = crow + (i - 1) / 2 + 1;
                diag[pk] += self.diag(k);
                for (w, shared, into) in [
                    (self.west(k), i % 2 == 0, &mut west),
                    (self.south(k), j % 2 == 0, &mut south),
                ] {
                    if w == 0.0 {
                        continue;
                    }
                    if shared {
                        diag[pk] -= 2.0 * w;
                    } else {
                        into[pk] += w;
                    }
                }
            }
        }
        Self::from_parts(cnx, cny, &diag, &west, &south)
    }
}

wide_kernel! {
    /// `out` = A·x in f64 for the finest level's shape: diagonal d, unit couplings, rows of
    /// inactive cells (inv_diag 0) zero.
    fn uniform_product(nx: usize, ny: usize, d: f64, inv_diag: &[Real], x: &[f64], out: &mut [f64]) {
        for j in 1..ny - 1 {
            let (k0, k1) = (j * nx + 1, j * nx + nx - 1);
            let [c, w, e, s, n] = stencil_slices(x, nx, k0, k1);
            let inv = &inv_diag[k0..k1];
            let o = &mut out[k0..k1];
            for i in 0..k1 - k0 {
                let v = d * c[i] - (w[i] + e[i] + s[i] + n[i]);
                o[i] = if inv[i] > 0.0 { v } else { 0.0 };
            }
        }
    }
}

/// The row order of `count` red–black sweeps of a level with `ny` rows (ring included) run
/// as one wavefront: `relax` for every interior row `j`, `colour` and `sweep` (0..count).
/// A macro rather than a function taking a closure: a closure is compiled apart from the vector-width kernel that
/// calls it, for the baseline CPU (the coarse levels' sweeps ran in SSE2).
///
/// One sweep is the steps k = 1..=last + 1 over the interior rows 1..=last: step k
/// relaxes row k's first colour (k ≤ last), then row k − 1's second (k ≥ 2), whose
/// neighbours, all of the first colour, are final by then. Sweep q runs two steps behind
/// sweep q − 1: its step k needs sweep q − 1's values of rows k − 1..=k + 1, final after
/// that sweep's step k + 2, and overwrites nothing that sweep still reads (it reads row
/// k's first colour up to its step k + 2, which comes first in the same wavefront step).
/// So the result is bit for bit that of the sweeps one after the other, while the rows
/// they share are still in cache.
macro_rules! wavefront {
    ($ny:expr, $first:expr, $count:expr, |$j:ident, $colour:ident, $sweep:ident| $relax:expr) => {{
        let (last, first, count): (usize, usize, usize) = ($ny - 2, $first, $count);
        for t in 1..=last + 1 + 2 * count.saturating_sub(1) {
            for q in 0..count {
                if t <= 2 * q || t - 2 * q > last + 1 {
                    continue;
                }
                let k = t - 2 * q;
                if k <= last {
                    let ($j, $colour, $sweep) = (k, first, q);
                    $relax;
                }
                if k >= 2 {
                    let ($j, $colour, $sweep) = (k - 1, 1 - first, q);
                    $relax;
                }
            }
        }
    }};
}
pub(crate) use wavefront;

/// Interior cell indices (everything but the outer ring), row by row.
pub fn interior(nx: usize, ny: usize) -> impl Iterator<Item = usize> {
    (1..ny.saturating_sub(1)).flat_map(move |j| (1..nx.saturating_sub(1)).map(move |i| j * nx + i))
}

/// n zeros, written rather than allocated zeroed: their pages fault in now, on this thread,
/// not later inside a two-thread solve, where both threads faulting at once contend for the
/// page tables [measured on this VM, medians of 200 solves at 250²: with fresh pages
/// 7.7–8.1 ms with a helper against 6.6–7.0 alone; faulted in first, 5.5 against 6.5].
pub fn touched<T: Copy + Default>(n: usize) -> Vec<T> {
    std::iter::repeat_n(T::default(), n).collect()
}

fn coarse_dim(n: usize) -> usize {
    (n - 2).div_ceil(2) + 2
}

/// The hierarchy: every level's operator, built once and shared (read-only) by every solve
/// on the grid and every thread; [`Multigrid::fine_cycle`] applies one W-cycle with the
/// caller's [`Scratch`]. Every level of the cycle is in red–black order ([`Compact`]); the
/// finest one is also kept in natural order, for CG.
#[derive(Debug, Clone)]
pub struct Multigrid {
    fine: Level,
    /// Levels 1, 2, …: coarser and coarser.
    coarse: Vec<Compact>,
    /// Red–black sweeps before and after each coarse correction.
    sweeps: usize,
    /// Scale of the coarse correction: piecewise-constant aggregation under-corrects smooth
    /// errors, and scaling keeps the cycle symmetric.
    over_correction: Real,
}

/// Per-solve vectors of every level (one `Scratch` per concurrent solve): the finest first.
#[derive(Debug, Clone)]
pub struct Scratch {
    /// The finest level's right-hand side and solution in natural order, as CG has them.
    natural_b: Vec<Real>,
    natural_x: Vec<Real>,
    levels: Vec<LevelScratch>,
}

/// One level's vectors. The finest level needs no `b2` and `x2`.
#[derive(Debug, Clone, Default)]
struct LevelScratch {
    /// Right-hand side: CG's residual, scaled, on the finest level; restricted from the level
    /// above on the others.
    b: Vec<Real>,
    /// Approximate solution.
    x: Vec<Real>,
    /// Residual, restricted to the level below.
    res: Vec<Real>,
    /// The second cycle's right-hand side (the first cycle's residual) and correction.
    b2: Vec<Real>,
    x2: Vec<Real>,
}

/// Stop coarsening when the interior is at most this many cells on its longer side.
const COARSEST_SIDE: usize = 4;
/// Coarse-correction scale: piecewise-constant aggregation under-corrects smooth errors. With
/// the W-cycle on the paper scenario, CG iterations at 250² / 1000²: 29 / 35 at 1.0, 18 / 19 at
/// 1.4, 16 / 15 at 1.7, 15 / 16 at 2.0 (2 sweeps; 1 sweep needs 20 / 20 at 1.6–1.7).
const OVER_CORRECTION: f64 = 1.7;
/// Cycles of the level below that stand in for each coarse level's solve: 2 is a W-cycle.
const COARSE_CYCLES: usize = 2;
/// Symmetric sweeps that stand in for an exact solve on the coarsest level (at most 4 × 4
/// interior cells). The W-cycle visits it 2^(levels − 1) times per iteration; [measured] 4
/// instead of 16 leaves every layout's CG iterations unchanged.
const COARSEST_SWEEPS: usize = 4;

/// The finest level of one solve: the hierarchy's with the solve's held cells inactive (its
/// principal submatrix), in natural order for CG and in red–black order for the cycle.
#[derive(Debug)]
pub struct SolveLevel {
    /// For CG: products, residuals and the backward error.
    pub natural: Level,
    compact: Compact,
}

impl Multigrid {
    /// Builds the hierarchy above `fine`.
    pub fn new(fine: Level, sweeps: usize) -> Self {
        let mut coarse = Vec::new();
        let mut last = fine.coarsen_if_large();
        while let Some(level) = last {
            last = level.coarsen_if_large();
            coarse.push(Compact::new(&level));
        }
        Self {
            fine,
            coarse,
            sweeps,
            over_correction: OVER_CORRECTION as Real,
        }
    }

    /// The finest level of a solve that holds every cell but `keep` (a subset of the
    /// hierarchy's free cells).
    pub fn solve_level(&self, keep: &[bool]) -> SolveLevel {
        let natural = self
            .fine
            .restricted(keep)
            .expect("the finest level is uniform");
        let compact = Compact::new(&natural);
        SolveLevel { natural, compact }
    }

    /// Scratch vectors for one solve.
    pub fn scratch(&self) -> Scratch {
        let vectors = |n: usize| LevelScratch {
            b: touched(n),
            x: touched(n),
            res: touched(n),
            b2: touched(n),
            x2: touched(n),
        };
        let n = self.fine.nx * self.fine.ny;
        let top = Compact::len_for(self.fine.nx, self.fine.ny);
        let levels = std::iter::once(LevelScratch {
            b2: Vec::new(),
            x2: Vec::new(),
            ..vectors(top)
        })
        .chain(self.coarse.iter().map(|c| vectors(c.len())))
        .collect();
        Scratch {
            natural_b: touched(n),
            natural_x: touched(n),
            levels,
        }
    }

    /// Number of levels.
    pub fn depth(&self) -> usize {
        1 + self.coarse.len()
    }

    /// The finest level's right-hand side of the next [`Multigrid::fine_cycle`] in natural
    /// order, for the caller to fill (CG writes its residual there, scaled, while it
    /// updates it).
    pub fn fine_rhs(scratch: &mut Scratch) -> &mut [Real] {
        &mut scratch.natural_b
    }

    /// One symmetric W-cycle on the scratch's finest right-hand side, from 0; returns the
    /// approximate solution in natural order. `fine` stands in for the hierarchy's finest
    /// level (see [`Multigrid::solve_level`]), so that the cycle works on the principal
    /// submatrix of the operator that the solve has. With a `duo`, the large levels' passes
    /// are split between its two threads (the same values either way).
    pub fn fine_cycle<'s>(
        &self,
        duo: Option<&Duo>,
        fine: &SolveLevel,
        scratch: &'s mut Scratch,
    ) -> &'s [Real] {
        let top = &fine.compact;
        let own = &mut scratch.levels[0];
        let (mut b, mut x) = (std::mem::take(&mut own.b), std::mem::take(&mut own.x));
        top.pack_on(duo, &scratch.natural_b, &mut b);
        self.cycle(duo, top, &mut scratch.levels, 0, &b, &mut x);
        top.unpack_on(duo, &x, &mut scratch.natural_x);
        let own = &mut scratch.levels[0];
        (own.b, own.x) = (b, x);
        &scratch.natural_x
    }

    /// Level `l` of a cycle whose finest level is `top`.
    fn level<'a>(&'a self, top: &'a Compact, l: usize) -> Option<&'a Compact> {
        if l == 0 {
            Some(top)
        } else {
            self.coarse.get(l - 1)
        }
    }

    /// Solves level `l` (`scratch[0]` its vectors, `scratch[1..]` those below it)
    /// approximately for its scratch right-hand side, into its scratch solution:
    /// `COARSE_CYCLES` cycles, each on the residual the last one left. k such cycles make
    /// the operator A⁻¹(I − (I − BA)ᵏ): symmetric, as B is.
    fn coarse_solve(
        &self,
        duo: Option<&Duo>,
        top: &Compact,
        scratch: &mut [LevelScratch],
        l: usize,
    ) {
        let own = &mut scratch[0];
        let (b, mut x) = (std::mem::take(&mut own.b), std::mem::take(&mut own.x));
        let (mut b2, mut x2) = (std::mem::take(&mut own.b2), std::mem::take(&mut own.x2));
        self.cycle(duo, top, scratch, l, &b, &mut x);
        let level = self.level(top, l).expect("a level of the hierarchy");
        for _ in 1..COARSE_CYCLES {
            level.residual_on(duo, &b, &x, &mut b2);
            self.cycle(duo, top, scratch, l, &b2, &mut x2);
            x.iter_mut().zip(&x2).for_each(|(x, d)| *x += d);
        }
        let own = &mut scratch[0];
        (own.b, own.x, own.b2, own.x2) = (b, x, b2, x2);
    }

    /// One cycle on level `l`: x ≈ A_l⁻¹·b from x = 0 (`scratch[0]` the level's vectors,
    /// `scratch[1..]` those below it).
    fn cycle(
        &self,
        duo: Option<&Duo>,
        top: &Compact,
        scratch: &mut [LevelScratch],
        l: usize,
        b: &[Real],
        x: &mut [Real],
    ) {
        let level = self.level(top, l).expect("a level of the hierarchy");
        let Some(next) = self.level(top, l + 1) else {
            x.fill(0.0);
            for _ in 0..COARSEST_SWEEPS {
                level.symmetric_sweep(b, x);
            }
            return;
        };
        level.sweeps_on(duo, b, x, 0, self.sweeps, true);
        let (own, below) = scratch.split_at_mut(1);
        level.residual_on(duo, b, x, &mut own[0].res);
        restrict_on(duo, level, &own[0].res, next, &mut below[0].b);
        self.coarse_solve(duo, top, below, l + 1);
        prolong_on(duo, level, self.over_correction, next, &below[0].x, x);
        level.sweeps_on(duo, b, x, 1, self.sweeps, false);
    }
}
