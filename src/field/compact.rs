//! The levels of the multigrid's cycle in red–black order: each colour's cells stored apart,
//! so that a half-sweep, a residual or a transfer reads and writes unit-stride runs the
//! compiler vectorises. [measured] In natural order the relaxation of every second cell ran
//! scalar (12 instructions a cell on the coarse levels), and the coarse levels of the W-cycle
//! relax as many rows per iteration as the finest one. CG's vectors stay in natural order;
//! [`Compact::pack`] and [`Compact::unpack`] convert the finest level's.
//!
//! The rows are skewed: cell (i, j) of an nx × ny level has the index L = j·(w + 1) + i
//! (w = nx rounded up to even), so its colour (i + j) mod 2 is the parity of L, and it lives
//! at slot ⌊L/2⌋ of its colour's array. Then every cell of colour c has its neighbours in the
//! other colour's array at the same offsets from its own slot m: west m − 1 + c, east m + c,
//! south m − w/2 − 1 + c, north m + w/2 + c. A half-sweep or a residual is one loop over a
//! run of slots (a row in a wavefront, or the whole level), with no per-row index
//! arithmetic. Slots outside the interior (the ring, the padding, one gap a row) have zero
//! coefficients and stay 0. Every kernel does the arithmetic of the natural-order one in the
//! same order, so the cycle's result is unchanged bit for bit.

use super::duo::{Duo, Shared, half, on_halves, spin_until};
use super::multigrid::{Level, Real, wavefront};
use super::wide::wide_kernel;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A level's 5-point operator in red–black order (see the module docs).
#[derive(Debug, Clone)]
pub struct Compact {
    /// Cells along x (ring included).
    pub nx: usize,
    /// Cells along y (ring included).
    pub ny: usize,
    /// The skew: nx rounded up to even.
    w: usize,
    /// Slots of each colour: colour 1's array starts here.
    half: usize,
    /// `Some(d)` on the finest level: diagonal d and coupling 1 with every active
    /// neighbour (x is 0 on the inactive ones), so only `inv` is stored.
    uniform: Option<Real>,
    /// Diagonal (empty on a uniform level).
    diag: Vec<Real>,
    /// 1 / diagonal on active cells, 0 elsewhere.
    inv: Vec<Real>,
    /// Couplings with the west, east, south and north neighbours (≥ 0; empty on a uniform
    /// level).
    west: Vec<Real>,
    east: Vec<Real>,
    south: Vec<Real>,
    north: Vec<Real>,
}

/// Levels with at most this many slots a colour relax a colour at a time over the whole
/// level (it is in cache anyway); larger ones row by row in a wavefront, as the finest.
const FLAT_SLOTS: usize = 8192;

/// The neighbours of a run of slots of one colour in the other colour's array.
struct Neighbours<'a> {
    west: &'a [Real],
    east: &'a [Real],
    south: &'a [Real],
    north: &'a [Real],
}

impl Compact {
    /// Vector length of this level (both colours).
    pub fn len(&self) -> usize {
        2 * self.half
    }

    /// The index of cell (i, j) in the whole vector: its colour's array, then its slot.
    #[inline(always)]
    fn slot(&self, i: usize, j: usize) -> usize {
        let skewed = j * (self.w + 1) + i;
        (skewed % 2) * self.half + skewed / 2
    }

    /// Vector length of an nx × ny level.
    pub fn len_for(nx: usize, ny: usize) -> usize {
        2 * Self::half_for(nx, ny)
    }

    fn half_for(nx: usize, ny: usize) -> usize {
        (ny * (nx.next_multiple_of(2) + 1)).div_ceil(2) + 2
    }

    /// The operator of a natural-order level, reordered.
    pub fn new(level: &Level) -> Self {
        let (nx, ny) = (level.nx, level.ny);
        let (w, half) = (nx.next_multiple_of(2), Self::half_for(nx, ny));
        let uniform = level.uniform().map(|(d, _)| d as Real);
        let coefficients = if uniform.is_some() { 0 } else { 2 * half };
        let mut out = Self {
            nx,
            ny,
            w,
            half,
            uniform,
            diag: vec![0.0; coefficients],
            inv: vec![0.0; 2 * half],
            west: vec![0.0; coefficients],
            east: vec![0.0; coefficients],
            south: vec![0.0; coefficients],
            north: vec![0.0; coefficients],
        };
        if let Some((_, inv)) = level.uniform() {
            // A solve builds one of these for its finest level: 1/diag is all it needs.
            let mut slots = std::mem::take(&mut out.inv);
            out.pack(inv, &mut slots);
            out.inv = slots;
            return out;
        }
        for j in 1..ny - 1 {
            for i in 1..nx - 1 {
                let (k, s) = (j * nx + i, out.slot(i, j));
                let d = level.diag(k);
                out.inv[s] = if d > 0.0 { (1.0 / d) as Real } else { 0.0 };
                out.diag[s] = d as Real;
                out.west[s] = level.west(k) as Real;
                out.east[s] = level.west(k + 1) as Real;
                out.south[s] = level.south(k) as Real;
                out.north[s] = level.south(k + nx) as Real;
            }
        }
        out
    }

    /// Writes a natural-order field of this level into its slots (the outer ring, 0, is
    /// left out: those slots stay 0).
    pub fn pack(&self, natural: &[Real], v: &mut [Real]) {
        pack_rows(self, natural, Shared::new(v), 1, self.ny - 1);
    }

    /// The first slot of row j in `colour`'s array (row j's slots run to the next row's).
    #[inline(always)]
    fn row_start(&self, colour: usize, j: usize) -> usize {
        (j * (self.w + 1) + 1 - colour) / 2
    }

    /// The slots of `colour`'s interior rows 1..ny − 1 (indices into its own array).
    #[inline(always)]
    fn interior_rows(&self, colour: usize) -> (usize, usize) {
        (
            self.row_start(colour, 1),
            self.row_start(colour, self.ny - 1),
        )
    }

    /// The slots m0..m1 of `colour` (indices into its own array) and their neighbours.
    #[inline(always)]
    fn neighbours<'a>(
        &self,
        other: &'a [Real],
        colour: usize,
        m0: usize,
        m1: usize,
    ) -> Neighbours<'a> {
        let (n, c, up) = (m1 - m0, colour, self.w / 2);
        let at = |start: usize| &other[start..start + n];
        Neighbours {
            west: at(m0 + c - 1),
            east: at(m0 + c),
            south: at(m0 + c - up - 1),
            north: at(m0 + c + up),
        }
    }

    /// `count` Gauss–Seidel sweeps from colour `first`, in one vector-width dispatch: row by
    /// row as one wavefront (the order of the finest level's sweeps), or on small levels a
    /// colour at a time over the whole level; the same values either way. `from_zero`: x is
    /// taken as 0 whatever it holds (its first colour is inv·b, and every cell of the other
    /// colour is written before it is read).
    pub fn sweeps(&self, b: &[Real], x: &mut [Real], first: usize, count: usize, from_zero: bool) {
        compact_sweeps(self, b, x, first, count, from_zero);
    }

    /// Gauss–Seidel on the slots m0..m1 of `colour`; `zero`: with the neighbours taken as 0.
    #[inline(always)]
    fn relax(&self, b: &[Real], x: &mut [Real], colour: usize, m0: usize, m1: usize, zero: bool) {
        let (lo, hi) = x.split_at_mut(self.half);
        let (cur, other) = if colour == 0 { (lo, &*hi) } else { (hi, &*lo) };
        let neighbours = (!zero).then(|| self.neighbours(other, colour, m0, m1));
        self.relax_run(b, &mut cur[m0..m1], neighbours, colour, m0);
    }

    /// Gauss–Seidel on `cur`, the slots m0.. of `colour`, from their `neighbours` (`None`:
    /// taken as 0).
    #[inline(always)]
    fn relax_run(
        &self,
        b: &[Real],
        cur: &mut [Real],
        neighbours: Option<Neighbours<'_>>,
        colour: usize,
        m0: usize,
    ) {
        let own = colour * self.half;
        let mine = own + m0..own + m0 + cur.len();
        let (rhs, inv) = (&b[mine.clone()], &self.inv[mine.clone()]);
        let Some(x) = neighbours else {
            for (c, (&r, &d)) in cur.iter_mut().zip(rhs.iter().zip(inv)) {
                *c = d * r;
            }
            return;
        };
        if self.uniform.is_some() {
            // The finest level's arithmetic: rhs + west + east + south + north.
            for s in 0..cur.len() {
                let sum = rhs[s] + x.west[s] + x.east[s] + x.south[s] + x.north[s];
                cur[s] = inv[s] * sum;
            }
            return;
        }
        let (cw, ce) = (&self.west[mine.clone()], &self.east[mine.clone()]);
        let (cs, cn) = (&self.south[mine.clone()], &self.north[mine]);
        for s in 0..cur.len() {
            let sum = rhs[s]
                + cw[s] * x.west[s]
                + ce[s] * x.east[s]
                + cs[s] * x.south[s]
                + cn[s] * x.north[s];
            cur[s] = inv[s] * sum;
        }
    }

    /// Red, black, black, red: a symmetric smoothing step.
    pub fn symmetric_sweep(&self, b: &[Real], x: &mut [Real]) {
        self.sweeps(b, x, 0, 1, false);
        self.sweeps(b, x, 1, 1, false);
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
        if level.half <= FLAT_SLOTS {
            for sweep in 0..count {
                for colour in [first, 1 - first] {
                    let (m0, m1) = level.interior_rows(colour);
                    let zero = from_zero && sweep == 0 && colour == first;
                    level.relax(b, x, colour, m0, m1, zero);
                }
            }
            return;
        }
        wavefront!(level.ny, first, count, |j, colour, sweep| {
            let zero = from_zero && sweep == 0 && colour == first;
            let (m0, m1) = (level.row_start(colour, j), level.row_start(colour, j + 1));
            level.relax(b, x, colour, m0, m1, zero)
        });
    }
}

impl Compact {
    /// `out` = (b − A·x) on the slots m0.. of `colour`.
    #[inline(always)]
    fn residual_run(&self, b: &[Real], x: &[Real], colour: usize, m0: usize, out: &mut [Real]) {
        let (half, m1) = (self.half, m0 + out.len());
        let (own, other) = if colour == 0 { (0, half) } else { (half, 0) };
        let nb = self.neighbours(&x[other..other + half], colour, m0, m1);
        let mine = own + m0..own + m1;
        let (xc, rhs) = (&x[mine.clone()], &b[mine.clone()]);
        if let Some(d) = self.uniform {
            let inv = &self.inv[mine];
            for s in 0..out.len() {
                let v = d * xc[s] - (nb.west[s] + nb.east[s] + nb.south[s] + nb.north[s]);
                out[s] = rhs[s] - if inv[s] > 0.0 { v } else { 0.0 };
            }
            return;
        }
        let dg = &self.diag[mine.clone()];
        let (cw, ce) = (&self.west[mine.clone()], &self.east[mine.clone()]);
        let (cs, cn) = (&self.south[mine.clone()], &self.north[mine]);
        for s in 0..out.len() {
            let ax = dg[s] * xc[s]
                - cw[s] * nb.west[s]
                - ce[s] * nb.east[s]
                - cs[s] * nb.south[s]
                - cn[s] * nb.north[s];
            out[s] = rhs[s] - ax;
        }
    }
}

impl Compact {
    /// The cells of row j with i ≡ p (mod 2), in order, as a slice of `v`: cells
    /// i = p, p + 2, p + 4, … take consecutive slots of one colour from [`Compact::slot`]`(p, j)`.
    #[inline(always)]
    fn run<'a>(&self, v: &'a [Real], j: usize, p: usize) -> &'a [Real] {
        let start = self.slot(p, j);
        &v[start..start + (self.nx - p).div_ceil(2)]
    }
}

/// Writes a natural-order row of `level` (nx cells) into its slots: the even and the odd
/// cells each to one run (a deinterleave of pairs, which vectorises).
#[inline(always)]
fn pack_row(level: &Compact, j: usize, natural: &[Real], v: Shared<'_, Real>) {
    let natural = &natural[..level.nx];
    // SAFETY: row j's slots, which only this call touches (the callers split by rows).
    let (e, o) = unsafe { level.row_runs(v, j) };
    for ((pair, e), o) in natural.chunks_exact(2).zip(e.iter_mut()).zip(o.iter_mut()) {
        *e = pair[0];
        *o = pair[1];
    }
    if natural.len() % 2 == 1 {
        e[natural.len() / 2] = natural[natural.len() - 1];
    }
}

/// Reads row j of `level` into natural order (nx cells): the two runs interleaved.
#[inline(always)]
fn unpack_row(level: &Compact, j: usize, v: &[Real], natural: &mut [Real]) {
    let natural = &mut natural[..level.nx];
    let (even, odd) = (level.slot(0, j), level.slot(1, j));
    let pairs = natural.len() / 2;
    let (e, o) = (&v[even..even + pairs], &v[odd..odd + pairs]);
    for ((pair, &e), &o) in natural.chunks_exact_mut(2).zip(e).zip(o) {
        pair[0] = e;
        pair[1] = o;
    }
    if natural.len() % 2 == 1 {
        let last = natural.len() - 1;
        natural[last] = v[even + pairs];
    }
}

impl Compact {
    /// Row j's slots of its even cells (i = 0, 2, …) and of its odd cells, to write.
    ///
    /// # Safety
    /// No other thread touches row j's slots of `v` while the slices live.
    #[inline(always)]
    unsafe fn row_runs<'a>(
        &self,
        v: Shared<'a, Real>,
        j: usize,
    ) -> (&'a mut [Real], &'a mut [Real]) {
        let (even, odd) = (self.slot(0, j), self.slot(1, j));
        // SAFETY: the two runs are disjoint (two colours); the caller owns the row.
        unsafe {
            (
                v.write(even..even + self.nx.div_ceil(2)),
                v.write(odd..odd + self.nx / 2),
            )
        }
    }
}

wide_kernel! {
    /// [`Compact::pack`] of rows j0..j1.
    fn pack_rows(level: &Compact, natural: &[Real], v: Shared<'_, Real>, j0: usize, j1: usize) {
        let nx = level.nx;
        for j in j0..j1 {
            pack_row(level, j, &natural[j * nx..(j + 1) * nx], v);
        }
    }
}

wide_kernel! {
    /// [`Compact::unpack`] of rows j0..j1.
    fn unpack_rows(level: &Compact, v: &[Real], natural: Shared<'_, Real>, j0: usize, j1: usize) {
        let nx = level.nx;
        for j in j0..j1 {
            // SAFETY: row j of `natural`, which only this call writes (split by rows).
            let row = unsafe { natural.write(j * nx..(j + 1) * nx) };
            unpack_row(level, j, v, row);
        }
    }
}

/// coarse row cj = the sums of the 2 × 2 fine cells 2ci − 1, 2ci of two fine rows (`lo` and
/// `up`: each row's cells 2ci − 1 and 2ci, ci = 1, 2, …), in the order of the
/// natural-order kernel (one cell of each pair on the fine ring on the far side of an odd
/// interior, whose residual is 0); then packed into `coarse_b`.
#[inline(always)]
fn restrict_row(
    lo: (&[Real], &[Real]),
    up: (&[Real], &[Real]),
    coarse: &Compact,
    cj: usize,
    row: &mut [Real],
    coarse_b: Shared<'_, Real>,
) {
    let out = &mut row[1..coarse.nx - 1];
    let n = out.len();
    let (la, le, ua, ue) = (&lo.0[..n], &lo.1[..n], &up.0[..n], &up.1[..n]);
    for s in 0..n {
        out[s] = ((la[s] + le[s]) + ua[s]) + ue[s];
    }
    pack_row(coarse, cj, row, coarse_b);
}

wide_kernel! {
    /// coarse_b = Pᵀ·res on the coarse rows cj0..cj1, from a compact level: the cells
    /// 2ci − 1 (odd) and 2ci (even) of a fine row are each one run of slots.
    fn restrict_rows(
        fine: &Compact,
        res: &[Real],
        coarse: &Compact,
        coarse_b: Shared<'_, Real>,
        cj0: usize,
        cj1: usize,
    ) {
        let mut row = vec![0.0; coarse.nx];
        for cj in cj0..cj1 {
            let pairs = |j: usize| (fine.run(res, j, 1), &fine.run(res, j, 0)[1..]);
            restrict_row(pairs(2 * cj - 1), pairs(2 * cj), coarse, cj, &mut row, coarse_b);
        }
    }
}

wide_kernel! {
    /// x += α·P·coarse_x on a compact level's active cells of rows j0..j1. The slots of
    /// colour c in row j hold the cells i = i0, i0 + 2, … (i0 = 0 or 1), and cell i takes
    /// coarse cell (i − 1)/2 + 1 of the coarse row in natural order: slot m0 + s takes cell
    /// s + i0 (at i = 0, the ring, inv is 0).
    fn prolong_rows(
        fine: &Compact,
        alpha: Real,
        coarse: &Compact,
        coarse_x: &[Real],
        x: Shared<'_, Real>,
        j0: usize,
        j1: usize,
    ) {
        let mut c = vec![0.0; coarse.nx.max(fine.w / 2 + 3)];
        for j in j0..j1 {
            let cj = (j - 1) / 2 + 1;
            if j % 2 == 1 || j == j0 {
                unpack_row(coarse, cj, coarse_x, &mut c[..coarse.nx]);
            }
            for colour in 0..2 {
                let (m0, m1) = (fine.row_start(colour, j), fine.row_start(colour, j + 1));
                let i0 = 2 * m0 + colour - j * (fine.w + 1);
                let own = colour * fine.half;
                let (inv, cv) = (&fine.inv[own + m0..own + m1], &c[i0..i0 + m1 - m0]);
                // SAFETY: row j's slots, which only this call writes (split by rows).
                let x = unsafe { x.write(own + m0..own + m1) };
                for s in 0..x.len() {
                    x[s] += if inv[s] > 0.0 { alpha * cv[s] } else { 0.0 };
                }
            }
        }
    }
}

/// Passes of a level split between the threads of a [`Duo`] when it has one and the level
/// is large (`Compact::splits`), else on this thread alone. Every pass writes a cell only in
/// its own part's rows and does each cell's arithmetic as the single-thread pass does, so the
/// cycle's result is the same bit for bit either way.
impl Compact {
    /// Whether this level's passes are worth splitting: levels relaxed row by row in a
    /// wavefront (the flat ones are in cache and take microseconds).
    fn splits<'d>(&self, duo: Option<&'d Duo>) -> Option<&'d Duo> {
        duo.filter(|_| self.half > FLAT_SLOTS && self.ny >= 8)
    }

    /// [`Compact::sweeps`], split: each part runs the wavefront over its rows away from the
    /// middle, and the two rows at the middle wait for each other (see `split_sweeps`).
    pub fn sweeps_on(
        &self,
        duo: Option<&Duo>,
        b: &[Real],
        x: &mut [Real],
        first: usize,
        count: usize,
        from_zero: bool,
    ) {
        let Some(duo) = self.splits(duo) else {
            return self.sweeps(b, x, first, count, from_zero);
        };
        let x = Shared::new(x);
        let progress = [AtomicUsize::new(0), AtomicUsize::new(0)];
        duo.both(&|part| split_sweeps(self, b, x, first, count, from_zero, part, &progress));
    }

    /// res = b − A·x on the interior rows.
    pub fn residual_on(&self, duo: Option<&Duo>, b: &[Real], x: &[Real], res: &mut [Real]) {
        let res = Shared::new(res);
        on_halves(self.splits(duo), self.ny, |_, j0, j1| {
            residual_rows(self, b, x, res, j0, j1)
        });
    }

    /// Writes a natural-order field of this level into its slots (the outer ring left out).
    pub fn pack_on(&self, duo: Option<&Duo>, natural: &[Real], v: &mut [Real]) {
        let v = Shared::new(v);
        on_halves(self.splits(duo), self.ny, |_, j0, j1| {
            pack_rows(self, natural, v, j0, j1)
        });
    }

    /// Reads this level's slots into a natural-order field (the outer ring is not written).
    pub fn unpack_on(&self, duo: Option<&Duo>, v: &[Real], natural: &mut [Real]) {
        let natural = Shared::new(natural);
        on_halves(self.splits(duo), self.ny, |_, j0, j1| {
            unpack_rows(self, v, natural, j0, j1)
        });
    }
}

/// coarse_b = Pᵀ·res (`fine`'s residual restricted to `coarse`), split by coarse rows when
/// `fine` splits.
pub fn restrict_on(
    duo: Option<&Duo>,
    fine: &Compact,
    res: &[Real],
    coarse: &Compact,
    coarse_b: &mut [Real],
) {
    let coarse_b = Shared::new(coarse_b);
    on_halves(fine.splits(duo), coarse.ny, |_, cj0, cj1| {
        restrict_rows(fine, res, coarse, coarse_b, cj0, cj1)
    });
}

/// x += α·P·coarse_x on `fine`, split by fine rows when it splits.
pub fn prolong_on(
    duo: Option<&Duo>,
    fine: &Compact,
    alpha: Real,
    coarse: &Compact,
    coarse_x: &[Real],
    x: &mut [Real],
) {
    let x = Shared::new(x);
    on_halves(fine.splits(duo), fine.ny, |_, j0, j1| {
        prolong_rows(fine, alpha, coarse, coarse_x, x, j0, j1)
    });
}

wide_kernel! {
    /// res = b − A·x on rows j0..j1: each colour's slots of those rows.
    fn residual_rows(
        level: &Compact,
        b: &[Real],
        x: &[Real],
        res: Shared<'_, Real>,
        j0: usize,
        j1: usize,
    ) {
        for colour in 0..2 {
            let (m0, m1) = (level.row_start(colour, j0), level.row_start(colour, j1));
            let own = colour * level.half;
            // SAFETY: the callers split by rows, and nobody reads `res` meanwhile.
            let out = unsafe { res.write(own + m0..own + m1) };
            level.residual_run(b, x, colour, m0, out);
        }
    }
}

wide_kernel! {
    /// Part `part` of [`Compact::sweeps_on`]: the 2·`count` half-sweeps of its rows as one
    /// wavefront running away from the middle (half-sweep h of the row i rows from the middle
    /// at front i + h, after half-sweep h − 1 of rows i − 1, i and i + 1, as in the whole
    /// level's wavefront, whose order within a colour does not change any value). The row at
    /// the middle (i = 0) reads the other part's middle row: before half-sweep h ≥ 1 it waits
    /// until the other part has done half-sweep h − 1 of that row, and it says when it has
    /// done its own. So neither overwrites a colour of its middle row before the other has
    /// read it, nor reads it before it is written.
    #[allow(clippy::too_many_arguments)]
    fn split_sweeps(
        level: &Compact,
        b: &[Real],
        x: Shared<'_, Real>,
        first: usize,
        count: usize,
        from_zero: bool,
        part: usize,
        progress: &[AtomicUsize; 2],
    ) {
        let (j0, j1) = half(level.ny, part);
        let (rows, halves) = (j1 - j0, 2 * count);
        let row = |i: usize| if part == 0 { j1 - 1 - i } else { j0 + i };
        let (mine, theirs) = (&progress[part], &progress[1 - part]);
        for front in 0..rows + halves - 1 {
            for h in 0..halves.min(front + 1) {
                let i = front - h;
                if i >= rows {
                    continue;
                }
                if i == 0 && h > 0 {
                    spin_until(|| theirs.load(Ordering::Acquire) >= h);
                }
                let colour = if h % 2 == 0 { first } else { 1 - first };
                // SAFETY: see the doc comment: this part alone writes its rows, and its middle
                // row's reads of the other part's are ordered by `progress`.
                unsafe { level.relax_shared(b, x, colour, row(i), from_zero && h == 0) };
                if i == 0 {
                    mine.store(h + 1, Ordering::Release);
                }
            }
        }
    }
}

impl Compact {
    /// [`Compact::relax`] of row j through a shared x.
    ///
    /// # Safety
    /// No other thread touches `colour`'s slots of row j, or writes the other colour's slots
    /// of rows j − 1, j and j + 1, while it runs (a cell's neighbours lie in those rows of
    /// the skewed order, the first and last slot's included).
    #[inline(always)]
    unsafe fn relax_shared(
        &self,
        b: &[Real],
        x: Shared<'_, Real>,
        colour: usize,
        j: usize,
        zero: bool,
    ) {
        let (m0, m1) = (self.row_start(colour, j), self.row_start(colour, j + 1));
        let (own, other) = (colour * self.half, (1 - colour) * self.half);
        // SAFETY: as the caller guarantees.
        let cur = unsafe { x.write(own + m0..own + m1) };
        let neighbours = (!zero).then(|| {
            let (n, c, up) = (m1 - m0, colour, self.w / 2);
            // SAFETY: as the caller guarantees: these runs of the other colour are the
            // neighbours of row j's slots, all in rows j − 1..=j + 1 (as `neighbours`).
            let at = |start: usize| unsafe { x.read(other + start..other + start + n) };
            Neighbours {
                west: at(m0 + c - 1),
                east: at(m0 + c),
                south: at(m0 + c - up - 1),
                north: at(m0 + c + up),
            }
        });
        self.relax_run(b, cur, neighbours, colour, m0);
    }
}
