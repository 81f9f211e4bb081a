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

# short_scenario DURATION_S AMPLITUDE_MM: writes $short ($work/short.yaml), a
# short autonomous run of one stroke along the default fixture.
short_scenario() {
  short="$work/short.yaml"
  printf 'duration_s: %s\ncontrol: {mode: autonomous}\nhand:\n  script:\n    - stroke: {amplitude_mm: %s, speed_mps: 0.04}\n' \
    "$1" "$2" > "$short"
}
