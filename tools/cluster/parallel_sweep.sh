#!/usr/bin/env bash
# A sweep split into N shards run by GNU parallel, here or over ssh, then
# merged: byte-identical to the same sweep on one machine (tools/cluster/README.md).
#
# Usage: tools/cluster/parallel_sweep.sh -n N -o OUT [--sshloginfile FILE] [--vfsim PATH] -- SCENARIO [sweep options]
#   Shards go to OUT.shards/0 .. OUT.shards/N-1, the merged sweep to OUT.
#   With --sshloginfile the hosts must see the same paths (a shared file
#   system, as on a cluster) and have vfsim at PATH. Without it, the shards
#   run here, N at a time. A failed shard fails the whole; rerun this same
#   command with --resume among the sweep options to finish it.
#   A law plugin goes among the sweep options, --plugin PATH: every shard
#   loads it (on other hosts, at the same path). -h, --help: this text.
set -euo pipefail
n="" out="" logins="" vfsim="$(cd "$(dirname "$0")/../.." && pwd)/build/vfsim"
while (($#)); do
  case $1 in
    -n) n=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    --sshloginfile) logins=$2; shift 2 ;;
    --vfsim) vfsim=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    *) echo "parallel_sweep.sh: unknown option $1 (allowed: -n N -o OUT [--sshloginfile FILE] [--vfsim PATH] -- SCENARIO ...; --help)" >&2; exit 2 ;;
  esac
done
if [[ ! $n =~ ^[1-9][0-9]*$ || -z $out || $# -lt 1 ]]; then
  echo "usage: parallel_sweep.sh -n N -o OUT [--sshloginfile FILE] [--vfsim PATH] -- SCENARIO [sweep options]" >&2
  exit 2
fi
command -v parallel > /dev/null || { echo "parallel_sweep.sh: GNU parallel is missing (Debian: apt-get install parallel)" >&2; exit 2; }
where=(-j "$n")
[[ -n $logins ]] && where=(--sshloginfile "$logins" -j 1)  # one shard per host slot; each sweep uses its host's cores
mkdir -p "$out.shards"
# -q keeps every argument as one word, also through ssh; {} is the shard number.
# The shards' own tables go to OUT.shards/tables.txt; the merged one is printed.
parallel --will-cite --halt now,fail=1 "${where[@]}" -q \
  "$vfsim" sweep "$@" --shard "{}/$n" -o "$out.shards/{}" ::: $(seq 0 $((n - 1))) > "$out.shards/tables.txt"
shards=()
for ((k = 0; k < n; ++k)); do shards+=("$out.shards/$k"); done
# Resuming: the merged folder of the interrupted attempt is replaced (only if vfsim wrote it).
merge_opts=()
for a in "$@"; do [[ $a == --resume ]] && merge_opts=(--force); done
exec "$vfsim" merge "${shards[@]}" -o "$out" "${merge_opts[@]}"
