"""A run with [dispatch] through the Python door: dispatch.csv, dispatch_minutes.csv and
products.csv as DataFrames equal to the CSV text, the "dispatch" and "products" Datasets and
their netCDF groups (integers kept), units of every column, the dispatch figures, and a sweep
of dispatch runs (docs/model.md §20-§21)."""

import csv
import io
import math
import os

import numpy as np
import pytest
import xarray as xr

import ewhflex
import ewhflex.plot

# One area, one month, a few heaters: one run shared by the module.
SCENARIO = """\
[run]
heaters = 256
t0min_profiles = 2000
months = [8]
areas = ["Sicily"]
replicas = 3
[dispatch]
directions = ["up", "down"]
start_min = [1080]
windows_min = [30, 60]
horizon_min = 60
products = ["uvam_evening", "fcr"]
"""
TABLES = ("dispatch", "dispatch_minutes", "products")
INTEGERS = {"dispatch": ("month", "start_min", "window_min", "recovery_min", "horizon_min",
                         "measured_day", "candidate_passes"),
            "dispatch_minutes": ("month", "start_min", "window_min", "minute"),
            "products": ("month",)}
LABELS = ("area", "direction", "product", "criterion")
# Every value column with its unit (None: a name); the key columns are the leading others.
UNITS = {
    "dispatch": dict(firm_mw="MW", firm_lo_mw="MW", firm_hi_mw="MW", open_loop_mw="MW",
                     potential_mw="MW", rebound_peak_mw="MW", rebound_energy_mwh="MWh",
                     recovery_min="min", net_energy_mwh="MWh", stored_mwh_at_horizon="MWh",
                     cold_share_base="1", cold_share_dispatch="1", horizon_min="min",
                     firm_replica_mean_mw="MW", measured_day="d", candidate_passes="1",
                     battery_mw="MW", battery_refined_mw="MW"),
    "dispatch_minutes": dict(base_mw="MW", dispatched_mw="MW", delta_mw="MW",
                             delta_se_mw="MW"),
    "products": dict(qualified_mw="MW", firm_lo_mw="MW", binding_start_min="min",
                     criterion=None, rebound_peak_mw="MW"),
    "battery_check": dict(dispatches="1", ratios="1", mean_ratio="1", min_ratio="1",
                          max_ratio="1", over_promise_share="1", refined_mean_ratio="1",
                          refined_min_ratio="1", refined_max_ratio="1",
                          refined_over_promise_share="1"),
}
GROUP = {"dispatch": "dispatch", "dispatch_minutes": "dispatch", "products": "products",
         "battery_check": "battery"}


@pytest.fixture(scope="module")
def dispatch_toml(tmp_path_factory):
    path = tmp_path_factory.mktemp("dispatch") / "dispatch.toml"
    path.write_text(SCENARIO)
    return path


@pytest.fixture(scope="module")
def dispatch_result(dispatch_toml):
    return ewhflex.run(dispatch_toml)


def csv_rows(result, table):
    return list(csv.DictReader(io.StringIO(result.files[f"{table}.csv"])))


def cell_equals(value, text):
    """A DataFrame cell is the value the CSV text denotes: names as written, numbers as the
    double of their decimal text, an empty rebound_cap (free release) or nan as NaN."""
    if isinstance(value, str):
        return value == text
    if text in ("", "nan", "-nan"):
        return math.isnan(value)
    return value == float(text)


@pytest.mark.parametrize("table", TABLES)
def test_the_frames_are_the_csv_values(dispatch_result, table):
    df = dispatch_result.table(table)
    rows = csv_rows(dispatch_result, table)
    assert list(df.columns) == list(rows[0])
    assert len(df) == len(rows) > 0
    for column in df.columns:
        assert all(cell_equals(v, r[column]) for v, r in zip(df[column], rows)), column
    for column in INTEGERS[table]:
        assert df[column].dtype == np.int64, column
    for column in set(LABELS) & set(df.columns):
        assert all(isinstance(v, str) for v in df[column]), column
    assert getattr(dispatch_result, table).equals(df)


def test_free_release_is_nan_and_the_products_name_their_criterion(dispatch_result):
    d = dispatch_result.dispatch
    assert d.rebound_cap.dtype == np.float64
    assert d.rebound_cap.isna().all()  # neither the scenario nor the presets cap the rebound
    assert set(d.direction) == {"up", "down"}
    p = dispatch_result.products
    assert set(p["product"]) == {"uvam_evening", "fcr"}
    assert set(p.criterion) <= {"firm_lower_bound", "below_minimum", "not_resolvable",
                                "no_interval"}
    assert (p[p["product"] == "fcr"].criterion == "not_resolvable").all()  # 30 s in 1-min steps


def test_every_dispatch_column_has_its_unit(dispatch_result):
    r = dispatch_result
    assert r.groups == ["run", "battery", "dispatch", "products"]
    datasets = {g: r.to_xarray(g) for g in ("dispatch", "products", "battery")}
    for table, units in UNITS.items():
        df = r.table(table)
        keys = [c for c in df.columns if c not in units]
        assert keys == list(df.columns[:len(keys)]), table  # every value column is listed
        ds = datasets[GROUP[table]]
        for column, unit in units.items():
            assert ds[column].attrs.get("units") == unit, (table, column)
    ds = datasets["dispatch"]
    assert ds.rebound_cap.attrs["units"] == "1" and ds.start.attrs["units"] == "min"
    assert ds.minute.attrs["long_name"] == "minute since the dispatch's start"


def test_the_dispatch_dataset_is_the_table(dispatch_result):
    ds = dispatch_result.to_xarray("dispatch")
    assert ds.attrs["group"] == "dispatch"
    assert ds.firm_mw.dims == ("area", "month", "direction", "start", "window", "rebound_cap")
    assert ds.delta_mw.dims == ds.firm_mw.dims + ("minute",)
    # the products' starts and windows are not on the [dispatch] grid: absent combinations
    # are NaN, so the integer columns are float variables here (see grid_only below)
    assert np.isnan(ds.recovery_min).any() and ds.recovery_min.dtype == np.float64
    for _, row in dispatch_result.dispatch.iterrows():
        at = ds.sel(area=row.area, month=row.month, direction=row.direction,
                    start=row.start_min, window=row.window_min).isel(rebound_cap=0)
        assert at.firm_mw.item() == row.firm_mw and at.measured_day.item() == row.measured_day
    m = dispatch_result.dispatch_minutes.iloc[-1]
    at = ds.sel(area=m.area, month=m.month, direction=m.direction, start=m.start_min,
                window=m.window_min, minute=m.minute).isel(rebound_cap=0)
    assert at.dispatched_mw.item() == m.dispatched_mw
    products = dispatch_result.to_xarray("products")
    assert products.qualified_mw.dims == ("area", "month", "product", "direction")
    assert products.criterion.dtype == object


def grid_only(result):
    """The run's dispatch tables without the products' dispatches: every combination of the
    [dispatch] grid (directions x start x windows 30, 60) is there."""
    files = {}
    for table in ("dispatch", "dispatch_minutes"):
        lines = result.files[f"{table}.csv"].splitlines(keepends=True)
        files[f"{table}.csv"] = lines[0] + "".join(
            l for l in lines[1:] if l.split(",")[4] in ("30", "60"))
    return ewhflex.Result(files)


@pytest.mark.parametrize("subset", ["whole run", "grid only"])
def test_netcdf_has_the_dispatch_groups(dispatch_result, tmp_path, subset):
    result = dispatch_result if subset == "whole run" else grid_only(dispatch_result)
    path = tmp_path / "dispatch.nc"
    result.to_netcdf(path)
    for group in result.groups:
        with xr.open_dataset(path, group=None if group == "run" else group) as back:
            back = back.load()
        xr.testing.assert_identical(back, result.to_xarray(group))
    if subset == "grid only":
        with xr.open_dataset(path, group="dispatch") as back:
            for name in INTEGERS["dispatch"][3:]:  # integers where nothing is missing
                assert back[name].dtype == np.int64, name
            row = result.dispatch.iloc[-1]
            at = back.sel(direction=row.direction, start=row.start_min,
                          window=row.window_min).isel(area=0, month=0, rebound_cap=0)
            assert at.candidate_passes.item() == row.candidate_passes


def test_the_dispatch_figures_are_drawn(dispatch_result, tmp_path):
    files = ewhflex.plot.draw(dispatch_result, tmp_path, formats=["png"], only=["profiles"])
    names = {os.path.basename(f) for f in files}
    drawn = {f"{kind}_Sicily.png" for kind in ("dispatch_firm", "dispatch_response", "products")}
    assert drawn <= names
    for name in drawn:
        assert os.path.getsize(tmp_path / name) > 10000, name
    index = (tmp_path / "index.md").read_text()
    assert all(name in index for name in drawn)
    assert "largest bid held by the priority controller, with its 95 % interval" in index


def test_the_response_figure_draws_the_dispatches_at_the_binding_starts(dispatch_result,
                                                                         tmp_path):
    from ewhflex.plot import dispatch as figures
    dispatch_result.write(tmp_path, figures=False)
    dispatches = figures.load(tmp_path)["Sicily"]
    assert len(dispatches) > figures.FEW_DISPATCHES  # the grid's and the products'
    picked = figures.chosen(dispatches, figures.load_products(tmp_path)["Sicily"])
    p = dispatch_result.products
    assert sorted((d["direction"], d["start_min"]) for d in picked) == sorted(
        zip(p.direction, p.binding_start_min))
    assert {d["window_min"] for d in picked} == {240}  # both presets' window


def test_a_dispatch_sweep_has_the_combined_tables(dispatch_toml, tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{dispatch_toml}"\n[set]\n"dispatch.windows_min" = [30]\n'
                     '"dispatch.products" = ["uvam_evening"]\n'
                     '[axes]\n"dispatch.horizon_min" = [30, 60]\n')
    s = ewhflex.sweep(sweep, out=tmp_path / "out")
    assert s.groups == ["run", "battery", "dispatch", "products"]
    for table in TABLES:
        df = s.table(table)
        assert list(df.columns[:2]) == ["case", "dispatch.horizon_min"]
        assert sorted(set(df.case)) == [0, 1]
        for case in (0, 1):  # the combined table is each case's table with case and axis
            alone = ewhflex.Result.read(tmp_path / "out" / "cases" / f"{case:04d}").table(table)
            rows = df[df.case == case].drop(columns=["case", "dispatch.horizon_min"])
            assert rows.reset_index(drop=True).equals(alone), (table, case)
    d = s.dispatch
    assert (d["horizon_min"] == d["dispatch.horizon_min"]).all()
    assert d.rebound_cap.isna().all()
    ds = s.to_xarray("dispatch")
    assert ds.firm_mw.dims[0] == "case"
    assert ds["dispatch.horizon_min"].values.tolist() == [30, 60]
    last = s.dispatch_minutes.groupby("case").minute.max()
    assert ds.minute.size == last[1] + 1 and last[1] - last[0] == 30
    # the shorter horizon has no minutes past its own last one: missing, not zero
    assert np.isnan(ds.delta_mw.sel(case=0).isel(minute=-1)).all()
    products = s.to_xarray("products")
    assert products.qualified_mw.dims[:2] == ("case", "area")
    path = tmp_path / "sweep.nc"
    s.to_netcdf(path)
    with xr.open_dataset(path, group="dispatch") as back:
        xr.testing.assert_identical(back.load(), ds)
