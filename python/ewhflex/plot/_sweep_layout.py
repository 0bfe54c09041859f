"""Layout helpers of the sweep figures: error bars, dodging, category axes, legends."""

import math
import sys

from ._common import DIRECTIONS

def _yerr(points):
    """Asymmetric error bars from (lo, hi) around the peak; NaN where no band."""
    lower = [max(0.0, f - lo) if math.isfinite(lo) else math.nan for _, f, lo, _ in points]
    upper = [max(0.0, hi - f) if math.isfinite(hi) else math.nan for _, f, _, hi in points]
    return [lower, upper]


def _dodge(axis, n):
    """Horizontal offsets that keep n series' error bars apart on this axis."""
    if n <= 1:
        return [0.0] * max(n, 1)
    if axis is None or not axis.numeric:
        step = min(0.6 / n, 0.15)
    else:
        xs = sorted(axis.pos.values())
        gaps = [b - a for a, b in zip(xs, xs[1:]) if b > a]
        gap = min(gaps) if gaps else max(abs(xs[0]), 1.0) * 0.5
        step = gap * min(0.3 / n, 0.05)
    return [(i - (n - 1) / 2.0) * step for i in range(n)]


def _setup_category_axis(ax, axis, show_labels):
    xs = [axis.pos[v] for v in axis.values]
    ax.set_xticks(xs)
    ax.set_xticklabels([axis.short(v) for v in axis.values] if show_labels else [])
    if not axis.numeric or len(xs) == 1:
        ax.set_xlim(min(xs) - 0.5, max(xs) + 0.5)
    else:
        span = max(xs) - min(xs)
        ax.set_xlim(min(xs) - 0.2 * span, max(xs) + 0.2 * span)
    if not axis.numeric and max(len(axis.short(v)) for v in axis.values) > 12:
        for t in ax.get_xticklabels():
            t.set_rotation(20)
            t.set_horizontalalignment("right")
    ax.grid(True, color="#dddddd", linewidth=0.6)


class SensitivityData:
    """Peak flexibility of one area indexed by the swept values, month and direction."""

    def __init__(self, cases, area, peaks):
        self.cases, self.area = cases, area
        self.months = sorted({k[2] for k in peaks})
        self.window = {}
        for d in DIRECTIONS:
            ws = {k[3] for k in peaks if k[1] == d}
            if ws:
                self.window[d] = min(ws)
        self.params = cases.param_axes
        pidx = [cases.axes.index(a) for a in self.params]
        # (param values tuple, direction, month) -> (case, peak) of the shortest window
        self.point, dup = {}, 0
        for case in cases.ids:
            pv = tuple(cases.values[case][i] for i in pidx)
            for d, w in self.window.items():
                for m in self.months:
                    p = peaks.get((case, d, m, w))
                    if p is None:
                        continue
                    key = (pv, d, m)
                    if key in self.point:
                        dup += 1
                        continue
                    self.point[key] = (case, p)
        if dup:
            print(f"plot.py: warning: area {area!r}: {dup} peak(s) repeat the same swept values "
                  "and month in several cases; the first case is drawn", file=sys.stderr)
        self.present = sorted({k[0] for k in self.point})

    def combos(self, axis_name):
        """Distinct value tuples of the other parameter axes, in axis order."""
        i = self.params.index(axis_name)
        others = [a for a in self.params if a != axis_name]
        keys = {tuple(v for j, v in enumerate(pv) if j != i) for pv in self.present}
        order = [self.cases.axis[a].values for a in others]
        return others, sorted(keys, key=lambda t: [order[j].index(v) for j, v in enumerate(t)])

    def series(self, axis_name, combo, direction, month):
        """[(x value, peak)] along axis_name for one combination of the other axes."""
        i = self.params.index(axis_name)
        out = []
        for v in self.cases.axis[axis_name].values:
            pv = list(combo)
            pv.insert(i, v)
            hit = self.point.get((tuple(pv), direction, month))
            if hit is not None:
                out.append((v, hit[1]))
        return out


def _draw_sens_series(ax, axis, series_specs, has_band):
    """series_specs: [(points [(raw x, peak)], colour, marker, linestyle)]"""
    offsets = _dodge(axis, len(series_specs))
    for (points, colour, marker, ls), off in zip(series_specs, offsets):
        if not points:
            continue
        x = [axis.pos[v] + off for v, _ in points]
        y = [p[1] for _, p in points]
        yerr = _yerr([p for _, p in points]) if has_band else None
        ax.errorbar(x, y, yerr=yerr, color=colour, marker=marker, markersize=6,
                    linestyle=ls if axis.numeric else "none", linewidth=1.2, elinewidth=1.0,
                    capsize=3, markerfacecolor=colour, markeredgecolor="white",
                    markeredgewidth=0.6)
        if not axis.numeric and len(points) > 1:  # faint guide between categories
            ax.plot(x, y, color=colour, linestyle=ls, linewidth=0.8, alpha=0.35)


def _combo_label(others, combo, cases):
    if not others:
        return "all cases"
    return ", ".join(f"{a.rsplit('.', 1)[-1]} = {cases.axis[a].short(v)}"
                     for a, v in zip(others, combo))


def _sens_ylabel(direction):
    sym = "$\\Delta P^{+}$" if direction == "up" else "$\\Delta P^{-}$"
    return f"Peak {sym} [MW]"


def _sens_dir_title(direction, window):
    kind = "Upward" if direction == "up" else "Downward"
    return f"{kind} flexibility, Δt = {window} min"


def _band_handle():
    from matplotlib.lines import Line2D
    return Line2D([], [], color="#555555", marker="|", markersize=12, linestyle="none",
                  label="error bar: 95 % interval flex_lo_mw … flex_hi_mw of the "
                        "bias-corrected peak flex_corrected_mw")


def _zero_floor(ax):
    """Start the (shared) y axis at 0 when nothing drawn is negative, else include 0."""
    lo, hi = ax.get_ylim()
    group = ax.get_shared_y_axes().get_siblings(ax)
    ax.set_ylim(0.0 if min(a.dataLim.y0 for a in group) >= 0 else min(0.0, lo), hi)


def _layout_with_title(fig, title):
    """tight_layout, then the suptitle just above the highest panel title.

    Placed after the layout, it may lie above the figure, which savefig(bbox_inches="tight")
    includes.
    """
    fig.tight_layout()
    renderer = fig.canvas.get_renderer()
    to_fig = fig.transFigure.inverted()
    top = max(ax.get_tightbbox(renderer).transformed(to_fig).y1
              for ax in fig.axes if ax.get_visible())
    fig.suptitle(title, fontsize=14, y=top + 0.12 / fig.get_figheight(), va="bottom")


def _legends_below(fig, bottom_axes, column_legends, handles, title):
    """Per-column legends under the bottom panel of their column, then the figure legend.

    Placed after the layout, in figure coordinates; they may lie below the figure, which
    savefig(bbox_inches="tight") includes.
    """
    renderer = fig.canvas.get_renderer()
    to_fig = fig.transFigure.inverted()
    y_axes = min(ax.get_tightbbox(renderer).transformed(to_fig).y0 for ax in bottom_axes)
    lowest = y_axes
    for c, ltitle, lh in column_legends:
        pos = bottom_axes[c].get_position()
        leg = fig.legend(handles=lh, loc="upper center", bbox_to_anchor=(pos.x0 + pos.width / 2,
                                                                         y_axes - 0.01),
                         ncol=1, frameon=False, fontsize=9.5, title=ltitle, title_fontsize=9)
        lowest = min(lowest, leg.get_window_extent(renderer).transformed(to_fig).y0)
    ncol = min(len(handles), 6)
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, lowest - 0.015),
               ncol=ncol, frameon=False, fontsize=10, title=title, title_fontsize=9)
