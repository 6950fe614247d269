#!/usr/bin/env python3
"""report.py RESULTS_DIR [options]: kept for older commands; the same as
`scripts/figures RESULTS_DIR`: every figure into RESULTS_DIR/figures/, the summary table
(stdout and RESULTS_DIR/summary.md) and the report RESULTS_DIR/report.md. See scripts/figures.py
and docs/figures.md."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures  # noqa: E402

if __name__ == "__main__":
    figures.main()
