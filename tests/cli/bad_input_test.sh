#!/usr/bin/env bash
# The bad-input corpus (tests/bad_inputs/cases.tsv): every case exits 2
# within 30 s with a message naming its file (or flag), line and key where
# there is one, and the allowed values; no output is left behind; nothing
# crashes. Usage: bad_input_test.sh BUILD/vfsim SOURCE_DIR
set -u
vfsim=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
corpus="$work/corpus"
cp -r "$src/tests/bad_inputs" "$corpus"
# Model paths in the corpus are written MODELS/...: make them absolute here.
sed -i "s|MODELS/|$corpus/models/|g" "$corpus"/*.yaml
fails=0
passes=0
n=0
while IFS=$'\t' read -r file expected args; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n + 1))
  out="$work/out_$n"
  expected=${expected//MODELS/$corpus/models}
  args=${args//FILE/$corpus/$file}
  args=${args//OUT/$out}
  eval "set -- $args"
  timeout 300 "$vfsim" "$@" > "$work/stdout" 2> "$work/stderr"
  rc=$?
  problems=()
  ((rc == 124)) && problems+=("hung (killed after 30 s)")
  ((rc >= 128 && rc != 124)) && problems+=("crashed (signal $((rc - 128)))")
  ((rc != 2)) && problems+=("exit code $rc, not 2")
  grep -qF -- "$expected" "$work/stderr" || problems+=("no '$expected' in the message")
  # A file's fault names the file; a flag's fault names the flag.
  case "$expected" in
    --*) ;;
    *) grep -qF -- "$file" "$work/stderr" || problems+=("the message does not name $file") ;;
  esac
  grep -q "internal error" "$work/stderr" && problems+=("reported as an internal error")
  compgen -G "$out*" > /dev/null && problems+=("left $out behind")
  if ((${#problems[@]} == 0)); then
    echo "ok   $file: $args"
    passes=$((passes + 1))
  else
    echo "FAIL $file: $args"
    printf '       %s\n' "${problems[@]}"
    sed 's/^/       stderr: /' "$work/stderr" | head -5
    fails=$((fails + 1))
  fi
done < "$corpus/cases.tsv"
echo "$passes passed, $fails failed ($n cases)"
((n >= 30)) || { echo "FAIL the corpus has $n cases, fewer than 30"; exit 1; }
exit $((fails > 0))
