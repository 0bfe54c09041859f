"""The paper's Figs. 3-6: upward and downward flexibility against time of day, one panel
per month, one line per window. With replicas the line is the bias-corrected estimate
(flex_corrected_mw) inside its 95 % band (flex_lo_mw … flex_hi_mw), docs/model.md §16;
with one replica it is the paper's estimate flex_mw."""

import math
import sys

from ._common import DIRECTIONS, finish_layout, finite, month_grid, window_styles

def plot_flex(plt, saver, area, slug, by_dir, has_band, directions=tuple(DIRECTIONS)):
    """One figure per direction in `directions` ("up", "down")."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    for direction in directions:
        title, ylabel = DIRECTIONS[direction]
        months_data = by_dir.get(direction)
        if not months_data:
            print(f"plot.py: warning: no '{direction}' flexibility rows for area {area!r}",
                  file=sys.stderr)
            continue
        months = sorted(months_data)
        windows = sorted({w for m in months_data.values() for w in m})
        styles = window_styles(windows)
        fig, axes = month_grid(plt, months, f"{title} — {area}", ylabel)
        ymin, ymax = 0.0, 0.0
        band_drawn = False
        for ax, month in zip(axes, months):
            for w in windows:
                series = months_data[month].get(w)
                if not series:
                    continue
                ls, col = styles[w]
                x = [s / 60.0 for s, _, _, _ in series]
                y = [v for _, v, _, _ in series]
                if has_band:
                    lo = [v for _, _, v, _ in series]
                    hi = [v for _, _, _, v in series]
                    if finite(lo) and finite(hi):
                        ax.fill_between(x, lo, hi, color=col, alpha=0.15, linewidth=0)
                        band_drawn = True
                        ymin = min([ymin] + finite(lo))
                        ymax = max([ymax] + finite(hi))
                ax.plot(x, y, linestyle=ls, color=col, linewidth=1.6)
                ymin = min([ymin] + finite(y))
                ymax = max([ymax] + finite(y))
        pad = 0.05 * (ymax - ymin) if ymax > ymin else 1.0
        axes[0].set_ylim(ymin - (pad if ymin < 0 else 0), ymax + pad)
        handles = [Line2D([], [], linestyle=styles[w][0], color=styles[w][1], linewidth=1.8,
                          label=f"Δt = {w} min") for w in windows]
        if band_drawn:
            handles.append(Patch(facecolor="#888888", alpha=0.3,
                                 label="lines: bias-corrected flex_corrected_mw; "
                                       "band: its 95 % interval flex_lo_mw … flex_hi_mw"))
        ncol = min(len(handles), 5)
        fig.legend(handles=handles, loc="lower center", ncol=ncol, frameon=False, fontsize=11)
        finish_layout(fig, math.ceil(len(handles) / ncol))
        kind = "Upward" if direction == "up" else "Downward"
        estimate = ("the bias-corrected estimate with its 95 % band" if band_drawn
                    else "the paper's estimate")
        saver.save(fig, f"flex_{direction}_{slug}", area,
                   f"{kind} flexibility vs. time of day ({estimate}), one panel per month, "
                   "one line per window", tight=False)
