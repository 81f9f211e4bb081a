#!/usr/bin/env bash
# Law plugins in the vfsim program: the example's spring law loaded with
# --plugin runs through run, sweep, render and schema; a scenario file that
# names a plugin loads it only when the command line allows it; a plugin
# marked for another version is refused before any of its code runs.
# Usage: plugin_test.sh BUILD/vfsim SOURCE_DIR SPRING_PLUGIN OTHER_VERSION_PLUGIN DECOY_PLUGIN TWO_MARKS_PLUGIN
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
spring=$3
other=$4
decoy=$5
two_marks=$6
scenario="$src/examples/custom_law/spring.yaml"
unset VFSIM_PLUGINS

# Without the plugin the law is not a choice.
"$vfsim" run "$scenario" -o "$work/none" > /dev/null 2> "$work/none.err"
check "without --plugin: bad input (exit 2)" test $? -eq 2
check "naming the key and the laws there are" grep -q "spring.yaml:11: control.law: 'spring_to_path' is not one of the choices (allowed: paper)" "$work/none.err"

# With it, the law runs and does what it promises (examples/custom_law/README.md).
"$vfsim" run --plugin "$spring" "$scenario" -o "$work/run" > "$work/run.out" 2>&1
check "run --plugin: completed (exit 0)" test $? -eq 0
check "the summary names the law" grep -q '"law": "spring_to_path"' "$work/run/summary.json"
check "and claims no mode of the paper's law for it" grep -q '"mode": null' "$work/run/summary.json"
check "nor the paper's k_d and k_V, which it does not read" bash -c "! grep -q '\"k_d\"\\|\"k_V\"' '$work/run/summary.json'"
first=$(awk -F, 'NR==2 {print $0}' "$work/run/ticks.csv" | head -1)
col=$(head -1 "$work/run/ticks.csv" | tr ',' '\n' | grep -n '^err_pos_mm$' | cut -d: -f1)
e0=$(awk -F, -v c="$col" 'NR==2 {print $c}' "$work/run/ticks.csv")
e1=$(awk -F, -v c="$col" 'END {print $c}' "$work/run/ticks.csv")
check "the spring brought the tool from 5 mm off the line (measured: $e0 mm)" awk "BEGIN {exit !($e0 > 4.9 && $e0 < 5.1)}"
check "to within 0.1 mm of it (measured: $e1 mm)" awk "BEGIN {exit !($e1 < 0.1)}"
check "its own error agrees with the measured one" grep -q '"mismatch_ticks": 0' "$work/run/summary.json"

# The run folder's scenario.yaml names the plugin absolutely and repeats the run.
check "the resolved scenario names the plugin" grep -q "plugin: $(realpath "$spring")" "$work/run/scenario.yaml"
"$vfsim" run --plugin "$spring" "$work/run/scenario.yaml" -o "$work/again" > /dev/null 2>&1
check "it repeats the run, tick for tick" cmp -s "$work/run/ticks.csv" "$work/again/ticks.csv"

# A file that names the plugin: not loaded on the file's word alone.
named="$work/named.yaml"
sed "s|^control:|control:\n  plugin: $(basename "$spring")|" "$scenario" > "$named"
cp "$spring" "$work/"
"$vfsim" run "$named" -o "$work/refused" > /dev/null 2> "$work/refused.err"
check "control.plugin alone: bad input (exit 2)" test $? -eq 2
check "naming file, line and key, and how to allow it" \
  grep -q "named.yaml:11: control.plugin: .*loading a plugin runs its code, so a scenario file alone never loads one (allowed: \`--plugin .*\` on the command line, vfsim.load_plugin(path) in Python, or the path in \$VFSIM_PLUGINS)" "$work/refused.err"
check "and writes nothing" test ! -e "$work/refused"
VFSIM_PLUGINS="/nowhere.so:$work/$(basename "$spring")" "$vfsim" run "$named" -o "$work/allowed" > /dev/null 2>&1
check "allowed by \$VFSIM_PLUGINS: completed" grep -q '"law": "spring_to_path"' "$work/allowed/summary.json"
"$vfsim" run --plugin "$work/$(basename "$spring")" "$named" -o "$work/allowed2" > /dev/null 2>&1
check "allowed by --plugin: completed" grep -q '"law": "spring_to_path"' "$work/allowed2/summary.json"

# A sweep over the law's own parameter, in parallel.
"$vfsim" sweep --plugin "$spring" "$scenario" --vary control.spring_to_path.max_pull_mps=0.001,0.003 -j 2 \
  -o "$work/sweep" > /dev/null 2>&1
check "sweep --plugin: exit 0" test $? -eq 0
check "two points, each completed" test "$(grep -c '"status": "completed"' "$work"/sweep/*/summary.json | grep -c ':1')" -eq 2
check "each with its cap" grep -q "max_pull_mps: 0.003" "$work/sweep/control.spring_to_path.max_pull_mps=0.003__seed=1/scenario.yaml"

# The plugin's code is part of each run's provenance: its SHA-256 and mark in
# summary.json and scenario.yaml, and a resumed sweep keeps a point only when
# the plugin is the same file. A copy, then the copy changed (bytes appended
# after the ELF file's end: it still loads, and is other code as far as
# provenance goes).
cp "$spring" "$work/p.so"
sum=$(sha256sum "$work/p.so" | cut -d' ' -f1)
"$vfsim" sweep --plugin "$work/p.so" "$scenario" --vary seed=1,2 -o "$work/prov" > /dev/null 2>&1
check "summary.json names the plugin's sha256" grep -q "\"sha256\": \"$sum\"" "$work/prov/seed=1/summary.json"
check "and the version of its mark" grep -q '"built_for": "' "$work/prov/seed=1/summary.json"
check "scenario.yaml names it too" grep -q "^# control.plugin's code: sha256 $sum, built for vfsim" "$work/prov/seed=1/scenario.yaml"
"$vfsim" sweep --plugin "$work/p.so" "$scenario" --vary seed=1,2 -o "$work/prov" --resume > /dev/null 2> "$work/prov_same.err"
check "the same plugin: both points kept" grep -q "resuming: 2 of 2 points completed already" "$work/prov_same.err"
printf 'other code' >> "$work/p.so"
"$vfsim" sweep --plugin "$work/p.so" "$scenario" --vary seed=1,2 -o "$work/prov" --resume > /dev/null 2> "$work/prov_changed.err"
check "a changed plugin: resume exits 0" test $? -eq 0
check "a changed plugin: no point kept" bash -c "! grep -q 'resuming:' '$work/prov_changed.err'"
check "the points ran again with the new code" grep -q "\"sha256\": \"$(sha256sum "$work/p.so" | cut -d' ' -f1)\"" "$work/prov/seed=2/summary.json"
# Shards run with different plugin code are not one sweep: merge refuses, naming both.
"$vfsim" sweep --plugin "$work/p.so" "$scenario" --vary seed=1,2 --shard 0/2 -o "$work/sh0" > /dev/null 2>&1
printf 'more' >> "$work/p.so"
"$vfsim" sweep --plugin "$work/p.so" "$scenario" --vary seed=1,2 --shard 1/2 -o "$work/sh1" > /dev/null 2>&1
"$vfsim" merge "$work/sh0" "$work/sh1" -o "$work/merged" > /dev/null 2> "$work/merge.err"
check "merge of shards with different plugin code: bad input (exit 2)" test $? -eq 2
check "saying so, naming the code" grep -q "the shards' points ran with different code (.*plugin sha256 " "$work/merge.err"
check "writing nothing" test ! -e "$work/merged"

# A still of the plugin's law, and a calibration of its own parameter: the
# stiffness that gives a mean error, fitted back from a run made with k = 1.5.
"$vfsim" render --plugin "$spring" "$scenario" --still "$work/spring.png" --at 2 --size 160x120 > /dev/null 2>&1
check "render --plugin: exit 0, a still" test -s "$work/spring.png"
cp "$scenario" "$work/spring.yaml"
"$vfsim" run --plugin "$spring" "$work/spring.yaml" --set control.spring_to_path.stiffness_per_s=1.5 -o "$work/k15" > /dev/null 2>&1
mean=$(grep -A2 '"err_pos_mm"' "$work/k15/summary.json" | sed -n 's/.*"mean": \([0-9.e+-]*\).*/\1/p')
cat > "$work/cal.yaml" <<YAML
kind: calibration
protocol: free
seeds: [1]
budget: {evaluations: 30, xtol: 0.001}
knobs:
  - {key: control.spring_to_path.stiffness_per_s, min: 0.5, max: 5, start: 3}
targets:
  - {scenario: spring.yaml, metric: mean_pos_mm, value: $mean}
YAML
"$vfsim" calibrate --plugin "$spring" "$work/cal.yaml" -j 2 -o "$work/fit" > "$work/cal.out" 2>&1
check "calibrate --plugin: exit 0" test $? -eq 0
k=$(grep -A3 'key: control.spring_to_path.stiffness_per_s' "$work/fit/fit.yaml" | sed -n 's/.*value: \([0-9.e+-]*\).*/\1/p' | head -1)
check "it fits the law's stiffness back to 1.5 (got $k)" awk "BEGIN {exit !($k > 1.45 && $k < 1.55)}"

# The schema lists the plugin's fields.
"$vfsim" schema --plugin "$spring" --markdown > "$work/schema.md"
check "schema --plugin lists its parameters" grep -q '| `control.spring_to_path.max_pull_mps` | 0.005 | m/s |' "$work/schema.md"

# Another version: refused from its mark, its code never run.
"$vfsim" run --plugin "$other" "$scenario" -o "$work/other" > /dev/null 2> "$work/other.err"
check "a plugin for another version: bad input (exit 2)" test $? -eq 2
check "saying which versions" grep -q -- "--plugin: .*: built for vfsim 0.0.0-other, this is vfsim .* (allowed: a plugin built against the same vfsim version; rebuild it)" "$work/other.err"
check "none of its code ran" bash -c "! grep -q 'my code ran' '$work/other.err'"
# A decoy of this version's mark ahead of the real one (for 0.0.0-decoy): the
# mark is read from its section only, so the decoy is not read and no code runs.
"$vfsim" run --plugin "$decoy" "$scenario" -o "$work/decoy" > /dev/null 2> "$work/decoy.err"
check "a decoy mark: bad input (exit 2)" test $? -eq 2
check "refused as built for the version of its own mark" grep -q -- "built for vfsim 0.0.0-decoy, this is vfsim" "$work/decoy.err"
check "none of the decoy's code ran" bash -c "! grep -q 'my code ran' '$work/decoy.err'"
"$vfsim" run --plugin "$two_marks" "$scenario" -o "$work/two" > /dev/null 2> "$work/two.err"
check "two marks in the section: bad input (exit 2)" test $? -eq 2
check "refused as holding more than one mark" grep -q "holds more than one vfsim mark" "$work/two.err"
check "none of its code ran" bash -c "! grep -q 'my code ran' '$work/two.err'"
echo "not a library" > "$work/fake.so"
"$vfsim" run --plugin "$work/fake.so" "$scenario" -o "$work/fake" > /dev/null 2> "$work/fake.err"
check "a file that is no plugin: bad input naming it" grep -q "fake.so: not a vfsim law plugin" "$work/fake.err"
"$vfsim" run --plugin "$work/missing.so" "$scenario" -o "$work/missing" > /dev/null 2> "$work/missing.err"
check "a missing plugin: bad input" grep -q "missing.so: no such file" "$work/missing.err"

# A mesh boundary holds a plugin law too: the loop enforces it under every
# law. The drill guide with its plan 4 mm from the canal's surface (inside the
# bit's 2 mm) and soft guidance: the spring law, pushed at the 20 N cap, stays
# out of the canal; watched only, it goes in.
drill="$src/scenarios/examples/anatomy/drill_guide.yaml"
near=(--set control.law=spring_to_path --set 'target.p_mm=[500, -8, 320]' --set control.c_V=0.3)
"$vfsim" run --plugin "$spring" "$drill" --name none "${near[@]}" -o "$work/drill" > /dev/null 2>&1
check "the spring law on the drill guide: completed" test $? -eq 0
deepest() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['safety']['boundaries'][0]['deepest_mm'])" "$1"; }
check "held out of the canal (past it by < 0.3 mm)" /usr/bin/python3 -c "import sys; sys.exit(not $(deepest "$work/drill/summary.json") < 0.3)"
"$vfsim" run --plugin "$spring" "$drill" --name none "${near[@]}" \
  --set 'fixture.boundaries=[{shape: mesh, geom: canal, side: keep_out, clearance_mm: 2, influence_mm: 3, enforce: false}]' \
  -o "$work/drill_watched" > /dev/null 2>&1
check "watched only, the same run goes into it (> 1 mm)" /usr/bin/python3 -c "import sys; sys.exit(not $(deepest "$work/drill_watched/summary.json") > 1)"

echo "$passes passed, $fails failed"
exit $((fails > 0))
