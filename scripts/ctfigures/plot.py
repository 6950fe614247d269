"""`scripts/figures DIR --plot METRIC --x KEY [--y KEY] [--by KEY]` (docs/figures.md): any metric
of `ct schema` over any swept key: a line plot over --x, a map over --x and --y, one line (or
one map panel) per value of --by; the other swept keys at the sweep's reference values, and one
panel per mode when the mode is swept and not one of the keys."""
import os
import textwrap

import numpy as np
import matplotlib.pyplot as plt

from .common import MODE_TITLES, annotate_cells, fmt, fnum, metric_value, same, save_fig

METRICS = ()   # any metric of the schema; none is named here


class PlotError(Exception):
    """a --plot request this sweep cannot answer (the message names what exists)"""


def _check(sw, metric, keys):
    if not sw.walk:
        raise PlotError("--plot: the sweep has no walking runs (the metrics of `ct schema` are "
                        "the walk experiment's)")
    if metric not in sw.schema.metric_keys:
        raise PlotError("--plot %s: not a metric of `ct schema`; the metrics: %s"
                        % (metric, ", ".join(sw.schema.metric_keys)))
    for opt, k in keys:
        if k is not None and k not in sw.values:
            raise PlotError("%s %s: not a swept key of this sweep; its keys: %s"
                            % (opt, k, ", ".join(sw.keys) or "none"))
    named = [k for _, k in keys if k is not None]
    if len(set(named)) < len(named):
        raise PlotError("--x, --y and --by must be different keys (got %s)" % ", ".join(named))


def _sorted(vals):
    """a key's values in order: numbers ascending, others as the sweep gave them"""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
        return sorted(vals)
    return list(vals)


def _label(v):
    return fnum(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else fmt(v)


def plot(sw, figs, metric, x, y=None, by=None):
    """the plot's (path, caption); PlotError when the request does not fit the sweep"""
    _check(sw, metric, (("--x", x), ("--y", y), ("--by", by)))
    axes = [k for k in (x, y, by) if k]
    panels_key = "correction.mode" if ("correction.mode" in sw.values and
                                       "correction.mode" not in axes) else None
    fixed = {k: v for k, v in sw.ref.items() if k not in axes}
    xs = _sorted(sw.values[x])
    ys = _sorted(sw.values[y]) if y else [None]
    bys = _sorted(sw.values[by]) if by else [None]
    panels = [m for m in sw.schema.modes if any(sw.mode(r) == m for r in sw.walk)] \
        if panels_key else [None]
    info = next((m for m in sw.schema.metrics if m["key"] == metric), {})
    unit = info.get("unit", "")
    label = "%s (%s)" % (info.get("label", metric), unit) if unit else info.get("label", metric)

    def value(panel, xv, yv, bv):
        for r in sw.walk:
            p = r["params"]
            if panel is not None and sw.mode(r) != panel:
                continue
            if not same(p.get(x), xv) or (y and not same(p.get(y), yv)) or \
                    (by and not same(p.get(by), bv)):
                continue
            if all(same(p.get(k), v) for k, v in fixed.items() if k != panels_key):
                return metric_value(r["metrics"], metric)
        return np.nan

    if y is None:
        fig, axs = plt.subplots(1, len(panels), figsize=(4.2 * len(panels) + 1, 3.8),
                                squeeze=False, sharey=True)
        numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in xs)
        pos = np.array(xs, dtype=float) if numeric else np.arange(len(xs))
        for j, panel in enumerate(panels):
            a = axs[0][j]
            for bv in bys:
                vals = [value(panel, xv, None, bv) for xv in xs]
                a.plot(pos, vals, "-o", ms=3.5, label=("%s = %s" % (by, _label(bv))) if by else None)
            if not numeric:
                a.set_xticks(pos)
                a.set_xticklabels([_label(v) for v in xs], rotation=20, fontsize=7)
            a.set_xlabel(x)
            a.set_title(MODE_TITLES.get(panel, panel) if panel else metric, fontsize=9)
            a.grid(alpha=0.3)
            if j == 0:
                a.set_ylabel(label, fontsize=8)
            if by:
                a.legend(fontsize=7)
        kind = "line plot"
    else:
        cols = len(panels) * len(bys)
        fig, axs = plt.subplots(1, cols, figsize=(3.4 * cols + 1.6, 3.6), squeeze=False,
                                constrained_layout=True)
        grids = [(panel, bv, np.array([[value(panel, xv, yv, bv) for xv in xs] for yv in ys],
                                      dtype=float)) for panel in panels for bv in bys]
        finite = np.concatenate([g[np.isfinite(g)] for _, _, g in grids] or [np.array([])])
        vmin, vmax = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
        if vmax <= vmin:
            vmax = vmin + 1
        im = None
        for j, (panel, bv, g) in enumerate(grids):
            a = axs[0][j]
            im = a.pcolormesh(np.arange(len(xs) + 1), np.arange(len(ys) + 1), g, cmap="viridis",
                              vmin=vmin, vmax=vmax, shading="flat")
            annotate_cells(a, im, g)
            a.set_xticks(np.arange(len(xs)) + 0.5)
            a.set_xticklabels([_label(v) for v in xs], fontsize=7)
            a.set_yticks(np.arange(len(ys)) + 0.5)
            a.set_yticklabels([_label(v) for v in ys], fontsize=7)
            a.set_xlabel(x, fontsize=8)
            if j == 0:
                a.set_ylabel(y, fontsize=8)
            title = [MODE_TITLES.get(panel, panel)] if panel else []
            if by:
                title.append("%s = %s" % (by, _label(bv)))
            a.set_title(", ".join(title) or metric, fontsize=8)
        fig.colorbar(im, ax=list(axs[0]), shrink=0.9, label=label)
        kind = "map"
    title = "%s over %s%s%s%s" % (metric, x, " x %s" % y if y else "",
                                  ", one %s per %s" % ("line" if y is None else "panel", by)
                                  if by else "",
                                  " (%s)" % ", ".join("%s = %s" % (k, fmt(v))
                                                      for k, v in fixed.items()
                                                      if k != panels_key)
                                  if fixed else "")
    # wrapped to the figure's width (about 9 characters a cm at this size)
    width = int(fig.get_size_inches()[0] * 2.54 * 4.2)
    fig.suptitle("\n".join(textwrap.wrap(title, max(width, 30))), fontsize=9)
    if y is None:
        fig.tight_layout()
    name = "plot_%s_%s%s%s.png" % (metric, x, "_" + y if y else "", "_by_" + by if by else "")
    os.makedirs(figs, exist_ok=True)   # only now: a request refused above writes nothing
    path = save_fig(fig, os.path.join(figs, name.replace("/", "_")))
    cap = ("A %s of %s over %s%s%s, the other swept keys at the sweep's reference values%s; a "
           "missing point or a blank cell: no run, or no such event in it." % (
               kind, label, x, " (columns) and %s (rows)" % y if y else "",
               ", one %s per value of %s" % ("line" if y is None else "panel", by) if by else "",
               ", one panel per mode" if panels_key else ""))
    return path, cap
