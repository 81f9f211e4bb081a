#!/usr/bin/env bash
# `vfsim render` and `vfsim run --video` as a user meets them: sizes, frame
# counts (ffprobe), bad flags refused with nothing written, no OSMesa or no
# ffmpeg a clear message and exit 1, and pictures that do not change the run.
# Usage: render_test.sh BUILD/vfsim SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
short_scenario 2 40
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
size() { ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0:s=x "$1"; }

# A still: the size asked for, a PNG, not blank.
"$vfsim" render "$short" --still "$work/s.png" --at 1 --size 320x200 --camera side > /dev/null
check "a still exits 0" test $? -eq 0
check "the still is a 320x200 PNG" test "$(ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 "$work/s.png")" = "png,320,200"
check "the still is not blank (many colours)" \
  test "$(ffmpeg -v error -i "$work/s.png" -f rawvideo -pix_fmt rgb24 - | od -An -v -tx1 -w3 | sort -u | wc -l)" -gt 50

# A video: frames at its rate from simulated time, H.264, the size asked for.
"$vfsim" render "$short" --video "$work/v.mp4" --fps 10 --size 320x240 > "$work/v.out"
check "a video exits 0" test $? -eq 0
check "2 s at 10 fps is 20 frames" test "$(frames "$work/v.mp4")" -eq 20
check "the video is 320x240" test "$(size "$work/v.mp4")" = "320x240"
check "the video is H.264" test "$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 "$work/v.mp4")" = h264
check "no .part left behind" test ! -e "$work/v.mp4.part"
"$vfsim" render "$short" --video "$work/v30.mp4" --size 160x120 > /dev/null
check "2 s at the default 30 fps is 60 frames" test "$(frames "$work/v30.mp4")" -eq 60

# A free camera aimed from the command line, and the default workspace camera.
# --title: the caption at the frame's foot changes, and only it.
"$vfsim" render "$short" --still "$work/t1.png" --at 1 --size 320x200 --camera side --title "another caption" > /dev/null
check "--title changes the still" test -s "$work/t1.png" -a -n "$(cmp "$work/s.png" "$work/t1.png" 2>&1)"
"$vfsim" render "$short" --still "$work/t2.png" --at 1 --size 320x200 --camera side --title "another caption" > /dev/null
check "the same --title draws the same still" cmp -s "$work/t2.png" "$work/t1.png"
"$vfsim" render "$short" --still "$work/aim.png" --at 1 --size 160x120 --camera free --look-at 0.62,0,0.55 \
  --distance 0.8 --azimuth 90 --elevation -10 > /dev/null
check "--camera free --look-at --distance --azimuth --elevation: exit 0" test $? -eq 0
"$vfsim" render "$short" --still "$work/aim2.png" --at 1 --size 160x120 --camera free --look-at 0.62,0,0.55 \
  --distance 0.8 --azimuth 180 --elevation -10 > /dev/null
check "another azimuth, another picture" bash -c "! cmp -s '$work/aim.png' '$work/aim2.png'"
"$vfsim" render "$short" --still "$work/ws.png" --at 1 --size 160x120 > /dev/null
"$vfsim" render "$short" --still "$work/ws2.png" --at 1 --size 160x120 --camera workspace > /dev/null
check "the default camera is the workspace's" cmp -s "$work/ws.png" "$work/ws2.png"
"$vfsim" render "$short" --still "$work/bad.png" --camera overview --azimuth 10 > /dev/null 2> "$work/aimbad.err"
check "aiming a model's camera: bad input (exit 2)" test $? -eq 2
check "it says what aims what" grep -q -- "--look-at, --distance, --azimuth and --elevation aim a free camera, not the model's camera overview (allowed: --camera free or workspace)" "$work/aimbad.err"
"$vfsim" render "$short" --still "$work/bad.png" --camera free --elevation 120 > /dev/null 2> "$work/elbad.err"
check "an elevation past the pole: bad input naming the range" grep -q -- "--elevation 120 (allowed: -90 to 90 deg)" "$work/elbad.err"
check "and nothing written" test ! -e "$work/bad.png"

# A still and a video from one run: the still at its time, the video whole.
"$vfsim" render "$short" --video "$work/both.mp4" --still "$work/both.png" --at 1 --size 160x120 > "$work/both.out"
check "--still with --video exits 0" test $? -eq 0
check "the video is whole (2 s at 30 fps)" test "$(frames "$work/both.mp4")" -eq 60
check "the still is the one --still alone makes" bash -c "'$vfsim' render '$short' --still '$work/alone.png' --at 1 --size 160x120 > /dev/null && cmp -s '$work/alone.png' '$work/both.png'"
check "both are reported" test "$(grep -c -- '->' "$work/both.out")" -eq 2

# Rendering does not change the simulation.
"$vfsim" run "$short" -o "$work/plain" > /dev/null
"$vfsim" run "$short" -o "$work/filmed" --video "$work/filmed.mp4" --size 320x240 > /dev/null
check "run --video exits 0" test $? -eq 0
check "run --video writes the video" test "$(frames "$work/filmed.mp4")" -eq 60
check "same summary.json with and without --video" cmp -s "$work/plain/summary.json" "$work/filmed/summary.json"
check "same ticks.csv with and without --video" cmp -s "$work/plain/ticks.csv" "$work/filmed/ticks.csv"

# Ctrl-C at a terminal signals the whole process group: the run ends
# interrupted, and the video holds the frames up to then, finished properly.
setsid "$vfsim" run "$short" --set duration_s=600 -o "$work/ci" --video "$work/ci.mp4" --size 160x120 \
  > /dev/null 2>&1 &
pid=$!
# Until 1.25 s of simulated time is logged, however long that takes (ASan, a
# busy machine): the state, not a time.
while kill -0 "$pid" 2>/dev/null && [ "$(wc -l < "$work/ci/ticks.csv" 2>/dev/null || echo 0)" -le 250 ]; do
  sleep 0.05
done
kill -INT -- -"$pid"
wait "$pid"
check "Ctrl-C with --video exits 3" test $? -eq 3
check "Ctrl-C with --video: the summary says interrupted" grep -q '"interrupted": true' "$work/ci/summary.json"
check "Ctrl-C with --video: the video is finished, with its frames (>= 1.25 s at 30 fps)" \
  test "$(frames "$work/ci.mp4" 2>/dev/null || echo 0)" -ge 37
check "Ctrl-C with --video: no .part left" test ! -e "$work/ci.mp4.part"

# Bad flags: exit 2, the flag and the allowed values named, nothing written.
bad() {  # bad "what" "expected message" args...
  local what=$1 msg=$2; shift 2
  "$vfsim" "$@" > /dev/null 2> "$work/bad.err"
  local rc=$?
  check "$what: exits 2" test $rc -eq 2
  check "$what: says '$msg'" grep -qF -- "$msg" "$work/bad.err"
}
bad "tiny size" "--size 8x8 (allowed: WxH" render "$short" --still "$work/b1.png" --size 8x8
bad "size not WxH" "--size big (allowed: WxH" render "$short" --still "$work/b2.png" --size big
bad "odd video size" "even width and height" render "$short" --video "$work/b3.mp4" --size 321x240
bad "unknown camera" "--camera ceiling (allowed: workspace, free, overview, side, translational, pivot)" \
  render "$short" --still "$work/b4.png" --camera ceiling
bad "still not a .png" "(allowed: *.png)" render "$short" --still "$work/b5.jpg"
bad "video not an .mp4" "(allowed: *.mp4)" render "$short" --video "$work/b6.avi"
bad "still after the run" "--at 9 (allowed: 0 to the scenario's duration_s, 2)" render "$short" --still "$work/b7.png" --at 9
bad "fps out of range" "--fps 0 (allowed: 1 to 240)" render "$short" --video "$work/b8.mp4" --fps 0
bad "neither still nor video" "one of --still PNG or --video MP4" render "$short"
bad "run --video, unknown camera" "--camera ceiling" run "$short" -o "$work/b10" --video "$work/b10.mp4" --camera ceiling
check "bad flags wrote nothing" bash -c "! ls -d '$work'/b[0-9]* >/dev/null 2>&1"

# vfsim plot: any runs, overlaid; a sweep as mean +- std bands over its seeds.
# count PNG R G B TOL: pixels within TOL of (R, G B); count PNG: non-white ones.
count() {
  ffmpeg -v error -i "$1" -f rawvideo -pix_fmt rgb24 - | /usr/bin/python3 -c '
import sys
b = sys.stdin.buffer.read(); a = [int(x) for x in sys.argv[1:]]
px = [b[i:i + 3] for i in range(0, len(b), 3)]
if a: print(sum(all(abs(p[k] - a[k]) <= a[3] for k in range(3)) for p in px))
else: print(sum(min(p) < 235 for p in px))' "${@:2}"
}
for law in none manual autonomous; do
  "$vfsim" run "$short" --set control.mode=$law -o "$work/p_$law" > /dev/null
done
"$vfsim" plot "$work/p_none" "$work/p_manual" "$work/p_autonomous" -o "$work/runs.png" --kind position > "$work/plot.out"
check "plot exits 0" test $? -eq 0
check "plot says what it drew" grep -q "3 series -> $work/runs.png" "$work/plot.out"
check "plot: 1400x860 by default" test "$(ffprobe -v error -show_entries stream=width,height -of csv=p=0:s=x "$work/runs.png")" = 1400x860
check "plot: not blank (over 1 % of the pixels drawn)" test "$(count "$work/runs.png")" -gt 12000
for kind in orientation error force mode; do
  "$vfsim" plot "$work/p_none" "$work/p_autonomous" -o "$work/k_$kind.png" --kind $kind --size 800x500 > /dev/null
  check "plot --kind $kind: an 800x500 PNG" test "$(ffprobe -v error -show_entries stream=width,height -of csv=p=0:s=x "$work/k_$kind.png")" = 800x500
done
# The first colour's band tint is (199, 224, 238): a sweep of 3 seeds per point
# fills it; the same runs plotted one by one have only line edges in it.
"$vfsim" sweep "$short" --vary control.k_V=1,5 --trials 3 -j 2 -o "$work/psweep" > /dev/null 2>&1
"$vfsim" plot "$work/psweep" -o "$work/bands.png" --kind error > /dev/null
check "plot of a sweep exits 0" test $? -eq 0
"$vfsim" plot "$work"/psweep/control.k_V=1__seed=[12] -o "$work/nobands.png" --kind error > /dev/null
bands=$(count "$work/bands.png" 199 224 238 6)
edges=$(count "$work/nobands.png" 199 224 238 6)
echo "     band-tint pixels: sweep $bands, single runs $edges"
check "plot of a sweep: its bands are there (10x the tint of lines alone, and > 3000 pixels)" \
  test "$bands" -gt 3000 -a "$bands" -gt $((10 * edges))
bad_plot() {  # bad_plot "what" "expected message" args...
  local what=$1 msg=$2; shift 2
  "$vfsim" plot "$@" > /dev/null 2> "$work/bp.err"
  local rc=$?
  check "plot, $what: exits 2" test $rc -eq 2
  check "plot, $what: says '$msg'" grep -qF -- "$msg" "$work/bp.err"
}
bad_plot "no such folder" "$work/absent: no such folder" "$work/absent" -o "$work/bp1.png"
"$vfsim" run "$short" --set record.ticks=false -o "$work/p_noticks" > /dev/null
bad_plot "a run without ticks.csv" "no ticks.csv or ticks.npy (allowed: a run folder recorded with record.ticks: true" \
  "$work/p_noticks" -o "$work/bp2.png"
bad_plot "not a .png" "not a .png file name (allowed: *.png)" "$work/p_none" -o "$work/bp3.jpg"
bad_plot "an unknown kind" "--kind: speed not in {error,force,mode,orientation,position}" "$work/p_none" -o "$work/bp4.png" --kind speed
bad_plot "more than 8 series" "(allowed: at most 8, one colour each)" "$work"/p_none "$work"/p_manual "$work"/p_autonomous \
  "$work"/psweep/control.k_V=*__seed=* -o "$work/bp5.png"
check "bad plots wrote nothing" bash -c "! ls '$work'/bp[0-9]* > /dev/null 2>&1"

# No OSMesa: a clear message, exit 1; simulation-only commands still work.
VFSIM_OSMESA_LIBRARY=libOSMesa-missing.so "$vfsim" render "$short" --still "$work/n.png" > /dev/null 2> "$work/n.err"
check "no OSMesa: exit 1" test $? -eq 1
check "no OSMesa: says what to install" grep -q "cannot render: cannot load libOSMesa-missing.so.*apt-get install libosmesa6" "$work/n.err"
check "no OSMesa: no still" test ! -e "$work/n.png"
VFSIM_OSMESA_LIBRARY=libOSMesa-missing.so "$vfsim" run "$short" -o "$work/n_run" > /dev/null
check "no OSMesa: run still works" test $? -eq 0
VFSIM_OSMESA_LIBRARY=libOSMesa-missing.so "$vfsim" reproduce --no-figures --help > /dev/null
check "reproduce has --no-figures" test $? -eq 0

# No ffmpeg: a clear message, exit 1, no video and no results folder.
PATH=/nonexistent "$vfsim" run "$short" -o "$work/nf" --video "$work/nf.mp4" > /dev/null 2> "$work/nf.err"
check "no ffmpeg: exit 1" test $? -eq 1
check "no ffmpeg: says what to install" grep -q "cannot render: video needs ffmpeg on PATH" "$work/nf.err"
check "no ffmpeg: nothing written" bash -c "test ! -e '$work/nf.mp4' && test ! -e '$work/nf'"

echo "$passes passed, $fails failed"
exit $((fails > 0))
