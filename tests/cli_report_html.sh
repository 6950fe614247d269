#!/usr/bin/env bash
# cli_report_html.sh BUILD_DIR: report.html opened in a real browser (Debian's headless
# Chromium): every replay loaded both skeletons with its run's frame count, no error reported,
# the slider moves the pose (the page's #selftest), a screenshot shows the trainee drawn; no
# http(s) source in the page or its scripts; a sweep over other keys gets its plot menus; the
# walker and the clips of a sweep over clips (CMU units, centimetres, inches) replayed at human
# size with their feet on the floor.
set -uo pipefail
CT="$(cd "$1" && pwd)/ct"
cd "$(dirname "$0")/.."
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
command -v chromium > /dev/null || { echo "cli_report_html: FAIL: no chromium (scripts/deps installs it)" >&2; exit 1; }
browser() {   # browser ARGS... URL: headless Chromium, software WebGL, no profile left behind
  timeout 180 chromium --headless --no-sandbox --disable-gpu --use-gl=swiftshader \
    --enable-unsafe-swiftshader --user-data-dir="$T/profile" --virtual-time-budget=20000 "$@" \
    2> "$T/browser.err"
}

printf '%s\n' '{"name": "page", "base": {"experiment": "walk", "duration": 1.0,' \
  ' "walker": {"leg_scale": 1.05}, "output": {"trajectory": true}},' \
  ' "sweep": {"walker.leg_scale": [1.0, 1.05], "correction.mode": ["none", "dissymmetric"]}}' \
  > "$T/page.json"
"$CT" sweep "$T/page.json" -o "$T/page" -j 2 -q > /dev/null || fail "sweep"
./scripts/figures "$T/page" --ct "$CT" --render never --quiet > "$T/fig.out" 2>&1 \
  || fail "figures: $(tail -3 "$T/fig.out")"
page="$T/page/report.html"
[ -s "$page" ] || fail "no report.html ($(cat "$T/fig.out"))"
for f in three.min.js BVHLoader.js OrbitControls.js plotly.min.js; do
  [ -s "$T/page/report_assets/$f" ] || fail "report_assets/$f missing"
done
# nothing fetched at view time: no http(s) source or link in the page, no http(s) source in its
# scripts (plotly.js's strings hold attribution links, <a href>, which load nothing)
grep -EHn "(src|href)=[\"']?https?://" "$page" && fail "an http(s) source or link in the page"
grep -EHn "src=[\"']?https?://|url\([\"']?https?://" "$T"/page/report_assets/*.js \
  && fail "an http(s) source in the page's scripts"
grep -EHn "(import[^;]*from|fetch\(|XMLHttpRequest\(\)\.open\()[^;]*[\"']https?://" "$page" \
  "$T"/page/report_assets/*.js && fail "an http(s) import or fetch"

browser --dump-dom "file://$page#selftest" > "$T/dom.html" || fail "chromium --dump-dom: $(tail -3 "$T/browser.err")"
./scripts/python - "$T/dom.html" "$T/page/metrics.json" <<'PY' || fail "the page's state"
import html, json, re, sys
dom = open(sys.argv[1]).read()
m = re.search(r'<pre id="ct-state"[^>]*>(.*?)</pre>', dom, re.S)
assert m, "no ct-state in the page"
st = json.loads(html.unescape(m.group(1)))
assert st["ready"], st
assert st["errors"] == [], st["errors"]
runs = json.load(open(sys.argv[2]))["runs"]
frames = {r["id"]: r["metrics"]["frames"] for r in runs}
assert len(st["runs"]) == 2, st["runs"]   # one replay per mode, at the reference leg scale
for r in st["runs"]:
    assert r["trainee_frames"] == r["coach_frames"] == r["frames"] == frames[r["id"]], r
assert st["frames_loaded"] == sum(2 * r["frames"] for r in st["runs"]), st
assert st["slider_changes_pose"], st
assert st["slider_back_same_pose"], st   # a finished clip still moves back
for r in st["runs"]:
    # the walker in metres: human height, on the floor, the foot points on its feet (on every
    # frame: the last one drew the first pose, its points 1.36 m from the body, before)
    assert 1.4 < r["trainee"]["height_m"] < 2.1 and 1.4 < r["coach"]["height_m"] < 2.1, r
    assert abs(r["lowest_foot_point_m"]) < 0.03, r
    assert r["foot_point_off_body_m"] < 0.15, r
print("cli_report_html: %d replays, %d frames loaded, the slider moves the pose; walker %.3f m "
      "tall, foot points down to %.4f m, at most %.3f m from a joint"
      % (len(st["runs"]), st["frames_loaded"], st["runs"][0]["trainee"]["height_m"],
         min(r["lowest_foot_point_m"] for r in st["runs"]),
         max(r["foot_point_off_body_m"] for r in st["runs"])))
PY
browser --window-size=1300,1000 --screenshot="$T/shot.png" "file://$page#selftest" \
  || fail "chromium --screenshot: $(tail -3 "$T/browser.err")"
./scripts/python - "$T/shot.png" <<'PY' || fail "the screenshot shows no trainee"
import sys
import numpy as np
import matplotlib.image as mpimg
img = mpimg.imread(sys.argv[1])[:, :, :3]
# the trainee's blue (0x2255cc) and the view's background differ: count the blue pixels
blue = (np.abs(img[:, :, 0] - 0x22 / 255) < 0.12) & (np.abs(img[:, :, 1] - 0x55 / 255) < 0.12) \
    & (img[:, :, 2] > 0.55)
assert blue.sum() > 300, "%d blue pixels" % blue.sum()
assert img.std() > 0.05, "a blank screenshot (std %.3f)" % img.std()
print("cli_report_html: the screenshot holds %d pixels of the trainee" % blue.sum())
PY
# on a terrain the ground under the feet is drawn (trajectory.csv's ground along the path)
printf '%s\n' '{"name": "steps", "base": {"experiment": "walk", "duration": 1.5,' \
  ' "terrain": {"kind": "steps", "x_start": 0.5, "step_height": 0.05}, "output": {"trajectory": true}},' \
  ' "sweep": {"correction.mode": ["coach", "none"]}}' > "$T/steps.json"
"$CT" sweep "$T/steps.json" -o "$T/steps" -j 2 -q > /dev/null || fail "terrain sweep"
./scripts/figures "$T/steps" --ct "$CT" --render never --quiet --only artifacts > /dev/null 2>&1 \
  || fail "figures of the terrain sweep"
browser --dump-dom "file://$T/steps/report.html#selftest" > "$T/dom2.html" || fail "chromium (terrain)"
./scripts/python - "$T/dom2.html" <<'PY' || fail "the terrain page's state"
import html, json, re, sys
st = json.loads(html.unescape(re.search(r'<pre id="ct-state"[^>]*>(.*?)</pre>',
                                        open(sys.argv[1]).read(), re.S).group(1)))
assert st["ready"] and st["errors"] == [], st
assert len(st["runs"]) == 2 and all(r["ground_samples"] > 10 for r in st["runs"]), st["runs"]
PY
# a sweep over clips (docs/figures.md, "The HTML report"): every clip replayed, each in its own
# unit and up axis (ct bvh-info's guesses in run.json), its foot points on its own foot joints
# (the role map). The rigs: the CMU-unit MotionBuilder walk as shared, the same walk in
# centimetres (its OFFSETs and position channels times 5.6444, the CMU unit in cm: ct bvh-info
# guesses centimetres) and in inches (times 2.54: guessed inches), and the CC rig's own
# centimetres. Each figure stands 1.4 to 2.1 m tall (the median over the frames of its joints'
# vertical extent) with its lowest foot point within 4 cm of the floor (the clip's floor, y = 0).
mocap=$(cd ../shared/data/mocap && pwd)
./scripts/python - "$mocap/cmu_02_01_walk_mb.bvh" "$T" <<'PY' || fail "the scaled clips"
import sys
src, d = sys.argv[1], sys.argv[2]
for name, f in (("cm", 5.6444), ("in", 2.54)):
    out, pos, nch, motion, head = [], [], 0, False, 0
    for ln in open(src).read().split("\n"):
        t = ln.split()
        if motion and head == 0 and t:   # a frame: the position channels scaled
            ln = " ".join("%.6f" % (float(v) * f) if i in pos else v for i, v in enumerate(t))
        elif motion and head:
            head -= 1
        elif t and t[0] == "OFFSET":
            ln = ln[:len(ln) - len(ln.lstrip())] + "OFFSET " + " ".join("%.6f" % (float(v) * f) for v in t[1:4])
        elif t and t[0] == "CHANNELS":
            pos += [nch + i for i, c in enumerate(t[2:]) if c.endswith("position")]
            nch += int(t[1])
        elif t and t[0] == "MOTION":
            motion, head = True, 2
        out.append(ln)
    open("%s/walk_%s.bvh" % (d, name), "w").write("\n".join(out))
PY
for u in cm:centimetres in:inches; do
  # to a file first: grep -q stops at the match, and under pipefail the writer's SIGPIPE failed
  # the pipeline now and then
  "$CT" bvh-info "$T/walk_${u%%:*}.bvh" --json > "$T/unit.json"
  grep -Eq "\"guess\":[[:space:]]*\"${u#*:}\"" "$T/unit.json" \
    || fail "ct bvh-info does not guess ${u#*:} for walk_${u%%:*}.bvh"
done
printf '%s\n' '{"name": "clips", "base": {"experiment": "walk", "duration": 1.0, "walker": {"leg_scale": 1.0},' \
  ' "coach": {"source": "bvh"}, "correction": {"mode": "dissymmetric", "planting": true, "root": "follow"},' \
  ' "output": {"trajectory": true}},' \
  " \"sweep\": {\"coach.bvh\": [\"$mocap/cmu_02_01_walk_mb.bvh\", \"$T/walk_cm.bvh\", \"$T/walk_in.bvh\"," \
  "   \"$mocap/cmu_07_04_slow_walk_ccrig.bvh\"]}}" > "$T/clips.json"
"$CT" sweep "$T/clips.json" -o "$T/clips" -j 2 -q > /dev/null || fail "clip sweep"
./scripts/figures "$T/clips" --ct "$CT" --render never --quiet --only artifacts > "$T/fig3.out" 2>&1 \
  || fail "figures of the clip sweep: $(tail -3 "$T/fig3.out")"
browser --dump-dom "file://$T/clips/report.html#selftest" > "$T/dom3.html" || fail "chromium (clips)"
./scripts/python - "$T/dom3.html" <<'PY' || fail "the clip page's state"
import html, json, re, sys
st = json.loads(html.unescape(re.search(r'<pre id="ct-state"[^>]*>(.*?)</pre>',
                                        open(sys.argv[1]).read(), re.S).group(1)))
assert st["ready"] and st["errors"] == [], st
runs = {r["clip"]: r for r in st["runs"]}
want = {"cmu_02_01_walk_mb.bvh": 0.056444, "walk_cm.bvh": 0.01, "walk_in.bvh": 0.0254,
        "cmu_07_04_slow_walk_ccrig.bvh": 0.01}
assert sorted(runs) == sorted(want), "one replay per clip: %s" % sorted(runs)
for clip, r in sorted(runs.items()):
    assert abs(r["metres_per_unit"] - want[clip]) < 1e-9, r
    assert r["foot_points"] >= 4, r   # ankle and toe of each foot
    for b in ("trainee", "coach"):
        assert 1.4 < r[b]["height_m"] < 2.1, (clip, b, r[b])
    assert abs(r["lowest_foot_point_m"]) < 0.04, (clip, r)
    print("cli_report_html: %s (%g m per unit): trainee %.3f m tall, coach %.3f m, lowest foot "
          "point %.4f m" % (clip, r["metres_per_unit"], r["trainee"]["height_m"],
                            r["coach"]["height_m"], r["lowest_foot_point_m"]))
# the same walk in CMU units and in centimetres is the same figure
a, b = runs["cmu_02_01_walk_mb.bvh"], runs["walk_cm.bvh"]
assert abs(a["trainee"]["height_m"] - b["trainee"]["height_m"]) < 1e-3, (a, b)
PY
# the plots know the sweep's own keys
grep -qF '"keys": ["walker.leg_scale", "correction.mode"]' "$page" || fail "the plot menus lack the sweep's keys"

if [ $fails -ne 0 ]; then
  echo "cli_report_html: $fails failure(s)" >&2
  exit 1
fi
echo "cli_report_html: ok"
