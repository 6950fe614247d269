#!/usr/bin/env bash
# tests/cli_transition.sh BUILD_DIR: the `ct transition` subcommand (run from the repo root).
set -u
build=${1:?usage: bash tests/cli_transition.sh BUILD_DIR}
ct="$build/ct"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/cli_transition.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "cli_transition: FAIL: $*" >&2; fails=$((fails + 1)); }

[ -x "$ct" ] || { echo "cli_transition: no executable $ct" >&2; exit 1; }

# --help documents the grid
"$ct" transition --help >"$tmp/help" || fail "--help exit status $?"
grep -q -- "--grid N" "$tmp/help" || fail "--help does not document --grid"
grep -q "d,delta,f" "$tmp/help" || fail "--help does not give the CSV header"

# --grid 41 to a file: header + 41*41 rows
"$ct" transition --grid 41 -o "$tmp/grid.csv" || fail "--grid 41 -o exit status $?"
[ -f "$tmp/grid.csv" ] || fail "--grid 41 -o wrote no file"
[ "$(head -n 1 "$tmp/grid.csv")" = "d,delta,f" ] || fail "header is '$(head -n 1 "$tmp/grid.csv")'"
rows=$(wc -l <"$tmp/grid.csv")
[ "$rows" -eq $((41 * 41 + 1)) ] || fail "--grid 41 gave $rows lines, expected $((41 * 41 + 1))"
ls "$tmp" | grep -q '\.tmp\.' && fail "a temporary file was left beside the output"

# the same bytes on stdout
"$ct" transition --grid 41 >"$tmp/grid_stdout.csv" || fail "--grid 41 (stdout) exit status $?"
cmp -s "$tmp/grid.csv" "$tmp/grid_stdout.csv" || fail "stdout and -o outputs differ"

# the f column: the clamps at the four corners, values in [0,1], 0.5 at the centre of the step,
# monotone in delta for each d, 41 values of d, and every row equal to the clamped smoothstep
# of t = delta - d + 1 (the paper's cubic with the clamps of erratum 3)
awk -F, '
  BEGIN { prevd = -1 }
  NR == 1 { next }
  { n++
    if ($3 < 0 || $3 > 1) bad = bad " range@" NR
    if ($1 == 0 && $2 == -1 && $3 != 0) bad = bad " corner(0,-1)=" $3
    if ($1 == 0 && $2 == 1 && $3 != 1) bad = bad " corner(0,1)=" $3
    if ($1 == 1 && $2 == -1 && $3 != 0) bad = bad " corner(1,-1)=" $3
    if ($1 == 1 && $2 == 1 && $3 != 1) bad = bad " corner(1,1)=" $3
    if ($1 == 0.5 && $2 == 0 && ($3 < 0.5 - 1e-12 || $3 > 0.5 + 1e-12)) bad = bad " centre=" $3
    if ($1 == 0.5 && $2 == 0) centre = 1
    t = $2 - $1 + 1; e = t <= 0 ? 0 : (t >= 1 ? 1 : 3 * t * t - 2 * t * t * t)
    if ($3 - e > 1e-9 || e - $3 > 1e-9) { nbad++; if (nbad <= 3) bad = bad " f(" $1 "," $2 ")=" $3 "!=" e }
    if ($1 == prevd && $3 < prevf - 1e-12) bad = bad " decreasing@" NR
    if ($1 != prevd) nd++
    corners += ($1 == 0 || $1 == 1) && ($2 == -1 || $2 == 1)
    prevd = $1; prevf = $3 }
  END {
    if (corners != 4) bad = bad " corners_found=" corners
    if (!centre) bad = bad " no_centre_row"
    if (nd != 41) bad = bad " distinct_d=" nd
    if (bad != "") { print "f column:" bad; exit 1 } }' "$tmp/grid.csv" || fail "f column checks"

# bad N: usage error (exit 2), nothing written
for n in 0 1 -3 abc 2x "" 1002; do
  out="$tmp/bad_$n.csv"
  "$ct" transition --grid "$n" -o "$out" >"$tmp/bad.out" 2>"$tmp/bad.err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "--grid '$n' exit status $rc, expected 2"
  [ -e "$out" ] && fail "--grid '$n' wrote $out"
  [ -s "$tmp/bad.out" ] && fail "--grid '$n' wrote to stdout"
  [ -s "$tmp/bad.err" ] || fail "--grid '$n' gave no message"
done
"$ct" transition --grid >/dev/null 2>&1
[ $? -eq 2 ] || fail "--grid without N: expected exit 2"
ls "$tmp" | grep -q '^bad_.*\.csv' && fail "a bad grid left a file"

# an unwritable output path is a runtime error (exit 1)
"$ct" transition --grid 3 -o "$tmp/no/such/dir/g.csv" 2>/dev/null
[ $? -eq 1 ] || fail "unwritable -o: expected exit 1"

# one evaluation: every variable as name=value (floor, trainee halfway into a 2 cm zone)
"$ct" transition --ti 0 --thickness 0.02 --side +1 --xc 0.01 --xt 0.005 >"$tmp/pt" ||
  fail "point evaluation exit status $?"
for v in min max trans signe tg d D delta f goal dx violated; do
  grep -q "^$v=" "$tmp/pt" || fail "point evaluation does not print $v"
done
grep -qx "f=0.84375" "$tmp/pt" || fail "f at t = 0.75 is $(grep '^f=' "$tmp/pt"), expected 0.84375"
grep -qx "goal=0.01" "$tmp/pt" || fail "goal is $(grep '^goal=' "$tmp/pt"), expected 0.01"

# side -1 is the mirror image
"$ct" transition --ti 0 --thickness 0.02 --side -1 --xc -0.01 --xt -0.005 >"$tmp/pt_m" ||
  fail "side -1 exit status $?"
grep -qx "f=0.84375" "$tmp/pt_m" || fail "side -1 mirror f is $(grep '^f=' "$tmp/pt_m")"
grep -qx "goal=-0.01" "$tmp/pt_m" || fail "side -1 mirror goal is $(grep '^goal=' "$tmp/pt_m")"

# zero thickness: strict switch (trainee on the floor, coach at it -> held)
"$ct" transition --thickness 0 --xc 0 --xt 0 | grep -qx "f=1" || fail "strict switch held"
"$ct" transition --thickness 0 --xc 0.1 --xt 0 | grep -qx "f=0" || fail "strict switch released"

# equality: ambiguous band resolved by the trainee
"$ct" transition --target 0 --band 0.1 --thickness 0.04 --xc 0 --xt 0.09 >"$tmp/eq" ||
  fail "equality exit status $?"
grep -qx "selected=upper" "$tmp/eq" || fail "equality: trainee in the upper zone must select upper"
grep -qx "rule=2" "$tmp/eq" || fail "equality: rule 2 (trainee inside a zone) expected"

# bad definitions and options are usage errors
"$ct" transition --thickness -1 --xc 0 --xt 0 >/dev/null 2>&1
[ $? -eq 2 ] || fail "negative thickness: expected exit 2"
"$ct" transition --target 0 --band 0.01 --thickness 0.02 --xc 0 --xt 0 >/dev/null 2>&1
[ $? -eq 2 ] || fail "thickness > band: expected exit 2"
"$ct" transition --side 0 --xc 0 --xt 0 >/dev/null 2>&1
[ $? -eq 2 ] || fail "--side 0: expected exit 2"
"$ct" transition --xc nan --xt 0 >/dev/null 2>&1
[ $? -eq 2 ] || fail "--xc nan: expected exit 2"
"$ct" transition --bogus >/dev/null 2>&1
[ $? -eq 2 ] || fail "unknown option: expected exit 2"

if [ "$fails" -ne 0 ]; then
  echo "cli_transition: $fails failure(s)" >&2
  exit 1
fi
echo "cli_transition: all checks passed"
