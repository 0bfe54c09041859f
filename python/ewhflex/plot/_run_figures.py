"""The figures of one run, drawn in parallel: one job per figure, in processes forked from
the caller (which has the data loaded and matplotlib set up), so the figures of a run take
about 1/cores of the time one process needs."""

import gc
import multiprocessing
import os

from ._common import FLEX_CSV, InputError, KIND_CSV, PROFILES_CSV, SUBAGG_CSV, area_slugs, \
    natural_key
from ._read import load_flexibility, load_profiles, load_subaggregates
from . import battery, dispatch, events
from ._save import Saver, write_index
from .flexibility import plot_flex
from .profiles import plot_profiles
from .setpoints import plot_setpoints


def load_run(run_dir, only):
    """Read the CSVs of one ordinary run that the figure kinds in `only` need."""
    missing = [KIND_CSV[k] for k in only if not os.path.isfile(os.path.join(run_dir, KIND_CSV[k]))]
    if missing:
        raise InputError(f"{run_dir} lacks needed CSV(s): {', '.join(missing)}\n"
                         "  (use --only to draw a subset of the figures)")
    run = {"flex": None, "has_band": None, "profiles": None, "se_cols": None, "subagg": None}
    if "flex" in only:
        run["flex"], run["has_band"] = load_flexibility(os.path.join(run_dir, FLEX_CSV))
    if "profiles" in only:
        run["profiles"], run["se_cols"] = load_profiles(os.path.join(run_dir, PROFILES_CSV))
    if "setpoints" in only:
        run["subagg"] = load_subaggregates(os.path.join(run_dir, SUBAGG_CSV))
    return run


def figure_jobs(run):
    """(kind, area, slug) of every figure, in the order of the index."""
    flex, profiles, subagg = run["flex"], run["profiles"], run["subagg"]
    areas = set()
    for d in (flex, profiles, subagg):
        if d:
            areas |= set(d)
    slugs = area_slugs(areas)
    jobs = []
    for area in sorted(areas, key=natural_key):
        if flex and area in flex:
            jobs += [("flex_up", area, slugs[area]), ("flex_down", area, slugs[area])]
        if profiles and area in profiles:
            jobs.append(("profiles", area, slugs[area]))
        if subagg and area in subagg:
            jobs.append(("setpoints", area, slugs[area]))
    return jobs


def _free_cores():
    """Cores not already busy (1-minute load average): on a loaded machine extra drawing
    processes only compete for the same cores and were measured slower than one."""
    cores = os.cpu_count() or 1
    return max(1, min(cores, round(cores - os.getloadavg()[0])))


# What the forked workers draw from: set before the fork, so that nothing is pickled.
_JOB_STATE = None


def _draw_job(job):
    plt, args, run, fig_dir, note = _JOB_STATE
    kind, area, slug = job
    saver = Saver(fig_dir, args.formats, args.dpi, note=note)
    if kind.startswith("flex_"):
        plot_flex(plt, saver, area, slug, run["flex"][area], run["has_band"],
                  directions=(kind[len("flex_"):],))
    elif kind == "profiles":
        plot_profiles(plt, saver, area, slug, run["profiles"][area], run["se_cols"],
                      args.se_multiplier)
    else:
        plot_setpoints(plt, saver, area, slug, run["subagg"][area], args.base_setpoint)
    return saver.written


def draw_run(plt, args, run, run_dir, fig_dir, note=None, preamble=()):
    """Draw the ordinary figures of one run and its index.md; -> the Saver."""
    global _JOB_STATE
    os.makedirs(fig_dir, exist_ok=True)
    jobs = figure_jobs(run)
    workers = min(getattr(args, "workers", 0) or _free_cores(), len(jobs))
    _JOB_STATE = (plt, args, run, fig_dir, note)
    try:
        if workers > 1:
            gc.freeze()  # children that collect garbage would copy every page they inherit
            with multiprocessing.get_context("fork").Pool(workers) as pool:
                written = pool.map(_draw_job, jobs, chunksize=1)
        else:
            written = [_draw_job(job) for job in jobs]
    finally:
        _JOB_STATE = None
    saver = Saver(fig_dir, args.formats, args.dpi, note=note)
    saver.written = [entry for part in written for entry in part]
    if events.has_events(run_dir):
        events.draw(plt, saver, run_dir, {area: slug for _, area, slug in jobs})
    if dispatch.has_dispatch(run_dir):
        dispatch.draw(plt, saver, run_dir, {area: slug for _, area, slug in jobs})
    if battery.has_battery(run_dir):
        battery.draw(plt, saver, run_dir, {area: slug for _, area, slug in jobs})
    write_index(saver, fig_dir, run_dir, preamble)
    return saver
