#!/usr/bin/env bash
# cli_sweep.sh BUILD_DIR: `ct sweep` on the selftest experiment: a 3x4 product on 2 workers,
# resume after SIGINT (byte-identical metrics.json), a bad list value caught before any run,
# shards sharing one directory (--shard K/N, --merge, scripts/sweep-shards).
set -uo pipefail
CT="$1/ct"
T=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# ---------------------------------------------------------------- a 3 x 4 sweep, -j 2
cat > "$T/exp.json" <<'JSON'
{"name": "grid", "base": {"experiment": "selftest", "c": 0.5},
 "sweep": {"a": [1, 2.5, -3], "b": [10, 20, 30, 0.125]}}
JSON
"$CT" sweep "$T/exp.json" -o "$T/grid" -j 2 > "$T/grid.out" 2> "$T/grid.err" || fail "sweep: exit $?"
grep -q "12 runs: 12 done, 0 skipped, 0 failed" "$T/grid.out" || fail "summary: $(cat "$T/grid.out")"
n=$(ls "$T"/grid/runs/*/run.json 2> /dev/null | wc -l)
[ "$n" -eq 12 ] || fail "$n run.json files, expected 12"
cmp -s "$T/exp.json" "$T/grid/sweep.json" || fail "sweep.json is not a copy of the config"
[ "$(wc -l < "$T/grid/summary.csv")" -eq 13 ] || fail "summary.csv: $(wc -l < "$T/grid/summary.csv") lines"
python3 - "$T/grid" <<'PY' || fail "metrics.json / summary.csv content"
import csv, json, sys
d = sys.argv[1]
m = json.load(open(d + "/metrics.json"))
assert m["name"] == "grid"
A, B = [1, 2.5, -3], [10, 20, 30, 0.125]
assert len(m["runs"]) == 12
rows = list(csv.reader(open(d + "/summary.csv")))
assert rows[0] == ["id", "a", "b", "value"], rows[0]
for i, r in enumerate(m["runs"]):
    a, b = A[i // 4], B[i % 4]
    assert r["id"].startswith("%04d-a=" % i), r["id"]
    assert r["params"] == {"a": a, "b": b}, r
    assert r["config"]["a"] == a and r["config"]["b"] == b and r["config"]["sleep_s"] == 0
    assert abs(r["metrics"]["value"] - (a * b + 0.5)) < 1e-12
    row = rows[i + 1]
    assert row[0] == r["id"] and float(row[1]) == a and float(row[2]) == b, row
    assert row[3] == "%.6g" % (a * b + 0.5), row
assert m["runs"][4]["id"] == "0004-a=2.5-b=10", m["runs"][4]["id"]
PY
# again: nothing to do
"$CT" sweep "$T/exp.json" -o "$T/grid" -j 2 -q > "$T/again.out" 2> "$T/again.err" || fail "rerun: exit $?"
grep -q "0 done, 12 skipped, 0 failed" "$T/again.out" || fail "rerun: $(cat "$T/again.out")"
[ ! -s "$T/again.err" ] || fail "--quiet printed progress: $(cat "$T/again.err")"

# ---------------------------------------------------------------- interrupted, then resumed
cat > "$T/slow.json" <<'JSON'
{"name": "slow", "base": {"experiment": "selftest", "sleep_s": 0.25},
 "sweep": {"a": [1, 2, 3], "b": [4, 5, 6, 7]}}
JSON
"$CT" sweep "$T/slow.json" -o "$T/ref" -j 2 -q > /dev/null || fail "reference sweep: exit $?"
"$CT" sweep "$T/slow.json" -o "$T/resume" -j 2 > "$T/int.out" 2> "$T/int.err" &
pid=$!
pids+=("$pid")
# interrupt once the first results are there (at most 10 s)
for _ in $(seq 100); do
  ls "$T"/resume/runs/*/run.json > /dev/null 2>&1 && break
  sleep 0.1
done
sleep 0.1
kill -INT "$pid"
wait "$pid"
rc=$?
[ $rc -eq 130 ] || fail "interrupted sweep: exit $rc, expected 130 (SIGINT)"
finished=$(ls "$T"/resume/runs/*/run.json 2> /dev/null | wc -l)
[ "$finished" -ge 1 ] && [ "$finished" -lt 12 ] || fail "$finished runs finished before the interruption"
[ ! -e "$T/resume/metrics.json" ] || fail "an interrupted sweep wrote metrics.json"
leftovers=$(find "$T/resume" -name '*.tmp.*' | wc -l)
[ "$leftovers" -eq 0 ] || fail "$leftovers temporary files left after the interruption"
grep -q "interrupted" "$T/int.out" || fail "no interruption summary: $(cat "$T/int.out")"
"$CT" sweep "$T/slow.json" -o "$T/resume" -j 2 -q > "$T/res.out" || fail "resumed sweep: exit $?"
grep -q "12 runs: $((12 - finished)) done, $finished skipped, 0 failed" "$T/res.out" ||
  fail "resumed summary '$(cat "$T/res.out")', expected $finished skipped"
cmp -s "$T/ref/metrics.json" "$T/resume/metrics.json" || fail "resumed metrics.json differs"
cmp -s "$T/ref/summary.csv" "$T/resume/summary.csv" || fail "resumed summary.csv differs"

# ---------------------------------------------------------------- errors before any run
cat > "$T/bad.json" <<'JSON'
{"name": "bad", "base": {"experiment": "selftest"},
 "sweep": {"a": [1, 2], "sleep_s": [0, 0.5, 100]}}
JSON
"$CT" sweep "$T/bad.json" -o "$T/bad" -j 2 2> "$T/bad.err"
rc=$?
[ $rc -eq 1 ] || fail "bad list value: exit $rc, expected 1"
grep -qF 'bad.json: $.sweep.sleep_s[2]: 100 is out of range' "$T/bad.err" || fail "bad value: $(cat "$T/bad.err")"
[ ! -e "$T/bad" ] || fail "bad list value: the output directory was written"
printf '{"base": {"experiment": "selftest"}, "sweep": {"a": []}}' > "$T/empty.json"
"$CT" sweep "$T/empty.json" -o "$T/empty" 2> "$T/empty.err"
[ $? -eq 1 ] || fail "empty list: expected exit 1"
grep -qF 'empty.json: $.sweep.a: expected a non-empty list' "$T/empty.err" || fail "empty list: $(cat "$T/empty.err")"
printf '{"base": {"experiment": "selftest"},\n "sweep": {"a": [1, 2}}' > "$T/syntax.json"
"$CT" sweep "$T/syntax.json" -o "$T/syntax" 2> "$T/syntax.err"
[ $? -eq 1 ] || fail "syntax error: expected exit 1"
grep -qF 'syntax.json: line 2, column' "$T/syntax.err" || fail "syntax error: $(cat "$T/syntax.err")"
[ ! -e "$T/syntax" ] && [ ! -e "$T/empty" ] || fail "an output directory was written on a config error"

# ---------------------------------------------------------------- shards sharing one directory
# one after the other: no metrics.json before the last, --merge names the missing runs
"$CT" sweep "$T/exp.json" -o "$T/sh" --shard 1/3 -j 1 -q > "$T/sh1.out" || fail "shard 1/3: exit $?"
"$CT" sweep "$T/exp.json" -o "$T/sh" --shard 2/3 -j 2 -q > "$T/sh2.out" || fail "shard 2/3: exit $?"
grep -qF "shard 1/3 (runs i % 3 == 0): 4 of 12 runs: 4 done, 0 skipped, 0 failed" "$T/sh1.out" ||
  fail "shard 1/3 summary: $(cat "$T/sh1.out")"
grep -qF "8 of 12 runs remain" "$T/sh1.out" || fail "shard 1/3 remaining: $(cat "$T/sh1.out")"
grep -qF "4 of 12 runs remain: metrics.json not written" "$T/sh2.out" || fail "shard 2/3: $(cat "$T/sh2.out")"
[ ! -e "$T/sh/metrics.json" ] && [ ! -e "$T/sh/summary.csv" ] || fail "2 of 3 shards wrote the results"
[ -e "$T/sh/runs/0001-a=1-b=20/run.json" ] && [ ! -e "$T/sh/runs/0002-a=1-b=30" ] ||
  fail "shards 1/3 and 2/3 did not run exactly runs i % 3 == 0 and 1"
"$CT" sweep "$T/exp.json" -o "$T/sh" --merge > /dev/null 2> "$T/merge1.err"
rc=$?
[ $rc -eq 1 ] || fail "--merge of an unfinished sweep: exit $rc, expected 1"
grep -qF "4 of 12 runs not finished: 0002-a=1-b=30, 0005-a=2.5-b=20, 0008-a=-3-b=10," "$T/merge1.err" ||
  fail "--merge message: $(cat "$T/merge1.err")"
[ ! -e "$T/sh/metrics.json" ] || fail "--merge of an unfinished sweep wrote metrics.json"
"$CT" sweep "$T/exp.json" -o "$T/sh" --shard 3/3 -q > "$T/sh3.out" || fail "shard 3/3: exit $?"
grep -qF "all 12 runs finished: metrics.json and summary.csv written" "$T/sh3.out" ||
  fail "last shard: $(cat "$T/sh3.out")"
cmp -s "$T/grid/metrics.json" "$T/sh/metrics.json" || fail "sharded metrics.json differs from the unsharded one"
cmp -s "$T/grid/summary.csv" "$T/sh/summary.csv" || fail "sharded summary.csv differs"
rm "$T/sh/metrics.json" "$T/sh/summary.csv"
"$CT" sweep "$T/exp.json" -o "$T/sh" --merge > "$T/merge2.out" || fail "--merge of a finished sweep: exit $?"
cmp -s "$T/grid/metrics.json" "$T/sh/metrics.json" || fail "merged metrics.json differs"
cmp -s "$T/grid/summary.csv" "$T/sh/summary.csv" || fail "merged summary.csv differs"
# two writers of metrics.json at the same moment: the same complete bytes, no temporary file left
for _ in 1 2 3; do
  "$CT" sweep "$T/exp.json" -o "$T/sh" --merge > /dev/null & p1=$!
  "$CT" sweep "$T/exp.json" -o "$T/sh" --merge > /dev/null & p2=$!
  wait $p1 || fail "concurrent --merge: exit $?"
  wait $p2 || fail "concurrent --merge: exit $?"
  cmp -s "$T/grid/metrics.json" "$T/sh/metrics.json" || fail "concurrent --merge: metrics.json differs"
done
[ "$(find "$T/sh" -name '*.tmp.*' | wc -l)" -eq 0 ] || fail "temporary files left by the shards"
# two shards at the same time (each run 0.25 s), then the third
"$CT" sweep "$T/slow.json" -o "$T/csh" --shard 2/3 -j 1 -q > "$T/c2.out" & p2=$!
"$CT" sweep "$T/slow.json" -o "$T/csh" --shard 1/3 -j 1 -q > "$T/c1.out" & p1=$!
pids+=("$p1" "$p2")
wait $p1 || fail "concurrent shard 1/3: exit $?"
wait $p2 || fail "concurrent shard 2/3: exit $?"
[ ! -e "$T/csh/metrics.json" ] || fail "2 concurrent shards of 3 wrote metrics.json"
"$CT" sweep "$T/slow.json" -o "$T/csh" --shard 3/3 -j 2 -q > /dev/null || fail "shard 3/3 after the concurrent ones: exit $?"
cmp -s "$T/ref/metrics.json" "$T/csh/metrics.json" || fail "concurrent shards: metrics.json differs"
cmp -s "$T/ref/summary.csv" "$T/csh/summary.csv" || fail "concurrent shards: summary.csv differs"
# scripts/sweep-shards: the commands for a job array, and all three shards at once here
SS="$(dirname "$0")/../scripts/sweep-shards"
ss() { env -u CT bash "$SS" "$@"; }
ss "$T/exp.json" "$T/ss" 3 --print > "$T/ss.print" || fail "sweep-shards --print: exit $?"
[ "$(wc -l < "$T/ss.print")" -eq 3 ] && grep -qF "build/ct sweep $T/exp.json -o $T/ss --shard 2/3" "$T/ss.print" ||
  fail "sweep-shards --print: $(cat "$T/ss.print")"
ss "$T/exp.json" "$T/ss" 3 --ct "$CT" -j 1 -q > "$T/ss.out" || fail "sweep-shards: exit $?"
[ "$(grep -c "all 12 runs finished" "$T/ss.out")" -ge 1 ] || fail "sweep-shards: no shard completed the sweep"
cmp -s "$T/grid/metrics.json" "$T/ss/metrics.json" || fail "sweep-shards: metrics.json differs"
# --dry-run lists the shard's runs
[ "$("$CT" sweep "$T/exp.json" --dry-run --shard 2/3 | tr '\n' ' ')" = \
  "0001-a=1-b=20 0004-a=2.5-b=10 0007-a=2.5-b=0.125 0010-a=-3-b=30 " ] || fail "--dry-run --shard 2/3"

# ---------------------------------------------------------------- usage
for s in 0/3 4/3 1/0 3 x/3 1/3x -1/3 ""; do
  "$CT" sweep "$T/exp.json" -o "$T/x" --shard "$s" 2> "$T/shard.err"
  rc=$?
  [ $rc -eq 2 ] || fail "--shard '$s': exit $rc, expected 2"
  grep -qF -- "--shard needs K/N with 1 <= K <= N (got '$s')" "$T/shard.err" || fail "--shard '$s': $(cat "$T/shard.err")"
done
"$CT" sweep "$T/exp.json" -o "$T/x" --shard 2> /dev/null; [ $? -eq 2 ] || fail "--shard alone: expected exit 2"
"$CT" sweep "$T/exp.json" -o "$T/x" --merge --shard 1/2 2> /dev/null; [ $? -eq 2 ] || fail "--merge --shard: expected exit 2"
"$CT" sweep "$T/exp.json" --merge 2> /dev/null; [ $? -eq 2 ] || fail "--merge without -o: expected exit 2"
[ ! -e "$T/x" ] || fail "a usage error wrote the output directory"
"$CT" sweep "$T/exp.json" -o "$T/x" -j 0 2> /dev/null; [ $? -eq 2 ] || fail "-j 0: expected exit 2"
"$CT" sweep "$T/exp.json" 2> /dev/null; [ $? -eq 2 ] || fail "no -o: expected exit 2"
[ "$("$CT" sweep "$T/exp.json" --dry-run | wc -l)" -eq 12 ] || fail "--dry-run does not list 12 runs"
"$CT" sweep --help | grep -q -- "-j, --jobs N" || fail "--help does not document -j"

[ $fails -eq 0 ] && echo "cli_sweep: all checks passed"
exit $fails
