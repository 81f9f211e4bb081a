#!/usr/bin/env bash
# vfsim live's real time on this machine, under Xvfb at 1280x720 (llvmpipe):
# a stream session of SECONDS s (default 20) pushed by examples/live_stream's
# sender, and the figures the session prints (real-time factor, 200 Hz
# deadlines missed, frames per second). A benchmark: it prints, it asserts
# nothing. Usage: tests/bench/live_bench.sh BUILD/vfsim [SECONDS]
set -eu
vfsim=$1
seconds=${2:-20}
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
exec 5> >(cat > "$work/display")
Xvfb -displayfd 5 -screen 0 1280x720x24 -nolisten tcp > /dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2> /dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 400); do [[ -s "$work/display" ]] && break; sleep 0.05; done
export DISPLAY=":$(head -1 "$work/display")"
"$vfsim" live "$src/scenarios/paper/translational.yaml" --name autonomous --device stream \
  --stream "unix:$work/s.sock" --duration "$seconds" --size 1280x720 > "$work/out" 2>&1 &
live=$!
/usr/bin/python3 "$src/examples/live_stream/sender.py" --address "unix:$work/s.sock" --seconds "$((seconds - 2))" > /dev/null
wait $live
cat "$work/out"
