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

and the extremes (docs/reliability.md, "Why defect 1 was not found"): for bvh, a small
humanoid whose skeleton is found (the clip of tests/fuzz/fuzz_files.c, 3 frames, 1.3 kB) with
extreme Frame Times (1e-10 ... 1e300, 0, -1, subnormals, nan, inf, hex), Frames counts (1, 2,
1e7, 2^31 - 1, 2^31) and root CHANNELS counts, and with a UTF-8 BOM, CR-only and CRLF line
ends; for cfg and sweep, a BVH-coached walk config with "duration": "clip" and durations and
fps at and past their bounds, the wrapped clip's Frame Time taken from the clip path
("frame_time=1e6", tests/fuzz/fuzz_files.c), duplicate keys, 2000 levels of nesting and large
arrays under unknown keys (each under 8 kB). The extremes are also written alone into
OUTDIR/extremes/<target>, for a focused run (scripts/fuzz TARGET SECONDS --extremes).

And a libFuzzer dictionary OUTDIR/<target>.dict (`"value"` per line, \\xNN escapes): the BVH
keywords, line ends, a BOM and the numbers that matter (below the frame time at which
0.5 / frame_time leaves an int, exponent tails like "e-10" that shrink any number, counts at
2^31, subnormals, nan, inf); for the configs every key and name the loaders read (the
identifier-like string literals of their sources) quoted as in JSON, with JSON's own tokens,
the same numbers, "clip", "auto" and "frame_time=".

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


# the small humanoid of tests/fuzz/fuzz_files.c (hips, two legs with toes, a chest): its
# skeleton is found, so ct_bvhcoach_init and ct_bvhskel_ref_frames run on it
HUMANOID_LEG = (
    " JOINT {s}Hip\n {{\n  OFFSET {x} 0 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "  JOINT {s}Knee\n  {{\n   OFFSET 0 -4 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   JOINT {s}Ankle\n   {{\n    OFFSET 0 -4 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    JOINT {s}Toe\n    {{\n     OFFSET 0 -0.5 1.5\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "     End Site\n     {{\n      OFFSET 0 0 1\n     }}\n    }}\n   }}\n  }}\n }}\n")
ROOT_CHANNELS = "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"


def humanoid(rows=3, frame_time="0.1", frames=None, root_channels=ROOT_CHANNELS):
    """the humanoid with `rows` frame rows (standing, then a step per row from the second),
    its Frames: line `frames` (default: rows) and its Frame Time: line `frame_time`, as text"""
    t = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n %s\n" % root_channels
    t += HUMANOID_LEG.format(s="Right", x=-1) + HUMANOID_LEG.format(s="Left", x=1)
    t += (" JOINT Chest\n {\n  OFFSET 0 3 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
          "  End Site\n  {\n   OFFSET 0 2 0\n  }\n }\n}\nMOTION\n")
    t += "Frames: %s\nFrame Time: %s\n" % (rows if frames is None else frames, frame_time)
    for w in range(rows):
        kr, kl = (20 + 20 * (w % 2), 40 - 20 * (w % 2)) if w else (0, 0)
        t += "0 8 %g 0 0 0 0 0 %g 0 0 %g 0 0 0 0 0 0 0 0 %g 0 0 %g 0 0 0 0 0 0 0 0 0\n" % (
            0.4 * w, -0.5 * kr, kr, -0.5 * kl, kl)
    return t


# Frame Time texts: 0.5 / t leaves an int below 2.33e-10 (the cast) and 2 x that below
# 4.66e-10; the bounds of the fix (1e-5, 60 s); clip lengths past 3600 s; what strtod
# refuses or reads oddly
BVH_FRAME_TIMES = ["1e-10", "2.3e-10", "4.6e-10", "4.7e-10", "1e-9", "1e-5", "9.9e-6", "60",
                   "60.001", "30", "1000", "1e6", "1e300", "1.7e308", "0", "-0", "-1", "1e-320",
                   "4.9e-324", "1e-400", "nan", "inf", "-inf", "0x1p-40", "0x1p+40", "1e-10x"]
# (Frames: text, rows)
BVH_FRAMES = [("1", 1), ("2", 2), ("1e7", 3), ("10000000", 3), ("10000001", 3),
              ("2147483647", 3), ("2147483648", 3), ("4294967297", 3), ("-1", 3), ("0", 0)]
BVH_CHANNELS = ["CHANNELS 0", "CHANNELS -1", "CHANNELS 7 " + ROOT_CHANNELS[11:] + " Xrotation",
                "CHANNELS 5 " + ROOT_CHANNELS[11:], "CHANNELS 2147483648 Xposition",
                "CHANNELS 3 Xposition Yposition Zposition"]


def bvh_extremes():
    """(name, bytes): the humanoid with extreme Frame Times, Frames counts, root channel
    counts and line ends"""
    out = [("frame-time-%s" % ft, humanoid(frame_time=ft)) for ft in BVH_FRAME_TIMES]
    out += [("frames-%s" % f, humanoid(rows=n, frames=f)) for f, n in BVH_FRAMES]
    out += [("channels-%d" % k, humanoid(root_channels=c)) for k, c in enumerate(BVH_CHANNELS)]
    t = humanoid()
    out += [("bom", "\ufeff" + t), ("cr", t.replace("\n", "\r")), ("crlf", t.replace("\n", "\r\n")),
            ("bom-crlf", "\ufeff" + t.replace("\n", "\r\n")), ("bom-frame-time-1e-10",
             "\ufeff" + humanoid(frame_time="1e-10"))]
    return out


# a walk config coached by the wrapped clip (tests/fuzz/fuzz_files.c: a path holding
# "frame_time=" sets its Frame Time)
def walk_bvh(bvh="clip.bvh", **top):
    cfg = {"experiment": "walk", "coach": {"source": "bvh", "bvh": bvh}}
    cfg.update(top)
    return json.dumps(cfg)


def cfg_extremes():
    """(name, text): configs at and past the bounds, each under 8 kB"""
    out = []
    for d in ["clip", 3600, 3600.0001, 3601, 1e-3, 0.000999, 0, -1, 1e300, 2.9, 3.0, 3.0000001,
              "auto", ""]:
        out.append(("duration-%s" % d, walk_bvh(duration=d)))
    # (not 1e-5: 31 frames of it make a 0.3 ms "clip", below the 1 ms bound of duration, which
    # breaks the effective-config property today; docs/reliability.md)
    for ft in ["0.1", "1e-4", "1e-3", "0.0333", "60", "1e-10x", "nan", "0", "-1"]:
        out.append(("clip-frame-time-%s" % ft, walk_bvh("frame_time=" + ft, duration="clip")))
        out.append(("frame-time-%s-duration-1" % ft, walk_bvh("frame_time=" + ft, duration=1.0)))
    out.append(("clip-frame-time-start-auto", json.dumps(
        {"experiment": "walk", "duration": "clip",
         "coach": {"source": "bvh", "bvh": "frame_time=0.1", "bvh_start": "auto"}})))
    for fps in [1, 0.999, 10000, 10000.5, 0, 1e300]:
        out.append(("fps-%s" % fps, walk_bvh(duration=1.0, fps=fps)))
    out.append(("duplicate-duration", '{"experiment": "walk", "duration": 1.0, "duration": 2.0}'))
    out.append(("duplicate-duration-clip", '{"experiment": "walk", "coach": {"source": "bvh", '
                '"bvh": "clip.bvh"}, "duration": "clip", "duration": 4000}'))
    out.append(("duplicate-experiment", '{"experiment": "walk", "experiment": "glass"}'))
    out.append(("duplicate-coach", '{"coach": {"source": "bvh"}, "coach": {"source": "gait"}}'))
    out.append(("nested-array-2000", '{"x": ' + "[" * 2000 + "]" * 2000 + "}"))
    out.append(("nested-array-999", '{"x": ' + "[" * 999 + "]" * 999 + "}"))
    out.append(("nested-object-1200", '{"a":' * 1200 + "1" + "}" * 1200))
    out.append(("nested-unclosed-2000", "[" * 2000))
    out.append(("big-array-unknown-key", '{"experiment": "walk", "zz": [' + ",".join(["0"] * 3000) + "]}"))
    out.append(("big-array-numbers", '{"zz": [' + ",".join(["1e300"] * 1200) + "]}"))
    out.append(("big-array-strings", '{"walker": {"zz": [' + ",".join(['"a"'] * 1500) + "]}}"))
    out.append(("bom", "\ufeff" + walk_bvh(duration=1.0)))
    return out


def sweep_extremes():
    """(name, text): sweeps over the extremes of cfg_extremes"""
    base = {"experiment": "walk", "coach": {"source": "bvh", "bvh": "clip.bvh"}}
    return [("duration-bounds", json.dumps({"base": base, "sweep": {
                "duration": [1e-3, 3600, 3600.0001, "clip"]}})),
            ("frame-time", json.dumps({"base": dict(base, duration="clip"), "sweep": {
                "coach.bvh": ["frame_time=1e-5", "frame_time=0.1", "frame_time=60"]}})),
            ("fps-bounds", json.dumps({"base": dict(base, duration=1.0), "sweep": {
                "fps": [1, 10000, 0.5, 10001]}})),
            ("duplicate-sweep", '{"base": {}, "sweep": {"fps": [50]}, "sweep": {"fps": [60]}}'),
            ("nested-2000", '{"base": {"x": ' + "[" * 2000 + "]" * 2000 + '}, "sweep": {}}')]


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


# numbers that matter to the readers: the frame times below which 0.5 / t leaves an int
# (2.33e-10, and 4.66e-10 for twice that), the bounds of frame times and durations, counts
# at 2^31 and 2^32, subnormals and overflow (strtod's ERANGE), nan and inf in C's and JSON's
# spellings, and exponent tails, which turn any number in place into a tiny or a huge one
# (libFuzzer's own mutations change digits, they never add an exponent)
NUMBER_WORDS = ["0", "-0", "1", "2", "-1", "0.1", "1e-10", "2.3e-10", "4.6e-10", "1e-9", "1e-5",
                "60", "1000", "1e6", "1e7", "1e300", "1e308", "1.8e308", "1e-300", "1e-320",
                "4.9e-324", "1e-400", "2147483647", "2147483648", "4294967296", "-2147483649",
                "10000000", "9999999", "3600", "3600.0001", "1e-3", "10000", "nan", "NaN",
                "inf", "-inf", "Infinity", "0x1p-40", "0x1p-1074", "e-10", "e-300", "e10",
                "e300", "e-", "e+", ".", "0000000000"]
BVH_WORDS = ["HIERARCHY", "ROOT", "JOINT", "End", "Site", "End Site", "OFFSET", "CHANNELS",
             "MOTION", "Frames:", "Frame", "Time:", "Frame Time:", "Frames: ", "Frame Time: ",
             "{", "}", "\n", "\r", "\r\n", "\t", " ", "\ufeff", "\x00", "Xposition",
             "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation", "CHANNELS 0",
             "CHANNELS 3 ", "CHANNELS 6 ", "OFFSET 0 0 0", "0.0083333", "0.008333", "6",
             "Hips", "LeftUpLeg", "RightUpLeg", "Spine"] + NUMBER_WORDS
CFG_SOURCES = ["solver/src/exp/ct_walkexp.c", "solver/src/exp/ct_walkexp_bvh.c",
               "solver/src/exp/ct_glassexp.c",
               "solver/src/exp/ct_selftest.c", "solver/src/exp/ct_run.c",
               "solver/src/walk/ct_walk.c", "solver/src/motion/ct_blend.c"]
JSON_WORDS = ["{", "}", "[", "]", ":", ",", "true", "false", "null", "1e999", "-0", "0.5",
              "\"\\u0000\"", "\"\\ud800\"", "\"", "\\", "{}", "[]", "[[[[[[[[", "]]]]]]]]",
              "{\"a\":", "\"\":", "\"duration\": ", "\"duration\": \"clip\"", "\"clip\"",
              "\"auto\"", "\"bvh\"", "\"walk\"", "\"glass\"", "\"selftest\"",
              "\"source\": \"bvh\"", "\"frame_time=", "\"frame_time=1e-10\"",
              "\"frame_time=1000\"", "\"bvh_start\": \"auto\"", "\ufeff", "\r", "\t",
              ] + NUMBER_WORDS


def dict_line(word):
    """a libFuzzer dictionary line: the word's UTF-8 bytes quoted, every byte outside
    printable ASCII and every quote and backslash as \\xNN"""
    return '"%s"\n' % "".join(chr(b) if 32 <= b < 127 and b not in b'"\\' else "\\x%02x" % b
                                for b in word.encode("utf-8"))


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
        with open(os.path.join(outdir, target + ".dict"), "w", encoding="ascii") as fp:
            fp.writelines(dict_line(w) for w in dict.fromkeys(words))


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: seeds.py OUTDIR\n")
        return 2
    outdir = sys.argv[1]
    counts = {"bvh": 0, "cfg": 0, "sweep": 0}
    seen = set()
    extremes = {"bvh": bvh_extremes(), "cfg": cfg_extremes(), "sweep": sweep_extremes()}
    for name, text in itertools.chain(bvh_cases(), cmu_cuts()):
        counts["bvh"] += write(outdir, "bvh", name, text, seen)
    # the extremes among the seeds, and alone in OUTDIR/extremes/<target> for a focused run
    # (scripts/fuzz TARGET SECONDS --extremes)
    seen_x = set()
    for target, cases in extremes.items():
        for name, text in cases:
            counts[target] += write(outdir, target, name, text, seen)
            write(outdir, os.path.join("extremes", target), name, text, seen_x)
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
