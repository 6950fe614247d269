#!/usr/bin/env bash
# cli_walk.sh BUILD_DIR: the walk experiment from the command line: bad inputs fail with a
# message naming the file and the JSON path, exit 1 and write nothing; a walk sweep
# interrupted and resumed ends with exactly the runs of an uninterrupted one.
set -u
ct="$1/ct"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then :; else echo "FAIL: $1"; fail=1; fi; }

# bad inputs: each must exit 1, name the path in the message, and leave no run.json
bad() {  # name, json, expected path fragment
  printf '%s\n' "$2" > "$tmp/$1.json"
  "$ct" run "$tmp/$1.json" -o "$tmp/out_$1" > "$tmp/$1.out" 2> "$tmp/$1.err"
  rc=$?
  check "$1: exit 1 (got $rc)" "[ $rc -eq 1 ]"
  check "$1: message names the file" "grep -q '$1.json' '$tmp/$1.err'"
  check "$1: message names $3" "grep -qF '$3' '$tmp/$1.err'"
  check "$1: nothing written" "[ ! -e '$tmp/out_$1/run.json' ]"
}
bad unknown_key '{"experiment": "walk", "corection": {}}' '$.corection'
bad wrong_type '{"experiment": "walk", "coach": {"speed": "fast"}}' '$.coach.speed'
bad neg_thickness '{"experiment": "walk", "correction": {"thickness": -0.01}}' '$.correction.thickness'
bad speed_range '{"experiment": "walk", "coach": {"speed": 3.5}}' '$.coach.speed'
bad gait_speed '{"experiment": "walk", "coach": {"source": "gaitdata", "speed": 2.5}}' '$.coach.speed'
bad bad_mode '{"experiment": "walk", "correction": {"mode": "magnetic"}}' '$.correction.mode'
bad bad_goal_time '{"experiment": "walk", "correction": {"goal_time": "step_middle"}}' '$.correction.goal_time'
bad bad_strict_switch '{"experiment": "walk", "correction": {"strict_switch": "magnetic"}}' '$.correction.strict_switch'
bad bad_leave_inverse '{"experiment": "walk", "correction": {"leave_inverse": "f_half"}}' '$.correction.leave_inverse'
bad band_equal '{"experiment": "walk", "metrics": {"band_top": 0.02, "band_bottom": 0.02}}' '$.metrics.band_bottom'
bad band_above '{"experiment": "walk", "metrics": {"band_bottom": 0.04}}' '$.metrics.band_bottom'
bad missing_model '{"experiment": "walk", "model": "/nonexistent/walker.xml"}' '$.model'
cat > "$tmp/nosites.xml" <<'XML'
<mujoco><worldbody><geom name="floor" type="plane" size="1 1 0.1"/>
<body name="pelvis"><freejoint name="root"/><geom type="sphere" size="0.1"/></body>
</worldbody></mujoco>
XML
bad no_sites "{\"experiment\": \"walk\", \"model\": \"$tmp/nosites.xml\"}" "r_heel"
printf '{"experiment": "walk", ' > "$tmp/malformed.json"
"$ct" run "$tmp/malformed.json" -o "$tmp/out_malformed" 2> "$tmp/malformed.err"
check "malformed JSON: exit 1" "[ $? -eq 1 ]"
check "malformed JSON: names the file" "grep -q malformed.json '$tmp/malformed.err'"

# a short walk run writes its result and trajectory
cat > "$tmp/ok.json" <<'J'
{"experiment": "walk", "duration": 0.5, "walker": {"leg_scale": 1.05}, "output": {"trajectory": true}}
J
"$ct" run "$tmp/ok.json" -o "$tmp/ok" --quiet
check "walk run: exit 0" "[ $? -eq 0 ]"
check "walk run: run.json" "grep -q '\"penetration_max_mm\"' '$tmp/ok/run.json'"
check "walk run: 50 frames + header" "[ \$(wc -l < '$tmp/ok/trajectory.csv') -eq 51 ]"
check "walk run: no temporary file" "[ -z \"\$(ls '$tmp/ok' | grep tmp)\" ]"

# a walk sweep interrupted after its first run, then resumed (18 runs, so that the
# interruption lands well before the last one: at 6 runs the sweep could finish before it)
cat > "$tmp/sw.json" <<'J'
{"name": "sw", "base": {"experiment": "walk", "duration": 4.0, "walker": {"leg_scale": 1.05}},
 "sweep": {"coach.speed": [0.8, 1.0, 1.2, 1.4, 1.6, 1.8],
           "correction.mode": ["none", "symmetric", "dissymmetric"]}}
J
"$ct" sweep "$tmp/sw.json" -o "$tmp/full" -j 2 --quiet
check "full sweep: exit 0" "[ $? -eq 0 ]"
"$ct" sweep "$tmp/sw.json" -o "$tmp/part" -j 1 --quiet &
pid=$!
for _ in $(seq 200); do
  ls "$tmp"/part/runs/*/run.json >/dev/null 2>&1 && break
  sleep 0.05
done
kill -INT $pid 2>/dev/null
wait $pid
check "interrupted sweep: no metrics.json" "[ ! -e '$tmp/part/metrics.json' ]"
"$ct" sweep "$tmp/sw.json" -o "$tmp/part" -j 2 > "$tmp/resume.out" 2>&1
check "resumed sweep: exit 0" "[ $? -eq 0 ]"
check "resumed sweep: skipped the finished runs" "grep -qE '[1-9][0-9]* skipped' '$tmp/resume.out'"
# the same runs with the same metrics, timing keys excepted
"$(dirname "$0")/../scripts/python" - "$tmp/full/metrics.json" "$tmp/part/metrics.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
strip = lambda d: [{k: v for k, v in r["metrics"].items() if k not in ("us_per_frame", "frame_cost_vs_kinematics")} for r in d["runs"]]
ids = lambda d: [r["id"] for r in d["runs"]]
assert ids(a) == ids(b), (ids(a), ids(b))
assert strip(a) == strip(b), "metrics differ"
print("resumed sweep: %d runs equal to the uninterrupted sweep" % len(ids(a)))
PY
check "resumed sweep equals uninterrupted" "[ $? -eq 0 ]"

[ $fail -eq 0 ] && echo "cli_walk: all checks passed"
exit $fail
