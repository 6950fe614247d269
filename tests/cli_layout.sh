#!/usr/bin/env bash
# cli_layout.sh BUILD_DIR: the layout rules of docs/architecture.md hold on solver/ (layers
# include only their own or lower layers; no file over 600 lines, no function over 120), and
# the prefix rule (ctu_ in math, ct_ elsewhere), and the checker itself catches a breach of
# each rule.
set -u
cd "$(dirname "$0")/.."
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
fail() { echo "cli_layout: FAIL: $*" >&2; exit 1; }
out=$("$PY" scripts/check_layout.py .) || fail "$out"
echo "$out" | tail -1
# the checker fails on a planted breach of each rule (in a scratch copy of solver/)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/solver/src/math" "$T/solver/src/base"
printf '#include "ct/walk/ct_walk.h"\nint f(void) { return 0; }\n' > "$T/solver/src/math/up.c"
"$PY" scripts/check_layout.py "$T" > "$T/o1" && fail "an upward include passed"
grep -q "layer math includes layer walk" "$T/o1" || fail "upward include: $(cat "$T/o1")"
rm "$T/solver/src/math/up.c"
{ echo "int g(void) {"; for i in $(seq 1 130); do echo "  int x$i = $i;"; done; echo "  return 0;"; echo "}"; } \
  > "$T/solver/src/base/long.c"
"$PY" scripts/check_layout.py "$T" > "$T/o2" && fail "a 133-line function passed"
grep -q "function of 133 lines" "$T/o2" || fail "long function: $(cat "$T/o2")"
{ for i in $(seq 1 601); do echo "int v$i;"; done; } > "$T/solver/src/base/long.c"
"$PY" scripts/check_layout.py "$T" > "$T/o3" && fail "a 601-line file passed"
grep -q "601 lines (at most 600)" "$T/o3" || fail "long file: $(cat "$T/o3")"
rm "$T/solver/src/base/long.c"
mkdir -p "$T/solver/include/ct/math"
printf 'double ct_norm(const double* v, int n);\n' > "$T/solver/include/ct/math/ct_x.h"
"$PY" scripts/check_layout.py "$T" > "$T/o4" && fail "a ct_ name in the math layer passed"
grep -q "ct_norm declared in layer math" "$T/o4" || fail "prefix: $(cat "$T/o4")"
echo "cli_layout: 5 passed, 0 failed"
