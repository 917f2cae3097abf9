#!/usr/bin/env bash
# The whole CLI (`coplan plan`, default limits, full grids) on COUNT mutated scenarios, each
# under a 60 s and 4 GB limit: every run must exit 0 (planned), 1 (rejected, with a message)
# or 2 (not planned, with the reason); a panic (101), a timeout (124) or an abort by the
# memory limit is a failure, listed with its file so it can be kept in fuzz/regressions/.
# Usage: bash scripts/mutant_campaign.sh [COUNT] [SEED] [JOBS]   (default 10000 1 2)
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-10000}
seed=${2:-1}
jobs=${3:-2}
cargo build --release --locked --quiet
dir=target/mutants
rm -rf "$dir"
python3 scripts/mutants.py "$dir/in" "$count" "$seed"
mkdir -p "$dir/out"
run_one() {
  f=$1
  name=$(basename "$f" .toml)
  set +e
  prlimit --as=4294967296 timeout 60 target/release/coplan plan "$f" -o "$dir/out/$name" \
    >/dev/null 2>"$dir/out/$name.err"
  rc=$?
  set -e
  if [ "$rc" = 1 ] && [ ! -s "$dir/out/$name.err" ]; then rc=silent; fi
  echo "$rc $f"
  rm -rf "$dir/out/$name"
}
export -f run_one
export dir
find "$dir/in" -name '*.toml' | sort | xargs -P "$jobs" -I{} bash -c 'run_one {}' > "$dir/codes.txt"
echo "exit codes over $count mutants (0 planned, 1 rejected, 2 not planned):"
cut -d' ' -f1 "$dir/codes.txt" | sort | uniq -c
bad=$(grep -vE '^(0|1|2) ' "$dir/codes.txt" || true)
if [ -n "$bad" ]; then
  echo "failures (panic 101, timeout 124, killed/aborted, or a rejection without a message):"
  echo "$bad"
  exit 1
fi
echo "mutants: no panic, no hang, no abort"
