"""Draw the figures of an ewhflex run (after Conte et al., Figs. 3-6): the command line of
ewhflex.plot (tools/plot.py RUN_DIR, or python3 -m ewhflex.plot RUN_DIR).

Reads the tidy CSVs an ewhflex run writes into RUN_DIR and draws, per area:

  flex_up_<area>, flex_down_<area>
      upward / downward flexibility (Delta P+ / Delta P-) against time of day,
      one panel per month, one line per window Delta t (the paper's Figs. 3-6);
  profiles_<area>
      base, max-OC and min-OC power profiles against time of day, one panel per month;
  setpoints_<area>
      T_0^min and the min-OC set-point (used and unclamped) per EWH class against
      month, one panel per climate zone.

It also writes FIG_DIR/index.md listing the figures. Every file is written to a
temporary name in FIG_DIR and then renamed, so readers never see half a figure.

When RUN_DIR is a sweep folder (it holds cases.csv; made by `ewhflex sweep`), it
draws from the combined flexibility.csv, per area:

  sensitivity_<area>
      peak (over the start times) up / down flexibility of the shortest window per
      month against each swept parameter, with flex_lo_mw..flex_hi_mw error bars at
      the peak start; an axis whose other-axis combinations are too many for markers
      gets its own faceted figure sensitivity_<area>_<axis> instead;
  year_<area>
      (sweeps over run.months / run.areas only) peak up / down flexibility of the
      shortest and longest window against month;

and the ordinary figures of each case into FIG_DIR/cases/NNNN/ (by default only for
at most 12 cases; see --per-case). FIG_DIR/index.md lists everything.

Exit status: 0 on success, 2 when RUN_DIR lacks a needed CSV, a CSV lacks an
expected column or holds unusable values (and for command-line errors), 3 when
matplotlib is not available, 130 when interrupted while waiting (--wait).
"""

import argparse
import importlib.util
import os
import sys

from ._common import (FLEX_CSV, FLEX_OPTIONAL, FLEX_REQUIRED, KIND_CSV, KINDS, PROFILES_CSV,
                      PROFILES_OPTIONAL, PROFILES_REQUIRED, SUBAGG_CSV, SUBAGG_REQUIRED,
                      InputError, area_slugs, natural_key, use_agg, warm_up)
from ._manifest import manifest_problem
from ._options import DrawOptions
from ._run_figures import draw_run, load_run
from ._save import Saver, write_sweep_index
from ._sweep_layout import SensitivityData
from .sensitivity import plot_sensitivity
from .sweep_cases import (CASES_CSV, PER_CASE_AUTO_MAX, RUN_AXES, SweepCases,
                          load_sweep_flexibility, sweep_peaks)
from .year import plot_year


def parse_args(argv):
    """-> (the parser, the DrawOptions, whether --wait was given)."""
    p = argparse.ArgumentParser(
        prog="plot.py",
        description=__doc__.split("\n\n", 1)[1].rsplit("\n\nExit status", 1)[0],
        epilog=("inputs read from RUN_DIR (extra columns are ignored):\n"
                f"  {FLEX_CSV}:     {','.join(FLEX_REQUIRED)}\n"
                f"                       optional {','.join(FLEX_OPTIONAL)} (drawn as a band)\n"
                f"  {PROFILES_CSV}:        {','.join(PROFILES_REQUIRED)}\n"
                f"                       optional {','.join(PROFILES_OPTIONAL)} (drawn as ±k·SE bands)\n"
                f"  {SUBAGG_CSV}:   {','.join(SUBAGG_REQUIRED)}\n"
                f"  sweep folder:        {CASES_CSV} (case,<axis>...) and the combined\n"
                f"                       {FLEX_CSV} (case,<axis>...,<columns above>)\n"
                "                       plus cases/NNNN/ run folders for the per-case figures\n\n"
                "exit status: 0 ok; 2 missing CSV / missing column / bad value / usage error;\n"
                "3 matplotlib unavailable; 130 interrupted while waiting (--wait).\n\n"
                "examples:\n  python3 tools/plot.py runs/italy --formats png --base-setpoint\n"
                "  python3 tools/plot.py runs/sensitivity --formats png --per-case"),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", metavar="RUN_DIR", help="directory of an ewhflex run holding the CSVs")
    p.add_argument("--out", metavar="FIG_DIR",
                   help="directory for the figures and index.md (default: RUN_DIR/figures)")
    p.add_argument("--formats", default="png", metavar="LIST",
                   help="comma-separated output formats, e.g. png,svg,pdf (default: png; each "
                        "further format draws every figure once more)")
    p.add_argument("--only", default=",".join(KINDS), metavar="LIST",
                   help="comma-separated figure kinds to draw, from flex,profiles,setpoints "
                        "(default: all); only the CSVs these need must exist")
    p.add_argument("--base-setpoint", nargs="?", type=float, const=65.0, default=None,
                   metavar="DEG_C",
                   help="draw a dashed horizontal reference line at the base set-point in the "
                        "set-point figures; given without a value it is 65 °C (default: no line)")
    p.add_argument("--se-multiplier", type=float, default=DrawOptions.se_multiplier, metavar="K",
                   help="half-width of the profile bands in standard errors when the *_se_mw "
                        "columns are present (default: 1.96, about a 95%% interval)")
    p.add_argument("--dpi", type=float, default=DrawOptions.dpi,
                   help="resolution of raster output (default: 100, a 1040-pixel-wide month "
                        "grid; 150 costs 40 %% more time)")
    p.add_argument("--workers", type=int, default=DrawOptions.workers, metavar="N",
                   help="processes drawing the figures of a run in parallel (default: one per "
                        "idle core)")
    p.add_argument("--wait", action="store_true",
                   help="import matplotlib and warm it up, then wait for a line on standard "
                        "input before reading RUN_DIR: 'draw [N]' draws (with N processes "
                        "unless --workers is given), anything else or end of input exits 0 "
                        "without drawing. ewhflex starts the plotter this way before its "
                        "simulation, so that the set-up overlaps the simulation")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--per-case", dest="per_case", action="store_const", const=True, default=None,
                   help="sweep folders: draw every case's ordinary figures into FIG_DIR/cases/NNNN "
                        f"(default: only when there are at most {PER_CASE_AUTO_MAX} cases)")
    g.add_argument("--no-per-case", dest="per_case", action="store_const", const=False,
                   help="sweep folders: draw no per-case figures")
    args = p.parse_args(argv)
    formats = [f.strip().lower().lstrip(".") for f in args.formats.split(",") if f.strip()]
    if not formats:
        p.error("--formats: no format given")
    only = [k.strip().lower() for k in args.only.split(",") if k.strip()]
    bad = [k for k in only if k not in KINDS]
    if bad or not only:
        p.error(f"--only: unknown kind(s) {', '.join(bad) or '(none given)'}; choose from {', '.join(KINDS)}")
    if args.se_multiplier < 0:
        p.error("--se-multiplier must be >= 0")
    options = DrawOptions(args.run_dir, args.out, formats, only, args.dpi, args.workers,
                          args.base_setpoint, args.se_multiplier, args.per_case)
    return p, options, args.wait


EXIT_NO_MATPLOTLIB = 3  # tools/plotter.hpp PLOT_EXIT_NO_MATPLOTLIB: ewhflex reports it as such


def check_manifest(run_dir):
    """An ewhflex output folder is complete when manifest.json (written last) lists files
    that are all there with their SHA-256 (_manifest.py); a folder without one is used as it
    is, and files it does not list are not read."""
    problem = manifest_problem(run_dir, require=False, strays=False)
    if problem:
        path, why = problem
        raise InputError(f"{path}: {why}")


def import_matplotlib():
    """Import matplotlib with the Agg backend; fall back to Debian's python3 if needed."""
    if importlib.util.find_spec("matplotlib") is None:
        system_py = "/usr/bin/python3"
        if (os.path.exists(system_py) and not os.environ.get("EWHFLEX_PLOT_REEXEC")
                and os.path.realpath(sys.executable) != os.path.realpath(system_py)):
            # e.g. a pyenv/venv python3 first on PATH without python3-matplotlib
            os.environ["EWHFLEX_PLOT_REEXEC"] = "1"
            os.execv(system_py, [system_py, os.path.abspath(sys.argv[0])] + sys.argv[1:])
        print("plot.py: error: matplotlib is not available for "
              f"{sys.executable}; install python3-matplotlib", file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    return use_agg()


def draw_sweep(plt, args, run_dir):
    """The figures of a sweep folder; -> (a one-line summary, the figure files). Raises
    InputError."""
    cases = SweepCases(os.path.join(run_dir, CASES_CSV))
    flex_by_case, has_band = {}, False
    if "flex" in args.only and not os.path.isfile(os.path.join(run_dir, FLEX_CSV)):
        raise InputError(f"sweep folder {run_dir} lacks needed CSV(s): {FLEX_CSV}\n"
                         "  (use --only to draw a subset of the figures)")
    if "flex" in args.only:
        flex_by_case, has_band = load_sweep_flexibility(os.path.join(run_dir, FLEX_CSV), cases)
    per_case = (len(cases.ids) <= PER_CASE_AUTO_MAX) if args.per_case is None else args.per_case
    if per_case:  # every case folder and its CSVs must be there before anything is drawn
        for case in cases.ids:
            d = os.path.join(run_dir, "cases", cases.folder(case))
            if not os.path.isdir(d):
                raise InputError(f"case {case} ({cases.describe(case)}): missing run folder "
                                 f"{d}\n  (pass --no-per-case to skip the per-case figures)")
            missing = [KIND_CSV[k] for k in args.only
                       if not os.path.isfile(os.path.join(d, KIND_CSV[k]))]
            if missing:
                raise InputError(f"{d} lacks needed CSV(s): {', '.join(missing)}\n"
                                 "  (use --only to draw a subset of the figures, or "
                                 "--no-per-case)")

    fig_dir = args.out or os.path.join(run_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    saver = Saver(fig_dir, args.formats, args.dpi)
    peaks = sweep_peaks(flex_by_case)
    slugs = area_slugs(peaks)
    year_view = all(a in RUN_AXES for a in cases.axes)
    for area in sorted(peaks, key=natural_key):
        if cases.param_axes:
            plot_sensitivity(plt, saver, SensitivityData(cases, area, peaks[area]), slugs[area],
                             has_band)
        if year_view:
            plot_year(plt, saver, area, slugs[area], peaks[area], cases, has_band)

    case_figs, note = {}, None
    if per_case:
        for case in cases.ids:
            folder = cases.folder(case)
            case_dir = os.path.join(run_dir, "cases", folder)
            run = load_run(case_dir, args.only)
            desc = cases.describe(case)
            case_figs[case] = draw_run(
                plt, args, run, case_dir, os.path.join(fig_dir, "cases", folder),
                note=f"Sweep case {folder}" + (f": {desc}" if desc else ""),
                preamble=[f"Sweep case {folder}" + (f": {cases.describe(case, short=False)}"
                                                    if desc else "") + ".", ""])
    else:
        note = (f"Per-case figures not drawn ({len(cases.ids)} cases > {PER_CASE_AUTO_MAX}; "
                "pass `--per-case` to draw them)." if args.per_case is None
                else "Per-case figures not drawn (`--no-per-case`).")
    if not saver.written and not case_figs:
        print("plot.py: warning: no sweep figure drawn (no flexibility rows, or --only without "
              "flex and no per-case figures)", file=sys.stderr)
    write_sweep_index(saver, fig_dir, run_dir, cases, case_figs, note)
    n = sum(len(f) for _, _, _, f in saver.written)
    m = sum(len(f) for sv in case_figs.values() for _, _, _, f in sv.written)
    files = saver.paths() + [p for sv in case_figs.values() for p in sv.paths()]
    return (f"wrote {n} sweep figure file(s), {m} per-case figure file(s) for "
            f"{len(case_figs)} case(s) and index.md to {fig_dir}", files)


def draw_folder(plt, args):
    """The figures of a run or sweep folder (args: DrawOptions); -> (a one-line
    summary, the figure files). Raises InputError for a missing folder, CSV, column or a bad
    value."""
    run_dir = args.run_dir
    if not os.path.isdir(run_dir):
        raise InputError(f"RUN_DIR is not a directory: {run_dir}")
    check_manifest(run_dir)
    if os.path.isfile(os.path.join(run_dir, CASES_CSV)):
        return draw_sweep(plt, args, run_dir)
    run = load_run(run_dir, args.only)
    fig_dir = args.out or os.path.join(run_dir, "figures")
    saver = draw_run(plt, args, run, run_dir, fig_dir)
    n = sum(len(f) for _, _, _, f in saver.written)
    return f"wrote {n} figure file(s) and index.md to {fig_dir}", saver.paths()


def main(argv=None):
    parser, args, wait = parse_args(sys.argv[1:] if argv is None else argv)
    plt = import_matplotlib()

    supported = plt.figure().canvas.get_supported_filetypes()
    bad = [f for f in args.formats if f not in supported]
    if bad:
        parser.error(f"--formats: unsupported format(s) {', '.join(bad)}; "
                     f"supported: {', '.join(sorted(supported))}")
    if wait:
        warm_up(plt, args.formats, args.dpi)
        try:
            command = sys.stdin.readline().split()
        except KeyboardInterrupt:  # Ctrl-C reaches the whole process group: ewhflex stops too
            return 130
        if not command or command[0] != "draw":
            return 0
        if not args.workers and len(command) > 1 and command[1].isdigit():
            args.workers = int(command[1])
    try:
        print(f"plot.py: {draw_folder(plt, args)[0]}")
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
