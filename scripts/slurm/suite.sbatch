#!/bin/bash
# One shard of a coplan suite per array task; merge the shards afterwards:
#
#   sbatch --array=0-15 scripts/slurm/suite.sbatch problems/suite/default.toml results
#   coplan suite merge results/shard-*.jsonl --db results.sqlite --manifest problems/suite/default.toml
#   coplan suite report results.sqlite -o report
#
# Arguments: the manifest (default problems/suite/default.toml) and the results folder
# (default results). COPLAN names the executable (default: coplan on PATH). Shards are by run
# id, so any array size covers the suite exactly once; a task that is requeued or rerun
# resumes its own shard file.
#SBATCH --job-name=coplan-suite
#SBATCH --cpus-per-task=1
set -euo pipefail
manifest=${1:-problems/suite/default.toml}
out=${2:-results}
coplan=${COPLAN:-coplan}
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-(N-1)}"
mkdir -p "$out"
exec "$coplan" suite run "$manifest" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --resume \
  -o "$out/shard-$SLURM_ARRAY_TASK_ID.jsonl"
