#!/usr/bin/env bash
# cli_glass.sh BUILD_DIR: the glass-holding arm from the command line: a run keeps the glass in
# its band while the coach tilts it by tens of degrees; a bad config names file and path.
set -u
ct="$1/ct"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
cat > "$tmp/g.json" <<'J'
{"experiment": "glass", "duration": 2.0, "band_deg": 5.0, "thickness_deg": 3.0}
J
"$ct" run "$tmp/g.json" -o "$tmp/out" --quiet || { echo "FAIL: glass run exit $?"; fail=1; }
"$(dirname "$0")/../scripts/python" - "$tmp/out/run.json" <<'PY' || fail=1
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
assert m["band_violation_frames"] == 0, m["band_violation_frames"]
assert m["glass_tilt_max_deg"] < 5.2, m["glass_tilt_max_deg"]
assert m["coach_glass_tilt_max_deg"] > 20, m["coach_glass_tilt_max_deg"]
print("cli_glass: tilt %.2f deg (coach %.1f deg), 0 frames out of the band"
      % (m["glass_tilt_max_deg"], m["coach_glass_tilt_max_deg"]))
PY
printf '{"experiment": "glass", "band_deg": 3, "thickness_deg": 4}\n' > "$tmp/bad.json"
"$ct" run "$tmp/bad.json" -o "$tmp/bad" 2> "$tmp/bad.err"
rc=$?
[ $rc -eq 1 ] || { echo "FAIL: bad config exit $rc"; fail=1; }
grep -q 'bad.json: \$.thickness_deg' "$tmp/bad.err" || { echo "FAIL: message: $(cat "$tmp/bad.err")"; fail=1; }
[ ! -e "$tmp/bad/run.json" ] || { echo "FAIL: a run.json was written"; fail=1; }
[ $fail -eq 0 ] && echo "cli_glass: all checks passed"
exit $fail
