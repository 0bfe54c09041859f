"""Figures of the run's virtual battery (battery.csv, docs/model.md §22; docs/battery.md),
drawn with the run figures when the run has it.

Per area:

  battery_envelope_<area>
      the battery over the measured day, one row per month: the power band (base power
      p_base with p_base - u_down .. p_base + u_up) and the energy band (-e_down .. e_up
      around the base's stored heat), hour by hour, the refined battery's limits dashed;
  battery_check_<area>
      the flat bids of the SPEC battery and of the refined one (dispatch.csv's battery_mw,
      battery_refined_mw) vs the firm MW the simulated
      controller held (with its 95 % interval) against the start τ, one panel per month,
      window (and rebound cap) and direction; drawn only when the run has dispatches.
"""

import os
from collections import defaultdict

from ._read import _parse_float, _parse_int, _parse_month, read_csv
from ._common import InputError
from . import dispatch

BATTERY_CSV = "battery.csv"
BATTERY_REQUIRED = ("area", "month", "hour", "p_base_mw", "u_up_mw", "u_down_mw", "e_up_mwh",
                    "e_down_mwh", "u_up_refined_mw", "u_down_refined_mw", "e_up_refined_mwh",
                    "e_down_refined_mwh")
HOURS = 24
UP, DOWN, BASE = "#d62728", "#1f77b4", "#444444"


def has_battery(run_dir):
    return os.path.isfile(os.path.join(run_dir, BATTERY_CSV))


def load(run_dir):
    """-> battery[area][month] = {column: [24 values by hour]}; every hour once."""
    path = os.path.join(run_dir, BATTERY_CSV)
    rows, _ = read_csv(path, BATTERY_REQUIRED)
    out, seen = defaultdict(dict), {}
    for ln, r in rows:
        area, month = r["area"].strip(), _parse_month(r["month"], path, ln)
        hour = _parse_int(r["hour"], path, ln, "hour")
        if not 0 <= hour < HOURS:
            raise InputError(f"{path}:{ln}: hour {hour} is outside 0..23")
        if (area, month, hour) in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} month={month} "
                             f"hour={hour} (first at line {seen[area, month, hour]})")
        seen[area, month, hour] = ln
        hours = out[area].setdefault(month, {c: [None] * HOURS for c in BATTERY_REQUIRED[3:]})
        for c in BATTERY_REQUIRED[3:]:
            hours[c][hour] = _parse_float(r[c], path, ln, c)
    for area, months in out.items():
        for month, hours in months.items():
            if None in hours["p_base_mw"]:
                missing = [h for h, v in enumerate(hours["p_base_mw"]) if v is None]
                raise InputError(f"{path}: area {area!r} month {month} has no rows for hours "
                                 f"{', '.join(map(str, missing))}")
    return out


def _steps(values):
    """An hourly series as a step line over 0..24 h: each hour's value held to its end."""
    return list(range(HOURS + 1)), list(values) + [values[-1]]


def plot_envelope(plt, saver, area, slug, months):
    order = sorted(months)
    fig, axes = plt.subplots(len(order), 2, figsize=(12, 2.6 * len(order)), squeeze=False)
    for row, month in enumerate(order):
        b = months[month]
        power, energy = axes[row]
        x, base = _steps(b["p_base_mw"])
        _, hi = _steps([p + u for p, u in zip(b["p_base_mw"], b["u_up_mw"])])
        _, lo = _steps([p - u for p, u in zip(b["p_base_mw"], b["u_down_mw"])])
        power.fill_between(x, lo, hi, step="post", color="#bbbbbb", alpha=0.5, linewidth=0,
                           label="p_base − u_down .. p_base + u_up")
        power.step(x, hi, where="post", color=UP, linewidth=1.0, label="up power limit")
        power.step(x, lo, where="post", color=DOWN, linewidth=1.0, label="down power limit")
        _, hi = _steps([p + u for p, u in zip(b["p_base_mw"], b["u_up_refined_mw"])])
        _, lo = _steps([p - u for p, u in zip(b["p_base_mw"], b["u_down_refined_mw"])])
        power.step(x, hi, where="post", color=UP, linewidth=1.0, linestyle="--",
                   label="refined up (held for an hour)")
        power.step(x, lo, where="post", color=DOWN, linewidth=1.0, linestyle="--",
                   label="refined down (held for an hour)")
        power.step(x, base, where="post", color=BASE, linewidth=1.2, label="base p_base")
        power.set_ylabel("Power [MW]")
        _, e_up = _steps(b["e_up_mwh"])
        _, e_down = _steps([-e for e in b["e_down_mwh"]])
        energy.fill_between(x, e_down, e_up, step="post", color="#bbbbbb", alpha=0.5,
                            linewidth=0, label="−e_down .. e_up")
        energy.step(x, e_up, where="post", color=UP, linewidth=1.0, label="e_up (can take)")
        energy.step(x, e_down, where="post", color=DOWN, linewidth=1.0,
                    label="−e_down (can give)")
        _, e_up = _steps(b["e_up_refined_mwh"])
        _, e_down = _steps([-e for e in b["e_down_refined_mwh"]])
        energy.step(x, e_up, where="post", color=UP, linewidth=1.0, linestyle="--",
                    label="refined e_up (in 4 h)")
        energy.step(x, e_down, where="post", color=DOWN, linewidth=1.0, linestyle="--",
                    label="refined −e_down (in 4 h)")
        energy.axhline(0.0, color="#888888", linewidth=0.8)
        energy.set_ylabel("Energy vs base [MWh]")
        for ax, what in ((power, "power band"), (energy, "energy band at the hour's start")):
            ax.set_xlim(0, HOURS)
            ax.set_xticks(range(0, HOURS + 1, 3))
            ax.grid(True, color="#dddddd", linewidth=0.6)
            ax.set_xlabel("Hour of the measured day [h]")
            ax.set_title(f"month {month}: {what}", fontsize=10)
            if row == 0:
                ax.legend(loc="best", fontsize=8)
    fig.suptitle(f"{area}: virtual battery over the day (docs/model.md §22)")
    fig.tight_layout(rect=(0, 0, 1, dispatch.SUPTITLE_TOP))
    saver.save(fig, f"battery_envelope_{slug}", area,
               "virtual battery per month: power band p_base − u_down .. p_base + u_up and "
               "energy band −e_down .. e_up over the hours of the measured day, the refined "
               "battery's limits dashed")


def has_battery_dispatch(run_dir):
    """Whether the run's dispatch.csv has the batteries' predictions (battery_mw and
    battery_refined_mw)."""
    if not (dispatch.has_dispatch(run_dir) and has_battery(run_dir)):
        return False
    with open(os.path.join(run_dir, dispatch.DISPATCH_CSV), encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    return "battery_mw" in header and "battery_refined_mw" in header


def plot_check(plt, saver, area, slug, dispatches):
    def panel(ax, ds, x):
        dispatch.firm_band(ax, ds, x, "firm MW (simulated controller)")
        ax.plot(x, [d["battery_mw"] for d in ds], color="#e377c2", marker="x", linestyle="--",
                label="SPEC battery's flat bid")
        ax.plot(x, [d["battery_refined_mw"] for d in ds], color="#2ca02c", marker="+",
                linestyle=":", label="refined battery's flat bid")
    fig = dispatch.start_panels(plt, dispatches, panel)
    fig.suptitle(f"{area}: the batteries' predictions vs the simulated firm MW")
    fig.tight_layout(rect=(0, 0, 1, dispatch.SUPTITLE_TOP))
    saver.save(fig, f"battery_check_{slug}", area,
               "the flat bids of the SPEC battery and the refined one (battery_mw, "
               "battery_refined_mw) vs the firm MW the simulated controller held, with its "
               "95 % interval, against the start τ")


def draw(plt, saver, run_dir, slugs):
    """Draws the battery figures of every area of the run into saver; slugs: area -> name."""
    batteries = load(run_dir)
    for area in sorted(batteries):
        plot_envelope(plt, saver, area, slugs.get(area, area), batteries[area])
    if has_battery_dispatch(run_dir):
        checked = dispatch.load(run_dir, extra=("battery_mw", "battery_refined_mw"))
        for area in sorted(checked):
            plot_check(plt, saver, area, slugs.get(area, area), checked[area])
