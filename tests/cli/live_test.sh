#!/usr/bin/env bash
# `vfsim live` under a virtual X server (Xvfb, Mesa's llvmpipe), as a user
# meets it: no display is exit 2 naming DISPLAY and Xvfb; a stream client
# drives a recorded session whose replay repeats ticks.csv byte for byte, with
# bad datagrams dropped and counted and the process on GLX alone (OSMesa never
# loaded); a mouse drag on the handle, driven by xdotool, moves the TCP along
# a line fixture and not across it. Also writes the README's screenshot.
# Usage: live_test.sh BUILD/vfsim SOURCE_DIR [SCREENSHOT.png]
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
shot=${3:-$work/live.png}
# Under the sanitizer pass: memory errors still abort, but not leaks. The X
# server's GL driver (dlopened by libGLX, closed again before the leak check)
# and SDL's D-Bus keep allocations LeakSanitizer cannot even name (frames of
# an unloaded module), none of them vfsim's; the stream's and the gamepad's
# code is leak-checked by vfsim_live_tests.
if [[ -n "${ASAN_OPTIONS:-}" ]]; then export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"; fi
py=/usr/bin/python3
scenario="$src/scenarios/paper/translational.yaml"

# No display: a clear message, exit 2, nothing else needed.
env -u DISPLAY "$vfsim" live "$scenario" --name autonomous > "$work/nodisplay.out" 2>&1
check "no DISPLAY: exit 2" test $? -eq 2
check "no DISPLAY: the message names DISPLAY and Xvfb" grep -q "DISPLAY is not set.*Xvfb" "$work/nodisplay.out"
DISPLAY=:4077 "$vfsim" live "$scenario" --name autonomous > "$work/noserver.out" 2>&1
check "a DISPLAY with no server: exit 2, named" test $? -eq 2
check "  ... the message says the X server or Xvfb is not running" grep -q "is the X server, or Xvfb, running" "$work/noserver.out"

# A virtual X server of our own; -displayfd says which display it took
# once it listens (waited for, not slept on).
exec 5> >(cat > "$work/display")
Xvfb -displayfd 5 -screen 0 1280x720x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2> /dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 400); do [[ -s "$work/display" ]] && break; sleep 0.05; done
export DISPLAY=":$(head -1 "$work/display")"
check "Xvfb is up on $DISPLAY" test "$DISPLAY" != ":"

# A device that is not there: named, exit 2, no window left open.
"$vfsim" live "$scenario" --name autonomous --device gamepad > "$work/nopad.out" 2>&1
check "--device gamepad with none plugged in: exit 2" test $? -eq 2
check "  ... the message says no game controller was found" grep -q "no game controller found" "$work/nopad.out"

# A stream client drives a recorded session.
sock="$work/stream.sock"
"$vfsim" live "$scenario" --name autonomous --device stream --stream "unix:$sock" --record "$work/live" \
  --duration 4 --screenshot "$shot" > "$work/live.out" 2> "$work/live.err" &
live=$!
# Three bad datagrams first (malformed, out of range, oversized), then the sender.
$py - "$sock" <<'PY'
import socket, sys, time, os
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
for _ in range(600):  # until vfsim listens
    if os.path.exists(sys.argv[1]):
        break
    time.sleep(0.05)
for m in [b"vfsim/1 wrench 1 nan 0 0 0 0 0", b"vfsim/1 wrench 1 0 0 500 0 0 0", b"x" * 4000]:
    s.sendto(m, sys.argv[1])
PY
$py "$src/examples/live_stream/sender.py" --address "unix:$sock" --seconds 2 --force 6 --across 0.5 > "$work/sender.out"
check "the sender got vfsim's state back" grep -q "^vfsim/1 state " "$work/sender.out"
maps=$(cat /proc/$live/maps 2> /dev/null)
check "the live process draws with GLX (libGLX loaded)" grep -q "libGLX" <<< "$maps"
check "  ... and never loads OSMesa (one GL backend per process)" bash -c '! grep -q libOSMesa <<< "$1"' _ "$maps"
wait $live
check "the stream session exits 0" test $? -eq 0
check "it reports the real-time factor, missed deadlines and frames/s" \
  grep -Eq "real time [0-9.]+ x, [0-9]+ of 800 ticks missed their deadline, [0-9.]+ frames/s" "$work/live.out"
check "the bad datagrams were dropped and counted" \
  grep -q "dropped 1 oversized, 1 malformed, 1 out of range, 0 stale" "$work/live.out"
for f in scenario.yaml ticks.csv summary.json input.csv; do check "--record wrote $f" test -s "$work/live/$f"; done
check "input.csv says its version and units" grep -q "^step,t_s,fx_N,fy_N,fz_N,tx_Nm,ty_Nm,tz_Nm,mode$" "$work/live/input.csv"
"$vfsim" run "$work/live/scenario.yaml" --set hand.replay.file=input.csv -o "$work/replay" > /dev/null
check "the replay runs" test $? -eq 0
check "the replay's ticks.csv is the live session's, byte for byte" cmp -s "$work/live/ticks.csv" "$work/replay/ticks.csv"
moved() {  # along y (mm) and the largest distance across it (mm) of a ticks.csv
  $py - "$1" <<'PY'
import csv, sys
r = list(csv.DictReader(open(sys.argv[1])))
y = [float(x["p_tcp_y"]) for x in r]
x0, z0 = float(r[0]["p_tcp_x"]), float(r[0]["p_tcp_z"])
across = max(((float(x["p_tcp_x"]) - x0) ** 2 + (float(x["p_tcp_z"]) - z0) ** 2) ** 0.5 for x in r)
print("%.3f %.3f" % ((max(y) - min(y)) * 1e3, across * 1e3))
PY
}
read -r along across <<< "$(moved "$work/live/ticks.csv")"
check "pushed half across: the TCP moved along the line ($along mm > 10)" $py -c "import sys; sys.exit(not $along > 10)"
check "  ... and not across it ($across mm < 0.5)" $py -c "import sys; sys.exit(not $across < 0.5)"
check "the screenshot is a 1280x720 PNG" test "$(ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 "$shot")" = "png,1280,720"

# The SpaceMouse: a stand-in for spacenavd on a socket of our own
# ($SPNAV_SOCKET), speaking its protocol v0 (libspnav falls back to it when
# the daemon does not answer its protocol request): 8 int32 a report, motion
# 0, x y z rx ry rz, period. The puck pushed left (x -200 of 350: base -y,
# 5.7 N) for 1.5 s, then let go.
if [[ ! -e /var/run/spnav.sock ]]; then  # no real daemon here to find instead
  SPNAV_SOCKET="$work/none.sock" "$vfsim" live "$scenario" --name autonomous --device spacemouse > "$work/nospnav.out" 2>&1
  check "--device spacemouse without spacenavd: exit 2" test $? -eq 2
  check "  ... the message says spacenavd is not running" grep -q "spacenavd is not running" "$work/nospnav.out"
fi
$py - "$work/spnav.sock" > "$work/spnav.out" 2>&1 <<'PY' &
import socket, struct, sys, time
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.bind(sys.argv[1]); s.listen(1)
c, _ = s.accept()
c.recv(4)                 # the protocol request: left unanswered, so v0
c.settimeout(2); c.recv(4)  # v0: the sensitivity, a float
for i in range(250):      # 100 reports a second
    x = -200 if 50 <= i < 200 else 0
    c.sendall(struct.pack("8i", 0, x, 0, 0, 0, 0, 0, 10))
    time.sleep(0.01)
print("sent")
time.sleep(5)
PY
fake=$!
for _ in $(seq 1 400); do [[ -S "$work/spnav.sock" ]] && break; sleep 0.05; done
SPNAV_SOCKET="$work/spnav.sock" "$vfsim" live "$scenario" --name autonomous --device spacemouse --record "$work/spnav" \
  --duration 4 > "$work/spnav_live.out" 2>&1
check "the SpaceMouse session exits 0" test $? -eq 0
kill $fake 2> /dev/null
read -r along across <<< "$(moved "$work/spnav/ticks.csv")"
check "the puck moved the TCP along the line ($along mm > 5)" $py -c "import sys; sys.exit(not $along > 5)"
check "  ... and not across it ($across mm < 0.5)" $py -c "import sys; sys.exit(not $across < 0.5)"
check "  ... pushing along base -y: the recorded input's fy is -200/350 x 10 N" \
  $py -c "import csv,sys; r=list(csv.DictReader(l for l in open('$work/spnav/input.csv') if not l.startswith('#'))); sys.exit(not any(abs(float(x['fy_N'])+2000/350) < 1e-9 for x in r))"

# R stops the recording (the take is complete, the session goes on
# unrecorded from the start) and R again records a new take in DIR-2. The
# keys are pressed once the run is under way, seen through the stream's
# replies (their run time), not after a sleep.
until_run_time() {  # blocks until a run's time, as vfsim answers, passes $2 s (from below it)
  $py - "$1" "$2" <<'PY'
import socket, sys, time
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM); s.bind(""); s.settimeout(0.05)
# A new client goes on counting where the last left off: vfsim drops an older count.
seq, below, start = time.time_ns() // 1000, False, time.monotonic()
while time.monotonic() - start < 60:
    seq += 1
    try:
        s.sendto(b"vfsim/1 wrench %d 0 0 0 0 0 0" % seq, sys.argv[1])
        t = float(s.recv(1024).split()[3])
    except (OSError, socket.timeout):
        continue
    below = below or t < float(sys.argv[2])
    if below and t > float(sys.argv[2]):
        sys.exit(0)
sys.exit(1)
PY
}
"$vfsim" live "$scenario" --name autonomous --device stream --stream "unix:$work/takes.sock" --record "$work/take" \
  --duration 2 > "$work/takes.out" 2>&1 &
live=$!
win=$(xdotool search --sync --onlyvisible --name "vfsim live" | head -1)
until_run_time "$work/takes.sock" 0.5 && xdotool key --window "$win" r
until_run_time "$work/takes.sock" 0.5 && xdotool key --window "$win" r
wait $live
check "the takes session exits 0" test $? -eq 0
check "R, R: two takes, DIR and DIR-2" grep -q "recorded 2 takes: $work/take, $work/take-2" "$work/takes.out"
dur() { $py -c "import json,sys; print(json.load(open(sys.argv[1]))['duration_s'])" "$1"; }
check "  ... the first stopped early ($(dur "$work/take/summary.json") s < 2)" \
  $py -c "import sys; sys.exit(not 0.5 < $(dur "$work/take/summary.json") < 2)"
check "  ... the second ran its 2 s" $py -c "import sys; sys.exit(not abs($(dur "$work/take-2/summary.json") - 2) < 1e-9)"
for t in take take-2; do
  "$vfsim" run "$work/$t/scenario.yaml" --set hand.replay.file=input.csv -o "$work/$t-replay" > /dev/null
  check "  ... $t replays byte for byte" cmp -s "$work/$t/ticks.csv" "$work/$t-replay/ticks.csv"
done

# The mouse: Ctrl + drag on the handle, by xdotool.
"$vfsim" live "$scenario" --name autonomous --record "$work/mouse" --duration 5 > "$work/mouse.out" 2>&1 &
live=$!
win=$(xdotool search --sync --onlyvisible --name "vfsim live" | head -1)
check "the window opened" test -n "$win"
xdotool mousemove --window "$win" 640 360 keydown ctrl mousedown 1
for _ in $(seq 1 30); do xdotool mousemove_relative -- 6 -3; sleep 0.03; done
xdotool mouseup 1 keyup ctrl
wait $live
check "the mouse session exits 0" test $? -eq 0
read -r along across <<< "$(moved "$work/mouse/ticks.csv")"
# Key 1 (the law's mode: none), pressed in the window while it runs: the ticks
# after it run without compensation, and the replay switches where it did.
"$vfsim" live "$scenario" --name autonomous --record "$work/keys" --duration 3 > "$work/keys.out" 2>&1 &
live=$!
win=$(xdotool search --sync --onlyvisible --name "vfsim live" | head -1)
xdotool key --window "$win" 1
wait $live
check "the keys session exits 0" test $? -eq 0
check "key 1 switched the law to none (ticks.csv's mode)" grep -q ",none," "$work/keys/ticks.csv"
check "  ... after it ran autonomous" grep -q ",autonomous," "$work/keys/ticks.csv"
check "  ... and input.csv recorded the switch" grep -q ",none$" "$work/keys/input.csv"
"$vfsim" run "$work/keys/scenario.yaml" --set hand.replay.file=input.csv -o "$work/keys_replay" > /dev/null
check "  ... whose replay switches at the same step: ticks.csv byte for byte" cmp -s "$work/keys/ticks.csv" "$work/keys_replay/ticks.csv"
check "the drag moved the TCP along the line ($along mm > 2)" $py -c "import sys; sys.exit(not $along > 2)"
# Across: the autonomous compensation's error while a hand drags fast (the
# drag is diagonal on screen, half of it across); free, it would be tens of mm.
check "  ... and not across it ($across mm < 1)" $py -c "import sys; sys.exit(not $across < 1)"

echo "$passes passed, $fails failed"
test "$fails" -eq 0
