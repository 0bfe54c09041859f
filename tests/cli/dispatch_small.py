#!/usr/bin/env python3
"""A tiny dispatch scenario through the command line (docs/model.md §20-§21).

    python3 tests/cli/dispatch_small.py BUILD/bin/ewhflex DATA_DIR

Runs Sicily, one month, 128 heaters, 3 replicas, two windows at two starts, both directions,
a product file of its own and the fcr preset, and checks dispatch.csv, dispatch_minutes.csv
and products.csv: their headers, one row per dispatch in the documented order (area, month,
direction up first, start, window), lo <= firm <= hi and firm >= 0, the bid held at every
minute of the window, the minutes 0 .. window + horizon - 1, and the products' rows (the fcr
preset not_resolvable, never qualified). Python 3 standard library only.
"""

from __future__ import annotations

import csv
import subprocess
import sys
import tempfile
from pathlib import Path

DISPATCH_HEADER = (
    "area,month,direction,start_min,window_min,rebound_cap,firm_mw,firm_lo_mw,firm_hi_mw,"
    "open_loop_mw,potential_mw,rebound_peak_mw,rebound_energy_mwh,recovery_min,"
    "net_energy_mwh,stored_mwh_at_horizon,cold_share_base,cold_share_dispatch,horizon_min,"
    "firm_replica_mean_mw,measured_day,candidate_passes,battery_mw,battery_refined_mw")
MINUTES_HEADER = ("area,month,direction,start_min,window_min,rebound_cap,minute,base_mw,"
                  "dispatched_mw,delta_mw,delta_se_mw")
PRODUCTS_HEADER = ("area,month,product,direction,qualified_mw,firm_lo_mw,binding_start_min,"
                   "criterion,rebound_peak_mw")
HORIZON = 120
STARTS = [180, 1080]
WINDOWS = [30, 60]
PRODUCT = """title = "test block"
market_direction = "upward"
directions = ["down"]
window_min = 45
start_min = [1080, 600]
min_mw = 0.0
confidence = 0.9
full_activation_min = 5.0
"""
FCR_STARTS = [0, 240, 480, 720, 960, 1200]
TOL = 2e-6  # the CSVs print 6 decimals


def scenario(data: Path) -> str:
    return f"""[run]
seed = 7
heaters = 128
t0min_profiles = 1000
warmup_days = 1
measured_days = 1
replicas = 3
months = [8]
areas = ["Sicily"]

[flexibility]
windows_min = [15]
start_step_min = 60

[dispatch]
directions = ["down", "up"]
start_min = [{STARTS[1]}, {STARTS[0]}]
windows_min = [{WINDOWS[1]}, {WINDOWS[0]}]
horizon_min = {HORIZON}
products = ["block.toml", "fcr"]

[data]
classes = "{data}/ewh_classes.csv"
areas = "{data}/areas.csv"
ambient = "{data}/ambient_zone_month_hour.csv"
cold_water = "{data}/cold_water_monthly.csv"
hot_water_share = "{data}/hot_water/en12831_3_zero_01_05.csv"
"""


def read(path: Path, header: str) -> list[dict[str, str]]:
    if not path.is_file():
        raise AssertionError(f"{path.name} was not written")
    first = path.read_text().splitlines()[0]
    if first != header:
        raise AssertionError(f"{path.name} header is {first!r}, expected {header!r}")
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def expected_dispatches() -> list[tuple[str, int, int, str]]:
    """(direction, start, window, rebound_cap) in the documented order."""
    specs = {(d, s, w, "") for d in ("up", "down") for s in STARTS for w in WINDOWS}
    specs |= {("down", s, 45, "") for s in (600, 1080)}
    specs |= {(d, s, 240, "") for d in ("up", "down") for s in FCR_STARTS}
    order = {"up": 0, "down": 1}
    return sorted(specs, key=lambda x: (order[x[0]], x[1], x[2]))


def check_dispatch(rows: list[dict[str, str]], problems: list[str]):
    got = [(r["direction"], int(r["start_min"]), int(r["window_min"]), r["rebound_cap"])
           for r in rows]
    if got != expected_dispatches():
        problems.append(f"dispatch.csv rows {got} != {expected_dispatches()}")
    for r in rows:
        key = f"{r['direction']} {r['start_min']}+{r['window_min']}"
        firm, lo, hi = float(r["firm_mw"]), float(r["firm_lo_mw"]), float(r["firm_hi_mw"])
        if not (firm >= 0.0 and lo <= firm + TOL and firm <= hi + TOL):
            problems.append(f"dispatch {key}: lo {lo}, firm {firm}, hi {hi}")
        if (r["area"], r["month"]) != ("Sicily", "8"):
            problems.append(f"dispatch {key}: area/month {r['area']}/{r['month']}")
        if int(r["horizon_min"]) != min(HORIZON, 1440 - int(r["window_min"])):
            problems.append(f"dispatch {key}: horizon_min {r['horizon_min']}")


def check_minutes(dispatch: list[dict[str, str]], minutes: list[dict[str, str]],
                  problems: list[str]):
    at = 0
    for d in dispatch:
        window, horizon = int(d["window_min"]), int(d["horizon_min"])
        sign = 1.0 if d["direction"] == "up" else -1.0
        firm = float(d["firm_mw"])
        key = (d["area"], d["month"], d["direction"], d["start_min"], d["window_min"],
               d["rebound_cap"])
        block = minutes[at:at + window + horizon]
        at += window + horizon
        if [int(m["minute"]) for m in block] != list(range(window + horizon)):
            problems.append(f"dispatch_minutes.csv: minutes of {key} not 0..{window + horizon - 1}")
            return
        for m in block:
            mkey = tuple(m[k] for k in ("area", "month", "direction", "start_min", "window_min",
                                        "rebound_cap"))
            if mkey != key:
                problems.append(f"dispatch_minutes.csv: row {mkey} where {key} was expected")
                return
            base, disp, delta = (float(m[k]) for k in ("base_mw", "dispatched_mw", "delta_mw"))
            if abs(disp - base - delta) > 3 * TOL:
                problems.append(f"{key} minute {m['minute']}: delta {delta} != {disp} - {base}")
            # Held: s * (P - P_base) >= b* at every minute of the window.
            if int(m["minute"]) < window and sign * delta < firm - 3 * TOL:
                problems.append(f"{key} minute {m['minute']}: s*delta {sign * delta} < firm {firm}")
    if at != len(minutes):
        problems.append(f"dispatch_minutes.csv has {len(minutes)} rows, expected {at}")


def check_products(rows: list[dict[str, str]], problems: list[str]):
    got = [(r["product"], r["direction"]) for r in rows]
    want = [("block", "down"), ("fcr", "down"), ("fcr", "up")]
    if got != want:
        problems.append(f"products.csv rows {got} != {want}")
    for r in rows:
        qualified, lo = float(r["qualified_mw"]), float(r["firm_lo_mw"])
        start = int(r["binding_start_min"])
        if r["product"] == "fcr":
            if r["criterion"] != "not_resolvable" or qualified != 0.0:
                problems.append(f"fcr {r['direction']}: {r['criterion']}, {qualified} MW")
            if start not in FCR_STARTS:
                problems.append(f"fcr {r['direction']}: binding start {start}")
        else:
            if start not in (600, 1080):
                problems.append(f"block: binding start {start}")
            want_criterion = "firm_lower_bound" if lo >= 0.0 else "below_minimum"
            want_mw = lo if lo >= 0.0 else 0.0
            if r["criterion"] != want_criterion or abs(qualified - want_mw) > TOL:
                problems.append(f"block: {r['criterion']} {qualified} MW with lower bound {lo}")


def main() -> int:
    binary, data = sys.argv[1], Path(sys.argv[2]).resolve()
    problems: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        (root / "block.toml").write_text(PRODUCT)
        (root / "scenario.toml").write_text(scenario(data))
        out = root / "out"
        run = subprocess.run([binary, "run", str(root / "scenario.toml"), "--out", str(out),
                              "--no-plots"], capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            print(f"FAIL: exit {run.returncode}\n{run.stderr}")
            return 1
        try:
            dispatch = read(out / "dispatch.csv", DISPATCH_HEADER)
            minutes = read(out / "dispatch_minutes.csv", MINUTES_HEADER)
            products = read(out / "products.csv", PRODUCTS_HEADER)
        except AssertionError as e:
            print(f"FAIL: {e}")
            return 1
        check_dispatch(dispatch, problems)
        check_minutes(dispatch, minutes, problems)
        check_products(products, problems)
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print(f"ok: {len(dispatch)} dispatches, {len(minutes)} minutes, {len(products)} products")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
