"""Paper figures of the transition function: Fig. 2 (the zone along a foot), Fig. 3 (its
variables Tg, d, D, Delta and f around a toe-off and a heel strike) and Fig. 4 (the surface
f(d, Delta) of `ct transition --grid 41`)."""
import os
import subprocess

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.patches import FancyArrowPatch

from .common import SIDES, fnum, getpath, save_fig
from .events import contact_height, cycle_window, liftoff_frame, long_periods

GRID = 41  # the grid of Fig. 4, as the issue asks: `ct transition --grid 41`
METRICS = ()  # the captions quote no metric
MODES = ("symmetric", "dissymmetric")  # the modes these figures draw (checked against the schema)


def fig2(sw, out):
    """Fig. 2 into out: (path, caption) or (None, why not)"""
    run, tr, why = sw.reference_traj("symmetric")
    if tr is None:
        return None, why
    s = "r"
    ti = getpath(run, "config.correction.floor", 0.0)
    w = getpath(run, "config.correction.thickness", 0.0)
    t0, t1 = cycle_window(sw, run, tr, 1)
    k = tr.window(t0, t1)
    t = tr.t[k]
    zt, zc = 1e3 * tr.lowest(s, "t")[k], 1e3 * tr.driving_z(s, "c")[k]
    zcl = np.where(np.isnan(zc), 1e3 * tr.lowest(s, "c")[k], np.nan)  # where a corner drives
    goal = 1e3 * tr.c["%s_goal" % s][k]
    fig, ax = plt.subplots(2, 1, figsize=(10, 6.6), sharex=True,
                           gridspec_kw={"height_ratios": [3, 1.2]})
    a = ax[0]
    zcall = np.where(np.isnan(zc), zcl, zc)
    lo = min(zcall.min(), zt.min(), 1e3 * ti)
    hi = max(zcall.max(), zt.max(), 1e3 * (ti + w))
    pad = 0.06 * (hi - lo)
    a.axhspan(lo - pad, 1e3 * ti, color="C3", alpha=0.08, label="x < TI: constraint violated")
    if w > 0:
        a.axhspan(1e3 * ti, 1e3 * (ti + w), color="C1", alpha=0.25,
                  label="transition zone TI < x < TD")
    a.axhspan(1e3 * (ti + w), hi + pad, color="C2", alpha=0.06,
              label="x > TD: direct kinematics")
    a.axhline(1e3 * ti, color="k", lw=0.9)
    a.axhline(1e3 * (ti + w), color="C1", lw=0.9, ls="-.")
    a.plot(t, zt, color="C0", lw=1.7, label="trainee, lowest of its four points (x_t)")
    a.plot(t, zc, color="k", ls="--", lw=1.1, label="coach, the same point (x_c)")
    if np.isfinite(zcl).any():
        a.plot(t, zcl, color="0.5", ls=":", lw=1.1,
               label="coach, lowest of its four points (a corner drives)")
    a.plot(t, goal, color="C3", ls=":", lw=1.6, label="trainee goal clamp(x_c, TI, TD)")
    a.text(t[0], 1e3 * ti, " TI = %s mm" % fnum(1e3 * ti), va="bottom", fontsize=8)
    a.text(t[0], 1e3 * (ti + w), " TD = %s mm" % fnum(1e3 * (ti + w)), va="bottom", fontsize=8)
    a.set_ylim(lo - pad, hi + pad)
    a.set_ylabel("height of the right foot's driving point (mm)")
    a.legend(fontsize=7, loc="upper right")
    a.set_title("inequality constraint x >= TI with a transition zone of %s mm, along the right "
                "foot of run %s" % (fnum(1e3 * w), run["id"]), fontsize=9)
    a = ax[1]
    a.plot(t, tr.c["%s_f" % s][k], color="C4", lw=1.5, label="f")
    a.set_ylim(-0.05, 1.05)
    a.set_ylabel("transition f")
    a.set_xlabel("time (s)")
    a.legend(fontsize=7, loc="upper right")
    fig.suptitle("Fig. 2: the transition zone along a walking foot trajectory (mode symmetric, "
                 "%s)" % sw.setting(run), fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "fig2_transition_zone.png"))
    cap = ("The floor constraint x >= TI (TI = %s mm) with its transition zone up to TD = %s mm, "
           "over one gait cycle (t = %s to %s s) of run `%s`. x is the height of the right "
           "foot's driving point: the trainee's lowest of its four points, and the same point "
           "on the coach (its curve jumps when the driving point changes)%s. While the "
           "coach is under TI the trainee's goal is TI; inside the zone it is the coach's "
           "height; above TD it is TD, and the trainee copies the coach (f = 0). Bottom: f of "
           "the last internal step before each frame: 1 while the trainee stands on the floor, "
           "0 once it is above TD, between while it crosses the zone."
           % (fnum(1e3 * ti), fnum(1e3 * (ti + w)), fnum(t0), fnum(t1), run["id"],
              corner_note(run)))
    return path, cap


def corner_note(run):
    """what the caption says when sole corners may drive (correction.points not paper)"""
    if getpath(run, "config.correction.points", "paper") == "paper":
        return ""
    return ("; this run's candidates also include the sole boxes' corners "
            "(correction.points = %s), whose heights trajectory.csv does not hold: where a "
            "corner drives, the coach's curve is its lowest of the four points (dotted) and "
            "the trainee's lowest of the four is not the driving point"
            % getpath(run, "config.correction.points"))


def fig3(sw, out):
    """Fig. 3 into out: (path, caption) or (None, why not)"""
    run, tr, why = sw.reference_traj("symmetric")
    if tr is None:
        return None, why
    s = "r"
    ti = getpath(run, "config.correction.floor", 0.0)
    w = getpath(run, "config.correction.thickness", 0.0)
    if w <= 0:
        return None, "the reference symmetric run has a zero-thickness zone"
    ev, per = long_periods(sw.schema, run, tr, s, "t")
    t0, _ = cycle_window(sw, run, tr, 1)
    los = [liftoff_frame(ev.z, a, e, contact_height(sw.schema, run)) for a, e in per]
    los = [x for x in los if x is not None and tr.t[x] >= t0]
    tds = [a for a, _ in per if a >= 1 and tr.t[a] >= t0]
    if not los or not tds:
        return None, "no lift-off or touchdown of the trainee's right foot after t = %s s" % t0
    half = 0.12
    wins = [("toe-off", tr.t[los[0]]), ("heel strike", tr.t[tds[0]])]
    fig = plt.figure(figsize=(13.5, 6.6))
    gs = fig.add_gridspec(2, 3, width_ratios=[1, 1, 0.8])
    xn = lambda z: (z - ti) / w  # noqa: E731
    snap = None
    for j, (name, tcen) in enumerate(wins):
        k = tr.window(tcen - half, tcen + half)
        t = tr.t[k]
        a = fig.add_subplot(gs[0, j])
        a.axhspan(0, 1, color="C1", alpha=0.2, label="zone (0 = TI, 1 = TD)")
        a.plot(t, xn(tr.driving_z(s, "c")[k]), "--o", color="0.4", ms=2.5, lw=1.2,
               label="coach (x_c - TI)/(TD - TI)")
        zcl = np.where(np.isnan(tr.driving_z(s, "c")[k]), tr.lowest(s, "c")[k], np.nan)
        if np.isfinite(zcl).any():
            a.plot(t, xn(zcl), ":", color="0.5", lw=1.1,
                   label="coach, lowest of its four (a corner drives)")
        a.plot(t, xn(tr.lowest(s, "t")[k]), "-o", color="C0", ms=2.5, lw=1.5,
               label="trainee (x_t - TI)/(TD - TI)")
        a.plot(t, tr.c["%s_tg" % s][k], "-", color="C3", lw=2.2, alpha=0.6, label="Tg")
        a.axvline(tcen, color="C3", lw=0.8, ls=":")
        a.set_ylabel("normalised height")
        a.set_title("%s at t = %s s: heights in zone units" % (name, fnum(tcen)), fontsize=9)
        a.legend(fontsize=6.5, loc="best")
        a = fig.add_subplot(gs[1, j])
        a.plot(t, tr.c["%s_tg" % s][k], color="C3", lw=3.5, alpha=0.35, label="Tg")
        a.plot(t, tr.c["%s_d" % s][k], "--", color="C3", lw=1.2, label="d (= Tg here)")
        a.plot(t, tr.c["%s_D" % s][k], color="C0", lw=3.5, alpha=0.35, label="D")
        a.plot(t, tr.c["%s_delta" % s][k], "--", color="C0", lw=1.2,
               label="$\\Delta$ (= D here)")
        a.plot(t, tr.c["%s_f" % s][k], "-o", color="C4", ms=2.5, lw=1.5, label="f")
        a.axhline(0, color="k", lw=0.6)
        a.axvline(tcen, color="C3", lw=0.8, ls=":")
        a.set_xlabel("time (s)")
        a.set_ylabel("transition variables (zone units)")
        a.legend(fontsize=6.5, loc="best", ncol=2)
        lo, hi = np.percentile(np.r_[tr.c["%s_D" % s][k], 0, 1], [0, 100])
        a.set_ylim(max(lo, -2.5) - 0.1, min(hi, 2.5) + 0.1)
        # the snapshot: a frame whose step had the coach inside the zone and 0 < f < 1
        f, tg = tr.c["%s_f" % s][k], tr.c["%s_tg" % s][k]
        cand = [i for i in range(len(k)) if 0.02 < f[i] < 0.98 and 0 < tg[i] < 1]
        if snap is None and cand:
            snap = k[cand[0]]
    a = fig.add_subplot(gs[:, 2])
    if snap is not None:
        tg, d, D = (tr.c["%s_%s" % (s, v)][snap] for v in ("tg", "d", "D"))
        dl, f = tr.c["%s_delta" % s][snap], tr.c["%s_f" % s][snap]
        xt = tg - D  # the trainee's normalised height the step saw
        a.axhspan(0, 1, color="C1", alpha=0.2)
        a.axhline(0, color="k", lw=1)
        a.axhline(1, color="C1", lw=1, ls="-.")
        a.text(0.02, 0, "TI", va="bottom", fontsize=9)
        a.text(0.02, 1, "TD", va="bottom", fontsize=9)
        a.plot([0.35], [tg], "s", color="0.4", ms=9, label="coach x_c (Tg = %s)" % fnum(tg))
        a.plot([0.75], [xt], "o", color="C0", ms=9, label="trainee x_t")
        a.plot([0.35, 0.75], [tg, tg], ":", color="C3", lw=1.5, label="goal")
        a.add_patch(FancyArrowPatch((0.2, 0), (0.2, d), arrowstyle="<->", mutation_scale=12,
                                    color="C3"))
        a.text(0.22, d / 2, "d = %s" % fnum(d), color="C3", fontsize=9, va="center")
        a.add_patch(FancyArrowPatch((0.85, xt), (0.85, tg), arrowstyle="->", mutation_scale=12,
                                    color="C0"))
        a.text(0.87, (xt + tg) / 2, "D = %s\n$\\Delta$ = %s" % (fnum(D), fnum(dl)), color="C0",
               fontsize=9, va="center")
        a.set_xlim(0, 1.3)
        a.set_ylim(min(-0.3, xt - 0.2), max(1.3, xt + 0.2))
        a.set_xticks([])
        a.set_ylabel("normalised height (x - TI) / (TD - TI)")
        a.legend(fontsize=7, loc="upper right")
        a.set_title("one step, frame t = %s s: f(d, $\\Delta$) = %s" % (fnum(tr.t[snap]), fnum(f)),
                    fontsize=9)
    else:
        a.text(0.5, 0.5, "no frame with 0 < f < 1 and\nthe coach inside the zone", ha="center",
               va="center", transform=a.transAxes)
        a.set_axis_off()
    fig.suptitle("Fig. 3: the variables Tg, d, D and $\\Delta$ of the transition function around "
                 "a toe-off and a heel strike (right foot, mode symmetric, %s)" % sw.setting(run),
                 fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "fig3_transition_variables.png"))
    cap = ("Run `%s`, right foot, +-%s s around the trainee's first lift-off (t = %s s) and "
           "touchdown (t = %s s) of the cycle of Fig. 2. Top: the heights of the coach's and the "
           "trainee's driving point in zone units, 0 at TI and 1 at TD (TD - TI = %s mm), with "
           "Tg, the coach's clamped place in the zone. Bottom: d, D, Delta and f as recorded "
           "from the last internal step before each frame (evaluated on the trainee's previous "
           "corrected pose, so they lag the frame's heights by up to one step). For the floor "
           "(TD > TI, signe = +1) d = Tg and Delta = D: the dashed lines lie on the wide ones. "
           "D is not clamped: above TD it goes below -1 and f = 0."
           % (run["id"], fnum(half), fnum(wins[0][1]), fnum(wins[1][1]), fnum(1e3 * w)))
    if snap is not None:
        cap += (" Right: the step of the frame t = %s s drawn as the paper's Fig. 3: the coach "
                "at Tg = %s inside the zone sets the goal, d = %s is the goal's distance to TI, "
                "D = %s the trainee's deviation from the goal, and f(d, Delta) = %s."
                % (fnum(tr.t[snap]), fnum(tr.c["r_tg"][snap]), fnum(tr.c["r_d"][snap]),
                   fnum(tr.c["r_D"][snap]), fnum(tr.c["r_f"][snap])))
    return path, cap


def fig4(sw, out, data_dir):
    """Fig. 4 into out, its CSV into data_dir: (path, caption) or (None, why not)"""
    if not sw.ct:
        return None, "no `ct` program found (use --ct or build build/)"
    csv_path = os.path.join(data_dir, "transition_grid%d.csv" % GRID)
    p = subprocess.run([sw.ct, "transition", "--grid", str(GRID), "-o", csv_path],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        return None, "`ct transition --grid %d` failed: %s" % (GRID, p.stderr.strip())
    g = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
    ds, dls = np.unique(g[:, 0]), np.unique(g[:, 1])
    F = g[:, 2].reshape(len(ds), len(dls))  # d is the outer loop
    DL, Dd = np.meshgrid(dls, ds)
    fig = plt.figure(figsize=(12.5, 5.4))
    a = fig.add_subplot(1, 2, 1, projection="3d")
    surf = a.plot_surface(Dd, DL, F, cmap="viridis", rstride=1, cstride=1, linewidth=0.1,
                          edgecolor="k", antialiased=True)
    a.set_xlabel("d (normalised goal distance to TI)")
    a.set_ylabel("$\\Delta$ (signed normalised deviation)")
    a.set_zlabel("f")
    a.view_init(elev=28, azim=-128)
    a.set_box_aspect(None, zoom=0.85)
    a.set_title("surface f(d, $\\Delta$)", fontsize=9)
    fig.colorbar(surf, ax=a, shrink=0.6, pad=0.1, label="f")
    a = fig.add_subplot(1, 2, 2)
    cs = a.contourf(Dd, DL, F, levels=np.linspace(0, 1, 11), cmap="viridis")
    a.contour(Dd, DL, F, levels=np.linspace(0, 1, 11)[1:-1], colors="k", linewidths=0.4)
    fig.colorbar(cs, ax=a, label="f")
    # the (d, Delta) pairs the walking run met inside the zone
    run = sw.reference("symmetric") or sw.reference("dissymmetric")
    tr = sw.traj(run) if run else None
    nvis = 0
    if tr is not None:
        for s, mk in (("r", "o"), ("l", "^")):
            sel = (tr.c["%s_f" % s] > 0) & (tr.c["%s_f" % s] < 1)
            nvis += int(sel.sum())
            a.scatter(tr.c["%s_d" % s][sel], tr.c["%s_delta" % s][sel], s=22, marker=mk,
                      c=tr.c["%s_f" % s][sel], cmap="viridis", vmin=0, vmax=1,
                      edgecolors="C3", linewidths=0.8,
                      label="%s foot" % SIDES[s])
        a.legend(fontsize=7, loc="lower right")
    a.set_xlabel("d (normalised goal distance to TI)")
    a.set_ylabel("$\\Delta$ (signed normalised deviation)")
    a.set_title("contour map (levels every 0.1)%s" % (
        "\nmarkers: steps of run %s with 0 < f < 1, filled with their f" % run["id"]
        if tr is not None else ""), fontsize=9)
    fig.suptitle("Fig. 4: the normalised transition function f(d, $\\Delta$) "
                 "(`ct transition --grid %d`)" % GRID, fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "fig4_transition_surface.png"))
    cap = ("f(d, Delta) on the %d x %d grid written by `ct transition --grid %d` (d in [%s, %s], "
           "Delta in [%s, %s]; the CSV plotted is [figure-data/%s](figure-data/%s)). f is 0 for "
           "Delta <= d - 1, 1 for Delta >= d and the cubic step between (errata of "
           "shared/paper/NOTES.md), so the contours are parallel lines: f depends on Delta - d, "
           "i.e. on where the trainee is in the zone only."
           % (len(ds), len(dls), GRID, fnum(ds[0]), fnum(ds[-1]), fnum(dls[0]), fnum(dls[-1]),
              os.path.basename(csv_path), os.path.basename(csv_path)))
    if tr is not None:
        cap += (" Right, red-edged markers: the %d (d, Delta) pairs of the frames of run `%s` "
                "whose last step had 0 < f < 1 (both feet), filled with the f the run recorded: "
                "they lie in the band and their colour matches the surface's."
                % (nvis, run["id"]))
    return path, cap
