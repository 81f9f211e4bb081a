#!/usr/bin/env bash
# The vfsim program as a user meets it: exit codes, nothing written on bad
# input, faults and Ctrl-C keep every row, same seed gives the same bytes.
# Usage: cli_test.sh BUILD/vfsim SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
short_scenario 1.5 40

# Bad input: exit 2, a file:line message, no output folder.
printf 'duration_s: 1\ncontrol: {mode: sideways}\n' > "$work/bad.yaml"
"$vfsim" run "$work/bad.yaml" -o "$work/bad_out" 2> "$work/bad.err"
check "bad input exits 2" test $? -eq 2
check "bad input names file, line and key" grep -q "bad.yaml:2: control.mode: 'sideways'" "$work/bad.err"
check "bad input writes nothing" test ! -e "$work/bad_out"
"$vfsim" run "$short" --set control.k_V=-1 -o "$work/bad_set" 2>/dev/null
check "bad --set exits 2" test $? -eq 2
"$vfsim" run --bogus-flag "$short" 2>/dev/null
check "bad flag exits 2" test $? -eq 2
"$vfsim" runn "$short" 2> "$work/runn.err"
check "a misspelled command exits 2" test $? -eq 2
check "a misspelled command is named, with the commands" grep -q "'runn' is not a command (allowed: run, render" "$work/runn.err"
"$vfsim" run --set duration_s=0.5 --set seed=2 "$short" -o "$work/set_first" > /dev/null
check "--set before the scenario takes one value each" test $? -eq 0
check "--set before the scenario reaches the run" grep -q "^duration_s: 0.5" "$work/set_first/scenario.yaml"
"$vfsim" run --help | grep -q "Examples:"
check "run --help has examples" test $? -eq 0

# A good run, twice: the same bytes.
"$vfsim" run "$short" -o "$work/a" > /dev/null
check "a run exits 0" test $? -eq 0
"$vfsim" run "$short" -o "$work/b" > /dev/null
check "same seed, same ticks.csv" cmp -s "$work/a/ticks.csv" "$work/b/ticks.csv"
check "same seed, same summary.json" cmp -s "$work/a/summary.json" "$work/b/summary.json"
check "one row per tick (1.5 s at 200 Hz) and a header" test "$(wc -l < "$work/a/ticks.csv")" -eq 301
check "ticks.csv has the documented columns" grep -q "^t,mode,p_tcp_x,p_tcp_y,p_tcp_z,q_tcp_w" "$work/a/ticks.csv"
check "summary has D_base and gains" grep -q '"D_base"' "$work/a/summary.json"
# The resolved scenario repeats the run exactly.
"$vfsim" run "$work/a/scenario.yaml" -o "$work/c" > /dev/null
check "scenario.yaml repeats the run" cmp -s "$work/a/ticks.csv" "$work/c/ticks.csv"
"$vfsim" run "$short" --set seed=2 -o "$work/d" > /dev/null
check "another seed, other bytes" bash -c "! cmp -s '$work/a/ticks.csv' '$work/d/ticks.csv'"

"$vfsim" run "$short" --set record.ticks=false -o "$work/a2" > /dev/null
cp "$work/a/ticks.csv" "$work/a2/ticks.csv"
"$vfsim" run "$short" --set record.ticks=false -o "$work/a2" > /dev/null 2> "$work/a2.err"
check "a run into a folder vfsim already wrote is refused (exit 2)" test $? -eq 2
check "and names the folder and the ways out" grep -q -- "-o $work/a2: not empty (allowed: .*--force" "$work/a2.err"
check "offering only what run has (--force, not a sweep's --resume)" bash -c "! grep -q -- --resume '$work/a2.err'"
check "and leaves the folder as it was" test -e "$work/a2/ticks.csv"
"$vfsim" run "$short" --set record.ticks=false -o "$work/a2" --force > /dev/null
check "--force: no stale ticks.csv beside a new summary" test ! -e "$work/a2/ticks.csv" -a -e "$work/a2/summary.json"

# A fault: exit 3, the rows up to it, the summary says so.
"$vfsim" run "$short" --set faults.sensor_nan_at_s=0.5 -o "$work/f" > /dev/null 2>&1
check "a fault exits 3" test $? -eq 3
check "the fault is in the summary" grep -q '"kind": "non_finite_sensor"' "$work/f/summary.json"
check "every tick before the fault is logged" test "$(wc -l < "$work/f/ticks.csv")" -eq 101

# Ctrl-C: the complete rows and an interrupted summary.
"$vfsim" run "$short" --set duration_s=600 --set record.ticks=true -o "$work/i" > /dev/null 2>&1 &
pid=$!
# Waits for the state, not for a time: rows logged (however busy the machine).
while kill -0 $pid 2>/dev/null && [ "$(wc -l < "$work/i/ticks.csv" 2>/dev/null || echo 0)" -lt 10 ]; do sleep 0.05; done
kill -INT $pid
wait $pid
check "Ctrl-C exits 3" test $? -eq 3
check "Ctrl-C summary says interrupted" grep -q '"interrupted": true' "$work/i/summary.json"
check "Ctrl-C leaves only complete rows" bash -c "tail -c 1 '$work/i/ticks.csv' | od -c | grep -q '\\\\n'"

# Ctrl-C during a sweep: finished runs complete, running ones marked
# interrupted, the rest listed as not run; no run folder without a summary.
"$vfsim" sweep "$short" --set duration_s=120 --vary control.k_V=1,2,3,4,5,6,7,8 -j 2 -o "$work/si" > /dev/null 2>&1 &
pid=$!
# Ctrl-C once a point's summary says completed (its run finished), whatever that takes.
while kill -0 $pid 2>/dev/null && ! grep -qs '"status": "completed"' "$work"/si/*/summary.json; do sleep 0.05; done
kill -INT $pid
wait $pid
check "Ctrl-C during a sweep exits 3" test $? -eq 3
check "Ctrl-C during a sweep: sweep.csv lists all 8 points" test "$(grep -v '^#' "$work/si/sweep.csv" | tail -n +2 | wc -l)" -eq 8
check "Ctrl-C during a sweep: some completed" grep -q ',completed,' "$work/si/sweep.csv"
check "Ctrl-C during a sweep: some interrupted or not run" grep -qE ',(interrupted|not_run),' "$work/si/sweep.csv"
sweep_ok=true
for run in "$work"/si/*/; do
  [ -f "$run/summary.json" ] || { echo "     no summary in $run"; sweep_ok=false; continue; }
  rows=$(($(wc -l < "$run/ticks.csv") - 1))
  ticks=$(grep -o '"ticks": [0-9]*' "$run/summary.json" | head -1 | grep -o '[0-9]*$')
  [ "$rows" -eq "$ticks" ] || { echo "     $run: $rows rows, summary says $ticks ticks"; sweep_ok=false; }
  if grep -q '"status": "completed"' "$run/summary.json"; then
    [ "$rows" -eq 24000 ] || { echo "     $run: completed with $rows rows"; sweep_ok=false; }
  else
    grep -q '"interrupted": true' "$run/summary.json" || { echo "     $run: neither completed nor interrupted"; sweep_ok=false; }
  fi
done
check "Ctrl-C during a sweep: every run folder complete or marked interrupted" $sweep_ok

# A sweep: the same bytes however many jobs.
"$vfsim" sweep "$short" --vary control.k_V=2,5 --trials 2 -j 1 -o "$work/s1" > /dev/null
"$vfsim" sweep "$short" --vary control.k_V=2,5 --trials 2 -j 2 -o "$work/s2" > /dev/null
check "a sweep runs the product times trials" test "$(ls -d "$work"/s1/*/ | wc -l)" -eq 4
for run in "$work"/s1/*/; do
  name=$(basename "$run")
  check "sweep -j1 and -j2 agree: $name" cmp -s "$run/ticks.csv" "$work/s2/$name/ticks.csv"
done
# A --set seed is the sweep's base seed; each trial runs its own seed on top of it.
"$vfsim" sweep "$short" --set seed=7 --vary control.k_V=5 --trials 2 -o "$work/s7" > /dev/null
check "sweep --set seed=7 --trials 2: the trials run seeds 7 and 8" \
  test "$(grep -h '"seed":' "$work"/s7/*/summary.json | tr -d ' ,' | sort | tr '\n' ' ')" = '"seed":7 "seed":8 '
check "a sweep's run equals the single run" cmp -s "$work/s1/control.k_V=5__seed=1/ticks.csv" "$work/a/ticks.csv"

# Points that differ only in the EE->TCP rotation get their own models: each
# starts on its target (a shared model would start the second 30 deg off).
"$vfsim" sweep "$short" --vary 'robot.ee_tcp={p_mm: [0, 0, 50], rpy_deg: [0, 0, 0]},{p_mm: [0, 0, 50], rpy_deg: [0, 30, 0]}' \
  -o "$work/ee" > /dev/null
for run in "$work"/ee/*/; do
  check "starts on target: $(basename "$run")" \
    awk -F, 'NR == 2 { exit !($36 < 0.01) }' "$run/ticks.csv"
done

# A sweep with several --set layers keeps the file's own fields (the layer
# list once lost them at three or more).
"$vfsim" sweep "$short" --set control.k_V=4 --set control.k_d=0.8 --set duration_s=1.5 --vary control.c_V=0 \
  -o "$work/sets" > /dev/null
check "a sweep with three --set keeps the file's hand" grep -q "amplitude_mm: 40" "$work/sets/control.c_V=0__seed=1/scenario.yaml"

# vfsim calibrate as a user meets it: a bad file exits 2 naming file:line:key
# and writes nothing; a small fit exits 0 and writes its three files.
printf 'kind: calibration\nprotocol: free\nknobs:\n  - {key: servo.bandwidth_hz, min: 30, max: 20}\n' > "$work/bad_cal.yaml"
"$vfsim" calibrate "$work/bad_cal.yaml" -o "$work/bad_cal_out" 2> "$work/bad_cal.err"
check "a bad calibration file exits 2" test $? -eq 2
check "it names file, line and key" grep -q "bad_cal.yaml:4: knobs\[0\].max: not above min" "$work/bad_cal.err"
check "and writes nothing" test ! -e "$work/bad_cal_out"
# Each command refuses another command's file, naming the command that reads it.
"$vfsim" run "$src/scenarios/paper/calibration.yaml" -o "$work/wrong_kind" > /dev/null 2> "$work/wrong_kind.err"
check "vfsim run on a calibration file exits 2" test $? -eq 2
check "naming vfsim calibrate" grep -q "calibration.yaml:[0-9]*: kind: calibration: this is a calibration file, read by \`vfsim calibrate\`" "$work/wrong_kind.err"
"$vfsim" calibrate "$short" -o "$work/wrong_kind2" > /dev/null 2> "$work/wrong_kind2.err"
check "vfsim calibrate on a scenario exits 2" test $? -eq 2
check "naming vfsim run" grep -q "kind: missing: a file without \`kind:\` is a scenario, read by \`vfsim run\`" "$work/wrong_kind2.err"
"$vfsim" run "$src/scenarios/paper/fitted.yaml" -o "$work/wrong_kind3" > /dev/null 2> "$work/wrong_kind3.err"
check "vfsim run on a fit names what reads it" grep -q "kind: fit: this is a fit file, read by a scenario's \`calibration: {file, experiment}\`" "$work/wrong_kind3.err"
check "and nothing is written" test ! -e "$work/wrong_kind" -a ! -e "$work/wrong_kind2" -a ! -e "$work/wrong_kind3"
cat > "$work/cal.yaml" <<YAML
kind: calibration
protocol: free
seeds: [1]
budget: {evaluations: 4}
knobs:
  - {key: servo.bandwidth_hz, min: 40, max: 80, start: 60}
targets:
  - {scenario: $short, metric: mean_pos_mm, value: 0.05}
YAML
"$vfsim" calibrate "$work/cal.yaml" -j 2 -o "$work/cal_out" > "$work/cal.log"
check "a calibration exits 0" test $? -eq 0
check "it writes fit.yaml, evaluations.csv and objective.png" \
  test -s "$work/cal_out/fit.yaml" -a -s "$work/cal_out/evaluations.csv" -a -s "$work/cal_out/objective.png"
check "evaluations.csv has a row per point and a header" test "$(wc -l < "$work/cal_out/evaluations.csv")" -eq 5
check "the fit names its command" grep -q "^command: vfsim calibrate" "$work/cal_out/fit.yaml"
"$vfsim" calibrate "$work/cal.yaml" -j 2 -o "$work/cal_out" > /dev/null 2> "$work/cal_again.err"
check "a calibration into a folder it already wrote is refused (exit 2)" test $? -eq 2
check "naming --force" grep -q -- "-o $work/cal_out: not empty (allowed: .*--force" "$work/cal_again.err"
check "and not --resume, which calibrate does not have" bash -c "! grep -q -- --resume '$work/cal_again.err'"
touch -d 2001-01-01 "$work/cal_out/fit.yaml"
"$vfsim" calibrate "$work/cal.yaml" -j 2 -o "$work/cal_out" --force > /dev/null
check "--force: fitted again, a new fit.yaml" test "$(date -r "$work/cal_out/fit.yaml" +%Y)" != 2001
"$vfsim" calibrate "$work/cal.yaml" --write -o "$work/cal_out2" > /dev/null 2> "$work/cal_w.err"
check "--write without output: exits 2" test $? -eq 2
check "before running anything" test ! -e "$work/cal_out2"
check "calibrate --help shows its defaults" bash -c "'$vfsim' calibrate --help | grep -q 'calibration'"

echo "$passes passed, $fails failed"
exit $((fails > 0))
