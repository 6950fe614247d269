"""The report: the summary table (report.md's last section, summary.md, stdout) and report.md.

The table's columns (which metrics, their short headers) are the report's choice; every key
is checked against the schema's metric list, so a renamed metric stops the script.
"""
import os

from .common import fmt, getpath, write_text

COLUMNS = [  # summary table: (metric key, header)
    ("penetration_max_mm", "pen max mm"),
    ("coach_penetration_max_mm", "coach pen mm"),
    ("points_penetration_max_mm", "4-pt pen mm"),
    ("float_mean_mm", "float mm"),
    ("skate_mean_mm", "skate mm"),
    ("liftoff_delay_ms", "lift-off delay ms"),
    ("liftoff_accel_ratio", "lift-off accel ratio"),
    ("touchdown_speed_ratio", "touchdown speed ratio"),
    ("liftoff_delay_crossing_ms", "delay from crossing ms"),
    ("liftoff_snap_ratio", "snap ratio"),
    ("touchdown_slowdown_ratio", "slowdown ratio"),
    ("residual_force_rms_bw", "residual BW"),
    ("loading_rate_bw_s", "loading BW/s"),
    ("joint_rms_deg", "joint rms deg"),
    ("joint_vel_jump_max_deg_s", "vel jump deg/s"),
    ("direct_fraction", "direct frac"),
    ("step_shortenings", "shortenings"),
    ("loop_iterations_per_frame", "loop it/frame"),
    ("us_per_frame", "us/frame"),
]
METRICS = tuple(k for k, _ in COLUMNS)  # checked against the schema


def table(runs):
    """the summary table of the runs: (header, rows of strings)"""
    keys = list(runs[0]["params"].keys()) if runs else []
    head = ["run"] + [k.split(".")[-1] for k in keys] + [h for _, h in COLUMNS]
    rows = []
    for r in runs:
        m = r.get("metrics")
        if m is None:
            rows.append([r["id"].split("-")[0]] + [fmt(r["params"].get(k, "")) for k in keys]
                        + ["failed: " + str(r.get("error", "")).replace("|", "/")]
                        + [""] * (len(COLUMNS) - 1))
            continue
        rows.append([r["id"].split("-")[0]] + [fmt(r["params"][k]) for k in keys]
                    + [fmt(m.get(k, "")) for k, _ in COLUMNS])
    return head, rows


def markdown(head, rows):
    """the table in Markdown"""
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def text_table(head, rows):
    """the table aligned for a terminal"""
    w = [max([len(h)] + [len(r[i]) for r in rows]) for i, h in enumerate(head)]
    return "\n".join("  ".join(c.rjust(w[i]) for i, c in enumerate(cells))
                     for cells in [head] + rows)


def section(results, path, cap):
    """a figure of the report: its image and caption"""
    rel = os.path.relpath(path, results)
    return ["![%s](%s)" % (os.path.basename(path), rel), "", cap, ""]


def renders(results):
    """the section of MuJoCo's renders made by scripts/renders, when present"""
    rdir = os.path.join(results, "renders")
    if not os.path.isdir(rdir):
        return []
    shots = []
    for rid in sorted(os.listdir(rdir)):
        files = [f for f in ("heel_strike.png", "toe_off.png", "video.gif", "video.mp4")
                 if os.path.exists(os.path.join(rdir, rid, f))]
        if files:
            shots.append((rid, files))
    if not shots:
        return []
    rep = ["## Renders", "",
           "MuJoCo's offscreen renders (`scripts/renders`, docs/render.md): the trainee "
           "solid, the coach as a translucent ghost, at the right heel strike and "
           "toe-off of each run.", ""]
    for rid, files in shots:
        imgs = " ".join("![%s](renders/%s/%s)" % (f, rid, f) for f in files
                        if f.endswith(".png"))
        vids = ", ".join("[%s](renders/%s/%s)" % (f, rid, f) for f in files
                         if not f.endswith(".png"))
        rep += ["**%s**: heel strike, toe-off%s" % (rid, (" (" + vids + ")") if vids else ""),
                "", imgs, ""]
    return rep


def exports(results):
    """the section of the BVH exports that scripts/run writes beside the runs, when present"""
    rdir = os.path.join(results, "runs")
    if not os.path.isdir(rdir):
        return []
    found = []
    for rid in sorted(os.listdir(rdir)):
        files = [f for f in ("trainee.bvh", "coach.bvh")
                 if os.path.exists(os.path.join(rdir, rid, f))]
        if files:
            found.append((rid, files))
    if not found:
        return []
    rep = ["## BVH exports", "",
           "The runs' motion as BVH (`ct export RUN_DIR -o FILE.bvh --structure "
           "trainee|coach`, docs/export.md): the corrected trainee and its coach, in the "
           "walker's skeleton (Y up, metres, the floor at Y = 0) or, for a BVH clip's runs, "
           "in the clip's own hierarchy; Blender imports them with the workaround of "
           "docs/export.md.", ""]
    rep += ["- `%s`: %s" % (rid, ", ".join("[%s](runs/%s/%s)" % (f, rid, f) for f in files))
            for rid, files in found]
    return rep + [""]


def write_report(sw, md, items, maps, why, only, partial, render_note, left_out=()):
    """report.md and summary.md of the sweep: items are (title, path or None, caption or the
    reason it was not made), maps [(path, caption)] or why there are none, left_out the titles
    of the paper's figures a sweep of clips cannot give"""
    results = sw.dir
    rep = ["# %s" % sw.name, ""]
    if sw.description:
        rep += [sw.description, ""]
    rep += ["Generated by `scripts/figures` (scripts/figures.py) from this directory's "
            "metrics.json: %d runs, %d failed. Metric definitions: docs/metrics.md; the figures "
            "and how to regenerate them: docs/figures.md." % (len(sw.runs), len(sw.failed)), ""]
    if sw.walk:
        refs = ["`%s`" % r["id"] for r in (sw.reference(m) for m in sw.schema.modes) if r]
        rep += ["The trajectory figures use the runs at %s: %s." % (sw.ref_label(),
                                                                   ", ".join(refs)), ""]
        if sw.replays:
            ok = all(x for x, _ in sw.replays.values())
            n = len(sw.replays)
            rep += ["This sweep ran without trajectories: %d %s replayed with "
                    "`output.trajectory` true into `figure-data/<id>/` with `ct run` (`%s`); "
                    "%s the sweep's (timings aside)."
                    % (n, "run was" if n == 1 else "runs were", sw.ct,
                       ("its metrics equal" if n == 1 else "their metrics equal") if ok
                       else "the metrics DIFFER FROM"), ""]
            for rid, (good, bad) in sw.replays.items():
                if not good:
                    rep += ["- replay of `%s` differs in: %s" % (rid, bad), ""]
        if sw.clip_sweep():
            clips = sorted(set(os.path.basename(str(getpath(r, "config.coach.bvh", "?")))
                               for r in sw.walk))
            rep += ["The coach of every run is a motion-capture clip: %s." % ", ".join(
                "`%s`" % c for c in clips), ""]
            if left_out:
                rep += ["The paper's figures (Fig. 1 to 6, its readings) are of the Boulic "
                        "walking study: those a sweep of clips cannot give are not drawn.", ""]
        if "fig6" in only and not any(t.startswith("Fig. 6") for t in left_out):
            rep += ["Fig. 6: %s." % render_note, ""]
    if partial:
        rep += ["Partial report: only the figures %s (`--only`)." % ", ".join(only), ""]
    for title, path, cap in items:
        rep += ["## %s" % title, ""]
        if path and os.path.exists(path):
            rep += section(results, path, cap)
        else:
            rep += ["Not made: %s." % cap, ""]
    if "maps" in only:
        rep += ["## Sweep maps", ""]
        for path, cap in maps:
            rep += section(results, path, cap)
        if not maps:
            rep += ["Not made: %s." % why, ""]
    rep += renders(results)
    rep += exports(results)
    if sw.notes:
        rep += ["## Notes", ""] + ["- %s" % n for n in sw.notes] + [""]
    rep += ["## Summary table", "", md, ""]
    write_text(os.path.join(results, "summary.md"), md + "\n")
    path = os.path.join(results, "report.md")
    write_text(path, "\n".join(rep))
    return path
