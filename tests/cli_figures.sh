#!/usr/bin/env bash
# cli_figures.sh BUILD_DIR: scripts/figures on a tiny sweep run without trajectories (2 speeds x
# 2 zone thicknesses x the five modes, 2.5 s each): every figure is written and is a PNG, the
# replayed runs give the sweep's metrics, the report links only files that exist, the data of
# Fig. 4 is `ct transition --grid 41`'s output, a second invocation reuses the replays, --only
# and --select; a one-setting sweep with trajectories gets its trajectory figures without
# replays and no maps (with the reason in the report); a directory without metrics.json is
# refused. Fig. 6 is drawn from the data (--render never: no X server needed).
set -uo pipefail
CT="$1/ct"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# check_report DIR: every link of DIR/report.md names a file that exists and is not empty
check_report() {
  python3 - "$1" <<'PY'
import os, re, sys
d = sys.argv[1]
text = open(os.path.join(d, "report.md")).read()
links = re.findall(r"\]\(([^)]+)\)", text)
assert links, "no links in report.md"
for l in links:
    assert not l.startswith(("http:", "https:", "/")), l
    p = os.path.join(d, l)
    assert os.path.isfile(p) and os.path.getsize(p) > 0, "report links a missing file: " + l
print(len(links))
PY
}

# ---------------------------------------------------------------- a tiny speed x thickness sweep
cat > "$T/tiny.json" <<'JSON'
{"name": "tiny", "description": "two speeds, two zone thicknesses, five modes, no trajectories",
 "base": {"experiment": "walk", "duration": 2.5, "fps": 100, "walker": {"leg_scale": 1.05},
          "coach": {"source": "boulic"}, "output": {"trajectory": false}},
 "sweep": {"coach.speed": [1.1, 1.5], "correction.thickness": [0, 0.02],
           "correction.mode": ["coach", "loop", "none", "symmetric", "dissymmetric"]}}
JSON
"$CT" sweep "$T/tiny.json" -o "$T/tiny" -j 2 -q > /dev/null 2> "$T/sweep.err" \
  || fail "sweep: exit $? ($(cat "$T/sweep.err"))"
./scripts/figures "$T/tiny" --ct "$CT" --render never --quiet > "$T/fig.out" 2> "$T/fig.err" \
  || fail "figures: exit $? ($(cat "$T/fig.err"))"
for f in artifacts fig1_correction_loop fig2_transition_zone fig3_transition_variables \
         fig4_transition_surface fig5_automaton fig6_foot_points sweep_penetration \
         sweep_liftoff sweep_touchdown sweep_fidelity; do
  p="$T/tiny/figures/$f.png"
  if [ ! -s "$p" ]; then
    fail "$f.png missing or empty"
  elif [ "$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
    fail "$f.png is not a PNG"
  fi
  grep -qF "](figures/$f.png)" "$T/tiny/report.md" || fail "report.md does not embed $f.png"
done
! grep -q "Not made" "$T/tiny/report.md" || fail "report: $(grep "Not made" "$T/tiny/report.md")"
n=$(check_report "$T/tiny") || fail "tiny report links"
[ "${n:-0}" -ge 12 ] || fail "report.md has ${n:-0} links, expected at least 12"
grep -q "^# tiny$" "$T/tiny/report.md" || fail "report title"
grep -qF "two speeds, two zone thicknesses" "$T/tiny/report.md" || fail "report description"
grep -qF "| run | speed | thickness | mode |" "$T/tiny/report.md" || fail "summary table header"
[ "$(grep -c '^| 00[0-9][0-9] |' "$T/tiny/report.md")" -eq 20 ] || fail "summary table rows"
cmp -s "$T/tiny/summary.md" <(sed -n '/^## Summary table/,$p' "$T/tiny/report.md" | sed '1,2d') \
  || fail "summary.md is not the report's table"
# Fig. 4 plots exactly what `ct transition --grid 41` writes
"$CT" transition --grid 41 > "$T/grid41.csv" || fail "ct transition: exit $?"
cmp -s "$T/grid41.csv" "$T/tiny/figure-data/transition_grid41.csv" \
  || fail "figure-data/transition_grid41.csv differs from ct transition --grid 41"
# the runs of the trajectory figures were replayed (the middle values: 1.5 m/s, 2 cm zone) and
# reproduce the sweep's metrics
for m in loop none symmetric dissymmetric; do
  [ -s "$T"/tiny/figure-data/*-speed=1.5-thickness=0.02-mode=$m/trajectory.csv ] \
    || fail "no replayed trajectory for mode $m"
done
grep -qF "4 runs were replayed" "$T/tiny/report.md" || fail "report does not tell the replays"
grep -qF "their metrics equal the sweep's" "$T/tiny/report.md" || fail "replayed metrics differ"
ls "$T"/tiny/figures/*.tmp* "$T"/tiny/*.tmp* > /dev/null 2>&1 && fail "temporary files left"
# a second invocation reuses the replays (same run.json, not rewritten)
before=$(stat -c %Y.%s "$T"/tiny/figure-data/*-mode=loop/run.json)
sleep 1
./scripts/figures "$T/tiny" --ct "$CT" --render never --quiet --only fig1 > /dev/null \
  2> "$T/fig2.err" \
  || fail "figures again: exit $? ($(cat "$T/fig2.err"))"
[ "$(stat -c %Y.%s "$T"/tiny/figure-data/*-mode=loop/run.json)" = "$before" ] \
  || fail "the second invocation replayed the runs again"
grep -qF "Partial report: only the figures fig1" "$T/tiny/report.md" || fail "--only not reported"
[ "$(grep -c '^!\[' "$T/tiny/report.md")" -eq 1 ] || fail "--only fig1: other figures in the report"
# --select picks other reference runs
./scripts/figures "$T/tiny" --ct "$CT" --render never --quiet --only fig1 \
  --select coach.speed=1.1 --select correction.thickness=0.02 > /dev/null 2> "$T/fig3.err" \
  || fail "figures --select: exit $? ($(cat "$T/fig3.err"))"
grep -qF "at coach.speed = 1.1, correction.thickness = 0.02" "$T/tiny/report.md" \
  || fail "--select: reference runs not reported"
./scripts/figures "$T/tiny" --ct "$CT" --render never --quiet --select coach.speed=9 \
  > /dev/null 2> "$T/sel.err" && fail "--select with a value outside the sweep accepted"
grep -qF "not one of the sweep's values" "$T/sel.err" || fail "--select message: $(cat "$T/sel.err")"

# ---------------------------------------------------------------- one setting, with trajectories
cat > "$T/one.json" <<'JSON'
{"name": "one", "base": {"experiment": "walk", "duration": 2.5, "walker": {"leg_scale": 1.05},
 "coach": {"speed": 1.4}, "output": {"trajectory": true}},
 "sweep": {"correction.mode": ["loop", "symmetric", "dissymmetric"]}}
JSON
"$CT" sweep "$T/one.json" -o "$T/one" -j 2 -q > /dev/null 2> "$T/sweep1.err" \
  || fail "one-setting sweep: exit $? ($(cat "$T/sweep1.err"))"
./scripts/figures "$T/one" --ct "$CT" --render never --quiet --only artifacts,fig1,fig5,maps \
  > /dev/null 2> "$T/one.err" || fail "figures on the one-setting sweep: exit $? ($(cat "$T/one.err"))"
for f in artifacts fig1_correction_loop fig5_automaton; do
  [ -s "$T/one/figures/$f.png" ] || fail "one-setting sweep: $f.png missing"
done
ls "$T"/one/figures/sweep_*.png > /dev/null 2>&1 && fail "one-setting sweep: maps were drawn"
grep -qF "Not made: the sweep does not vary both coach.speed and correction.thickness" \
  "$T/one/report.md" || fail "one-setting sweep: the report does not say why there are no maps"
[ -z "$(find "$T/one/figure-data" -mindepth 1 -type d)" ] || fail "one-setting sweep: replayed"
check_report "$T/one" > /dev/null || fail "one-setting report links"

# ---------------------------------------------------------------- no finished sweep
mkdir -p "$T/empty"
./scripts/figures "$T/empty" --ct "$CT" --quiet > /dev/null 2> "$T/empty.err" \
  && fail "a directory without metrics.json accepted"
grep -qF "metrics.json" "$T/empty.err" || fail "no-sweep message: $(cat "$T/empty.err")"
[ ! -e "$T/empty/report.md" ] || fail "a report was written without a sweep"

if [ $fails -ne 0 ]; then
  echo "cli_figures: $fails failure(s)" >&2
  exit 1
fi
echo "cli_figures: ok"
