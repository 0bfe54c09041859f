"""Scenarios from Python, and bad input as ewhflex.InputError."""

import os

import pytest

import ewhflex
from conftest import run_cli, small_scenario


def test_attribute_access_to_every_key():
    s = ewhflex.Scenario.paper()
    assert s.room.cooled_share == 0.3
    assert s.run.months == [2, 5, 8, 11]
    assert s.thermal.deadband_c == 5.0
    s.room.cooled_share = 0.4
    assert s.room.cooled_share == 0.4
    for table, keys in s.to_dict().items():
        for key, value in keys.items():
            assert getattr(getattr(s, table), key) == value


def test_to_toml_round_trips_from_another_folder(tmp_path, monkeypatch):
    s = small_scenario().set("room.cooled_share", 0.488)
    (tmp_path / "copy.toml").write_text(s.to_toml())
    monkeypatch.chdir(tmp_path)
    again = ewhflex.Scenario.load("copy.toml")
    assert again.to_dict() == s.to_dict()


def test_data_path_override_is_relative_to_the_current_folder(tmp_path, monkeypatch):
    shares = ewhflex.Scenario.paper().data.hot_water_share
    (tmp_path / "shares.csv").write_bytes(open(shares, "rb").read())
    monkeypatch.chdir(tmp_path)
    s = ewhflex.Scenario.paper().set("data.hot_water_share", "shares.csv")
    assert s.data.hot_water_share == str(tmp_path / "shares.csv")


def test_bad_file_names_file_and_line_like_the_cli(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[run]\nheaters = 100\n\n[room]\ncooled_share = 1.7\n")
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.Scenario.load(bad)
    assert isinstance(e.value, ValueError)
    assert (e.value.file, e.value.line) == (str(bad), 5)
    assert e.value.column > 0
    assert "cooled_share" in e.value.message
    cli = run_cli("run", bad, "--out", tmp_path / "out", "-q", "--no-plots")
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"ewhflex: error: {e.value}"


def test_syntax_error_has_line_and_column(tmp_path):
    bad = tmp_path / "syntax.toml"
    bad.write_text("[run]\nheaters = = 3\n")
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(bad)
    assert e.value.line == 2


def test_unknown_override_key_suggests_the_right_one():
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.Scenario.paper().set("room.cooled_shar", 0.4)
    assert "did you mean" in e.value.message and "room.cooled_share" in e.value.message


def test_bad_override_value_names_the_call():
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(set={"room.cooled_share": 1.5})
    assert e.value.file == 'set["room.cooled_share"]'
    assert "out of range" in e.value.message
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.Scenario.paper().set("room.cooled_share", 1.5)
    assert e.value.file == 'set("room.cooled_share")'
    with pytest.raises(ewhflex.InputError) as e:
        ewhflex.run(months=[13])
    assert e.value.file == "months="
    with pytest.raises(ewhflex.InputError):
        ewhflex.run(areas=["Atlantis"], heaters=100)


def test_failed_set_leaves_the_scenario_unchanged():
    s = ewhflex.Scenario.paper()
    with pytest.raises(ewhflex.InputError):
        s.set("room.cooled_share", 2.0)
    assert s.room.cooled_share == 0.3


def test_missing_file_and_bad_arch():
    with pytest.raises(ewhflex.InputError):
        ewhflex.Scenario.load("no/such/scenario.toml")
    with pytest.raises(ValueError):
        ewhflex.run(small_scenario(), arch="sparc")


def test_info_lists_the_kernels():
    info = ewhflex.info()
    assert info["version"] and info["threads"] >= 1
    assert "reference" in [k["name"] for k in info["kernels"]]
    assert info["data"] == ewhflex.data_dir()


def test_data_dir_takes_the_environment_first_then_the_built_folder(tmp_path, monkeypatch):
    # HACKING.md's order: EWHFLEX_DATA_DIR, then the folder the package was built with; an
    # empty variable counts as unset.
    monkeypatch.setenv("EWHFLEX_DATA_DIR", str(tmp_path))
    assert ewhflex.data_dir() == str(tmp_path)
    monkeypatch.setenv("EWHFLEX_DATA_DIR", "")
    built = ewhflex.data_dir()
    assert built != str(tmp_path) and os.path.isfile(os.path.join(built, "ewh_classes.csv"))
    monkeypatch.delenv("EWHFLEX_DATA_DIR")
    assert ewhflex.data_dir() == built
