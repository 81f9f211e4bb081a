#!/usr/bin/env bash
# The architecture as the layout states it: controller/ includes neither
# MuJoCo nor anything of sim/ or tools/; only sim/ calls MuJoCo (mj_, mjv_,
# mjr_, mju_ functions), not tools/scenario, experiment, paper or vfsim;
# sim/ includes nothing of tools/; no layer includes one above it.
# Usage: layout_test.sh VFSIM SOURCE_DIR (VFSIM unused)
set -uo pipefail
root=$2
fail=0
check() {  # check WHAT PATTERN DIR...
  local what=$1 pattern=$2; shift 2
  local hits
  hits=$(grep -rnE --include='*.cc' --include='*.h' "$pattern" "$@" | grep -vE '^[^:]+:[0-9]+:\s*//')
  if [[ -n $hits ]]; then
    echo "FAIL: $what"
    echo "$hits" | head -20
    fail=1
  else
    echo "ok: $what"
  fi
}
check "controller/ includes no MuJoCo, sim/ or tools/ header" '#include [<"](mujoco|sim/|tools/)' "$root/controller"
check "controller/ calls no MuJoCo function" '\bmj[a-z]?_[A-Za-z]+\(' "$root/controller"
for dir in scenario experiment paper vfsim; do
  check "tools/$dir/ calls no MuJoCo function (sim/ does)" '\bmj[a-z]?_[A-Za-z]+\(' "$root/tools/$dir"
  check "tools/$dir/ includes no MuJoCo header" '#include [<"]mujoco' "$root/tools/$dir"
done
check "sim/ includes nothing of tools/" '#include "tools/' "$root/sim"
# The layers, bottom to top; each may include only its own folder and the
# layers below it (tests/, python/ and examples/ stand on top of all).
layers=(controller sim sim/render tools/scenario tools/experiment tools/paper tools/vfsim)
for ((i = 0; i < ${#layers[@]}; ++i)); do
  dir=${layers[$i]}
  above=()
  for ((k = i + 1; k < ${#layers[@]}; ++k)); do above+=("${layers[$k]}"); done
  ((${#above[@]})) || continue
  pattern="#include \"($(IFS='|'; echo "${above[*]}"))/"
  # sim/'s own files only (sim/render/ is a layer of its own above it)
  if [[ $dir == sim ]]; then where=("$root"/sim/*.h "$root"/sim/*.cc); else where=("$root/$dir"); fi
  check "$dir/ includes nothing of the layers above it (${above[*]})" "$pattern" "${where[@]}"
done
# The check would find an upward include if there were one: paper's own includes experiment/.
if ! grep -rqE '#include "tools/experiment/' "$root/tools/paper"; then
  echo "FAIL: the include pattern finds nothing even in tools/paper"; fail=1
fi
# No program library holds more than about a third of the code.
total=$(cat "$root"/controller/*.{h,cc} "$root"/sim/*.{h,cc} "$root"/sim/render/*.{h,cc} "$root"/tools/*/*.{h,cc} 2>/dev/null | wc -l)
for dir in controller sim sim/render tools/scenario tools/experiment tools/paper tools/vfsim; do
  n=$(cat "$root/$dir"/*.h "$root/$dir"/*.cc 2>/dev/null | wc -l)
  if ((n * 100 > total * 36)); then
    echo "FAIL: $dir/ holds $n of $total lines, more than a third"; fail=1
  else
    echo "ok: $dir/ holds $n of $total lines"
  fi
done
# The check would find a call if there were one: the pattern matches sim/'s own.
if ! grep -rqE '\bmj[a-z]?_[A-Za-z]+\(' "$root/sim"; then
  echo "FAIL: the pattern finds no MuJoCo call even in sim/"; fail=1
fi
exit $fail
