"""The sweep: metrics.json and sweep.json, the reference runs, the replays with `ct run`."""
import copy
import json
import os
import subprocess
import sys

from .common import fmt, fnum, getpath, run_mode, same, write_text
from .events import Traj

# the reference value of a swept key when the sweep has it (else the middle of the list):
# the default reading of each reading key (from the schema) and this zone
PREFERRED_THICKNESS = {"correction.thickness": 0.02}
TIMINGS = ("us_per_frame", "frame_cost_vs_kinematics")  # the two non-deterministic metrics
METRICS = TIMINGS  # checked against the schema


def load_results(results):
    """(metrics.json, sweep.json or {}) of a finished sweep; exits when metrics.json is
    missing or unreadable"""
    path = os.path.join(results, "metrics.json")
    try:
        with open(path) as fp:
            data = json.load(fp)
    except (OSError, ValueError) as e:
        sys.exit("figures.py: %s: %s (is the sweep finished?)" % (path, e))
    cfg = {}
    try:
        with open(os.path.join(results, "sweep.json")) as fp:
            cfg = json.load(fp)
    except (OSError, ValueError):
        pass
    return data, cfg


class Sweep:
    """a finished sweep (its files from load_results), the schema, the reference values of its
    swept keys and the runs' trajectories"""

    def __init__(self, results, files, ct, schema, selects, notes):
        self.dir = results
        self.ct = ct
        self.schema = schema
        self.notes = notes
        self.data, self.sweep_cfg = files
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
        preferred = dict(schema.reading_defaults, **PREFERRED_THICKNESS)
        self.ref = {}
        for k in self.keys:
            if k != "correction.mode":
                if k in preferred and any(same(preferred[k], u) for u in self.values[k]):
                    self.ref[k] = preferred[k]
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

    mode = staticmethod(run_mode)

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
    def coach_label(config):
        """the coach of a recorded config: a clip by its file name (its pace is the clip's own;
        coach.speed is the Boulic coach's and means nothing for it), else the source at
        coach.speed"""
        if getpath(config, "coach.source") == "bvh":
            return "clip %s" % os.path.basename(str(getpath(config, "coach.bvh", "?")))
        return "coach %s at %s m/s" % (getpath(config, "coach.source", "?"),
                                       fnum(getpath(config, "coach.speed", float("nan"))))

    def clip_sweep(self):
        """every walking run's coach is a clip (coach.source bvh)"""
        return bool(self.walk) and all(getpath(r, "config.coach.source") == "bvh"
                                       for r in self.walk)

    @classmethod
    def setting(cls, run):
        """the walking setting of a run, from its recorded config"""
        c = run["config"]
        return "%s, legs x%s, zone %s mm" % (
            cls.coach_label(c), fnum(getpath(c, "walker.leg_scale", float("nan"))),
            fnum(1e3 * getpath(c, "correction.thickness", float("nan"))))

    def ref_label(self):
        """the reference values, for the report"""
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
        """the trajectory of a run (Traj, cached), None when it has none"""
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


def coach_metric(sw, key, like):
    """a metric of the coach run with the same swept values (but the mode) as run like"""
    for r in sw.walk:
        if sw.mode(r) == "coach" and all(same(r["params"].get(k), v)
                                         for k, v in like["params"].items()
                                         if k != "correction.mode"):
            return r["metrics"].get(key, float("nan"))
    return float("nan")
