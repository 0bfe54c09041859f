"""Figures of activation events (events.csv, activation.csv), drawn with the run figures.

Per area:

  event_response_<area>
      the response of chosen events over time, one panel per (month, event): base and
      event power, the window shaded, and the potential (base +- Delta P of the steady
      operating conditions) over the window for comparison;
  event_delivered_<area>
      delivered (solid: the bias-corrected min over the window of the signed deviation,
      delivered_corrected_mw, inside its 95 % band) and potential (dashed) against the start
      time, one panel per month and direction, one colour per window;
  event_rebound_<area>
      rebound peak and rebound energy after the window against the start time.

The chosen events of event_response are, per direction, the 4-hour evening product at
17:00 when the run has it, else the longest window starting nearest 17:00.
"""

import csv
import math
import os
from collections import defaultdict

EVENTS_CSV = "events.csv"
ACTIVATION_CSV = "activation.csv"
EVENING_START_MIN = 17 * 60
EVENING_WINDOW_MIN = 240


def has_events(run_dir):
    return os.path.isfile(os.path.join(run_dir, EVENTS_CSV)) and os.path.isfile(
        os.path.join(run_dir, ACTIVATION_CSV))


def _rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        yield from csv.DictReader(f)


def load(run_dir):
    """-> events[area][month] = list of dicts, traces[(area, month, dir, start, window)]."""
    events = defaultdict(lambda: defaultdict(list))
    for r in _rows(os.path.join(run_dir, EVENTS_CSV)):
        e = {k: r[k] for k in ("area", "direction")}
        e["month"] = int(r["month"])
        for k in ("start_min", "window_min", "recovery_min"):
            e[k] = int(r[k])
        for k in ("potential_mw", "delivered_mw", "delivered_lo_mw", "delivered_hi_mw",
                  "rebound_peak_mw", "rebound_energy_mwh"):
            e[k] = float(r[k])
        # The band's centre; a table written before the column existed has the band alone.
        e["delivered_corrected_mw"] = float(r.get("delivered_corrected_mw") or "nan")
        events[e["area"]][e["month"]].append(e)
    return events


def load_traces(run_dir, wanted):
    traces = defaultdict(lambda: {"base": [], "event": [], "se": []})
    for r in _rows(os.path.join(run_dir, ACTIVATION_CSV)):
        key = (r["area"], int(r["month"]), r["direction"], int(r["start_min"]),
               int(r["window_min"]))
        if key not in wanted:
            continue
        t = traces[key]
        t["base"].append(float(r["base_mw"]))
        t["event"].append(float(r["event_mw"]))
        t["se"].append(float(r["delta_se_mw"]))
    return traces


def chosen(month_events):
    """The events drawn over time: per direction, the evening product or the nearest."""
    out = []
    for direction in ("up", "down"):
        cands = [e for e in month_events if e["direction"] == direction]
        if not cands:
            continue
        out.append(min(cands, key=lambda e: (abs(e["start_min"] - EVENING_START_MIN),
                                             -e["window_min"] if e["window_min"] <= EVENING_WINDOW_MIN
                                             else e["window_min"])))
    return out


def _hours(start_min, n):
    return [(start_min + m) / 60.0 for m in range(n)]


def plot_response(plt, saver, area, slug, by_month, traces):
    panels = [(m, e) for m in sorted(by_month) for e in chosen(by_month[m])]
    if not panels:
        return
    cols = 2
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(12, 3.2 * rows), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, (month, e) in zip(axes.flat, panels):
        t = traces[(area, month, e["direction"], e["start_min"], e["window_min"])]
        x = _hours(e["start_min"], len(t["base"]))
        ax.plot(x, t["base"], color="#444444", linewidth=1.0, label="base")
        ax.plot(x, t["event"], color="#d62728" if e["direction"] == "up" else "#1f77b4",
                linewidth=1.2, label="event")
        w0, w1 = e["start_min"] / 60.0, (e["start_min"] + e["window_min"]) / 60.0
        ax.axvspan(w0, w1, color="#f0e0a0", alpha=0.5, linewidth=0, label="window")
        sign = 1.0 if e["direction"] == "up" else -1.0
        n = e["window_min"]
        ax.plot(x[:n], [b + sign * e["potential_mw"] for b in t["base"][:n]], color="#2ca02c",
                linestyle="--", linewidth=1.0, label="base ± potential")
        ax.set_title(f"month {month}, {e['direction']} at {e['start_min'] // 60:02d}:"
                     f"{e['start_min'] % 60:02d} for {e['window_min']} min")
        ax.set_xlabel("Hours since midnight of the measured day")
        ax.set_ylabel("Power [MW]")
        ax.grid(True, color="#dddddd", linewidth=0.6)
    axes.flat[0].legend(loc="best", fontsize=8)
    fig.suptitle(f"{area}: activation events, response over time")
    fig.tight_layout()
    saver.save(fig, f"event_response_{slug}", area,
               "response of chosen activation events over time (window shaded)")


def _by_window(month_events, direction):
    series = defaultdict(list)
    for e in month_events:
        if e["direction"] == direction:
            series[e["window_min"]].append(e)
    return {w: sorted(v, key=lambda e: e["start_min"]) for w, v in sorted(series.items())}


def _start_time_panel(ax, title, ylabel, legend):
    """A panel of event results against the event's start time of day."""
    ax.set_xlim(0, 24)
    ax.set_xticks(range(0, 25, 3))
    ax.grid(True, color="#dddddd", linewidth=0.6)
    ax.set_title(title)
    ax.set_xlabel("Start of the event [h]")
    ax.set_ylabel(ylabel)
    if legend:
        ax.legend(loc="best", fontsize=8)


def plot_delivered(plt, saver, area, slug, by_month):
    months = sorted(by_month)
    fig, axes = plt.subplots(len(months), 2, figsize=(12, 3.0 * len(months)), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for row, month in enumerate(months):
        for col, direction in enumerate(("up", "down")):
            ax = axes[row][col]
            for k, (window, evs) in enumerate(_by_window(by_month[month], direction).items()):
                x = [e["start_min"] / 60.0 for e in evs]
                c = colours[k % len(colours)]
                corrected = [e["delivered_corrected_mw"] for e in evs]
                if all(math.isfinite(e[k]) for e in evs
                       for k in ("delivered_corrected_mw", "delivered_lo_mw", "delivered_hi_mw")):
                    ax.plot(x, corrected, color=c, marker=".",
                            label=f"delivered (bias-corrected, 95 % band), Δt = {window} min")
                    ax.fill_between(x, [e["delivered_lo_mw"] for e in evs],
                                    [e["delivered_hi_mw"] for e in evs], color=c, alpha=0.2,
                                    linewidth=0)
                else:
                    ax.plot(x, [e["delivered_mw"] for e in evs], color=c, marker=".",
                            label=f"delivered, Δt = {window} min")
                ax.plot(x, [e["potential_mw"] for e in evs], color=c, linestyle="--",
                        label=f"potential ΔP, Δt = {window} min")
            ax.axhline(0.0, color="#888888", linewidth=0.8)
            _start_time_panel(ax, f"month {month}, {direction}", "Power [MW]", legend=row == 0)
    fig.suptitle(f"{area}: delivered vs potential flexibility")
    fig.tight_layout()
    saver.save(fig, f"event_delivered_{slug}", area,
               "delivered (bias-corrected, with its 95 % interval) vs potential flexibility "
               "against the start time")


def plot_rebound(plt, saver, area, slug, by_month):
    months = sorted(by_month)
    fig, axes = plt.subplots(len(months), 2, figsize=(12, 3.0 * len(months)), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for row, month in enumerate(months):
        for col, (key, label) in enumerate((("rebound_peak_mw", "Rebound peak [MW]"),
                                            ("rebound_energy_mwh", "Rebound energy [MWh]"))):
            ax = axes[row][col]
            k = 0
            for direction in ("up", "down"):
                for window, evs in _by_window(by_month[month], direction).items():
                    ax.plot([e["start_min"] / 60.0 for e in evs], [e[key] for e in evs],
                            color=colours[k % len(colours)], marker=".",
                            linestyle="-" if direction == "up" else "--",
                            label=f"{direction}, Δt = {window} min")
                    k += 1
            _start_time_panel(ax, f"month {month}", label, legend=row == 0)
    fig.suptitle(f"{area}: rebound after the release")
    fig.tight_layout()
    saver.save(fig, f"event_rebound_{slug}", area,
               "rebound peak and energy after the window against the start time")


def draw(plt, saver, run_dir, slugs):
    """Draws the event figures of every area of the run into saver; slugs: area -> name."""
    events = load(run_dir)
    wanted = {(a, m, e["direction"], e["start_min"], e["window_min"])
              for a, months in events.items() for m, evs in months.items() for e in chosen(evs)}
    traces = load_traces(run_dir, wanted)
    for area in sorted(events):
        slug = slugs.get(area, area)
        plot_response(plt, saver, area, slug, events[area], traces)
        plot_delivered(plt, saver, area, slug, events[area])
        plot_rebound(plt, saver, area, slug, events[area])
