//! The diffusion grid: cell-centred, row-major (index j·nx + i; the centre of cell (i, j) is
//! origin + ((i + ½)·h, (j + ½)·h)). A cell is either free or fixed at a value.

use crate::geom::{KeepOut, Point};
use std::collections::BTreeMap;

/// Cells, which of them are fixed, and the fixed values. Nearly every fixed cell holds 0 (the
/// border and the keep-out); the few that do not (the goal, a sink) are kept by index, so a
/// grid costs one byte per cell and its copies (one per sink field) stay cheap.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Grid {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Cell side, m.
    pub cell_m: f64,
    /// Lower-left corner of cell (0, 0), m.
    pub origin: Point,
    /// `true` where the value is held (goal, keep-out, border).
    #[serde(with = "super::packed::mask")]
    pub fixed: Vec<bool>,
    /// The held cells whose value is not 0, by index.
    nonzero: BTreeMap<usize, f64>,
}

impl Grid {
    /// An all-free grid covering `nx × ny` cells of side `cell_m` from `origin`, with the outer
    /// ring of cells fixed at 0 (the absorbing border).
    pub fn with_border(nx: usize, ny: usize, cell_m: f64, origin: Point) -> Self {
        let mut g = Self {
            nx,
            ny,
            cell_m,
            origin,
            fixed: vec![false; nx * ny],
            nonzero: BTreeMap::new(),
        };
        for j in 0..ny {
            for i in 0..nx {
                if i == 0 || j == 0 || i + 1 == nx || j + 1 == ny {
                    g.set(i, j, 0.0);
                }
            }
        }
        g
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// `true` for a grid without cells.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Row-major index of cell (i, j).
    pub fn index(&self, i: usize, j: usize) -> usize {
        j * self.nx + i
    }

    /// Fixes cell (i, j) at `v`.
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.index(i, j);
        self.fixed[k] = true;
        if v == 0.0 {
            self.nonzero.remove(&k);
        } else {
            self.nonzero.insert(k, v);
        }
    }

    /// Frees cell k.
    pub fn free_cell(&mut self, k: usize) {
        self.fixed[k] = false;
        self.nonzero.remove(&k);
    }

    /// The held value of cell k; 0 on a free cell.
    pub fn value(&self, k: usize) -> f64 {
        self.nonzero.get(&k).copied().unwrap_or(0.0)
    }

    /// The held cells whose value is not 0, with their values, by increasing index.
    pub fn nonzero_held(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.nonzero.iter().map(|(&k, &v)| (k, v))
    }

    /// The cells sharing a side with cell k (two to four of them).
    pub fn neighbours(&self, k: usize) -> impl Iterator<Item = usize> {
        let (nx, ny) = (self.nx, self.ny);
        let (i, j) = (k % nx, k / nx);
        [
            (i > 0).then(|| k - 1),
            (i + 1 < nx).then(|| k + 1),
            (j > 0).then(|| k - nx),
            (j + 1 < ny).then(|| k + nx),
        ]
        .into_iter()
        .flatten()
    }

    /// Centre of cell (i, j), m.
    pub fn center(&self, i: usize, j: usize) -> Point {
        self.origin
            + Point::new(
                (i as f64 + 0.5) * self.cell_m,
                (j as f64 + 0.5) * self.cell_m,
            )
    }

    /// The cell containing `p`, if it is on the grid.
    pub fn cell_of(&self, p: Point) -> Option<(usize, usize)> {
        let gx = ((p.x - self.origin.x) / self.cell_m).floor();
        let gy = ((p.y - self.origin.y) / self.cell_m).floor();
        let inside = gx >= 0.0 && gy >= 0.0 && gx < self.nx as f64 && gy < self.ny as f64;
        inside.then_some((gx as usize, gy as usize))
    }

    /// Fixes at 0 every cell whose centre lies inside `keep_out` inflated by √2·h.
    ///
    /// The margin makes the bilinear interpolant of any field on this grid exactly 0 at every
    /// point inside a keep-out region (all four surrounding centres are within √2·h of it), so
    /// a streamline that ascends from a positive value can never enter one.
    pub fn fix_keep_out(&mut self, keep_out: &KeepOut) {
        let margin = std::f64::consts::SQRT_2 * self.cell_m;
        for c in keep_out.circles() {
            let r = c.radius + margin;
            self.fix_where(c.center, r, |p| p.distance(c.center) < r);
        }
        // Discs come grown by the keep-out's clearance; polygons get it here.
        let margin = margin + keep_out.margin_m();
        for o in keep_out.polygons() {
            let (lo, hi) = bounds(o.vertices());
            let centre = (lo + hi) * 0.5;
            let reach = lo.distance(hi) * 0.5 + margin;
            self.fix_where(centre, reach, |p| {
                o.contains(p) || o.boundary_distance(p) < margin
            });
        }
    }

    /// Fixes at 0 the cells within `reach` of `centre` whose centre satisfies `inside`.
    fn fix_where(&mut self, centre: Point, reach: f64, inside: impl Fn(Point) -> bool) {
        let h = self.cell_m;
        let span = |c: f64, o: f64, n: usize| {
            let lo = ((c - reach - o) / h).floor().max(0.0) as usize;
            let hi = (((c + reach - o) / h).ceil().max(0.0) as usize).min(n);
            lo..hi
        };
        for j in span(centre.y, self.origin.y, self.ny) {
            for i in span(centre.x, self.origin.x, self.nx) {
                if inside(self.center(i, j)) {
                    self.set(i, j, 0.0);
                }
            }
        }
    }
}

fn bounds(pts: &[Point]) -> (Point, Point) {
    let lo = pts
        .iter()
        .fold(Point::new(f64::INFINITY, f64::INFINITY), |a, p| {
            Point::new(a.x.min(p.x), a.y.min(p.y))
        });
    let hi = pts
        .iter()
        .fold(Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY), |a, p| {
            Point::new(a.x.max(p.x), a.y.max(p.y))
        });
    (lo, hi)
}
