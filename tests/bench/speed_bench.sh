#!/bin/bash
# The figures of README's "Benchmarks" table that time whole commands, each a
# ratio against a baseline timed in the same run, pairs interleaved so that a
# busy moment of the machine falls on both sides; medians of N pairs.
#
#   tests/bench/speed_bench.sh [BUILD_DIR] [N]
#
# 1. `vfsim run` of the translational none row, the whole process, ticks.csv
#    written, against `mujoco-testspeed` stepping the same model the same
#    number of steps on one thread (MuJoCo's own cost); and with
#    record.ticks=false.
# 2. `vfsim render --video` of the same run, 1280x720 at 30 fps, default look
#    and --shadows: the real-time factor (26 s simulated / wall time).
# 3. `vfsim reproduce -j 2`, with and without figures: wall and CPU seconds
#    (one run each: they take a minute).
# Prints; asserts nothing (a benchmark, not a test).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
n=${2:-5}
vfsim="$build/vfsim"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
command -v mujoco-testspeed >/dev/null || { echo "needs mujoco-testspeed (libmujoco-samples)" >&2; exit 2; }

# Wall seconds of one command, its output discarded.
wall() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  calc "$t1 - $t0"
}
calc() { awk "BEGIN {print $1}"; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

scenario="$here/scenarios/paper/translational.yaml"
"$vfsim" run "$scenario" --name none -o "$scratch/probe" --force >/dev/null
steps=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["steps"])' "$scratch/probe/summary.json")
sim_s=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["sim_time_s"])' "$scratch/probe/summary.json")

echo "1. vfsim run translational/none ($steps steps) against mujoco-testspeed $steps steps, median of $n interleaved pairs"
ratios_t=() ratios_n=()
for _ in $(seq "$n"); do
  base=$(wall mujoco-testspeed "$here/models/pa10.xml" "$steps" 1)
  with=$(wall "$vfsim" run "$scenario" --name none -o "$scratch/run" --force)
  base2=$(wall mujoco-testspeed "$here/models/pa10.xml" "$steps" 1)
  without=$(wall "$vfsim" run "$scenario" --name none -o "$scratch/run" --force --set record.ticks=false)
  ratios_t+=("$(calc "$with / $base")")
  ratios_n+=("$(calc "$without / $base2")")
done
printf '   ticks.csv written:   %.2fx (pairs: %s)\n' "$(printf '%s\n' "${ratios_t[@]}" | median)" \
  "$(printf '%.2f ' "${ratios_t[@]}")"
printf '   record.ticks=false:  %.2fx (pairs: %s)\n' "$(printf '%s\n' "${ratios_n[@]}" | median)" \
  "$(printf '%.2f ' "${ratios_n[@]}")"

echo "2. vfsim render --video, 1280x720 at 30 fps, the same run (${sim_s%.*} s simulated): real-time factor"
for look in "" "--shadows"; do
  w=$(wall "$vfsim" render "$scenario" --name none --camera translational --video "$scratch/v.mp4" $look)
  printf '   %-10s %.2fx (%.1f s)\n' "${look:-default}" "$(calc "$sim_s / $w")" "$w"
done

echo "3. vfsim reproduce -j 2 (one run each)"
for flags in "--no-figures" ""; do
  /usr/bin/time -f "%e %U %S" -o "$scratch/time" "$vfsim" reproduce -j 2 -o "$scratch/r" $flags >/dev/null 2>&1
  read -r e u s <"$scratch/time"
  printf '   %-14s %.1f s wall, %.1f s CPU\n' "${flags:-with figures}" "$e" "$(calc "$u + $s")"
done
