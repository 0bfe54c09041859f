"""The battery of a run from Python (docs/battery.md): the DataFrame, the Dataset, and the
flat-bid prediction of the engine against hand-solved cases."""

import math
import os

import pandas as pd
import pytest

import ewhflex
import ewhflex.plot
from battery_fixture import constant_hours, write_run_folder

ALPHA = 0.05  # 1/h


@pytest.fixture()
def folder(tmp_path):
    # Hour 18 of Sicily in February has a smaller up power limit: a window over it is bound by it.
    feb = constant_hours(40.0, 30.0, 20.0, 12.0, 8.0)
    feb[18] = (40.0, 5.0, 20.0, 12.0, 8.0)
    return write_run_folder(tmp_path / "run", {
        ("Sicily", 2): (ALPHA, feb),
        ("Sicily", 8): (0.0, constant_hours(10.0, 6.0, 4.0, 3.0, 2.0)),
        ("NA", 2): (ALPHA, constant_hours(1.0, 1.0, 1.0, 1.0, 1.0)),
    })


def hand_bid(u, e, alpha, window_min):
    """Constant limits: the power limit, or the energy limit at the window's end."""
    hours = window_min / 60
    stored = (1 - math.exp(-alpha * hours)) / alpha if alpha > 0 else hours
    return min(u, e / stored)


def test_battery_dataframe_from_a_folder(folder):
    r = ewhflex.Result.read(folder)
    b = r.battery
    assert len(b) == 3 * 24
    assert b["area"].tolist()[-24:] == ["NA"] * 24  # a name, never missing
    assert b.loc[(b.area == "Sicily") & (b.month == 2) & (b.hour == 18), "u_up_mw"].item() == 5.0


def test_battery_dataset_dims_and_units(folder):
    ds = ewhflex.Result.read(folder).to_xarray("battery")
    assert ds.u_up_mw.dims == ("area", "month", "hour")
    assert ds.alpha_per_h.dims == ("area", "month")
    assert ds.u_up_mw.attrs["units"] == "MW" and ds.e_down_mwh.attrs["units"] == "MWh"
    assert ds.alpha_per_h.attrs["units"] == "1/h" and ds.hour.attrs["units"] == "h"
    assert ds.alpha_per_h.sel(area="Sicily", month=2).item() == ALPHA
    assert math.isnan(ds.u_up_mw.sel(area="NA", month=8, hour=0).item())  # not in the table
    assert "battery" in ewhflex.Result.read(folder).groups


@pytest.mark.parametrize("window", [15, 60, 240])
def test_flat_bid_of_constant_hours_is_hand_solved(folder, window):
    r = ewhflex.Result.read(folder)
    for direction, u, e in (("up", 6.0, 3.0), ("down", 4.0, 2.0)):
        got = ewhflex.battery_flat_bid(r, "Sicily", 8, direction, 600, window)
        assert got == pytest.approx(hand_bid(u, e, 0.0, window), rel=1e-12)
    for direction in ("up", "down"):
        got = ewhflex.battery_flat_bid(r.battery, "NA", 2, direction, 60, window)
        assert got == pytest.approx(hand_bid(1.0, 1.0, ALPHA, window), rel=1e-12)


def test_flat_bid_takes_each_direction_and_hour(folder):
    r = ewhflex.Result.read(folder)
    # 17:00 for 30 min stays before hour 18; for 90 min it meets hour 18's 5 MW up.
    assert ewhflex.battery_flat_bid(r, "Sicily", 2, "up", 17 * 60, 30) == pytest.approx(
        hand_bid(30.0, 12.0, ALPHA, 30), rel=1e-12)
    assert ewhflex.battery_flat_bid(r, "Sicily", 2, "up", 17 * 60, 90) == 5.0
    assert ewhflex.battery_flat_bid(r, "Sicily", 2, "down", 17 * 60, 90) == pytest.approx(
        hand_bid(20.0, 8.0, ALPHA, 90), rel=1e-12)
    # Past midnight the day repeats: 23:30 for an hour reads hours 23 and 0.
    assert ewhflex.battery_flat_bid(r, "Sicily", 2, "up", 23 * 60 + 30, 60) == pytest.approx(
        hand_bid(30.0, 12.0, ALPHA, 60), rel=1e-12)


@pytest.mark.parametrize("argument, kwargs, expected", [
    ("area=", {"area": 3}, "not an area name"),
    ("area=", {"area": "Mars"}, "not an area of the battery"),
    ("month=", {"month": 13}, "out of range"),
    ("month=", {"month": 8.0}, "not a whole number"),
    ("month=", {"area": "NA", "month": 8}, "has no month 8"),
    ("direction=", {"direction": "sideways"}, "expected \"up\" or \"down\""),
    ("start_min=", {"start_min": 1440}, "expected 0 to 1439"),
    ("window_min=", {"window_min": 0}, "expected 1 to 1440"),
    ("window_min=", {"window_min": True}, "not a whole number"),
])
def test_bad_arguments_name_the_argument(folder, argument, kwargs, expected):
    args = {"area": "Sicily", "month": 2, "direction": "up", "start_min": 0, "window_min": 60}
    args.update(kwargs)
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.battery_flat_bid(ewhflex.Result.read(folder), **args)
    assert e.value.file == argument and expected in e.value.message, e.value


def test_bad_battery_is_refused(folder):
    b = ewhflex.Result.read(folder).battery
    for battery, expected in ((42, "is not a battery"),
                              (b.drop(columns="e_up_refined_mwh"), "e_up_refined_mwh"),
                              (b[b.hour != 5], "no rows for hours 5"),
                              (pd.concat([b, b.iloc[:1]]), "appears twice"),
                              (b.assign(u_up_refined_mw=-b.u_up_refined_mw), "not below 0")):
        with pytest.raises(ewhflex.InputError) as e:
            ewhflex.battery_flat_bid(battery, "Sicily", 2, "up", 0, 60)
        assert e.value.file == "battery=" and expected in e.value.message, e.value


@pytest.fixture(scope="module")
def dispatch_run(tmp_path_factory):
    """A tiny run with dispatches: battery.csv, and battery_mw in dispatch.csv."""
    from test_dispatch import SCENARIO
    path = tmp_path_factory.mktemp("battery") / "dispatch.toml"
    path.write_text(SCENARIO)
    return ewhflex.run(path)


def test_the_prediction_from_python_is_the_runs_battery_mw(dispatch_run):
    """battery_flat_bid on battery.csv (6 decimals) gives dispatch.csv's battery_mw and
    battery_refined_mw (the engine's, from the unrounded batteries) to the rounding of the
    table; the refined battery is the default."""
    d = dispatch_run.dispatch
    assert len(d) > 10 and (d.battery_mw > 0).any()
    assert (d.battery_refined_mw < d.battery_mw - 1e-3).any()  # the two differ
    for row in d.itertuples():
        args = (dispatch_run, row.area, row.month, row.direction, row.start_min, row.window_min)
        assert ewhflex.battery_flat_bid(*args, model="spec") == pytest.approx(
            row.battery_mw, rel=1e-5, abs=2e-6), row
        assert ewhflex.battery_flat_bid(*args) == pytest.approx(
            row.battery_refined_mw, rel=1e-5, abs=2e-6), row


def test_the_model_chooses_the_refined_or_the_spec_columns(tmp_path):
    folder = write_run_folder(tmp_path / "run", {
        ("Sicily", 8): (0.0, constant_hours(10.0, 6.0, 4.0, 3.0, 2.0))}, refined_share=0.5)
    r = ewhflex.Result.read(folder)
    assert ewhflex.battery_flat_bid(r, "Sicily", 8, "up", 0, 60, model="spec") == 3.0
    assert ewhflex.battery_flat_bid(r, "Sicily", 8, "up", 0, 60) == 1.5
    assert ewhflex.battery_flat_bid(r, "Sicily", 8, "down", 0, 15, model="refined") == 2.0
    ds = r.to_xarray("battery")
    assert ds.u_up_refined_mw.dims == ("area", "month", "hour")
    assert ds.u_up_refined_mw.attrs["units"] == "MW"
    assert ds.e_down_refined_hi_mwh.attrs["units"] == "MWh"
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.battery_flat_bid(r, "Sicily", 8, "up", 0, 60, model="vbat")
    assert e.value.file == "model=" and "\"refined\" or \"spec\"" in e.value.message
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.battery_flat_bid(r.battery.drop(columns="e_up_refined_mwh"), "Sicily", 8, "up",
                                 0, 60)
    assert "e_up_refined_mwh" in e.value.message


def test_a_real_runs_battery_as_dataframe_and_dataset(small_result):
    b = small_result.battery
    assert len(b) == 2 * 2 * 24 and set(b.area) == {"Sicily", "Italy"}
    assert (b[["u_up_mw", "u_down_mw", "e_up_mwh", "e_down_mwh"]] >= 0).all().all()
    ds = small_result.to_xarray("battery")
    assert ds.u_down_mw.dims == ("area", "month", "hour") and ds.alpha_per_h.dims == (
        "area", "month")
    row = b.iloc[30]
    assert ds.e_up_mwh.sel(area=row.area, month=row.month, hour=row.hour).item() == row.e_up_mwh


def test_the_battery_figures_are_drawn(dispatch_run, tmp_path):
    files = ewhflex.plot.draw(dispatch_run, tmp_path, formats=["png"], only=["profiles"])
    names = {os.path.basename(f) for f in files}
    drawn = {"battery_envelope_Sicily.png", "battery_check_Sicily.png"}
    assert drawn <= names
    for name in drawn:
        assert os.path.getsize(tmp_path / name) > 10000, name
    index = (tmp_path / "index.md").read_text()
    assert "energy band −e_down .. e_up" in index and "battery_check_Sicily" in index


def test_without_dispatches_only_the_envelope_is_drawn(small_result, tmp_path):
    drawn = {os.path.basename(f) for f in ewhflex.plot.draw(
        small_result, tmp_path, formats=["png"], only=["profiles"])}
    assert {"battery_envelope_Sicily.png", "battery_envelope_Italy.png"} <= drawn
    assert not any(n.startswith("battery_check") for n in drawn)


def run_docs_example(cwd):
    """docs/battery.md's example as written, in `cwd` (which holds the run folder "run")."""
    import re
    import subprocess
    import sys
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    text = open(os.path.join(repo, "docs", "battery.md"), encoding="utf-8").read()
    example = re.search(r"<!-- battery example -->\n```python\n(.*?)```", text, re.S).group(1)
    done = subprocess.run([sys.executable, "-c", example], cwd=cwd, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    revenue = float(lines[0].split(":")[1].split()[0])
    moves = [float(ln.split()[1]) for ln in lines if " MW  state " in ln]
    assert len(moves) == 24
    return revenue, moves, float(lines[-1].split()[0])


def test_the_linear_program_of_docs_battery_md_on_a_hand_made_battery(tmp_path):
    # An evening with less room to go up: limits that vary over the day.
    hours = [(30.0, 25.0 - 10 * (17 <= h <= 21), 12.0, 40.0, 20.0 + h / 2) for h in range(24)]
    write_run_folder(tmp_path / "run", {("Sicily", 8): (ALPHA, hours)})
    revenue, moves, bid = run_docs_example(tmp_path)
    assert revenue > 0  # shifting consumption from dear to cheap hours earns
    assert min(moves) < 0 < max(moves)
    assert all(-12.0 - 1e-6 <= m <= hours[h][1] + 1e-6 for h, m in enumerate(moves))
    # 12 MW down, the power limit (the energy limits of hours 18-20, 29..30 MWh, would hold
    # over 15 MW for the 2 hours).
    assert bid == 12.0


def test_the_linear_program_of_docs_battery_md_on_a_run(cli_dir, tmp_path):
    os.symlink(cli_dir, tmp_path / "run")
    revenue, moves, bid = run_docs_example(tmp_path)
    r = ewhflex.Result.read(cli_dir)
    day = r.battery[(r.battery.area == "Sicily") & (r.battery.month == 8)].sort_values("hour")
    assert revenue > 0
    for m, up, down in zip(moves, day.u_up_refined_mw, day.u_down_refined_mw):
        assert -down - 0.01 <= m <= up + 0.01  # printed to 2 decimals
    assert bid == pytest.approx(ewhflex.battery_flat_bid(r, "Sicily", 8, "down", 1080, 120))


def test_the_envelope_draws_each_limit_on_its_side_of_the_base():
    """The envelope's lines hold p_base + u_up, p_base - u_down, e_up and -e_down hour by hour
    (each hour's value held to its end), of both batteries, read off the figure handed to the
    saver."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ewhflex.plot import battery as plot_battery

    hours = range(24)
    month = {"p_base_mw": [10.0 + h for h in hours], "u_up_mw": [2.0 + 0.5 * h for h in hours],
             "u_down_mw": [3.0 + 0.25 * h for h in hours], "e_up_mwh": [5.0 + h for h in hours],
             "e_down_mwh": [7.0 + 2 * h for h in hours]}
    # The refined battery's limits: smaller, and each its own, so a swapped line shows.
    month.update({"u_up_refined_mw": [1.0 + 0.5 * h for h in hours],
                  "u_down_refined_mw": [2.0 + 0.125 * h for h in hours],
                  "e_up_refined_mwh": [4.0 + h for h in hours],
                  "e_down_refined_mwh": [6.0 + h for h in hours]})

    class Saver:
        figures = []

        def save(self, fig, name, area, caption):
            self.figures.append((fig, name))

    saver = Saver()
    plot_battery.plot_envelope(plt, saver, "Sicily", "Sicily", {8: month})
    (fig, name), = saver.figures
    assert name == "battery_envelope_Sicily"
    power, energy = fig.axes[:2]

    def line(ax, label):
        (found,) = [ln for ln in ax.get_lines() if ln.get_label() == label]
        return list(found.get_ydata())

    def held(values):
        return values + [values[-1]]

    p, u_up, u_down = month["p_base_mw"], month["u_up_mw"], month["u_down_mw"]
    assert line(power, "up power limit") == held([a + b for a, b in zip(p, u_up)])
    assert line(power, "down power limit") == held([a - b for a, b in zip(p, u_down)])
    assert line(power, "base p_base") == held(p)
    assert line(energy, "e_up (can take)") == held(month["e_up_mwh"])
    assert line(energy, "−e_down (can give)") == held([-e for e in month["e_down_mwh"]])
    ru_up, ru_down = month["u_up_refined_mw"], month["u_down_refined_mw"]
    assert line(power, "refined up (held for an hour)") == held([a + b for a, b in zip(p, ru_up)])
    assert line(power, "refined down (held for an hour)") == held(
        [a - b for a, b in zip(p, ru_down)])
    assert line(energy, "refined e_up (in 4 h)") == held(month["e_up_refined_mwh"])
    assert line(energy, "refined −e_down (in 4 h)") == held(
        [-e for e in month["e_down_refined_mwh"]])
    plt.close(fig)
