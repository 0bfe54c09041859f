"""The tables of a run (or a sweep) as pandas DataFrames, xarray Datasets and files."""

import io
import json
import os
import warnings

from . import _ewhflex
from .plot._manifest import MANIFEST, listed_names, manifest_problem

# Units of a column or variable, by the end of its name (the columns are defined in
# docs/model.md §9 Aggregation, §10 Flexibility, §16 Monte Carlo uncertainty and the extra
# outputs, §19 Activation events and §20-§21 dispatches and products). Duties and shares are
# fractions ("1") whatever their suffix: duty_min is the duty cycle under the minimum
# condition, not minutes. rebound_cap is a share of the bid, candidate_passes a count and
# measured_day the measured day (from 0) of a dispatch's smallest firm MW.
_UNIT_SUFFIXES = (("_mwh", "MWh"), ("_mw", "MW"), ("_c", "degC"), ("_min", "min"))
_UNITS = {"minute": "min", "month": None, "case": None, "rebound_cap": "1",
          "candidate_passes": "1", "measured_day": "d", "criterion": None,
          "stored_mwh_at_horizon": "MWh", "hour": "h", "alpha_per_h": "1/h",
          "dispatches": "1", "ratios": "1", "mean_ratio": "1", "min_ratio": "1",
          "max_ratio": "1", "refined_mean_ratio": "1", "refined_min_ratio": "1",
          "refined_max_ratio": "1"}
# The columns a row is about (its dimensions), wherever a table has them in front.
_KEY_COLUMNS = ("case", "area", "zone", "class", "month", "hour", "operating_condition", "product",
                "direction", "start_min", "window_min", "rebound_cap", "minute")
# Columns of names: read as strings, so that an area called "nan", "NA" or "1" stays a name.
_LABEL_COLUMNS = ("area", "zone", "class", "operating_condition", "product", "direction",
                  "criterion")
# Value columns whose empty cell is missing: the engine writes free release (no rebound cap)
# as an empty rebound_cap (docs/model.md §20), read as NaN.
_EMPTY_IS_MISSING = ("rebound_cap",)
# Dimension names for the key columns of the tables.
_DIM_NAMES = {"window_min": "window", "start_min": "start"}
# The tables of a run in groups, one Dataset each. The activation events have their own: their
# `minute` counts from the event's start τ (docs/model.md §19), not from midnight as in
# profiles.csv, and activation.csv's base_mw is the baseline of each event, not the profile.
# The dispatches likewise (minute since the dispatch's start); products.csv is a group of its
# own: it is over products, and its firm_lo_mw and rebound_peak_mw are those of each
# product's binding start, not of every dispatch as in dispatch.csv. The virtual battery
# (docs/model.md §22) is over hours of the day, and its check over directions and windows.
_GROUP_OF_TABLE = {"events": "events", "activation": "events", "dispatch": "dispatch",
                   "dispatch_minutes": "dispatch", "products": "products",
                   "battery": "battery", "battery_check": "battery"}
_MINUTE_MEANING = {"run": "minute of the day", "events": "minute since the event's start",
                   "dispatch": "minute since the dispatch's start"}
_HOUR_MEANING = "hour of the measured day"


def _units(name):
    if name in _UNITS:
        return _UNITS[name]
    if name.startswith("duty_") or "share" in name:
        return "1"
    return next((unit for suffix, unit in _UNIT_SUFFIXES if name.endswith(suffix)), None)


def _input_error(where, message):
    """Raises ewhflex.InputError (the engine's, with file, line, column and message)."""
    _ewhflex.raise_input_error(os.fspath(where), message)


def _parse_csv(text):
    import pandas as pd
    header = text.split("\n", 1)[0].split(",")
    values = [c for c in header if c not in _LABEL_COLUMNS and c != "case" and "." not in c]
    # round_trip: Python's own correctly rounded strtod, so every value is the double the
    # CLI's decimal text denotes. Only nan in a value column (as the engine writes it) is
    # missing; names (areas, zones, a sweep's axis values) are never read as missing.
    return pd.read_csv(io.StringIO(text), float_precision="round_trip", keep_default_na=False,
                       na_values={c: ["nan", "-nan"] + ([""] if c in _EMPTY_IS_MISSING else [])
                                  for c in values},
                       dtype={c: str for c in header if c in _LABEL_COLUMNS})


def _key_columns(df):
    """The leading columns that say what a row is about."""
    keys = []
    for column in df.columns:
        if column not in _KEY_COLUMNS:
            break
        keys.append(column)
    return keys


def _values(column, shape):
    """A value column as an array: integers stay integers where no combination is missing,
    names (a product's criterion) stay strings, "" where a combination is missing."""
    import numpy as np
    if column.dtype.kind == "O":
        return column.fillna("").to_numpy(dtype=object).reshape(shape)
    if column.dtype.kind in "iu" and not column.isna().any():
        return column.to_numpy(dtype=np.int64).reshape(shape)
    return column.to_numpy(dtype=np.float64).reshape(shape)


def _table_dataset(df, keys, group):
    """A table's value columns over its key columns as dimensions, coordinates in the order
    the engine writes them (absent combinations, e.g. an area without a zone, are NaN)."""
    import pandas as pd
    import xarray as xr
    dims = [_DIM_NAMES.get(k, k) for k in keys]
    levels = [pd.unique(df[k]) for k in keys]
    full = pd.MultiIndex.from_product(levels, names=dims)
    frame = df.rename(columns=_DIM_NAMES).set_index(dims).reindex(full)
    shape = tuple(len(level) for level in levels)

    def attrs(name):
        column = next((k for k, v in _DIM_NAMES.items() if v == name), name)
        unit = _units(column)
        out = {"units": unit} if unit else {}
        if name == "minute":
            out["long_name"] = _MINUTE_MEANING[group]
        if name == "hour":
            out["long_name"] = _HOUR_MEANING
        return out
    return xr.Dataset(
        {c: (dims, _values(frame[c], shape), attrs(c)) for c in frame.columns},
        coords={d: (d, level, attrs(d)) for d, level in zip(dims, levels)})


def _battery_leakage(ds):
    """The battery's leakage over (area, month) alone: battery.csv repeats it in every hour."""
    if "alpha_per_h" in ds and "hour" in ds["alpha_per_h"].dims:
        ds["alpha_per_h"] = ds["alpha_per_h"].isel(hour=0, drop=True)
    return ds


def _check_path_argument(value, name):
    if not isinstance(value, (str, os.PathLike)):
        _input_error(name, f"value {value!r} of type {type(value).__name__} is not a path; "
                           "expected a str or os.PathLike")


def _read_folder(folder, incomplete, what):
    """{name: text} of an output folder, checked against its manifest (see Result.read)."""
    _check_path_argument(folder, "folder=")
    folder = os.fspath(folder)
    if not os.path.isdir(folder):
        _input_error(folder, f"is not a folder; expected the output folder of {what}")
    problem = manifest_problem(folder, require=True, strays=True)
    if problem and not incomplete:
        path, why = problem
        _input_error(path, why + " (incomplete=True reads the folder anyway)")
    if problem:
        warnings.warn(f"reading an incomplete ewhflex output folder on purpose "
                      f"(incomplete=True): {problem[0]}: {problem[1]}", stacklevel=3)
        names = [n for n in sorted(os.listdir(folder))
                 if n.endswith((".csv", ".json")) and n != MANIFEST
                 and os.path.isfile(os.path.join(folder, n))]
        fingerprint = ""
    else:
        names = listed_names(folder)
        with open(os.path.join(folder, MANIFEST), encoding="utf-8") as f:
            fingerprint = json.load(f).get("fingerprint", "")
    files = {}
    for name in names:
        with open(os.path.join(folder, name), encoding="utf-8", newline="") as f:
            files[name] = f.read()
    return files, fingerprint


class Result:
    """The files of one run: every table as a DataFrame attribute (result.profiles,
    result.flexibility, result.subaggregates, result.energy, and any table a run adds),
    run_info (run.json) as a dict, and the exact text of each file for write()."""

    def __init__(self, files, *, inputs=(), fingerprint=""):
        self._files = dict(files)  # name -> text, as the CLI writes them
        self._inputs = list(inputs)  # the files the run read: write() never replaces them
        self._fingerprint = fingerprint  # what the run's manifest.json records
        self._frames = {}

    @classmethod
    def read(cls, folder, *, incomplete=False):
        """The result in an output folder written by `ewhflex run` or Result.write.

        The folder must be one complete run: its manifest.json there, every file it lists
        with its SHA-256, and no other *.csv or *.json file; otherwise ewhflex.InputError
        names the file at fault. incomplete=True reads whatever *.csv and *.json files the
        folder holds, with a warning that says what is wrong."""
        files, fingerprint = _read_folder(folder, incomplete, "a run")
        result = cls(files, fingerprint=fingerprint)
        result._inputs = [entry["path"] for entry in result.run_info.get("inputs", [])]
        return result

    @property
    def tables(self):
        """Names of the tables, in the order the engine writes them."""
        return [name[:-4] for name in self._files if name.endswith(".csv")]

    @property
    def files(self):
        """{file name: text} exactly as the CLI writes them."""
        return dict(self._files)

    def table(self, name):
        if name not in self._frames:
            if name + ".csv" not in self._files:
                raise KeyError(f"no table {name!r}; tables: {', '.join(self.tables)}")
            self._frames[name] = _parse_csv(self._files[name + ".csv"])
        return self._frames[name]

    def __getattr__(self, name):
        if not name.startswith("_") and name + ".csv" in self.__dict__.get("_files", {}):
            return self.table(name)
        raise AttributeError(name)

    def __dir__(self):
        return list(super().__dir__()) + self.tables

    @property
    def run_info(self):
        """What run.json holds: version, every resolved parameter, kernel, threads, timing,
        input checksums."""
        return json.loads(self._files["run.json"]) if "run.json" in self._files else {}

    def _dataset_attrs(self):
        info = self.run_info
        attrs = {k: info[k] for k in ("version", "seed", "heaters", "replicas", "kernel")
                 if k in info}
        attrs["run_info"] = json.dumps(info)
        return attrs

    def _data_tables(self):
        return self.tables

    @property
    def groups(self):
        """The Datasets the tables make, in order: "run" (profiles, flexibility,
        subaggregates, energy); "battery" (battery, and with [dispatch] battery_check);
        with [activation], "events" (events, activation); with [dispatch], "dispatch"
        (dispatch, dispatch_minutes) and "products" (products)."""
        out = []
        for t in self._data_tables():
            group = _GROUP_OF_TABLE.get(t, "run")
            if group not in out:
                out.append(group)
        return out

    def _frames_of(self, group):
        if group not in self.groups:
            raise KeyError(f"no group {group!r}; groups: {', '.join(self.groups)}")
        return [self.table(t) for t in self._data_tables()
                if _GROUP_OF_TABLE.get(t, "run") == group]

    def to_xarray(self, group="run"):
        """One Dataset per group of tables (see groups): each table's values over its key
        columns as named dimensions (area, month, minute; direction, window, start; zone,
        class; operating_condition ...), with units in the attributes and run.json in
        attrs["run_info"]. group="events" gives events.csv and activation.csv, whose minute
        counts from the event's start; group="dispatch" dispatch.csv and dispatch_minutes.csv
        (minute since the dispatch's start, rebound_cap a dimension, NaN for free release),
        group="products" products.csv (over product and direction) and group="battery"
        battery.csv (over area, month and hour of the measured day; alpha_per_h, repeated in
        every hour of the table, over area and month alone)."""
        import xarray as xr
        parts = [_table_dataset(df, _key_columns(df), group) for df in self._frames_of(group)]
        ds = _battery_leakage(xr.merge(parts, compat="no_conflicts", combine_attrs="no_conflicts"))
        ds.attrs.update(self._dataset_attrs())
        ds.attrs["group"] = group
        return ds

    def to_netcdf(self, path, **kwargs):
        """Every group written with xarray (netCDF4): "run" at the root of the file, the
        others as netCDF groups of their name (xarray.open_dataset(path, group="events"))."""
        for i, group in enumerate(self.groups):
            self.to_xarray(group).to_netcdf(path, mode="w" if i == 0 else "a",
                                            group=None if group == "run" else group, **kwargs)

    def write(self, folder, figures=True):
        """Writes the files the CLI writes into `folder` through the CLI's own run writer:
        refused (ewhflex.InputError, nothing written) where the CLI refuses, e.g. when a file
        of the folder is one of the run's inputs; every file staged and renamed together and
        manifest.json written last. Unless figures=False, draws figures/. Returns the names
        of the files written."""
        _check_path_argument(folder, "folder=")
        if not isinstance(figures, bool):
            _input_error("figures=", f"value {figures!r} of type {type(figures).__name__} is "
                                     "not a bool; expected True or False")
        names = _ewhflex.write_run(os.fspath(folder), list(self._files.items()), self._inputs,
                                   self._fingerprint)
        if figures:
            from . import plot
            plot.draw(folder)
        return names

    def plot(self, out, **kwargs):
        """Draws the run's figures into `out` (see ewhflex.plot.draw)."""
        from . import plot
        return plot.draw(self, out=out, **kwargs)

    def __repr__(self):
        return f"<ewhflex.Result: {', '.join(self.tables)}>"


class SweepResult(Result):
    """The combined tables of a sweep (a `case` column and one column per swept parameter in
    front of each run table) and `cases` (cases.csv)."""

    @classmethod
    def read(cls, folder, *, incomplete=False):
        """The combined tables in a folder written by `ewhflex sweep` or ewhflex.sweep, checked
        against its manifest.json as Result.read() checks a run's folder (the case folders
        under cases/ are not read)."""
        files, fingerprint = _read_folder(folder, incomplete, "a sweep")
        if "cases.csv" not in files:
            _input_error(os.path.join(os.fspath(folder), "cases.csv"),
                         "not found; expected the output folder of a sweep")
        return cls(files, fingerprint=fingerprint)

    @property
    def axes(self):
        return [c for c in self.cases.columns if c != "case"]

    def _data_tables(self):
        return [t for t in self.tables if t != "cases"]

    def to_xarray(self, group="run"):
        """One Dataset per group of tables (see Result.groups) over `case` and each table's
        dimensions; the swept parameters are coordinates along `case`."""
        import xarray as xr
        cases = self.cases.set_index("case")
        parts = []
        for df in self._frames_of(group):
            df = df.drop(columns=self.axes)
            parts.append(_table_dataset(df, _key_columns(df), group))
        ds = _battery_leakage(xr.merge(parts, compat="no_conflicts", combine_attrs="no_conflicts"))
        ds.attrs["group"] = group
        return ds.assign_coords({axis: ("case", cases[axis].to_numpy()) for axis in self.axes})
