"""scripts/modes_table RESULTS_DIR [--all]: print the modes' table of a finished walk sweep.

One row per run at the reference values of the swept keys other than the mode and the readings
(correction.goal_time, correction.strict_switch, correction.leave_inverse): the zone of 2 cm
when it is swept, else the middle of each list; --all prints every run. Columns: the artifact
measures (docs/metrics.md, "Artifact measures"), the floor, the fidelity and the cost. Reads
RESULTS_DIR/metrics.json only (standard library, any python3).
"""
import json
import os
import sys

READINGS = ("correction.goal_time", "correction.strict_switch", "correction.leave_inverse")
COLUMNS = [
    ("liftoff_snap_ratio", "snap ratio", "%.3g"),
    ("touchdown_slowdown_ratio", "slowdown ratio", "%.3g"),
    ("liftoff_delay_crossing_ms", "delay from crossing ms", "%.3g"),
    ("points_penetration_max_mm", "4-point pen mm", "%.3g"),
    ("penetration_max_mm", "pen max mm", "%.3g"),
    ("coach_penetration_max_mm", "coach pen mm", "%.3g"),
    ("step_shortenings", "shortenings", "%d"),
    ("unresolved_steps", "unresolved", "%d"),
    ("joint_rms_deg", "joint RMS deg", "%.3g"),
    ("us_per_frame", "us/frame", "%.3g"),
]


def reference(values, key):
    """the reference value of a swept key: 0.02 for the zone when swept, else the middle"""
    if key == "correction.thickness" and 0.02 in values:
        return 0.02
    return values[len(values) // 2]


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) >= 2 else 2
    path = os.path.join(argv[1], "metrics.json")
    try:
        with open(path) as fp:
            doc = json.load(fp)
        runs = doc["runs"]
    except (OSError, ValueError, KeyError) as e:
        print("modes_table: %s: %s" % (path, e), file=sys.stderr)
        return 1
    swept = {}
    for r in runs:
        for k, v in r.get("params", {}).items():
            swept.setdefault(k, [])
            if v not in swept[k]:
                swept[k].append(v)
    keep = {k: reference(v, k) for k, v in swept.items()
            if k != "correction.mode" and k not in READINGS and len(v) > 1}
    if "--all" not in argv:
        runs = [r for r in runs if all(r["params"].get(k) == v for k, v in keep.items())]
    readings = [k for k in READINGS if len(swept.get(k, [])) > 1]
    head = ["mode"] + [k.split(".")[-1] for k in readings] + [c[1] for c in COLUMNS]
    if "--all" in argv:
        head = ["id"] + head
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in runs:
        mt = r.get("metrics") or {}
        cfg = r.get("config", {}).get("correction", {})
        cells = [cfg.get("mode", "")] + [str(r["params"].get(k, "")) for k in readings]
        for key, _, fmt in COLUMNS:
            cells.append(fmt % mt[key] if key in mt else "")
        if "--all" in argv:
            cells = [r.get("id", "")] + cells
        print("| " + " | ".join(cells) + " |")
    if keep and "--all" not in argv:
        print("(at %s)" % ", ".join("%s = %s" % (k, v) for k, v in sorted(keep.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
