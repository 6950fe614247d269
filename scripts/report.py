#!/usr/bin/env python3
"""report.py RESULTS_DIR: summary table (stdout and RESULTS_DIR/summary.md), the artifact
figure (RESULTS_DIR/figures/artifacts.png, when the runs wrote trajectories) and the report
RESULTS_DIR/report.md. Reads only what the sweep wrote (metrics.json, runs/*/trajectory.csv)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = [  # (metric key, header)
    ("penetration_max_mm", "pen max mm"),
    ("coach_penetration_max_mm", "coach pen mm"),
    ("points_penetration_max_mm", "4-pt pen mm"),
    ("float_mean_mm", "float mm"),
    ("skate_mean_mm", "skate mm"),
    ("liftoff_delay_ms", "lift-off delay ms"),
    ("liftoff_accel_ratio", "lift-off accel ratio"),
    ("touchdown_speed_ratio", "touchdown speed ratio"),
    ("joint_rms_deg", "joint rms deg"),
    ("joint_vel_jump_max_deg_s", "vel jump deg/s"),
    ("direct_fraction", "direct frac"),
    ("step_shortenings", "shortenings"),
    ("loop_iterations_per_frame", "loop it/frame"),
    ("us_per_frame", "us/frame"),
]
POINTS = ["heel", "foot_base", "toe_base", "toe_tip"]


def fmt(v):
    if isinstance(v, float):
        return "%.3g" % v
    return str(v)


def table(runs):
    keys = list(runs[0]["params"].keys()) if runs else []
    head = ["run"] + [k.split(".")[-1] for k in keys] + [h for _, h in COLUMNS]
    rows = []
    for r in runs:
        m = r["metrics"]
        rows.append([r["id"].split("-")[0]] + [fmt(r["params"][k]) for k in keys]
                    + [fmt(m.get(k, "")) for k, _ in COLUMNS])
    return head, rows


def markdown(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def text_table(head, rows):
    w = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)]
    line = lambda cells: "  ".join(c.rjust(w[i]) for i, c in enumerate(cells))  # noqa: E731
    return "\n".join([line(head)] + [line(r) for r in rows])


def read_traj(path):
    with open(path) as fp:
        rd = csv.DictReader(fp)
        cols = {k: [] for k in rd.fieldnames}
        for row in rd:
            for k, v in row.items():
                cols[k].append(float(v))
    return cols


def lowest(cols, side, body):
    zs = [cols["%s_%s_z_%s" % (side, p, body)] for p in POINTS]
    return [min(v) for v in zip(*zs)]


def events(t, z, h=0.005, min_stance=0.2):
    """(lift-offs, touchdowns) of a lowest-point series: the ends and starts of the stance
    periods (lowest point below h) that last at least min_stance seconds, so that a toe that
    brushes the floor in swing is not taken for a step."""
    periods, start = [], None
    for k in range(len(z)):
        if z[k] <= h and start is None:
            start = k
        if z[k] > h and start is not None:
            periods.append((start, k))
            start = None
    lo, td = [], []
    for a, e in periods:
        if t[e] - t[a] >= min_stance:
            if a > 0:
                td.append(t[a])
            lo.append(t[e])
    return lo, td


def artifact_figure(results, runs, out_png):
    """Foot height of coach and trainee around a toe-off and a heel strike, per mode."""
    by_mode = {}
    for r in runs:
        mode = r["config"]["correction"]["mode"]
        path = os.path.join(results, "runs", r["id"], "trajectory.csv")
        if mode in ("none", "symmetric", "dissymmetric") and os.path.exists(path):
            by_mode.setdefault(mode, path)
    modes = [m for m in ("none", "symmetric", "dissymmetric") if m in by_mode]
    if not modes:
        return None
    # the windows: the second right-leg lift-off and touchdown of the dissymmetric trainee
    ref = read_traj(by_mode[modes[-1]])
    lo, td = events(ref["t"], lowest(ref, "r", "t"))
    if len(lo) < 2 or len(td) < 2:
        return None
    centers = [("toe-off", lo[1]), ("heel strike", td[1])]
    fig, axes = plt.subplots(2, len(modes), figsize=(4.2 * len(modes), 6.4), squeeze=False,
                             sharey="row")
    titles = {"none": "none (zero-thickness zone)", "symmetric": "symmetric zone",
              "dissymmetric": "dissymmetric automaton"}
    for j, mode in enumerate(modes):
        c = read_traj(by_mode[mode])
        t = c["t"]
        zt, zc = lowest(c, "r", "t"), lowest(c, "r", "c")
        lo_t, td_t = events(t, zt)
        for i, (name, tc) in enumerate(centers):
            ax = axes[i][j]
            sel = [k for k in range(len(t)) if abs(t[k] - tc) <= 0.2]
            ax.plot([t[k] for k in sel], [1e3 * zc[k] for k in sel], color="0.55", lw=1.5,
                    ls="--", label="coach")
            ax.plot([t[k] for k in sel], [1e3 * zt[k] for k in sel], color="C0", lw=1.8,
                    label="trainee")
            ax.axhline(0, color="k", lw=0.8)
            zone = r_thickness(runs, mode)
            if zone > 0:
                ax.axhspan(0, 1e3 * zone, color="C1", alpha=0.12, label="transition zone")
            for e in (lo_t if i == 0 else td_t):
                if abs(e - tc) <= 0.2:
                    ax.axvline(e, color="C3", lw=0.8, ls=":")
            ax.set_title("%s: %s" % (titles[mode], name), fontsize=9)
            ax.set_xlabel("time (s)")
            if j == 0:
                ax.set_ylabel("right foot, lowest of the 4 points (mm)")
            if i == 0 and j == 0:
                ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("Coach and trainee foot height around toe-off and heel strike "
                 "(dotted: trainee contact instants)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return out_png


def r_thickness(runs, mode):
    for r in runs:
        if r["config"]["correction"]["mode"] == mode:
            return r["config"]["correction"]["thickness"]
    return 0.0


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: report.py RESULTS_DIR")
    results = sys.argv[1]
    path = os.path.join(results, "metrics.json")
    try:
        with open(path) as fp:
            data = json.load(fp)
    except (OSError, ValueError) as e:
        sys.exit("report.py: %s: %s" % (path, e))
    runs = data["runs"]
    head, rows = table(runs)
    print(text_table(head, rows))
    md = markdown(head, rows)
    os.makedirs(os.path.join(results, "figures"), exist_ok=True)
    fig = artifact_figure(results, runs, os.path.join(results, "figures", "artifacts.png"))
    report = ["# %s" % data.get("name", "sweep"), ""]
    if data.get("description"):
        report += [data["description"], ""]
    report += ["Metrics (definitions: docs/metrics.md). Generated by scripts/report.py from "
               "metrics.json.", "", md, ""]
    if fig:
        report += ["## Artifacts", "", "![artifacts](figures/artifacts.png)", "",
                   "Right foot's lowest point (of heel, foot_base, toe_base, toe_tip) for the "
                   "coach (dashed) and the trainee, around the second toe-off and heel strike.",
                   ""]
    for name, text in (("summary.md", md + "\n"), ("report.md", "\n".join(report))):
        tmp = os.path.join(results, name + ".tmp")
        with open(tmp, "w") as fp:
            fp.write(text)
        os.replace(tmp, os.path.join(results, name))
    print("\nreport: %s" % os.path.join(results, "report.md"))


if __name__ == "__main__":
    main()
