#!/usr/bin/env python3
"""Draw the figures of an ewhflex run (after Conte et al., Figs. 3-6).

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
expected column or holds unusable values (and for command-line errors), 1 when
matplotlib is not available.
"""

import argparse
import csv
import json
import math
import os
import re
import sys
import tempfile

# --------------------------------------------------------------------------- #
# Input description
# --------------------------------------------------------------------------- #

FLEX_CSV = "flexibility.csv"
PROFILES_CSV = "profiles.csv"
SUBAGG_CSV = "subaggregates.csv"

# Columns this script reads from each CSV (other columns are ignored).
FLEX_REQUIRED = ("area", "month", "direction", "window_min", "start_min", "flex_mw", "raw_min_mw")
FLEX_OPTIONAL = ("flex_lo_mw", "flex_hi_mw")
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


# --------------------------------------------------------------------------- #
# CSV reading (standard library only)
# --------------------------------------------------------------------------- #

def _parse_float(text, path, lineno, col, optional=False):
    text = (text or "").strip()
    if text == "":
        if optional:
            return math.nan
        raise InputError(f"{path}:{lineno}: empty value in column '{col}'")
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{path}:{lineno}: column '{col}': not a number: {text!r}") from None


def _parse_int(text, path, lineno, col):
    value = _parse_float(text, path, lineno, col)
    if not math.isfinite(value) or value != int(value):
        raise InputError(f"{path}:{lineno}: column '{col}': not an integer: {text!r}")
    return int(value)


def _parse_month(text, path, lineno):
    """Month as 1..12; accepts integers or English month names / abbreviations."""
    t = (text or "").strip()
    low = t.lower()
    for i, (name, abbr) in enumerate(zip(MONTH_NAMES, MONTH_ABBR)):
        if low in (name.lower(), abbr.lower()):
            return i + 1
    m = _parse_int(t, path, lineno, "month")
    if not 1 <= m <= 12:
        raise InputError(f"{path}:{lineno}: month {m} is outside 1..12")
    return m


def read_csv(path, required, optional=()):
    """Yield (lineno, row dict) for each data row; check the header first.

    Returns (rows, present_optional) where rows is a list of (lineno, dict).
    """
    if not os.path.isfile(path):
        raise InputError(f"missing input file: {path}")
    with open(path, newline="", encoding="utf-8-sig") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"{path}: file is empty (no header row)") from None
        header = [h.strip() for h in header]
        missing = [c for c in required if c not in header]
        if missing:
            raise InputError(
                f"{path}: missing expected column(s): {', '.join(missing)}\n"
                f"  expected at least: {', '.join(required)}\n"
                f"  found:             {', '.join(header)}")
        index = {c: header.index(c) for c in list(required) + [c for c in optional if c in header]}
        present_optional = tuple(c for c in optional if c in header)
        rows = []
        for lineno, rec in enumerate(reader, start=2):
            if not rec or all(not x.strip() for x in rec):
                continue
            if len(rec) < len(header):
                rec = rec + [""] * (len(header) - len(rec))
            rows.append((lineno, {c: rec[i] for c, i in index.items()}))
    if not rows:
        raise InputError(f"{path}: no data rows")
    return rows, present_optional


def load_flexibility(path):
    """-> {area: {direction: {month: {window: [(start_min, flex, lo, hi), ...]}}}}, has_band"""
    rows, opt = read_csv(path, FLEX_REQUIRED, FLEX_OPTIONAL)
    has_band = "flex_lo_mw" in opt and "flex_hi_mw" in opt
    return flex_from_rows(rows, path, has_band), has_band


def flex_from_rows(rows, path, has_band):
    """(lineno, row) pairs of one run -> {area: {direction: {month: {window: [...]}}}}"""
    data, seen = {}, {}
    for ln, r in rows:
        area = r["area"].strip()
        direction = r["direction"].strip().lower()
        if direction not in DIRECTIONS:
            raise InputError(f"{path}:{ln}: direction must be 'up' or 'down', got {r['direction']!r}")
        month = _parse_month(r["month"], path, ln)
        window = _parse_int(r["window_min"], path, ln, "window_min")
        start = _parse_float(r["start_min"], path, ln, "start_min")
        flex = _parse_float(r["flex_mw"], path, ln, "flex_mw")
        _parse_float(r["raw_min_mw"], path, ln, "raw_min_mw", optional=True)  # validated, not drawn
        lo = _parse_float(r.get("flex_lo_mw"), path, ln, "flex_lo_mw", optional=True) if has_band else math.nan
        hi = _parse_float(r.get("flex_hi_mw"), path, ln, "flex_hi_mw", optional=True) if has_band else math.nan
        key = (area, direction, month, window, start)
        if key in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} direction={direction} "
                             f"month={month} window_min={window} start_min={start:g} "
                             f"(first at line {seen[key]})")
        seen[key] = ln
        (data.setdefault(area, {}).setdefault(direction, {}).setdefault(month, {})
             .setdefault(window, []).append((start, flex, lo, hi)))
    for area in data.values():
        for months in area.values():
            for windows in months.values():
                for series in windows.values():
                    series.sort()
    return data


def load_profiles(path):
    """-> {area: {month: {'minute': [...], 'base': [...], ...}}}, present SE columns"""
    rows, opt = read_csv(path, PROFILES_REQUIRED, PROFILES_OPTIONAL)
    tmp, seen = {}, {}
    for ln, r in rows:
        area = r["area"].strip()
        month = _parse_month(r["month"], path, ln)
        minute = _parse_float(r["minute"], path, ln, "minute")
        vals = [_parse_float(r[c], path, ln, c) for c in ("base_mw", "max_mw", "min_mw")]
        ses = [_parse_float(r[c], path, ln, c, optional=True) if c in opt else math.nan
               for c in PROFILES_OPTIONAL]
        key = (area, month, minute)
        if key in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} month={month} "
                             f"minute={minute:g} (first at line {seen[key]})")
        seen[key] = ln
        tmp.setdefault(area, {}).setdefault(month, []).append((minute, *vals, *ses))
    data = {}
    for area, months in tmp.items():
        for month, recs in months.items():
            recs.sort()
            cols = list(zip(*recs))
            data.setdefault(area, {})[month] = {
                "minute": cols[0], "base": cols[1], "max": cols[2], "min": cols[3],
                "base_se": cols[4], "max_se": cols[5], "min_se": cols[6],
            }
            if len(recs) != 1440:
                print(f"plot.py: warning: {path}: area {area!r} month {month} has "
                      f"{len(recs)} rows (expected 1440)", file=sys.stderr)
    return data, opt


def load_subaggregates(path):
    """-> {area: {zone: {class: {month: (t0min, tsp_unclamped, tsp_used)}}}}"""
    rows, _ = read_csv(path, SUBAGG_REQUIRED)
    data, seen = {}, {}
    for ln, r in rows:
        area, zone, cls = r["area"].strip(), r["zone"].strip(), r["class"].strip()
        month = _parse_month(r["month"], path, ln)
        _parse_float(r["nominal_mw"], path, ln, "nominal_mw", optional=True)  # validated, not drawn
        vals = tuple(_parse_float(r[c], path, ln, c, optional=True)
                     for c in ("t0min_c", "tsp_min_unclamped_c", "tsp_min_c"))
        key = (area, zone, cls, month)
        if key in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} zone={zone!r} "
                             f"class={cls!r} month={month} (first at line {seen[key]})")
        seen[key] = ln
        data.setdefault(area, {}).setdefault(zone, {}).setdefault(cls, {})[month] = vals
    return data


# --------------------------------------------------------------------------- #
# Helpers
# --------------------------------------------------------------------------- #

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


# --------------------------------------------------------------------------- #
# Figure writing
# --------------------------------------------------------------------------- #

class Saver:
    def __init__(self, fig_dir, formats, dpi, note=None):
        self.fig_dir, self.formats, self.dpi = fig_dir, formats, dpi
        self.note = note  # small grey line above each figure (e.g. the sweep case), or None
        self.written = []  # (area, stem, description, [file names])

    def save(self, fig, stem, area, description):
        if self.note:
            # above the suptitle; bbox_inches="tight" grows the canvas to include it
            fig.text(0.01, 1.0, self.note, ha="left", va="bottom", fontsize=9, color="#555555")
        files = []
        for fmt in self.formats:
            name = f"{stem}.{fmt}"
            fd, tmp = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".{fmt}.tmp", dir=self.fig_dir)
            try:
                with os.fdopen(fd, "wb") as f:
                    metadata = {"Date": None} if fmt in ("svg", "pdf") else None
                    fig.savefig(f, format=fmt, dpi=self.dpi, metadata=metadata,
                                bbox_inches="tight", pad_inches=0.15)
                os.chmod(tmp, 0o644)
                os.replace(tmp, os.path.join(self.fig_dir, name))
            except BaseException:
                try:
                    os.unlink(tmp)
                except OSError:
                    pass
                raise
            files.append(name)
        self.written.append((area, stem, description, files))
        import matplotlib.pyplot as plt
        plt.close(fig)


def write_text_atomic(path, text):
    d = os.path.dirname(path) or "."
    fd, tmp = tempfile.mkstemp(prefix=".index.", suffix=".md.tmp", dir=d)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def hour_axis(ax, label=True):
    ax.set_xlim(0, 24)
    ax.set_xticks(range(0, 25, 3))
    ax.grid(True, color="#dddddd", linewidth=0.6)
    if label:
        ax.set_xlabel("Time of day [h]")


def month_grid(plt, months, title, ylabel):
    nrows, ncols = grid_shape(len(months))
    fig, axes = plt.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False,
                             figsize=(5.2 * ncols, 3.3 * nrows + 1.1))
    flat = [ax for row in axes for ax in row]
    for ax in flat[len(months):]:
        ax.set_visible(False)
    used = flat[:len(months)]
    for i, (ax, month) in enumerate(zip(used, months)):
        ax.set_title(MONTH_NAMES[month - 1])
        r, c = divmod(i, ncols)
        # x label on the lowest visible panel of each column
        lowest = (r + 1) * ncols + c >= len(months)
        hour_axis(ax, label=lowest)
        if lowest:
            ax.xaxis.set_tick_params(labelbottom=True)
        if c == 0:
            ax.set_ylabel(ylabel)
    fig.suptitle(title, fontsize=14)
    return fig, used


def finish_layout(fig, legend_rows):
    """Leave room for the suptitle on top and a figure legend underneath."""
    # tight_layout already makes room for the suptitle; only reserve the legend strip.
    h = fig.get_figheight()
    bottom = min(0.35, (0.12 + 0.3 * legend_rows) / h)
    fig.tight_layout(rect=(0, bottom, 1, 1))


def plot_flex(plt, saver, area, slug, by_dir, has_band):
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    for direction, (title, ylabel) in DIRECTIONS.items():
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
                                 label="band: flex_lo_mw … flex_hi_mw"))
        ncol = min(len(handles), 5)
        fig.legend(handles=handles, loc="lower center", ncol=ncol, frameon=False, fontsize=11)
        finish_layout(fig, math.ceil(len(handles) / ncol))
        kind = "Upward" if direction == "up" else "Downward"
        saver.save(fig, f"flex_{direction}_{slug}", area,
                   f"{kind} flexibility vs. time of day, one panel per month, one line per window")


def plot_profiles(plt, saver, area, slug, months_data, se_cols, se_mult):
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    months = sorted(months_data)
    fig, axes = month_grid(plt, months, f"Aggregate power profiles — {area}", "Power [MW]")
    series = (("base", "base", "#000000", "-"),
              ("max", "max-OC", "#D55E00", "--"),
              ("min", "min-OC", "#0072B2", "-."))
    se_drawn = False
    for ax, month in zip(axes, months):
        d = months_data[month]
        x = [m / 60.0 for m in d["minute"]]
        ax.fill_between(x, d["min"], d["max"], color="#999999", alpha=0.18, linewidth=0)
        for key, _, col, ls in series:
            se_key = f"{key}_se"
            if f"{key}_se_mw" in se_cols and finite(list(d[se_key])):
                lo = [v - se_mult * s for v, s in zip(d[key], d[se_key])]
                hi = [v + se_mult * s for v, s in zip(d[key], d[se_key])]
                ax.fill_between(x, lo, hi, color=col, alpha=0.25, linewidth=0)
                se_drawn = True
            ax.plot(x, d[key], color=col, linestyle=ls, linewidth=1.4)
    ymax = max(max(finite(list(months_data[m]["max"])) or [0.0]) for m in months)
    ymin = min(min(finite(list(months_data[m]["min"])) or [0.0]) for m in months)
    axes[0].set_ylim(min(0.0, ymin * 1.05), ymax * 1.08 if ymax > 0 else 1.0)
    handles = [Line2D([], [], color=c, linestyle=ls, linewidth=1.8, label=lab)
               for _, lab, c, ls in series]
    handles.append(Patch(facecolor="#999999", alpha=0.3, label="min-OC … max-OC region"))
    if se_drawn:
        handles.append(Patch(facecolor="#555555", alpha=0.35,
                             label=f"±{se_mult:g} standard error"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False, fontsize=11)
    finish_layout(fig, 1)
    saver.save(fig, f"profiles_{slug}", area,
               "Base, max-OC and min-OC power profiles vs. time of day, one panel per month")


def plot_setpoints(plt, saver, area, slug, zones_data, base_setpoint):
    from matplotlib.lines import Line2D
    zones = sorted(zones_data, key=natural_key)
    classes = sorted({c for z in zones_data.values() for c in z}, key=natural_key)
    months = sorted({m for z in zones_data.values() for c in z.values() for m in c})
    colours = {c: SERIES_COLOURS[i % len(SERIES_COLOURS)] for i, c in enumerate(classes)}
    # quantity -> (index in tuple, label, linestyle, marker, filled)
    # drawn in this order: the hollow 'unclamped' squares go under the filled 'used' dots, so
    # where the clamp does not bind a dot sits inside a square.
    quantities = (
        (0, "$T_0^{min}$", ":", "v", True, 5),
        (1, "min-OC set-point (unclamped)", "--", "s", False, 7.5),
        (2, "min-OC set-point (used)", "-", "o", True, 4),
    )
    nrows, ncols = grid_shape(len(zones))
    fig, axs = plt.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False,
                            figsize=(max(5.2 * ncols, 10.5), 3.4 * nrows + 1.5))
    flat = [ax for row in axs for ax in row]
    for ax in flat[len(zones):]:
        ax.set_visible(False)
    values = []
    for i, (ax, zone) in enumerate(zip(flat, zones)):
        r, c = divmod(i, ncols)
        for cls in classes:
            per_month = zones_data[zone].get(cls, {})
            ms = sorted(per_month)
            if not ms:
                continue
            for idx, _, ls, marker, filled, size in quantities:
                y = [per_month[m][idx] for m in ms]
                values += finite(y)
                ax.plot(ms, y, linestyle=ls, marker=marker, color=colours[cls], linewidth=1.3,
                        markersize=size, markerfacecolor=colours[cls] if filled else "none")
        if base_setpoint is not None:
            ax.axhline(base_setpoint, color="#555555", linestyle=(0, (6, 3)), linewidth=1.0)
        ax.set_title(f"Climate zone {zone}")
        ax.grid(True, color="#dddddd", linewidth=0.6)
        ax.set_xticks(months)
        ax.set_xticklabels([MONTH_ABBR[m - 1] for m in months])
        lowest = (r + 1) * ncols + c >= len(zones)
        if lowest:
            ax.set_xlabel("Month")
            ax.xaxis.set_tick_params(labelbottom=True)
        if c == 0:
            ax.set_ylabel("Temperature [°C]")
    if len(months) == 1:
        flat[0].set_xlim(months[0] - 0.5, months[0] + 0.5)
    else:
        flat[0].set_xlim(months[0] - 0.3, months[-1] + 0.3)
    if base_setpoint is not None:
        values.append(base_setpoint)
    if values:
        lo, hi = min(values), max(values)
        pad = max(1.0, 0.06 * (hi - lo))
        flat[0].set_ylim(lo - pad, hi + pad)
    fig.suptitle(f"$T_0^{{min}}$ and min-OC set-points per EWH class — {area}", fontsize=14)
    class_handles = [Line2D([], [], color=colours[c], linewidth=2.5, label=f"class {c}")
                     for c in classes]
    qty_handles = [Line2D([], [], color="#444444", linestyle=ls, marker=mk, linewidth=1.3,
                          markersize=size, markerfacecolor="#444444" if filled else "none",
                          label=lab)
                   for _, lab, ls, mk, filled, size in quantities]
    if base_setpoint is not None:
        qty_handles.append(Line2D([], [], color="#555555", linestyle=(0, (6, 3)), linewidth=1.0,
                                  label=f"base set-point ({base_setpoint:g} °C)"))
    leg1 = fig.legend(handles=class_handles, loc="lower center", bbox_to_anchor=(0.5, 0.0),
                      ncol=min(len(class_handles), 6), frameon=False, fontsize=11,
                      title="colour: EWH class", title_fontsize=10)
    fig.add_artist(leg1)
    h = fig.get_figheight()
    class_rows = math.ceil(len(class_handles) / 6)
    fig.legend(handles=qty_handles, loc="lower center",
               bbox_to_anchor=(0.5, (0.3 + 0.3 * class_rows) / h),
               ncol=len(qty_handles), frameon=False, fontsize=11,
               title="line style: quantity", title_fontsize=10)
    finish_layout(fig, class_rows + 2.6)
    saver.save(fig, f"setpoints_{slug}", area,
               "T_0^min and min-OC set-points (used, unclamped) per EWH class vs. month, "
               "one panel per climate zone")


def figure_index_lines(saver):
    """Markdown lines listing the written figures per area, with the PNGs embedded."""
    lines = []
    by_area = {}
    for area, stem, desc, files in saver.written:
        by_area.setdefault(area, []).append((stem, desc, files))
    for area in sorted(by_area, key=natural_key):
        lines += [f"## {area}", ""]
        for stem, desc, files in by_area[area]:
            links = ", ".join(f"[{f.rsplit('.', 1)[1]}]({f})" for f in files)
            lines.append(f"- **{stem}** — {desc} ({links})")
        lines.append("")
        for stem, desc, files in by_area[area]:
            png = next((f for f in files if f.endswith(".png")), None)
            if png:
                lines += [f"![{stem}]({png})", ""]
    return lines


def write_index(saver, fig_dir, run_dir, preamble=()):
    lines = ["# ewhflex figures", "",
             f"Run directory: `{os.path.abspath(run_dir)}`", "",
             *preamble,
             "Generated by `tools/plot.py`.", ""]
    lines += figure_index_lines(saver)
    write_text_atomic(os.path.join(fig_dir, "index.md"), "\n".join(lines))


# --------------------------------------------------------------------------- #
# Sweep folders (ewhflex sweep SWEEP.toml --out DIR)
# --------------------------------------------------------------------------- #

CASES_CSV = "cases.csv"
# Axes that only choose which months / areas a case computes: the month and the area are
# already columns of every table, so these never become x-axes of the sensitivity figures.
RUN_AXES = ("run.months", "run.areas")
PER_CASE_AUTO_MAX = 12       # per-case figures by default only up to this many cases
MAX_MARKER_COMBOS = 4        # other-axis combinations one panel may tell apart by marker
MAX_PANEL_SERIES = 12        # months x combinations one panel may hold before faceting
COMBO_MARKERS = ("o", "s", "^", "D")
COMBO_LINESTYLES = ("-", "--", "-.", ":")
# 12 distinguishable colours (matplotlib tab10, black, light blue) when many months are drawn.
MANY_MONTH_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                      "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aec7e8")

RUN_JSON = "run.json"


def load_parameter_labels(case_dir):
    """x labels of the scenario keys, from the "parameters" of a case's run.json (written from
    the engine's one descriptor per parameter). Empty if that run.json is absent or older."""
    try:
        with open(os.path.join(case_dir, RUN_JSON), encoding="utf-8") as f:
            parameters = json.load(f).get("parameters", {})
    except (OSError, ValueError):
        return {}
    labels = {}
    for name, d in parameters.items():
        if isinstance(d, dict) and isinstance(d.get("label"), str):
            unit = d.get("unit") or ""
            labels[name] = d["label"] + (f" [{unit}]" if unit else "")
    return labels


def axis_label(name, labels):
    """x label of a swept parameter: description with unit, then the scenario key."""
    return f"{labels[name]}\n({name})" if name in labels else name


def _looks_like_path(value):
    return ("/" in value or "\\" in value
            or re.search(r"\.(csv|toml|txt|json|tsv|dat)$", value, re.IGNORECASE) is not None)


def _as_number(value):
    try:
        x = float(value)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


class SweepAxis:
    """One swept parameter: its distinct values, x positions and tick labels."""

    def __init__(self, name, raw_values):
        self.name = name
        distinct = list(dict.fromkeys(raw_values))  # order of first appearance = sweep order
        numbers = [_as_number(v) for v in distinct]
        self.numeric = all(n is not None for n in numbers)
        if self.numeric:
            self.values = sorted(distinct, key=_as_number)
            self.pos = {v: _as_number(v) for v in self.values}
            self.labels = {v: f"{_as_number(v):g}" for v in self.values}
        else:
            self.values = distinct
            self.pos = {v: float(i) for i, v in enumerate(distinct)}
            stems = {v: (os.path.splitext(os.path.basename(v.rstrip("/\\")))[0] or v)
                     if _looks_like_path(v) else v for v in distinct}
            if len(set(stems.values())) < len(stems):  # two paths share a stem: show them whole
                stems = {v: v for v in distinct}
            self.labels = stems

    def short(self, value):
        return self.labels.get(value, value)


class SweepCases:
    """cases.csv: case ids in order, axis names, each case's axis values (strings)."""

    def __init__(self, path):
        self.path = path
        if not os.path.isfile(path):
            raise InputError(f"missing input file: {path}")
        with open(path, newline="", encoding="utf-8-sig") as f:
            records = list(csv.reader(f))
        if not records:
            raise InputError(f"{path}: file is empty (no header row)")
        header = [h.strip() for h in records[0]]
        if not header or header[0] != "case":
            raise InputError(f"{path}: the first column must be 'case', found "
                             f"{', '.join(header) or '(nothing)'}")
        self.axes = header[1:]
        if any(not a for a in self.axes):
            raise InputError(f"{path}: empty axis name in the header")
        dup = sorted({a for a in self.axes if self.axes.count(a) > 1})
        if dup:
            raise InputError(f"{path}: axis column(s) listed twice: {', '.join(dup)}")
        clash = [a for a in self.axes if a in FLEX_REQUIRED + FLEX_OPTIONAL + ("case",)]
        if clash:
            raise InputError(f"{path}: axis name(s) clash with table columns: {', '.join(clash)}")
        self.ids, self.values = [], {}
        for ln, rec in enumerate(records[1:], start=2):
            if not rec or all(not x.strip() for x in rec):
                continue
            if len(rec) != len(header):
                raise InputError(f"{path}:{ln}: expected {len(header)} fields "
                                 f"({', '.join(header)}), found {len(rec)}")
            case = _parse_int(rec[0], path, ln, "case")
            if case < 0:
                raise InputError(f"{path}:{ln}: case {case} is negative")
            if case in self.values:
                raise InputError(f"{path}:{ln}: case {case} listed twice")
            self.ids.append(case)
            self.values[case] = [v.strip() for v in rec[1:]]
        if not self.ids:
            raise InputError(f"{path}: no data rows")
        self.axis = {a: SweepAxis(a, [self.values[c][i] for c in self.ids])
                     for i, a in enumerate(self.axes)}
        self.labels = load_parameter_labels(
            os.path.join(os.path.dirname(path), "cases", self.folder(self.ids[0])))

    @staticmethod
    def folder(case):
        return f"{case:04d}"

    def describe(self, case, short=True):
        vals = self.values[case]
        return ", ".join(f"{a} = {self.axis[a].short(v) if short else v}"
                         for a, v in zip(self.axes, vals))

    @property
    def param_axes(self):
        return [a for a in self.axes if a not in RUN_AXES]


def load_sweep_flexibility(path, cases):
    """Combined flexibility.csv -> {case: flex data as load_flexibility}, has_band."""
    required = ("case",) + tuple(cases.axes) + FLEX_REQUIRED
    rows, opt = read_csv(path, required, FLEX_OPTIONAL)
    has_band = "flex_lo_mw" in opt and "flex_hi_mw" in opt
    by_case = {}
    for ln, r in rows:
        case = _parse_int(r["case"], path, ln, "case")
        if case not in cases.values:
            raise InputError(f"{path}:{ln}: case {case} is not listed in {CASES_CSV}")
        for a, expected in zip(cases.axes, cases.values[case]):
            if r[a].strip() != expected:
                raise InputError(f"{path}:{ln}: case {case}: column '{a}' is {r[a].strip()!r} but "
                                 f"{CASES_CSV} says {expected!r} (tables of different sweeps?)")
        by_case.setdefault(case, []).append((ln, r))
    missing = [c for c in cases.ids if c not in by_case]
    if missing:
        print(f"plot.py: warning: {path}: no rows for case(s) "
              f"{', '.join(map(str, missing[:10]))}{' …' if len(missing) > 10 else ''}",
              file=sys.stderr)
    return {c: flex_from_rows(rs, path, has_band) for c, rs in by_case.items()}, has_band


def peak_of(series):
    """(start, flex, lo, hi) of the largest finite flex_mw (earliest start on ties), or None."""
    best = None
    for rec in series:
        if math.isfinite(rec[1]) and (best is None or rec[1] > best[1]):
            best = rec
    return best


def sweep_peaks(flex_by_case):
    """-> {area: {(case, direction, month, window): (start, flex, lo, hi)}}"""
    out = {}
    for case, data in flex_by_case.items():
        for area, by_dir in data.items():
            for direction, months in by_dir.items():
                for month, windows in months.items():
                    for window, series in windows.items():
                        p = peak_of(series)
                        if p is not None:
                            out.setdefault(area, {})[(case, direction, month, window)] = p
    return out


def month_colours(months):
    months = sorted(months)
    if len(months) <= len(SERIES_COLOURS) - 1:  # without the weak yellow
        return {m: SERIES_COLOURS[i] for i, m in enumerate(months)}
    return {m: MANY_MONTH_COLOURS[i % len(MANY_MONTH_COLOURS)] for i, m in enumerate(months)}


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
                  label="error bar: flex_lo_mw … flex_hi_mw at the peak start")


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


def plot_sensitivity(plt, saver, sens, slug, has_band):
    from matplotlib.lines import Line2D
    cases, area = sens.cases, sens.area
    directions = [d for d in DIRECTIONS if d in sens.window]
    if not sens.params or not directions or not sens.point:
        return
    colours = month_colours(sens.months)
    compact, facet = [], []
    for a in sens.params:
        _, combos = sens.combos(a)
        ok = len(combos) <= MAX_MARKER_COMBOS and len(combos) * len(sens.months) <= MAX_PANEL_SERIES
        (compact if ok else facet).append(a)
    month_handles = [Line2D([], [], color=colours[m], marker="o", linestyle="-", linewidth=1.2,
                            label=MONTH_NAMES[m - 1]) for m in sens.months]
    if has_band:
        month_handles.append(_band_handle())
    peak_note = ("peak = maximum over the start times of the shortest window; "
                 "colour: month")

    if compact:
        ncols = len(compact)
        column_legends = []  # (column, title, handles): what the markers of that column mean
        fig, axs = plt.subplots(len(directions), ncols, squeeze=False, sharey="row",
                                figsize=(max(5.6 * ncols, 8.0), 3.9 * len(directions) + 0.6))
        for c, a in enumerate(compact):
            axis = cases.axis[a]
            others, combos = sens.combos(a)
            for r, d in enumerate(directions):
                ax = axs[r][c]
                specs = []
                for k, combo in enumerate(combos):
                    for m in sens.months:
                        specs.append((sens.series(a, combo, d, m), colours[m],
                                      COMBO_MARKERS[k % len(COMBO_MARKERS)],
                                      COMBO_LINESTYLES[k % len(COMBO_LINESTYLES)]))
                _draw_sens_series(ax, axis, specs, has_band)
                _setup_category_axis(ax, axis, show_labels=True)
                ax.set_title(_sens_dir_title(d, sens.window[d]))
                if c == 0:
                    ax.set_ylabel(_sens_ylabel(d))
                if r == len(directions) - 1:
                    ax.set_xlabel(axis_label(a, cases.labels))
            if len(combos) > 1:
                column_legends.append((c, f"marker: {', '.join(others)}", [
                    Line2D([], [], color="#444444", marker=COMBO_MARKERS[k % len(COMBO_MARKERS)],
                           linestyle=COMBO_LINESTYLES[k % len(COMBO_LINESTYLES)]
                           if axis.numeric else "none",
                           label=_combo_label(others, combo, cases))
                    for k, combo in enumerate(combos)]))
        for r in range(len(directions)):
            _zero_floor(axs[r][0])
        _layout_with_title(fig, f"Sensitivity of peak flexibility — {area}")
        _legends_below(fig, axs[-1], column_legends, month_handles, peak_note)
        saver.save(fig, f"sensitivity_{slug}", area,
                   "Peak flexibility (shortest window, up and down) per month against "
                   + ", ".join(f"`{a}`" for a in compact))

    for a in facet:
        axis = cases.axis[a]
        others, combos = sens.combos(a)
        nrows = len(combos)
        fig, axs = plt.subplots(nrows, len(directions), squeeze=False, sharex=True, sharey="col",
                                figsize=(max(5.6 * len(directions), 8.0), 2.9 * nrows + 0.8))
        for r, combo in enumerate(combos):
            for c, d in enumerate(directions):
                ax = axs[r][c]
                specs = [(sens.series(a, combo, d, m), colours[m], "o", "-") for m in sens.months]
                _draw_sens_series(ax, axis, specs, has_band)
                _setup_category_axis(ax, axis, show_labels=(r == nrows - 1))
                head = f"{_sens_dir_title(d, sens.window[d])}\n" if r == 0 else ""
                ax.set_title(head + _combo_label(others, combo, cases), fontsize=10)
                ax.set_ylabel(_sens_ylabel(d).replace("Peak ", "Peak\n"))  # columns differ
                if r == nrows - 1:
                    ax.set_xlabel(axis_label(a, cases.labels))
        for c in range(len(directions)):
            _zero_floor(axs[0][c])
        _layout_with_title(fig, f"Sensitivity of peak flexibility to {a} — {area}")
        _legends_below(fig, axs[-1], [], month_handles,
                       peak_note + "; one panel row per combination of the other swept values")
        saver.save(fig, f"sensitivity_{slug}_{sanitise(a)}", area,
                   f"Peak flexibility (shortest window, up and down) per month against `{a}`, "
                   "one panel row per combination of the other swept values")


def plot_year(plt, saver, area, slug, peaks, cases, has_band):
    """Peak up/down flexibility (shortest and longest window) against month 1..12."""
    from matplotlib.lines import Line2D
    directions = [d for d in DIRECTIONS if any(k[1] == d for k in peaks)]
    if not directions:
        return
    fig, axs = plt.subplots(1, len(directions), squeeze=False, sharey=True,
                            figsize=(6.6 * len(directions), 4.0))
    windows_all = set()
    for c, d in enumerate(directions):
        ax = axs[0][c]
        ws = sorted({k[3] for k in peaks if k[1] == d})
        chosen = [ws[0]] if len(ws) == 1 else [ws[0], ws[-1]]
        windows_all |= set(chosen)
        styles = window_styles(chosen)
        offsets = [0.0] if len(chosen) == 1 else [-0.12, 0.12]
        order = {case: i for i, case in enumerate(cases.ids)}
        for w, off in zip(chosen, offsets):
            best = {}
            for (cs, dd, m, ww), p in sorted(peaks.items(), key=lambda kv: order[kv[0][0]]):
                if dd == d and ww == w and m not in best:  # first case wins when a month repeats
                    best[m] = p
            months = sorted(best)
            pts = [best[m] for m in months]
            ls, col = styles[w]
            ax.errorbar([m + off for m in months], [p[1] for p in pts],
                        yerr=_yerr(pts) if has_band else None, color=col, linestyle=ls,
                        marker="o" if w == chosen[0] else "s", markersize=5.5, linewidth=1.5,
                        elinewidth=1.0, capsize=3, markeredgecolor="white", markeredgewidth=0.6)
        title, _ = DIRECTIONS[d]
        ax.set_title(title)
        ax.set_xticks(range(1, 13))
        ax.set_xticklabels(MONTH_ABBR)
        ax.set_xlim(0.5, 12.5)
        ax.set_xlabel("Month")
        ax.grid(True, color="#dddddd", linewidth=0.6)
        if c == 0:
            ax.set_ylabel("Peak flexibility [MW]")
    _zero_floor(axs[0][0])
    styles = window_styles(sorted(windows_all))
    handles = [Line2D([], [], linestyle=styles[w][0], color=styles[w][1], linewidth=1.6,
                      marker="o" if w == min(windows_all) else "s",
                      label=f"Δt = {w} min") for w in sorted(windows_all)]
    if has_band:
        handles.append(_band_handle())
    _layout_with_title(fig, f"Peak flexibility over the year — {area}")
    _legends_below(fig, axs[0], [], handles, "peak = maximum over the start times of each window")
    saver.save(fig, f"year_{slug}", area,
               "Peak up and down flexibility (shortest and longest window) against month")


def write_sweep_index(saver, fig_dir, run_dir, cases, case_figs, per_case_note):
    lines = ["# ewhflex sweep figures", "",
             f"Sweep directory: `{os.path.abspath(run_dir)}`", "",
             f"{len(cases.ids)} case(s); swept axes: "
             + (", ".join(f"`{a}`" for a in cases.axes) or "(none)"), "",
             "Generated by `tools/plot.py`.", ""]
    lines += figure_index_lines(saver)
    lines += ["## Cases", ""]
    if per_case_note:
        lines += [per_case_note, ""]
    esc = lambda t: t.replace("|", "\\|")
    lines.append("| case | " + " | ".join(f"`{a}`" for a in cases.axes)
                 + (" | figures |" if case_figs else " |"))
    lines.append("|---" * (1 + len(cases.axes) + (1 if case_figs else 0)) + "|")
    for case in cases.ids:
        folder = cases.folder(case)
        cells = [folder] + [esc(v) for v in cases.values[case]]
        if case_figs:
            sv = case_figs.get(case)
            if sv is None:
                cells.append("—")
            else:
                figs = [f"[{stem}](cases/{folder}/{next((f for f in files if f.endswith('.png')), files[0])})"
                        for _, stem, _, files in sv.written]
                cells.append(f"[index](cases/{folder}/index.md): " + ", ".join(figs))
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    write_text_atomic(os.path.join(fig_dir, "index.md"), "\n".join(lines))


# --------------------------------------------------------------------------- #
# Main
# --------------------------------------------------------------------------- #

def parse_args(argv):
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
                "1 matplotlib unavailable.\n\n"
                "examples:\n  python3 tools/plot.py runs/italy --formats png --base-setpoint\n"
                "  python3 tools/plot.py runs/sensitivity --formats png --per-case"),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", metavar="RUN_DIR", help="directory of an ewhflex run holding the CSVs")
    p.add_argument("--out", metavar="FIG_DIR",
                   help="directory for the figures and index.md (default: RUN_DIR/figures)")
    p.add_argument("--formats", default="png,svg", metavar="LIST",
                   help="comma-separated output formats, e.g. png,svg,pdf (default: png,svg)")
    p.add_argument("--only", default=",".join(KINDS), metavar="LIST",
                   help="comma-separated figure kinds to draw, from flex,profiles,setpoints "
                        "(default: all); only the CSVs these need must exist")
    p.add_argument("--base-setpoint", nargs="?", type=float, const=65.0, default=None,
                   metavar="DEG_C",
                   help="draw a dashed horizontal reference line at the base set-point in the "
                        "set-point figures; given without a value it is 65 °C (default: no line)")
    p.add_argument("--se-multiplier", type=float, default=1.96, metavar="K",
                   help="half-width of the profile bands in standard errors when the *_se_mw "
                        "columns are present (default: 1.96, about a 95%% interval)")
    p.add_argument("--dpi", type=float, default=150.0, help="resolution of raster output (default: 150)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--per-case", dest="per_case", action="store_const", const=True, default=None,
                   help="sweep folders: draw every case's ordinary figures into FIG_DIR/cases/NNNN "
                        f"(default: only when there are at most {PER_CASE_AUTO_MAX} cases)")
    g.add_argument("--no-per-case", dest="per_case", action="store_const", const=False,
                   help="sweep folders: draw no per-case figures")
    args = p.parse_args(argv)
    args.formats = [f.strip().lower().lstrip(".") for f in args.formats.split(",") if f.strip()]
    if not args.formats:
        p.error("--formats: no format given")
    args.only = [k.strip().lower() for k in args.only.split(",") if k.strip()]
    bad = [k for k in args.only if k not in KINDS]
    if bad or not args.only:
        p.error(f"--only: unknown kind(s) {', '.join(bad) or '(none given)'}; choose from {', '.join(KINDS)}")
    if args.se_multiplier < 0:
        p.error("--se-multiplier must be >= 0")
    return p, args


EXIT_NO_MATPLOTLIB = 3  # tools/plotter.hpp PLOT_EXIT_NO_MATPLOTLIB: ewhflex reports it as such


def check_manifest(run_dir):
    """An ewhflex output folder is complete when manifest.json (written last) lists files
    that are all there with their SHA-256; a folder without one is used as it is."""
    path = os.path.join(run_dir, "manifest.json")
    if not os.path.exists(path):
        return
    import hashlib
    import json
    try:
        with open(path, encoding="utf-8") as f:
            files = json.load(f)["files"]
        for entry in files:
            with open(os.path.join(run_dir, entry["name"]), "rb") as f:
                if hashlib.sha256(f.read()).hexdigest() != entry["sha256"]:
                    raise InputError(f"{run_dir}: {entry['name']} does not match manifest.json "
                                     "(a run is writing the folder, or it was interrupted)")
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise InputError(f"{run_dir}: incomplete output folder ({e})") from e


def import_matplotlib():
    """Import matplotlib with the Agg backend; fall back to Debian's python3 if needed."""
    try:
        import matplotlib
    except ImportError:
        system_py = "/usr/bin/python3"
        if (os.path.exists(system_py) and not os.environ.get("EWHFLEX_PLOT_REEXEC")
                and os.path.realpath(sys.executable) != os.path.realpath(system_py)):
            # e.g. a pyenv/venv python3 first on PATH without python3-matplotlib
            os.environ["EWHFLEX_PLOT_REEXEC"] = "1"
            os.execv(system_py, [system_py, os.path.abspath(__file__)] + sys.argv[1:])
        print("plot.py: error: matplotlib is not available for "
              f"{sys.executable}; install python3-matplotlib", file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    matplotlib.use("Agg")
    matplotlib.rcParams.update({
        "svg.hashsalt": "ewhflex",  # reproducible SVG ids
        "axes.titlesize": 12, "axes.labelsize": 11,
        "xtick.labelsize": 10, "ytick.labelsize": 10,
        "axes.spines.top": False, "axes.spines.right": False,
    })
    import matplotlib.pyplot as plt
    return plt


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


def draw_run(plt, args, run, run_dir, fig_dir, note=None, preamble=()):
    """Draw the ordinary figures of one run and its index.md; -> the Saver."""
    os.makedirs(fig_dir, exist_ok=True)
    saver = Saver(fig_dir, args.formats, args.dpi, note=note)
    flex, profiles, subagg = run["flex"], run["profiles"], run["subagg"]
    areas = set()
    for d in (flex, profiles, subagg):
        if d:
            areas |= set(d)
    slugs = area_slugs(areas)
    for area in sorted(areas, key=natural_key):
        slug = slugs[area]
        if flex and area in flex:
            plot_flex(plt, saver, area, slug, flex[area], run["has_band"])
        if profiles and area in profiles:
            plot_profiles(plt, saver, area, slug, profiles[area], run["se_cols"],
                          args.se_multiplier)
        if subagg and area in subagg:
            plot_setpoints(plt, saver, area, slug, subagg[area], args.base_setpoint)
    write_index(saver, fig_dir, run_dir, preamble)
    return saver


def main_sweep(plt, args, run_dir):
    try:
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
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2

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
        try:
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
        except InputError as e:
            print(f"plot.py: error: {e}", file=sys.stderr)
            return 2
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
    print(f"plot.py: wrote {n} sweep figure file(s), {m} per-case figure file(s) for "
          f"{len(case_figs)} case(s) and index.md to {fig_dir}")
    return 0


def main(argv=None):
    parser, args = parse_args(sys.argv[1:] if argv is None else argv)
    plt = import_matplotlib()

    supported = plt.figure().canvas.get_supported_filetypes()
    plt.close("all")
    bad = [f for f in args.formats if f not in supported]
    if bad:
        parser.error(f"--formats: unsupported format(s) {', '.join(bad)}; "
                     f"supported: {', '.join(sorted(supported))}")

    run_dir = args.run_dir
    if not os.path.isdir(run_dir):
        print(f"plot.py: error: RUN_DIR is not a directory: {run_dir}", file=sys.stderr)
        return 2
    try:
        check_manifest(run_dir)
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2
    if os.path.isfile(os.path.join(run_dir, CASES_CSV)):
        return main_sweep(plt, args, run_dir)
    try:
        run = load_run(run_dir, args.only)
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2

    fig_dir = args.out or os.path.join(run_dir, "figures")
    saver = draw_run(plt, args, run, run_dir, fig_dir)
    n = sum(len(f) for _, _, _, f in saver.written)
    print(f"plot.py: wrote {n} figure file(s) and index.md to {fig_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
