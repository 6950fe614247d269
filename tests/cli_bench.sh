#!/usr/bin/env bash
# cli_bench.sh BUILD_DIR: smoke test of the step benchmark (solver/bench/bench_step.c) with a
# tiny repetition count: the checks pass, the table and the ratio lines are printed, the CSV
# is written. No timing is asserted (the numbers of a 20-call batch mean nothing).
set -uo pipefail
BENCH="$1/bench_step"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

[ -x "$BENCH" ] || { echo "FAIL: $BENCH not built" >&2; exit 1; }

"$BENCH" --reps 20 --batches 3 --csv "$T/bench.csv" > "$T/out.txt" 2> "$T/err.txt"
rc=$?
[ $rc -eq 0 ] || fail "exit $rc: $(cat "$T/err.txt")"

# the checks ran and passed
grep -q "^check: 6-row step, Jacobi vs LAPACKE backend: .*: ok$" "$T/out.txt" || fail "backend check line"
if grep -q "Orocos KDL not built in" "$T/out.txt"; then
  kdl=0
else
  kdl=1
  grep -q "^check: KDL Jacobian vs MuJoCo site Jacobian .*: ok$" "$T/out.txt" || fail "KDL Jacobian check line"
  [ "$(grep -c '^check: KDL pinv_nso vs ctu_solve .*: ok$' "$T/out.txt")" -eq 3 ] || fail "KDL solution check lines"
fi
grep -q "FAIL" "$T/out.txt" && fail "a check printed FAIL"

# the table: every case with a finite positive median
for c in mj_kinematics kin_jac scalar_step scalar_full six_step_jacobi six_step_lapack \
         six_full_jacobi six_full_lapack dgesvd; do
  grep -Eq "^$c +[0-9]+\.[0-9] " "$T/out.txt" || fail "table row $c"
done

# the ratio lines
for r in 'scalar_vs_kinematics' 'six_row_vs_kinematics\[jacobi\]' 'six_row_vs_kinematics\[lapack\]'; do
  grep -Eq "^ratio $r +=  *[0-9]+\.[0-9]+ " "$T/out.txt" || fail "ratio line $r"
done
if [ $kdl -eq 1 ]; then
  for r in 'scalar_vs_kdl' 'six_row_vs_kdl\[default\]' 'six_row_vs_kdl\[jacobi\]' 'six_row_vs_kdl\[lapack\]'; do
    grep -Eq "^ratio $r +=  *[0-9]+\.[0-9]+ .*target >= [0-9]+: (met|NOT met)$" "$T/out.txt" \
      || fail "ratio line $r"
  done
  grep -Eq "^kdl_six +[0-9]" "$T/out.txt" || fail "table row kdl_six"
fi

# the CSV: a header and one row per case
head -1 "$T/bench.csv" | grep -q "^case,median_cpu_ns," || fail "CSV header"
grep -q "^six_full_lapack,[0-9.]*,[0-9.]*,[0-9.]*,[0-9.]*,20,3$" "$T/bench.csv" || fail "CSV row"

# usage errors exit 2, --help exits 0
"$BENCH" --reps 0 > /dev/null 2>&1; [ $? -eq 2 ] || fail "--reps 0: expected exit 2"
"$BENCH" --bogus > /dev/null 2>&1; [ $? -eq 2 ] || fail "unknown option: expected exit 2"
"$BENCH" --help | grep -q -- "--csv FILE" || fail "--help does not document --csv"

[ $fails -eq 0 ] && echo "cli_bench: all checks passed"
exit $fails
