#!/bin/bash
# Regenerates docs/suite-report/ from the default suite (problems/suite/default.toml):
# every run on this machine (2 at a time), merged into a database, reported.
#
#   bash scripts/suite_report.sh            # about 1–2 minutes on 2 cores
#
# The results and the database stay in target/suite/ for further queries.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --locked
coplan=target/release/coplan
work=target/suite
mkdir -p "$work"
rm -f "$work/default.jsonl" "$work/default.sqlite"
time "$coplan" suite run problems/suite/default.toml -j 2 -o "$work/default.jsonl"
"$coplan" suite merge "$work/default.jsonl" --db "$work/default.sqlite" --manifest problems/suite/default.toml
"$coplan" suite report "$work/default.sqlite" -o docs/suite-report
