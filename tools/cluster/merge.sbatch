#!/usr/bin/env bash
# The merge of slurm_sweep.sh's shards, run once every shard succeeded:
# merge.sbatch VFSIM OUT N [--force]
set -euo pipefail
vfsim=$1 out=$2 n=$3
shards=()
for ((k = 0; k < n; ++k)); do shards+=("$out.shards/$k"); done
exec "$vfsim" merge "${shards[@]}" -o "$out" "${@:4}"
