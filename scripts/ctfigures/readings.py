"""The readings of the paper (docs/transition.md): the readings of a run, their labels, the
verdicts on the paper's claims of section 5, and readings.png (the artifact measures against
the zone thickness, one column per reading).

The reading keys, their values and defaults come from the schema; which of them form the
columns, the rows' measures and the issue's thresholds are this figure's choices.
"""
import os

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D

from .common import (MODE_COLORS, MODE_MARKERS, MODE_TITLES, fmt, fnum, getpath, metric_value,
                     same, save_fig)
from .events import band_bottom, band_top

# the readings always named in a label, and the columns of readings.png; the other readings
# are named when the sweep varies them or a run does not use their default
COLUMN_READINGS = ("correction.goal_time", "correction.strict_switch")
READINGS = COLUMN_READINGS + ("correction.leave_inverse",)  # checked against the schema
READING_MODES = ["none", "symmetric", "dissymmetric", "separating"]
MODES = tuple(READING_MODES)  # checked against the schema (the close-ups draw them too)
# the artifact measures of the reading figure: (metric, label, the coach's own value by
# definition: a ratio of the coach to itself is 1, its delay to itself 0)
READING_ROWS = [
    ("liftoff_snap_ratio", "lift-off snap ratio, trainee / coach", 1.0),
    ("touchdown_slowdown_ratio", "touchdown slowdown ratio, coach / trainee", 1.0),
    ("liftoff_delay_crossing_ms", "lift-off delay from the floor crossing (ms)", 0.0)]
METRICS = tuple(k for k, _, _ in READING_ROWS)  # checked against the schema
# the thresholds: a slowdown ratio at most MATTRESS is a mattress, at least NO_MATTRESS
# none; a zone smooths the toe-off when the strict switch's snap is SNAP_CURE times the
# dissymmetric one's
MATTRESS, NO_MATTRESS, SNAP_CURE = 0.7, 0.9, 1.3
SLOWDOWN_THRESHOLDS = [(MATTRESS, "%g: mattress below" % MATTRESS),
                       (NO_MATTRESS, "%g: no mattress above" % NO_MATTRESS)]


def reading_of(sch, run):
    """the run's readings of the paper (the schema's reading keys, in order), from its
    recorded config (the schema's default where the config lacks one)"""
    return tuple(getpath(run, "config." + k, sch.reading_defaults[k]) for k in sch.reading_keys)


def value_rank(sch, key, v):
    """where a value of a reading sorts: the default first, then in the schema's order"""
    vals = sch.readings[key]["values"]
    return (v != sch.reading_defaults[key], vals.index(v) if v in vals else len(vals), str(v))


def reading_label(sch, rd, swept=()):
    """e.g. 'goal_time step_start, strict_switch coach (default reading)': the column readings,
    and the others the sweep varies (swept: its keys) or that are not at their default"""
    keys, dft = sch.reading_keys, sch.reading_defaults
    lab = ", ".join("%s %s" % (k.split(".")[-1], v) for k, v in zip(keys, rd)
                    if k in COLUMN_READINGS or k in swept or v != dft[k])
    alt = [v for k, v in zip(keys, rd) if v != dft[k]]
    return lab + (" (default reading)" if not alt else " (%s reading)" % " + ".join(alt))


def sorted_readings(sch, rds):
    """readings, the default first, then in the order of the schema's values"""
    return sorted(set(rds), key=lambda rd: tuple(value_rank(sch, k, v)
                                                 for k, v in zip(sch.reading_keys, rd)))


def claims(strict, sym, diss, step_ms=None):
    """which of the paper's claims on walking hold in these runs (metrics of the modes none,
    symmetric, dissymmetric of one reading), judged with the issue's thresholds: snap ratio
    above 1 for the magnetic shoes, the strict switch's at least SNAP_CURE times the
    dissymmetric one's for a zone that smooths the toe-off, slowdown at most MATTRESS for a
    mattress (below NO_MATTRESS: a weak one) and at least NO_MATTRESS for none; with the
    window-free lift-off and touchdown kinks beside them, and the internal step (ms) the
    verdict holds at when known: the verdicts change with the step (docs/walking.md)"""
    def val(mt, key):
        v = metric_value(mt or {}, key)
        return v if np.isfinite(v) else None

    def kink(mt, key):
        v = val(mt, key)
        label = "lift-off" if key.startswith("liftoff") else "touchdown"
        return ", %s kink %s" % (label, fnum(v)) if v is not None else ""
    out = []
    a = val(strict, "liftoff_snap_ratio")
    if a is not None:
        out.append("magnetic shoes without a zone: %s (strict switch snap %s%s)"
                   % ("holds" if a > 1 else "does not hold", fnum(a),
                      kink(strict, "liftoff_kink_ratio")))
    b = val(diss, "liftoff_snap_ratio")
    if a is not None and b:
        out.append("a zone smooths the toe-off: %s (strict / dissymmetric snap %s / %s = %s, "
                   "threshold %g%s)" % ("holds" if a >= SNAP_CURE * b else "does not hold",
                                         fnum(a), fnum(b), fnum(a / b), SNAP_CURE,
                                         kink(diss, "liftoff_kink_ratio")))
    c = val(sym, "touchdown_slowdown_ratio")
    if c is not None:
        out.append("a symmetric zone gives a mattress: %s (slowdown %s%s)"
                   % ("holds" if c <= MATTRESS else "only a weak one, above %g" % MATTRESS
                      if c < NO_MATTRESS else "does not hold", fnum(c),
                      kink(sym, "touchdown_kink_ratio")))
    d = val(diss, "touchdown_slowdown_ratio")
    if d is not None:
        out.append("the automaton has no mattress: %s (slowdown %s)"
                   % ("holds" if d >= NO_MATTRESS else "does not hold", fnum(d)))
    if not out:
        return ""
    at = "at an internal step of %s ms: " % fnum(step_ms) if step_ms else ""
    return (at + "; ".join(out) + "; at the paper's 40 ms step the zone's smooth toe-off and "
            "mattress appear, and they fade as the step shrinks while the magnetic shoes stay "
            "(step_size.png, docs/walking.md, \"The artifacts against the step\")")


def readings_fig(sw, out):
    """the artifact measures against the zone thickness, one column per reading of the paper,
    one line per mode (and per frame rate when the sweep has several)"""
    kt = "correction.thickness"
    sch = sw.schema
    rk = [k for k in COLUMN_READINGS if k in sw.values]
    if not rk or kt not in sw.values:
        return None, ("the sweep does not vary %s together with %s (its keys: %s)"
                      % (" or ".join(COLUMN_READINGS), kt, ", ".join(sw.keys) or "none"))
    modes = [m for m in READING_MODES if any(sw.mode(r) == m for r in sw.walk)]
    if not modes:
        return None, "the sweep has none of the modes %s" % ", ".join(READING_MODES)
    thick = sorted(sw.values[kt])
    fps = sorted(sw.values["fps"]) if "fps" in sw.values else [None]
    fref = sw.ref.get("fps")
    others = [f for f in fps if not same(f, fref)]
    held = {k: v for k, v in sw.ref.items()
            if k not in sch.reading_keys and k not in (kt, "fps")}
    tab, coach = {}, {}
    for r in sw.walk:
        if all(same(r["params"].get(k), v) for k, v in held.items()):
            key = (reading_of(sch, r), sw.mode(r), r["params"].get("fps"), r["params"][kt])
            tab[key] = r["metrics"]
            if sw.mode(r) == "coach":
                for m in READING_ROWS:
                    coach.setdefault(m[0], r["metrics"].get(m[0]))
    readings = sorted_readings(sch, (rd for rd, _, _, _ in tab))
    swept = list(sw.values)
    x = np.arange(len(thick))
    dodge = 0.06
    styles = ["--", "-.", (0, (6, 2, 1, 2, 1, 2)), (0, (1, 1))]
    fig, axs = plt.subplots(len(READING_ROWS), len(readings),
                            figsize=(4.2 * len(readings) + 0.9, 9.4), squeeze=False,
                            sharey="row", sharex=True)
    for j, rd in enumerate(readings):
        for i, (key, label, cval) in enumerate(READING_ROWS):
            a = axs[i][j]
            cv = coach.get(key)
            cv = cval if not isinstance(cv, (int, float)) else cv
            a.axhline(cv, color="0.6", lw=3, alpha=0.5, zorder=0)
            if key == "touchdown_slowdown_ratio":
                for v, lab in SLOWDOWN_THRESHOLDS:
                    a.axhline(v, color="k", lw=0.9, ls=":")
                    a.text(x[-1] + 0.3, v, lab, fontsize=6.5, ha="right", va="bottom")
            for mi, m in enumerate(modes):
                # the modes a little apart sideways, so that equal values stay visible
                xm = x + dodge * (mi - 0.5 * (len(modes) - 1))
                for f in [fref] + others:
                    y = [metric_value(tab.get((rd, m, f, w), {}), key) for w in thick]
                    main = f is None or same(f, fref)
                    a.plot(xm, y, color=MODE_COLORS[m], lw=1.6 if main else 0.9,
                           ls="-" if main else styles[others.index(f) % len(styles)],
                           marker=MODE_MARKERS[m] if main else None, ms=4, mfc="w",
                           mew=1.2, alpha=1 if main else 0.8, zorder=3 if main else 2)
            a.set_xticks(x)
            a.set_xticklabels([fnum(100 * w) for w in thick], fontsize=7.5)
            a.set_xlim(-0.3, len(thick) - 0.7)
            a.tick_params(labelsize=7.5)
            a.grid(alpha=0.25)
            if i == 0:
                a.set_title(reading_label(sch, rd, swept), fontsize=8.5)
            if j == 0:
                a.set_ylabel(label, fontsize=8)
            if i == len(READING_ROWS) - 1:
                a.set_xlabel("zone thickness (cm; the swept values)", fontsize=8)
    hs = [Line2D([], [], color=MODE_COLORS[m], lw=1.6, marker=MODE_MARKERS[m], ms=4, mfc="w",
                 mew=1.2, label=MODE_TITLES[m]) for m in modes]
    hs.append(Line2D([], [], color="0.6", lw=3, alpha=0.5,
                     label="coach (its own value: 1 for a ratio, 0 for the delay)"))
    hs.append(Line2D([], [], color="k", lw=0.9, ls=":", label="slowdown thresholds %g / %g" % (MATTRESS, NO_MATTRESS)))
    if others:
        hs.append(Line2D([], [], color="k", lw=1.8, label="%s fps (thick)" % fmt(fref)))
        hs += [Line2D([], [], color="k", lw=0.9, ls=styles[n % len(styles)],
                      label="%s fps" % fmt(f)) for n, f in enumerate(others)]
    ncol = max(1, min(len(hs), int(fig.get_figwidth() / 2.9)))
    fig.legend(handles=hs, loc="lower center", ncol=ncol, fontsize=7.5, frameon=False)
    heldtxt = ", ".join("%s = %s" % (k, fmt(v)) for k, v in held.items())
    fig.suptitle("Readings of the paper: the artifact measures against the zone thickness, one "
                 "column per reading%s" % ((" (%s)" % heldtxt) if heldtxt else ""), fontsize=10)
    nleg = (len(hs) + ncol - 1) // ncol
    fig.tight_layout(rect=(0, 0.01 + 0.024 * nleg, 1, 0.97))
    path = save_fig(fig, os.path.join(out, "readings.png"))

    # the caption: the values at the reference zone, the mattress verdict, the frame rates
    wref = sw.ref.get(kt)
    at, verdicts = [], []
    for rd in readings:
        vals = []
        for m in modes:
            mt = tab.get((rd, m, fref, wref))
            if mt is None:
                continue
            vals.append("%s %s / %s / %s ms" % (m, *(fnum(v) if np.isfinite(v) else "no event"
                                                     for v in (metric_value(mt, k)
                                                               for k, _, _ in READING_ROWS))))
        at.append("%s: %s" % (reading_label(sch, rd, swept), ", ".join(vals)))
        verdict = claims(*(tab.get((rd, m, fref, wref)) for m in ("none", "symmetric",
                                                                  "dissymmetric")))
        if verdict:
            verdicts.append("%s: %s" % (reading_label(sch, rd, swept), verdict))
    pts = [(metric_value(mt, "touchdown_slowdown_ratio"), rd, m, f, w)
           for (rd, m, f, w), mt in tab.items() if m in modes]
    pts = [p for p in pts if np.isfinite(p[0])]
    cap = ("The artifact measures of docs/metrics.md (taken on every internal step) against "
           "the zone thickness, one column per reading of the paper found in the sweep "
           "(docs/transition.md, \"Readings of the paper\"), one colour per mode (separating is "
           "the project's variant, beyond the paper; the modes' points a little apart "
           "sideways so that equal values stay visible%s). Top: the lift-off snap ratio (trainee "
           "over coach; 1 = as abrupt as the coach's own lift-off); middle: the touchdown "
           "slowdown ratio (the coach's descent time through the %s -> %s mm band over the "
           "trainee's; 1 = no mattress, below 1 = slowed), with the issue's thresholds %g "
           "(a mattress below it) and %g (no mattress above it) dotted; bottom: the lift-off "
           "delay from the coach's floor crossing (ms). Grey: the coach's own value. A missing "
           "point: no such event in the run. At %s = %s%s (snap / slowdown / delay): %s."
           % (("; the other swept keys at %s" % heldtxt) if heldtxt else "",
              fnum(1e3 * band_top(sch, sw.walk[0])),
              fnum(1e3 * band_bottom(sch, sw.walk[0])), MATTRESS, NO_MATTRESS,
              kt, fmt(wref), (", %s fps" % fmt(fref)) if fref is not None else "",
              "; ".join(at)))
    if verdicts:
        cap += (" Which of the paper's claims (section 5) hold there, with the issue's "
                "thresholds: %s." % "; ".join(verdicts))
    for fs, what in ([(fref, "at %s fps" % fmt(fref))] if others else []) + [(None, None)]:
        sel = [p for p in pts if fs is None or same(p[3], fs)]
        zs = [p for p in sel if p[2] in ("symmetric", "dissymmetric") and p[4] > 0]
        if not sel:
            continue
        lo = min(sel, key=lambda p: p[0])
        cap += (" %s the lowest slowdown ratio is %s (%s, %s, zone %s cm%s); %d of the %d "
                "points of symmetric and dissymmetric with a zone are below %g and %d below %g."
                % ("Over every point drawn" + (" (every frame rate)" if others else "")
                   if what is None else what[0].upper() + what[1:] + ",",
                   fnum(lo[0]), lo[2], reading_label(sch, lo[1], swept), fnum(100 * lo[4]),
                   (", %s fps" % fmt(lo[3])) if lo[3] is not None else "",
                   sum(p[0] < NO_MATTRESS for p in zs), len(zs), NO_MATTRESS,
                   sum(p[0] < MATTRESS for p in zs), MATTRESS))
    if others:
        # frame-rate stability: the largest difference from the reference frame rate at one
        # reading, mode and zone, for each other frame rate
        diffs = []
        for f in others:
            per = []
            for key, _, _ in READING_ROWS:
                best = None
                for rd in readings:
                    for m in modes:
                        for w in thick:
                            u = metric_value(tab.get((rd, m, fref, w), {}), key)
                            v = metric_value(tab.get((rd, m, f, w), {}), key)
                            if np.isfinite(u) and np.isfinite(v) and (
                                    best is None or abs(v - u) > best[0]):
                                best = (abs(v - u), rd, m, w)
                if best:
                    per.append("%s %s (%s, %s, zone %s cm)"
                               % (key, fnum(best[0]), best[2],
                                  reading_label(sch, best[1], swept), fnum(100 * best[3])))
            diffs.append("%s fps: %s" % (fmt(f), "; ".join(per)))
        cap += (" Thin lines: the other frame rates, the same colour (%s). The largest "
                "difference from %s fps at one reading, mode and zone, %s."
                % (", ".join("%s fps %s" % (fmt(f), "dashed" if n == 0 else
                                             "dash-dot" if n == 1 else "patterned")
                             for n, f in enumerate(others)), fmt(fref), "; at ".join(diffs)))
    return path, cap
