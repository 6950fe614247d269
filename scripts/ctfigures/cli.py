"""The command line of scripts/figures (docs/figures.md): reads the sweep, the schema of `ct`,
makes the figures asked for and writes the report."""
import argparse
import os
import sys

from . import (artifacts as artifacts_mod, clips as clips_mod, common, contact as contact_mod,
               dynamics as dynamics_mod, maps as maps_mod,
               paper_transition,
               paper_walk, readings as readings_mod, report, schema as schema_mod,
               plot as plot_mod, stepsize as stepsize_mod, sweep as sweep_mod,
               methods as methods_mod)
from .artifacts import artifacts, readings_closeups
from .clips import clips
from .contact import contact
from .common import REPO
from .dynamics import dynamics
from .maps import MAPS, sweep_maps
from .paper_transition import fig2, fig3, fig4
from .plot import PlotError, plot
from .paper_walk import fig1, fig5, fig6_drawn, fig6_render
from .readings import readings_fig
from .stepsize import step_size
from .methods import methods_fig
from .html import write_html
from .report import markdown, table, text_table, write_report
from .sweep import Sweep, load_results

FIGURES = ["artifacts", "clips", "contact", "dynamics", "fig1", "fig2", "fig3", "fig4", "fig5",
           "fig6", "maps", "methods", "readings", "readings_closeups", "step_size"]
# the paper's figures (Fig. 1 to 6, its readings): of the Boulic walking study; a sweep of
# clips that cannot give one leaves it out of the report instead of listing it "not made"
PAPER = ("fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "readings", "readings_closeups")
FILES = {  # the files of each figure in RESULTS_DIR/figures/
    "artifacts": ["artifacts.png"], "clips": ["clips.png"], "contact": ["contact.png"],
    "dynamics": ["dynamics.png"], "fig1": ["fig1_correction_loop.png"],
    "fig2": ["fig2_transition_zone.png"], "fig3": ["fig3_transition_variables.png"],
    "fig4": ["fig4_transition_surface.png"], "fig5": ["fig5_automaton.png"],
    "fig6": ["fig6_foot_points.png", "fig6_foot_points_render.png"],
    "maps": [m[0] for m in MAPS], "readings": ["readings.png"],
    "readings_closeups": ["readings_closeups.png"], "step_size": ["step_size.png"],
    "methods": ["methods.png"]}
# the modules that name metrics, readings or modes: each lists them (METRICS, READINGS, MODES)
# for the schema check
MODULES = (common, sweep_mod, paper_walk, paper_transition, readings_mod, artifacts_mod,
           maps_mod, report, contact_mod, clips_mod, stepsize_mod, plot_mod, dynamics_mod,
           methods_mod)


def find_ct(opt):
    """the ct program: --ct, else build/ct of the repository when it exists, else None"""
    if opt:
        if not (os.path.isfile(opt) and os.access(opt, os.X_OK)):
            sys.exit("figures.py: --ct %s: not an executable file" % opt)
        return os.path.abspath(opt)
    cand = os.path.join(REPO, "build", "ct")
    return cand if os.path.isfile(cand) and os.access(cand, os.X_OK) else None


def check_schema(sch):
    """stop now, not in the middle of a figure, when the schema lacks what the figures name"""
    sch.require(metrics=[k for m in MODULES for k in getattr(m, "METRICS", ())],
                readings=[k for m in MODULES for k in getattr(m, "READINGS", ())],
                modes=[k for m in MODULES for k in getattr(m, "MODES", ())])


def parse_args():
    ap = argparse.ArgumentParser(
        prog="figures",
        description="Every figure of a finished sweep into RESULTS_DIR/figures/ and the report "
                    "RESULTS_DIR/report.md (docs/figures.md).")
    ap.add_argument("results", metavar="RESULTS_DIR", help="a finished `ct sweep` directory")
    ap.add_argument("--ct", help="the ct program (default: build/ct of this repository)")
    ap.add_argument("--schema", metavar="FILE", default=os.environ.get("CT_SCHEMA") or None,
                    help="read the rules of the C code (event thresholds, metric keys, modes, "
                         "readings) from FILE, the output of `ct schema`, instead of running "
                         "`CT schema` (default: $CT_SCHEMA when set)")
    ap.add_argument("--select", action="append", default=[], metavar="KEY=VALUE",
                    help="the swept value of the runs drawn in the trajectory figures "
                         "(default: the default reading of correction.goal_time, "
                         "strict_switch and leave_inverse, thickness 0.02, else the middle "
                         "of each list), e.g. coach.speed=1.3")
    ap.add_argument("--render", choices=["auto", "never"], default="auto",
                    help="auto: Fig. 6 also rendered by `ct render` when ct has it")
    ap.add_argument("--only", metavar="NAME[,NAME...]",
                    help="make only these figures (%s); the report then holds only them"
                    % ", ".join(FIGURES))
    ap.add_argument("--quiet", action="store_true",
                    help="print only where the figures and the report are: no summary table, "
                         "and the figures this sweep cannot give counted, not listed (the "
                         "report says why)")
    ap.add_argument("--plot", metavar="METRIC",
                    help="draw only this metric of `ct schema` over the swept key --x (a line "
                         "plot), --x and --y (a map), one line or panel per value of --by, into "
                         "figures/plot_*.png; no report")
    ap.add_argument("--x", metavar="KEY", help="--plot: the swept key along x")
    ap.add_argument("--y", metavar="KEY", help="--plot: a second swept key (a map)")
    ap.add_argument("--by", metavar="KEY", help="--plot: one line (or panel) per value of it")
    args = ap.parse_args()
    if (args.x or args.y or args.by) and not args.plot:
        ap.error("--x, --y and --by go with --plot METRIC")
    if args.plot and not args.x:
        ap.error("--plot needs --x KEY")
    args.names = FIGURES
    if args.only:
        args.names = [x for x in args.only.split(",") if x]
        bad = [x for x in args.names if x not in FIGURES]
        if bad:
            ap.error("--only: unknown figure %s (choose from %s)"
                     % (", ".join(bad), ", ".join(FIGURES)))
    return args


def main():
    args = parse_args()
    only = args.names
    results = args.results
    files = load_results(results)
    ct = find_ct(args.ct)
    sch = schema_mod.load(ct, args.schema)
    check_schema(sch)
    sw = Sweep(results, files, ct, sch, args.select, [])
    if args.plot:   # one plot, no report
        try:
            path, cap = plot(sw, os.path.join(results, "figures"), args.plot, args.x, args.y,
                             args.by)
        except PlotError as e:
            print("figures: %s" % e, file=sys.stderr)
            sys.exit(2)
        print("figures: %s\n%s" % (path, cap))
        return
    head, rows = table(sw.runs)
    if not args.quiet:
        print(text_table(head, rows))
    md = markdown(head, rows)
    figs = os.path.join(results, "figures")
    data_dir = os.path.join(results, "figure-data")
    os.makedirs(figs, exist_ok=True)
    os.makedirs(data_dir, exist_ok=True)

    # the files of the figures asked for are made again or not at all: no stale figure
    for name in only:
        for f in FILES[name]:
            if os.path.exists(os.path.join(figs, f)):
                os.remove(os.path.join(figs, f))

    walk = bool(sw.walk)
    errors = []  # figures that failed (a bug or bad data), not those the sweep cannot give
    items = []  # (section title, path or None, caption or reason)
    of_clips = sw.clip_sweep()
    left_out = []  # the paper's figures a sweep of clips cannot give (PAPER)

    def add(name, title, fn, *a):
        if name not in only:
            return
        if not walk and fn is not fig4:
            items.append((title, None, "the sweep has no walking runs"))
            return
        try:
            path, cap = fn(*a)
        except Exception as e:  # a figure that cannot be drawn must not lose the others
            path, cap = None, "failed: %s: %s" % (type(e).__name__, e)
            errors.append(title)
        if not path and name in PAPER and of_clips and title not in errors:
            left_out.append(title)
            return
        items.append((title, path, cap))

    add("artifacts", "Artifacts: magnetic shoes and mattress", artifacts, sw, figs)
    add("readings", "Readings of the paper: the artifact measures", readings_fig, sw, figs)
    add("readings_closeups", "Readings of the paper: the artifacts close up",
        readings_closeups, sw, figs)
    add("contact", "Contact beyond the paper: planted feet and the ground", contact, sw, figs)
    add("clips", "The clip suite: skate, float and penetration per clip", clips, sw, figs)
    add("step_size", "The artifacts against the step", step_size, sw, figs)
    add("methods", "The methods against each other", methods_fig, sw, figs)
    add("dynamics", "Forces: what a body would need", dynamics, sw, figs)
    add("fig1", "Fig. 1: correction loop against Coach-Trainee", fig1, sw, figs)
    add("fig2", "Fig. 2: the transition zone", fig2, sw, figs)
    add("fig3", "Fig. 3: the transition variables", fig3, sw, figs)
    add("fig4", "Fig. 4: the transition function f(d, Delta)", fig4, sw, figs, data_dir)
    add("fig5", "Fig. 5: the dissymmetric automaton", fig5, sw, figs)
    render_note, rpath = None, None
    if walk and "fig6" in only:
        try:
            rpath, rcap, render_note = fig6_render(sw, figs, data_dir, args.render)
        except Exception as e:
            rpath, rcap, render_note = None, None, "`ct render` failed: %s" % e
        if rpath:
            items.append(("Fig. 6: the four points on the rendered foot", rpath, rcap))
    add("fig6", "Fig. 6%s: the four points on the foot, from the trajectory"
        % ("b" if rpath else ""), fig6_drawn, sw, figs)
    maps, why = [], None
    if "maps" in only:
        try:
            maps, why = sweep_maps(sw, figs) if walk else ([], "the sweep has no walking runs")
        except Exception as e:
            maps, why = [], "failed: %s: %s" % (type(e).__name__, e)
            errors.append("sweep maps")

    rep_path = write_report(sw, md, items, maps, why, only, bool(args.only), render_note,
                            left_out)
    html_path, html_why = (None, "the sweep has no walking runs") if not walk else (None, None)
    if walk:
        try:
            html_path, html_why = write_html(sw, head, rows, items, maps)
        except Exception as e:  # the page must not lose the figures and report.md
            html_path, html_why = None, "failed: %s: %s" % (type(e).__name__, e)
            errors.append("report.html")
    made = [p for _, p, _ in items if p] + [p for p, _ in maps]
    missing = [(title, cap) for title, path, cap in items if not path]
    if args.quiet:
        # the figures that do not apply to this sweep: their reasons are in the report
        print("figures: %d written into %s; report: %s%s" % (
            len(made), figs, rep_path,
            " (%d not made for this sweep: why in the report)" % len(missing) if missing else ""))
    else:
        print("\nfigures: %d written into %s; report: %s" % (len(made), figs, rep_path))
        for title, cap in missing:
            print("figures: not made: %s: %s" % (title, cap), file=sys.stderr)
        if why:
            print("figures: no sweep maps: %s" % why, file=sys.stderr)
    if html_path:
        print("figures: report.html: %s" % html_path)
    elif html_why:
        print("figures: no report.html: %s" % html_why, file=sys.stderr)
    if errors:
        sys.exit("figures: %d figure(s) failed: %s" % (len(errors), "; ".join(errors)))
