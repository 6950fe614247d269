"""The rules the C code defines, read once from `ct schema` (or --schema FILE / CT_SCHEMA).

`ct schema` prints one JSON object (docs/figures.md, "The schema"):

- "events": the gait-event rule of docs/metrics.md (min_stance_s, min_swing_s, match_s) and
  the defaults of the run's metrics config (contact_height_m, window_s, band_top_m,
  band_bottom_m, lag_threshold_m, lag_span_s);
- "metrics": every key of run.json "metrics", in order, with its label and unit;
- "modes": the values of correction.mode, in order;
- "readings": each reading of the paper (a config key) with its values and its default.

Nothing here has a fallback: when the schema cannot be read, or lacks what the figures use,
scripts/figures stops with a message naming the binary (or the file) and what to build.
A run's own values (its contact height, its band) still come from its run.json config; the
schema's event defaults only stand in where an older config lacks them.
"""
import json
import os
import subprocess
import sys

# the keys of "events" the figures use (the others are read and kept, not required)
EVENT_KEYS = ("min_stance_s", "min_swing_s", "contact_height_m", "band_top_m", "band_bottom_m")


def die(msg):
    sys.exit("figures: " + msg)


class Schema:
    """the parsed schema: events (dict), metrics (list of dicts), metric_keys, modes,
    readings (key -> {"values", "default"}), reading_keys (in order), reading_defaults"""

    def __init__(self, data, source):
        self.source = source
        where = lambda path: "%s: %s" % (source, path)  # noqa: E731
        if not isinstance(data, dict):
            die("%s: not a JSON object" % source)
        ev = data.get("events")
        if not isinstance(ev, dict):
            die("%s: no \"events\" object" % where("events"))
        for k in EVENT_KEYS:
            v = ev.get(k)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or v < 0:
                die("%s: missing or not a non-negative number" % where("events." + k))
        self.events = dict(ev)
        mets = data.get("metrics")
        if not isinstance(mets, list) or not mets:
            die("%s: missing or not a non-empty list" % where("metrics"))
        for i, m in enumerate(mets):
            if not (isinstance(m, dict) and all(isinstance(m.get(f), str)
                                                for f in ("key", "label", "unit"))):
                die("%s: not an object with the strings key, label, unit"
                    % where("metrics[%d]" % i))
        self.metrics = mets
        self.metric_keys = [m["key"] for m in mets]
        modes = data.get("modes")
        if not (isinstance(modes, list) and modes and all(isinstance(m, str) for m in modes)):
            die("%s: missing or not a non-empty list of strings" % where("modes"))
        self.modes = list(modes)
        rds = data.get("readings")
        if not isinstance(rds, dict) or not rds:
            die("%s: missing or not a non-empty object" % where("readings"))
        for k, r in rds.items():
            if not (isinstance(r, dict) and isinstance(r.get("values"), list) and r["values"]
                    and r.get("default") in r["values"]):
                die("%s: not an object with a list \"values\" holding its \"default\""
                    % where("readings." + k))
        self.readings = rds
        self.reading_keys = list(rds)
        self.reading_defaults = {k: r["default"] for k, r in rds.items()}

    def require(self, metrics=(), readings=(), modes=()):
        """stop when the schema lacks a metric key, reading key or mode the figures name"""
        for what, have, want in (("metric", self.metric_keys, metrics),
                                 ("reading", self.reading_keys, readings),
                                 ("mode", self.modes, modes)):
            miss = [k for k in want if k not in have]
            if miss:
                die("%s has no %s %s, which the figures use (scripts/ctfigures); the C side "
                    "and the figures disagree: rebuild ct or update the figures"
                    % (self.source, what, ", ".join(miss)))


def build_dir(ct):
    """the build directory of ct (relative to the repository when it lies in it), or build
    when ct is not in a CMake build directory"""
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    d = os.path.dirname(os.path.abspath(ct))
    if not os.path.exists(os.path.join(d, "CMakeCache.txt")):
        return "build"
    rel = os.path.relpath(d, repo)
    return d if rel.startswith("..") else rel


def load(ct, path):
    """the Schema from FILE (path) when given, else from `ct schema`"""
    if path:
        try:
            with open(path) as fp:
                data = json.load(fp)
        except (OSError, ValueError) as e:
            die("--schema %s: %s" % (path, e))
        return Schema(data, "schema file %s" % path)
    if not ct:
        die("no `ct` program to read the schema from (build/ct of the repository does not "
            "exist): build it (`./scripts/build build`), or pass --ct CT, or --schema FILE "
            "with the output of `ct schema` (docs/figures.md)")
    cmd = "`%s schema`" % ct
    try:
        p = subprocess.run([ct, "schema"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        die("%s failed: %s" % (cmd, e))
    why = None
    if p.returncode != 0:
        err = (p.stderr.strip().splitlines() or ["no message"])[0]
        why = "exit %d: %s" % (p.returncode, err)
    else:
        try:
            data = json.loads(p.stdout)
        except ValueError as e:
            why = "its output is not JSON (%s)" % e
    if why:
        die("%s failed (%s). The figures read the gait-event rule, the metric keys, the modes "
            "and the readings' defaults from it and type none of them: build a ct that has the "
            "`schema` subcommand (`./scripts/build %s`), or pass --schema FILE (or set "
            "CT_SCHEMA=FILE) with its output (docs/figures.md)"
            % (cmd, why, build_dir(ct)))
    return Schema(data, cmd)
