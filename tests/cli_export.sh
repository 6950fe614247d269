#!/usr/bin/env bash
# cli_export.sh BUILD_DIR: `ct export` from the command line (docs/export.md): it is in
# `ct --help` with its own --help; a Boulic run gives the walker's skeleton and a BVH run the
# clip's hierarchy, both read back by Blender-independent checks (the frame count and the
# Frame Time); bad input (a run without a trajectory, an unknown structure, no run.json)
# exits 1 naming the file and writes nothing (a previous file is kept); usage errors exit 2.
set -u
ct="$1/ct"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then :; else echo "FAIL: $1"; fail=1; fi; }

check "ct --help lists export" "'$ct' --help | grep -q '^  export '"
check "ct export --help" "'$ct' export --help | grep -q 'structure trainee|coach'"
"$ct" export >/dev/null 2>&1; check "no RUN_DIR: exit 2" "[ $? -eq 2 ]"
"$ct" export "$tmp" >/dev/null 2>&1; check "no -o: exit 2" "[ $? -eq 2 ]"

printf '%s\n' '{"experiment": "walk", "duration": 0.5, "walker": {"leg_scale": 1.05}, "output": {"trajectory": true}}' > "$tmp/b.json"
printf '%s\n' '{"experiment": "walk", "duration": 0.5, "coach": {"source": "bvh"}, "output": {"trajectory": true}}' > "$tmp/v.json"
printf '%s\n' '{"experiment": "walk", "duration": 0.3}' > "$tmp/n.json"
for r in b v n; do "$ct" run "$tmp/$r.json" -o "$tmp/$r" -q || { echo "FAIL: ct run $r"; exit 1; }; done

"$ct" export "$tmp/b" -o "$tmp/b.bvh" 2>"$tmp/err"
check "walker export: exit 0" "[ $? -eq 0 ]"
check "walker export: the walker's skeleton" "grep -q '^ROOT pelvis' '$tmp/b.bvh' && grep -q 'the walker' '$tmp/err'"
check "walker export: 50 frames at 0.01 s" "grep -q '^Frames: 50' '$tmp/b.bvh' && grep -q '^Frame Time: 0.01$' '$tmp/b.bvh'"
"$ct" export "$tmp/v" -o "$tmp/v.bvh" --structure coach -q
check "clip export: exit 0" "[ $? -eq 0 ]"
check "clip export: the clip's hierarchy" "grep -q '^ROOT Hips' '$tmp/v.bvh' && grep -q 'JOINT LeftShoulder' '$tmp/v.bvh'"
# the clip's own rate (131_01: 120 fps): the run's 0.49 s of frames at the file's Frame Time,
# the file's OFFSETs (legs x1.0)
clip="../shared/data/mocap/cmu_131_01_start_walk_stop.bvh"   # the default coach.bvh
check "clip export: 59 frames at the clip's rate" "grep -q '^Frames: 59$' '$tmp/v.bvh'"
check "clip export: the clip's Frame Time" "[ \"\$(grep '^Frame Time' '$tmp/v.bvh' | awk '{print \$3+0}')\" = \"\$(grep '^Frame Time' '$clip' | awk '{print \$3+0}')\" ]"
check "clip export: the file's OFFSETs" "diff <(grep -o 'OFFSET.*' '$clip' | awk '{printf \"%.6f %.6f %.6f\\n\", \$2, \$3, \$4}') <(grep -o 'OFFSET.*' '$tmp/v.bvh' | awk '{printf \"%.6f %.6f %.6f\\n\", \$2, \$3, \$4}') >/dev/null"
"$ct" export "$tmp/v" -o "$tmp/vr.bvh" --rate run -q
check "clip export --rate run: the run's 50 frames at 0.01 s" "grep -q '^Frames: 50$' '$tmp/vr.bvh' && grep -q '^Frame Time: 0.01$' '$tmp/vr.bvh'"
"$ct" export "$tmp/v" -o "$tmp/vw.bvh" --skeleton walker -q
check "clip export --skeleton walker: the walker's skeleton" "grep -q '^ROOT pelvis' '$tmp/vw.bvh' && grep -q '^Frames: 59$' '$tmp/vw.bvh'"
"$ct" export "$tmp/b" -o "$tmp/bc.bvh" --skeleton clip -q 2>/dev/null
check "a Boulic run --skeleton clip: exit 1, nothing written" "[ $? -eq 1 ] && [ ! -e '$tmp/bc.bvh' ]"

bad() {  # name, expected fragment, args...
  local name=$1 want=$2; shift 2
  echo previous > "$tmp/$name.bvh"
  "$ct" export "$@" -o "$tmp/$name.bvh" 2>"$tmp/$name.err"
  local rc=$?
  check "$name: exit 1 (got $rc)" "[ $rc -eq 1 ]"
  check "$name: message names $want" "grep -qF '$want' '$tmp/$name.err'"
  check "$name: the previous file kept" "[ \"\$(cat '$tmp/$name.bvh')\" = previous ]"
  check "$name: no temporary file" "[ -z \"\$(ls '$tmp' | grep '$name.bvh.tmp')\" ]"
}
bad notraj "$tmp/n/trajectory.csv" "$tmp/n"
bad structure "unknown structure" "$tmp/b" --structure ghost
check "structure: the file named" "grep -qF '$tmp/structure.bvh' '$tmp/structure.err'"
bad norun "$tmp/nothing/run.json" "$tmp/nothing"

[ $fail -eq 0 ] && echo "cli_export: ok"
exit $fail
