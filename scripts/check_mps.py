#!/usr/bin/env python3
"""Solve an MPS file written by `coplan assign --export-mps` with HiGHS, an independent
MILP solver, and print its optimum, to compare with coplan's.

    pip install highspy
    cargo run --release -- assign problems/two_targets.toml --method both --export-mps two.mps
    python3 scripts/check_mps.py two.mps            # prints: HiGHS optimal objective -10.882153
    python3 scripts/check_mps.py two.mps -10.882153 # exits 1 unless within 1e-6 relative
"""
import sys

import highspy


def main() -> int:
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    if h.readModel(sys.argv[1]) != highspy.HighsStatus.kOk:
        print(f"HiGHS could not read {sys.argv[1]}")
        return 1
    h.run()
    status = h.modelStatusToString(h.getModelStatus())
    objective = h.getInfo().objective_function_value
    print(f"HiGHS {status.lower()} objective {objective:.6f}")
    if len(sys.argv) > 2:
        expected = float(sys.argv[2])
        if abs(objective - expected) > 1e-6 * max(1.0, abs(expected)):
            print(f"differs from coplan's {expected:.6f}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
