"""Round trips with a non-trivial value in every field: a scenario whose every parameter is
moved off the paper's value, [activation] included, through to_toml() and back; every table
of a run with events from the CLI's text into pandas (each cell the value its text denotes)
and through CSV back (every value, dtype and column kept)."""

import csv
import io
import math

import pytest

import ewhflex


def moved(value, key):
    """A value other than `value` that the engine accepts for `key`."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, int):
        return value + 1
    if isinstance(value, float):
        return value * 1.1 if value else 0.1
    if isinstance(value, str):
        return value  # data paths: the same files (their paths are absolute already)
    if key in ("areas", "directions"):
        return value[:1] if len(value) > 1 else ["Italy"]
    if key == "months":
        return [m % 12 + 1 for m in value]
    if value and isinstance(value[0], float):
        return [v * 1.1 for v in value]
    return [v + 1 for v in value]


def every_key_moved(activation):
    s = ewhflex.Scenario.paper()
    for key, value in activation.items():
        s.set(f"activation.{key}", value)
    paper = s.to_dict()
    for table, values in paper.items():
        for key, value in values.items():
            if table == "data":
                continue
            s.set(f"{table}.{key}", moved(value, key))
    return paper, s


# A list of starts, and a step (moved from 15 to 16 minutes: both divide the day).
@pytest.mark.parametrize("activation", [
    {"directions": ["up", "down"], "start_min": [1000, 300], "windows_min": [45], "horizon_min": 120,
     "ramp_min": 5, "release_min": 7},
    {"directions": ["down", "up"], "start_step_min": 15, "windows_min": [30, 60],
     "horizon_min": 90, "ramp_min": 0, "release_min": 2},
])
def test_every_parameter_through_to_toml_and_back(activation, tmp_path):
    paper, s = every_key_moved(activation)
    values = s.to_dict()
    assert set(values) == set(paper) and "activation" in values
    for table in values:
        if table == "data":
            continue
        for key, value in values[table].items():
            assert value != paper[table][key], f"{table}.{key} was not moved"
    starts = "start_min" if "start_min" in activation else "start_step_min"
    other = "start_step_min" if starts == "start_min" else "start_min"
    assert starts in values["activation"] and other not in values["activation"]
    path = tmp_path / "moved.toml"
    path.write_text(s.to_toml())
    assert ewhflex.Scenario.load(path).to_dict() == values


def test_a_scenario_without_events_stays_without_them(tmp_path):
    s = ewhflex.Scenario.paper()
    assert "activation" not in s.to_dict()
    path = tmp_path / "paper.toml"
    path.write_text(s.to_toml())
    assert ewhflex.Scenario.load(path).to_dict() == s.to_dict()


@pytest.fixture(scope="module")
def events_result():
    s = (ewhflex.Scenario.paper()
         .set("run.heaters", 256).set("run.t0min_profiles", 2000).set("run.months", [8])
         .set("run.areas", ["Sicily"])
         .set("activation.directions", ["down", "up"]).set("activation.start_min", [600])
         .set("activation.windows_min", [60]).set("activation.horizon_min", 60))
    return ewhflex.run(s)


def cells_are_values(df, text, name):
    """Every cell of the CLI's text is the DataFrame's value: the same double, integer or
    string."""
    rows = list(csv.reader(io.StringIO(text)))
    assert list(df.columns) == rows[0], name
    assert len(df) == len(rows) - 1, name
    for j, column in enumerate(rows[0]):
        values, cells = df[column].tolist(), [r[j] for r in rows[1:]]
        kind = df[column].dtype.kind
        if kind == "f":
            assert all(v == float(c) or (math.isnan(v) and math.isnan(float(c)))
                       for v, c in zip(values, cells)), f"{name}.{column}"
        elif kind == "i":
            assert values == [int(c) for c in cells], f"{name}.{column}"
        else:
            assert values == cells, f"{name}.{column}"


def test_every_table_through_pandas_and_back(events_result):
    import pandas as pd
    assert {"events", "activation"} <= set(events_result.tables)
    for name in events_result.tables:
        df = events_result.table(name)
        cells_are_values(df, events_result.files[name + ".csv"], name)
        text = df.to_csv(index=False, float_format=repr)  # shortest exact, 0.0 stays a float
        again = pd.read_csv(io.StringIO(text), float_precision="round_trip",
                            keep_default_na=False, na_values=["nan", "-nan"])
        assert list(again.columns) == list(df.columns), name
        assert (again.dtypes == df.dtypes).all(), name
        pd.testing.assert_frame_equal(again, df, check_exact=True, obj=name)
    assert events_result.events["recovery_min"].dtype.kind == "i"
