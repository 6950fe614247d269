#!/usr/bin/env bash
# cli_run_main.sh BUILD_DIR: scripts/run's output, on a sweep of two short walk runs: quiet by
# default (the sweep's progress, the modes' table, where the report is; the renders, the
# figures' table and the figures the sweep cannot give in OUTDIR/run.log and the report), all
# of it on the terminal with --verbose.
set -uo pipefail
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
[ "$(cd "$1" && pwd)" = "$(pwd)/build" ] || { echo "cli_run_main: skipped (scripts/run uses build/)"; exit 0; }

printf '%s\n' '{"name": "tiny", "base": {"experiment": "walk", "duration": 0.6,' \
  ' "walker": {"leg_scale": 1.05}, "coach": {"speed": 1.4},' \
  ' "correction": {"thickness": 0.02}, "output": {"trajectory": true}},' \
  ' "sweep": {"correction.mode": ["coach", "dissymmetric"]}}' > "$T/tiny.json"
CT_RUN_SKIP_SETUP=1 ./scripts/run "$T/tiny.json" "$T/out" > "$T/quiet.txt" 2>&1 \
  || fail "scripts/run: exit $? ($(tail -5 "$T/quiet.txt"))"
n=$(wc -l < "$T/quiet.txt")
[ "$n" -le 12 ] || fail "quiet: $n lines: $(cat "$T/quiet.txt")"
grep -qF "| mode |" "$T/quiet.txt" || fail "quiet: no modes' table"
grep -qF "scripts/run: the report is $T/out/report.html" "$T/quiet.txt" || fail "quiet: no report line"
grep -qF "figures: not made:" "$T/quiet.txt" && fail "quiet: the figures not made were listed"
grep -qF "not made for this sweep" "$T/quiet.txt" || fail "quiet: the figures not made not counted"
grep -qF " run " "$T/out/run.log" || fail "the log lacks the figures' run table"
grep -qF "scripts/renders:" "$T/quiet.txt" && fail "quiet: the renders' progress was printed"
[ -s "$T/out/report.md" ] || fail "no report"
grep -qF "figures: not made:" "$T/out/run.log" || fail "the log lacks the figures not made"
grep -qF "Not made:" "$T/out/report.md" || fail "the report lacks why figures were not made"
# --verbose: the same run, everything on the terminal
CT_RUN_SKIP_SETUP=1 ./scripts/run --verbose "$T/tiny.json" "$T/out" > "$T/verbose.txt" 2>&1 \
  || fail "scripts/run --verbose: exit $?"
grep -qF "figures: not made:" "$T/verbose.txt" || fail "--verbose: no figures not made"
[ "$(wc -l < "$T/verbose.txt")" -gt "$n" ] || fail "--verbose printed no more than quiet"
./scripts/run --bogus > /dev/null 2>&1 && fail "an unknown option was accepted"

if [ $fails -ne 0 ]; then
  echo "cli_run_main: $fails failure(s)" >&2
  exit 1
fi
echo "cli_run_main: ok ($n lines quiet)"
