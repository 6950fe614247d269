"""The step figure (docs/walking.md, "The artifacts against the step"): for a sweep whose
internal step varies (fps with one step a frame, or correction.dt_max), each artifact measure
against the step: the window-free kinks of the lift-off and of the touchdown, the touchdown
slowdown ratio, and the hop of a held foot; one panel row per reading of the goal's time."""
import os

import numpy as np
import matplotlib.pyplot as plt

from .common import MODE_COLORS, MODE_MARKERS, MODE_TITLES, fnum, getpath, same, save_fig

METRICS = ("liftoff_kink_ratio", "touchdown_kink_ratio", "coach_liftoff_kink_ratio",
           "coach_touchdown_kink_ratio", "touchdown_slowdown_ratio", "hold_hop_max_mm")
MODES = ("none", "symmetric", "dissymmetric", "separating")
READINGS = ("correction.goal_time", "correction.verify")

PANELS = (("liftoff_kink_ratio", "coach_liftoff_kink_ratio",
           "lift-off kink: velocity jump / coach's speed\n(1 = magnetic shoes, 0 = smooth)"),
          ("touchdown_kink_ratio", "coach_touchdown_kink_ratio",
           "touchdown kink: speed stopped / coach's speed\n(1 = hard stop, 0 = mattress)"),
          ("touchdown_slowdown_ratio", None,
           "touchdown slowdown ratio (band 30-1 mm)\n(1 = the coach's descent)"),
          ("hold_hop_max_mm", None, "hop of a held foot, max (mm, log)"))


def step_of(run):
    """the internal step of a run with one step a frame where the frame allows it, s: the
    smaller of correction.dt_max and the frame period"""
    c = run["config"]
    return min(getpath(c, "correction.dt_max", 0.005), 1.0 / getpath(c, "fps", 100))


def _series(sw, mode, fixed):
    """(steps, runs) of one mode over the sweep's steps, the other keys at fixed or at the
    sweep's reference values"""
    want = dict(sw.ref)
    want.update(fixed)
    out = {}
    for r in sw.walk:
        if sw.mode(r) != mode:
            continue
        p = r["params"]
        if any(k in p and not same(p[k], v) for k, v in want.items()
               if k not in ("fps", "correction.dt_max")):
            continue
        out.setdefault(round(step_of(r), 9), r)
    steps = sorted(out)
    return np.array(steps), [out[s] for s in steps]


HOP_FLOOR = 0.01   # mm: the hop panel's log scale draws smaller values (0 included) here


def _values(runs, key):
    v = np.array([r["metrics"].get(key, np.nan) for r in runs], dtype=float)
    return np.maximum(v, HOP_FLOOR) if key == "hold_hop_max_mm" else v


def step_size(sw, figs):
    """step_size.png: (path, caption), or (None, why not)"""
    if not any(k in sw.values for k in ("fps", "correction.dt_max")):
        return None, "needs a sweep over fps or correction.dt_max (experiments/step_size.json)"
    steps = {round(step_of(r), 9) for r in sw.walk if sw.mode(r) in MODES}
    if len(steps) < 3:
        return None, "needs at least three internal steps (experiments/step_size.json)"
    readings = sw.values.get("correction.goal_time") or [sw.ref.get("correction.goal_time")]
    zones = sw.values.get("correction.thickness", [])
    thick = max(zones) if zones else None
    ref_zone = sw.ref.get("correction.thickness")
    fig, axes = plt.subplots(len(readings), 4, figsize=(17, 4.2 * len(readings)), squeeze=False)
    for row, reading in enumerate(readings):
        fixed = {"correction.goal_time": reading} if reading is not None else {}
        for col, (key, coach_key, title) in enumerate(PANELS):
            ax = axes[row][col]
            coach_drawn = False
            for mode in MODES:
                x, runs = _series(sw, mode, fixed)
                if len(x) < 2:
                    continue
                ms = 1e3 * x
                ax.plot(ms, _values(runs, key), "-", color=MODE_COLORS[mode],
                        marker=MODE_MARKERS[mode], ms=4,
                        label="%s, %s mm" % (MODE_TITLES.get(mode, mode), fnum(1e3 * ref_zone))
                        if ref_zone is not None and mode in ("symmetric", "dissymmetric")
                        else MODE_TITLES.get(mode, mode))
                if thick is not None and mode in ("symmetric", "dissymmetric") and \
                        not same(thick, ref_zone):
                    xt, rt = _series(sw, mode, dict(fixed, **{"correction.thickness": thick}))
                    if len(xt) >= 2:
                        ax.plot(1e3 * xt, _values(rt, key), "--", color=MODE_COLORS[mode],
                                marker=MODE_MARKERS[mode], ms=3, mfc="none",
                                label="%s, %s mm" % (mode, fnum(1e3 * thick)))
                if key == "hold_hop_max_mm" and "correction.verify" in sw.values:
                    for v in sw.values["correction.verify"]:
                        if same(v, sw.ref.get("correction.verify")):
                            continue
                        xv, rv = _series(sw, mode, dict(fixed, **{"correction.verify": v}))
                        if len(xv) >= 2:
                            ax.plot(1e3 * xv, _values(rv, key), ":", color=MODE_COLORS[mode],
                                    marker=MODE_MARKERS[mode], ms=3, mfc="none",
                                    label="%s, verify %s" % (mode, v))
                if coach_key and not coach_drawn:
                    ax.plot(ms, _values(runs, coach_key), "-", color="0.55", lw=2.5, alpha=0.6,
                            label="the coach itself")
                    coach_drawn = True
            ax.set_xscale("log", base=2)
            ticks = sorted({1e3 * s for s in steps})
            ax.set_xticks(ticks)
            ax.set_xticklabels([fnum(t, 2) for t in ticks])
            ax.set_xlabel("internal step (ms)")
            if key == "hold_hop_max_mm":
                ax.set_yscale("log")
                ax.axhline(1.0, color="k", lw=0.8, ls="--")
            elif key != "touchdown_slowdown_ratio":
                ax.axhline(1.0, color="k", lw=0.6, ls=":")
            ax.invert_xaxis()   # finer to the right: the limit the measures converge to
            ax.set_title("%s\n%s" % (title, "goal_time %s" % reading if reading else ""),
                         fontsize=8)
            ax.grid(alpha=0.3)
            if row == 0:
                ax.legend(fontsize=6, loc="best")
    c = sw.walk[0]["config"]
    fig.suptitle("The artifacts against the step: %s, legs x%s, strict switch "
                 "%s, verify %s (one step a frame; finer to the right)" % (
                     sw.coach_label(c),
                     fnum(getpath(c, "walker.leg_scale", float("nan"))),
                     getpath(c, "correction.strict_switch", "coach"),
                     sw.ref.get("correction.verify", getpath(c, "correction.verify",
                                                              "violation"))), fontsize=9)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(figs, "step_size.png"))
    cap = ("Each artifact measure against the internal step (one step a frame: the frame "
           "period caps dt_max), finer to the right. Lift-off kink: the largest jump of the "
           "foot's vertical velocity across one frame interval after its last lowest frame, "
           "over the coach's speed leaving the contact height (1 = held then following the "
           "coach: the magnetic shoes; a smooth lift-off tends to 0 as the step shrinks, as "
           "the coach's own, grey, does). Touchdown kink: the same for the speed stopped at "
           "touchdown (a mattress tends to 0). Slowdown: the coach's time through the 30 to "
           "1 mm band over the trainee's. Hop: the largest height of a held point above its "
           "goal (dotted: the other verification of step 5; log scale, values below %s mm drawn "
           "at %s). Solid: the %s mm zone; dashed: "
           "the %s mm zone. docs/walking.md, 'The artifacts against the step'." % (
               fnum(HOP_FLOOR), fnum(HOP_FLOOR), fnum(1e3 * ref_zone) if ref_zone is not None else "?",
               fnum(1e3 * thick) if thick is not None else "?"))
    return path, cap
