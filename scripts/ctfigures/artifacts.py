"""The artifacts close up: artifacts.png (the magnetic shoes at toe-off, the mattress at heel
strike, one column per mode) and readings_closeups.png (the same close-ups for each reading
of the goal's time). The marks are the artifact measures of docs/metrics.md, at the run's
contact height and slowdown band; the windows are this figure's choice."""
import os

import numpy as np
import matplotlib.pyplot as plt

from .common import MODE_TITLES, fmt, fnum, save_fig
from .events import band_bottom, band_top, coach_centres, contact_height, crossings, \
    zone_in_effect
from .readings import READING_MODES, claims, reading_label, reading_of, value_rank
from .stepsize import step_of

LIFTOFF_WIN = (0.1, 0.06)  # the close-ups' windows, s before and after the coach's crossing
TOUCHDOWN_WIN = (0.1, 0.04)
GOAL_TIME = "correction.goal_time"  # the reading of readings_closeups.png's row pairs
READINGS = (GOAL_TIME,)  # checked against the schema
# the metrics the titles and captions quote (checked against the schema)
METRICS = ("liftoff_snap_ratio", "liftoff_delay_crossing_ms", "touchdown_slowdown_ratio",
           "liftoff_delay_ms", "liftoff_accel_ratio", "touchdown_speed_ratio")


def closeup(a, sch, run, tr, kind, tc, win, s="r", legend=None):
    """one close-up: the lowest point of leg s of the coach (dashed) and the trainee over
    [tc - win[0], tc + win[1]], the zone in effect shaded, and the marks of the artifact
    measures of docs/metrics.md: for kind 'liftoff' the coach's start of rise and both bodies'
    upward crossings of the contact height, for 'touchdown' the top of the slowdown band and both
    bodies' downward crossings of its bottom"""
    h = contact_height(sch, run)
    k = tr.window(tc - win[0], tc + win[1])
    t = tr.t[k]
    zc, zt = tr.lowest(s, "c")[k], tr.lowest(s, "t")[k]
    zone = zone_in_effect(run, tr, s)[k]
    if zone.max() > 0:
        a.fill_between(t, 0, 1e3 * zone, step="mid", color="C1", alpha=0.2,
                       label="transition zone in effect")
    a.plot(t, 1e3 * zc, color="0.4", lw=1.4, ls="--", marker=".", ms=3.5, label="coach")
    a.plot(t, 1e3 * zt, color="C0", lw=1.7, marker="o", ms=2.6, label="trainee")
    a.axhline(0, color="k", lw=0.8)
    if kind == "liftoff":
        level, up = h, True
        a.axhline(1e3 * h, color="0.5", lw=0.7, ls=":",
                  label="contact height %s mm" % fnum(1e3 * h))
        before = np.nonzero(t <= tc)[0]
        if len(before):
            kmin = before[np.nonzero(zc[before] == zc[before].min())[0][-1]]
            a.axvline(t[kmin], color="0.55", lw=1.0, ls="--", label="coach starts to rise")
        what = "crosses %s mm" % fnum(1e3 * h)
    else:
        top = band_top(sch, run)
        level, up = band_bottom(sch, run), False
        a.axhline(1e3 * top, color="0.5", lw=0.7, ls=":",
                  label="slowdown band, %s mm down to %s mm" % (fnum(1e3 * top),
                                                                 fnum(1e3 * level)))
        what = "reaches %s mm" % fnum(1e3 * level)
    for z, col, ls, lw, who in ((zc, "0.3", "-.", 1.8, "coach"), (zt, "C3", ":", 1.4, "trainee")):
        for n, x in enumerate(crossings(t, z, level, up)):
            a.axvline(x, color=col, lw=lw, ls=ls, alpha=0.8,
                      label="%s %s" % (who, what) if n == 0 else None)
    if kind == "touchdown":
        lo = min(zc.min(), zt.min(), 0.0)
        a.set_ylim(1e3 * lo - 3, 1e3 * band_top(sch, run) * 1.45)
    a.set_xlim(tc - win[0], tc + win[1])
    a.tick_params(labelsize=7)
    if legend:
        a.legend(fontsize=6, loc=legend)


def artifacts(sw, out):
    """artifacts.png into out: (path, caption) or (None, why not)"""
    sch = sw.schema
    modes = [m for m in READING_MODES if sw.reference(m)]
    trs = {m: sw.traj(sw.reference(m)) for m in modes}
    modes = [m for m in modes if trs[m] is not None]
    if not modes:
        return None, "needs the none, symmetric, dissymmetric or separating runs with trajectories"
    s = "r"
    refrun, ref = sw.reference(modes[0]), trs[modes[0]]
    cen = coach_centres(sch, refrun, ref, s)
    if cen is None:
        return None, "no lift-off or touchdown of the coach's right foot"
    tlo, ttd = cen
    fig, axes = plt.subplots(2, len(modes), figsize=(3.9 * len(modes), 7.4), squeeze=False,
                             sharey="row")
    for j, mode in enumerate(modes):
        run, tr = sw.reference(mode), trs[mode]
        mt = run["metrics"]
        closeup(axes[0][j], sch, run, tr, "liftoff", tlo, LIFTOFF_WIN, s,
                "upper left" if j == 0 else None)
        closeup(axes[1][j], sch, run, tr, "touchdown", ttd, TOUCHDOWN_WIN, s,
                "lower left" if j == 0 else None)
        axes[0][j].set_title("%s: toe-off\nsnap ratio %s, delay from crossing %s ms"
                             % (MODE_TITLES[mode], fnum(mt["liftoff_snap_ratio"]),
                                fnum(mt["liftoff_delay_crossing_ms"])), fontsize=8.5)
        axes[1][j].set_title("%s: heel strike\nslowdown ratio %s"
                             % (MODE_TITLES[mode], fnum(mt["touchdown_slowdown_ratio"])),
                             fontsize=8.5)
        for i in range(2):
            axes[i][j].set_xlabel("time (s)", fontsize=8)
    axes[0][0].set_ylabel("right foot, lowest of the 4 points (mm)", fontsize=8)
    axes[1][0].set_ylabel("right foot, lowest of the 4 points (mm)", fontsize=8)
    fig.suptitle("The artifacts close up: magnetic shoes at toe-off (top), mattress at heel "
                 "strike (bottom)\n%s; %s"
                 % (sw.setting(refrun), reading_label(sch, reading_of(sch, refrun))),
                 fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "artifacts.png"))
    parts = []
    for m in modes:
        mt = sw.reference(m)["metrics"]
        parts.append("%s: delay from the crossing %s ms, snap ratio %s, slowdown ratio %s "
                     "(the earlier measures: lift-off delay %s ms, acceleration ratio %s, "
                     "touchdown speed ratio %s)"
                     % (m, fnum(mt["liftoff_delay_crossing_ms"]), fnum(mt["liftoff_snap_ratio"]),
                        fnum(mt["touchdown_slowdown_ratio"]), fnum(mt["liftoff_delay_ms"]),
                        fnum(mt["liftoff_accel_ratio"]), fnum(mt["touchdown_speed_ratio"])))
    slow = min(modes, key=lambda m: sw.reference(m)["metrics"]["touchdown_slowdown_ratio"])
    snap = max(modes, key=lambda m: sw.reference(m)["metrics"]["liftoff_snap_ratio"])
    h = contact_height(sch, refrun)
    verdict = claims(*(sw.reference(m)["metrics"] if sw.reference(m) else None
                       for m in ("none", "symmetric", "dissymmetric")),
                     step_ms=1e3 * step_of(refrun))
    cap = ("The paper's two artifacts, close up. The right foot's lowest point (of heel, "
           "foot_base, toe_base, toe_tip) of the coach (dashed, grey) and the trainee (blue), "
           "one marker per frame, from %s s before to %s s after the coach's lowest point comes "
           "up through the contact height (%s mm) at t = %s s (top, toe-off) and from %s s "
           "before to %s s after it comes down through it at t = %s s (bottom, heel strike; "
           "heights above %s mm cut), one column per mode (separating is the project's "
           "variant, beyond the paper), %s, %s. Top: the coach's start of rise (grey dashed) "
           "and the crossings of the contact height by the coach (grey dash-dot) and the "
           "trainee (red dotted); magnetic shoes: the trainee held on the floor until the "
           "coach comes up through it, then snapping up. Bottom: the top of the slowdown band "
           "(dotted) and the instants each body reaches its bottom; mattress: the trainee "
           "above the coach in the last frames before touchdown. Shaded: the zone the mode "
           "used at each frame. Over the whole runs (the measures of docs/metrics.md, taken on "
           "every internal step; the panels' titles): %s. The lowest slowdown ratio is %s's "
           "(%s), the largest snap ratio %s's (%s)."
           % (fnum(LIFTOFF_WIN[0]), fnum(LIFTOFF_WIN[1]), fnum(1e3 * h), fnum(tlo),
              fnum(TOUCHDOWN_WIN[0]), fnum(TOUCHDOWN_WIN[1]), fnum(ttd),
              fnum(1.45e3 * band_top(sch, refrun)),
              sw.setting(refrun), reading_label(sch, reading_of(sch, refrun)), "; ".join(parts),
              slow, fnum(sw.reference(slow)["metrics"]["touchdown_slowdown_ratio"]),
              snap, fnum(sw.reference(snap)["metrics"]["liftoff_snap_ratio"])))
    if verdict:
        cap += (" Which of the paper's claims (section 5) hold in these runs, with the issue's "
                "thresholds: %s (docs/walking.md, \"The artifact study\")." % verdict)
    return path, cap


def readings_closeups(sw, out):
    """the close-ups of the artifacts for each goal_time reading (recorded trajectories):
    (path, caption) or (None, why not)"""
    sch = sw.schema
    kg = GOAL_TIME
    if kg not in sw.values:
        return None, "the sweep does not vary %s" % kg
    gts = sorted(sw.values[kg], key=lambda v: value_rank(sch, kg, v))
    modes = [m for m in READING_MODES if all(sw.reference(m, {kg: g}) for g in gts)]
    if not modes:
        return None, "the sweep has none of the modes %s for every goal_time" % (
            ", ".join(READING_MODES))
    runs = {(g, m): sw.reference(m, {kg: g}) for g in gts for m in modes}
    bare = [r["id"] for r in runs.values()
            if not os.path.exists(os.path.join(sw.dir, "runs", r["id"], "trajectory.csv"))]
    if bare:
        return None, ("the sweep ran without trajectories (%d of the %d runs it needs have no "
                      "runs/<id>/trajectory.csv): the close-ups are drawn from the recorded "
                      "trajectories of a sweep with output.trajectory true, such as "
                      "experiments/default.json" % (len(bare), len(runs)))
    trs = {k: sw.traj(r) for k, r in runs.items()}
    s = "r"
    first = runs[(gts[0], modes[0])]
    cen = coach_centres(sch, first, trs[(gts[0], modes[0])], s)
    if cen is None:
        return None, "no lift-off or touchdown of the coach's right foot"
    tlo, ttd = cen
    fig, axs = plt.subplots(2 * len(gts), len(modes),
                            figsize=(3.9 * len(modes), 3.3 * 2 * len(gts) + 0.7), squeeze=False)
    for gi, g in enumerate(gts):
        for j, m in enumerate(modes):
            run, tr = runs[(g, m)], trs[(g, m)]
            mt = run["metrics"]
            rl = reading_label(sch, reading_of(sch, run))
            for ri, (kind, tc, win, name) in enumerate(
                    (("liftoff", tlo, LIFTOFF_WIN, "toe-off"),
                     ("touchdown", ttd, TOUCHDOWN_WIN, "heel strike"))):
                a = axs[2 * gi + ri][j]
                closeup(a, sch, run, tr, kind, tc, win, s,
                        ("upper left" if kind == "liftoff" else "lower left")
                        if j == 0 and gi == 0 else None)
                if kind == "liftoff":
                    sub = "snap ratio %s, delay from crossing %s ms" % (
                        fnum(mt["liftoff_snap_ratio"]), fnum(mt["liftoff_delay_crossing_ms"]))
                else:
                    sub = "slowdown ratio %s" % fnum(mt["touchdown_slowdown_ratio"])
                a.set_title("%s: %s, goal_time %s\n%s" % (MODE_TITLES[m], name, g, sub),
                            fontsize=8)
                if j == 0:
                    a.set_ylabel("%s\nlowest point (mm)" % rl.replace(", strict", "\nstrict"),
                                 fontsize=7.5)
                a.set_xlabel("time (s)", fontsize=7.5)
        # the rows of one reading share their heights
        for ri in range(2):
            row = axs[2 * gi + ri]
            lo = min(a.get_ylim()[0] for a in row)
            hi = max(a.get_ylim()[1] for a in row)
            for a in row:
                a.set_ylim(lo, hi)
    fig.suptitle("The artifacts close up under each reading of the goal's time (right foot; "
                 "%s)" % sw.setting(first), fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    path = save_fig(fig, os.path.join(out, "readings_closeups.png"))
    parts = []
    for g in gts:
        rl = reading_label(sch, reading_of(sch, runs[(g, modes[0])]))
        parts.append("%s: %s" % (rl, ", ".join(
            "%s %s / %s ms / %s" % (m, fnum(runs[(g, m)]["metrics"]["liftoff_snap_ratio"]),
                                    fnum(runs[(g, m)]["metrics"]["liftoff_delay_crossing_ms"]),
                                    fnum(runs[(g, m)]["metrics"]["touchdown_slowdown_ratio"]))
            for m in modes)))
    cap = ("The close-ups of the artifacts figure for each reading of the goal's time "
           "(correction.goal_time; docs/transition.md), two rows each: toe-off from %s s before "
           "to %s s after the coach's lowest point comes up through the contact height at "
           "t = %s s, heel strike from %s s before to %s s after it comes down through it at "
           "t = %s s; one column per mode (separating is the project's variant, beyond the "
           "paper), the other keys at %s. Coach dashed, trainee blue, one marker per frame; the "
           "marks as in the artifacts figure. Snap ratio / delay from the crossing / slowdown "
           "ratio of each run: %s."
           % (fnum(LIFTOFF_WIN[0]), fnum(LIFTOFF_WIN[1]), fnum(tlo), fnum(TOUCHDOWN_WIN[0]),
              fnum(TOUCHDOWN_WIN[1]), fnum(ttd),
              ", ".join("%s = %s" % (k, fmt(v)) for k, v in sw.ref.items() if k != kg)
              or "the sweep's only setting", "; ".join(parts)))
    return path, cap
