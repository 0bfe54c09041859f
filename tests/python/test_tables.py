"""The tables from Python are the CLI's, value for value and byte for byte."""

import csv
import math

import numpy as np
import pytest

import ewhflex
from conftest import small_scenario

TABLES = ("profiles", "flexibility", "subaggregates", "energy")


def csv_files(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.glob("*.csv"))}


def test_every_cli_table_is_in_the_result(small_result, cli_dir):
    assert set(small_result.tables) == {p.stem for p in cli_dir.glob("*.csv")}
    assert set(TABLES) <= set(small_result.tables)


@pytest.mark.parametrize("table", TABLES)
def test_dataframe_values_are_the_cli_values_bit_for_bit(small_result, cli_dir, table):
    df = getattr(small_result, table)
    with open(cli_dir / f"{table}.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert list(df.columns) == rows[0]
    assert len(df) == len(rows) - 1
    for j, column in enumerate(rows[0]):
        cells = [r[j] for r in rows[1:]]
        values = df[column].to_numpy()
        if df[column].dtype.kind == "f":
            expected = np.array([float(c) for c in cells])
            # the same doubles: compare the bits (NaN included)
            assert np.array_equal(values.view(np.int64), expected.view(np.int64)), column
        elif df[column].dtype.kind == "i":
            assert values.tolist() == [int(c) for c in cells], column
        else:
            assert values.tolist() == cells, column


def test_written_files_are_the_cli_files(small_result, cli_dir, tmp_path):
    small_result.write(tmp_path, figures=False)
    assert csv_files(tmp_path) == csv_files(cli_dir)
    assert (tmp_path / "run.json").exists()


def test_run_info_is_run_json(small_result):
    info = small_result.run_info
    assert info["heaters"] == 3000
    assert info["scenario"]["run"]["areas"] == ["Sicily", "Italy"]
    assert info["kernel"] == ewhflex.info()["selected"]


def test_read_folder_gives_the_same_tables(small_result, cli_dir):
    again = ewhflex.Result.read(cli_dir)
    for t in TABLES:
        assert again.table(t).equals(small_result.table(t))


def test_override_equals_the_same_override_in_a_toml_file(small_toml, tmp_path):
    text = small_toml.read_text()
    assert "cooled_share = 0.3" in text
    edited = tmp_path / "edited.toml"
    edited.write_text(text.replace("cooled_share = 0.3", "cooled_share = 0.488"))
    from_file = ewhflex.run(edited)
    from_set = ewhflex.run(small_toml, set={"room.cooled_share": 0.488})
    assert from_set.files["flexibility.csv"] == from_file.files["flexibility.csv"]
    assert from_set.files["profiles.csv"] == from_file.files["profiles.csv"]
    assert from_set.files["flexibility.csv"] != ewhflex.run(small_toml).files["flexibility.csv"]


def test_keyword_options_are_the_cli_options(small_toml, tmp_path):
    from conftest import run_cli
    done = run_cli("run", small_toml, "--out", tmp_path, "-q", "--no-plots", "--areas", "Sicily",
                   "--months", "8", "--heaters", "2000", "--seed", "7")
    assert done.returncode == 0, done.stderr
    r = ewhflex.run(small_toml, areas=["Sicily"], months=[8], heaters=2000, seed=7)
    assert {n: t.encode() for n, t in r.files.items() if n.endswith(".csv")} == \
        csv_files(tmp_path)


def test_results_do_not_depend_on_the_thread_count():
    s = small_scenario()
    one = ewhflex.run(s, threads=1).files
    three = ewhflex.run(s, threads=3).files
    for name in one:
        if name.endswith(".csv"):
            assert one[name] == three[name], name


def test_progress_reports_every_simulation():
    calls = []
    ewhflex.run(small_scenario(), months=[2], progress=lambda d, t: calls.append((d, t)))
    assert calls and calls[-1][0] == calls[-1][1]
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)


def test_a_tqdm_bar_works_as_progress():
    import io

    from tqdm import tqdm
    text = io.StringIO()
    with tqdm(file=text, mininterval=0) as bar:
        ewhflex.run(small_scenario(), months=[2], progress=bar)
        assert bar.n == bar.total > 0
    assert f"{bar.total}/{bar.total}" in text.getvalue()


def test_every_interval_contains_the_corrected_estimate(small_result):
    f = small_result.flexibility
    assert f["flex_lo_mw"].notna().all()
    assert (f["flex_lo_mw"] <= f["flex_corrected_mw"]).all()
    assert (f["flex_corrected_mw"] <= f["flex_hi_mw"]).all()
    assert small_result.to_xarray().flex_corrected_mw.attrs["units"] == "MW"


def test_nan_stays_nan_and_names_stay_names():
    r = ewhflex.run(small_scenario().set("run.replicas", 1), months=[2], areas=["Sicily"])
    assert r.flexibility["flex_lo_mw"].isna().all()
    # one replica: no correction
    assert r.flexibility["flex_corrected_mw"].equals(r.flexibility["flex_mw"])
    assert r.flexibility["area"].eq("Sicily").all()
    assert not math.isnan(r.flexibility["flex_mw"].iloc[0])
