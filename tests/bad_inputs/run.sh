#!/usr/bin/env bash
# tests/bad_inputs/run.sh BUILD_DIR [ID...]: the table of bad inputs (cases.sh), one row per
# case: each row makes its input in a fresh directory, runs one command, and is checked for
#   - the exit code and a fragment of the message (stdout and stderr together);
#   - no output left: the directory holds exactly what the row's setup made (unless the row
#     says --leaves and checks what is left itself with --check);
#   - at most 1 GiB of memory (peak RSS) and 10 s before the error, in a build without
#     sanitizers (under ASan only a generous time-out: its shadow memory is not the program's);
#   - with --vg, no error of valgrind's memcheck (uninitialised reads among them), when
#     valgrind is installed and the build has no sanitizers.
# Rows: tests/bad_inputs/cases.sh; the classes and their handling: docs/reliability.md.
# Prints one line per failed row and "bad_inputs: N passed, N failed".
set -uo pipefail
BUILD=$(cd "$1" && pwd)
shift
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
CT="$BUILD/ct"
C="$ROOT/../shared/data/mocap/cmu_02_01_walk_mb.bvh"
[ -x "$CT" ] || { echo "bad_inputs: no $CT" >&2; exit 2; }
[ -f "$C" ] || { echo "bad_inputs: no $C (../shared beside the repository)" >&2; exit 2; }
C=$(cd "$(dirname "$C")" && pwd)/$(basename "$C")
ONLY=("$@")
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/bin"
ln -s "$CT" "$T/bin/ct"
FIGURES="$ROOT/scripts/figures"
ASAN=0
grep -q 'CT_SANITIZE:BOOL=ON' "$BUILD/CMakeCache.txt" 2>/dev/null && ASAN=1
VALGRIND=""
[ $ASAN -eq 0 ] && command -v valgrind >/dev/null && VALGRIND=$(command -v valgrind)
TIME_LIMIT=10
[ $ASAN -eq 1 ] && TIME_LIMIT=120
MEM_LIMIT_KB=1048576
passed=0
failed=0
max_mem=0; max_mem_id=""; max_secs=0; max_secs_id=""

# ---------------------------------------------------------------- helpers for the rows
# the shared clip with its Frame Time line replaced
clip_ft() { sed "s/^Frame Time:.*/Frame Time: $1/" "$C"; }
# a walk config on a BVH clip (absolute path), with more members of the root: walk_cfg BVH [JSON]
walk_cfg() {
  printf '{"experiment": "walk", "coach": {"source": "bvh", "bvh": "%s"}%s}\n' "$1" "${2:+, $2}"
}
# a sweep of the selftest experiment over "a" (fast, no model): sweep_cfg BASE_EXTRA LIST
sweep_cfg() {
  printf '{"base": {"experiment": "selftest"%s}, "sweep": {"a": %s}}\n' "${1:+, $1}" "${2:-[1, 2]}"
}
# text nested N levels deep in arrays, as a config's value
deep_json() { /usr/bin/python3 -c "import sys; n=int(sys.argv[1]); print('{\"experiment\": \"selftest\", \"a\": ' + '['*n + ']'*n + '}')" "$1"; }

listing() { (cd "$1" && find . -mindepth 1 | LC_ALL=C sort); }

# row ID EXIT FRAGMENT SETUP COMMAND [--vg] [--leaves] [--check EXPR]
row() {
  local id=$1 want=$2 frag=$3 setup=$4 cmd=$5 vg=0 leaves=0 check=""
  shift 5
  while [ $# -gt 0 ]; do
    case $1 in
      --vg) vg=1 ;;
      --leaves) leaves=1 ;;
      --check) check=$2; shift ;;
      *) echo "bad_inputs: row $id: unknown option $1" >&2; exit 2 ;;
    esac
    shift
  done
  if [ ${#ONLY[@]} -gt 0 ] && [[ " ${ONLY[*]} " != *" $id "* ]]; then return; fi
  local d="$T/$id" rc why="" mem secs out
  mkdir -p "$d"
  (cd "$d" && export C CT FIGURES ROOT PATH="$T/bin:$PATH" && eval "$setup") > "$d.setup" 2>&1 ||
    { echo "FAIL $id: setup failed: $(head -c 300 "$d.setup")"; failed=$((failed + 1)); return; }
  listing "$d" > "$d.before"
  (cd "$d" && PATH="$T/bin:$PATH" C="$C" FIGURES="$FIGURES" CT="$CT" ROOT="$ROOT" \
     timeout -k 5 "$TIME_LIMIT" /usr/bin/time -f '%M %e' -o "$d.time" bash -c "$cmd") \
     > "$d.out" 2>&1 < /dev/null
  rc=$?
  out=$(head -c 2000 "$d.out")
  read -r mem secs < <(tail -n 1 "$d.time" 2>/dev/null || echo "0 0")
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then why="timed out after $TIME_LIMIT s"
  elif [ "$rc" != "$want" ]; then why="exit $rc, expected $want"
  elif ! grep -qF -- "$frag" "$d.out"; then why="the output lacks '$frag'"
  elif [ $ASAN -eq 0 ] && [ "${mem:-0}" -gt $MEM_LIMIT_KB ]; then why="peak RSS ${mem} kB > 1 GiB"
  fi
  if [ -z "$why" ] && [ $leaves -eq 0 ]; then
    listing "$d" > "$d.after"
    diff -q "$d.before" "$d.after" >/dev/null ||
      why="left output behind: $(diff "$d.before" "$d.after" | grep '^>' | head -3 | tr '\n' ' ')"
  fi
  if [ -z "$why" ] && [ -n "$check" ]; then
    (cd "$d" && eval "$check") > "$d.check" 2>&1 || why="check '$check' failed: $(head -c 300 "$d.check")"
  fi
  if [ -z "$why" ] && [ $vg -eq 1 ] && [ -n "$VALGRIND" ]; then
    (cd "$d" && PATH="$T/bin:$PATH" C="$C" timeout 300 "$VALGRIND" -q --error-exitcode=99 \
       --track-origins=yes --trace-children=yes bash -c "$cmd") > "$d.vg" 2>&1 < /dev/null
    [ $? -eq 99 ] && why="valgrind: $(grep -m 3 '==[0-9]*==' "$d.vg" | tr '\n' ' ')"
    # valgrind ran the command again: what it wrote is not the row's
  fi
  if [ "${mem:-0}" -gt "$max_mem" ]; then max_mem=$mem; max_mem_id=$id; fi
  if awk -v a="${secs:-0}" -v b="$max_secs" 'BEGIN { exit !(a > b) }'; then max_secs=$secs; max_secs_id=$id; fi
  if [ -z "$why" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL $id: $why"
    echo "    output: ${out:0:600}"
  fi
}

. "$(dirname "$0")/cases.sh"

echo "largest peak RSS: $((max_mem / 1024)) MiB ($max_mem_id); longest: $max_secs s ($max_secs_id)"
echo "bad_inputs: $passed passed, $failed failed"
[ $failed -eq 0 ]
