"""report.html (docs/figures.md, "The HTML report"): the report as a page that opens from the
file system with no server and no network. It holds the modes' table, the motion of each
reference run in 3D (its exported BVH files read by three.js's BVHLoader: the trainee solid,
the coach as a ghost, the floor, the four points of each foot coloured in contact; play,
pause, a frame slider with the lift-offs and touchdowns marked, speed, an orbiting camera),
plots of any swept metric over any swept keys (plotly.js), and every figure with its caption.
The JavaScript is Debian's (libjs-three, python3-plotly), copied into RESULTS_DIR/report_assets/
when the page is written; the BVH text and the sweep's metrics are inlined, so nothing is
fetched at view time. The page's state is window.ctReport = {ready, runs, frames_loaded, errors}
(and, with #selftest in the address, the slider check), for tests."""
import html
import json
import os
import shutil
import subprocess

from .common import MODE_TITLES, POINTS, getpath, same, write_text
from .events import Events, contact_height
from .report import table

METRICS = ()
THREE_DIR = "/usr/share/javascript/three"
ASSETS = [("three.min.js", os.path.join(THREE_DIR, "three.min.js")),
          ("BVHLoader.js", os.path.join(THREE_DIR, "examples/js/loaders/BVHLoader.js")),
          ("OrbitControls.js", os.path.join(THREE_DIR, "examples/js/controls/OrbitControls.js"))]
UP_AXES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")  # bvh_skeleton.up (ct_bvhskel.c)
APP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "report_app.js")


def _assets(results):
    """the libraries copied beside the page; (missing, why) when one is not installed"""
    out = os.path.join(results, "report_assets")
    os.makedirs(out, exist_ok=True)
    for name, src in ASSETS:
        if not os.path.exists(src):
            return "%s is missing (apt-get install libjs-three)" % src
        shutil.copyfile(src, os.path.join(out, name))
    try:
        import plotly.offline
    except ImportError:
        return "plotly is missing (apt-get install python3-plotly)"
    write_text(os.path.join(out, "plotly.min.js"), plotly.offline.get_plotlyjs())
    return None


def _bvh(sw, run):
    """(trainee, coach) BVH text of a run: its exported files, else exported now into
    figure-data/<id>/ (None, why not) when that cannot be done"""
    d = os.path.join(sw.dir, "runs", run["id"])
    if all(os.path.exists(os.path.join(d, s + ".bvh")) for s in ("trainee", "coach")):
        src = d
    else:
        src = sw.run_dir(run)
        if not src or not sw.ct:
            return None, "no trajectory, or no `ct` to export it"
        for s in ("trainee", "coach"):
            p = subprocess.run([sw.ct, "export", src, "-o", os.path.join(src, s + ".bvh"),
                                "--structure", s, "-q"], capture_output=True, text=True)
            if p.returncode != 0:
                return None, "ct export failed: %s" % p.stderr.strip()
    out = []
    for s in ("trainee", "coach"):
        with open(os.path.join(src, s + ".bvh")) as fp:
            out.append(fp.read())
    return out, None


def clip_name(run):
    """the file name of a BVH-sourced run's clip, else None"""
    if getpath(run, "config.coach.source") != "bvh":
        return None
    path = getpath(run, "config.coach.bvh") or getpath(run, "diagnostics.bvh_skeleton.file")
    return os.path.basename(path) if path else "a BVH clip"


def _rig(run):
    """how the page draws a BVH-sourced run, whose files are in the clip's hierarchy, units and
    axes (docs/export.md): the clip's metres per unit and up axis (ct bvh-info's guesses, from
    run.json's diagnostics.bvh_skeleton), where it faces, and each foot's joints through the
    role map (ankle, toe); (None, None) for a walker-skeleton run, (None, why not) when the
    run's diagnostics lack them"""
    if getpath(run, "config.coach.source") != "bvh":
        return None, None
    sk = getpath(run, "diagnostics.bvh_skeleton") or {}
    mpu = getpath(sk, "unit.metres_per_unit")
    if not isinstance(mpu, (int, float)) or not mpu > 0 or sk.get("up") not in UP_AXES:
        return None, "its run.json has no diagnostics.bvh_skeleton unit and up axis"
    roles = sk.get("roles") or {}
    feet = {}
    for s, side in (("r", "right"), ("l", "left")):
        feet[s] = [getpath(roles, "%s_%s.joint" % (side, j)) for j in ("ankle", "toe")]
        feet[s] = [j for j in feet[s] if j]
        if not feet[s]:
            return None, "no %s ankle in its clip's role map" % side
    return {"clip": clip_name(run), "metres_per_unit": mpu, "up": sk["up"],
            "facing": sk.get("facing_vector") or [0, 0, 1], "feet": feet}, None


def _replay(sw, run):
    """the replay data of a reference run, or (None, why not)"""
    mode = sw.mode(run)
    rig, why = _rig(run)
    if why:
        return None, why
    tr = sw.traj(run)
    if tr is None:
        return None, "no trajectory"
    bvh, why = _bvh(sw, run)
    if bvh is None:
        return None, why
    h = contact_height(sw.schema, run)
    # on a terrain the points' heights are above the ground (docs/terrain.md)
    terrain = getpath(run, "config.terrain.kind", "flat") != "flat"
    points, events = {}, []
    for s, side in (("r", "right"), ("l", "left")):
        # the ground under the foot is added back to draw them on a terrain
        points[s] = {"x": [[round(float(v), 5) for v in tr.c["%s_%s_x_t" % (s, p)]]
                           for p in POINTS],
                     "z": [[round(float(v), 5) for v in tr.c["%s_%s_z_t" % (s, p)]]
                           for p in POINTS],
                     "ground": [round(float(v), 5) for v in tr.c["%s_ground" % s]]
                     if terrain else []}
        ev = Events(tr, s, "t", h, sw.schema.events)
        events += [{"frame": int(k), "kind": "touchdown", "side": side} for k in ev.touchdowns]
        events += [{"frame": int(k), "kind": "lift-off", "side": side} for k in ev.liftoffs]
    # on a terrain: the ground under the feet along the path (trajectory.csv's ground under
    # each foot's foot_base), drawn as a strip; the flat floor needs none
    ground = []
    if terrain:
        pairs = sorted(set((round(float(x), 3), round(float(g), 4))
                           for s in ("r", "l")
                           for x, g in zip(tr.c["%s_foot_base_x_t" % s], tr.c["%s_ground" % s])))
        step = max(1, len(pairs) // 600)
        ground = [list(p) for p in pairs[::step]]
    return {"id": run["id"], "mode": mode, "title": MODE_TITLES.get(mode, mode), "ground": ground,
            "rig": rig,
            "frames": tr.n, "fps": round(1.0 / tr.dt, 6), "contact_height": h,
            "trainee_bvh": bvh[0], "coach_bvh": bvh[1], "points": points,
            "events": sorted(events, key=lambda e: e["frame"])}, None


def _sweep_data(sw):
    """what the page's plots need: the swept keys and values, the reference values, each run's
    params and metrics and its directory (relative to the page)"""
    return {"keys": sw.keys, "values": sw.values, "ref": sw.ref,
            "metrics": [{"key": m["key"], "label": m.get("label", m["key"]),
                         "unit": m.get("unit", "")} for m in sw.schema.metrics],
            "runs": [{"id": r["id"], "params": r["params"], "mode": sw.mode(r),
                      "metrics": r.get("metrics", {}), "dir": "runs/%s" % r["id"]}
                     for r in sw.walk]}


def _table(head, rows):
    out = ["<table class='modes'><tr>%s</tr>" % "".join("<th>%s</th>" % html.escape(str(h))
                                                       for h in head)]
    for r in rows:
        out.append("<tr>%s</tr>" % "".join("<td>%s</td>" % html.escape(str(c)) for c in r))
    return "\n".join(out + ["</table>"])


def _modes_rows(sw):
    """the modes' table: the runs at the reference values of the swept keys other than the mode
    and the readings of the paper (every reading shown), as scripts/modes_table prints them"""
    free = set(sw.schema.reading_keys) | {"correction.mode"}
    runs = [r for r in sw.runs if all(same(r["params"].get(k), v) for k, v in sw.ref.items()
                                      if k not in free)]
    return table(runs)


def write_html(sw, head, rows, items, maps):
    """RESULTS_DIR/report.html: (path, None), or (None, why not)"""
    why = _assets(sw.dir)
    if why:
        return None, why
    replays, skipped = [], []
    modes = [m for m in sw.schema.modes if any(sw.mode(r) == m for r in sw.walk)]
    # a sweep over clips: every clip's reference runs, one replay per clip and mode
    clips = [{"coach.bvh": b} for b in sw.values.get("coach.bvh", [])] or [{}]
    for over in clips:
        for m in modes:
            run = sw.reference(m, over)
            label = m + (" on %s" % os.path.basename(str(over["coach.bvh"])) if over else "")
            if run is None:
                skipped.append("%s: no reference run" % label)
                continue
            rp, why_not = _replay(sw, run)
            if rp:
                replays.append(rp)
            else:
                skipped.append("%s: %s" % (label, why_not))
    figs = [(t, p, c) for t, p, c in items if p] + [("Sweep map", p, c) for p, c in maps]
    fig_html = "\n".join(
        "<figure><h3>%s</h3><img src='%s' alt='%s'><figcaption>%s</figcaption></figure>"
        % (html.escape(t), html.escape(os.path.relpath(p, sw.dir)), html.escape(t),
           html.escape(c)) for t, p, c in figs)
    data = {"name": sw.name, "replays": replays, "sweep": _sweep_data(sw)}
    with open(APP) as fp:
        app = fp.read()
    page = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>%(title)s</title>
<style>
body { font-family: sans-serif; margin: 1.5em; max-width: 1400px; }
table.modes { border-collapse: collapse; font-size: 12px; }
table.modes td, table.modes th { border: 1px solid #bbb; padding: 2px 6px; text-align: right; }
#view { width: 900px; height: 520px; border: 1px solid #888; }
#controls, #plotmenu { margin: 6px 0; }
#events button { font-size: 11px; margin: 1px; }
figure { margin: 1.5em 0; } figure img { max-width: 100%%; }
figcaption { font-size: 13px; color: #333; max-width: 1100px; }
</style>
<script src="report_assets/three.min.js"></script>
<script src="report_assets/BVHLoader.js"></script>
<script src="report_assets/OrbitControls.js"></script>
<script src="report_assets/plotly.min.js"></script>
</head><body>
<h1>%(title)s</h1>
<p>%(desc)s</p>
<h2>The motion in 3D</h2>
<div id="controls"><select id="run"></select>
<button id="play">play</button> speed <select id="speed"><option>0.1</option>
<option>0.25</option><option>0.5</option><option selected>1</option><option>2</option></select>
frame <input id="frame" type="range" min="0" max="0" value="0" list="ticks"
style="width:520px"><datalist id="ticks"></datalist>
<span id="time"></span></div>
<div id="events"></div>
<div id="view"></div>
<p>Each mode's reference run, from its exported BVH files (docs/export.md): the trainee solid
(blue), the coach as a ghost (grey), the floor, the four points of each foot red while within
the contact height. Drag to orbit, scroll to zoom; the buttons above the view jump to the
trainee's lift-offs and touchdowns.%(skipped)s</p>
<h2>The modes</h2>
<p>The runs at the reference values of the swept keys (%(ref)s), every reading of the paper
shown. The same report as Markdown: <a href="report.md">report.md</a>.</p>
%(modes)s
<h2>Plots of any swept metric</h2>
<div id="plotmenu">metric <select id="pmetric"></select> x <select id="px"></select>
y <select id="py"></select> by <select id="pby"></select></div>
<div id="plot" style="width:1000px;height:480px"></div>
<p>Other swept keys at their reference values; click a point or a cell to open that run's
run.json.</p>
<h2>Figures</h2>
%(figs)s
<details><summary>Every run of the sweep</summary>
%(table)s
</details>
<pre id="ct-state" style="display:none"></pre>
<script id="ct-data" type="application/json">%(data)s</script>
<script>
%(app)s
</script>
</body></html>
""" % {"title": html.escape("Sweep %s" % sw.name), "desc": html.escape(sw.description or ""),
       "ref": html.escape(sw.ref_label()), "table": _table(head, rows),
       "modes": _table(*_modes_rows(sw)),
       "skipped": html.escape(" Not replayed: %s." % "; ".join(skipped)) if skipped else "",
       "figs": fig_html, "data": json.dumps(data).replace("</", "<\\/"), "app": app}
    path = os.path.join(sw.dir, "report.html")
    write_text(path, page)
    return path, None
