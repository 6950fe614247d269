#!/usr/bin/env bash
# cli_layout.sh BUILD_DIR: the layout rules of docs/architecture.md hold on solver/ (layers
# include only their own or lower layers; no file over 600 lines, no function over 120; no
# circle of calls between files), and the prefix rule (ctu_ in math, ct_ elsewhere), and the
# checker itself catches a breach of each rule.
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
rm "$T/solver/include/ct/math/ct_x.h"
# a circle of three files (a -> b -> c -> a), and its break (c no longer calls a)
printf 'int ct_b(void);\nint ct_a(void) { return ct_b(); }\n' > "$T/solver/src/base/a.c"
printf 'int ct_c(void);\nint ct_b(void) { return ct_c(); }\n' > "$T/solver/src/base/b.c"
printf 'int ct_a(void);\nint ct_c(void) { return ct_a(); }\n' > "$T/solver/src/base/c.c"
"$PY" scripts/check_layout.py "$T" > "$T/o5" && fail "a circle of calls passed"
grep -q "a circle of calls between solver/src/base/a.c, solver/src/base/b.c, solver/src/base/c.c" \
  "$T/o5" || fail "circle: $(cat "$T/o5")"
printf 'static int ct_a(void) { return 1; }\nint ct_c(void) { return ct_a(); }\n' \
  > "$T/solver/src/base/c.c"   # a static function of its own is no call to a.c
"$PY" scripts/check_layout.py "$T" > "$T/o6" || fail "a chain without a circle refused: $(cat "$T/o6")"
echo "cli_layout: 7 passed, 0 failed"
