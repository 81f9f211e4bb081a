#!/bin/bash
# The figures of README's "Benchmarks" table that time whole commands, each a
# ratio against a baseline timed in the same run, pairs interleaved so that a
# busy moment of the machine falls on both sides; medians of N pairs.
#
#   tests/bench/speed_bench.sh [BUILD_DIR] [N]
#
# 1. `vfsim run` of the translational none row, the whole process, ticks.csv
#    written, against `mujoco-testspeed` stepping the same model the same
#    number of steps on one thread (MuJoCo's own cost); with
#    record.format=npy; with record.ticks=false; and reading the ticks back
#    in Python, CSV against .npy.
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
ratios_t=() ratios_n=() ratios_b=()
for _ in $(seq "$n"); do
  base=$(wall mujoco-testspeed "$here/models/pa10.xml" "$steps" 1)
  with=$(wall "$vfsim" run "$scenario" --name none -o "$scratch/run" --force)
  base2=$(wall mujoco-testspeed "$here/models/pa10.xml" "$steps" 1)
  without=$(wall "$vfsim" run "$scenario" --name none -o "$scratch/run" --force --set record.ticks=false)
  base3=$(wall mujoco-testspeed "$here/models/pa10.xml" "$steps" 1)
  binary=$(wall "$vfsim" run "$scenario" --name none -o "$scratch/run" --force --set record.format=npy)
  ratios_t+=("$(calc "$with / $base")")
  ratios_n+=("$(calc "$without / $base2")")
  ratios_b+=("$(calc "$binary / $base3")")
done
printf '   ticks.csv written:   %.2fx (pairs: %s)\n' "$(printf '%s\n' "${ratios_t[@]}" | median)" \
  "$(printf '%.2f ' "${ratios_t[@]}")"
printf '   record.format=npy:   %.2fx (pairs: %s)\n' "$(printf '%s\n' "${ratios_b[@]}" | median)" \
  "$(printf '%.2f ' "${ratios_b[@]}")"
printf '   record.ticks=false:  %.2fx (pairs: %s)\n' "$(printf '%s\n' "${ratios_n[@]}" | median)" \
  "$(printf '%.2f ' "${ratios_n[@]}")"

echo "   reading that run's ticks in Python (vfsim.read_ticks; best of 5):"
"$vfsim" run "$scenario" --name none -o "$scratch/csv" --force >/dev/null
"$vfsim" run "$scenario" --name none -o "$scratch/npy" --force --set record.format=npy >/dev/null
PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}" /usr/bin/python3 - "$scratch" <<'PY'
import os, sys, time
import vfsim
d = sys.argv[1]
best = {}
for fmt in ("csv", "npy"):
    best[fmt] = min((lambda t0: (vfsim.read_ticks(os.path.join(d, fmt)), time.perf_counter() - t0)[1])(time.perf_counter())
                    for _ in range(5))
size = {f: os.path.getsize(os.path.join(d, f, "ticks." + f)) for f in ("csv", "npy")}
print(f"   ticks.csv {1e3 * best['csv']:.1f} ms ({size['csv'] / 1e6:.1f} MB), ticks.npy {1e3 * best['npy']:.1f} ms "
      f"({size['npy'] / 1e6:.1f} MB): {best['csv'] / best['npy']:.0f}x")
PY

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
