#!/usr/bin/env python3
"""Which multigrid coarse space suits coplan's steady field: iterations and work, one run.

On the exact problem `coplan field --export` writes (the paper scenario at 25 000/N m cells,
as `field.py` makes it), PCG is run with several multigrid preconditioners built here in
scipy, each counted in the two criteria that matter to coplan:

- normwise: ||r|| <= 1e-8 ||b|| (pyamg's criterion in `field.py`), and
- componentwise: max_k |r_k| / ((|A| |u|)_k + |b_k|) <= 1e-8 in one CG run (coplan's
  criterion, which the streamlines need far from the goal; coplan meets it by rounds).

The preconditioners:

- `aggregation W(2,2)`: coplan's own cycle re-created (2 x 2 piecewise-constant aggregation,
  Galerkin coarse operators, red-black Gauss-Seidel, two sweeps before and after, two
  cycles per coarse level, coarse correction scaled by 1.7);
- `aggregation W(1,1)`: the same with one sweep before and after;
- `aggregation V(2,2)`: the same with one cycle per level;
- `bilinear V(1,1)` / `V(2,2)`: geometric coarsening with bilinear interpolation (held cells
  interpolate nothing), Galerkin 9-point coarse operators, red-black sweeps on the finest
  level and four-colour sweeps on the 9-point ones;
- `pyamg RS`: pyamg's Ruge-Stueben hierarchy (symmetric Gauss-Seidel, V(1,1)).

`work` is the nonzeros each cycle touches (sweeps, residuals, transfers, every level and
visit), in units of the finest operator's nonzeros, plus 2 for CG's own product and
updates: a model of the work of an iteration, not of its bytes (coplan fuses a level's
sweeps into one pass over memory, its finest level reads one array besides the vectors,
and the cycle runs in f32). Iterations x work is the comparison.

    python3 scripts/peers/coarse_spaces.py --sizes 250,1000

Uses `field.py`'s virtual environment and exports (it runs `field.py`'s coplan step when
an export is missing). Prints a table; exits 0.
"""
import argparse
import json
import pathlib
import sys

import peer_env

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOL = 1e-8


def main() -> int:
    peer_env.ensure("venv", ["numpy", "scipy", "pyamg"], __file__)
    import numpy as np
    import pyamg
    import scipy.sparse as sp

    import field as field_peer

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", default="250,1000")
    parser.add_argument("--out", default=str(ROOT / "target" / "peers" / "field"))
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    def lattice_index(mask):
        index = -np.ones(mask.shape, np.int64)
        index[mask] = np.arange(mask.sum())
        return index

    def bilinear(mask):
        """P from coarse points (fine (2I, 2J)) to the active fine cells; the coarse mask."""
        ny, nx = mask.shape
        cny, cnx = (ny + 1) // 2, (nx + 1) // 2
        fine = lattice_index(mask)
        jj, ii = np.nonzero(mask)
        rows, cols, vals = [], [], []
        for oj in (0, 1):
            for oi in (0, 1):
                ci = np.where(ii % 2 == 0, ii // 2, ii // 2 + oi)
                cj = np.where(jj % 2 == 0, jj // 2, jj // 2 + oj)
                wi = np.where(ii % 2 == 0, 1.0 - oi, 0.5)
                wj = np.where(jj % 2 == 0, 1.0 - oj, 0.5)
                ok = (wi * wj > 0) & (ci < cnx) & (cj < cny)
                rows.append(fine[jj[ok], ii[ok]])
                cols.append(cj[ok] * cnx + ci[ok])
                vals.append((wi * wj)[ok])
        return restrict_columns(np.concatenate(rows), np.concatenate(cols),
                                np.concatenate(vals), mask.sum(), cny, cnx)

    def aggregation(mask):
        """Piecewise-constant P of 2 x 2 aggregates of interior cells (coplan's)."""
        ny, nx = mask.shape
        cny, cnx = (ny - 1) // 2 + 2, (nx - 1) // 2 + 2
        fine = lattice_index(mask)
        jj, ii = np.nonzero(mask)
        cols = ((jj - 1) // 2 + 1) * cnx + (ii - 1) // 2 + 1
        return restrict_columns(fine[jj, ii], cols, np.ones(len(ii)), mask.sum(), cny, cnx)

    def restrict_columns(rows, cols, vals, n, cny, cnx):
        p = sp.csr_matrix((vals, (rows, cols)), shape=(n, cny * cnx))
        keep = np.asarray(abs(p).sum(axis=0)).ravel() > 0
        return p[:, np.nonzero(keep)[0]].tocsr(), keep.reshape(cny, cnx)

    def colour_blocks(a, mask, colours):
        jj, ii = np.nonzero(mask)
        colour = (ii + jj) % 2 if colours == 2 else (ii % 2) + 2 * (jj % 2)
        diag = a.diagonal()
        blocks = []
        for c in range(colours):
            idx = np.nonzero(colour == c)[0]
            blocks.append((idx, a[idx].tocsr(), diag[idx]))
        return blocks

    class Hierarchy:
        """Levels (A, P, colour blocks) down to at most `coarsest` unknowns."""

        def __init__(self, a, mask, interp, nine_point, coarsest=64):
            self.levels = []
            while True:
                colours = 4 if (nine_point and self.levels) else 2
                blocks = colour_blocks(a, mask, colours)
                if a.shape[0] <= coarsest:
                    self.levels.append((a, None, blocks))
                    break
                p, mask = interp(mask)
                self.levels.append((a, p, blocks))
                a = (p.T @ a @ p).tocsr()
            self.fine_nnz = self.levels[0][0].nnz
            self.work = 0.0

        def sweep(self, l, x, b, order):
            for c in order:
                idx, rows, diag = self.levels[l][2][c]
                x[idx] += (b[idx] - rows @ x) / diag
            self.work += self.levels[l][0].nnz / self.fine_nnz

        def cycle(self, l, b, sweeps, cycles, scale):
            a, p, blocks = self.levels[l]
            x = np.zeros_like(b)
            order = range(len(blocks))
            if p is None:
                return np.linalg.solve(a.toarray(), b)
            for _ in range(sweeps):
                self.sweep(l, x, b, order)
            r = b - a @ x
            rc = p.T @ r
            e = self.cycle(l + 1, rc, sweeps, cycles, scale)
            for _ in range(cycles - 1):
                ac = self.levels[l + 1][0]
                e += self.cycle(l + 1, rc - ac @ e, sweeps, cycles, scale)
                self.work += ac.nnz / self.fine_nnz
            x += scale * (p @ e)
            self.work += (a.nnz + 2 * p.nnz) / self.fine_nnz
            for _ in range(sweeps):
                self.sweep(l, x, b, reversed(order))
            return x

    def pcg(a, b, precondition, componentwise):
        abs_a = abs(a)
        x = np.zeros_like(b)
        r = b.copy()
        z = precondition(r)
        p = z.copy()
        rz = r @ z
        norm_b = np.linalg.norm(b)
        for it in range(1, 400):
            q = a @ p
            alpha = rz / (p @ q)
            x += alpha * p
            r -= alpha * q
            if componentwise:
                exact = b - a @ x
                denominator = abs_a @ abs(x) + abs(b)
                ratio = np.where(denominator > 0, abs(exact) / np.where(denominator > 0, denominator, 1), 0)
                if ratio.max() <= TOL:
                    return it
            elif np.linalg.norm(r) <= TOL * norm_b:
                return it
            z = precondition(r)
            rz, rz_old = r @ z, rz
            p = z + (rz / rz_old) * p
        return 400

    print(f"{'grid':>6} {'preconditioner':<22} {'work/it':>8} {'normwise it':>12} "
          f"{'componentwise it':>17} {'work x it (cw)':>15}")
    for cells in [int(s) for s in args.sizes.split(",")]:
        export = out / f"field-{cells}.json"
        if not export.exists():
            field_peer.coplan_solve(cells, out)
        field = json.loads(export.read_text())
        a, b, _ = field_peer.problem(field)
        mask = np.asarray(field["fixed"], np.uint8).reshape(field["ny"], field["nx"]) == 0
        rs = pyamg.ruge_stuben_solver(a)
        # Symmetric Gauss-Seidel before and after (four sweeps), the residual, both transfers.
        rs_work = sum(5 * lv.A.nnz + 2 * (lv.P.nnz if hasattr(lv, "P") else 0)
                      for lv in rs.levels[:-1]) / a.nnz + 2
        cases = [
            ("aggregation W(2,2)", Hierarchy(a, mask, aggregation, False), 2, 2, 1.7),
            ("aggregation W(1,1)", Hierarchy(a, mask, aggregation, False), 1, 2, 1.7),
            ("aggregation V(2,2)", Hierarchy(a, mask, aggregation, False), 2, 1, 1.7),
            ("bilinear V(1,1)", Hierarchy(a, mask, bilinear, True), 1, 1, 1.0),
            ("bilinear V(2,2)", Hierarchy(a, mask, bilinear, True), 2, 1, 1.0),
        ]
        for name, h, sweeps, cycles, scale in cases:
            h.work = 0.0
            h.cycle(0, b.copy(), sweeps, cycles, scale)
            work = h.work + 2
            its = [pcg(a, b, lambda r: h.cycle(0, r, sweeps, cycles, scale), cw)
                   for cw in (False, True)]
            print(f"{cells:>5}² {name:<22} {work:>8.1f} {its[0]:>12} {its[1]:>17} "
                  f"{work * its[1]:>15.0f}")
        m = rs.aspreconditioner(cycle="V")
        its = [pcg(a, b, m.matvec, cw) for cw in (False, True)]
        print(f"{cells:>5}² {'pyamg RS V(1,1)':<22} {rs_work:>8.1f} {its[0]:>12} {its[1]:>17} "
              f"{rs_work * its[1]:>15.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
