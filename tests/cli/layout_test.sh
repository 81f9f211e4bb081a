#!/usr/bin/env bash
# The architecture as the layout states it: controller/ includes neither
# MuJoCo nor anything of sim/ or tools/; only sim/ and sim/render/ call
# MuJoCo (mj_, mjv_, mjr_, mju_ functions) or include its header, no other
# folder of the tree; sim/ includes nothing of tools/; every code folder is
# in a layer (or on top: tests, python, examples), and no layer includes one
# above it. And the
# build's compile lines do not name the checkout: only the two files that
# know where it is carry its path (a path in every file's -D flags would make
# each clone miss the compiler cache, tools/setup.sh).
# Usage: layout_test.sh VFSIM SOURCE_DIR (VFSIM: the build's program, in its build folder)
set -uo pipefail
root=$2
build=$(dirname "$1")
fail=0
report() {  # report WHAT HITS: ok when HITS is empty, else FAIL and the first hits
  if [[ -n $2 ]]; then
    echo "FAIL: $1"
    echo "$2" | head -20
    fail=1
  else
    echo "ok: $1"
  fi
}
check() {  # check WHAT PATTERN DIR...
  local what=$1 pattern=$2; shift 2
  report "$what" "$(grep -rnE --include='*.cc' --include='*.h' "$pattern" "$@" | grep -vE '^[^:]+:[0-9]+:\s*//')"
}
# The layers, bottom to top; each may include only its own folder and the
# layers below it. tests/, python/ and examples/ stand on top of all. The
# folders come from the tree: one that is in no layer fails until it is put
# in one, and the diagrams of tools/README.md and README.md name every layer.
layers=(controller sim sim/render tools/scenario tools/experiment tools/paper tools/live tools/vfsim)
mapfile -t folders < <(cd "$root" && find . -path ./.git -prune -o -path './build*' -prune -o \
  \( -name '*.cc' -o -name '*.h' \) -print | xargs -n1 dirname | sort -u | sed 's|^\./||')
((${#folders[@]} > 5)) || { echo "FAIL: found no code folders under $root"; fail=1; }
for dir in "${folders[@]}"; do
  case " ${layers[*]} " in *" $dir "*) continue ;; esac
  [[ $dir == tests || $dir == tests/* || $dir == python || $dir == examples/* ]] && continue
  echo "FAIL: $dir/ holds code and is in no layer (layout_test.sh, tools/README.md)"; fail=1
done
for dir in "${layers[@]}"; do
  for readme in tools/README.md README.md; do  # the program's diagram, and the front page's map
    grep -qE "^$dir/ " "$root/$readme" || { echo "FAIL: $readme's diagram has no row for $dir/"; fail=1; }
  done
done
check "controller/ includes no MuJoCo, sim/ or tools/ header" '#include [<"](mujoco|sim/|tools/)' "$root/controller"
# Only sim/ and sim/render/ call MuJoCo: every other folder of the tree,
# tests aside (they look into MuJoCo's data to check sim/).
for dir in "${folders[@]}"; do
  [[ $dir == sim || $dir == sim/render || $dir == tests || $dir == tests/* ]] && continue
  check "$dir/ calls no MuJoCo function (sim/ does)" '\bmj[a-z]?_[A-Za-z]+\(' "$root/$dir"
  check "$dir/ includes no MuJoCo header" '#include [<"]mujoco' "$root/$dir"
done
check "sim/ includes nothing of tools/" '#include "tools/' "$root/sim"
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
# No two files of a layer include each other (a header or source of each
# naming the other's header): a pair that does is one idea split in two, or
# two ideas tangled. Edges are file stem -> file stem within the folder.
include_edges() {  # include_edges DIR: "a b" for each file a.{h,cc} including DIR/b.h
  local dir=$1 f s
  for f in "$root/$dir"/*.h "$root/$dir"/*.cc; do
    [[ -f $f ]] || continue
    s=$(basename "${f%.*}")
    grep -oE "#include \"$dir/[A-Za-z0-9_]+\.h\"" "$f" | sed -E 's|.*/([A-Za-z0-9_]+)\.h"|\1|' |
      while read -r t; do [[ $t != "$s" ]] && echo "$s $t"; done
  done | sort -u
}
for dir in "${layers[@]}"; do
  report "$dir/: no two files include each other" \
    "$(include_edges "$dir" | awk '{ e[$1 " " $2] = 1 } END { for (k in e) { split(k, p, " "); if ((p[2] " " p[1]) in e && p[1] < p[2]) print p[1] " <-> " p[2] } }')"
done
# The pair check would find one: two scratch files that include each other.
pair_root=$(mktemp -d)
mkdir -p "$pair_root/x"
echo '#include "x/b.h"' > "$pair_root/x/a.cc"; echo '#include "x/a.h"' > "$pair_root/x/b.h"
if [[ -z $(root=$pair_root include_edges x | awk '{ e[$1 " " $2] = 1 } END { for (k in e) { split(k, p, " "); if ((p[2] " " p[1]) in e) print k } }') ]]; then
  echo "FAIL: the include-pair check finds nothing even in a pair made to include each other"; fail=1
fi
rm -rf "$pair_root"
# The check would find an upward include if there were one: paper's own includes experiment/.
if ! grep -rqE '#include "tools/experiment/' "$root/tools/paper"; then
  echo "FAIL: the include pattern finds nothing even in tools/paper"; fail=1
fi
# No program library holds more than about a third of the code.
total=$(cat "$root"/controller/*.{h,cc} "$root"/sim/*.{h,cc} "$root"/sim/render/*.{h,cc} "$root"/tools/*/*.{h,cc} 2>/dev/null | wc -l)
for dir in "${layers[@]}"; do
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
# The target-wide definitions of every compile line (CMake's flags.make, the
# Makefile generator's) hold no path of the checkout; the per-file ones of
# source_dir.cc and source_tree.cc do, which shows the check can find one.
flags=$(find "$build" -name flags.make)
if [[ -z $flags ]]; then
  echo "FAIL: no flags.make under $build (not a Makefile build?)"; fail=1
else
  report "no target's compile definitions name the checkout ($root: a target that does misses the cache in another clone)" \
    "$(grep -H '^CXX_DEFINES' $flags | grep -F "\"$root")"
  for f in source_dir.cc source_tree.cc; do
    if ! grep -h "$f.o_DEFINES" $flags | grep -qF "\"$root"; then
      echo "FAIL: $f's own definition of the checkout's path is not where the check looks"; fail=1
    fi
  done
fi
exit $fail
