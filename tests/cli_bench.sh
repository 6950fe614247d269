#!/usr/bin/env bash
# cli_bench.sh BUILD_DIR: smoke test of the step benchmark (solver/bench/bench_step.c) with a
# tiny repetition count: the checks pass, the table and the ratio lines are printed, the CSV
# is written; and of the clip benchmark (solver/bench/bench_bvh.c): its stages and target line.
# No timing is asserted (the numbers of a 20-call batch mean nothing).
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

# the clip benchmark (solver/bench/bench_bvh.c): the 1 MB clip is built, each stage timed and
# reported against the file read, the target line printed; a clip with no humanoid exits 1
BVH="$1/bench_bvh"
if [ -x "$BVH" ]; then
  "$BVH" --reps 2 > "$T/bvh.txt" 2>&1 || fail "bench_bvh: exit $?: $(cat "$T/bvh.txt")"
  grep -Eq "^bench_bvh: .*: 1\.[0-9]+ MB, 100 joints" "$T/bvh.txt" || fail "bench_bvh: the 1 MB clip line"
  for stage in "parse (ct_bvh_load)" "find the skeleton (ct_bvhskel_find)" "load and find" "coach set-up"; do
    grep -qF "  $stage" "$T/bvh.txt" || fail "bench_bvh: no line for $stage"
  done
  grep -Eq "^target: load and find the skeleton of a 1 MB clip in at most 50 ms: median [0-9.]+ ms \((met|missed)\)$" \
    "$T/bvh.txt" || fail "bench_bvh: the target line"
  printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n' > "$T/a.bvh"
  "$BVH" --clip "$T/a.bvh" --reps 1 > /dev/null 2>&1; [ $? -eq 1 ] || fail "bench_bvh: no humanoid: expected exit 1"
  "$BVH" --bogus > /dev/null 2>&1; [ $? -eq 2 ] || fail "bench_bvh: unknown option: expected exit 2"
else
  fail "$BVH not built"
fi

[ $fails -eq 0 ] && echo "cli_bench: all checks passed"
exit $fails
