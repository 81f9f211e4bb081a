#!/usr/bin/env bash
# The architecture as the layout states it: controller/ includes neither
# MuJoCo nor anything of sim/ or tools/; only sim/ calls MuJoCo (mj_, mjv_,
# mjr_, mju_ functions), not tools/scenario, experiment, paper or vfsim;
# sim/ includes nothing of tools/.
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
# The check would find a call if there were one: the pattern matches sim/'s own.
if ! grep -rqE '\bmj[a-z]?_[A-Za-z]+\(' "$root/sim"; then
  echo "FAIL: the pattern finds no MuJoCo call even in sim/"; fail=1
fi
exit $fail
