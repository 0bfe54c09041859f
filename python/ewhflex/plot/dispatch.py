"""Figures of dispatches and products (dispatch.csv, dispatch_minutes.csv, products.csv,
docs/model.md §20-§21), drawn with the run figures when the run has them.

Per area:

  dispatch_firm_<area>
      firm MW (the largest bid the priority controller holds, with its 95 % interval) vs the
      open-loop response and the potential against the start time, one panel per month,
      window (and rebound cap) and direction;
  dispatch_response_<area>
      base vs dispatched power over time and the deviation with its +-2 SE band, one row
      per chosen dispatch;
  products_<area>
      qualified MW per month and product (bars), with the criterion of a product that does
      not qualify written on its bar.

The chosen dispatches of dispatch_response are those at a product's binding start (see
at_binding_start), or every dispatch of the area when it has at most FEW_DISPATCHES.
"""

import csv
import math
import os
from collections import defaultdict

DISPATCH_CSV = "dispatch.csv"
MINUTES_CSV = "dispatch_minutes.csv"
PRODUCTS_CSV = "products.csv"
FEW_DISPATCHES = 6
SE_BAND = 2.0
DIRECTIONS = ("up", "down")
SUPTITLE_TOP = 0.97  # the panels end below the figure's title
# What a product that does not qualify is marked with on its bar (products.csv criterion).
NOT_QUALIFIED = {"below_minimum": "below min.", "not_resolvable": "not resolvable",
                 "no_interval": "no interval"}


def has_dispatch(run_dir):
    return all(os.path.isfile(os.path.join(run_dir, n))
               for n in (DISPATCH_CSV, MINUTES_CSV, PRODUCTS_CSV))


def _rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        yield from csv.DictReader(f)


def _cap(text):
    """rebound_cap: an empty cell is free release (None)."""
    return float(text) if text != "" else None


def _key(r):
    return (r["area"], int(r["month"]), r["direction"], int(r["start_min"]),
            int(r["window_min"]), _cap(r["rebound_cap"]))


def load(run_dir, extra=()):
    """-> dispatches[area] = list of dicts (one per row of dispatch.csv), with the number
    columns of `extra` too (the battery's battery_mw)."""
    out = defaultdict(list)
    for r in _rows(os.path.join(run_dir, DISPATCH_CSV)):
        d = dict(zip(("area", "month", "direction", "start_min", "window_min", "rebound_cap"),
                     _key(r)))
        for k in ("firm_mw", "firm_lo_mw", "firm_hi_mw", "open_loop_mw", "potential_mw",
                  "rebound_peak_mw", *extra):
            d[k] = float(r[k])
        out[d["area"]].append(d)
    return out


def load_products(run_dir):
    """-> products[area] = list of dicts (one per row of products.csv)."""
    out = defaultdict(list)
    for r in _rows(os.path.join(run_dir, PRODUCTS_CSV)):
        p = {k: r[k] for k in ("area", "product", "direction", "criterion")}
        p["month"] = int(r["month"])
        p["binding_start_min"] = int(r["binding_start_min"])
        for k in ("qualified_mw", "firm_lo_mw", "rebound_peak_mw"):
            p[k] = float(r[k])
        out[p["area"]].append(p)
    return out


def load_traces(run_dir, wanted):
    traces = defaultdict(lambda: {"minute": [], "base": [], "dispatched": [], "delta": [],
                                  "se": []})
    for r in _rows(os.path.join(run_dir, MINUTES_CSV)):
        key = _key(r)
        if key not in wanted:
            continue
        t = traces[key]
        t["minute"].append(int(r["minute"]))
        for name, column in (("base", "base_mw"), ("dispatched", "dispatched_mw"),
                             ("delta", "delta_mw"), ("se", "delta_se_mw")):
            t[name].append(float(r[column]))
    return traces


def _dispatch_key(d):
    return (d["area"], d["month"], d["direction"], d["start_min"], d["window_min"],
            d["rebound_cap"])


def _same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


def at_binding_start(d, p):
    """Whether dispatch d is product p's at its binding start. products.csv names no window:
    the binding dispatch is the one at that month, direction and start whose rebound peak
    (copied from it) or firm lower bound (the same at the products' 95 %) is the product's."""
    return (d["month"], d["direction"], d["start_min"]) == (
        p["month"], p["direction"], p["binding_start_min"]) and (
        _same(d["rebound_peak_mw"], p["rebound_peak_mw"]) or
        _same(d["firm_lo_mw"], p["firm_lo_mw"]))


def chosen(dispatches, products):
    """The dispatches drawn over time: those at a product's binding start, or all if few."""
    if len(dispatches) <= FEW_DISPATCHES:
        return sorted(dispatches, key=_order)
    picked = {_dispatch_key(d): d for p in products for d in dispatches
              if at_binding_start(d, p)}
    return sorted(picked.values(), key=_order)


def _order(d):
    return (d["month"], DIRECTIONS.index(d["direction"]) if d["direction"] in DIRECTIONS else 2,
            d["start_min"], d["window_min"], -1.0 if d["rebound_cap"] is None else d["rebound_cap"])


def _cap_text(cap):
    return "free release" if cap is None else f"rebound cap {cap:g}"


def _clock(minute):
    return f"{minute // 60:02d}:{minute % 60:02d}"


def start_panels(plt, dispatches, draw_panel):
    """A figure with a panel per month, window (and rebound cap) and direction, against the
    start τ: draw_panel(ax, ds, x) draws the panel's dispatches ds (by start) at x (hours)."""
    groups = defaultdict(lambda: defaultdict(list))
    for d in dispatches:
        groups[(d["month"], d["window_min"], d["rebound_cap"])][d["direction"]].append(d)
    rows = sorted(groups, key=lambda g: (g[0], g[1], -1.0 if g[2] is None else g[2]))
    fig, axes = plt.subplots(len(rows), 2, figsize=(12, 3.0 * len(rows)), squeeze=False)
    for row, (month, window, cap) in enumerate(rows):
        for col, direction in enumerate(DIRECTIONS):
            ax = axes[row][col]
            ds = sorted(groups[(month, window, cap)][direction], key=lambda d: d["start_min"])
            draw_panel(ax, ds, [d["start_min"] / 60.0 for d in ds])
            ax.axhline(0.0, color="#888888", linewidth=0.8)
            ax.set_xlim(0, 24)
            ax.set_xticks(range(0, 25, 3))
            ax.grid(True, color="#dddddd", linewidth=0.6)
            ax.set_title(f"month {month}, {direction}, Δt = {window} min, {_cap_text(cap)}")
            ax.set_xlabel("Start of the dispatch τ [h]")
            ax.set_ylabel("Power [MW]")
            if row == 0:
                ax.legend(loc="best", fontsize=8)
    return fig


def firm_band(ax, ds, x, label):
    """The firm MW of dispatches ds at x with its 95 % interval."""
    ax.fill_between(x, [d["firm_lo_mw"] for d in ds], [d["firm_hi_mw"] for d in ds],
                    color="#1f77b4", alpha=0.25, linewidth=0, label="firm, 95 % interval")
    ax.plot(x, [d["firm_mw"] for d in ds], color="#1f77b4", marker=".", label=label)


def plot_firm(plt, saver, area, slug, dispatches):
    def panel(ax, ds, x):
        firm_band(ax, ds, x, "firm MW (largest bid held)")
        ax.plot(x, [d["open_loop_mw"] for d in ds], color="#ff7f0e", marker=".",
                linestyle="-.", label="open loop")
        ax.plot(x, [d["potential_mw"] for d in ds], color="#2ca02c", linestyle="--",
                label="potential ΔP")
    fig = start_panels(plt, dispatches, panel)
    fig.suptitle(f"{area}: firm MW held by the priority controller vs open loop and potential")
    fig.tight_layout(rect=(0, 0, 1, SUPTITLE_TOP))
    saver.save(fig, f"dispatch_firm_{slug}", area,
               "firm MW: largest bid held by the priority controller, with its 95 % interval, "
               "vs the open-loop response and the potential ΔP, against the start τ")


def plot_response(plt, saver, area, slug, picked, traces):
    panels = [(d, traces[_dispatch_key(d)]) for d in picked if traces[_dispatch_key(d)]["minute"]]
    if not panels:
        return
    fig, axes = plt.subplots(len(panels), 2, figsize=(12, 3.0 * len(panels)), squeeze=False)
    for row, (d, t) in enumerate(panels):
        x = [(d["start_min"] + m) / 60.0 for m in t["minute"]]
        w0, w1 = d["start_min"] / 60.0, (d["start_min"] + d["window_min"]) / 60.0
        power, delta = axes[row]
        power.plot(x, t["base"], color="#444444", linewidth=1.0, label="base")
        power.plot(x, t["dispatched"], color="#d62728" if d["direction"] == "up" else "#1f77b4",
                   linewidth=1.2, label="dispatched")
        lo = [v - SE_BAND * s for v, s in zip(t["delta"], t["se"])]
        hi = [v + SE_BAND * s for v, s in zip(t["delta"], t["se"])]
        delta.fill_between(x, lo, hi, color="#9467bd", alpha=0.3, linewidth=0,
                           label=f"±{SE_BAND:g} SE")
        delta.plot(x, t["delta"], color="#9467bd", linewidth=1.2, label="dispatched − base")
        delta.axhline(0.0, color="#888888", linewidth=0.8)
        title = (f"month {d['month']}, {d['direction']} at {_clock(d['start_min'])} for "
                 f"{d['window_min']} min, {_cap_text(d['rebound_cap'])}")
        for ax, ylabel in ((power, "Power [MW]"), (delta, "Deviation [MW]")):
            ax.axvspan(w0, w1, color="#f0e0a0", alpha=0.5, linewidth=0, label="window")
            ax.set_title(title, fontsize=9)
            ax.set_xlabel("Hours since midnight of the measured day")
            ax.set_ylabel(ylabel)
            ax.grid(True, color="#dddddd", linewidth=0.6)
            if row == 0:
                ax.legend(loc="best", fontsize=8)
    fig.suptitle(f"{area}: dispatched response over time")
    fig.tight_layout(rect=(0, 0, 1, SUPTITLE_TOP))
    saver.save(fig, f"dispatch_response_{slug}", area,
               "base vs dispatched power and the deviation with its ±2 SE band over time "
               "(window shaded), for the dispatches at the products' binding starts")


def plot_products(plt, saver, area, slug, products):
    months = sorted({p["month"] for p in products})
    series = sorted({(p["product"], p["direction"]) for p in products})
    by_key = {(p["month"], p["product"], p["direction"]): p for p in products}
    fig, ax = plt.subplots(figsize=(max(6.0, 1.2 + 0.5 * len(months) * len(series)), 4.0))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    width = 0.8 / len(series)
    for k, (product, direction) in enumerate(series):
        for i, month in enumerate(months):
            p = by_key.get((month, product, direction))
            if p is None:
                continue
            x = i + (k - (len(series) - 1) / 2.0) * width
            ax.bar(x, p["qualified_mw"], width, color=colours[k % len(colours)],
                   label=f"{product}, fleet {direction}" if i == 0 else None)
            mark = NOT_QUALIFIED.get(p["criterion"])
            if mark:
                ax.text(x, max(p["qualified_mw"], 0.0), mark, rotation=90, ha="center",
                        va="bottom", fontsize=7, color="#555555")
    ax.set_xticks(range(len(months)))
    ax.set_xticklabels([str(m) for m in months])
    ax.set_xlabel("Month")
    ax.set_ylabel("Qualified [MW]")
    ax.grid(True, axis="y", color="#dddddd", linewidth=0.6)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"{area}: MW qualified per product (firm lower bound at the binding start)")
    fig.tight_layout()
    saver.save(fig, f"products_{slug}", area,
               "qualified MW per month and product; a product that does not qualify is marked "
               "below min. / not resolvable / no interval")


def draw(plt, saver, run_dir, slugs):
    """Draws the dispatch figures of every area of the run into saver; slugs: area -> name."""
    dispatches = load(run_dir)
    products = load_products(run_dir)
    picked = {area: chosen(ds, products.get(area, [])) for area, ds in dispatches.items()}
    traces = load_traces(run_dir, {_dispatch_key(d) for ds in picked.values() for d in ds})
    for area in sorted(dispatches):
        slug = slugs.get(area, area)
        plot_firm(plt, saver, area, slug, dispatches[area])
        plot_response(plt, saver, area, slug, picked[area], traces)
        if products.get(area):
            plot_products(plt, saver, area, slug, products[area])
