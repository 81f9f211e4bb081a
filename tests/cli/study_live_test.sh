#!/usr/bin/env bash
# A study of real participants, headless: Xvfb for the window, the stream
# device for the hand, a scripted sender for the person. One participant,
# two conditions, one trial each: the study is stopped (SIGINT) once the first
# trial has finished (the test waits for its summary, not for a time), keeps
# it, and the same command resumes with the second alone.
# Usage: study_live_test.sh BUILD/vfsim SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
if [[ -n "${ASAN_OPTIONS:-}" ]]; then export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"; fi
py=/usr/bin/python3
src=$(realpath "$src")

exec 5> >(cat > "$work/display")
Xvfb -displayfd 5 -screen 0 1280x720x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
sock="$work/stream.sock"
# The person: a push along the line, sent every 5 ms to whichever session listens.
$py - "$sock" > /dev/null 2>&1 <<'PY' &
import socket, sys, time
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
seq = 0
while True:
    seq += 1
    try:
        s.sendto(b"vfsim/1 wrench %d 0 6 0 0 0 0" % seq, sys.argv[1])
    except OSError:
        pass
    time.sleep(0.005)
PY
sender=$!
trap 'kill $xvfb $sender 2> /dev/null; [[ -n "${KEEP:-}" ]] || rm -rf "$work"' EXIT
for _ in $(seq 1 400); do [[ -s "$work/display" ]] && break; sleep 0.05; done
export DISPLAY=":$(head -1 "$work/display")"
check "Xvfb is up on $DISPLAY" test "$DISPLAY" != ":"

cat > "$work/people.yaml" <<YAML
kind: study
tasks:
  - {name: stroke, scenario: $src/scenarios/paper/translational.yaml, variant: none, set: {duration_s: 1.5}}
conditions:
  - {name: soft, set: {control.c_V: 0.015}}
  - {name: hard, set: {control.c_V: 0}}
trials: 1
order: fixed
metrics: [metrics.err_pos_mm.mean]
participants: {ids: [P01]}
YAML
out="$work/out"
"$vfsim" study run "$work/people.yaml" -o "$out" --device stream --stream "unix:$sock" --size 640x360 \
  > "$work/first.out" 2> "$work/first.err" &
study=$!
for _ in $(seq 1 1200); do [[ -s "$out/P01/soft/stroke_1/summary.json" ]] && break; sleep 0.05; done
check "the first trial finished" test -s "$out/P01/soft/stroke_1/summary.json"
kill -INT $study
wait $study
check "stopped: exit 3" test $? -eq 3
check "the order was printed before the trial" grep -q "trial 1 of 2: participant P01 (order: soft, hard)" "$work/first.out"
check "the first trial kept, with its input" test -s "$out/P01/soft/stroke_1/input.csv"
check "the second not there (in progress when stopped, or not begun)" test ! -e "$out/P01/hard/stroke_1/summary.json"
"$vfsim" study run "$work/people.yaml" -o "$out" --device stream --stream "unix:$sock" --size 640x360 \
  > "$work/second.out" 2> "$work/second.err"
check "resumed: exit 0" test $? -eq 0
check "  ... the second trial alone run" grep -q "2 trials, 1 run, 1 kept from before, 0 faulted" "$work/second.out"
check "  ... the first trial not run again" bash -c '! grep -q "trial 1 of 2" "$1"' _ "$work/second.out"
check "trials.csv: both trials, completed" test "$(grep -c ',completed,' "$out/trials.csv")" -eq 2
moved=$($py -c "
import csv; r = list(csv.DictReader(open('$out/P01/hard/stroke_1/ticks.csv'))); y = [float(x['p_tcp_y']) for x in r]
print('%.1f' % ((max(y) - min(y)) * 1e3))")
check "the person's push moved the tool ($moved mm along the line)" $py -c "import sys; sys.exit(not $moved > 5)"
echo "$passes passed, $fails failed"
exit $((fails > 0))
