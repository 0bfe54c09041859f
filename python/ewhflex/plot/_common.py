"""What every figure shares: names and colours, the input error, file-name slugs, panel
grids and axes."""

import math
import re


FLEX_CSV = "flexibility.csv"
PROFILES_CSV = "profiles.csv"
SUBAGG_CSV = "subaggregates.csv"

# Columns this script reads from each CSV (other columns are ignored).
FLEX_REQUIRED = ("area", "month", "direction", "window_min", "start_min", "flex_mw", "raw_min_mw")
# The band is drawn with the estimate it contains: the bias-corrected one (docs/model.md §16).
FLEX_OPTIONAL = ("flex_lo_mw", "flex_hi_mw", "flex_corrected_mw")
PROFILES_REQUIRED = ("area", "month", "minute", "base_mw", "max_mw", "min_mw")
PROFILES_OPTIONAL = ("base_se_mw", "max_se_mw", "min_se_mw")
SUBAGG_REQUIRED = ("area", "zone", "class", "month", "nominal_mw",
                   "t0min_c", "tsp_min_unclamped_c", "tsp_min_c")

KINDS = ("flex", "profiles", "setpoints")
KIND_CSV = {"flex": FLEX_CSV, "profiles": PROFILES_CSV, "setpoints": SUBAGG_CSV}

MONTH_NAMES = ("January", "February", "March", "April", "May", "June", "July",
               "August", "September", "October", "November", "December")
MONTH_ABBR = tuple(m[:3] for m in MONTH_NAMES)

# Okabe & Ito colour-blind-safe palette.
OKABE_ITO = {
    "black": "#000000", "orange": "#E69F00", "skyblue": "#56B4E9", "green": "#009E73",
    "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00", "purple": "#CC79A7",
}
# Order for series colours (yellow last: weak on white).
SERIES_COLOURS = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442"]

DIRECTIONS = {
    "up": ("Upward flexibility $\\Delta P^{+}$", "$\\Delta P^{+}$ [MW]"),
    "down": ("Downward flexibility $\\Delta P^{-}$", "$\\Delta P^{-}$ [MW]"),
}


class InputError(Exception):
    """Problem with RUN_DIR contents; reported with exit status 2."""



def natural_key(s):
    """Sort 'class 50L' < 'class 100L' and 'zone B' < 'zone C'."""
    return [(0, int(t), "") if t.isdigit() else (1, 0, t.lower()) for t in re.split(r"(\d+)", s)]


def sanitise(name):
    s = re.sub(r"[^A-Za-z0-9._-]+", "_", name.strip()).strip("._")
    return s or "area"


def area_slugs(areas):
    """Map area -> unique file-name-safe slug."""
    slugs, used = {}, set()
    for area in sorted(areas, key=natural_key):
        base = sanitise(area)
        slug, n = base, 2
        while slug.lower() in used:
            slug, n = f"{base}_{n}", n + 1
        used.add(slug.lower())
        slugs[area] = slug
    return slugs


def grid_shape(n):
    ncols = 1 if n == 1 else 2 if n <= 4 else 3 if n <= 9 else 4
    return math.ceil(n / ncols), ncols


def window_styles(windows):
    """Shortest dotted, longest solid (as in the paper: dotted blue ... solid black)."""
    windows = sorted(windows)
    n = len(windows)
    middle_styles = ["--", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (8, 2)), (0, (3, 1, 1, 1))]
    middle_colours = ["#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9"]
    styles = {}
    for i, w in enumerate(windows):
        if n == 1:
            styles[w] = ("-", "#000000")
        elif i == 0:
            styles[w] = (":", "#0072B2")
        elif i == n - 1:
            styles[w] = ("-", "#000000")
        else:
            styles[w] = (middle_styles[(i - 1) % len(middle_styles)],
                         middle_colours[(i - 1) % len(middle_colours)])
    return styles


def finite(values):
    return [v for v in values if isinstance(v, float) and math.isfinite(v)]


def hour_axis(ax, label=True):
    ax.set_xlim(0, 24)
    ax.set_xticks(range(0, 25, 3))
    ax.grid(True, color="#dddddd", linewidth=0.6)
    if label:
        ax.set_xlabel("Time of day [h]")


# Month grids already made in this process, by panel layout: a figure is cleared and reused
# rather than made again, because making the panels and their ticks is about a third of the
# cost of a figure (docs/python.md, "Figures"). Figures are drawn one at a time per process.
_MONTH_GRIDS = {}


def month_grid(plt, months, title, ylabel):
    """A figure with one panel per month; -> (figure, the panels in month order)."""
    grid = _MONTH_GRIDS.get(tuple(months))
    if grid is None:
        grid = _MONTH_GRIDS[tuple(months)] = _new_month_grid(plt, months)
    fig, used, ncols, heading = grid
    for ax in used:
        for artist in [*ax.lines, *ax.collections, *ax.patches]:
            artist.remove()
    for artist in [*fig.legends, *fig.texts]:
        if artist is not heading:
            artist.remove()
    for i, ax in enumerate(used):
        if i % ncols == 0:
            ax.set_ylabel(ylabel)
    heading.set_text(title)
    return fig, used


def _new_month_grid(plt, months):
    nrows, ncols = grid_shape(len(months))
    fig, axes = plt.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False,
                             figsize=(5.2 * ncols, 3.3 * nrows + 1.1))
    flat = [ax for row in axes for ax in row]
    for ax in flat[len(months):]:
        ax.set_visible(False)
    used = flat[:len(months)]
    for i, (ax, month) in enumerate(zip(used, months)):
        ax.set_title(MONTH_NAMES[month - 1], y=1.0)  # fixed: no search of the tick labels
        r, c = divmod(i, ncols)
        # x label on the lowest visible panel of each column
        lowest = (r + 1) * ncols + c >= len(months)
        hour_axis(ax, label=lowest)
        if lowest:
            ax.xaxis.set_tick_params(labelbottom=True)
    # what fig.suptitle(title, fontsize=14) draws, kept as our own text to retitle on reuse
    heading = fig.text(0.5, 0.98, "", ha="center", va="top", fontsize=14)
    return fig, used, ncols, heading


def finish_layout(fig, legend_rows):
    """Leave room for the suptitle on top and a figure legend underneath.

    Fixed margins in inches rather than a tight layout: measuring every tick label to lay
    out a figure cost more than drawing it (docs/python.md, "Figures").
    """
    w, h = fig.get_size_inches()
    axes = [ax for ax in fig.axes if ax.get_visible()]
    rows = max(ax.get_subplotspec().rowspan.stop for ax in axes)
    # A panel above the bottom row with its own x labels (an odd count in a grid) needs
    # room for them between the rows.
    inner_labels = any(ax.xaxis.get_label_text() and ax.get_subplotspec().rowspan.stop < rows
                       for ax in axes)
    bottom = (0.12 + 0.3 * legend_rows + 0.62) / h
    top = 1 - 0.72 / h
    panel_h = (top - bottom) * h / rows
    gap = 0.75 if inner_labels else 0.42
    fig.subplots_adjust(left=0.9 / w, right=1 - 0.2 / w, bottom=bottom, top=top,
                        wspace=0.12, hspace=gap / max(panel_h - gap, 0.5))


def warm_up(plt, formats, dpi):
    """Draw and discard a small figure with what the real ones use (fonts at each size,
    mathtext, a band, a legend) in every format, so that processes forked afterwards start
    with matplotlib's font, text-layout and mathtext caches filled."""
    import io
    fig, axes = month_grid(plt, [1, 2], DIRECTIONS["up"][0], DIRECTIONS["down"][1])
    axes[0].fill_between([0, 1], [0, 1], [1, 2], alpha=0.2, linewidth=0)
    axes[0].plot([0, 1], [0, 1], linestyle=":", marker="o")
    fig.legend(handles=axes[0].lines, labels=["$T_0^{min}$ Δt"], loc="lower center",
               frameon=False, fontsize=11, title="x", title_fontsize=10)
    finish_layout(fig, 1)
    for fmt in formats:
        fig.savefig(io.BytesIO(), format=fmt, dpi=dpi)


class AggFigures:
    """The part of pyplot the figures use (subplots, figure, rcParams), drawing straight
    on Agg canvases: importing pyplot and its figure manager is a third of matplotlib's import
    time, and the figures never need a window."""

    def __init__(self):
        import matplotlib
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        self.rcParams = matplotlib.rcParams
        self._figure, self._canvas = Figure, FigureCanvasAgg

    def figure(self, figsize=None):
        fig = self._figure(figsize=figsize)
        self._canvas(fig)
        return fig

    def subplots(self, nrows=1, ncols=1, *, figsize=None, **kwargs):
        fig = self.figure(figsize=figsize)
        return fig, fig.subplots(nrows, ncols, **kwargs)


def use_agg():
    """matplotlib with the figures' style; -> an AggFigures. Only for processes that exist to
    draw (the command line, ewhflex.plot.draw's child processes): it changes matplotlib's
    global state."""
    import matplotlib
    matplotlib.rcParams.update({
        "svg.hashsalt": "ewhflex",  # reproducible SVG ids
        "svg.fonttype": "none",  # text as text: a third of the SVG time, smaller files
        "axes.titlesize": 12, "axes.labelsize": 11,
        "xtick.labelsize": 10, "ytick.labelsize": 10,
        "axes.spines.top": False, "axes.spines.right": False,
    })
    return AggFigures()
