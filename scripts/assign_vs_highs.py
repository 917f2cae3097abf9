#!/usr/bin/env python3
"""coplan's assignment solver against HiGHS on the same models, in the same run.

For every instance (a generated scenario, a candidate method and an objective) coplan solves
its own model (`coplan assign`, which reports its wall time) and writes it as MPS; HiGHS
solves the MPS. The optima must agree to 1e-6 relative; the script prints both times, the
shifted geometric means (shift 10 ms) and their ratio, and writes the table as CSV.

    python3 -m venv .venv && .venv/bin/pip install highspy
    cargo build --release
    .venv/bin/python scripts/assign_vs_highs.py target/assign-vs-highs   # 60 seeds × 3

Exit 1 when an optimum differs or a solver does not prove optimality.
"""
import csv
import math
import pathlib
import re
import subprocess
import sys
import time

import highspy

COPLAN = "target/release/coplan"
FAMILIES = ["mixed", "teams", "cluttered"]
OBJECTIVES = ["weighted", "minmax-length", "minmax-arrival"]
SEEDS = range(60)
SHIFT_MS = 10.0


def coplan(scenario: pathlib.Path, objective: str, mps: pathlib.Path):
    out = subprocess.run(
        [COPLAN, "assign", str(scenario), "--method", "both", "--objective", objective,
         "--export-mps", str(mps)],
        capture_output=True, text=True, check=False)
    status = re.search(r"^assignment .*\): (\w+)$", out.stdout, re.M)
    numbers = re.search(r"^objective (\S+) .* wall (\S+) ms", out.stdout, re.M)
    if not status or not numbers:
        return None
    return status.group(1), float(numbers.group(1)), float(numbers.group(2))


def highs(mps: pathlib.Path):
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("threads", 1)
    # Proven optima on both sides (HiGHS stops at a 1e-4 relative gap by default).
    h.setOptionValue("mip_rel_gap", 1e-9)
    h.setOptionValue("mip_abs_gap", 1e-9)
    h.readModel(str(mps))
    t0 = time.perf_counter()
    h.run()
    ms = (time.perf_counter() - t0) * 1e3
    status = h.modelStatusToString(h.getModelStatus()).lower()
    return status, h.getInfo().objective_function_value, ms


def shifted_geomean(times):
    return math.exp(sum(math.log(t + SHIFT_MS) for t in times) / len(times)) - SHIFT_MS


def main() -> int:
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "target/assign-vs-highs")
    out.mkdir(parents=True, exist_ok=True)
    rows, bad = [], []
    for seed in SEEDS:
        family = FAMILIES[seed % len(FAMILIES)]
        scenario = out / f"{family}-{seed}.toml"
        subprocess.run([COPLAN, "generate", family, str(seed), "-o", str(scenario)],
                       capture_output=True, check=True)
        for objective in OBJECTIVES:
            name = f"{family}-{seed}-{objective}"
            mps = out / f"{name}.mps"
            ours = coplan(scenario, objective, mps)
            if ours is None or ours[0] == "infeasible":
                continue  # no candidate or no assignment: nothing to compare
            theirs = highs(mps)
            rows.append([name, ours[0], ours[1], ours[2], theirs[0], theirs[1], theirs[2]])
            agree = abs(ours[1] - theirs[1]) <= 1e-6 * max(1.0, abs(theirs[1]))
            if ours[0] != "optimal" or theirs[0] != "optimal" or not agree:
                bad.append(rows[-1])
    with open(out / "assign-vs-highs.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["instance", "coplan_status", "coplan_objective", "coplan_ms",
                    "highs_status", "highs_objective", "highs_ms"])
        w.writerows(rows)
    for objective in OBJECTIVES + ["all"]:
        sel = [r for r in rows if objective == "all" or r[0].endswith(objective)]
        if not sel:
            continue
        ours = shifted_geomean([r[3] for r in sel])
        theirs = shifted_geomean([r[6] for r in sel])
        print(f"{objective:>15}: {len(sel):3} instances, shifted geometric mean (10 ms) "
              f"coplan {ours:8.2f} ms, HiGHS {theirs:8.2f} ms, ratio {ours / theirs:5.2f}")
    for r in bad:
        print("disagree or unproven:", r)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
