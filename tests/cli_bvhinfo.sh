#!/usr/bin/env bash
# cli_bvhinfo.sh BUILD_DIR: `ct bvh-info` and a BVH run of any layout from the command line
# (docs/coach-bvh.md): it is in `ct --help` with its own --help; for every shared clip and the
# research-layout fixture it names the roles' joints, the up axis, the unit and the
# reference frames, as text and as JSON, with no warning; the quadruped fixture gets its two
# warnings (text, JSON, a run's stderr and run.json, the run going on); --map names a role; a
# run with no key but coach.bvh runs the whole clip after its reference frames and records
# the mapping in run.json; bad input (no file, a corrupt file, no humanoid, a map naming no
# joint or a joint that the roles found after it are not below) exits 1 naming the file and
# the role, and a run on it writes nothing; usage errors exit 2.
set -u
ct="$1/ct"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3
fail=0
check() { if eval "$2"; then :; else echo "FAIL: $1"; fail=1; fi; }
m=../shared/data/mocap

check "ct --help lists bvh-info" "'$ct' --help | grep -q '^  bvh-info '"
check "ct bvh-info --help" "'$ct' bvh-info --help | grep -q 'ROLE=JOINT'"
"$ct" bvh-info >/dev/null 2>&1; check "no FILE: exit 2" "[ $? -eq 2 ]"
"$ct" bvh-info "$m/cmu_02_01_walk_mb.bvh" --frobnicate >/dev/null 2>&1; check "unknown option: exit 2" "[ $? -eq 2 ]"
"$ct" bvh-info "$m/cmu_02_01_walk_mb.bvh" --map knee=LeftLeg >/dev/null 2>"$tmp/e"
check "--map with an unknown role: exit 2, the roles listed" "[ $? -eq 2 ] && grep -q 'left_knee' '$tmp/e'"

# the roles of every layout, as text (role, joint) and as JSON
expect() {  # file, role, joint, unit, up, reference frames
  local out
  out=$("$ct" bvh-info "$1")
  check "$(basename "$1"): $2 is $3" "echo \"\$out\" | grep -Eq '^  $2 +$3 '"
  check "$(basename "$1"): unit $4" "echo \"\$out\" | grep -q '^unit: $4 '"
  check "$(basename "$1"): up $5" "echo \"\$out\" | grep -q '^up: $5 '"
  check "$(basename "$1"): $6 reference frames" "echo \"\$out\" | grep -q '^bvh_start \"auto\": frame $6,'"
}
expect "$m/cmu_131_01_start_walk_stop.bvh" right_knee RightKnee "CMU units" "+Y" 0
expect "$m/cmu_02_01_walk_mb.bvh" left_thigh LeftUpLeg "CMU units" "+Y" 0
expect "$m/cmu_49_04_run_leap_mb.bvh" right_toe RightToeBase "CMU units" "+Y" 1
expect "$m/cmu_02_03_run_jog_daz.bvh" left_ankle lFoot centimetres "+Y" 5
expect "$m/cmu_07_04_slow_walk_ccrig.bvh" pelvis CC_Base_Pelvis centimetres "+Y" 1
expect tests/data/research_layout.bvh left_knee LowerLeg_L metres "+Y" 0
"$ct" bvh-info "$m/cmu_02_03_run_jog_daz.bvh" --json > "$tmp/daz.json"
check "--json: exit 0" "[ $? -eq 0 ]"
check "--json: the roles and the absent toes" "'$py' -c \"
import json, sys
d = json.load(open('$tmp/daz.json'))
r = d['roles']
sys.exit(not (r['right_knee']['joint'] == 'rShin' and r['left_toe']['joint'] is None and
              d['unit']['guess'] == 'centimetres' and d['reference_frames'] == 5 and
              d['has_upper_body'] and not d['has_toes'] and d['up'] == '+Y'))\""
# a humanoid gets no warning, as text or JSON; the quadruped fixture (a dog, test_bvhskel.c)
# both, as `warning: CODE: text` lines at the end of the report on stdout, and in the JSON
for f in "$m"/*.bvh tests/data/research_layout.bvh; do
  "$ct" bvh-info "$f" > "$tmp/w.txt" 2>&1
  check "$(basename "$f"): no warning line" "! grep -q 'warning' '$tmp/w.txt'"
  "$ct" bvh-info "$f" --json > "$tmp/w.json"
  check "$(basename "$f"): --json: warnings []" "'$py' -c \"
import json, sys
sys.exit(json.load(open('$tmp/w.json'))['warnings'] != [])\""
done
"$ct" bvh-info tests/data/quadruped.bvh > "$tmp/q.txt" 2>"$tmp/q.err"
check "quadruped: exit 0, warned on stdout" "[ $? -eq 0 ] && [ ! -s '$tmp/q.err' ] &&
  tail -2 '$tmp/q.txt' | head -1 | grep -q '^warning: four_legs: besides the legs' &&
  tail -1 '$tmp/q.txt' | grep -q '^warning: spine_not_upright: from the pelvis'"
"$ct" bvh-info tests/data/quadruped.bvh --json > "$tmp/q.json"
check "quadruped: --json lists both warnings" "'$py' -c \"
import json, sys
w = json.load(open('$tmp/q.json'))['warnings']
sys.exit(not ([e['code'] for e in w] == ['four_legs', 'spine_not_upright'] and all(e['text'] for e in w)))\""
out=$("$ct" bvh-info "$m/cmu_02_01_walk_mb.bvh" --map left_knee=LeftLeg)
check "--map: the role marked named" "echo \"\$out\" | grep -Eq '^  left_knee +LeftLeg +named in coach.bvh_map'"
# --json: "from_map" says where a role came from, "name_agrees" whether its joint's name says it
# (they were one field, "named": false beside "the name agrees")
"$ct" bvh-info "$m/cmu_02_01_walk_mb.bvh" --map left_knee=LeftLeg --json > "$tmp/map.json"
check "--map --json: from_map and name_agrees" "'$py' -c \"
import json, sys
r = json.load(open('$tmp/map.json'))['roles']
sys.exit(not (r['left_knee']['from_map'] is True and r['left_knee']['name_agrees'] is True and
              r['right_knee']['from_map'] is False and r['right_knee']['name_agrees'] is True and
              'the name agrees' in r['right_knee']['why'] and
              all('named' not in v for v in r.values())))\""
"$ct" bvh-info tests/data/research_layout.bvh --json > "$tmp/noname.json"
check "--json: name_agrees follows the why" "'$py' -c \"
import json, sys
r = json.load(open('$tmp/noname.json'))['roles']
sys.exit(not all(v['name_agrees'] == ('the name agrees' in v['why']) for v in r.values()))\""

# a run with no key but coach.bvh: the whole clip after the reference frame, the mapping recorded
printf '{"experiment": "walk", "coach": {"source": "bvh", "bvh": "%s"}, "correction": {"mode": "coach"}}\n' \
  "$(realpath "$m/cmu_07_04_slow_walk_ccrig.bvh")" > "$tmp/cc.json"
"$ct" run "$tmp/cc.json" -o "$tmp/cc" -q 2>"$tmp/cc.err"
check "run on the CC rig: exit 0" "[ $? -eq 0 ]"
check "run.json records the mapping, the start and the duration" "'$py' -c \"
import json, sys
r = json.load(open('$tmp/cc/run.json'))
s = r['diagnostics']['bvh_skeleton']
sys.exit(not (s['roles']['left_thigh']['joint'] == 'CC_Base_L_Thigh' and abs(s['start_s'] - 0.016667) < 1e-9
              and r['config']['coach']['bvh_start'] == 'auto' and abs(r['config']['duration'] - 223 * 0.016667) < 1e-9
              and r['metrics']['frames'] == round(223 * 0.016667 * 100)))\""

check "run on the CC rig: no warning on stderr" "! grep -q 'warning' '$tmp/cc.err'"

# a run on the quadruped goes on, its warnings on stderr (even with -q) and in run.json
printf '{"experiment": "walk", "duration": 1, "coach": {"source": "bvh", "bvh": "%s"}, "correction": {"mode": "coach"}}\n' \
  "$(realpath tests/data/quadruped.bvh)" > "$tmp/q.json"
"$ct" run "$tmp/q.json" -o "$tmp/q" -q 2>"$tmp/qrun.err"
check "run on the quadruped: exit 0" "[ $? -eq 0 ]"
check "run on the quadruped: both warnings on stderr" \
  "grep -q '^walk: warning: .*quadruped.bvh: four_legs: ' '$tmp/qrun.err' && grep -q '^walk: warning: .*quadruped.bvh: spine_not_upright: ' '$tmp/qrun.err'"
check "run on the quadruped: run.json lists them" "'$py' -c \"
import json, sys
w = json.load(open('$tmp/q/run.json'))['diagnostics']['bvh_skeleton']['warnings']
sys.exit([e['code'] for e in w] != ['four_legs', 'spine_not_upright'])\""

# bad input: exit 1, the file and the role named; a run writes nothing
bad() {  # name, expected fragment, file [options]
  local name=$1 want=$2; shift 2
  "$ct" bvh-info "$@" >/dev/null 2>"$tmp/$name.err"
  local rc=$?
  check "$name: exit 1 (got $rc)" "[ $rc -eq 1 ]"
  check "$name: message names $want" "grep -qF \"$want\" '$tmp/$name.err'"
}
bad missing "$tmp/none.bvh: cannot open" "$tmp/none.bvh"
printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0\n' > "$tmp/short.bvh"
bad corrupt "short.bvh:11: truncated motion: 1 of 2 frames" "$tmp/short.bvh"
{
  printf 'HIERARCHY\nROOT c0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n'
  for k in 1 2 3 4; do printf 'JOINT c%d\n{\nOFFSET 0 -2 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n' $k; done
  printf 'End Site\n{\nOFFSET 0 -1 0\n}\n}\n}\n}\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n'
  printf '0 9 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n1 9 0 0 0 0 5 0 0 5 0 0 5 0 0 5 0 0\n'
} > "$tmp/snake.bvh"
bad snake "snake.bvh: right_thigh, left_thigh: no pair of legs" "$tmp/snake.bvh"
bad map "bvh_map.left_knee: no joint 'Knee'" "$m/cmu_02_01_walk_mb.bvh" --map left_knee=Knee
bad map_order "bvh_map.pelvis: the thighs 'RightUpLeg' and 'LeftUpLeg' (found by shape) are not below 'LeftFoot'" \
  "$m/cmu_02_01_walk_mb.bvh" --map pelvis=LeftFoot
printf '{"experiment": "walk", "duration": 0.1, "coach": {"source": "bvh", "bvh": "%s"}}\n' "$tmp/snake.bvh" > "$tmp/s.json"
"$ct" run "$tmp/s.json" -o "$tmp/s" 2>"$tmp/s.err"
check "run on no humanoid: exit 1, the config path and the role named" \
  "[ $? -eq 1 ] && grep -qF '$.coach.bvh: ' '$tmp/s.err' && grep -qF 'no pair of legs' '$tmp/s.err'"
check "run on no humanoid: nothing written" "[ ! -e '$tmp/s/run.json' ]"

[ $fail -eq 0 ] && echo "cli_bvhinfo: ok"
exit $fail
