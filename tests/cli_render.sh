#!/usr/bin/env bash
# cli_render.sh BUILD_DIR: `ct render` on a short walk run: the errors that need no X server
# (missing or non-walk run.json, no DISPLAY, no ffmpeg, usage), then, under a private Xvfb,
# the stills, the foot picture and a 10-frame video: files present, complete, not blank, the
# coach's ghost and the four coloured points visible, render.json consistent. Without Xvfb
# (or when it cannot start) the rendering part is skipped, never failed.
set -uo pipefail
CT="$1/ct"
case "$CT" in /*) ;; *) CT="$PWD/$CT" ;; esac
T=$(mktemp -d)
XPID=""
cleanup() {
  if [ -n "$XPID" ]; then
    kill "$XPID" 2>/dev/null
    wait "$XPID" 2>/dev/null
  fi
  rm -rf "$T"
}
trap cleanup EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
PY=$(dirname "$0")/../scripts/python

# expect_error NAME EXPECTED CMD...: exit 1, EXPECTED in stderr, no $T/out-NAME written
expect_error() {
  local name=$1 expected=$2 rc
  shift 2
  "$@" -o "$T/out-$name" 2> "$T/$name.err"
  rc=$?
  [ $rc -eq 1 ] || fail "$name: exit $rc, expected 1 ($(cat "$T/$name.err"))"
  grep -qF -- "$expected" "$T/$name.err" || fail "$name: stderr '$(cat "$T/$name.err")' lacks '$expected'"
  [ ! -e "$T/out-$name" ] || fail "$name: $T/out-$name was written"
}

"$CT" render --help > "$T/help.txt" || fail "--help: exit $?"
grep -q -- "--stills" "$T/help.txt" || fail "--help does not document --stills"
grep -q "xvfb-run" "$T/help.txt" || fail "--help does not document the headless set-up"

# a program built without GLFW / OpenGL / libpng must say so (exit 1); nothing more to test
env -u DISPLAY "$CT" render "$T/nothing" -o "$T/o" 2> "$T/stub.err"
if grep -q "built without rendering support" "$T/stub.err"; then
  grep -q "exit status" "$T/help.txt" || fail "the stub's --help"
  echo "SKIP: ct was built without rendering support"
  exit $fails
fi

# the run: 1.3 s with legs 5 % longer, so that the trainee's right foot has, after 0.5 s, a
# lift-off (0.65 s) and a touchdown (1.13 s) by the gait-event rule, and between them a toe
# brushing the floor in mid-swing (0.87-0.91 s: 5 frames, the rule's shortest stance) that the
# stills skip; with its trajectory, to check the frames against the heights
printf '{"experiment": "walk", "duration": 1.3, "walker": {"leg_scale": 1.05},
         "output": {"trajectory": true}}' > "$T/walk.json"
"$CT" run "$T/walk.json" -o "$T/run" --quiet || fail "ct run: exit $?"
printf '{"experiment": "selftest"}' > "$T/self.json"
"$CT" run "$T/self.json" -o "$T/self" --quiet || fail "ct run selftest: exit $?"

# errors: a clear message naming the file or the cause, exit 1, nothing written
expect_error missing "$T/nothing/run.json" "$CT" render "$T/nothing"
expect_error selftest "not a walk run" "$CT" render "$T/self"
expect_error nodisplay "DISPLAY is not set" env -u DISPLAY "$CT" render "$T/run" --stills
expect_error noffmpeg "ffmpeg not found" env PATH=/nonexistent DISPLAY=:0 "$CT" render "$T/run" --video
"$CT" render "$T/run" 2> /dev/null; [ $? -eq 2 ] || fail "no -o: expected exit 2"
"$CT" render "$T/run" -o "$T/u" --frames 5:2 2> /dev/null; [ $? -eq 2 ] || fail "--frames 5:2: expected exit 2"
"$CT" render "$T/run" -o "$T/u" --size 100 2> /dev/null; [ $? -eq 2 ] || fail "--size 100: expected exit 2"
"$CT" render "$T/run" -o "$T/u" --bogus 2> /dev/null; [ $? -eq 2 ] || fail "unknown option: expected exit 2"
[ ! -e "$T/u" ] || fail "a usage error wrote $T/u"

# a private X server: Xvfb picks a free display and writes its number to fd 3 once ready
if ! command -v Xvfb > /dev/null; then
  echo "SKIP: no X server can be started (Xvfb is not installed: apt-get install xvfb)"
  [ $fails -eq 0 ] && echo "cli_render: error checks passed"
  exit $fails
fi
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3> "$T/display" 2> "$T/xvfb.log" &
XPID=$!
for _ in $(seq 1 100); do
  [ -s "$T/display" ] && break
  kill -0 "$XPID" 2> /dev/null || break
  sleep 0.1
done
if [ ! -s "$T/display" ]; then
  echo "SKIP: no X server can be started (Xvfb did not start: $(tail -n 2 "$T/xvfb.log" | tr '\n' ' '))"
  [ $fails -eq 0 ] && echo "cli_render: error checks passed"
  exit $fails
fi
export DISPLAY=":$(tr -d '\n' < "$T/display")"

# everything at once, small
O="$T/out"
"$CT" render "$T/run" -o "$O" --stills --foot --video --frames 0:10 --size 480x270 2> "$T/render.err" \
  || fail "render: exit $? ($(cat "$T/render.err"))"
for f in heel_strike.png toe_off.png foot_points.png video.mp4 video.gif render.json; do
  [ -s "$O/$f" ] || fail "$f missing or empty"
done
[ ! -e "$O/frames" ] || fail "the frames folder was kept without --keep-frames"
ls -a "$O" | grep -q "tmp" && fail "temporary files left in $O: $(ls -a "$O")"
"$CT" schema > "$T/schema.json" || fail "ct schema: exit $?"
"$PY" - "$O" "$T/schema.json" "$T/run" <<'PY' || fail "image or render.json content"
import csv, json, sys
import matplotlib.image as mpimg
o = sys.argv[1]
for name in ("heel_strike", "toe_off", "foot_points"):
    a = mpimg.imread(f"{o}/{name}.png")[:, :, :3]
    assert a.shape == (270, 480, 3), (name, a.shape)
    assert a.std() > 0.1, (name, "blank image", a.std())
    r, g, b = a[..., 0], a[..., 1], a[..., 2]
    floor = ((abs(r - g) < 0.03) & (abs(g - b) < 0.03) & (r > 0.55)).mean()
    assert floor > 0.2, (name, "no light grey floor", floor)
    if name != "foot_points":
        ghost = ((b > 0.55) & (b - r > 0.15)).mean()   # the light blue coach
        assert ghost > 0.001, (name, "no ghost coach", ghost)
    else:
        red = ((r > 0.6) & (g < 0.3) & (b < 0.3)).sum()
        green = ((g > 0.4) & (r < 0.35) & (b < 0.35)).sum()
        blue = ((b > 0.55) & (r < 0.35) & (g < 0.5)).sum()
        assert min(red, green, blue) >= 20, ("points not visible", red, green, blue)
j = json.load(open(f"{o}/render.json"))
assert sorted(j["files"]) == sorted(["heel_strike.png", "toe_off.png", "foot_points.png",
                                     "video.mp4", "video.gif"]), j["files"]
assert j["width"] == 480 and j["height"] == 270 and j["run_frames"] == 130, j
hs, to = j["heel_strike"], j["toe_off"]
# the gait-event rule of the metrics: its constants as `ct schema` gives them, the run's
# contact height; events of the trainee's right foot, after 0.5 s, of a stance longer than
# the 0.05 s toe brush
ev = json.load(open(sys.argv[2]))["events"]
h = json.load(open(sys.argv[3] + "/run.json"))["config"]["metrics"]["contact_height"]
for e in (hs, to):
    assert e["after_t_min"] and e["gait_event"] and e["foot"] == "trainee", e
    assert e["t_min"] == 0.5 and e["t"] >= 0.5 and e["stance_s"] > 0.1, e
    assert e["min_stance_s"] == ev["min_stance_s"] and e["min_swing_s"] == ev["min_swing_s"], e
    assert e["contact_height_m"] == h == ev["contact_height_m"], (e, h)
assert "touchdown" in hs["event"] and "lift-off" in to["event"], (hs, to)
assert 0.9 < hs["t"] < 1.3 and 0.55 < to["t"] < 0.8, (hs, to)
# the frames against the trajectory: the trainee's right lowest point goes down through h at
# the heel strike, up through it at the toe-off
rows = list(csv.DictReader(open(sys.argv[3] + "/trajectory.csv")))
z = [min(float(r["r_%s_z_t" % p]) for p in ("heel", "foot_base", "toe_base", "toe_tip"))
     for r in rows]
k = hs["frame"]
assert abs(float(rows[k]["t"]) - hs["t"]) < 1e-9 and z[k - 1] > h >= z[k], (k, z[k - 1], z[k])
k = to["frame"]
assert abs(float(rows[k]["t"]) - to["t"]) < 1e-9 and z[k - 1] <= h < z[k], (k, z[k - 1], z[k])
v = j["video"]
assert v["frame_begin"] == 0 and v["frame_end"] == 10 and v["frames_dir"] is None, v
assert set(j["foot_points"]["points_m"]) == {"heel", "foot_base", "toe_base", "toe_tip"}
PY
if command -v ffprobe > /dev/null; then
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
      -of csv=p=0 "$O/video.mp4")
  [ "$n" = "10" ] || fail "video.mp4 has '$n' frames, expected 10"
fi

# --keep-frames: the PNG frames of the range stay in OUTDIR/frames
"$CT" render "$T/run" -o "$T/keep" --video --frames 3:6 --size 64x48 --keep-frames --quiet \
  2> "$T/keep.err" || fail "--keep-frames: exit $? ($(cat "$T/keep.err"))"
for k in 00003 00004 00005; do
  [ -s "$T/keep/frames/$k.png" ] || fail "--keep-frames: frames/$k.png missing"
done
[ "$(ls "$T/keep/frames" | wc -l)" -eq 3 ] || fail "--keep-frames: $(ls "$T/keep/frames")"
[ ! -s "$T/keep.err" ] || fail "--quiet printed: $(cat "$T/keep.err")"

# scripts/renders: the stills of every run of a (one-run) sweep, under the same X server
mkdir -p "$T/sw/runs/0000-x"
cp "$T/run/run.json" "$T/sw/runs/0000-x/run.json"
"$(dirname "$0")/../scripts/renders" "$T/sw" --ct "$CT" 2> "$T/renders.err" ||
  fail "scripts/renders: exit $? ($(cat "$T/renders.err"))"
for f in heel_strike.png toe_off.png render.json; do
  [ -s "$T/sw/renders/0000-x/$f" ] || fail "scripts/renders: renders/0000-x/$f missing"
done

[ $fails -eq 0 ] && echo "cli_render: all checks passed"
exit $fails
