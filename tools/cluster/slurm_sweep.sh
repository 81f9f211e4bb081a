#!/usr/bin/env bash
# A sweep as a Slurm job array of N shards and a merge job that runs once
# they all succeeded (tools/cluster/README.md).
#
# Usage: tools/cluster/slurm_sweep.sh -n N -o OUT [--vfsim PATH] [--sbatch "OPTIONS"] -- SCENARIO [sweep options]
#   Shards go to OUT.shards/K (their logs beside them), the merged sweep to
#   OUT. --sbatch adds options to both submissions (partition, time,
#   --cpus-per-task: each shard runs on the cores Slurm gives it). Prints the
#   two job ids. A shard that failed: resubmit with --resume among the sweep
#   options; completed points are kept.
#   A law plugin goes among the sweep options, --plugin PATH: every shard
#   loads it (on other hosts, at the same path). -h, --help: this text.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
n="" out="" extra="" vfsim="$(cd "$here/../.." && pwd)/build/vfsim"
while (($#)); do
  case $1 in
    -n) n=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    --vfsim) vfsim=$2; shift 2 ;;
    --sbatch) extra=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    *) echo "slurm_sweep.sh: unknown option $1 (allowed: -n N -o OUT [--vfsim PATH] [--sbatch OPTIONS] -- SCENARIO ...; --help)" >&2; exit 2 ;;
  esac
done
if [[ ! $n =~ ^[1-9][0-9]*$ || -z $out || $# -lt 1 ]]; then
  echo "usage: slurm_sweep.sh -n N -o OUT [--vfsim PATH] [--sbatch OPTIONS] -- SCENARIO [sweep options]" >&2
  exit 2
fi
out="$(realpath -m "$out")"
mkdir -p "$out.shards"
# shellcheck disable=SC2086  # $extra is a list of sbatch options
array=$(sbatch --parsable $extra --job-name=vfsim-sweep --array="0-$((n - 1))" \
  --output="$out.shards/slurm-%a.log" "$here/shard.sbatch" "$vfsim" "$out" "$@")
array=${array%%;*}  # "id;cluster" on a federation
# Resuming: the merge replaces the merged folder of the interrupted attempt.
force=""
for a in "$@"; do [[ $a == --resume ]] && force=--force; done
# shellcheck disable=SC2086
merge=$(sbatch --parsable $extra --job-name=vfsim-merge --dependency="afterok:$array" \
  --output="$out.shards/slurm-merge.log" "$here/merge.sbatch" "$vfsim" "$out" "$n" $force)
echo "shards: job $array (array 0-$((n - 1))), merge: job ${merge%%;*} -> $out"
