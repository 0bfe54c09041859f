"""to_xarray and netCDF, figures, sweeps."""

import os
import subprocess
import sys

import numpy as np
import xarray as xr

import ewhflex
import ewhflex.plot

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_to_xarray_has_named_dimensions_and_units(small_result):
    ds = small_result.to_xarray()
    assert ds.flex_mw.dims == ("area", "month", "direction", "window", "start")
    assert ds.base_mw.dims == ("area", "month", "minute")
    assert ds.flex_mw.attrs["units"] == "MW" and ds.window.attrs["units"] == "min"
    assert list(ds.area.values) == ["Sicily", "Italy"]
    f = small_result.flexibility
    row = f.iloc[123]
    value = ds.flex_mw.sel(area=row.area, month=row.month, direction=row.direction,
                           window=row.window_min, start=row.start_min).item()
    assert value == row.flex_mw
    assert ds.attrs["heaters"] == 3000


def test_netcdf_round_trip(small_result, tmp_path):
    path = tmp_path / "run.nc"
    small_result.to_netcdf(path)
    with xr.open_dataset(path) as back:
        xr.testing.assert_identical(back.load(), small_result.to_xarray())


def test_figures_of_a_result_and_of_a_folder(small_result, cli_dir, tmp_path):
    files = ewhflex.plot.draw(small_result, tmp_path / "figs", formats=["png"])
    names = sorted(os.path.basename(f) for f in files)
    assert names == sorted(f"{kind}_{area}.png" for area in ("Sicily", "Italy")
                           for kind in ("flex_up", "flex_down", "profiles", "setpoints",
                                        "battery_envelope"))
    assert all(os.path.getsize(f) > 10000 for f in files)
    assert (tmp_path / "figs" / "index.md").exists()
    # the CLI's entry point on a folder, one worker: the same figure files
    done = subprocess.run([sys.executable, os.path.join(REPO, "tools", "plot.py"), str(cli_dir),
                           "--out", str(tmp_path / "cli"), "--formats", "png", "--workers", "1"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert sorted(os.listdir(tmp_path / "cli")) == sorted(names + ["index.md"])


def test_plot_errors_are_input_errors(tmp_path):
    import pytest
    (tmp_path / "flexibility.csv").write_text("area,month\nSicily,2\n")
    with pytest.raises(ewhflex.plot.InputError):
        ewhflex.plot.draw(tmp_path, only=["flex"])


def test_sweep_returns_the_cli_tables(small_toml, tmp_path):
    from conftest import run_cli
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{small_toml}"\n[set]\n"run.months" = [2]\n'
                     '[axes]\n"room.cooled_share" = [0.3, 0.488]\n')
    done = run_cli("sweep", sweep, "--out", tmp_path / "cli", "-q", "--no-plots")
    assert done.returncode == 0, done.stderr
    result = ewhflex.sweep(sweep)
    assert result.axes == ["room.cooled_share"]
    for name in ("cases", "profiles", "flexibility", "subaggregates", "energy"):
        assert result.files[f"{name}.csv"] == (tmp_path / "cli" / f"{name}.csv").read_text()
    ds = result.to_xarray()
    assert ds.flex_mw.dims[0] == "case"
    assert np.array_equal(ds["room.cooled_share"].values, [0.3, 0.488])


def test_draw_and_the_command_line_have_the_same_defaults():
    # draw() spells its defaults out and the command line takes DrawOptions': one drawing with
    # two doors, so the two must agree, and the bands are the ±1.96 SE (about 95 %) that
    # --help promises.
    import inspect
    from ewhflex.plot.cli import parse_args
    _, options, _ = parse_args(["RUN"])
    draw = inspect.signature(ewhflex.plot.draw).parameters
    for name in ("dpi", "base_setpoint", "se_multiplier", "per_case"):
        assert getattr(options, name) == draw[name].default, name
    assert options.formats == list(draw["formats"].default)
    assert options.se_multiplier == 1.96
