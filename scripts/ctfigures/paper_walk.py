"""Paper figures of the walk: Fig. 1 (the correction loop against Coach-Trainee), Fig. 5 (the
dissymmetric automaton) and Fig. 6 (the foot's four points, drawn and rendered)."""
import json
import os
import shutil
import subprocess

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.patches import Circle, FancyArrowPatch

from .common import POINTS, SIDES, fnum, getpath, save_fig
from .events import contact_height, cycle_window, liftoff_frame, long_periods, zone_in_effect
from .sweep import coach_metric

# the metrics the captions quote (checked against the schema)
METRICS = ("coach_penetration_max_mm", "joint_rms_deg", "joint_vel_jump_max_deg_s")
MODES = ("coach", "loop", "dissymmetric")  # the modes these figures draw (checked likewise)


def pick_joints(tr, s):
    """the two leg joints whose velocity the loop changes most (RMS of the velocity difference
    trainee - coach over the whole run)"""
    names = sorted({k.split("_", 1)[1].rsplit("_", 2)[0] for k in tr.c
                    if k.startswith(s + "_") and k.endswith("_t_deg")})
    score = []
    for j in names:
        dv = np.diff(tr.joint(s, j, "t") - tr.joint(s, j, "c")) / tr.dt
        cv = np.diff(tr.joint(s, j, "c")) / tr.dt
        score.append((float(np.sqrt(np.mean(dv ** 2))), float(np.ptp(cv)), j))
    score.sort(reverse=True)
    return [j for _, _, j in score[:2]], {j: v for v, _, j in score}


def fig1(sw, out):
    """Fig. 1 into out: (path, caption) or (None, why not)"""
    loop, ct = sw.reference("loop"), sw.reference("dissymmetric")
    tl, tc = sw.traj(loop), sw.traj(ct)
    if tl is None or tc is None:
        return None, "needs the `loop` and `dissymmetric` runs with trajectories"
    s = "r"
    joints, score = pick_joints(tl, s)
    t0, t1 = cycle_window(sw, ct, tc, 1)
    fig, ax = plt.subplots(3, 2, figsize=(11, 8.6), sharex=True, sharey="row")
    cols = [(tl, loop, "(a) simple correction loop (mode loop): configuration tracking"),
            (tc, ct, "(c) Coach-Trainee (mode dissymmetric): corrects its previous pose")]
    colors = ["C0", "C2"]
    vel = {}
    for j, (tr, run, title) in enumerate(cols):
        k = tr.window(t0, t1)
        t = tr.t[k]
        a = ax[0][j]
        a.plot(t, 1e3 * tr.lowest(s, "t")[k], color="C3", lw=1.6, label="trainee")
        a.plot(t, 1e3 * tr.lowest(s, "c")[k], color="k", ls="--", lw=1.1, label="coach")
        a.axhline(1e3 * getpath(run, "config.correction.floor", 0.0), color="k", lw=0.8,
                  label="floor (TI)")
        a.set_title(title, fontsize=9)
        if j == 0:
            a.set_ylabel("right foot, lowest point (mm)")
        a.legend(fontsize=7, loc="upper left")
        a = ax[1][j]
        for jn, cj in zip(joints, colors):
            a.plot(t, tr.joint(s, jn, "c")[k], color=cj, ls="--", lw=1.2,
                   label="%s, coach" % jn)
            a.plot(t, tr.joint(s, jn, "t")[k], color=cj, lw=1.6, label="%s, trainee" % jn)
        if j == 0:
            a.set_ylabel("right joint angle (deg)")
        a.legend(fontsize=7, loc="best", ncol=2)
        a = ax[2][j]
        tm = 0.5 * (t[1:] + t[:-1])
        for jn, cj in zip(joints, colors):
            vc = np.diff(tr.joint(s, jn, "c")[k]) / tr.dt
            vt = np.diff(tr.joint(s, jn, "t")[k]) / tr.dt
            vel[(j, jn)] = float(np.sqrt(np.mean((vt - vc) ** 2)))
            a.plot(tm, vc, color=cj, ls="--", lw=1.2, label="%s, coach" % jn)
            a.plot(tm, vt, color=cj, lw=1.6, label="%s, trainee" % jn)
        if j == 0:
            a.set_ylabel("right joint velocity (deg/s)")
        a.set_xlabel("time (s)")
        a.legend(fontsize=7, loc="best", ncol=2)
        if j == 0:
            a.set_title("(b) the loop loses the coach's kinematics: joint velocities", fontsize=9)
        else:
            a.set_title("(c) the coach's kinematics kept: joint velocities", fontsize=9)
    fig.suptitle("Fig. 1: correction loop against Coach-Trainee over one gait cycle "
                 "(%s)" % sw.setting(ct), fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "fig1_correction_loop.png"))
    ml, mc = loop["metrics"], ct["metrics"]
    cap = ("Right leg over one gait cycle (t = %s to %s s, from a right heel strike of the coach) "
           "of run `%s` (left column) and run `%s` (right column); dashed: the coach, solid: the "
           "trainee. Top: the lowest of the foot's four points; the coach goes %s mm through "
           "the floor. Middle and bottom: the two joints whose velocity the loop changes most "
           "(%s), their angles and their velocities (finite differences over frames). The loop "
           "(a) restarts from the current coach pose at every frame and tracks its configuration "
           "(joint RMS %s deg over the run, against %s deg for Coach-Trainee) but not its "
           "velocity (b): RMS velocity difference in this cycle %s and %s deg/s against %s and "
           "%s deg/s, largest joint-velocity jump %s deg/s against %s (coach %s). "
           "Coach-Trainee (c) corrects its previous corrected pose and follows the coach's "
           "increments."
           % (fnum(t0), fnum(t1), loop["id"], ct["id"],
              fnum(ml["coach_penetration_max_mm"]), " and ".join(joints),
              fnum(ml["joint_rms_deg"]), fnum(mc["joint_rms_deg"]),
              fnum(vel[(0, joints[0])]), fnum(vel[(0, joints[1])]),
              fnum(vel[(1, joints[0])]), fnum(vel[(1, joints[1])]),
              fnum(ml["joint_vel_jump_max_deg_s"]), fnum(mc["joint_vel_jump_max_deg_s"]),
              fnum(coach_metric(sw, "joint_vel_jump_max_deg_s", loop))))
    return path, cap


def fig5(sw, out):
    """Fig. 5 into out: (path, caption) or (None, why not)"""
    run, tr, why = sw.reference_traj("dissymmetric")
    if tr is None:
        return None, why
    t0, t1 = cycle_window(sw, run, tr, 2)
    k = tr.window(t0, t1)
    t = tr.t[k]
    ti = getpath(run, "config.correction.floor", 0.0)
    w = getpath(run, "config.correction.thickness", 0.0)
    fig = plt.figure(figsize=(13, 8.2))
    gs = fig.add_gridspec(4, 2, width_ratios=[3.2, 1], height_ratios=[2, 1, 2, 1])
    counts = {}
    ax0 = None
    for i, s in enumerate(("r", "l")):
        a = fig.add_subplot(gs[2 * i, 0], sharex=ax0)
        ax0 = ax0 or a
        st = tr.c["%s_state" % s][k]
        zone = zone_in_effect(run, tr, s)[k]
        a.fill_between(t, 1e3 * ti, 1e3 * (ti + zone), step="mid", color="C1", alpha=0.3,
                       label="zone in effect (INVERSE: %s mm, DIRECT: 0)" % fnum(1e3 * w))
        a.plot(t, 1e3 * tr.lowest(s, "c")[k], color="0.5", ls="--", lw=1.3, label="coach")
        a.plot(t, 1e3 * tr.lowest(s, "t")[k], color="C0", lw=1.6, label="trainee")
        a.axhline(1e3 * ti, color="k", lw=0.8)
        a.set_ylabel("%s foot, lowest\npoint (mm)" % SIDES[s])
        a.set_title("%s leg" % SIDES[s], fontsize=9)
        a.legend(fontsize=7, loc="upper right", ncol=3)
        a.set_ylim(top=1e3 * max(tr.lowest(s, "t")[k].max(), tr.lowest(s, "c")[k].max()) * 1.4)
        a.tick_params(labelbottom=False)
        b = fig.add_subplot(gs[2 * i + 1, 0], sharex=ax0)
        b.fill_between(t, 0, st, step="mid", color="C2", alpha=0.25, label="state (1 = INVERSE)")
        b.step(t, st, where="mid", color="C2", lw=1.2)
        b.plot(t, tr.c["%s_f" % s][k], color="C4", lw=1.4, label="f")
        up = [x for x in range(1, len(k)) if st[x] > st[x - 1]]
        dn = [x for x in range(1, len(k)) if st[x] < st[x - 1]]
        b.plot(t[up], np.ones(len(up)), "^", color="C3", ms=6, label="DIRECT -> INVERSE")
        b.plot(t[dn], np.zeros(len(dn)), "v", color="k", ms=6, label="INVERSE -> DIRECT")
        counts[s] = (len(up), len(dn))
        b.set_ylim(-0.15, 1.75)
        b.set_yticks([0, 1])
        b.set_yticklabels(["DIRECT\nf = 0", "INVERSE\nf = 1"], fontsize=7)
        b.legend(fontsize=6.5, loc="upper center", ncol=4)
        if i == 1:
            b.set_xlabel("time (s)")
        else:
            b.tick_params(labelbottom=False)
    # the automaton, with the run's own transition counts
    a = fig.add_subplot(gs[:, 1])
    a.set_xlim(0, 1)
    a.set_ylim(0, 1)
    a.set_aspect("equal")
    a.set_axis_off()
    for (x, y), name, zone in (((0.5, 0.8), "DIRECT", 0.0), ((0.5, 0.25), "INVERSE", w)):
        a.add_patch(Circle((x, y), 0.14, fc="C2" if name == "INVERSE" else "w", alpha=0.3,
                           ec="k"))
        a.add_patch(Circle((x, y), 0.14, fc="none", ec="k"))
        a.text(x, y + 0.02, name, ha="center", va="center", fontsize=10, weight="bold")
        a.text(x, y - 0.05, "zone %s mm" % fnum(1e3 * zone), ha="center", va="center",
               fontsize=7)
    tot = {tt["leg"]: tt for tt in getpath(run, "diagnostics.transitions", [])}
    a.add_patch(FancyArrowPatch((0.36, 0.74), (0.36, 0.31), connectionstyle="arc3,rad=0.4",
                                arrowstyle="-|>", mutation_scale=14, color="C3"))
    a.add_patch(FancyArrowPatch((0.64, 0.31), (0.64, 0.74), connectionstyle="arc3,rad=0.4",
                                arrowstyle="-|>", mutation_scale=14, color="k"))
    a.text(0.02, 0.53, "f = 1\n(strict test\nmeets the floor:\nheel strike, or\n"
           "a toe brushing it)\n\n%s" %
           "\n".join("%s: %d" % (leg, tot[leg]["direct_to_inverse"]) for leg in tot),
           fontsize=7, va="center", color="C3")
    a.text(0.98, 0.53, "f = 0\n(trainee\nabove TD:\nleft the zone)\n\n%s" %
           "\n".join("%s: %d" % (leg, tot[leg]["inverse_to_direct"]) for leg in tot),
           fontsize=7, va="center", ha="right")
    a.set_title("the automaton of each leg\n(transitions in the whole run)", fontsize=9)
    fig.suptitle("Fig. 5: the dissymmetric automaton over two gait cycles, both legs "
                 "(run %s: %s)" % (run["id"], sw.setting(run)), fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "fig5_automaton.png"))
    cap = ("Run `%s` from t = %s to %s s (two gait cycles of the coach). Per leg: the lowest "
           "point of the coach (dashed) and the trainee, with the zone in effect shaded "
           "(%s mm while the leg is INVERSE, none while it is DIRECT: heel strike is a strict "
           "switch, toe-off goes through the zone); below, the leg's state and f. A toe that "
           "brushes the floor in swing also meets the strict test and switches. In this "
           "window the right leg switches DIRECT -> INVERSE %d and INVERSE -> DIRECT %d times, "
           "the left one %d and %d; over the whole run (run.json diagnostics) %s."
           % (run["id"], fnum(t0), fnum(t1), fnum(1e3 * w), counts["r"][0], counts["r"][1],
              counts["l"][0], counts["l"][1],
              "; ".join("%s %d and %d" % (leg, v["direct_to_inverse"], v["inverse_to_direct"])
                        for leg, v in tot.items())))
    return path, cap


def fig6_drawn(sw, out):
    """Fig. 6 drawn from trajectory.csv into out: (path, caption) or (None, why not)"""
    run, tr, why = sw.reference_traj("dissymmetric")
    if tr is None:
        return None, why
    s = "r"
    ev, per = long_periods(sw.schema, run, tr, s, "t")
    t0, _ = cycle_window(sw, run, tr, 1)
    per = [p for p in per if tr.t[p[0]] >= t0 and p[0] >= 1] or per
    if not per:
        return None, "no stance period of the trainee's right foot"
    a0, e0 = per[0]
    lof = liftoff_frame(ev.z, a0, e0, contact_height(sw.schema, run))
    deep = a0 + int(np.argmin(tr.lowest(s, "c")[a0:e0]))
    frames = [("touchdown", a0), ("coach deepest in the floor", deep),
              ("last frame before lift-off", (lof if lof is not None else e0) - 1)]
    ti = getpath(run, "config.correction.floor", 0.0)
    geo = []  # per frame: x0, {body: (xs, zs)} in mm
    for _, f in frames:
        x0 = tr.c["%s_heel_x_t" % s][f]
        geo.append({b: (1e3 * (np.array([tr.c["%s_%s_x_%s" % (s, p, b)][f] for p in POINTS]) - x0),
                        1e3 * np.array([tr.c["%s_%s_z_%s" % (s, p, b)][f] for p in POINTS]))
                    for b in ("t", "c")})
    fig, axs = plt.subplots(1, 3, figsize=(14, 5.4))
    mk = {"heel": "o", "foot_base": "s", "toe_base": "D", "toe_tip": "^"}
    lift = {"heel": (0, 9, "center"), "foot_base": (-8, -14, "right"),
            "toe_base": (8, 8, "left"), "toe_tip": (0, -14, "center")}
    for a, (name, f), g in zip(axs, frames, geo):
        for body, col, ls, lab in (("c", "0.45", "--", "coach"), ("t", "C0", "-", "trainee")):
            xs, zs = g[body]
            a.plot(xs[:2], zs[:2], ls, color=col, lw=2, label="%s: heel - foot_base (foot)" % lab)
            a.plot(xs[2:], zs[2:], ls, color=col, lw=1.2,
                   label="%s: toe_base - toe_tip (toes)" % lab)
            a.plot(xs[1:3], zs[1:3], ":", color=col, lw=0.8)
            for p, x, z in zip(POINTS, xs, zs):
                a.plot(x, z, mk[p], color=col, ms=7, mfc=col if body == "t" else "w")
                if body == "t":
                    a.annotate(p, (x, z), textcoords="offset points", xytext=lift[p][:2],
                               ha=lift[p][2], fontsize=7, color="C0")
        act = int(tr.c["%s_active" % s][f])
        if 0 <= act < len(POINTS):
            p = POINTS[act]
            a.plot(g["t"][0][act], g["t"][1][act], "o", ms=16, mfc="none", mec="C3", mew=1.5,
                   label="driving point of the last step")
        else:
            p = "sole corner %d" % act
        zone = zone_in_effect(run, tr, s)[f]
        if zone > 0:
            a.axhspan(1e3 * ti, 1e3 * (ti + zone), color="C1", alpha=0.2,
                      label="transition zone in effect")
        a.axhline(1e3 * ti, color="k", lw=0.9, label="floor (TI)")
        allx = np.concatenate([g[b][0] for b in g])
        allz = np.concatenate([g[b][1] for b in g] + [[1e3 * ti]])
        span = max(np.ptp(allx), np.ptp(allz)) + 60
        cx, cz = 0.5 * (allx.min() + allx.max()), 0.5 * (allz.min() + allz.max())
        a.set_xlim(cx - span / 2, cx + span / 2)
        a.set_ylim(cz - span / 2, cz + span / 2)
        a.set_aspect("equal", adjustable="box")
        a.set_xlabel("x - trainee heel x (mm)")
        a.set_ylabel("height z (mm)")
        a.set_title("%s, t = %s s\nleg %s, driving point %s\nMuJoCo geometry to the floor: "
                    "trainee %s mm, coach %s mm"
                    % (name, fnum(tr.t[f]),
                       "INVERSE" if tr.c["%s_state" % s][f] > 0.5 else "DIRECT", p,
                       fnum(1e3 * tr.c["%s_geo_t" % s][f]), fnum(1e3 * tr.c["%s_geo_c" % s][f])),
                    fontsize=8)
    axs[0].legend(fontsize=6.5, loc="upper left")
    fig.suptitle("Fig. 6: the four points submitted to the floor constraint, right foot seen "
                 "from the side (run %s, drawn from trajectory.csv)" % run["id"], fontsize=10)
    fig.tight_layout()
    path = save_fig(fig, os.path.join(out, "fig6_foot_points.png"))
    gf = [1e3 * tr.c["%s_geo_t" % s][f] for _, f in frames]
    cap = ("Drawn from the trajectory (not rendered): the heel and foot_base (moved by the "
           "ankle) and the toe_base and toe_tip (moved by the toe joint too) of the right foot "
           "of run `%s`, side view, at the trainee's touchdown (t = %s s), the frame of its "
           "stance where the coach is deepest in the floor (t = %s s) and its last frame before "
           "lift-off (t = %s s); x relative to the "
           "trainee's heel, trainee filled and blue, coach open and dashed. The circled point "
           "is the one that drove the leg's last step (the trainee's lowest%s). The titles give "
           "MuJoCo's signed distance of the foot geometry to the floor (negative: penetration; "
           "here %s mm for the trainee): the four points lie on the sole's midline, so the "
           "sole's edge can be through the floor while they are on it."
           % (run["id"], fnum(tr.t[frames[0][1]]), fnum(tr.t[frames[1][1]]),
              fnum(tr.t[frames[2][1]]),
              "" if getpath(run, "config.correction.points", "paper") == "paper" else
              "; with correction.points = %s a sole corner, not drawn, may drive"
              % getpath(run, "config.correction.points"),
              ", ".join(fnum(v) for v in gf)))
    return path, cap


def fig6_render(sw, out, data_dir, mode):
    """`ct render RUN_DIR -o OUTDIR --foot` when the program has it: (path, caption, note)"""
    run = sw.reference("dissymmetric")
    if mode == "never":
        return None, None, "`ct render` not tried (--render never)"
    if not sw.ct or run is None:
        return None, None, "`ct render` not tried (no ct or no dissymmetric run)"
    p = subprocess.run([sw.ct, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    if "render" not in p.stdout.split():
        return None, None, "this `ct` has no `render` command"
    rd = sw.run_dir(run)
    if rd is None:
        return None, None, "no run directory to render"
    od = os.path.join(data_dir, "render")
    src = os.path.join(od, "foot_points.png")
    if os.path.exists(src):
        os.remove(src)
    cmd = [sw.ct, "render", rd, "-o", od, "--foot", "--quiet"]
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        cmd = ["xvfb-run", "-a"] + cmd
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           timeout=300)
    except subprocess.TimeoutExpired:
        return None, None, "`%s` timed out" % " ".join(cmd)
    if p.returncode != 0 or not os.path.exists(src) or os.path.getsize(src) == 0:
        return None, None, ("`%s` failed (exit %d): %s"
                            % (" ".join(cmd), p.returncode, p.stderr.strip()[-300:]))
    dst = os.path.join(out, "fig6_foot_points_render.png")
    tmp = "%s.tmp.%d" % (dst, os.getpid())
    shutil.copyfile(src, tmp)
    os.replace(tmp, dst)
    rel = lambda p: os.path.relpath(p, sw.dir)  # noqa: E731
    cap = ("The right foot of run `%s` as MuJoCo draws it, with its four constrained points, "
           "rendered by `%sct render %s -o %s --foot` (its output "
           "figure-data/render/foot_points.png)."
           % (run["id"], "xvfb-run -a " if cmd[0] == "xvfb-run" else "", rel(rd), rel(od)))
    try:
        with open(os.path.join(od, "render.json")) as fp:
            info = json.load(fp).get("foot_points", {})
        pts = info.get("points_m", {})
        cap += (" The frame is the one `ct render` chose, t = %s s (frame %s); the points' "
                "heights there (render.json): %s."
                % (fnum(info["t"]), info["frame"],
                   ", ".join("%s %s mm" % (p, fnum(1e3 * pts[p][2])) for p in POINTS if p in pts)))
    except (OSError, ValueError, KeyError, TypeError, IndexError):
        pass
    return dst, cap, "rendered by `ct render`"
