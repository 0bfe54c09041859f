"""The Python door is as strict as the command line: the same output guard and run writer
(Result.write), the manifest checked on reading (Result.read, SweepResult.read), every
argument checked by the CLI's validators with an InputError naming it, and results, units
and Datasets of runs and sweeps with [activation]."""

import json
import os
import shutil
import warnings

import numpy as np
import pytest
import xarray as xr

import ewhflex
from conftest import run_cli

ACTIVATION = os.path.join(ewhflex.data_dir(), "scenarios", "activation.toml")
TABLES = ("profiles", "flexibility", "subaggregates", "energy", "battery", "events",
          "activation")


def tiny(scenario=None):
    """A run of a few seconds: 256 heaters, one area, one month, short windows and horizon."""
    s = ewhflex.Scenario.load(scenario or ACTIVATION)
    for key, value in (("run.heaters", 256), ("run.t0min_profiles", 100),
                       ("run.months", [2]), ("run.areas", ["Sicily"]),
                       ("run.warmup_days", 1), ("flexibility.windows_min", [15, 60]),
                       ("flexibility.start_step_min", 240)):
        s.set(key, value)
    if scenario is None:
        for key, value in (("activation.start_step_min", 720), ("activation.windows_min", [60]),
                           ("activation.horizon_min", 60)):
            s.set(key, value)
    return s


@pytest.fixture(scope="module")
def activation_toml(tmp_path_factory):
    path = tmp_path_factory.mktemp("activation") / "tiny.toml"
    path.write_text(tiny().to_toml())
    return path


@pytest.fixture(scope="module")
def activation_result(activation_toml):
    return ewhflex.run(activation_toml)


@pytest.fixture(scope="module")
def activation_cli(activation_toml, tmp_path_factory):
    out = tmp_path_factory.mktemp("activation_cli")
    done = run_cli("run", activation_toml, "--out", out, "-q", "--no-plots")
    assert done.returncode == 0, done.stderr
    return out


def cli_error(*args):
    done = run_cli(*args, "-q", "--no-plots")
    assert done.returncode == 2, done.stderr
    prefix = "ewhflex: error: "
    assert done.stderr.startswith(prefix), done.stderr
    return done.stderr[len(prefix):].strip()


# --- 1. One writer of a run: Result.write refuses what the CLI refuses ----------------------

def scenario_reading_from(folder, tmp_path):
    """A tiny scenario whose hot-water table is folder/profiles.csv (a copy of the shipped one)."""
    shares = tiny().to_dict()["data"]["hot_water_share"]
    os.makedirs(folder, exist_ok=True)
    shutil.copy(shares, folder / "profiles.csv")
    path = tmp_path / "reads_profiles.toml"
    path.write_text(tiny().set("data.hot_water_share", str(folder / "profiles.csv")).to_toml())
    return path


def test_write_refuses_to_overwrite_an_input_with_the_cli_message(tmp_path):
    out = tmp_path / "out"
    toml = scenario_reading_from(out, tmp_path)
    before = (out / "profiles.csv").read_bytes()
    cli_message = cli_error("run", toml, "--out", out)
    result = ewhflex.run(toml)
    with pytest.raises(ewhflex.InputError) as e:
        result.write(out, figures=False)
    assert str(e.value) == cli_message
    assert e.value.file == str(out / "profiles.csv")
    assert (out / "profiles.csv").read_bytes() == before
    assert sorted(os.listdir(out)) == ["profiles.csv"]  # nothing else written, not even a lock
    # the same for a result read back from a folder: its inputs come from run.json
    result.write(tmp_path / "elsewhere", figures=False)
    again = ewhflex.Result.read(tmp_path / "elsewhere")
    with pytest.raises(ewhflex.InputError):
        again.write(out, figures=False)
    assert (out / "profiles.csv").read_bytes() == before


def test_write_lists_its_files_and_writes_the_cli_manifest(activation_result, activation_cli,
                                                          tmp_path):
    names = activation_result.write(tmp_path, figures=False)
    assert names == [f"{t}.csv" for t in TABLES[:4]] + ["run.json", "battery.csv", "events.csv",
                                                        "activation.csv", "manifest.json"]
    mine = json.loads((tmp_path / "manifest.json").read_text())
    cli = json.loads((activation_cli / "manifest.json").read_text())
    assert mine["fingerprint"] == cli["fingerprint"] != ""
    assert [f["name"] for f in mine["files"]] == [f["name"] for f in cli["files"]]
    assert sorted(os.listdir(tmp_path)) == sorted(names)


def test_the_sweep_message_names_every_file_it_wrote(activation_toml, tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{activation_toml}"\n[axes]\n"run.seed" = [1, 2]\n')
    done = run_cli("sweep", sweep, "--out", tmp_path / "out", "--no-plots")
    assert done.returncode == 0, done.stderr
    line = next(l for l in done.stdout.splitlines() if l.startswith("wrote "))
    named = line[len("wrote "):line.index(" and cases/NNNN/")].split(", ")
    on_disk = [p.name for p in (tmp_path / "out").iterdir() if p.is_file()
               and not p.name.startswith(".")]
    assert sorted(named) == sorted(on_disk)
    assert {"events.csv", "activation.csv", "cases.csv", "sweep.json"} <= set(named)


# --- 2. Reading a folder checks its manifest ------------------------------------------------

@pytest.fixture()
def written(activation_result, tmp_path):
    folder = tmp_path / "run"
    activation_result.write(folder, figures=False)
    return folder


def read_error(folder, reader=ewhflex.Result.read):
    with pytest.raises(ewhflex.InputError) as e:
        reader(folder)
    return e.value


def test_a_complete_folder_reads_as_written(written, activation_result):
    again = ewhflex.Result.read(written)
    assert again.files == activation_result.files
    assert again.tables == activation_result.tables


def test_a_folder_without_manifest_is_refused_unless_asked(written, activation_result):
    (written / "manifest.json").unlink()
    e = read_error(written)
    assert e.file == str(written / "manifest.json") and "not found" in e.message
    with pytest.warns(UserWarning, match="incomplete"):
        again = ewhflex.Result.read(written, incomplete=True)
    assert again.events.equals(activation_result.events)


def test_an_edited_table_is_refused(written):
    with open(written / "flexibility.csv", "a") as f:
        f.write("Sicily,2,up,15,0,1,1,1,1,1\n")
    e = read_error(written)
    assert e.file == str(written / "flexibility.csv") and "does not match" in e.message


def test_a_manifest_whose_sha256_differs_in_its_last_digit_is_refused(written):
    manifest = json.loads((written / "manifest.json").read_text())
    entry = manifest["files"][1]
    entry["sha256"] = entry["sha256"][:-1] + ("0" if entry["sha256"][-1] != "0" else "1")
    (written / "manifest.json").write_text(json.dumps(manifest))
    assert read_error(written).file == str(written / entry["name"])


def test_a_folder_mixing_two_runs_is_refused(written, tmp_path):
    other = tmp_path / "other"
    ewhflex.run(tiny(), seed=7).write(other, figures=False)
    shutil.copy(other / "events.csv", written / "events.csv")
    e = read_error(written)
    assert e.file == str(written / "events.csv")


def test_a_stray_table_is_refused(written):
    (written / "old.csv").write_text("area\nSicily\n")
    e = read_error(written)
    assert e.file == str(written / "old.csv") and "not listed" in e.message


def test_a_folder_read_and_written_again_keeps_its_fingerprint(written, tmp_path):
    again = tmp_path / "again"
    ewhflex.Result.read(written).write(again, figures=False)
    fingerprint = json.loads((written / "manifest.json").read_text())["fingerprint"]
    assert fingerprint
    assert json.loads((again / "manifest.json").read_text())["fingerprint"] == fingerprint


def test_a_stray_json_file_is_refused_like_a_stray_table(written):
    (written / "old_run.json").write_text("{}\n")
    e = read_error(written)
    assert e.file == str(written / "old_run.json") and "not listed" in e.message


def test_an_incomplete_read_takes_the_run_files_not_the_manifest(written, activation_result):
    with open(written / "energy.csv", "a") as f:
        f.write("\n")
    with pytest.warns(UserWarning, match="energy.csv"):
        again = ewhflex.Result.read(written, incomplete=True)
    assert set(again.files) == set(activation_result.files)
    assert "manifest.json" not in again.files


def test_a_table_the_manifest_lists_but_is_gone_is_refused(written):
    (written / "activation.csv").unlink()
    assert read_error(written).file == str(written / "activation.csv")


def test_a_manifest_naming_a_file_outside_the_folder_is_refused(written, tmp_path):
    manifest = json.loads((written / "manifest.json").read_text())
    shutil.copy(written / "energy.csv", tmp_path / "outside.csv")
    manifest["files"].append({"name": "../outside.csv",
                              "sha256": manifest["files"][3]["sha256"]})
    (written / "manifest.json").write_text(json.dumps(manifest))
    e = read_error(written)
    assert e.file == str(written / "manifest.json") and "outside the folder" in e.message


def test_a_sweep_folder_is_checked_the_same_way(activation_toml, tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{activation_toml}"\n[axes]\n"run.seed" = [1, 2]\n')
    out = tmp_path / "out"
    ewhflex.sweep(sweep, out=out)
    ewhflex.SweepResult.read(out)
    (out / "stray.csv").write_text("x\n1\n")
    assert read_error(out, ewhflex.SweepResult.read).file == str(out / "stray.csv")
    (out / "stray.csv").unlink()
    with open(out / "cases.csv", "a") as f:
        f.write("2,3\n")
    assert read_error(out, ewhflex.SweepResult.read).file == str(out / "cases.csv")


def test_the_plotter_uses_the_same_check(written):
    with open(written / "profiles.csv", "a") as f:
        f.write("\n")
    with pytest.raises(ewhflex.plot.InputError, match="profiles.csv: does not match"):
        ewhflex.plot.draw(written, written / "figs")


# --- 3. Every argument checked as the CLI checks it ------------------------------------------

SMALL = {"heaters": 64, "months": [2], "areas": ["Sicily"]}
BAD_RUN_ARGUMENTS = [
    ("threads", -1), ("threads", 0), ("threads", 1025), ("threads", 10**6), ("threads", 10**30),
    ("threads", "4"), ("threads", 2.0), ("threads", True),
    ("arch", "avx9"), ("arch", 5), ("arch", ["avx2"]),
    ("heaters", -1), ("heaters", 0), ("heaters", 10**9), ("heaters", "100"), ("heaters", 2.5),
    ("heaters", True), ("heaters", [64]),
    ("seed", -1), ("seed", 2**32), ("seed", "1"), ("seed", 1.5),
    ("months", 13), ("months", [0]), ("months", "8"), ("months", [2.5]), ("months", []),
    ("months", [2, 2]), ("months", {"m": 2}),
    ("areas", ["Atlantis"]), ("areas", [1]), ("areas", 5), ("areas", []),
    ("set", [1]), ("set", "room.cooled_share=0.4"), ("set", {1: 2}),
    ("progress", 5), ("progress", "yes"),
]


@pytest.mark.parametrize("name,value", BAD_RUN_ARGUMENTS)
def test_a_bad_run_argument_is_an_input_error_naming_it(name, value):
    arguments = dict(SMALL, **{name: value})
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(tiny(), **arguments)
    assert type(e.value) is ewhflex.InputError
    assert e.value.file == f"{name}=", str(e.value)
    assert e.value.line == 0
    assert "--" not in e.value.message and "scenario file" not in e.value.message


@pytest.mark.parametrize("name,value", [("threads", 0), ("threads", 1025), ("heaters", 0),
                                        ("heaters", 10**8 + 1), ("seed", -1), ("seed", 2**32)])
def test_whole_number_arguments_say_what_the_cli_says(name, value, activation_toml, tmp_path):
    cli = cli_error("run", activation_toml, f"--{name}", value, "--out", tmp_path / "out")
    assert cli.startswith(f"--{name}: ")
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(activation_toml, **{name: value})
    assert e.value.message == cli[len(f"--{name}: "):]
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{activation_toml}"\n[axes]\n"run.seed" = [1, 2]\n')
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.sweep(sweep, out=tmp_path / "sweep", **{name: value})
    assert e.value.message == cli[len(f"--{name}: "):]
    assert not (tmp_path / "out").exists() and not (tmp_path / "sweep").exists()


def test_an_unknown_kernel_names_arch_and_the_kernels():
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(tiny(), arch="avx9")
    assert str(e.value).startswith("arch=: unknown kernel 'avx9'; expected one of: best, ")
    assert "reference" in e.value.message


def test_a_bad_value_in_set_names_its_key():
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(tiny(), set={"room.cooled_share": "much"})
    assert e.value.file == 'set["room.cooled_share"]'


def test_an_unknown_area_is_blamed_on_areas_whatever_is_set_after_it():
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(tiny(), areas=["Atlantis"], months=[2], heaters=64, seed=3)
    assert e.value.file == "areas=" and "Atlantis" in e.value.message


@pytest.mark.parametrize("name,value", [("file", 5), ("out", 5), ("heaters", -1),
                                        ("heaters", "64"), ("seed", -1), ("seed", 2**32),
                                        ("threads", 0), ("threads", "2"), ("arch", "avx9"),
                                        ("progress", 3)])
def test_a_bad_sweep_argument_is_an_input_error_naming_it(name, value, activation_toml,
                                                          tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{activation_toml}"\n[axes]\n"run.seed" = [1, 2]\n')
    arguments = {"file": sweep, "out": tmp_path / "out", name: value}
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.sweep(arguments.pop("file"), **arguments)
    assert e.value.file == f"{name}=", str(e.value)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("call,name", [(lambda: ewhflex.Scenario.load(5), "path="),
                                       (lambda: ewhflex.Scenario.paper().set(5, 1), "set()"),
                                       (lambda: ewhflex.run(scenario=5), "scenario="),
                                       (lambda: ewhflex.run(scenario=[ACTIVATION]), "scenario="),
                                       (lambda: ewhflex.Result.read(5), "folder="),
                                       (lambda: ewhflex.SweepResult.read(None), "folder=")])
def test_other_wrong_types_are_input_errors_naming_the_argument(call, name):
    with pytest.raises(ewhflex.InputError) as e:
        call()
    assert e.value.file == name


@pytest.mark.parametrize("value", [1, 0, "yes", None])
def test_write_takes_figures_as_a_bool_only(activation_result, tmp_path, value):
    with pytest.raises(ewhflex.InputError) as e:
        activation_result.write(tmp_path / "out", figures=value)
    assert e.value.file == "figures=" and not (tmp_path / "out").exists()


def test_one_month_or_area_is_a_list_of_one(activation_result):
    for months, areas in ((2, "Sicily"), (np.int64(2), ("Sicily",)), (np.array([2]), ["Sicily"])):
        r = ewhflex.run(tiny(), months=months, areas=areas)
        assert r.run_info["scenario"]["run"]["months"] == [2]
        assert r.files["flexibility.csv"] == activation_result.files["flexibility.csv"]


def test_an_area_named_nan_stays_a_name(tmp_path):
    areas = tmp_path / "areas.csv"
    with open(tiny().to_dict()["data"]["areas"]) as f:
        text = f.read()
    areas.write_text(text.replace("\nSicily,", "\nnan,"))
    r = ewhflex.run(tiny().set("data.areas", str(areas)), areas=["nan"])
    for table in TABLES:
        column = r.table(table)["area"]
        assert column.tolist() == ["nan"] * len(column), table
    assert r.to_xarray().area.values.tolist() == ["nan"]
    assert r.to_xarray("events").area.values.tolist() == ["nan"]


# --- 4. Datasets of runs and sweeps with [activation] ----------------------------------------

def test_an_activation_run_has_a_dataset_per_group(activation_result):
    r = activation_result
    assert r.groups == ["run", "battery", "events"]
    run = r.to_xarray()
    assert run.base_mw.dims == ("area", "month", "minute") and run.sizes["minute"] == 1440
    events = r.to_xarray("events")
    assert events.base_mw.dims == ("area", "month", "direction", "start", "window", "minute")
    assert events.potential_mw.dims == ("area", "month", "direction", "start", "window")
    assert events.recovery_min.dtype.kind == "i"  # an integer column is a variable, as written
    assert events.minute.attrs["long_name"] == "minute since the event's start"
    a = r.activation
    row = a.iloc[len(a) // 2]
    assert events.base_mw.sel(area=row.area, month=row.month, direction=row.direction,
                              start=row.start_min, window=row.window_min,
                              minute=row.minute).item() == row.base_mw
    e = r.events.iloc[-1]
    assert events.recovery_min.sel(area=e.area, month=e.month, direction=e.direction,
                                   start=e.start_min, window=e.window_min).item() == e.recovery_min
    with pytest.raises(KeyError):
        r.to_xarray("dispatch")


def test_an_activation_run_round_trips_through_netcdf(activation_result, tmp_path):
    path = tmp_path / "run.nc"
    activation_result.to_netcdf(path)
    for group in activation_result.groups:
        with xr.open_dataset(path, group=None if group == "run" else group) as back:
            xr.testing.assert_identical(back.load(), activation_result.to_xarray(group))


def test_an_event_sweep_has_a_dataset_per_group(activation_toml, tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'scenario = "{activation_toml}"\n[axes]\n"run.seed" = [1, 2]\n')
    s = ewhflex.sweep(sweep)
    assert s.groups == ["run", "battery", "events"]
    events = s.to_xarray("events")
    assert events.delta_mw.dims[0] == "case" and events.recovery_min.dims[0] == "case"
    assert events["run.seed"].values.tolist() == [1, 2]
    path = tmp_path / "sweep.nc"
    s.to_netcdf(path)
    with xr.open_dataset(path, group="events") as back:
        xr.testing.assert_identical(back.load(), events)
    with xr.open_dataset(path) as back:
        xr.testing.assert_identical(back.load(), s.to_xarray())


# --- 5. Units of every column, results equal to the CLI's -----------------------------------

# Every column of every table with its unit, as README "Outputs" and docs/model.md define it
# (none: a key or a label). Duties and shares are fractions.
UNITS = {
    "profiles": dict(base_mw="MW", max_mw="MW", min_mw="MW", base_se_mw="MW", max_se_mw="MW",
                     min_se_mw="MW"),
    "flexibility": dict(flex_mw="MW", raw_min_mw="MW", flex_lo_mw="MW", flex_hi_mw="MW",
                        energy_mwh="MWh", flex_corrected_mw="MW"),
    "subaggregates": dict(nominal_mw="MW", t0min_c="degC", tsp_min_unclamped_c="degC",
                          tsp_min_c="degC", duty_base="1", duty_max="1", duty_min="1",
                          cold_share_base="1", cold_share_max="1", cold_share_min="1"),
    "energy": dict(daily_energy_mwh="MWh", cold_episode_share="1"),
    "battery": dict(p_base_mw="MW", u_up_mw="MW", u_down_mw="MW", e_up_mwh="MWh",
                    e_down_mwh="MWh", alpha_per_h="1/h", p_base_lo_mw="MW", p_base_hi_mw="MW",
                    u_up_lo_mw="MW", u_up_hi_mw="MW", u_down_lo_mw="MW", u_down_hi_mw="MW",
                    e_up_lo_mwh="MWh", e_up_hi_mwh="MWh", e_down_lo_mwh="MWh",
                    e_down_hi_mwh="MWh", u_up_refined_mw="MW", u_down_refined_mw="MW",
                    e_up_refined_mwh="MWh", e_down_refined_mwh="MWh",
                    u_up_refined_lo_mw="MW", u_up_refined_hi_mw="MW",
                    u_down_refined_lo_mw="MW", u_down_refined_hi_mw="MW",
                    e_up_refined_lo_mwh="MWh", e_up_refined_hi_mwh="MWh",
                    e_down_refined_lo_mwh="MWh", e_down_refined_hi_mwh="MWh"),
    "events": dict(potential_mw="MW", delivered_mw="MW", delivered_lo_mw="MW",
                   delivered_hi_mw="MW", delivered_mean_mw="MW", window_energy_mwh="MWh",
                   rebound_peak_mw="MW", rebound_energy_mwh="MWh", recovery_min="min",
                   net_energy_mwh="MWh", cold_share_base="1", cold_share_event="1",
                   delivered_corrected_mw="MW"),
    "activation": dict(base_mw="MW", event_mw="MW", delta_mw="MW", delta_se_mw="MW"),
}
GROUP_OF = {"events": "events", "activation": "events", "battery": "battery"}
COORDINATE_UNITS = {"minute": "min", "window": "min", "start": "min", "hour": "h"}


def test_every_column_has_its_unit(activation_result):
    r = activation_result
    datasets = {g: r.to_xarray(g) for g in r.groups}
    for table, units in UNITS.items():
        df = r.table(table)
        keys = [c for c in df.columns if c not in units]
        assert keys == list(df.columns[:len(keys)]), table  # every value column is listed
        ds = datasets[GROUP_OF.get(table, "run")]
        for column, unit in units.items():
            assert ds[column].attrs.get("units") == unit, (table, column)
    for ds in datasets.values():
        for coordinate, unit in COORDINATE_UNITS.items():
            if coordinate in ds.coords:
                assert ds[coordinate].attrs["units"] == unit
        assert "units" not in ds.area.attrs and "units" not in ds.month.attrs


def test_an_activation_run_is_the_cli_run_byte_for_byte(activation_result, activation_cli,
                                                        tmp_path):
    cli_csv = {p.name: p.read_bytes() for p in activation_cli.glob("*.csv")}
    assert sorted(cli_csv) == sorted(f"{t}.csv" for t in TABLES)
    for name, data in cli_csv.items():
        assert activation_result.files[name].encode() == data, name
    activation_result.write(tmp_path, figures=False)
    assert {p.name: p.read_bytes() for p in tmp_path.glob("*.csv")} == cli_csv
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        back = ewhflex.Result.read(activation_cli)
    for table in TABLES:
        assert back.table(table).equals(activation_result.table(table)), table
