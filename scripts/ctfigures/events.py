"""trajectory.csv and the gait events the figures mark, with the rule of the C code.

The event rule (stance periods: frames with the lowest point at most the contact height,
interruptions shorter than the schema's `events.min_swing_s` merged, periods shorter than
`events.min_stance_s` dropped; docs/metrics.md) comes from `ct schema`; the contact height
and the slowdown band of a run from its run.json config (the schema's defaults where an older
config lacks them). The windows built on them (a gait cycle, the close-ups' centres, stances
of at least a quarter cycle) are the figures' own choices.
"""
import math

import numpy as np

from .common import POINTS, getpath, run_mode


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
        """angle of joint j of leg s on body, deg"""
        return self.c["%s_%s_%s_deg" % (s, j, body)]

    def window(self, a, b):
        """the frames with a <= t <= b"""
        return np.nonzero((self.t >= a - 1e-9) & (self.t <= b + 1e-9))[0]


def stance_periods(z, dt, h, rule):
    """stance periods [a, e) of a lowest-point series, the rule of docs/metrics.md with the
    schema's events (rule): frames with z <= h, gaps shorter than min_swing_s merged, periods
    shorter than min_stance_s dropped"""
    min_stance = math.ceil(rule["min_stance_s"] / dt)
    min_swing = math.ceil(rule["min_swing_s"] / dt)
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

    def __init__(self, tr, s, body, h, rule):
        self.z = tr.lowest(s, body)
        self.periods = stance_periods(self.z, tr.dt, h, rule)
        self.touchdowns = [a for a, _ in self.periods if a >= 1]
        self.liftoffs = [k for k in (liftoff_frame(self.z, a, e, h) for a, e in self.periods)
                         if k is not None]


def crossings(t, z, level, up):
    """the times where z crosses level upwards (up) or downwards, linear between frames"""
    if up:
        idx = np.nonzero((z[:-1] <= level) & (z[1:] > level))[0]
    else:
        idx = np.nonzero((z[:-1] > level) & (z[1:] <= level))[0]
    return [float(t[i] + (level - z[i]) / (z[i + 1] - z[i]) * (t[i + 1] - t[i])) for i in idx]


def contact_height(sch, run):
    """the run's contact height (m): its config's, else the schema's default"""
    return getpath(run, "config.metrics.contact_height", sch.events["contact_height_m"])


def band_top(sch, run):
    """the top of the run's slowdown band (m): its config's, else the schema's default"""
    return getpath(run, "config.metrics.band_top", sch.events["band_top_m"])


def band_bottom(sch, run):
    """the bottom of the run's slowdown band (m): its config's, else the schema's default"""
    return getpath(run, "config.metrics.band_bottom", sch.events["band_bottom_m"])


def long_periods(sch, run, tr, s, body):
    """stance periods lasting at least a quarter of the coach's cycle (not a toe brush)"""
    ev = Events(tr, s, body, contact_height(sch, run), sch.events)
    cyc = getpath(run, "diagnostics.coach_cycle_s", None) or (tr.t[-1] - tr.t[0])
    return ev, [(a, e) for a, e in ev.periods if (e - a) * tr.dt >= 0.25 * cyc]


def cycle_window(sw, run, tr, ncycles):
    """ncycles gait cycles from a right touchdown of the coach (the second one when the run is
    long enough; touchdowns of stance periods, not of a toe brushing the floor): (t0, t1)"""
    _, per = long_periods(sw.schema, run, tr, "r", "c")
    td = [a for a, _ in per if a >= 1]
    cyc = getpath(run, "diagnostics.coach_cycle_s", None)
    i = 1 if len(td) >= ncycles + 2 else 0
    if len(td) > i + ncycles:
        return tr.t[td[i]], tr.t[td[i + ncycles]]
    t0 = tr.t[td[i]] if len(td) > i else tr.t[0]
    t1 = t0 + ncycles * cyc if cyc else tr.t[-1]
    return t0, min(t1, tr.t[-1])


def coach_centres(sch, run, tr, s):
    """the centres of the close-ups, from the coach (the same in every mode): the time its
    lowest point comes up through the contact height at the end of its second long stance of
    leg s (the first when there is only one), and the time it comes down through it at the
    start of one; None when the run has neither"""
    h = contact_height(sch, run)
    ev, per = long_periods(sch, run, tr, s, "c")
    los = [crossings(tr.t[e - 1:e + 1], ev.z[e - 1:e + 1], h, True) for _, e in per if e < tr.n]
    tds = [crossings(tr.t[a - 1:a + 1], ev.z[a - 1:a + 1], h, False) for a, _ in per if a >= 1]
    los, tds = [x[0] for x in los if x], [x[0] for x in tds if x]
    if not los or not tds:
        return None
    return los[min(1, len(los) - 1)], tds[min(1, len(tds) - 1)]


def zone_in_effect(run, tr, s):
    """thickness of the zone the leg used at each frame (m): the mode's rule"""
    mode, w = run_mode(run), getpath(run, "config.correction.thickness", 0.0)
    if mode == "symmetric":
        return np.full(tr.n, w)
    if mode == "dissymmetric":
        return np.where(tr.c["%s_state" % s] > 0.5, w, 0.0)
    return np.zeros(tr.n)
