#!/usr/bin/env bash
# Sweeps a user trusts with hours of work: ranges and random designs, seeds
# as a factor, output folders never overwritten by accident, --resume, shards
# run by GNU parallel and merged byte for byte, progress off a terminal, and
# the provenance of every result. Also the command line's small frictions.
# Usage: sweep_test.sh BUILD/vfsim SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
short_scenario 0.5 20
rows() { grep -v '^#' "$1" | tail -n +2; }  # sweep.csv without its provenance line and header
col() { grep -v '^#' "$1" | tail -n +2 | cut -d, -f"$2" | tr -d '"' | tr '\n' ' '; }

# Ranges and linspace: the values a user means, not 0.30000000000000004.
"$vfsim" sweep "$short" --vary control.k_V=1:0.1:1.3 -o "$work/range" > /dev/null 2>&1
check "first:step:last includes last" test "$(col "$work/range/sweep.csv" 2)" = "1 1.1 1.2 1.3 "
"$vfsim" sweep "$short" --vary 'control.k_V=linspace(2,3,3)' -o "$work/lin" > /dev/null 2>&1
check "linspace(2,3,3) is 2 2.5 3" test "$(col "$work/lin/sweep.csv" 2)" = "2 2.5 3 "
"$vfsim" sweep "$short" --vary control.k_V=1:0:2 -o "$work/r0" 2> "$work/r0.err" > /dev/null
check "a zero step is bad input (exit 2)" test $? -eq 2
check "it names the flag and the forms allowed" grep -q -- "--vary control.k_V=1:0:2: .*allowed: v1,v2,..., first:step:last" "$work/r0.err"
check "and writes nothing" test ! -e "$work/r0"
"$vfsim" sweep "$short" --vary control.k_V=0:1 -o "$work/r01" 2> "$work/r01.err" > /dev/null
check "first:last without a step: bad input (exit 2)" test $? -eq 2
check "it shows the range form with a step" grep -q -- "--vary control.k_V=0:1: a range needs its step (allowed: first:step:last, e.g. control.k_V=0:0.1:1" "$work/r01.err"
mkdir -p "$work/used" && touch "$work/used/x"
"$vfsim" run "$short" -o "$work/used" 2> "$work/used.err" > /dev/null
check "run into a used folder: bad input (exit 2)" test $? -eq 2
check "run's refusal offers --force, not --resume (run has none)" \
  bash -c "grep -q -- '--force to replace it' '$work/used.err' && ! grep -q -- '--resume' '$work/used.err'"

# --vary seed: the trial seeds themselves, one seed column, plain folder names.
"$vfsim" sweep "$short" --vary control.k_V=5 --vary seed=3,9 -o "$work/seed" > /dev/null 2>&1
header=$(grep -v '^#' "$work/seed/sweep.csv" | head -1)
check "--vary seed: one seed column" test "$(tr ',' '\n' <<< "$header" | grep -c '^seed$')" -eq 1
check "--vary seed: the seeds are 3 and 9" test "$(col "$work/seed/sweep.csv" 3)" = "3 9 "
check "--vary seed: folders named once by seed" test -d "$work/seed/control.k_V=5__seed=9"
check "--vary seed: no seed= twice in a name" bash -c "! ls '$work/seed' | grep -q 'seed=.*seed='"
check "--vary seed: the run used that seed" grep -q '"seed": 9' "$work/seed/control.k_V=5__seed=9/summary.json"
"$vfsim" sweep "$short" --vary seed=1,2 --trials 2 -o "$work/seed2" 2> "$work/seed2.err" > /dev/null
check "--vary seed with --trials 2 is bad input" test $? -eq 2
check "it says why" grep -q -- "--trials 2 with --vary seed" "$work/seed2.err"

"$vfsim" sweep "$short" --trials 3 -o "$work/seeds_only" > /dev/null 2>&1
check "a sweep of seeds alone (--trials 3, nothing varied) runs 3" test "$(rows "$work/seeds_only/sweep.csv" | wc -l)" -eq 3
"$vfsim" sweep "$short" -o "$work/nothing" 2> "$work/nothing.err" > /dev/null
check "a sweep of nothing is bad input" test $? -eq 2 -a ! -e "$work/nothing"

# Random designs: a Latin hypercube puts one point in each of N strata of every
# dimension; the same --design-seed gives the same points.
lhs=(--sample 8 --bounds control.k_V=1:9 --bounds control.c_V=0:0.08 --design-seed 4)
"$vfsim" sweep "$short" "${lhs[@]}" -o "$work/lhs" > /dev/null 2>&1
check "--sample 8: 8 points" test "$(rows "$work/lhs/sweep.csv" | wc -l)" -eq 8
check "LHS: one k_V in each of the 8 strata of [1, 9]" \
  test "$(col "$work/lhs/sweep.csv" 2 | tr ' ' '\n' | awk 'NF { print int($1 - 1) }' | sort -n | tr '\n' ' ')" = "0 1 2 3 4 5 6 7 "
check "LHS: one c_V in each of the 8 strata of [0, 0.08]" \
  test "$(col "$work/lhs/sweep.csv" 3 | tr ' ' '\n' | awk 'NF { print int($1 / 0.01) }' | sort -n | tr '\n' ' ')" = "0 1 2 3 4 5 6 7 "
"$vfsim" sweep "$short" "${lhs[@]}" -o "$work/lhs2" > /dev/null 2>&1
check "the same --design-seed, the same points" cmp -s "$work/lhs/sweep.csv" "$work/lhs2/sweep.csv"
"$vfsim" sweep "$short" --sample 8 --bounds control.k_V=1:9 --bounds control.c_V=0:0.08 --design-seed 5 \
  -o "$work/lhs5" > /dev/null 2>&1
check "another --design-seed, other points" bash -c "! cmp -s '$work/lhs/sweep.csv' '$work/lhs5/sweep.csv'"
"$vfsim" sweep "$short" --sample 20 --design uniform --bounds control.k_V=2:3 -o "$work/uni" > /dev/null 2>&1
inside() { local lo=$1 hi=$2 v; shift 2; for v in "$@"; do awk -v v="$v" -v lo="$lo" -v hi="$hi" 'BEGIN { exit !(v >= lo && v <= hi) }' || return 1; done; }
# shellcheck disable=SC2046
check "uniform: 20 values, every one inside its bounds" inside 2 3 $(col "$work/uni/sweep.csv" 2)
check "uniform: 20 points" test "$(rows "$work/uni/sweep.csv" | wc -l)" -eq 20
"$vfsim" sweep "$short" --sample 4 -o "$work/nob" 2> "$work/nob.err" > /dev/null
check "--sample without --bounds is bad input" test $? -eq 2

# An output folder is never overwritten by accident.
mkdir -p "$work/mine" && echo "my notes" > "$work/mine/notes.txt"
"$vfsim" sweep "$short" --vary control.k_V=1,2 -o "$work/mine" 2> "$work/mine.err" > /dev/null
check "a non-empty -o is refused (exit 2)" test $? -eq 2
check "with the ways out named" grep -q -- "--resume to finish the sweep in it, --force to replace it" "$work/mine.err"
"$vfsim" sweep "$short" --vary control.k_V=1,2 -o "$work/mine" --force 2> "$work/mine2.err" > /dev/null
check "--force does not empty a folder vfsim did not write" test $? -eq 2 -a -e "$work/mine/notes.txt"
"$vfsim" sweep "$short" --vary control.k_V=1,2 -o "$work/range" 2> /dev/null > /dev/null
check "an old sweep's folder is refused too" test $? -eq 2 -a -d "$work/range/control.k_V=1.3__seed=1"
"$vfsim" sweep "$short" --vary control.k_V=1,2 -o "$work/range" --force > /dev/null 2>&1
check "--force replaces a sweep vfsim wrote: none of the old points stay" \
  test "$(ls "$work/range" | tr '\n' ' ')" = "control.k_V=1__seed=1 control.k_V=2__seed=1 sweep.csv sweep.json "

# --resume: the completed points are kept (not rerun), the rest are run, and the
# result is what an uninterrupted sweep writes.
full=(--vary control.k_V=1,2,3 --trials 2)
"$vfsim" sweep "$short" "${full[@]}" -j 2 -o "$work/whole" > /dev/null 2>&1
"$vfsim" sweep "$short" "${full[@]}" -j 2 -o "$work/res" > /dev/null 2>&1
rm -r "$work/res/control.k_V=2__seed=1"                                          # never ran
sed -i 's/"status": "completed"/"status": "interrupted"/' "$work/res/control.k_V=3__seed=2/summary.json"  # stopped
touch -d '2001-01-01' "$work/res/control.k_V=1__seed=1/summary.json"
"$vfsim" sweep "$short" "${full[@]}" -j 2 -o "$work/res" --resume > /dev/null 2> "$work/res.err"
check "--resume exits 0" test $? -eq 0
check "--resume says how many were kept" grep -q "resuming: 4 of 6 points completed already" "$work/res.err"
check "--resume runs only the two missing points" test "$(grep -c '^vfsim: \[' "$work/res.err")" -eq 2
check "--resume leaves a kept point untouched" \
  test "$(date -r "$work/res/control.k_V=1__seed=1/summary.json" +%Y)" = 2001
check "--resume: sweep.csv as if never interrupted" cmp -s "$work/whole/sweep.csv" "$work/res/sweep.csv"
check "--resume: every point as if never interrupted" diff -r -x timing.json "$work/whole" "$work/res"
"$vfsim" sweep "$short" --vary control.k_V=1,2,3 --trials 3 -o "$work/res" --resume > /dev/null 2> "$work/res2.err"
check "--resume of another sweep is refused" test $? -eq 2
check "it says so" grep -q "holds a different sweep" "$work/res2.err"
"$vfsim" sweep "$short" "${full[@]}" --set control.c_V=0.02 -o "$work/res" --resume > /dev/null 2>&1
check "--resume with other --set is another sweep: refused" test $? -eq 2

# Progress off a terminal: a line per finished run, and done/total with ETA.
check "off a terminal: a line per run" test "$(grep -c '^vfsim: \[[0-9]*/6\] control.k_V' "$work/res.err")" -eq 2
check "off a terminal: done/total, elapsed and ETA" grep -qE '^vfsim: 6/6 done, [0-9]+ s elapsed, ETA [0-9]+ s$' "$work/res.err"
"$vfsim" sweep "$short" --vary control.k_V=1,2,3 --progress-every 0 -j 1 -o "$work/prog" > /dev/null 2> "$work/prog.err"
check "--progress-every 0: a periodic line after each run but the last, and one at the end" \
  test "$(grep -cE '^vfsim: [0-9]/3 done, [0-9]+ s elapsed, ETA [0-9]+ s$' "$work/prog.err")" -eq 3

# Shards on GNU parallel (Debian's `parallel`), by the recipe of tools/cluster/:
# three local shards merged are byte-identical to the sweep on one machine.
if command -v parallel > /dev/null; then
  "$src/tools/cluster/parallel_sweep.sh" -n 3 -o "$work/merged" --vfsim "$vfsim" -- "$short" "${full[@]}" -j 1 \
    > "$work/merged.txt" 2> "$work/merged.err"
  check "parallel_sweep.sh exits 0" test $? -eq 0
  check "three shards ran" test -s "$work/merged.shards/0/sweep.csv" -a -s "$work/merged.shards/2/sweep.csv"
  check "shards are disjoint: 6 points in all" test "$(cat "$work"/merged.shards/*/sweep.csv | grep -vc '^#\|^run')" -eq 6
  check "merged sweep.csv: cmp-identical to one machine's" cmp "$work/whole/sweep.csv" "$work/merged/sweep.csv"
  check "merged sweep.json: identical" cmp "$work/whole/sweep.json" "$work/merged/sweep.json"
  check "merged points: identical" diff -r -x timing.json "$work/whole" "$work/merged"
  "$vfsim" sweep "$short" "${full[@]}" -o "$work/table" > "$work/table.txt" 2>/dev/null
  check "merged table: identical to the sweep's" cmp "$work/table.txt" "$work/merged.txt"
  for k in 0 1 2; do cp -r "$work/merged.shards/$k" "$work/shard.$k"; done
  # An interrupted cluster sweep, finished by the same command with --resume.
  rm -r "$work/merged.shards/1/control.k_V=1__seed=2"
  "$src/tools/cluster/parallel_sweep.sh" -n 3 -o "$work/merged" --vfsim "$vfsim" -- "$short" "${full[@]}" -j 1 --resume \
    > /dev/null 2> "$work/merged_resume.err"
  check "parallel_sweep.sh --resume exits 0" test $? -eq 0
  check "parallel_sweep.sh --resume: the merge as one machine's" cmp "$work/whole/sweep.csv" "$work/merged/sweep.csv"
  check "parallel_sweep.sh --resume: reran the missing point only" test "$(grep -c '^vfsim: \[' "$work/merged_resume.err")" -eq 1
  "$vfsim" sweep "$short" "${full[@]}" -j 1 --shard 1/3 -o "$work/shard.0" --resume > /dev/null 2> "$work/wrongshard.err"
  check "--resume of shard 1/3 in shard 0's folder is refused" test $? -eq 2
  check "it says another shard" grep -q "another shard of it" "$work/wrongshard.err"
  "$vfsim" sweep "$short" "${full[@]}" -j 1 --shard 0/3 -o "$work/shard.0" --resume > /dev/null 2> "$work/rightshard.err"
  check "--resume of a finished shard runs nothing" bash -c "! grep -q '^vfsim: \[' '$work/rightshard.err'"
  # A point lost from a shard: the merge names it and writes nothing, or
  # merges it as not_run when asked.
  rm -r "$work/shard.1/control.k_V=1__seed=2"
  "$vfsim" merge "$work/shard.0" "$work/shard.1" "$work/shard.2" -o "$work/lost" > /dev/null 2> "$work/lost.err"
  check "merge with a point missing: bad input (exit 2)" test $? -eq 2
  check "it names the point and the ways on" \
    grep -q "1 of 6 points have no summary.json: .*shard.1/control.k_V=1__seed=2 (allowed: run their shard again with \`vfsim sweep ... --resume\`, or \`--allow-missing\` to merge them as not_run)" "$work/lost.err"
  check "and writes nothing" test ! -e "$work/lost"
  "$vfsim" merge "$work/shard.0" "$work/shard.1" "$work/shard.2" -o "$work/lost" --allow-missing > /dev/null 2>&1
  check "--allow-missing: exit 3 (a point did not run)" test $? -eq 3
  check "--allow-missing: the point is a not_run row" grep -q '^control.k_V=1__seed=2,"1",2,not_run,' "$work/lost/sweep.csv"
else
  check "GNU parallel is installed (tools/setup.sh)" false
fi
for script in parallel_sweep slurm_sweep; do
  "$src/tools/cluster/$script.sh" --help > "$work/$script.help" 2>&1
  check "$script.sh --help: exit 0" test $? -eq 0
  check "$script.sh --help: its usage" grep -q "^Usage: tools/cluster/$script.sh -n N -o OUT" "$work/$script.help"
done

# The Slurm route with a stand-in sbatch that runs each job at once, the array's
# tasks with the variables Slurm sets: the scripts' plumbing, not Slurm itself.
mkdir -p "$work/bin"
cat > "$work/bin/sbatch" <<'SH'
#!/usr/bin/env bash
echo "$*" >> "$SBATCH_LOG"
array="" script=""
while (($#)); do
  case $1 in
    --array=*) array=${1#--array=}; shift ;;
    --*) shift ;;
    *) script=$1; shift; break ;;
  esac
done
if [[ -n $array ]]; then
  for ((k = ${array%-*}; k <= ${array#*-}; ++k)); do
    SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=$((${array#*-} + 1)) "$script" "$@" > /dev/null 2>&1 || exit 1
  done
  echo 1001
else
  "$script" "$@" > "$SBATCH_LOG.merge" 2>&1 || exit 1
  echo 1002
fi
SH
chmod +x "$work/bin/sbatch"
SBATCH_LOG="$work/sbatch.log" PATH="$work/bin:$PATH" \
  "$src/tools/cluster/slurm_sweep.sh" -n 3 -o "$work/slurm" --vfsim "$vfsim" -- "$short" "${full[@]}" -j 1 > "$work/slurm.txt"
check "slurm_sweep.sh submits an array and a merge" grep -q "shards: job 1001 (array 0-2), merge: job 1002" "$work/slurm.txt"
check "the merge is submitted to wait for the array's success" \
  bash -c "sed -n 2p '$work/sbatch.log' | grep -q -- '--dependency=afterok:1001 .*merge.sbatch'"
check "Slurm route: sweep.csv cmp-identical to one machine's" cmp "$work/whole/sweep.csv" "$work/slurm/sweep.csv"
check "Slurm route: points identical" diff -r -x timing.json "$work/whole" "$work/slurm"
"$vfsim" merge "$work/shard.0" "$work/shard.1" -o "$work/m2" 2> "$work/m2.err" > /dev/null
check "merge with a shard missing is refused" test $? -eq 2 -a ! -e "$work/m2"
check "it names the missing shard" grep -q "shard 2/3 is missing" "$work/m2.err"
"$vfsim" merge "$work/shard.0" "$work/shard.0" "$work/shard.1" -o "$work/m3" 2> "$work/m3.err" > /dev/null
check "merge with a shard twice is refused" test $? -eq 2 -a ! -e "$work/m3"
"$vfsim" merge "$work/shard.0" "$work/shard.1" "$work/lhs" -o "$work/m4" 2> "$work/m4.err" > /dev/null
check "merge of another sweep's folder is refused" grep -q "a shard of another sweep" "$work/m4.err"
mkdir -p "$work/notours" && echo '{"shard": null}' > "$work/notours/sweep.json"
"$vfsim" merge "$work/notours" -o "$work/m5" 2> "$work/m5.err" > /dev/null
check "merge of a sweep.json vfsim did not write is bad input, nothing written" test $? -eq 2 -a ! -e "$work/m5"
check "it names the file" grep -q "notours/sweep.json: not a sweep.json vfsim wrote" "$work/m5.err"
"$vfsim" sweep "$short" "${full[@]}" --shard 3/3 -o "$work/s33" 2> "$work/s33.err" > /dev/null
check "--shard 3/3 is bad input" test $? -eq 2 -a ! -e "$work/s33"

# Provenance: the build's commit, the model's and the scenario's SHA-256.
summary="$work/whole/control.k_V=1__seed=1/summary.json"
check "summary.json: the scenario file's SHA-256" grep -q "\"scenario_sha256\": \"$(sha256sum < "$short" | cut -c1-64)\"" "$summary"
check "summary.json: the model's SHA-256" grep -q "\"model_sha256\": \"$(sha256sum < "$src/models/pa10.xml" | cut -c1-64)\"" "$summary"
check "summary.json: no tool, no tool checksum" grep -q '"tool_sha256": null' "$summary"
"$vfsim" run "$src/scenarios/examples/remote_centre.yaml" --set duration_s=0.1 -o "$work/tool" > /dev/null
check "summary.json: the tool's SHA-256" \
  grep -q "\"tool_sha256\": \"$(sha256sum < "$src/models/tools/pointer.xml" | cut -c1-64)\"" "$work/tool/summary.json"
# The code's commit: the last one of everything but results/ (cmake/build_info.cmake).
if commit=$(git -C "$src" log -1 --format=%H -- . ':(exclude)results' 2> /dev/null) && [[ -n $commit ]]; then
  check "summary.json: the build's git commit (the code's)" grep -qE "\"git_commit\": \"$commit(-dirty)?\"" "$summary"
  check "sweep.csv: the same, once, on its first line" \
    bash -c "head -1 '$work/whole/sweep.csv' | grep -qE '^# vfsim [0-9.]+ commit $commit(-dirty)?; scenario sha256 [0-9a-f]{64}; model sha256 [0-9a-f]{64}'"
fi
check "sweep.csv: provenance only once" test "$(grep -c '^#' "$work/whole/sweep.csv")" -eq 1

# The command line's frictions.
"$vfsim" --version > "$work/version.txt"
check "--version exits 0" test $? -eq 0
check "--version names the version and commit" grep -qE '^vfsim [0-9]+\.[0-9]+\.[0-9]+ \(commit ' "$work/version.txt"
"$vfsim" run "$short" -o /proc/vfsim-test 2> "$work/proc.err" > /dev/null
check "-o /proc/x is bad input (exit 2), not an internal error" test $? -eq 2
check "it names the flag and folder" grep -q -- "-o /proc/vfsim-test: cannot create the folder" "$work/proc.err"
"$vfsim" sweep "$short" --vary control.k_V=1 -o /proc/vfsim-test 2> /dev/null > /dev/null
check "sweep -o /proc/x likewise" test $? -eq 2
"$vfsim" run "$work/absent.yaml" 2> "$work/absent.err" > /dev/null
check "a missing scenario exits 2" test $? -eq 2
check "in vfsim's words" grep -q "^vfsim: $work/absent.yaml: no such file (allowed: " "$work/absent.err"
check "not CLI11's" bash -c "! grep -q 'File does not exist' '$work/absent.err'"
"$vfsim" reproduce --trials 2 -o "$work/rep" 2> "$work/rep.err" > /dev/null
check "reproduce --trials 2 is refused, not silently raised" test $? -eq 2 -a ! -e "$work/rep"
check "saying the report needs 5" grep -q "not in range 5 to 1000" "$work/rep.err"
"$vfsim" sweep --help > "$work/help.txt"
check "sweep --help shows --trials' default" grep -qE -- '--trials INT:INT in \[1 - 10000\]=1' "$work/help.txt"
check "sweep --help: -j defaults to the cores" grep -qE -- "-j,--jobs INT:INT in \[1 - 256\]=$(nproc)" "$work/help.txt"
check "reproduce --help: -j defaults to the cores" \
  bash -c "'$vfsim' reproduce --help | grep -qE -- '-j,--jobs INT:INT in \[1 - 256\]=$(nproc)'"

# A point that cannot be written (here a file-size limit, which binds root as
# it binds anyone; a full disk is the same error) stops the sweep with exit 1
# naming the file, after the running points finish; the others stay complete,
# the failed one has no summary.json, and --resume runs only it.
(trap '' XFSZ; ulimit -f 64; exec "$vfsim" sweep "$short" --vary duration_s=0.1,2 -j 2 -o "$work/full") \
  2> "$work/full.err" > /dev/null
check "a point that cannot write its ticks.csv: exit 1" test $? -eq 1
check "naming the file and why" grep -q "duration_s=2__seed=1/ticks.csv: cannot write (File too large)" "$work/full.err"
check "not as an internal error" bash -c "! grep -q 'internal error' '$work/full.err'"
check "the other point's folder is complete" grep -q '"status": "completed"' "$work/full/duration_s=0.1__seed=1/summary.json"
check "with its 20 ticks" test "$(grep -vc '^t,' "$work/full/duration_s=0.1__seed=1/ticks.csv")" -eq 20
check "the failed point has no summary" test ! -e "$work/full/duration_s=2__seed=1/summary.json"
"$vfsim" sweep "$short" --vary duration_s=0.1,2 -j 2 -o "$work/full" --resume 2> "$work/full2.err" > /dev/null
check "--resume then completes it" test $? -eq 0
check "running only the failed point" grep -q "resuming: 1 of 2 points completed already" "$work/full2.err"
check "whose ticks are whole (400)" test "$(grep -vc '^t,' "$work/full/duration_s=2__seed=1/ticks.csv")" -eq 400

echo "$passes passed, $fails failed"
exit $((fails > 0))
