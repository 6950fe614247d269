#!/usr/bin/env bash
# cli_blender.sh BUILD_DIR: a real client reads `ct export` back (docs/export.md).
# - A Boulic run (legs x1.05, 1.5 s at 100 fps) exported in the walker's skeleton is imported
#   by Blender's own BVH importer (headless, scripts/blender_read_bvh.py: rotation mode as in
#   the file, scale 1, the 'rU' workaround); the world positions of both toe bones' heads (the
#   toe joints) and tails (the End Sites: the toe tips) at every frame must be the trainee's
#   within 1 mm, computed from the run's qpos columns by the walker's joint axes
#   (docs/walker.md) and checked against the toe tips' x and z that the run itself wrote; the
#   frame count and the frame rate must be the run's.
# - A clip of every layout (the shared clips: cgspeed 3ds Max, MotionBuilder, DAZ, the CC rig;
#   tests/data/research_layout.bvh: the research datasets' layout), each a BVH run with legs
#   x1.05 exported in the clip's own hierarchy: every bone's head at every frame as Blender
#   places it must be where the BVH rule puts it (forward kinematics of the exported file
#   here, the position channels of a joint replacing its OFFSET where they restate it, as the
#   project reads them; test_export checks that rule's reading against the trainee), within
#   1e-5 of the leg's length. Blender reads a position channel as the joint's position, so
#   its root lies the root's OFFSET away (the CC rig's): that offset is taken off.
# SKIP (exit 0) only when Blender cannot run at all.
set -u
ct="$1/ct"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3

if ! command -v blender >/dev/null 2>&1; then
  echo "SKIP: blender is not installed (scripts/deps installs Debian's blender)"; exit 0
fi
if ! blender -b --factory-startup --python-exit-code 1 --python-expr "import bpy" \
     >"$tmp/probe.log" 2>&1; then
  echo "SKIP: blender cannot run here: $(tail -2 "$tmp/probe.log" | tr '\n' ' ')"; exit 0
fi

cat > "$tmp/run.json" <<'JSON'
{"experiment": "walk", "duration": 1.5, "fps": 100, "walker": {"leg_scale": 1.05},
 "coach": {"source": "boulic", "speed": 1.4}, "output": {"trajectory": true}}
JSON
"$ct" run "$tmp/run.json" -o "$tmp/run" -q || { echo "FAIL: ct run"; exit 1; }
"$ct" export "$tmp/run" -o "$tmp/trainee.bvh" -q || { echo "FAIL: ct export"; exit 1; }
blender -b --factory-startup --python-exit-code 1 --python scripts/blender_read_bvh.py \
  -- "$tmp/trainee.bvh" "$tmp/blender.json" r_toes l_toes >"$tmp/blender.log" 2>&1 \
  || { echo "FAIL: blender could not import the export:"; tail -20 "$tmp/blender.log"; exit 1; }

"$py" - "$tmp/trainee.bvh" "$tmp/run/trajectory.csv" "$tmp/blender.json" <<'PY'
import csv, json, sys
import numpy as np

bvh, traj, got = sys.argv[1], sys.argv[2], json.load(open(sys.argv[3]))
rows = list(csv.DictReader(open(traj)))

# the hierarchy's OFFSETs (file axes X = y, Y = z, Z = x of the walker), the toes' End Site
off, end, name = {}, {}, None
lines = [l.split() for l in open(bvh)]
for i, w in enumerate(lines):
    if w and w[0] in ("ROOT", "JOINT"):
        name = w[1]
    elif w and w[0] == "End":
        end[name] = lines[i + 2]
    elif w and w[0] == "OFFSET" and name not in off:
        off[name] = w
    if w and w[0] == "MOTION":
        break
walker = lambda v: np.array([float(v[3]), float(v[1]), float(v[2])])  # OFFSET x y z -> x y z

def rot(axis, q):  # about a unit axis (the walker's hinge axis), right-handed
    a = np.array(axis, float); k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(q) * k + (1 - np.cos(q)) * k @ k

def quat(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])

# the walker's leg axes (docs/walker.md): sg = -1 right, +1 left
def toes(r, side):
    p, sg = side, (-1 if side == "r" else 1)
    q = lambda n: float(r["qpos_t_%s_%s" % (p, n)])
    R = quat(*(float(r["qpos_t_root_q" + c]) for c in "wxyz"))
    x = np.array([float(r["qpos_t_root_" + c]) for c in "xyz"])
    x = x + R @ walker(off[p + "_thigh"])
    R = R @ rot((0, -1, 0), q("hip_flex")) @ rot((sg, 0, 0), q("hip_abd")) @ rot((0, 0, sg), q("hip_rot"))
    x = x + R @ walker(off[p + "_shank"]); R = R @ rot((0, 1, 0), q("knee"))
    x = x + R @ walker(off[p + "_foot"])
    R = R @ rot((0, -1, 0), q("ankle_flex")) @ rot((-sg, 0, 0), q("ankle_inv"))
    x = x + R @ walker(off[p + "_toes"]); R = R @ rot((0, -1, 0), q("toe"))
    return x, x + R @ walker(end[p + "_toes"])

fail, worst, worst_run = 0, 0.0, 0.0
if got["frames"] != len(rows) or abs(got["fps"] - 100) > 1e-9:
    print("FAIL: Blender read %d frames at %g fps, the run has %d at 100" % (got["frames"], got["fps"], len(rows)))
    fail = 1
for k, r in enumerate(rows[: got["frames"]]):
    for side in ("r", "l"):
        head, tip = toes(r, side)
        # the reference against the run's own toe tip (x and z, written to 1e-6 m)
        worst_run = max(worst_run, abs(tip[0] - float(r["%s_toe_tip_x_t" % side])),
                        abs(tip[2] - float(r["%s_toe_tip_z_t" % side])))
        b = got["bones"][side + "_toes"]
        worst = max(worst, np.abs(np.array(b["head"][k]) - head).max(), np.abs(np.array(b["tail"][k]) - tip).max())
print("Blender %s read %d frames at %g fps; toe joints and toe tips within %.3g mm of the "
      "trainee's (the reference within %.3g mm of the run's own toe tips)"
      % (got["blender"], got["frames"], got["fps"], 1e3 * worst, 1e3 * worst_run))
if worst_run > 2e-6:
    print("FAIL: the qpos reference is not the run's trainee"); fail = 1
if not worst < 1e-3:
    print("FAIL: Blender's toes are more than 1 mm from the trainee's"); fail = 1
sys.exit(fail)
PY
rc=$?
[ $rc -eq 0 ] || exit $rc

# ---------------------------------------------------------------- a clip of every layout
fail=0
for clip in ../shared/data/mocap/*.bvh tests/data/research_layout.bvh; do
  name=$(basename "$clip" .bvh)
  printf '{"experiment": "walk", "duration": 1.0, "fps": 60, "walker": {"leg_scale": 1.05},
 "coach": {"source": "bvh", "bvh": "%s"}, "output": {"trajectory": true}}' "$(realpath "$clip")" > "$tmp/$name.json"
  "$ct" run "$tmp/$name.json" -o "$tmp/$name" -q || { echo "FAIL: ct run $name"; fail=1; continue; }
  "$ct" export "$tmp/$name" -o "$tmp/$name.bvh" -q || { echo "FAIL: ct export $name"; fail=1; continue; }
  blender -b --factory-startup --python-exit-code 1 --python scripts/blender_read_bvh.py \
    -- "$tmp/$name.bvh" "$tmp/$name.blender.json" >"$tmp/$name.log" 2>&1 \
    || { echo "FAIL: blender could not import $name:"; tail -20 "$tmp/$name.log"; fail=1; continue; }
  "$py" - "$tmp/$name.bvh" "$tmp/$name.blender.json" "$name" <<'PY' || fail=1
import json, sys
import numpy as np

path, got, name = sys.argv[1], json.load(open(sys.argv[2])), sys.argv[3]
toks = open(path).read().split()
joints, stack, i = [], [], 0
while toks[i] != "MOTION":
    t = toks[i]
    if t in ("ROOT", "JOINT"):
        joints.append({"name": toks[i + 1], "parent": stack[-1] if stack else -1, "ch": []}); i += 2
    elif t == "End":
        i += 8  # End Site { OFFSET x y z }
    elif t == "{":
        stack.append(len(joints) - 1); i += 1
    elif t == "}":
        stack.pop(); i += 1
    elif t == "OFFSET":
        joints[stack[-1]]["off"] = np.array([float(x) for x in toks[i + 1:i + 4]]); i += 4
    elif t == "CHANNELS":
        n = int(toks[i + 1]); joints[stack[-1]]["ch"] = toks[i + 2:i + 2 + n]; i += 2 + n
    else:
        i += 1
nf, dt = int(toks[i + 2]), float(toks[i + 5])
data = np.array([float(x) for x in toks[i + 6:]]).reshape(nf, -1)

def rot(axis, deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return [np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])][axis]

# the position channels of a joint replace its OFFSET when they stay nearer to it than to zero
first, k = [], 0
for j in joints:
    first.append(k); k += len(j["ch"])
for j, f in zip(joints, first):
    pos = [(c, "XYZ".index(ch[0])) for c, ch in enumerate(j["ch"]) if ch.endswith("position")]
    v = np.array([[data[r, f + c] for c, _ in pos] for r in range(nf)]) if pos else np.zeros((nf, 0))
    o = np.array([j["off"][a] for _, a in pos])
    j["abs"] = bool(pos) and np.linalg.norm(v - o, axis=1).sum() < np.linalg.norm(v, axis=1).sum()

P = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])  # Blender's world of the import: (Z, X, Y)
leg = None
worst = 0.0
for r in range(nf):
    R, X = [], []
    for j, f in zip(joints, first):
        Rl, p = np.eye(3), j["off"].copy()
        for c, ch in enumerate(j["ch"]):
            a = "XYZ".index(ch[0])
            if ch.endswith("position"):
                p[a] = data[r, f + c] if j["abs"] else p[a] + data[r, f + c]
            else:
                Rl = Rl @ rot(a, data[r, f + c])
        if j["parent"] < 0:
            R.append(Rl); X.append(p - j["off"] * (not j["abs"]))  # Blender: the channels alone
        else:
            R.append(R[j["parent"]] @ Rl); X.append(X[j["parent"]] + R[j["parent"]] @ p)
    if leg is None:  # twice the longest bone: the scale of the tolerance
        leg = max(np.linalg.norm(j["off"]) for j in joints) * 2
    for j, x in zip(joints, X):
        b = got["bones"].get(j["name"])
        if b is None:
            print("FAIL: %s: Blender has no bone %s" % (name, j["name"])); sys.exit(1)
        worst = max(worst, np.abs(np.array(b["head"][r]) - P @ x).max())
ok = got["frames"] == nf and abs(got["fps"] - 1 / dt) < 1e-6 * (1 / dt) and worst < 1e-5 * leg
print("Blender %s read %s: %d joints, %d frames at %g fps; every bone's head within %.3g of the "
      "project's reading (%.2g of a leg)" % (got["blender"], name, len(joints), got["frames"], got["fps"],
                                             worst, worst / leg))
if not ok:
    print("FAIL: %s: Blender's reading differs" % name); sys.exit(1)
PY
done
[ $fail -eq 0 ] && echo "cli_blender: ok"
exit $fail
