"""The clip-suite figure (docs/contact.md, "The default for clips"): for a sweep over
coach.bvh, each clip's skate, float and penetration, the coach against the corrected runs
without and with planting."""
import os

import numpy as np
import matplotlib.pyplot as plt

from .common import fnum, getpath, save_fig

METRICS = ("skate_mean_mm", "coach_skate_mean_mm", "float_mean_mm", "coach_float_mean_mm",
           "penetration_max_mm", "coach_penetration_max_mm")
MODES = ("coach", "dissymmetric")

PANELS = (("skate_mean_mm", "coach_skate_mean_mm", "skate, mean (mm per frame)", False),
          ("float_mean_mm", "coach_float_mean_mm", "float, mean (mm)", False),
          ("penetration_max_mm", "coach_penetration_max_mm",
           "penetration of the soles, max (mm, MuJoCo)", True))


def _clip_name(path):
    """a short label for a clip path: its file name without the extension"""
    base = os.path.basename(str(path))
    return base[:-4] if base.lower().endswith(".bvh") else base


def _runs(sw, clip):
    """(the coach run, the corrected run without planting, with planting) of one clip, each
    None when the sweep lacks it; other swept keys at the sweep's reference values"""
    found = [None, None, None]
    for r in sw.walk:
        p = r["params"]
        if p.get("coach.bvh") != clip:
            continue
        if any(p.get(k) != v for k, v in sw.ref.items()
               if k not in ("coach.bvh", "correction.planting", "correction.mode")):
            continue
        mode = sw.mode(r)
        planting = bool(getpath(r["config"], "correction.planting", False))
        if mode == "coach" and found[0] is None:
            found[0] = r
        elif mode != "coach" and mode != "loop":
            found[2 if planting else 1] = found[2 if planting else 1] or r
    return found


def clips(sw, figs):
    """clips.png: (path, caption), or (None, why not)"""
    clip_list = sw.values.get("coach.bvh", [])
    if len(clip_list) < 2:
        return None, "needs a sweep over coach.bvh (experiments/clips.json)"
    rows = [(c, _runs(sw, c)) for c in clip_list]
    rows = [(c, r) for c, r in rows if r[1] is not None or r[2] is not None]
    if not rows:
        return None, "needs corrected runs of the clips"
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    x = np.arange(len(rows))
    width = 0.27
    labels = ("coach", "corrected, no planting", "corrected, planting")
    colors = ("0.6", "C0", "C3")
    for ax, (key, coach_key, title, log) in zip(axes, PANELS):
        for j in range(3):
            vals = []
            for _, runs in rows:
                if j == 0 and runs[0] is not None:
                    vals.append(runs[0]["metrics"].get(key, np.nan))  # the clip as read
                    continue
                r = runs[j] if j > 0 else (runs[1] or runs[2])
                m = r["metrics"] if r is not None else None
                if m is None:
                    vals.append(np.nan)
                else:
                    vals.append(m.get(coach_key if j == 0 else key, np.nan))
            vals = np.array(vals, dtype=float)
            shown = np.maximum(vals, 1e-3) if log else vals
            bars = ax.bar(x + (j - 1) * width, shown, width, color=colors[j], label=labels[j])
            for b, v in zip(bars, vals):
                if np.isfinite(v):
                    ax.annotate(fnum(v, 2), (b.get_x() + b.get_width() / 2, b.get_height()),
                                ha="center", va="bottom", fontsize=6, rotation=90,
                                xytext=(0, 2), textcoords="offset points")
        if log:
            ax.set_yscale("log")
            ax.set_ylim(top=ax.get_ylim()[1] * 30)
        ax.set_xticks(x)
        ax.set_xticklabels([_clip_name(c) for c, _ in rows], rotation=25, ha="right",
                           fontsize=7)
        ax.set_title(title, fontsize=9)
        ax.margins(y=0.25)
        ax.legend(fontsize=7, loc="upper left")
    c = next(r[2] or r[1] for _, r in rows)["config"]
    fig.suptitle("The clip suite: coach %s, legs x%s, points %s, contact_xy %s, root %s" % (
        getpath(c, "coach.source", "?"), fnum(getpath(c, "walker.leg_scale", float("nan"))),
        getpath(c, "correction.points", "paper"), getpath(c, "correction.contact_xy", "free"),
        getpath(c, "correction.root", "fixed")), fontsize=9)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(figs, "clips.png"))
    cap = ("Each clip of the sweep: the mean skate (the horizontal slide of the four points "
           "within the contact height, per frame), the mean float and the largest penetration "
           "of the soles (MuJoCo's collision; log scale, values below 0.001 mm drawn at "
           "0.001), for the coach (grey), the correction without planting (blue) and with it "
           "(red). The coach's values are those of the clip as read (the sweep's coach run; "
           "without one, the coach the corrected runs follow). %d clips." % len(rows))
    return path, cap
