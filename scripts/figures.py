#!/usr/bin/env python3
"""figures.py RESULTS_DIR [--ct CT] [--schema FILE] [--select KEY=VALUE]... [--render auto|never]
[--only NAME[,NAME...]] [--quiet]

Every figure of a finished sweep into RESULTS_DIR/figures/ and the report RESULTS_DIR/report.md
(with RESULTS_DIR/summary.md, the summary table alone). The entry point of scripts/figures; the
figures are the package scripts/ctfigures/, one module per figure family. Reads only what the
project wrote: metrics.json and sweep.json of the sweep, runs/<id>/trajectory.csv, the CSV of
`ct transition --grid 41`, the trajectories of the few runs it needs replayed with `ct run`
when the sweep ran without them, and the rules of the C code (event thresholds, metric keys,
modes, readings) from `ct schema`. No number shown in a figure or a caption is typed here.
Figures, data sources and the schema: docs/figures.md.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from ctfigures.cli import main  # noqa: E402

if __name__ == "__main__":
    main()
