"""scripts/options_docs: the docs' tables of config keys, generated from `ct schema` (see the
shell wrapper). Standard library only."""
import argparse
import json
import os
import subprocess
import textwrap
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (file, marker, experiment, intro): each table between "<!-- BEGIN marker -->" and
# "<!-- END marker -->"
TABLES = [
    ("docs/experiments.md", "walk experiment keys", "walk",
     "`\"experiment\": \"walk\"` (the default). Every key is optional; `run.json` records the "
     "effective value of every one of them under `config`. Units: metres, seconds, m/s; gains "
     "are factors. The ranges are enforced: a value outside them fails with `file: $.path: ... "
     "out of range`, an unknown key with `unknown key` and the nearest known one. This table "
     "is generated from `ct schema` by `scripts/options_docs` (the option lists of "
     "`solver/include/ct/base/ct_opt.h`); the details of each key are in the docs it names."),
    ("docs/experiments.md", "sweep config keys", "sweep",
     "Generated from `ct schema` by `scripts/options_docs`. Any other top-level key is an "
     "error."),
    ("docs/glass.md", "glass experiment keys", "glass",
     "Read by `ct_glass_read` and written back by `ct_glass_config_json` "
     "(`exp/ct_glassexp.c`); generated from `ct schema` by `scripts/options_docs`."),
]


def fmt_num(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        if float(v).is_integer() and abs(v) < 1e15:
            return "%d" % v
        return "%.6g" % v
    return str(v)


def default_cell(row):
    d = row.get("default")
    if d is None:
        return ""
    if row["type"] == "bool" or isinstance(d, bool):
        return "true" if d else "false"
    if isinstance(d, str):
        if row.get("choices") or row["type"] == "custom":
            return "`%s`" % d if d else "`\"\"`"
        return "`\"%s\"`" % d
    return fmt_num(d)


def range_cell(row):
    unit = row.get("unit", "")
    if row.get("choices"):
        return ", ".join("`%s`" % c for c in row["choices"])
    if "min" in row:
        lo, hi = fmt_num(row["min"]), fmt_num(row["max"])
        if row["min"] <= -1e8 and row["max"] >= 1e8:
            return "checked by the source" + (" (%s)" % unit if unit else "")
        return "[%s, %s]%s" % (lo, hi, " " + unit if unit else "")
    return unit


def table(config, experiment):
    out = ["| key | type | range | default | meaning |", "| --- | --- | --- | --- | --- |"]
    for obj, rows in config[experiment].items():
        for row in rows:
            key = "%s.%s" % (obj, row["key"]) if obj else row["key"]
            typ, doc = row["type"], row.get("doc", "")
            if typ == "custom":   # its own kind: "number or \"clip\": ..." opens the doc
                typ, _, doc = doc.partition(": ")
            doc = doc.replace("|", "\\|")
            out.append("| `%s` | %s | %s | %s | %s |" % (key, typ, range_cell(row),
                                                        default_cell(row), doc))
    return "\n".join(out)


def load_schema(args):
    if args.schema:
        with open(args.schema) as fp:
            return json.load(fp)
    ct = args.ct or os.path.join(REPO, "build", "ct")
    if not os.access(ct, os.X_OK):
        sys.exit("options_docs: %s: not built (./scripts/build build), or give --ct" % ct)
    return json.loads(subprocess.run([ct, "schema"], check=True, capture_output=True,
                                     text=True).stdout)


def main():
    ap = argparse.ArgumentParser(prog="options_docs", description=__doc__)
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 on a difference")
    ap.add_argument("--ct", help="the ct program (default build/ct)")
    ap.add_argument("--schema", help="read the schema from this JSON file instead of ct")
    ap.add_argument("--root", default=REPO, help="the tree whose docs are read or written")
    args = ap.parse_args()
    config = load_schema(args)["config"]
    files, stale = {}, []
    for path, marker, experiment, intro in TABLES:
        full = os.path.join(args.root, path)
        if full not in files:
            with open(full) as fp:
                files[full] = fp.read()
        text = files[full]
        begin, end = "<!-- BEGIN %s -->" % marker, "<!-- END %s -->" % marker
        a, b = text.find(begin), text.find(end)
        if a < 0 or b < a:
            sys.exit("options_docs: %s: no %s ... %s" % (path, begin, end))
        body = "\n\n%s\n\n%s\n\n" % (textwrap.fill(intro, 96), table(config, experiment))
        if text[a + len(begin):b] != body:
            stale.append("%s (%s)" % (path, marker))
            files[full] = text[:a + len(begin)] + body + text[b:]
    if args.check:
        if stale:
            print("options_docs: not generated from `ct schema`: %s (run scripts/options_docs)"
                  % "; ".join(stale), file=sys.stderr)
            return 1
        print("options_docs: the tables of keys match `ct schema`")
        return 0
    for full, text in files.items():
        tmp = full + ".tmp.%d" % os.getpid()
        with open(tmp, "w") as fp:
            fp.write(text)
        os.replace(tmp, full)
    print("options_docs: %d table(s) written" % len(stale) if stale else
          "options_docs: the tables were up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
