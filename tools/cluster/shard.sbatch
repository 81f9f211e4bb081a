#!/usr/bin/env bash
# One shard of a sweep, a task of the array slurm_sweep.sh submits:
# shard.sbatch VFSIM OUT SCENARIO [sweep options]
set -euo pipefail
vfsim=$1 out=$2
shift 2
exec "$vfsim" sweep "$@" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" -o "$out.shards/$SLURM_ARRAY_TASK_ID"
