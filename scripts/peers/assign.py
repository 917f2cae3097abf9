#!/usr/bin/env python3
"""coplan's assignment solver against HiGHS (highspy, from PyPI) on the same models.

Two checks, each exit 1 on any disagreement (1e-6 relative) or an optimum not proven:

- live: for generated scenarios (`coplan generate`, families mixed, teams, cluttered in turn)
  and every objective, coplan solves its own model (`coplan assign --method both`, which
  reports its wall time) and writes it as MPS; HiGHS solves the MPS. Prints both times, the
  shifted geometric means (shift 10 ms) and their ratio, and writes the table as CSV.
- kept: HiGHS solves every MPS file of the kept instance set (instances/assign/) and must
  prove the optimum recorded in its optima.csv (which `cargo test` holds coplan's solver to).

Run from the repository root:

    cargo build --release
    python3 scripts/peers/assign.py                      # 60 seeds × 3 objectives, and the kept set
    python3 scripts/peers/assign.py --seeds 12 --coplan target/debug/coplan   # what CI runs

It creates its own virtual environment (target/peers/highs: highspy 1.16.0, the HiGHS of the
`highs` cargo feature) on first use. HiGHS runs on one thread with zero relative and absolute
gap. Without --coplan it uses target/release/coplan, building it if needed.
"""
import argparse
import csv
import math
import pathlib
import re
import subprocess
import sys
import time

import peer_env

ROOT = pathlib.Path(__file__).resolve().parents[2]
FAMILIES = ["mixed", "teams", "cluttered"]
OBJECTIVES = ["weighted", "minmax-length", "minmax-arrival"]
SHIFT_MS = 10.0
AGREE = 1e-6


def agree(a: float, b: float) -> bool:
    return abs(a - b) <= AGREE * max(1.0, abs(b))


def coplan(exe: pathlib.Path, scenario: pathlib.Path, objective: str, mps: pathlib.Path):
    """coplan's status, optimum and wall time (ms) on `scenario`; None without a model."""
    out = subprocess.run(
        [str(exe), "assign", str(scenario), "--method", "both", "--objective", objective,
         "--export-mps", str(mps)],
        capture_output=True, text=True, check=False)
    status = re.search(r"^assignment .*\): (\w+)$", out.stdout, re.M)
    numbers = re.search(r"^objective (\S+) .* wall (\S+) ms", out.stdout, re.M)
    if not status or not numbers:
        return None
    return status.group(1), float(numbers.group(1)), float(numbers.group(2))


def highs(mps: pathlib.Path):
    """HiGHS's status, optimum and solve time (ms) on an MPS file."""
    import highspy

    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("threads", 1)
    # Proven optima on both sides (HiGHS stops at a 1e-4 relative gap by default).
    h.setOptionValue("mip_rel_gap", 0.0)
    h.setOptionValue("mip_abs_gap", 0.0)
    if h.readModel(str(mps)) != highspy.HighsStatus.kOk:
        return "unreadable", math.nan, 0.0
    t0 = time.perf_counter()
    h.run()
    ms = (time.perf_counter() - t0) * 1e3
    status = h.modelStatusToString(h.getModelStatus()).lower()
    return status, h.getInfo().objective_function_value, ms


def shifted_geomean(times):
    return math.exp(sum(math.log(t + SHIFT_MS) for t in times) / len(times)) - SHIFT_MS


def live(exe: pathlib.Path, seeds: int, out: pathlib.Path) -> int:
    """The live check over `seeds` generated scenarios; returns the number of bad models."""
    out.mkdir(parents=True, exist_ok=True)
    rows, bad = [], []
    for seed in range(seeds):
        family = FAMILIES[seed % len(FAMILIES)]
        scenario = out / f"{family}-{seed}.toml"
        subprocess.run([str(exe), "generate", family, str(seed), "-o", str(scenario)],
                       capture_output=True, check=True)
        for objective in OBJECTIVES:
            name = f"{family}-{seed}-{objective}"
            mps = out / f"{name}.mps"
            ours = coplan(exe, scenario, objective, mps)
            if ours is None or ours[0] == "infeasible":
                continue  # no candidate or no assignment: nothing to compare
            theirs = highs(mps)
            rows.append([name, ours[0], ours[1], ours[2], theirs[0], theirs[1], theirs[2]])
            if ours[0] != "optimal" or theirs[0] != "optimal" or not agree(ours[1], theirs[1]):
                bad.append(rows[-1])
    with open(out / "assign-vs-highs.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["instance", "coplan_status", "coplan_objective", "coplan_ms",
                    "highs_status", "highs_objective", "highs_ms"])
        w.writerows(rows)
    print(f"live: {len(rows)} models of {seeds} generated scenarios, {len(bad)} disagree")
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
    if not rows:
        print("live: no model to compare")
        return 1
    return len(bad)


def kept(folder: pathlib.Path) -> int:
    """HiGHS on every kept MPS file against optima.csv; returns the number of bad models."""
    with open(folder / "optima.csv", newline="") as f:
        optima = {row["instance"]: float(row["optimum"]) for row in csv.DictReader(f)}
    files = sorted(folder.glob("*.mps"))
    bad = 0
    for mps in files:
        expected = optima.get(mps.stem)
        status, objective, _ = highs(mps)
        if expected is None or status != "optimal" or not agree(objective, expected):
            print(f"kept: {mps.name}: HiGHS {status} {objective}, optima.csv {expected}")
            bad += 1
    if len(files) != len(optima):
        print(f"kept: {len(files)} MPS files against {len(optima)} rows of optima.csv")
        bad += 1
    print(f"kept: {len(files)} models of {folder}, {bad} disagree")
    return bad


def main() -> int:
    peer_env.ensure("highs", ["highspy==1.16.0"], __file__)
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--coplan", type=pathlib.Path, help="the coplan executable")
    parser.add_argument("--seeds", type=int, default=60)
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "target" / "peers" / "assign")
    parser.add_argument("--kept", type=pathlib.Path, default=ROOT / "instances" / "assign")
    args = parser.parse_args()
    exe = args.coplan or ROOT / "target" / "release" / "coplan"
    if args.coplan is None and not exe.exists():
        subprocess.run(["cargo", "build", "--release"], cwd=ROOT, check=True)
    bad = live(exe, args.seeds, args.out) + kept(args.kept)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
