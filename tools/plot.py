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

Exit status: 0 on success, 2 when RUN_DIR lacks a needed CSV, a CSV lacks an
expected column or holds unusable values (and for command-line errors), 1 when
matplotlib is not available.
"""

import argparse
import csv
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
    return data, has_band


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
    def __init__(self, fig_dir, formats, dpi):
        self.fig_dir, self.formats, self.dpi = fig_dir, formats, dpi
        self.written = []  # (area, stem, description, [file names])

    def save(self, fig, stem, area, description):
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


def write_index(saver, fig_dir, run_dir):
    lines = ["# ewhflex figures", "",
             f"Run directory: `{os.path.abspath(run_dir)}`", "",
             "Generated by `tools/plot.py`.", ""]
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
                f"  {SUBAGG_CSV}:   {','.join(SUBAGG_REQUIRED)}\n\n"
                "exit status: 0 ok; 2 missing CSV / missing column / bad value / usage error;\n"
                "1 matplotlib unavailable.\n\n"
                "example:\n  python3 tools/plot.py runs/italy --formats png --base-setpoint"),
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
        sys.exit(1)
    matplotlib.use("Agg")
    matplotlib.rcParams.update({
        "svg.hashsalt": "ewhflex",  # reproducible SVG ids
        "axes.titlesize": 12, "axes.labelsize": 11,
        "xtick.labelsize": 10, "ytick.labelsize": 10,
        "axes.spines.top": False, "axes.spines.right": False,
    })
    import matplotlib.pyplot as plt
    return plt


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
    missing = [KIND_CSV[k] for k in args.only if not os.path.isfile(os.path.join(run_dir, KIND_CSV[k]))]
    if missing:
        print(f"plot.py: error: {run_dir} lacks needed CSV(s): {', '.join(missing)}\n"
              "  (use --only to draw a subset of the figures)", file=sys.stderr)
        return 2
    try:
        flex = has_band = profiles = se_cols = subagg = None
        if "flex" in args.only:
            flex, has_band = load_flexibility(os.path.join(run_dir, FLEX_CSV))
        if "profiles" in args.only:
            profiles, se_cols = load_profiles(os.path.join(run_dir, PROFILES_CSV))
        if "setpoints" in args.only:
            subagg = load_subaggregates(os.path.join(run_dir, SUBAGG_CSV))
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2

    fig_dir = args.out or os.path.join(run_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    saver = Saver(fig_dir, args.formats, args.dpi)

    areas = set()
    for d in (flex, profiles, subagg):
        if d:
            areas |= set(d)
    slugs = area_slugs(areas)
    for area in sorted(areas, key=natural_key):
        slug = slugs[area]
        if flex and area in flex:
            plot_flex(plt, saver, area, slug, flex[area], has_band)
        if profiles and area in profiles:
            plot_profiles(plt, saver, area, slug, profiles[area], se_cols, args.se_multiplier)
        if subagg and area in subagg:
            plot_setpoints(plt, saver, area, slug, subagg[area], args.base_setpoint)

    write_index(saver, fig_dir, run_dir)
    n = sum(len(f) for _, _, _, f in saver.written)
    print(f"plot.py: wrote {n} figure file(s) and index.md to {fig_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
