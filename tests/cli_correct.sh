#!/usr/bin/env bash
# cli_correct.sh BUILD_DIR: `ct correct CLIP.bvh -o OUT.bvh` on a shared clip: exit 0, OUT.bvh
# read by `ct bvh-info`, the input's OFFSETs and Frame Time, the run beside it, the summary's
# numbers run.json's rig_* values; errors (not a BVH, no humanoid, an unwritable OUT) exit 1
# with nothing written.
set -u
ct="$1/ct"
py="$(dirname "$0")/../scripts/python"
clip="$(cd "$(dirname "$0")/.." && pwd)/../shared/data/mocap/cmu_07_04_slow_walk_ccrig.bvh"
tmp=$(mktemp -d)
trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then :; else echo "FAIL: $1"; fail=1; fi; }

"$ct" --help | grep -q '^  correct '; check "ct --help lists correct" "[ $? -eq 0 ]"
"$ct" correct --help | grep -q 'usage: ct correct'; check "ct correct --help" "[ $? -eq 0 ]"
"$ct" correct "$clip" >/dev/null 2>&1; check "no -o: exit 2" "[ $? -eq 2 ]"

"$ct" correct "$clip" -o "$tmp/out.bvh" > "$tmp/summary.txt" 2> "$tmp/err.txt"
check "ct correct: exit 0" "[ $? -eq 0 ]"
check "the run beside it" "[ -s '$tmp/out.bvh.run/run.json' ] && [ -s '$tmp/out.bvh.run/trajectory.csv' ]"
check "no temporary left" "! ls '$tmp' | grep -q tmp"
"$ct" bvh-info "$tmp/out.bvh" > /dev/null 2>&1; check "OUT.bvh read by ct bvh-info" "[ $? -eq 0 ]"
check "the input's Frame Time" "[ \"\$(grep '^Frame Time' '$clip' | awk '{print \$3}')\" = \"\$(grep '^Frame Time' '$tmp/out.bvh' | awk '{print \$3}')\" ]"
# the input's OFFSETs: all of them once the clip default keeps the clip's legs (issue 27: the
# walker's body from the clip); while experiments/clip.json still sets walker.leg_scale != 1,
# the legs' OFFSETs are the caricature's (docs/export.md) and every other one must be equal
"$py" - "$clip" "$tmp/out.bvh" "$(dirname "$0")/../experiments/clip.json" <<'PY' || fail=1
import json, re, sys
off = lambda f: [tuple(float(x) for x in l.split()[1:4])
                 for l in open(f) if re.match(r"\s*OFFSET", l)]
a, b = off(sys.argv[1]), off(sys.argv[2])
w = json.load(open(sys.argv[3])).get("walker", {})
legs_kept = w.get("leg_scale", 1.0) == 1.0
diff = [i for i, (x, y) in enumerate(zip(a, b)) if max(abs(p - q) for p, q in zip(x, y)) > 1e-6]
if len(a) != len(b):
    print("FAIL: %d OFFSETs, the input has %d" % (len(b), len(a))); sys.exit(1)
if legs_kept and diff:
    print("FAIL: %d OFFSETs differ from the input's" % len(diff)); sys.exit(1)
if not legs_kept:
    ratios = sorted({round(max(abs(q) for q in b[i]) / max(abs(q) for q in a[i]), 4) for i in diff})
    print("NOTE: clip.json's walker.leg_scale %g: %d of %d OFFSETs (the legs') scaled by %s; "
          "the others equal" % (w.get("leg_scale"), len(diff), len(a), ratios))
    if len(diff) > 12:
        print("FAIL: %d OFFSETs differ, more than the legs'" % len(diff)); sys.exit(1)
PY
cat "$tmp/summary.txt"

"$py" - "$tmp/summary.txt" "$tmp/out.bvh.run/run.json" <<'PY' || fail=1
import json, sys
lines = open(sys.argv[1]).read().splitlines()
m = json.load(open(sys.argv[2]))["metrics"]
rows = {"skate while down, mm/s": ("rig_coach_skate_mm_s", "rig_skate_mm_s"),
        "skate while down, mm per frame": ("rig_coach_skate_mm_frame", "rig_skate_mm_frame"),
        "float while down, mm": ("rig_coach_float_mean_mm", "rig_float_mean_mm"),
        "penetration below standing height, mm": ("rig_coach_penetration_max_mm",
                                                  "rig_penetration_max_mm"),
        "joint change, RMS deg": (None, "rig_joint_change_deg")}
bad = []
for label, (kb, ka) in rows.items():
    ln = [l for l in lines if l.strip().startswith(label)]
    if len(ln) != 1:
        bad.append("no summary row '%s'" % label)
        continue
    before, after = ln[0].split("->")
    b, a = float(before.split()[-1]), float(after)
    if "%.6g" % a != "%.6g" % m[ka] or (kb and "%.6g" % b != "%.6g" % m[kb]):
        bad.append("%s: %s -> %s, run.json %s -> %s" % (label, b, a, kb and m[kb], m[ka]))
for b in bad:
    print("FAIL: summary:", b)
sys.exit(1 if bad else 0)
PY

# errors: exit 1, nothing written
printf 'HIERARCHY\nnot a bvh\n' > "$tmp/bad.bvh"
"$ct" correct "$tmp/bad.bvh" -o "$tmp/bad_out.bvh" 2> "$tmp/e1" >/dev/null
check "not a BVH: exit 1, named, nothing written" "[ $? -eq 1 ] && grep -q 'not a BVH' '$tmp/e1' && [ ! -e '$tmp/bad_out.bvh' ] && [ ! -e '$tmp/bad_out.bvh.run' ]"
cat > "$tmp/stick.bvh" <<'B'
HIERARCHY
ROOT a
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  End Site
  {
    OFFSET 0 1 0
  }
}
MOTION
Frames: 2
Frame Time: 0.01
0 0 0 0 0 0
0 0 0 0 0 0
B
"$ct" correct "$tmp/stick.bvh" -o "$tmp/stick_out.bvh" 2> "$tmp/e2" >/dev/null
check "no humanoid: exit 1, nothing written" "[ $? -eq 1 ] && [ -s '$tmp/e2' ] && [ ! -e '$tmp/stick_out.bvh' ] && ! ls '$tmp' | grep -q 'stick_out.bvh.run'"
mkdir "$tmp/ro" && chmod a-w "$tmp/ro"
"$ct" correct "$clip" -o "$tmp/ro/out.bvh" 2> "$tmp/e3" >/dev/null
rc=$?
if [ "$(id -u)" != 0 ]; then
  check "unwritable OUT: exit 1, nothing written" "[ $rc -eq 1 ] && grep -q 'not writable' '$tmp/e3' && [ -z \"\$(ls '$tmp/ro')\" ]"
fi
exit $fail
