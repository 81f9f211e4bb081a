# Sourced by the command-line tests: a scratch folder removed on exit, and
# check "what" command...: the command must succeed; a tally for the end.
# Needs $1 = BUILD/vfsim, $2 = SOURCE_DIR.
set -u
vfsim=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
passes=0
check() {
  local what=$1; shift
  if "$@"; then echo "ok   $what"; passes=$((passes + 1)); else echo "FAIL $what"; fails=$((fails + 1)); fi
}
