#!/usr/bin/env bash
# A time-boxed AFL pass over the scenario loader and the whole check -> plan path
# (fuzz/src/bin/scenario.rs). Usage: bash scripts/fuzz.sh [SECONDS]   (default 600)
# Installs cargo-afl (stable Rust) when missing. Findings land in target/afl/default/crashes
# and .../hangs; the script fails when there is any, and prints how to keep it as a
# regression test (copy it to fuzz/regressions/, which tests/it/fuzzed.rs replays).
# AFL_OPT_LEVEL (cargo-afl's, default 3) sets the harness's optimisation: CI builds at 1, two
# minutes less (4.0 against 6.0 minutes on 2 cores) for ~60 % of the executions a second.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
if ! command -v cargo-afl >/dev/null 2>&1; then
  cargo install cargo-afl --locked --version 0.18.2
fi
(cd fuzz && cargo afl build --release --locked)
out=target/afl
rm -rf "$out"
mkdir -p target
AFL_NO_UI=1 AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 \
  cargo afl fuzz -i fuzz/corpus/scenario -o "$out" -V "$seconds" -t 10000 \
  fuzz/target/release/scenario > target/afl.log 2>&1 || { tail -n 30 target/afl.log; exit 1; }
grep -E "execs_done|execs_per_sec|corpus_count|saved_crashes|saved_hangs" "$out/default/fuzzer_stats" || true
found=$(find "$out/default/crashes" "$out/default/hangs" -type f -name 'id:*' 2>/dev/null || true)
if [ -n "$found" ]; then
  echo "AFL found inputs that crash or hang coplan:"
  echo "$found"
  echo "keep each as a regression test: cp FILE fuzz/regressions/<defect-name>.toml"
  exit 1
fi
echo "fuzz: no crash and no hang in ${seconds} s"
