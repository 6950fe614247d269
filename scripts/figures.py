#!/usr/bin/env python3
"""figures.py RESULTS_DIR [--ct CT] [--select KEY=VALUE]... [--render auto|never] [--quiet]

Every figure of a finished sweep into RESULTS_DIR/figures/ and the report RESULTS_DIR/report.md
(with RESULTS_DIR/summary.md, the summary table alone). Reads only what the project wrote:
metrics.json and sweep.json of the sweep, runs/<id>/trajectory.csv, the CSV of
`ct transition --grid 41`, and, when the sweep ran without trajectories, the trajectories of
the few runs it needs, replayed with `ct run` into RESULTS_DIR/figure-data/<id>/. No number
shown in a figure or a caption is typed here. Figures and data sources: docs/figures.md.
"""
import argparse
import copy
import json
import math
import os
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, FancyArrowPatch  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POINTS = ["heel", "foot_base", "toe_base", "toe_tip"]
MODES = ["coach", "loop", "none", "symmetric", "dissymmetric", "separating"]
# how a mode is named in a figure; separating is the project's own variant
MODE_TITLES = {"coach": "coach", "loop": "loop", "none": "none (zero-thickness zone)",
               "symmetric": "symmetric zone", "dissymmetric": "dissymmetric automaton",
               "separating": "separating (beyond the paper)"}
MODE_COLORS = {"none": "C0", "symmetric": "C1", "dissymmetric": "C2", "separating": "C4"}
MODE_MARKERS = {"none": "o", "symmetric": "s", "dissymmetric": "^", "separating": "D"}
# the readings of the paper (docs/transition.md, "Readings of the paper") and their defaults
READING_KEYS = ["correction.goal_time", "correction.strict_switch", "correction.leave_inverse"]
READING_DEFAULTS = {"correction.goal_time": "step_start", "correction.strict_switch": "coach",
                    "correction.leave_inverse": "f_zero"}
# the reference value of a swept key when the sweep has it (else the middle of the list)
PREFERRED_REF = dict(READING_DEFAULTS, **{"correction.thickness": 0.02})
READING_MODES = ["none", "symmetric", "dissymmetric", "separating"]
# the artifact measures of the reading figure: (metric, its event count, label, the coach's
# own value by definition: a ratio of the coach to itself is 1, its delay to itself 0)
READING_ROWS = [
    ("liftoff_snap_ratio", "snap_events", "lift-off snap ratio, trainee / coach", 1.0),
    ("touchdown_slowdown_ratio", "slowdown_events",
     "touchdown slowdown ratio, coach / trainee", 1.0),
    ("liftoff_delay_crossing_ms", "liftoff_crossing_events",
     "lift-off delay from the floor crossing (ms)", 0.0)]
# a measure is meaningless (0 by convention, docs/metrics.md) when its event count is 0
EVENT_COUNTS = {k: c for k, c, _, _ in READING_ROWS}
EVENT_COUNTS.update({"liftoff_delay_ms": "liftoff_events",
                     "liftoff_accel_ratio": "liftoff_events",
                     "touchdown_speed_ratio": "touchdown_events",
                     "touchdown_lag_mm": "touchdown_events"})
# the thresholds on the slowdown ratio: below 0.7 a mattress, above 0.9 none
SLOWDOWN_THRESHOLDS = [(0.7, "0.7: mattress below"), (0.9, "0.9: no mattress above")]
SIDES = {"r": "right", "l": "left"}
TIMINGS = ("us_per_frame", "frame_cost_vs_kinematics")  # the two non-deterministic metrics
DPI = 110
GRID = 41  # the grid of Fig. 4, as the issue asks: `ct transition --grid 41`
FIGURES = ["artifacts", "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "maps", "readings",
           "readings_closeups"]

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
    ("joint_rms_deg", "joint rms deg"),
    ("joint_vel_jump_max_deg_s", "vel jump deg/s"),
    ("direct_fraction", "direct frac"),
    ("step_shortenings", "shortenings"),
    ("loop_iterations_per_frame", "loop it/frame"),
    ("us_per_frame", "us/frame"),
]

# sweep maps: file, title, [(metric, label with unit, colour map, centre or None)]
MAPS = [
    ("sweep_penetration.png", "Penetration of the floor",
     [("penetration_max_mm", "geometry penetration, max (mm)", "magma_r", None),
      ("points_penetration_max_mm", "four-point penetration, max (mm)", "magma_r", None)]),
    ("sweep_liftoff.png", "Lift-off (toe-off): magnetic shoes",
     [("liftoff_snap_ratio", "lift-off snap ratio, trainee / coach", "RdBu_r", 1.0),
      ("liftoff_delay_crossing_ms", "lift-off delay from the crossing (ms)", "RdBu_r", 0.0),
      ("liftoff_delay_ms", "lift-off delay, trainee - coach (ms)", "viridis", None),
      ("liftoff_accel_ratio", "lift-off acceleration ratio, trainee / coach", "RdBu_r", 1.0)]),
    ("sweep_touchdown.png", "Touchdown (heel strike): mattress",
     [("touchdown_slowdown_ratio", "touchdown slowdown ratio, coach / trainee", "RdBu_r", 1.0),
      ("touchdown_speed_ratio", "touchdown speed ratio, trainee / coach", "RdBu_r", 1.0),
      ("touchdown_lag_mm", "touchdown lag height (mm)", "viridis", None)]),
    ("sweep_fidelity.png", "Fidelity to the coach",
     [("joint_rms_deg", "joint RMS, trainee - coach (deg)", "viridis", None),
      ("joint_vel_jump_max_deg_s", "largest joint velocity jump (deg/s)", "viridis", None)]),
]
FILES = {  # the files of each figure in RESULTS_DIR/figures/
    "artifacts": ["artifacts.png"], "fig1": ["fig1_correction_loop.png"],
    "fig2": ["fig2_transition_zone.png"], "fig3": ["fig3_transition_variables.png"],
    "fig4": ["fig4_transition_surface.png"], "fig5": ["fig5_automaton.png"],
    "fig6": ["fig6_foot_points.png", "fig6_foot_points_render.png"],
    "maps": [m[0] for m in MAPS], "readings": ["readings.png"],
    "readings_closeups": ["readings_closeups.png"]}


# ---------------------------------------------------------------- small helpers

def fmt(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "%.3g" % v
    return str(v)


def fnum(v, digits=3):
    """a number for a caption, %.<digits>g"""
    return ("%%.%dg" % digits) % v


def cell(v):
    """a value in a map cell: about three significant digits in little room"""
    if abs(v) >= 100:
        return "%.0f" % v
    if abs(v) >= 10:
        return "%.1f" % v
    return "%.2f" % v


def write_text(path, text):
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as fp:
        fp.write(text)
    os.replace(tmp, path)


def save_fig(fig, path):
    tmp = "%s.tmp.%d" % (path, os.getpid())
    fig.savefig(tmp, format="png", dpi=DPI)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def getpath(obj, dotted, default=None):
    for part in dotted.split("."):
        if not isinstance(obj, dict) or part not in obj:
            return default
        obj = obj[part]
    return obj


def same(a, b):
    return json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)


# ---------------------------------------------------------------- trajectories and events

class Traj:
    """trajectory.csv of a walking run: columns by name as float arrays"""

    def __init__(self, path):
        with open(path) as fp:
            head = fp.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        self.path = path
        self.c = {k: data[:, i] for i, k in enumerate(head)}
        self.t = self.c["t"]
        self.n = len(self.t)
        self.dt = float(self.t[1] - self.t[0]) if self.n > 1 else 1.0

    def lowest(self, s, body):
        """lowest of the four points of leg s ('r', 'l') of body ('t' trainee, 'c' coach), m"""
        return np.min([self.c["%s_%s_z_%s" % (s, p, body)] for p in POINTS], axis=0)

    def driving_z(self, s, body):
        """height on body of the point that drove leg s's last step (r_active), m; NaN when
        it is not one of the four points of the file (a sole corner, correction.points =
        corners)"""
        act = self.c["%s_active" % s].astype(int)
        zs = np.array([self.c["%s_%s_z_%s" % (s, p, body)] for p in POINTS]
                      + [np.full(self.n, np.nan)])
        return zs[np.where((act >= 0) & (act < len(POINTS)), act, len(POINTS)),
                  np.arange(self.n)]

    def joint(self, s, j, body):
        return self.c["%s_%s_%s_deg" % (s, j, body)]

    def window(self, a, b):
        return np.nonzero((self.t >= a - 1e-9) & (self.t <= b + 1e-9))[0]


def stance_periods(z, dt, h):
    """stance periods [a, e) of a lowest-point series, the rule of docs/metrics.md: frames with
    z <= h, gaps shorter than 0.1 s merged, periods shorter than 0.05 s dropped"""
    min_stance, min_swing = math.ceil(0.05 / dt), math.ceil(0.1 / dt)
    n, k, per = len(z), 0, []
    while k < n:
        while k < n and z[k] > h:
            k += 1
        if k >= n:
            break
        a = k
        while k < n and z[k] <= h:
            k += 1
        if per and a - per[-1][1] < min_swing:
            per[-1][1] = k
        else:
            per.append([a, k])
    return [(a, e) for a, e in per if e - a >= min_stance]


def liftoff_frame(z, a, e, h):
    """first frame after the period's lowest instant more than h above its minimum (None when
    the period runs to the end)"""
    if e >= len(z):
        return None
    kmin = a + int(np.nonzero(z[a:e] == z[a:e].min())[0][-1])
    above = np.nonzero(z[kmin:] > z[a:e].min() + h)[0]
    return kmin + int(above[0]) if len(above) else None


class Events:
    """stance periods, touchdown and lift-off frames of one leg of one body"""

    def __init__(self, tr, s, body, h):
        self.z = tr.lowest(s, body)
        self.periods = stance_periods(self.z, tr.dt, h)
        self.touchdowns = [a for a, _ in self.periods if a >= 1]
        self.liftoffs = [k for k in (liftoff_frame(self.z, a, e, h) for a, e in self.periods)
                         if k is not None]


# ---------------------------------------------------------------- the sweep

class Sweep:
    def __init__(self, results, ct, selects, notes):
        self.dir = results
        self.ct = ct
        self.notes = notes
        path = os.path.join(results, "metrics.json")
        try:
            with open(path) as fp:
                self.data = json.load(fp)
        except (OSError, ValueError) as e:
            sys.exit("figures.py: %s: %s (is the sweep finished?)" % (path, e))
        self.sweep_cfg = {}
        try:
            with open(os.path.join(results, "sweep.json")) as fp:
                self.sweep_cfg = json.load(fp)
        except (OSError, ValueError):
            pass
        self.name = self.data.get("name") or self.sweep_cfg.get("name") or "sweep"
        self.description = self.sweep_cfg.get("description", "")
        self.runs = self.data.get("runs", [])
        self.ok = [r for r in self.runs if "metrics" in r]
        self.failed = [r for r in self.runs if "metrics" not in r]
        self.walk = [r for r in self.ok if r.get("experiment") == "walk"]
        self.keys = list(self.ok[0]["params"].keys()) if self.ok else []
        self.values = {}  # sweep key -> its distinct values, in run order
        for k in self.keys:
            vals = []
            for r in self.ok:
                v = r["params"].get(k)
                if not any(same(v, u) for u in vals):
                    vals.append(v)
            self.values[k] = vals
        # reference values of the swept keys other than the mode: the default reading of a
        # reading key and a 2 cm zone when the sweep has them, else the middle of each list
        self.ref = {}
        for k in self.keys:
            if k != "correction.mode":
                if k in PREFERRED_REF and any(same(PREFERRED_REF[k], u)
                                              for u in self.values[k]):
                    self.ref[k] = PREFERRED_REF[k]
                else:
                    self.ref[k] = self.values[k][len(self.values[k]) // 2]
        for kv in selects:
            k, _, v = kv.partition("=")
            if k not in self.values:
                sys.exit("figures.py: --select %s: %s is not a key of this sweep (%s)"
                         % (kv, k, ", ".join(self.keys) or "no keys"))
            try:
                v = json.loads(v)
            except ValueError:
                pass
            if not any(same(v, u) for u in self.values[k]):
                sys.exit("figures.py: --select %s: not one of the sweep's values %s"
                         % (kv, json.dumps(self.values[k])))
            self.ref[k] = v
        self.traj_cache = {}
        self.replays = {}  # id -> (reproduced metrics?, the metrics that differ)
        self.dirs = {}  # id -> the directory with its trajectory (or None)

    @staticmethod
    def mode(run):
        return getpath(run, "config.correction.mode", "")

    def reference(self, mode, over=None):
        """the run of this mode at the reference values (those of over, a dict swept key ->
        value, replacing them), or None"""
        want = dict(self.ref)
        want.update(over or {})
        for r in self.walk:
            if self.mode(r) == mode and all(same(r["params"].get(k), v)
                                            for k, v in want.items()):
                return r
        return None

    @staticmethod
    def setting(run):
        """the walking setting of a run, from its recorded config"""
        c = run["config"]
        return "coach %s at %s m/s, legs x%s, zone %s mm" % (
            getpath(c, "coach.source", "?"), fnum(getpath(c, "coach.speed", float("nan"))),
            fnum(getpath(c, "walker.leg_scale", float("nan"))),
            fnum(1e3 * getpath(c, "correction.thickness", float("nan"))))

    def ref_label(self):
        if not self.ref:
            return "the sweep's only setting"
        return ", ".join("%s = %s" % (k, fmt(v)) for k, v in self.ref.items())

    def run_dir(self, run):
        """a directory holding the run's run.json and trajectory.csv (replayed if needed)"""
        if run["id"] not in self.dirs:
            d = os.path.join(self.dir, "runs", run["id"])
            if not os.path.exists(os.path.join(d, "trajectory.csv")):
                d = self.replay(run)
            self.dirs[run["id"]] = d
        return self.dirs[run["id"]]

    def reference_traj(self, mode):
        """(the reference run of a mode, its trajectory, None) or (run, None, why not)"""
        run = self.reference(mode)
        tr = self.traj(run)
        if tr is None:
            return run, None, "needs the `%s` run with a trajectory" % mode
        return run, tr, None

    def traj(self, run):
        if run is None:
            return None
        if run["id"] not in self.traj_cache:
            d = self.run_dir(run)
            self.traj_cache[run["id"]] = Traj(os.path.join(d, "trajectory.csv")) if d else None
        return self.traj_cache[run["id"]]

    def replay(self, run):
        """run the recorded config again with output.trajectory true into figure-data/<id>/"""
        d = os.path.join(self.dir, "figure-data", run["id"])
        cfg = copy.deepcopy(run["config"])
        cfg.setdefault("output", {})["trajectory"] = True
        old = None
        try:
            with open(os.path.join(d, "run.json")) as fp:
                old = json.load(fp)
        except (OSError, ValueError):
            pass
        if not (old and same(old.get("config"), cfg)
                and os.path.exists(os.path.join(d, "trajectory.csv"))):
            if not self.ct:
                self.notes.append("run %s has no trajectory and no `ct` was found to replay it "
                                  "(use --ct or build build/)" % run["id"])
                return None
            os.makedirs(d, exist_ok=True)
            cfg_path = os.path.join(d, "config.json")
            write_text(cfg_path, json.dumps(cfg, indent=1) + "\n")
            p = subprocess.run([self.ct, "run", cfg_path, "-o", d, "--quiet"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            if p.returncode != 0:
                self.notes.append("replay of run %s failed: %s" % (run["id"], p.stderr.strip()))
                return None
            with open(os.path.join(d, "run.json")) as fp:
                old = json.load(fp)
        # the replay must give the sweep's metrics (the timings aside)
        bad = []
        for k, v in run["metrics"].items():
            w = old.get("metrics", {}).get(k)
            if k in TIMINGS:
                continue
            if not (isinstance(v, (int, float)) and isinstance(w, (int, float))
                    and abs(v - w) <= 1e-9 * max(1.0, abs(v))):
                if not same(v, w):
                    bad.append(k)
        self.replays[run["id"]] = (not bad, ", ".join(bad))
        return d


# ---------------------------------------------------------------- summary table

def table(runs):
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
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def text_table(head, rows):
    w = [max([len(h)] + [len(r[i]) for r in rows]) for i, h in enumerate(head)]
    return "\n".join("  ".join(c.rjust(w[i]) for i, c in enumerate(cells))
                     for cells in [head] + rows)


# ---------------------------------------------------------------- windows

def contact_height(run):
    return getpath(run, "config.metrics.contact_height", 0.005)


def cycle_window(sw, run, tr, ncycles):
    """ncycles gait cycles from a right touchdown of the coach (the second one when the run is
    long enough; touchdowns of stance periods, not of a toe brushing the floor): (t0, t1)"""
    _, per = long_periods(run, tr, "r", "c")
    td = [a for a, _ in per if a >= 1]
    cyc = getpath(run, "diagnostics.coach_cycle_s", None)
    i = 1 if len(td) >= ncycles + 2 else 0
    if len(td) > i + ncycles:
        return tr.t[td[i]], tr.t[td[i + ncycles]]
    t0 = tr.t[td[i]] if len(td) > i else tr.t[0]
    t1 = t0 + ncycles * cyc if cyc else tr.t[-1]
    return t0, min(t1, tr.t[-1])


def long_periods(run, tr, s, body):
    """stance periods lasting at least a quarter of the coach's cycle (not a toe brush)"""
    ev = Events(tr, s, body, contact_height(run))
    cyc = getpath(run, "diagnostics.coach_cycle_s", None) or (tr.t[-1] - tr.t[0])
    return ev, [(a, e) for a, e in ev.periods if (e - a) * tr.dt >= 0.25 * cyc]


def zone_in_effect(run, tr, s):
    """thickness of the zone the leg used at each frame (m): the mode's rule"""
    mode, w = Sweep.mode(run), getpath(run, "config.correction.thickness", 0.0)
    if mode == "symmetric":
        return np.full(tr.n, w)
    if mode == "dissymmetric":
        return np.where(tr.c["%s_state" % s] > 0.5, w, 0.0)
    return np.zeros(tr.n)


# ---------------------------------------------------------------- Fig. 1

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


def coach_metric(sw, key, like):
    """a metric of the coach run with the same swept values (but the mode) as run like"""
    for r in sw.walk:
        if sw.mode(r) == "coach" and all(same(r["params"].get(k), v)
                                         for k, v in like["params"].items()
                                         if k != "correction.mode"):
            return r["metrics"].get(key, float("nan"))
    return float("nan")


# ---------------------------------------------------------------- Fig. 2 and 3

def fig2(sw, out):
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
    if getpath(run, "config.correction.points", "paper") == "paper":
        return ""
    return ("; this run's candidates also include the sole boxes' corners "
            "(correction.points = %s), whose heights trajectory.csv does not hold: where a "
            "corner drives, the coach's curve is its lowest of the four points (dotted) and "
            "the trainee's lowest of the four is not the driving point"
            % getpath(run, "config.correction.points"))


def fig3(sw, out):
    run, tr, why = sw.reference_traj("symmetric")
    if tr is None:
        return None, why
    s = "r"
    ti = getpath(run, "config.correction.floor", 0.0)
    w = getpath(run, "config.correction.thickness", 0.0)
    if w <= 0:
        return None, "the reference symmetric run has a zero-thickness zone"
    ev, per = long_periods(run, tr, s, "t")
    t0, _ = cycle_window(sw, run, tr, 1)
    los = [liftoff_frame(ev.z, a, e, contact_height(run)) for a, e in per]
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


# ---------------------------------------------------------------- Fig. 4

def fig4(sw, out, data_dir):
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


# ---------------------------------------------------------------- Fig. 5

def fig5(sw, out):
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
    a.text(0.02, 0.53, "f = 1\n(strict test\nmeets the floor:\nheel strike, or\na toe brushing it)\n\n%s" %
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


# ---------------------------------------------------------------- Fig. 6

def fig6_drawn(sw, out):
    run, tr, why = sw.reference_traj("dissymmetric")
    if tr is None:
        return None, why
    s = "r"
    ev, per = long_periods(run, tr, s, "t")
    t0, _ = cycle_window(sw, run, tr, 1)
    per = [p for p in per if tr.t[p[0]] >= t0 and p[0] >= 1] or per
    if not per:
        return None, "no stance period of the trainee's right foot"
    a0, e0 = per[0]
    lof = liftoff_frame(ev.z, a0, e0, contact_height(run))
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
           "rendered by `%sct render %s -o %s --foot` (its output figure-data/render/foot_points.png)."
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


# ---------------------------------------------------------------- close-ups of the artifacts

LIFTOFF_WIN = (0.1, 0.06)  # the close-ups' windows, s before and after the coach's crossing
TOUCHDOWN_WIN = (0.1, 0.04)


def crossings(t, z, level, up):
    """the times where z crosses level upwards (up) or downwards, linear between frames"""
    if up:
        idx = np.nonzero((z[:-1] <= level) & (z[1:] > level))[0]
    else:
        idx = np.nonzero((z[:-1] > level) & (z[1:] <= level))[0]
    return [float(t[i] + (level - z[i]) / (z[i + 1] - z[i]) * (t[i + 1] - t[i])) for i in idx]


def coach_centres(run, tr, s):
    """the centres of the close-ups, from the coach (the same in every mode): the time its
    lowest point comes up through the contact height at the end of its second long stance of
    leg s (the first when there is only one), and the time it comes down through it at the
    start of one; None when the run has neither"""
    h = contact_height(run)
    ev, per = long_periods(run, tr, s, "c")
    los = [crossings(tr.t[e - 1:e + 1], ev.z[e - 1:e + 1], h, True) for _, e in per if e < tr.n]
    tds = [crossings(tr.t[a - 1:a + 1], ev.z[a - 1:a + 1], h, False) for a, _ in per if a >= 1]
    los, tds = [x[0] for x in los if x], [x[0] for x in tds if x]
    if not los or not tds:
        return None
    return los[min(1, len(los) - 1)], tds[min(1, len(tds) - 1)]


def reading_of(run):
    """the run's readings of the paper (READING_KEYS), from its recorded config"""
    return tuple(getpath(run, "config." + k, READING_DEFAULTS[k]) for k in READING_KEYS)


def reading_label(rd, with_leave=False):
    """e.g. 'goal_time step_start, strict_switch coach (default reading)'"""
    gt, ss, li = rd
    lab = "goal_time %s, strict_switch %s" % (gt, ss)
    if with_leave or li != READING_DEFAULTS["correction.leave_inverse"]:
        lab += ", leave_inverse %s" % li
    alt = [v for k, v in zip(READING_KEYS, rd) if v != READING_DEFAULTS[k]]
    return lab + (" (default reading)" if not alt else " (%s reading)" % " + ".join(alt))


def closeup(a, run, tr, kind, tc, win, s="r", legend=None):
    """one close-up: the lowest point of leg s of the coach (dashed) and the trainee over
    [tc - win[0], tc + win[1]], the zone in effect shaded, and the marks of the artifact
    measures of docs/metrics.md: for kind 'liftoff' the coach's start of rise and both bodies'
    upward crossings of the contact height, for 'touchdown' the top of the slowdown band and both
    bodies' downward crossings of its bottom"""
    h = contact_height(run)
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
        top = getpath(run, "config.metrics.band_top", 0.03)
        level, up = getpath(run, "config.metrics.band_bottom", 0.001), False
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
        a.set_ylim(1e3 * lo - 3, 1e3 * getpath(run, "config.metrics.band_top", 0.03) * 1.45)
    a.set_xlim(tc - win[0], tc + win[1])
    a.tick_params(labelsize=7)
    if legend:
        a.legend(fontsize=6, loc=legend)


def artifacts(sw, out):
    modes = [m for m in READING_MODES if sw.reference(m)]
    trs = {m: sw.traj(sw.reference(m)) for m in modes}
    modes = [m for m in modes if trs[m] is not None]
    if not modes:
        return None, "needs the none, symmetric, dissymmetric or separating runs with trajectories"
    s = "r"
    refrun, ref = sw.reference(modes[0]), trs[modes[0]]
    cen = coach_centres(refrun, ref, s)
    if cen is None:
        return None, "no lift-off or touchdown of the coach's right foot"
    tlo, ttd = cen
    fig, axes = plt.subplots(2, len(modes), figsize=(3.9 * len(modes), 7.4), squeeze=False,
                             sharey="row")
    for j, mode in enumerate(modes):
        run, tr = sw.reference(mode), trs[mode]
        mt = run["metrics"]
        closeup(axes[0][j], run, tr, "liftoff", tlo, LIFTOFF_WIN, s,
                "upper left" if j == 0 else None)
        closeup(axes[1][j], run, tr, "touchdown", ttd, TOUCHDOWN_WIN, s,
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
                 % (sw.setting(refrun), reading_label(reading_of(refrun))), fontsize=10)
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
    h = contact_height(refrun)
    verdict = claims(*(sw.reference(m)["metrics"] if sw.reference(m) else None
                       for m in ("none", "symmetric", "dissymmetric")))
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
              fnum(1.45e3 * getpath(refrun, "config.metrics.band_top", 0.03)),
              sw.setting(refrun), reading_label(reading_of(refrun)), "; ".join(parts),
              slow, fnum(sw.reference(slow)["metrics"]["touchdown_slowdown_ratio"]),
              snap, fnum(sw.reference(snap)["metrics"]["liftoff_snap_ratio"])))
    if verdict:
        cap += (" Which of the paper's claims (section 5) hold in these runs, with the issue's "
                "thresholds: %s (docs/walking.md, \"The artifact study\")." % verdict)
    return path, cap


# ---------------------------------------------------------------- the readings of the paper

def claims(strict, sym, diss):
    """which of the paper's claims on walking hold in these runs (metrics of the modes none,
    symmetric, dissymmetric of one reading), judged with the issue's thresholds: snap ratio
    above 1 for the magnetic shoes, the strict switch's at least 1.3 times the dissymmetric
    one's for a zone that smooths the toe-off, slowdown at most 0.7 for a mattress (below 0.9:
    a weak one) and at least 0.9 for none"""
    def val(mt, key):
        v = metric_value(mt or {}, key)
        return v if np.isfinite(v) else None
    out = []
    a = val(strict, "liftoff_snap_ratio")
    if a is not None:
        out.append("magnetic shoes without a zone: %s (strict switch snap %s)"
                   % ("holds" if a > 1 else "does not hold", fnum(a)))
    b = val(diss, "liftoff_snap_ratio")
    if a is not None and b:
        out.append("a zone smooths the toe-off: %s (strict / dissymmetric snap %s / %s = %s, "
                   "threshold 1.3)" % ("holds" if a >= 1.3 * b else "does not hold", fnum(a),
                                        fnum(b), fnum(a / b)))
    c = val(sym, "touchdown_slowdown_ratio")
    if c is not None:
        out.append("a symmetric zone gives a mattress: %s (slowdown %s)"
                   % ("holds" if c <= 0.7 else "only a weak one, above 0.7" if c < 0.9
                      else "does not hold", fnum(c)))
    d = val(diss, "touchdown_slowdown_ratio")
    if d is not None:
        out.append("the automaton has no mattress: %s (slowdown %s)"
                   % ("holds" if d >= 0.9 else "does not hold", fnum(d)))
    return "; ".join(out)


def sorted_readings(rds):
    """readings, the default first, then in the order of READING_KEYS' values"""
    return sorted(set(rds), key=lambda rd: tuple((v != READING_DEFAULTS[k], str(v))
                                                 for k, v in zip(READING_KEYS, rd)))


def readings_fig(sw, out):
    """the artifact measures against the zone thickness, one column per reading of the paper,
    one line per mode (and per frame rate when the sweep has several)"""
    kt = "correction.thickness"
    rk = [k for k in ("correction.goal_time", "correction.strict_switch") if k in sw.values]
    if not rk or kt not in sw.values:
        return None, ("the sweep does not vary correction.goal_time or correction.strict_switch "
                      "together with %s (its keys: %s)" % (kt, ", ".join(sw.keys) or "none"))
    modes = [m for m in READING_MODES if any(sw.mode(r) == m for r in sw.walk)]
    if not modes:
        return None, "the sweep has none of the modes %s" % ", ".join(READING_MODES)
    thick = sorted(sw.values[kt])
    fps = sorted(sw.values["fps"]) if "fps" in sw.values else [None]
    fref = sw.ref.get("fps")
    others = [f for f in fps if not same(f, fref)]
    held = {k: v for k, v in sw.ref.items() if k not in READING_KEYS and k not in (kt, "fps")}
    tab, coach = {}, {}
    for r in sw.walk:
        if all(same(r["params"].get(k), v) for k, v in held.items()):
            key = (reading_of(r), sw.mode(r), r["params"].get("fps"), r["params"][kt])
            tab[key] = r["metrics"]
            if sw.mode(r) == "coach":
                for m in READING_ROWS:
                    coach.setdefault(m[0], r["metrics"].get(m[0]))
    readings = sorted_readings(rd for rd, _, _, _ in tab)
    with_leave = "correction.leave_inverse" in sw.values
    x = np.arange(len(thick))
    dodge = 0.06
    styles = ["--", "-.", (0, (6, 2, 1, 2, 1, 2)), (0, (1, 1))]
    fig, axs = plt.subplots(len(READING_ROWS), len(readings),
                            figsize=(4.2 * len(readings) + 0.9, 9.4), squeeze=False,
                            sharey="row", sharex=True)
    for j, rd in enumerate(readings):
        for i, (key, _, label, cval) in enumerate(READING_ROWS):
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
                a.set_title(reading_label(rd, with_leave), fontsize=8.5)
            if j == 0:
                a.set_ylabel(label, fontsize=8)
            if i == len(READING_ROWS) - 1:
                a.set_xlabel("zone thickness (cm; the swept values)", fontsize=8)
    hs = [Line2D([], [], color=MODE_COLORS[m], lw=1.6, marker=MODE_MARKERS[m], ms=4, mfc="w",
                 mew=1.2, label=MODE_TITLES[m]) for m in modes]
    hs.append(Line2D([], [], color="0.6", lw=3, alpha=0.5,
                     label="coach (its own value: 1 for a ratio, 0 for the delay)"))
    hs.append(Line2D([], [], color="k", lw=0.9, ls=":", label="slowdown thresholds 0.7 / 0.9"))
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
                                                               for k, _, _, _ in READING_ROWS))))
        at.append("%s: %s" % (reading_label(rd, with_leave), ", ".join(vals)))
        verdict = claims(*(tab.get((rd, m, fref, wref)) for m in ("none", "symmetric",
                                                                  "dissymmetric")))
        if verdict:
            verdicts.append("%s: %s" % (reading_label(rd, with_leave), verdict))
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
           "trainee's; 1 = no mattress, below 1 = slowed), with the issue's thresholds 0.7 "
           "(a mattress below it) and 0.9 (no mattress above it) dotted; bottom: the lift-off "
           "delay from the coach's floor crossing (ms). Grey: the coach's own value. A missing "
           "point: no such event in the run. At %s = %s%s (snap / slowdown / delay): %s."
           % (("; the other swept keys at %s" % heldtxt) if heldtxt else "",
              fnum(1e3 * getpath(sw.walk[0], "config.metrics.band_top", 0.03)),
              fnum(1e3 * getpath(sw.walk[0], "config.metrics.band_bottom", 0.001)),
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
                "points of symmetric and dissymmetric with a zone are below 0.9 and %d below 0.7."
                % ("Over every point drawn" + (" (every frame rate)" if others else "")
                   if what is None else what[0].upper() + what[1:] + ",",
                   fnum(lo[0]), lo[2], reading_label(lo[1], with_leave), fnum(100 * lo[4]),
                   (", %s fps" % fmt(lo[3])) if lo[3] is not None else "",
                   sum(p[0] < 0.9 for p in zs), len(zs), sum(p[0] < 0.7 for p in zs)))
    if others:
        # frame-rate stability: the largest difference from the reference frame rate at one
        # reading, mode and zone, for each other frame rate
        diffs = []
        for f in others:
            per = []
            for key, _, _, _ in READING_ROWS:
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
                                  reading_label(best[1], with_leave), fnum(100 * best[3])))
            diffs.append("%s fps: %s" % (fmt(f), "; ".join(per)))
        cap += (" Thin lines: the other frame rates, the same colour (%s). The largest "
                "difference from %s fps at one reading, mode and zone, %s."
                % (", ".join("%s fps %s" % (fmt(f), "dashed" if n == 0 else
                                             "dash-dot" if n == 1 else "patterned")
                             for n, f in enumerate(others)), fmt(fref), "; at ".join(diffs)))
    return path, cap


def readings_closeups(sw, out):
    """the close-ups of the artifacts for each goal_time reading (recorded trajectories)"""
    kg = "correction.goal_time"
    if kg not in sw.values:
        return None, "the sweep does not vary %s" % kg
    gts = sorted(sw.values[kg], key=lambda v: (v != READING_DEFAULTS[kg], str(v)))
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
    cen = coach_centres(first, trs[(gts[0], modes[0])], s)
    if cen is None:
        return None, "no lift-off or touchdown of the coach's right foot"
    tlo, ttd = cen
    fig, axs = plt.subplots(2 * len(gts), len(modes),
                            figsize=(3.9 * len(modes), 3.3 * 2 * len(gts) + 0.7), squeeze=False)
    for gi, g in enumerate(gts):
        for j, m in enumerate(modes):
            run, tr = runs[(g, m)], trs[(g, m)]
            mt = run["metrics"]
            rl = reading_label(reading_of(run))
            for ri, (kind, tc, win, name) in enumerate(
                    (("liftoff", tlo, LIFTOFF_WIN, "toe-off"),
                     ("touchdown", ttd, TOUCHDOWN_WIN, "heel strike"))):
                a = axs[2 * gi + ri][j]
                closeup(a, run, tr, kind, tc, win, s,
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
        parts.append("%s: %s" % (reading_label(reading_of(runs[(g, modes[0])])), ", ".join(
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


# ---------------------------------------------------------------- sweep maps

def nanrange(a):
    """(min, max) of the finite values of a, (nan, nan) when there is none"""
    a = np.asarray(a, dtype=float)
    a = a[np.isfinite(a)]
    return (float(a.min()), float(a.max())) if a.size else (float("nan"), float("nan"))


def metric_value(m, key):
    """a metric of a run's metrics m, NaN when it is missing or its event count is 0"""
    v = m.get(key)
    if not isinstance(v, (int, float)) or isinstance(v, bool):
        return float("nan")
    c = EVENT_COUNTS.get(key)
    if c is not None and c in m and not m[c]:
        return float("nan")
    return float(v)


def sweep_maps(sw, out):
    """speed x thickness maps of the MAPS metrics, one panel per mode: [(path, caption)] or a
    reason to skip"""
    ks, kt = "coach.speed", "correction.thickness"
    if ks not in sw.values or kt not in sw.values:
        return [], ("the sweep does not vary both %s and %s (its keys: %s)"
                    % (ks, kt, ", ".join(sw.keys) or "none"))
    speeds = sorted(sw.values[ks])
    thick = sorted(sw.values[kt])
    if len(speeds) < 2 or len(thick) < 2:
        return [], ("the sweep has %d speed(s) and %d thickness(es); the maps need at least two "
                    "of each" % (len(speeds), len(thick)))
    others = {k: v for k, v in sw.ref.items() if k not in (ks, kt)}
    modes = [m for m in MODES if any(sw.mode(r) == m for r in sw.walk)]
    grid = {}
    for r in sw.walk:
        if all(same(r["params"].get(k), v) for k, v in others.items()):
            grid[(sw.mode(r), r["params"][ks], r["params"][kt])] = r["metrics"]
    res = []
    for fname, title, rows in MAPS:
        fig, axs = plt.subplots(len(rows), len(modes), figsize=(2.45 * len(modes) + 1.4,
                                                                3.6 * len(rows)),
                                squeeze=False, constrained_layout=True)
        ranges, beyond = [], []
        for i, (key, label, cmap, centre) in enumerate(rows):
            vals = np.array([[[metric_value(grid.get((m, v, w), {}), key) for w in thick]
                              for v in speeds] for m in modes], dtype=float)
            ranges.append((key,) + nanrange(vals))
            # the colour scale spans the corrected modes; the coach (the violation) may lie
            # beyond it and then takes the end colour
            corr = vals[[j for j, m in enumerate(modes) if m != "coach"]] if len(modes) > 1 \
                else vals
            vmin, vmax = nanrange(corr)
            if not (np.isfinite(vmin) and np.isfinite(vmax)):
                vmin, vmax = (0.5, 2.0) if centre else (0.0, 1.0)
            if vmax <= vmin:
                vmax = vmin + 1
            if centre is not None and centre > 0 and vmin > 0:
                # a ratio: white at the centre (1, as the coach), range symmetric in log
                half = max(abs(math.log(vmax / centre)), abs(math.log(vmin / centre)), 1e-3)
                vmin, vmax = centre * math.exp(-half), centre * math.exp(half)
                norm = LogNorm(vmin=vmin, vmax=vmax)
            elif centre is not None:
                # a signed difference: white at the centre (0, as the coach), range symmetric
                half = max(abs(vmax - centre), abs(vmin - centre), 1e-3)
                vmin, vmax = centre - half, centre + half
                norm = plt.Normalize(vmin=vmin, vmax=vmax)
            else:
                norm = plt.Normalize(vmin=vmin, vmax=vmax)
            lo, hi = nanrange(vals)
            extend = {(False, False): "neither", (True, False): "min", (False, True): "max",
                      (True, True): "both"}[(bool(lo < vmin), bool(hi > vmax))]
            if extend != "neither":
                beyond.append(key)
            for j, m in enumerate(modes):
                a = axs[i][j]
                im = a.pcolormesh(np.arange(len(thick) + 1), np.arange(len(speeds) + 1),
                                  vals[j], cmap=cmap, norm=norm, shading="flat")
                for yi in range(len(speeds)):
                    for xi in range(len(thick)):
                        v = vals[j][yi][xi]
                        if np.isfinite(v):
                            rgba = im.cmap(im.norm(v))
                            lum = 0.299 * rgba[0] + 0.587 * rgba[1] + 0.114 * rgba[2]
                            a.text(xi + 0.5, yi + 0.5, cell(v), ha="center", va="center",
                                   fontsize=5.5, color="k" if lum > 0.5 else "w")
                a.set_xticks(np.arange(len(thick)) + 0.5)
                a.set_xticklabels([fnum(1e3 * w) for w in thick], fontsize=7)
                a.set_yticks(np.arange(len(speeds)) + 0.5)
                a.set_yticklabels([fnum(v) for v in speeds], fontsize=7)
                a.set_xlabel("zone thickness (mm)", fontsize=8)
                if j == 0:
                    a.set_ylabel("coach speed (m/s)", fontsize=8)
                a.set_title("%s\n%s" % (MODE_TITLES.get(m, m), label), fontsize=7.5)
            cb = fig.colorbar(im, ax=list(axs[i]), shrink=0.9, pad=0.01, label=label,
                              extend=extend)
            if isinstance(norm, LogNorm):
                ticks = np.geomspace(vmin, vmax, 5)
                cb.ax.minorticks_off()
                cb.set_ticks(ticks)
                cb.set_ticklabels(["%.2g" % v for v in ticks])
        fig.suptitle(textwrap.fill("%s: speed x zone thickness, one panel per mode%s" % (
            title, (" (%s)" % ", ".join("%s = %s" % (k, fmt(v)) for k, v in others.items()))
            if others else ""), int(9.5 * fig.get_figwidth())), fontsize=10)
        path = save_fig(fig, os.path.join(out, fname))
        cap = ("%s for every speed (rows, m/s) and zone thickness (columns, mm) of the sweep, "
               "one panel per mode, the value in each cell, one colour scale per row spanning "
               "the corrected modes%s; ratios on a log scale, white at 1 (as the coach), "
               "signed delays white at 0; a blank cell: no such event in the run (its count "
               "is 0). %s. (coach and loop do not use the zone, and none and separating "
               "always use a zero-thickness zone, so their panels repeat along the thickness; "
               "separating is the project's variant, beyond the paper.)"
               % (title, (" (the coach's values beyond it, for %s, take the end colour)"
                          % ", ".join(beyond)) if beyond else "",
                  "; ".join("%s from %s to %s" % (k, fnum(lo), fnum(hi))
                            if np.isfinite(lo) else "%s: no event" % k
                            for k, lo, hi in ranges)))
        res.append((path, cap))
    return res, None


# ---------------------------------------------------------------- main

def find_ct(opt):
    if opt:
        if not (os.path.isfile(opt) and os.access(opt, os.X_OK)):
            sys.exit("figures.py: --ct %s: not an executable file" % opt)
        return os.path.abspath(opt)
    cand = os.path.join(REPO, "build", "ct")
    return cand if os.path.isfile(cand) and os.access(cand, os.X_OK) else None


def main():
    ap = argparse.ArgumentParser(
        prog="figures",
        description="Every figure of a finished sweep into RESULTS_DIR/figures/ and the report "
                    "RESULTS_DIR/report.md (docs/figures.md).")
    ap.add_argument("results", metavar="RESULTS_DIR", help="a finished `ct sweep` directory")
    ap.add_argument("--ct", help="the ct program (default: build/ct of this repository)")
    ap.add_argument("--select", action="append", default=[], metavar="KEY=VALUE",
                    help="the swept value of the runs drawn in the trajectory figures "
                         "(default: the default reading of correction.goal_time, "
                         "strict_switch and leave_inverse, thickness 0.02, else the middle "
                         "of each list), e.g. coach.speed=1.3")
    ap.add_argument("--render", choices=["auto", "never"], default="auto",
                    help="auto: Fig. 6 also rendered by `ct render` when ct has it")
    ap.add_argument("--only", metavar="NAME[,NAME...]",
                    help="make only these figures (%s); the report then holds only them"
                    % ", ".join(FIGURES))
    ap.add_argument("--quiet", action="store_true", help="do not print the summary table")
    args = ap.parse_args()
    only = FIGURES
    if args.only:
        only = [x for x in args.only.split(",") if x]
        bad = [x for x in only if x not in FIGURES]
        if bad:
            ap.error("--only: unknown figure %s (choose from %s)"
                     % (", ".join(bad), ", ".join(FIGURES)))
    results = args.results
    notes = []
    sw = Sweep(results, find_ct(args.ct), args.select, notes)
    head, rows = table(sw.runs)
    if not args.quiet:
        print(text_table(head, rows))
    md = markdown(head, rows)
    figs = os.path.join(results, "figures")
    data_dir = os.path.join(results, "figure-data")
    os.makedirs(figs, exist_ok=True)
    os.makedirs(data_dir, exist_ok=True)

    # the files of the figures asked for are made again or not at all: no stale figure
    for name in only:
        for f in FILES[name]:
            if os.path.exists(os.path.join(figs, f)):
                os.remove(os.path.join(figs, f))

    walk = bool(sw.walk)
    errors = []  # figures that failed (a bug or bad data), not those the sweep cannot give
    items = []  # (section title, path or None, caption or reason)

    def add(name, title, fn, *a):
        if name not in only:
            return
        if not walk and fn is not fig4:
            items.append((title, None, "the sweep has no walking runs"))
            return
        try:
            path, cap = fn(*a)
        except Exception as e:  # a figure that cannot be drawn must not lose the others
            path, cap = None, "failed: %s: %s" % (type(e).__name__, e)
            errors.append(title)
        items.append((title, path, cap))

    add("artifacts", "Artifacts: magnetic shoes and mattress", artifacts, sw, figs)
    add("readings", "Readings of the paper: the artifact measures", readings_fig, sw, figs)
    add("readings_closeups", "Readings of the paper: the artifacts close up",
        readings_closeups, sw, figs)
    add("fig1", "Fig. 1: correction loop against Coach-Trainee", fig1, sw, figs)
    add("fig2", "Fig. 2: the transition zone", fig2, sw, figs)
    add("fig3", "Fig. 3: the transition variables", fig3, sw, figs)
    add("fig4", "Fig. 4: the transition function f(d, Delta)", fig4, sw, figs, data_dir)
    add("fig5", "Fig. 5: the dissymmetric automaton", fig5, sw, figs)
    render_note, rpath = None, None
    if walk and "fig6" in only:
        try:
            rpath, rcap, render_note = fig6_render(sw, figs, data_dir, args.render)
        except Exception as e:
            rpath, rcap, render_note = None, None, "`ct render` failed: %s" % e
        if rpath:
            items.append(("Fig. 6: the four points on the rendered foot", rpath, rcap))
    add("fig6", "Fig. 6%s: the four points on the foot, from the trajectory"
        % ("b" if rpath else ""), fig6_drawn, sw, figs)
    maps, why = [], None
    if "maps" in only:
        try:
            maps, why = sweep_maps(sw, figs) if walk else ([], "the sweep has no walking runs")
        except Exception as e:
            maps, why = [], "failed: %s: %s" % (type(e).__name__, e)
            errors.append("sweep maps")

    # the report
    rep = ["# %s" % sw.name, ""]
    if sw.description:
        rep += [sw.description, ""]
    rep += ["Generated by `scripts/figures` (scripts/figures.py) from this directory's "
            "metrics.json: %d runs, %d failed. Metric definitions: docs/metrics.md; the figures "
            "and how to regenerate them: docs/figures.md." % (len(sw.runs), len(sw.failed)), ""]
    if walk:
        refs = ["`%s`" % r["id"] for r in (sw.reference(m) for m in MODES) if r]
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
        if "fig6" in only:
            rep += ["Fig. 6: %s." % render_note, ""]
    if args.only:
        rep += ["Partial report: only the figures %s (`--only`)." % ", ".join(only), ""]
    for title, path, cap in items:
        rep += ["## %s" % title, ""]
        if path and os.path.exists(path):
            rel = os.path.relpath(path, results)
            rep += ["![%s](%s)" % (os.path.basename(path), rel), "", cap, ""]
        else:
            rep += ["Not made: %s." % cap, ""]
    if "maps" in only:
        rep += ["## Sweep maps", ""]
        for path, cap in maps:
            rel = os.path.relpath(path, results)
            rep += ["![%s](%s)" % (os.path.basename(path), rel), "", cap, ""]
        if not maps:
            rep += ["Not made: %s." % why, ""]
    # MuJoCo renders made by scripts/renders, when present
    rdir = os.path.join(results, "renders")
    if os.path.isdir(rdir):
        shots = []
        for rid in sorted(os.listdir(rdir)):
            files = [f for f in ("heel_strike.png", "toe_off.png", "video.gif", "video.mp4")
                     if os.path.exists(os.path.join(rdir, rid, f))]
            if files:
                shots.append((rid, files))
        if shots:
            rep += ["## Renders", "",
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
    if notes:
        rep += ["## Notes", ""] + ["- %s" % n for n in notes] + [""]
    rep += ["## Summary table", "", md, ""]
    write_text(os.path.join(results, "summary.md"), md + "\n")
    write_text(os.path.join(results, "report.md"), "\n".join(rep))
    made = [p for _, p, _ in items if p] + [p for p, _ in maps]
    print("\nfigures: %d written into %s; report: %s"
          % (len(made), figs, os.path.join(results, "report.md")))
    for title, path, cap in items:
        if not path:
            print("figures: not made: %s: %s" % (title, cap), file=sys.stderr)
    if why:
        print("figures: no sweep maps: %s" % why, file=sys.stderr)
    if errors:
        sys.exit("figures: %d figure(s) failed: %s" % (len(errors), "; ".join(errors)))


if __name__ == "__main__":
    main()
