"""Scenarios: a TOML file plus overrides by "table.key", as in sweeps."""

import json
import os

from . import _ewhflex
from ._data import data_dir


def _toml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)  # shortest text that reads back as the same double
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    return "[" + ", ".join(_toml_value(v) for v in value) + "]"


class _TableView:
    """Attribute access to one scenario table: scenario.room.cooled_share (read and write)."""

    def __init__(self, scenario, table):
        object.__setattr__(self, "_scenario", scenario)
        object.__setattr__(self, "_table", table)

    def _values(self):
        return self._scenario.to_dict()[self._table]

    def __getattr__(self, key):
        values = self._values()
        if key not in values:
            raise AttributeError(f"scenario table [{self._table}] has no key {key!r}; "
                                 f"keys: {', '.join(values)}")
        return values[key]

    def __setattr__(self, key, value):
        self._scenario.set(f"{self._table}.{key}", value)

    def __dir__(self):
        return list(self._values())

    def __repr__(self):
        return f"[{self._table}] " + ", ".join(f"{k} = {v!r}" for k, v in self._values().items())


class Scenario:
    """Every parameter of the method (a scenario TOML file, validated like the CLI does).

    Scenario.load(path) reads a file, Scenario.paper() the paper's case; .set("room.cooled_share",
    0.4) overrides a key (data paths relative to the current folder); scenario.room.cooled_share
    reads it; .to_toml() writes every resolved parameter back as TOML.
    """

    def __init__(self, handle):
        self._handle = handle

    @classmethod
    def load(cls, path):
        if not isinstance(path, (str, os.PathLike)):
            _ewhflex.raise_input_error("path=", f"value {path!r} of type {type(path).__name__} "
                                                "is not a path; expected a str or os.PathLike")
        return cls(_ewhflex._Scenario.load(os.fspath(path)))

    @classmethod
    def paper(cls):
        """The paper's case (scenarios/paper.toml of the shipped data)."""
        return cls.load(os.path.join(data_dir(), "scenarios", "paper.toml"))

    @property
    def file(self):
        return self._handle.file

    def set(self, key, value, *, _label=""):
        """Overrides "table.key" (e.g. "room.cooled_share") and validates; returns self."""
        if not isinstance(key, str):
            _ewhflex.raise_input_error(_label or "set()", f"key {key!r} of type "
                                       f"{type(key).__name__} is not a string; expected "
                                       "\"table.key\", e.g. \"room.cooled_share\"")
        self._handle.set(key, value, _label)
        return self

    def copy(self):
        import copy
        return Scenario(copy.copy(self._handle))

    def to_dict(self):
        """{table: {key: value}} of every parameter (data paths absolute)."""
        out = {}
        for table, key, value, is_path in self._handle.parameters():
            value = json.loads(value)
            out.setdefault(table, {})[key] = os.path.abspath(value) if is_path else value
        return out

    def to_toml(self):
        """Every parameter as a scenario file (data paths absolute, so it means the same
        scenario from any folder); floats in their shortest exact form."""
        lines = []
        for table, values in self.to_dict().items():
            lines += [f"[{table}]"] + [f"{key} = {_toml_value(value)}"
                                       for key, value in values.items()] + [""]
        return "\n".join(lines)

    def __getattr__(self, table):
        if table.startswith("_") or table not in self.to_dict():
            raise AttributeError(table)
        return _TableView(self, table)

    def __dir__(self):
        return list(super().__dir__()) + list(self.to_dict())

    def __repr__(self):
        return f"ewhflex.Scenario({str(self.file)!r})"
