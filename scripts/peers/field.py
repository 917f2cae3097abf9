#!/usr/bin/env python3
"""coplan's steady field solve against scipy and pyamg on the same discrete problem, one run.

For each grid size N (the paper scenario at 25 000/N m cells, one target), coplan plans the
field (`coplan field --export --timings`: the steady solve's wall time, hierarchy build
included) and writes the exact problem it solved: every cell's fixed flag, the held values, and
gamma. This script builds the same matrix — (4 + gamma)·u_k − Σ_free neighbours u_m = Σ_held
neighbours u_m on every free cell — and solves it with

- scipy.sparse.linalg.spsolve (SuperLU, direct; skipped above --direct-max cells), and
- pyamg's Ruge–Stüben hierarchy as a CG preconditioner to a relative residual of 1e-8
  (setup and solve timed together, as coplan's time includes its hierarchy),

checks that both agree with coplan's field (max |u_peer − u_coplan| / max |u|), and prints the
times side by side with the ratio. Run from the repository root:

    python3 scripts/peers/field.py                 # 250, 500, 1000
    python3 scripts/peers/field.py --sizes 250,1000,2000

It creates its own virtual environment (target/peers/venv: numpy, scipy, pyamg, from PyPI)
on first use and builds coplan (`cargo build --release`) if needed. Exit 1 when a solution
disagrees by more than --agree (default 1e-6).
"""
import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import time

import peer_env

ROOT = pathlib.Path(__file__).resolve().parents[2]
COPLAN = ROOT / "target" / "release" / "coplan"
AREA_M = 25_000.0  # the paper scenario's square


def scenario_text(cells: int) -> str:
    """The paper scenario at `cells` cells per side, steady field only."""
    text = (ROOT / "problems" / "paper.toml").read_text()
    text = re.sub(r"(?m)^grid_cell_m = .*$", f"grid_cell_m = {AREA_M / cells!r}", text)
    # Steady field only: no snapshots, no sink-at-start fields, a grid-sized work budget.
    field = "\n[planner.field]\nsnapshot_steps = []\nsink_directions = 0\n"
    if "[planner.field]" in text:
        raise SystemExit("problems/paper.toml has a [planner.field] table: update this script")
    return text + field


def coplan_solve(cells: int, out: pathlib.Path):
    scenario = out / f"paper-{cells}.toml"
    scenario.write_text(scenario_text(cells))
    export = out / f"field-{cells}.json"
    run = subprocess.run(
        [str(COPLAN), "field", str(scenario), "--export", str(export), "--timings",
         "-o", str(out / f"field-{cells}.svg")],
        capture_output=True, text=True, check=False)
    found = re.search(r"steady solve\s+([\d.]+) ms\s+\(CG iterations \[(\d+)", run.stdout)
    if not found:
        raise SystemExit(f"coplan field failed at {cells}²:\n{run.stdout}\n{run.stderr}")
    return float(found.group(1)), int(found.group(2)), json.loads(export.read_text())


def problem(field):
    """The matrix, right-hand side and free-cell index of coplan's exported problem."""
    import numpy as np
    import scipy.sparse as sp

    nx, ny, gamma = field["nx"], field["ny"], field["gamma"]
    u = np.asarray(field["u"], dtype=float).reshape(ny, nx)
    free = np.asarray(field["fixed"], dtype=np.uint8).reshape(ny, nx) == 0
    index = -np.ones((ny, nx), dtype=np.int64)
    index[free] = np.arange(free.sum())
    rows, cols, vals = [index[free]], [index[free]], [np.full(free.sum(), 4.0 + gamma)]
    b = np.zeros(free.sum())
    held = np.where(free, 0.0, u)
    for dj, di in [(0, 1), (0, -1), (1, 0), (-1, 0)]:
        nbr_free = np.zeros_like(free)
        nbr_held = np.zeros((ny, nx))
        nbr_index = -np.ones((ny, nx), dtype=np.int64)
        src = (slice(max(dj, 0), ny + min(dj, 0)), slice(max(di, 0), nx + min(di, 0)))
        dst = (slice(max(-dj, 0), ny + min(-dj, 0)), slice(max(-di, 0), nx + min(-di, 0)))
        nbr_free[dst] = free[src]
        nbr_held[dst] = held[src]
        nbr_index[dst] = index[src]
        couple = free & nbr_free
        rows.append(index[couple])
        cols.append(nbr_index[couple])
        vals.append(-np.ones(couple.sum()))
        b += nbr_held[free]
    n = int(free.sum())
    a = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n, n))
    return a, b, u[free]


def main() -> int:
    peer_env.ensure("venv", ["numpy", "scipy", "pyamg"], __file__)
    import numpy as np
    import pyamg
    import scipy
    import scipy.sparse.linalg as spla

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", default="250,500,1000")
    parser.add_argument("--out", default=str(ROOT / "target" / "peers" / "field"))
    parser.add_argument("--direct-max", type=int, default=1_100_000)
    parser.add_argument("--agree", type=float, default=1e-6)
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if not COPLAN.exists():
        subprocess.run(["cargo", "build", "--release"], cwd=ROOT, check=True)
    print(f"numpy {np.__version__}, scipy {scipy.__version__}, pyamg {pyamg.__version__}; "
          f"load average {os.getloadavg()[0]:.2f}")
    print(f"{'grid':>6} {'coplan ms':>10} {'CG it':>6} {'pyamg ms':>10} {'pyamg it':>9} "
          f"{'spsolve ms':>11} {'pyamg/coplan':>13} {'max diff':>9}")
    bad = 0
    for cells in [int(s) for s in args.sizes.split(",")]:
        coplan_ms, coplan_it, field = coplan_solve(cells, out)
        a, b, ours = problem(field)
        scale = max(np.abs(ours).max(), 1e-300)
        residuals = []
        t0 = time.perf_counter()
        ml = pyamg.ruge_stuben_solver(a)
        amg = ml.solve(b, tol=1e-8, accel="cg", residuals=residuals)
        pyamg_ms = (time.perf_counter() - t0) * 1e3
        diff = np.abs(amg - ours).max() / scale
        direct_ms = float("nan")
        if a.shape[0] <= args.direct_max:
            t0 = time.perf_counter()
            exact = spla.spsolve(a.tocsc(), b)
            direct_ms = (time.perf_counter() - t0) * 1e3
            diff = max(diff, np.abs(exact - ours).max() / scale)
        bad += diff > args.agree
        print(f"{cells:>5}² {coplan_ms:>10.1f} {coplan_it:>6} {pyamg_ms:>10.1f} "
              f"{len(residuals) - 1:>9} {direct_ms:>11.1f} {pyamg_ms / coplan_ms:>13.2f} "
              f"{diff:>9.1e}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
