"""ewhflex.run, ewhflex.sweep and ewhflex.info.

Every argument is checked where the command line checks its option of the same name, and a
bad one raises ewhflex.InputError naming the argument: scenario keys (areas, months,
heaters, seed, set) as overrides read by the scenario's reader (engine/scenario/scenario_override.hpp,
Scenario.set), threads and arch through the engine's ranges and kernel table
(python/src/py_arguments.cpp)."""

import json
import numbers
import os
import tempfile
from collections.abc import Mapping

from . import _ewhflex
from ._data import data_dir
from ._result import Result, SweepResult, _check_path_argument, _input_error
from ._scenario import Scenario


def _progress_callback(progress):
    """None, a callable progress(done, total), True (a tqdm bar) or a tqdm bar."""
    if progress is None or progress is False:
        return None
    own_bar = progress is True
    if own_bar:
        from tqdm import tqdm
        progress = tqdm(unit="simulation", leave=False)
    if hasattr(progress, "update") and hasattr(progress, "total"):
        bar = progress

        def update(done, total):
            if bar.total != total:
                bar.total = total
                bar.refresh()
            bar.update(done - bar.n)
            if own_bar and done == total:
                bar.close()
        return update
    if not callable(progress):
        _input_error("progress=", f"value {progress!r} of type {type(progress).__name__} is not "
                                  "a progress report; expected None, a callable "
                                  "progress(done, total), True or a tqdm bar")
    return progress


def _base_scenario(scenario):
    if scenario is None:
        return Scenario.paper()
    if isinstance(scenario, Scenario):
        return scenario.copy()
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario.load(scenario)
    _input_error("scenario=", f"value {scenario!r} of type {type(scenario).__name__} is not a "
                              "scenario; expected None (the paper's case), a path to a scenario "
                              "file or an ewhflex.Scenario")


def _as_list(value):
    """areas= and months= take one value or a list: a single name or month is a list of one,
    as `--areas Sicily` and `--months 8` are."""
    if isinstance(value, (str, numbers.Integral)) and not isinstance(value, bool):
        return [value]
    return value


def _scenario_with(scenario, areas, months, heaters, seed, overrides):
    s = _base_scenario(scenario)
    if overrides is not None:
        if not isinstance(overrides, Mapping):
            _input_error("set=", f"value {overrides!r} of type {type(overrides).__name__} is not "
                                 "a mapping; expected {\"table.key\": value, ...}")
        for key, value in overrides.items():
            if not isinstance(key, str):
                _input_error("set=", f"key {key!r} of type {type(key).__name__} is not a "
                                     "string; expected \"table.key\", e.g. \"room.cooled_share\"")
            s.set(key, value, _label=f"set[{json.dumps(key)}]")
    # The CLI's options, as overrides of the same keys through the same path (the scenario's
    # reader: its checks and messages), each named by its argument.
    for key, value, label in (("run.heaters", heaters, "heaters="), ("run.seed", seed, "seed="),
                              ("run.areas", _as_list(areas), "areas="),
                              ("run.months", _as_list(months), "months=")):
        if value is not None:
            s.set(key, value, _label=label)
    return s


def run(scenario=None, *, areas=None, months=None, heaters=None, seed=None, threads=None,
        arch=None, set=None, progress=None):
    """Simulates a scenario (a path, an ewhflex.Scenario, or None for the paper's case) and
    returns its tables as a Result. Keyword arguments override the scenario like the CLI's
    options (areas and months: one value or a list); `set` maps "table.key" to a value, as a
    sweep's [set] does. A bad argument raises ewhflex.InputError naming it. Ctrl-C stops the
    run within about a second (KeyboardInterrupt) and nothing is produced."""
    s = _scenario_with(scenario, areas, months, heaters, seed, set)
    files, inputs, fingerprint = _ewhflex.run(s._handle, threads, arch,
                                              _progress_callback(progress))
    return Result({name: text.decode() for name, text in files}, inputs=inputs,
                  fingerprint=fingerprint)


def sweep(file, *, out=None, heaters=None, seed=None, threads=None, arch=None, progress=None):
    """Runs a sweep file and returns its combined tables (a SweepResult). With `out`, the
    files are written there exactly as `ewhflex sweep --out` does (finished cases are kept and
    skipped on a rerun); without it, in a temporary folder that is removed. `progress` counts
    cases. A bad argument raises ewhflex.InputError naming it."""
    _check_path_argument(file, "file=")
    if out is not None:
        _check_path_argument(out, "out=")
    callback = _progress_callback(progress)

    def go(folder):
        _ewhflex.sweep(os.fspath(file), os.fspath(folder), heaters, seed, threads, arch,
                       callback)
        return SweepResult.read(folder)
    if out is not None:
        return go(out)
    with tempfile.TemporaryDirectory(prefix="ewhflex-sweep-") as folder:
        return go(folder)


def info():
    """Version, compiled and available kernels, the selected one, default threads, data."""
    d = _ewhflex.info()
    d["data"] = data_dir()
    return d
