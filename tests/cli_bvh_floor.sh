#!/usr/bin/env bash
# cli_bvh_floor.sh BUILD_DIR: coach.bvh_ground "fit" reports the tilt it fitted (02_01's capture
# floor: about 0.94 deg; test_bvhground measures it), and coach.bvh_floor's two readings of a
# clip's floor give different
# floors: "lowest" puts the lowest foot point over the clip on it (the coach then floats on
# its stance frames), "stance" the stance feet on the median flat-foot frame (the coach then
# reaches below it). Checked on the run's own numbers, a second apart of the shared clip.
set -uo pipefail
CT="$1/ct"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
C=$(cd "$(dirname "$0")/../../shared/data/mocap" && pwd)/cmu_02_01_walk_mb.bvh
for f in lowest stance; do
  printf '{"experiment": "walk", "duration": 2, "coach": {"source": "bvh", "bvh": "%s", "bvh_floor": "%s"}, "dynamics": {"enabled": false}}' \
    "$C" "$f" > "$T/$f.json"
  "$CT" run "$T/$f.json" -o "$T/$f" --quiet || { echo "FAIL: run $f"; exit 1; }
done
# the ground fitted (coach.bvh_ground "fit"): its tilt in the diagnostics
printf '{"experiment": "walk", "duration": 2, "coach": {"source": "bvh", "bvh": "%s", "bvh_ground": "fit"}, "dynamics": {"enabled": false}}' \
  "$C" > "$T/fit.json"
"$CT" run "$T/fit.json" -o "$T/fit" --quiet || { echo "FAIL: run fit"; exit 1; }
/usr/bin/python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
lo = json.load(open(d + "/lowest/run.json"))
st = json.load(open(d + "/stance/run.json"))
assert lo["config"]["coach"]["bvh_floor"] == "lowest" and st["config"]["coach"]["bvh_floor"] == "stance"
zl, zs = lo["diagnostics"]["coach_pelvis_z_m"], st["diagnostics"]["coach_pelvis_z_m"]
ml, ms = lo["metrics"], st["metrics"]
# the stance floor is above the lowest point: the pelvis is lower over it
assert zs < zl - 0.005, (zl, zs)
# under "lowest" nothing of the coach is more than a frame's noise below the floor; under
# "stance" the coach reaches below it and floats less
assert ml["coach_penetration_max_mm"] < 5 and ms["coach_penetration_max_mm"] > 5, (ml["coach_penetration_max_mm"], ms["coach_penetration_max_mm"])
assert ms["coach_float_mean_mm"] < ml["coach_float_mean_mm"], (ml["coach_float_mean_mm"], ms["coach_float_mean_mm"])
# the ground's tilt in the diagnostics: 0 on the file's axis (both runs' default)
assert lo["diagnostics"]["bvh_skeleton"]["ground_tilt_deg"] == 0, lo["diagnostics"]["bvh_skeleton"]
fit = json.load(open(d + "/fit/run.json"))
tilt = fit["diagnostics"]["bvh_skeleton"]["ground_tilt_deg"]
assert fit["config"]["coach"]["bvh_ground"] == "fit" and 0.5 < tilt < 1.5, tilt   # 02_01: 0.94
print("bvh_floor: pelvis %.4f m (lowest) and %.4f m (stance); coach penetration %.1f / %.1f mm, float %.1f / %.1f mm"
      % (zl, zs, ml["coach_penetration_max_mm"], ms["coach_penetration_max_mm"], ml["coach_float_mean_mm"], ms["coach_float_mean_mm"]))
PY
rc=$?
[ $rc -eq 0 ] && echo "cli_bvh_floor: 1 passed, 0 failed" || echo "cli_bvh_floor: 0 passed, 1 failed"
exit $rc
