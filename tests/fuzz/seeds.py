#!/usr/bin/env python3
"""seeds.py OUTDIR: write seed inputs for the fuzz targets (docs/reliability.md) from the
project's own files into OUTDIR/bvh, OUTDIR/cfg and OUTDIR/sweep:

  bvh    the corrupt cases of tests/test_bvh.c (its template with one line replaced, as the
         test writes them), the template itself, and a clip of every layout (the shared clips,
         tests/data/research_layout.bvh) cut short: its hierarchy with the first 2 and 20
         frames (Frames: fixed), and its first 4 kB;
  cfg    the run configs of experiments/*.json (each base, and the first and last run of
         its product), and the JSON string literals of the config tests;
  sweep  experiments/*.json as they are, and the JSON string literals of tests/test_sweep.c.

and a libFuzzer dictionary OUTDIR/<target>.dict: the BVH keywords, and for the configs every
key and name the loaders read (the identifier-like string literals of their sources) quoted
as in JSON, with JSON's own tokens.

Prints how many seeds each target got; exits 1 when a target got none (a test was renamed)."""
import hashlib
import itertools
import json
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
MOCAP = os.path.join(ROOT, "..", "shared", "data", "mocap")
# a clip of every layout: the shared clips and the research-layout fixture of the tests
CLIPS = [os.path.join(MOCAP, f) for f in ("cmu_131_01_start_walk_stop.bvh", "cmu_02_01_walk_mb.bvh",
                                         "cmu_02_03_run_jog_daz.bvh", "cmu_07_04_slow_walk_ccrig.bvh")]
CLIPS.append(os.path.join(ROOT, "tests", "data", "research_layout.bvh"))
CFG_TESTS = ["test_cfg.c", "test_walkexp.c", "test_run.c", "test_glass.c", "test_limits.c",
             "test_blend.c", "test_json.c"]
SWEEP_TESTS = ["test_sweep.c"]

LIT = r'"((?:[^"\\\n]|\\.)*)"'


def c_unescape(s):
    out, i = [], 0
    table = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "'": "'", "0": "\0"}
    while i < len(s):
        if s[i] == "\\" and i + 1 < len(s):
            out.append(table.get(s[i + 1], s[i + 1]))
            i += 2
        else:
            out.append(s[i])
            i += 1
    return "".join(out)


def literals(path):
    """C string literals of a file, adjacent ones concatenated."""
    text = open(path, encoding="utf-8").read()
    for m in re.finditer(LIT + r"(?:\s*" + LIT + r")*", text):
        yield "".join(c_unescape(x) for x in re.findall(LIT, m.group(0)))


def bvh_cases():
    """the template of tests/test_bvh.c and its corrupt cases (line, replacement or None)"""
    text = open(os.path.join(ROOT, "tests", "test_bvh.c"), encoding="utf-8").read()
    tmpl = re.search(r"tmpl\[\d+\] = \{(.*?)\n\};", text, re.S)
    lines = [c_unescape(x) for x in re.findall(LIT, tmpl.group(1))] if tmpl else []
    body = text[text.find("test_corrupt_files"):]
    cases = [(int(m.group(1)), None if m.group(2) == "NULL" else c_unescape(m.group(2)[1:-1]))
             for m in re.finditer(r"\{(\d+), (NULL|" + LIT + r"), \d+, " + LIT + r"\}", body)]
    if not lines:
        return []
    out = [("test_bvh_ok", "".join(l + "\n" for l in lines))]
    for i, (line, repl) in enumerate(cases):
        rows = [l for k, l in enumerate(lines) if k + 1 != line]
        if repl is not None:
            rows = lines[:line - 1] + [repl] + lines[line:]
        out.append(("test_bvh_case%02d" % i, "".join(l + "\n" for l in rows)))
    return out


def cmu_cuts():
    """every layout's clip cut short: its hierarchy with its first 2 and 20 frames (Frames:
    fixed), and its first 4 kB"""
    out = []
    for path in CLIPS:
        if not os.path.exists(path):
            continue
        name = os.path.basename(path).split(".")[0]
        text = open(path, encoding="utf-8").read()
        head, _, motion = text.partition("MOTION")
        rows = [l for l in motion.strip().split("\n")[2:] if l.strip()]
        ft = [l for l in motion.split("\n") if l.startswith("Frame Time")][0]
        for n in (2, 20):
            out.append(("%s_%dframes" % (name, n),
                        head + "MOTION\nFrames: %d\n%s\n" % (n, ft) + "\n".join(rows[:n]) + "\n"))
        out.append(("%s_first4k" % name, text[:4096]))
    return out


def set_path(cfg, key, value):
    parts = key.split(".")
    node = cfg
    for p in parts[:-1]:
        node = node.setdefault(p, {})
    node[parts[-1]] = value


def experiment_runs():
    """(name, sweep text, [run configs: base, first run, last run])"""
    d = os.path.join(ROOT, "experiments")
    for f in sorted(os.listdir(d)):
        if not f.endswith(".json"):
            continue
        text = open(os.path.join(d, f), encoding="utf-8").read()
        sw = json.loads(text)
        base = sw.get("base", {})
        keys = list(sw.get("sweep", {}).items())
        runs = [base]
        for pick in (0, -1):
            cfg = json.loads(json.dumps(base))
            for k, vals in keys:
                set_path(cfg, k, vals[pick])
            runs.append(cfg)
        yield f[:-5], text, runs


def write(outdir, target, name, text, seen):
    data = text.encode("utf-8")
    h = hashlib.sha1(data).hexdigest()[:12]
    if h in seen:
        return 0
    seen.add(h)
    d = os.path.join(outdir, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed-%s-%s" % (name, h)), "wb") as fp:
        fp.write(data)
    return 1


BVH_WORDS = ["HIERARCHY", "ROOT", "JOINT", "End", "Site", "OFFSET", "CHANNELS", "MOTION",
             "Frames:", "Frame", "Time:", "{", "}", "\n", " ", "Xposition", "Yposition",
             "Zposition", "Xrotation", "Yrotation", "Zrotation", "0", "-1", "1e308", "nan",
             "inf", "0x1p-1074", "9999999", "6", "0.0083333"]
CFG_SOURCES = ["solver/src/exp/ct_walkexp.c", "solver/src/exp/ct_glassexp.c",
               "solver/src/exp/ct_selftest.c", "solver/src/exp/ct_run.c",
               "solver/src/walk/ct_walk.c", "solver/src/motion/ct_blend.c"]
JSON_WORDS = ["{", "}", "[", "]", ":", ",", "true", "false", "null", "1e999", "-0", "0.5",
              "3600", "1e-3", "\"\\u0000\""]


def dict_line(word):
    return '"%s"\n' % "".join(c if 32 <= ord(c) < 127 and c not in '"\\' else "\\x%02x" % ord(c)
                                for c in word)


def write_dicts(outdir):
    names = set()
    for f in CFG_SOURCES:
        for lit in literals(os.path.join(ROOT, f)):
            if re.fullmatch(r"[a-z][a-z0-9_]*", lit):
                names.add('"%s"' % lit)
    sweep = sorted(names) + ['"base"', '"sweep"', '"description"', '"coach.speed"',
                             '"correction.mode"', '"walker.leg_scale"']
    for target, words in (("bvh", BVH_WORDS), ("cfg", sorted(names) + JSON_WORDS),
                          ("sweep", sweep + JSON_WORDS)):
        with open(os.path.join(outdir, target + ".dict"), "w", encoding="utf-8") as fp:
            fp.writelines(dict_line(w) for w in words)


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: seeds.py OUTDIR\n")
        return 2
    outdir = sys.argv[1]
    counts = {"bvh": 0, "cfg": 0, "sweep": 0}
    seen = set()
    for name, text in itertools.chain(bvh_cases(), cmu_cuts()):
        counts["bvh"] += write(outdir, "bvh", name, text, seen)
    for name, text, runs in experiment_runs():
        counts["sweep"] += write(outdir, "sweep", "exp_" + name, text, seen)
        for i, cfg in enumerate(runs):
            counts["cfg"] += write(outdir, "cfg", "exp_%s_%d" % (name, i),
                                   json.dumps(cfg, indent=1) + "\n", seen)
    for target, files in (("cfg", CFG_TESTS), ("sweep", SWEEP_TESTS)):
        for f in files:
            path = os.path.join(ROOT, "tests", f)
            if not os.path.exists(path):
                continue
            for k, lit in enumerate(literals(path)):
                if lit.lstrip().startswith("{"):
                    counts[target] += write(outdir, target, "%s_%d" % (f[:-2], k), lit, seen)
    write_dicts(outdir)
    for t, n in counts.items():
        print("seeds %s: %d" % (t, n))
    return 0 if all(counts.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
