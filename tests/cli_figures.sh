#!/usr/bin/env bash
# cli_figures.sh BUILD_DIR: scripts/figures on a tiny sweep run without trajectories (2 speeds x
# 2 zone thicknesses x the five modes, 2.5 s each): every figure is written and is a PNG, the
# replayed runs give the sweep's metrics, the report links only files that exist, the data of
# Fig. 4 is `ct transition --grid 41`'s output, a second invocation reuses the replays, --only
# and --select; a one-setting sweep with trajectories gets its trajectory figures without
# replays and no maps (with the reason in the report); a sweep of the readings of the paper
# (goal_time x strict_switch x fps x thickness, no trajectories) gets readings.png, with the
# default readings and a 2 cm zone as reference values, and says why it has no close-ups; a
# goal_time sweep with trajectories gets readings_closeups.png and the artifact figure with the
# separating column; a directory without metrics.json is refused. Fig. 6 is drawn from the data
# (--render never: no X server needed). The schema: the figures read the rules of the C code
# from `ct schema` (until the ct under test has that subcommand, from the fixture below, passed
# with --schema); its metric keys are those of run.json, in order; a ct without the subcommand
# is refused with a message naming it and what to build; a schema without a metric the figures
# use is refused; the figures' event rule is the schema's. A sweep over two clips gets clips.png
# and a report that names its clips and lists none of the paper's figures as not made, a
# sweep over none says why it has none. The forces figure (dynamics.png, its caption the runs'
# metrics) and the forces map (sweep_forces.png) are made for the tiny sweep; a sweep with its
# dynamics off gets the reason instead.
set -uo pipefail
CT="$1/ct"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# the schema: `ct schema` when the ct under test has it, else the fixture (the JSON that
# `ct schema` prints, docs/figures.md), passed with --schema
unset CT_SCHEMA
SCHEMA_OPT=()
if "$CT" schema > "$T/schema.json" 2> /dev/null; then
  echo "cli_figures: the schema of \`$CT schema\`"
else
  cat > "$T/schema.json" <<'JSON'
{"events": {"min_stance_s": 0.05, "min_swing_s": 0.1, "match_s": 0.25,
            "contact_height_m": 0.005, "window_s": 0.05, "band_top_m": 0.03,
            "band_bottom_m": 0.001, "lag_threshold_m": 0.001, "lag_span_s": 0.3},
 "metrics": [
  {"key": "penetration_max_mm", "label": "geometry penetration, max", "unit": "mm"},
  {"key": "penetration_mean_mm", "label": "geometry penetration, mean", "unit": "mm"},
  {"key": "coach_penetration_max_mm", "label": "coach geometry penetration, max", "unit": "mm"},
  {"key": "coach_penetration_mean_mm", "label": "coach geometry penetration, mean", "unit": "mm"},
  {"key": "points_penetration_max_mm", "label": "four-point penetration, max", "unit": "mm"},
  {"key": "hidden_penetration_frames", "label": "frames with hidden penetration", "unit": "frames"},
  {"key": "float_mean_mm", "label": "float above the floor in stance, mean", "unit": "mm"},
  {"key": "coach_float_mean_mm", "label": "coach float in stance, mean", "unit": "mm"},
  {"key": "skate_mean_mm", "label": "foot skating, mean", "unit": "mm"},
  {"key": "coach_skate_mean_mm", "label": "coach foot skating, mean", "unit": "mm"},
  {"key": "skating_ratio", "label": "skating ratio", "unit": ""},
  {"key": "coach_skating_ratio", "label": "coach skating ratio", "unit": ""},
  {"key": "liftoff_delay_ms", "label": "lift-off delay, trainee - coach", "unit": "ms"},
  {"key": "liftoff_accel_ratio", "label": "lift-off acceleration ratio, trainee / coach", "unit": ""},
  {"key": "touchdown_speed_ratio", "label": "touchdown speed ratio, trainee / coach", "unit": ""},
  {"key": "touchdown_lag_mm", "label": "touchdown lag height", "unit": "mm"},
  {"key": "liftoff_events", "label": "matched lift-offs", "unit": "events"},
  {"key": "touchdown_events", "label": "matched touchdowns", "unit": "events"},
  {"key": "liftoff_delay_crossing_ms", "label": "lift-off delay from the floor crossing", "unit": "ms"},
  {"key": "liftoff_snap_ratio", "label": "lift-off snap ratio, trainee / coach", "unit": ""},
  {"key": "touchdown_slowdown_ratio", "label": "touchdown slowdown ratio, coach / trainee", "unit": ""},
  {"key": "liftoff_crossing_events", "label": "lift-offs with a floor crossing", "unit": "events"},
  {"key": "snap_events", "label": "lift-offs with a snap measure", "unit": "events"},
  {"key": "slowdown_events", "label": "touchdowns with a slowdown measure", "unit": "events"},
  {"key": "joint_rms_deg", "label": "joint RMS, trainee - coach", "unit": "deg"},
  {"key": "joint_max_deg", "label": "joint difference, max", "unit": "deg"},
  {"key": "joint_rms_direct_deg", "label": "joint RMS in direct kinematics", "unit": "deg"},
  {"key": "joint_vel_jump_max_deg_s", "label": "largest joint velocity jump", "unit": "deg/s"},
  {"key": "direct_fraction", "label": "fraction of frames in direct kinematics", "unit": ""},
  {"key": "joint_limit_violations", "label": "joint limit violations", "unit": "frames"},
  {"key": "step_shortenings", "label": "step shortenings", "unit": "steps"},
  {"key": "unresolved_steps", "label": "unresolved steps", "unit": "steps"},
  {"key": "steps_per_frame", "label": "internal steps per frame", "unit": ""},
  {"key": "kin_evals_per_frame", "label": "kinematics evaluations per frame", "unit": ""},
  {"key": "loop_iterations_per_frame", "label": "loop iterations per frame", "unit": ""},
  {"key": "loop_nonconverged_frames", "label": "frames where the loop did not converge", "unit": "frames"},
  {"key": "frames", "label": "frames", "unit": "frames"},
  {"key": "us_per_frame", "label": "time per frame", "unit": "us"},
  {"key": "frame_cost_vs_kinematics", "label": "frame cost over one kinematics evaluation", "unit": ""}],
 "modes": ["coach", "loop", "none", "symmetric", "dissymmetric", "separating"],
 "readings": {
  "correction.goal_time": {"values": ["step_start", "step_end"], "default": "step_start"},
  "correction.strict_switch": {"values": ["coach", "limit"], "default": "coach"},
  "correction.leave_inverse": {"values": ["f_zero", "f_below_one"], "default": "f_zero"}}}
JSON
  SCHEMA_OPT=(--schema "$T/schema.json")
  echo "cli_figures: $CT has no \`schema\` command yet: the figures read the fixture (--schema)"
fi
# figures ARGS...: scripts/figures with that schema
figures() { ./scripts/figures "$@" ${SCHEMA_OPT[@]+"${SCHEMA_OPT[@]}"}; }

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
figures "$T/tiny" --ct "$CT" --render never --quiet > "$T/fig.out" 2> "$T/fig.err" \
  || fail "figures: exit $? ($(cat "$T/fig.err"))"
for f in artifacts dynamics fig1_correction_loop fig2_transition_zone fig3_transition_variables \
         fig4_transition_surface fig5_automaton fig6_foot_points sweep_penetration \
         sweep_liftoff sweep_touchdown sweep_fidelity sweep_forces; do
  p="$T/tiny/figures/$f.png"
  if [ ! -s "$p" ]; then
    fail "$f.png missing or empty"
  elif [ "$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
    fail "$f.png is not a PNG"
  fi
  grep -qF "](figures/$f.png)" "$T/tiny/report.md" || fail "report.md does not embed $f.png"
done
# the readings figures need a reading swept: the report says so, and nothing else is missing
grep -qF "Not made: the sweep does not vary correction.goal_time or correction.strict_switch" \
  "$T/tiny/report.md" || fail "tiny report: no reason for the missing readings.png"
grep -qF "Not made: the sweep does not vary correction.goal_time." "$T/tiny/report.md" \
  || fail "tiny report: no reason for the missing readings_closeups.png"
[ ! -e "$T/tiny/figures/readings.png" ] || fail "tiny: readings.png drawn without a reading swept"
# the contact figure needs planting runs
grep -qF "Not made: needs dissymmetric runs without and with correction.planting" \
  "$T/tiny/report.md" || fail "tiny report: no reason for the missing contact.png"
[ ! -e "$T/tiny/figures/contact.png" ] || fail "tiny: contact.png drawn without planting runs"
# the clip-suite figure needs a sweep over coach.bvh
grep -qF "Not made: needs a sweep over coach.bvh" "$T/tiny/report.md" \
  || fail "tiny report: no reason for the missing clips.png"
grep -qF "Not made: needs a sweep over fps or correction.dt_max" "$T/tiny/report.md" \
  || fail "tiny report: no reason for the missing step_size.png"
[ "$(grep -c "Not made" "$T/tiny/report.md")" -eq 5 ] \
  || fail "report: $(grep "Not made" "$T/tiny/report.md")"
n=$(check_report "$T/tiny") || fail "tiny report links"
[ "${n:-0}" -ge 14 ] || fail "report.md has ${n:-0} links, expected at least 14"
# the forces figure's caption quotes the reference runs' metrics (1.5 m/s, 2 cm zone), the coach
# column included
python3 - "$T/tiny" <<'PY' || fail "the forces figure's caption"
import json, os, sys
d = sys.argv[1]
runs = json.load(open(os.path.join(d, "metrics.json")))["runs"]
text = open(os.path.join(d, "report.md")).read()
cap = text.split("](figures/dynamics.png)")[1].split("\n## ")[0]
g = lambda v: "%.3g" % v
n = 0
for r in runs:
    p, m = r["params"], r["metrics"]
    if (p["coach.speed"], p["correction.thickness"]) == (1.5, 0.02):
        n += 1
        want = "%s: residual force RMS %s BW (the coach's %s), touchdown loading-rate ratio %s" % (
            p["correction.mode"], g(m["residual_force_rms_bw"]),
            g(m["coach_residual_force_rms_bw"]), g(m["touchdown_loading_rate_ratio"]))
        assert want in cap, want
        assert "lift-off torque-rate ratio %s (%d matched lift-offs)" % (
            g(m["liftoff_torque_rate_ratio"]), m["dyn_liftoff_events"]) in cap, p
assert n == 5, n   # one column per mode
assert "body weights (walker.mass x 9.81" in cap and "Not drawn" not in cap, cap
PY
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
for m in coach loop none symmetric dissymmetric; do
  [ -s "$T"/tiny/figure-data/*-speed=1.5-thickness=0.02-mode=$m/trajectory.csv ] \
    || fail "no replayed trajectory for mode $m"
  [ -s "$T"/tiny/figure-data/*-speed=1.5-thickness=0.02-mode=$m/dynamics.csv ] \
    || fail "no replayed dynamics.csv for mode $m"
done
# (the coach's too: the forces figure draws its column from its dynamics.csv)
grep -qF "5 runs were replayed" "$T/tiny/report.md" || fail "report does not tell the replays"
grep -qF "their metrics equal the sweep's" "$T/tiny/report.md" || fail "replayed metrics differ"
ls "$T"/tiny/figures/*.tmp* "$T"/tiny/*.tmp* > /dev/null 2>&1 && fail "temporary files left"
# a second invocation reuses the replays (same run.json, not rewritten)
before=$(stat -c %Y.%s "$T"/tiny/figure-data/*-mode=loop/run.json)
sleep 1
figures "$T/tiny" --ct "$CT" --render never --quiet --only fig1 > /dev/null \
  2> "$T/fig2.err" \
  || fail "figures again: exit $? ($(cat "$T/fig2.err"))"
[ "$(stat -c %Y.%s "$T"/tiny/figure-data/*-mode=loop/run.json)" = "$before" ] \
  || fail "the second invocation replayed the runs again"
grep -qF "Partial report: only the figures fig1" "$T/tiny/report.md" || fail "--only not reported"
[ "$(grep -c '^!\[' "$T/tiny/report.md")" -eq 1 ] || fail "--only fig1: other figures in the report"
# --select picks other reference runs
figures "$T/tiny" --ct "$CT" --render never --quiet --only fig1 \
  --select coach.speed=1.1 --select correction.thickness=0.02 > /dev/null 2> "$T/fig3.err" \
  || fail "figures --select: exit $? ($(cat "$T/fig3.err"))"
grep -qF "at coach.speed = 1.1, correction.thickness = 0.02" "$T/tiny/report.md" \
  || fail "--select: reference runs not reported"
figures "$T/tiny" --ct "$CT" --render never --quiet --select coach.speed=9 \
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
figures "$T/one" --ct "$CT" --render never --quiet --only artifacts,fig1,fig5,maps \
  > /dev/null 2> "$T/one.err" || fail "figures on the one-setting sweep: exit $? ($(cat "$T/one.err"))"
for f in artifacts fig1_correction_loop fig5_automaton; do
  [ -s "$T/one/figures/$f.png" ] || fail "one-setting sweep: $f.png missing"
done
ls "$T"/one/figures/sweep_*.png > /dev/null 2>&1 && fail "one-setting sweep: maps were drawn"
grep -qF "Not made: the sweep does not vary two numeric keys with two values or more" \
  "$T/one/report.md" || fail "one-setting sweep: the report does not say why there are no maps"
[ -z "$(find "$T/one/figure-data" -mindepth 1 -type d)" ] || fail "one-setting sweep: replayed"
check_report "$T/one" > /dev/null || fail "one-setting report links"

# ---------------------------------------------------------------- the readings of the paper
# png_ok FILE: a non-empty PNG
png_ok() { [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
# the middle of each list is not the reference here: the default readings and 2 cm are
cat > "$T/rd.json" <<'JSON'
{"name": "rd", "base": {"experiment": "walk", "duration": 2.0, "walker": {"leg_scale": 1.05},
 "coach": {"source": "boulic", "speed": 1.4}, "output": {"trajectory": false}},
 "sweep": {"correction.goal_time": ["step_start", "step_end"],
           "correction.strict_switch": ["coach", "limit"], "fps": [50, 100],
           "correction.thickness": [0.02, 0.04],
           "correction.mode": ["none", "symmetric", "dissymmetric", "separating"]}}
JSON
"$CT" sweep "$T/rd.json" -o "$T/rd" -j 2 -q > /dev/null 2> "$T/sweeprd.err" \
  || fail "readings sweep: exit $? ($(cat "$T/sweeprd.err"))"
figures "$T/rd" --ct "$CT" --render never --quiet --only readings,readings_closeups \
  > /dev/null 2> "$T/rd.err" || fail "figures on the readings sweep: exit $? ($(cat "$T/rd.err"))"
png_ok "$T/rd/figures/readings.png" || fail "readings sweep: readings.png missing or not a PNG"
grep -qF "](figures/readings.png)" "$T/rd/report.md" || fail "report does not embed readings.png"
grep -qF "at correction.goal_time = step_start, correction.strict_switch = coach, fps = 100, correction.thickness = 0.02:" \
  "$T/rd/report.md" || fail "readings sweep: not the default readings at 2 cm as reference"
grep -qF "Not made: the sweep ran without trajectories" "$T/rd/report.md" \
  || fail "readings sweep: no reason for the missing close-ups"
[ ! -e "$T/rd/figures/readings_closeups.png" ] || fail "readings sweep: close-ups without trajectories"
# the caption's numbers are the runs' metrics: the default reading at 2 cm, 100 fps; the four
# readings are columns; the other frame rate is named
python3 - "$T/rd" <<'PY' || fail "readings caption"
import json, os, sys
d = sys.argv[1]
runs = json.load(open(os.path.join(d, "metrics.json")))["runs"]
text = open(os.path.join(d, "report.md")).read()
cap = text.split("](figures/readings.png)")[1].split("\n## ")[0]
g = lambda v: "%.3g" % v
for r in runs:
    p, m = r["params"], r["metrics"]
    if (p["correction.goal_time"], p["correction.strict_switch"], p["fps"],
            p["correction.thickness"]) == ("step_start", "coach", 100, 0.02):
        want = "%s %s / %s / %s ms" % (p["correction.mode"], g(m["liftoff_snap_ratio"]),
                                       g(m["touchdown_slowdown_ratio"]),
                                       g(m["liftoff_delay_crossing_ms"]))
        assert want in cap, want
for lab in ("goal_time step_start, strict_switch coach (default reading)",
            "goal_time step_end, strict_switch limit (step_end + limit reading)",
            "50 fps dashed", "thresholds 0.7", "beyond the paper"):
    assert lab in cap, lab
# the verdicts on the paper's claims follow the numbers: the strict switch's snap over the
# dissymmetric one's against 1.3, the symmetric slowdown against 0.7 / 0.9
ref = {p["correction.mode"]: m for p, m in ((r["params"], r["metrics"]) for r in runs)
       if (p["correction.goal_time"], p["correction.strict_switch"], p["fps"],
           p["correction.thickness"]) == ("step_start", "coach", 100, 0.02)}
assert "Which of the paper's claims (section 5) hold there" in cap
a, b = ref["none"]["liftoff_snap_ratio"], ref["dissymmetric"]["liftoff_snap_ratio"]
want = "a zone smooths the toe-off: %s (strict / dissymmetric snap %s / %s = %s" % (
    "holds" if a >= 1.3 * b else "does not hold", g(a), g(b), g(a / b))
assert want in cap, want
c = ref["symmetric"]["touchdown_slowdown_ratio"]
want = "a symmetric zone gives a mattress: %s (slowdown %s, touchdown kink %s)" % (
    "holds" if c <= 0.7 else "only a weak one, above 0.7" if c < 0.9 else "does not hold", g(c),
    g(ref["symmetric"]["touchdown_kink_ratio"]))
assert want in cap, want
assert "fade as the step shrinks" in cap
PY
# a goal_time sweep with trajectories: the close-ups, and separating in the artifact figure
cat > "$T/cu.json" <<'JSON'
{"name": "cu", "base": {"experiment": "walk", "duration": 2.5, "walker": {"leg_scale": 1.05},
 "coach": {"source": "boulic", "speed": 1.4}, "correction": {"thickness": 0.02},
 "output": {"trajectory": true}},
 "sweep": {"correction.goal_time": ["step_start", "step_end"],
           "correction.mode": ["none", "symmetric", "dissymmetric", "separating"]}}
JSON
"$CT" sweep "$T/cu.json" -o "$T/cu" -j 2 -q > /dev/null 2> "$T/sweepcu.err" \
  || fail "close-up sweep: exit $? ($(cat "$T/sweepcu.err"))"
figures "$T/cu" --ct "$CT" --render never --quiet \
  --only artifacts,readings,readings_closeups > /dev/null 2> "$T/cu.err" \
  || fail "figures on the close-up sweep: exit $? ($(cat "$T/cu.err"))"
for f in artifacts readings_closeups; do
  png_ok "$T/cu/figures/$f.png" || fail "close-up sweep: $f.png missing or not a PNG"
  grep -qF "](figures/$f.png)" "$T/cu/report.md" || fail "report does not embed $f.png"
done
grep -qF "Not made: the sweep does not vary correction.goal_time or correction.strict_switch together with correction.thickness" \
  "$T/cu/report.md" || fail "close-up sweep: no reason for the missing readings.png"
[ -z "$(find "$T/cu/figure-data" -mindepth 1 -type d)" ] || fail "close-up sweep: replayed"
python3 - "$T/cu" <<'PY' || fail "close-up and artifact captions"
import json, os, sys
d = sys.argv[1]
runs = json.load(open(os.path.join(d, "metrics.json")))["runs"]
text = open(os.path.join(d, "report.md")).read()
cu = text.split("](figures/readings_closeups.png)")[1].split("\n## ")[0]
art = text.split("](figures/artifacts.png)")[1].split("\n## ")[0]
g = lambda v: "%.3g" % v
for r in runs:
    p, m = r["params"], r["metrics"]
    want = "%s %s / %s ms / %s" % (p["correction.mode"], g(m["liftoff_snap_ratio"]),
                                   g(m["liftoff_delay_crossing_ms"]),
                                   g(m["touchdown_slowdown_ratio"]))
    assert want in cu, want
    if p["correction.goal_time"] == "step_start":
        want = "%s: delay from the crossing %s ms, snap ratio %s, slowdown ratio %s" % (
            p["correction.mode"], g(m["liftoff_delay_crossing_ms"]), g(m["liftoff_snap_ratio"]),
            g(m["touchdown_slowdown_ratio"]))
        assert want in art, want
for lab in ("(default reading)", "(step_end reading)", "beyond the paper"):
    assert lab in cu, lab
assert "goal_time step_start, strict_switch coach (default reading)" in art
PY
check_report "$T/cu" > /dev/null || fail "close-up report links"

# ---------------------------------------------------------------- the schema
# its metric keys are run.json's, in order; its events are numbers; the modes and readings the
# figures name are in it
python3 - "$T/schema.json" "$T"/tiny/runs/*/run.json <<'PY' || fail "the schema"
import json, sys
sch = json.load(open(sys.argv[1]))
for p in sys.argv[2:]:
    keys = list(json.load(open(p))["metrics"])
    assert [m["key"] for m in sch["metrics"]] == keys, "schema metrics are not run.json's: " + p
assert all(set(m) == {"key", "label", "unit"} for m in sch["metrics"])
for k in ("min_stance_s", "min_swing_s", "match_s", "contact_height_m", "window_s",
          "band_top_m", "band_bottom_m", "lag_threshold_m", "lag_span_s"):
    assert isinstance(sch["events"][k], (int, float)), k
for m in ("coach", "loop", "none", "symmetric", "dissymmetric", "separating"):
    assert m in sch["modes"], m
for k in ("correction.goal_time", "correction.strict_switch", "correction.leave_inverse"):
    assert sch["readings"][k]["default"] in sch["readings"][k]["values"], k
PY
# a ct without the schema subcommand is refused, naming it and what to build; no report
cat > "$T/oldct" <<'SH'
#!/bin/sh
echo "ct: unknown command '$1'" >&2
exit 2
SH
chmod +x "$T/oldct"
cp -r "$T/one" "$T/one-old"
rm -f "$T/one-old/report.md"
./scripts/figures "$T/one-old" --ct "$T/oldct" --render never --quiet > /dev/null \
  2> "$T/old.err" && fail "a ct without \`ct schema\` accepted"
grep -qF "\`$T/oldct schema\` failed" "$T/old.err" || fail "no-schema message: $(cat "$T/old.err")"
grep -qF "./scripts/build" "$T/old.err" || fail "no-schema message does not say what to build"
[ ! -e "$T/one-old/report.md" ] || fail "a report was written without a schema"
# a schema without a metric the figures use is refused, naming it
python3 - "$T/schema.json" "$T/nosnap.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["metrics"] = [m for m in s["metrics"] if m["key"] != "liftoff_snap_ratio"]
json.dump(s, open(sys.argv[2], "w"))
PY
./scripts/figures "$T/one-old" --ct "$CT" --schema "$T/nosnap.json" --render never --quiet \
  > /dev/null 2> "$T/nosnap.err" && fail "a schema without liftoff_snap_ratio accepted"
grep -qF "no metric liftoff_snap_ratio" "$T/nosnap.err" \
  || fail "missing-metric message: $(cat "$T/nosnap.err")"
# the figures' event rule is the schema's: with stances of at least 10 s the coach has no
# touchdown for Fig. 5's window to start from, which then starts at the first frame
python3 - "$T/schema.json" "$T/longstance.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["events"]["min_stance_s"] = 10.0
json.dump(s, open(sys.argv[2], "w"))
PY
./scripts/figures "$T/one-old" --ct "$CT" --schema "$T/longstance.json" --render never \
  --quiet --only fig5 > /dev/null 2> "$T/long.err" \
  || fail "figures with 10 s stances: exit $? ($(cat "$T/long.err"))"
grep -qF "from t = 0 to " "$T/one-old/report.md" \
  || fail "Fig. 5 does not follow the schema's event rule"
grep -qF "from t = 0 to " "$T/one/report.md" && fail "Fig. 5 starts at t = 0 with the usual rule"

# ---------------------------------------------------------------- no finished sweep
mkdir -p "$T/empty"
figures "$T/empty" --ct "$CT" --quiet > /dev/null 2> "$T/empty.err" \
  && fail "a directory without metrics.json accepted"
grep -qF "metrics.json" "$T/empty.err" || fail "no-sweep message: $(cat "$T/empty.err")"
[ ! -e "$T/empty/report.md" ] || fail "a report was written without a sweep"

# the clip-suite figure on two clips (1 s each): coach and corrected, without and with planting
MOCAP="$(pwd)/../shared/data/mocap"
printf '%s\n' '{"name": "clips2", "base": {"experiment": "walk", "duration": 1.0,' \
  ' "walker": {"leg_scale": 1.05}, "coach": {"source": "bvh"}, "correction": {"points":' \
  ' "corners", "contact_xy": "follow", "root": "follow"}}, "sweep": {"coach.bvh": [' \
  " \"$MOCAP/cmu_02_01_walk_mb.bvh\", \"$MOCAP/cmu_07_04_slow_walk_ccrig.bvh\"]," \
  ' "correction.mode": ["coach", "dissymmetric"], "correction.planting": [false, true]}}' \
  > "$T/clips.json"
"$CT" sweep "$T/clips.json" -o "$T/clips" -j 2 -q || fail "clips sweep"
figures "$T/clips" --only clips --quiet || fail "figures --only clips"
p="$T/clips/figures/clips.png"
[ -s "$p" ] && [ "$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
  || fail "clips.png missing or not a PNG"
grep -qF "](figures/clips.png)" "$T/clips/report.md" || fail "report.md does not embed clips.png"
grep -qF "2 clips." "$T/clips/report.md" || fail "clips.png's caption does not count the clips"
# a clip report names its clips, not "coach bvh at 1.4 m/s" (coach.speed is the Boulic coach's),
# and lists none of the paper's figures (of the Boulic walking study) as not made
figures "$T/clips" --only clips,fig1,fig2,fig3,fig6,readings,readings_closeups --render never \
  --quiet > "$T/clips.out" 2>&1 || fail "figures of the clip sweep: $(tail -3 "$T/clips.out")"
grep -qF "motion-capture clip: \`cmu_02_01_walk_mb.bvh\`, \`cmu_07_04_slow_walk_ccrig.bvh\`" \
  "$T/clips/report.md" || fail "the clip report does not name its clips"
grep -E "^## (Fig\. [0-9]|Readings of the paper)" "$T/clips/report.md" \
  && fail "the clip report lists the paper's figures"
grep -q "not made" "$T/clips.out" && fail "figures counts paper figures not made: $(cat "$T/clips.out")"
./scripts/python - "$T/clips/metrics.json" <<'PY' || fail "the clip runs' setting label"
import json, sys
sys.path.insert(0, "scripts")
from ctfigures.sweep import Sweep
for r in json.load(open(sys.argv[1]))["runs"]:
    s = Sweep.setting(r)
    clip = r["config"]["coach"]["bvh"].rsplit("/", 1)[-1]
    assert s.startswith("clip %s, legs x1.05" % clip) and "m/s" not in s, s
print("cli_figures: a clip run's setting reads: %s" % s)
PY

# any metric over any swept key (--plot), and the maps over keys other than speed and zone
printf '%s\n' '{"name": "legs", "base": {"experiment": "walk", "duration": 1.0},' \
  ' "sweep": {"walker.leg_scale": [1.0, 1.05], "correction.thickness": [0, 0.02],' \
  ' "correction.mode": ["none", "symmetric"]}}' > "$T/legs.json"
"$CT" sweep "$T/legs.json" -o "$T/legs" -j 2 -q || fail "legs sweep"
figures "$T/legs" --plot joint_rms_deg --x correction.thickness --by walker.leg_scale > "$T/plot.out" \
  || fail "--plot line: exit $?"
p="$T/legs/figures/plot_joint_rms_deg_correction.thickness_by_walker.leg_scale.png"
[ -s "$p" ] && [ "$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
  || fail "--plot line: no PNG ($(cat "$T/plot.out"))"
figures "$T/legs" --plot penetration_max_mm --x correction.thickness --y walker.leg_scale \
  > /dev/null || fail "--plot map: exit $?"
[ -s "$T/legs/figures/plot_penetration_max_mm_correction.thickness_walker.leg_scale.png" ] \
  || fail "--plot map: no PNG"
figures "$T/legs" --plot no_such_metric --x correction.thickness 2> "$T/plot.err" \
  && fail "--plot with an unknown metric passed"
grep -qF "not a metric of \`ct schema\`; the metrics: penetration_max_mm" "$T/plot.err" \
  || fail "--plot unknown metric: $(cat "$T/plot.err")"
figures "$T/legs" --plot joint_rms_deg --x walker.legscale 2> "$T/plot.err" \
  && fail "--plot with an unknown key passed"
grep -qF "its keys: walker.leg_scale, correction.thickness, correction.mode" "$T/plot.err" \
  || fail "--plot unknown key: $(cat "$T/plot.err")"
figures "$T/legs" --only maps --quiet > /dev/null || fail "maps of the legs sweep"
[ -s "$T/legs/figures/sweep_penetration.png" ] || fail "no maps over leg_scale x thickness"

# the step figure: three steps (one a frame), two modes, both verifications, 1 s each
printf '%s\n' '{"name": "steps3", "base": {"experiment": "walk", "duration": 1.0,' \
  ' "walker": {"leg_scale": 1.05}, "correction": {"dt_max": 0.04, "strict_switch": "coach"}},' \
  ' "sweep": {"correction.verify": ["violation", "goal"], "fps": [25, 50, 100],' \
  ' "correction.mode": ["none", "separating"]}}' > "$T/steps3.json"
"$CT" sweep "$T/steps3.json" -o "$T/steps3" -j 2 -q || fail "step sweep"
figures "$T/steps3" --only step_size --quiet || fail "figures --only step_size"
p="$T/steps3/figures/step_size.png"
[ -s "$p" ] && [ "$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
  || fail "step_size.png missing or not a PNG"
grep -qF "](figures/step_size.png)" "$T/steps3/report.md" \
  || fail "report.md does not embed step_size.png"

# the methods figure: two methods objects and two grounds, 1 s each; a sweep without methods
# gets the reason
printf '%s\n' '{"name": "meth", "base": {"experiment": "walk", "duration": 1.0,' \
  ' "walker": {"leg_scale": 1.05}, "terrain": {"x_start": 0.5, "length": 2.0}},' \
  ' "sweep": {"terrain.kind": ["flat", "bumps"], "correction": [{"mode": "coach"},' \
  ' {"mode": "grounder"}, {"mode": "kovar2002"}]}}' > "$T/meth.json"
"$CT" sweep "$T/meth.json" -o "$T/meth" -j 2 -q || fail "methods sweep"
figures "$T/meth" --only methods --quiet || fail "figures --only methods"
p="$T/meth/figures/methods.png"
[ -s "$p" ] && [ "$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
  || fail "methods.png missing or not a PNG"
grep -qF "Medians: coach: 4-point penetration" "$T/meth/report.md" \
  || fail "methods: the caption's medians are missing"
printf '%s\n' '{"name": "onemeth", "base": {"experiment": "walk", "duration": 0.5},' \
  ' "sweep": {"coach.speed": [1.0, 1.4]}}' > "$T/onemeth.json"
"$CT" sweep "$T/onemeth.json" -o "$T/onemeth" -j 2 -q || fail "one-method sweep"
figures "$T/onemeth" --only methods --quiet || fail "figures --only methods, one method"
grep -qF "needs a sweep over the correction method" "$T/onemeth/report.md" \
  || fail "methods: no reason on a sweep of one method"

# the forces figure of a sweep with its dynamics off: the reason, no figure, exit 0
printf '%s\n' '{"name": "nodyn", "base": {"experiment": "walk", "duration": 1.0,' \
  ' "walker": {"leg_scale": 1.05}, "dynamics": {"enabled": false},' \
  ' "output": {"trajectory": true}}, "sweep": {"correction.mode": ["coach", "dissymmetric"]}}' \
  > "$T/nodyn.json"
"$CT" sweep "$T/nodyn.json" -o "$T/nodyn" -j 2 -q || fail "sweep with the dynamics off"
figures "$T/nodyn" --only dynamics --quiet > /dev/null || fail "figures, dynamics off"
[ ! -e "$T/nodyn/figures/dynamics.png" ] || fail "dynamics.png drawn with the dynamics off"
grep -qF "Not made: needs a reference run with its dynamics" "$T/nodyn/report.md" \
  && grep -qF "dissymmetric: its dynamics were off (dyn_frames 0)" "$T/nodyn/report.md" \
  || fail "dynamics off: no reason for the missing dynamics.png"

if [ $fails -ne 0 ]; then
  echo "cli_figures: $fails failure(s)" >&2
  exit 1
fi
echo "cli_figures: ok"
