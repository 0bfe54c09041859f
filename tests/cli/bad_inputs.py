#!/usr/bin/env python3
"""Bad-input table for the ewhflex command line (docs/robustness.md).

    python3 tests/cli/bad_inputs.py BUILD/bin/ewhflex [DATA_DIR] [-k SUBSTRING] [-j JOBS] [-v]

Every case builds its inputs in a fresh temporary folder (a copy of data/ with one thing
changed, and a scenario written from cases/base.toml whose data paths point to that copy),
runs the binary and checks the contract:

  * the exit code: 2 for bad input (1 is reserved for internal failures), 0 for inputs that
    must be accepted (UTF-8 byte-order marks, CRLF line endings, ...);
  * the message on stderr: key words such as the file name with its line (and column), the
    offending value and what was expected (case-insensitive substrings);
  * the output folder: a failing case is run twice, once with --out pointing to a folder that
    does not exist (afterwards it must be absent or empty) and once with --out pointing to a
    folder that holds an unrelated file and a profiles.csv of an earlier successful run (both
    must be unchanged byte for byte and nothing may be added, not even a staged temporary);
    nothing may be written next to the inputs either. A case that must pass must write the
    four outputs, leave the unrelated file alone, leave no temporary behind and (where the
    change is only cosmetic) produce the same CSVs as the unmodified data.

Prints one line per case and a summary; exits 1 if any case fails. Python 3 standard library
only. Cases are data: see CASES below.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

HERE = Path(__file__).resolve().parent
CASES_DIR = HERE / "cases"
DEFAULT_DATA = HERE.parent.parent / "data"
TIMEOUT_S = 120

# The data files of a scenario, by the [data] key that names them.
FILES = {
    "classes": "ewh_classes.csv",
    "areas": "areas.csv",
    "ambient": "ambient_zone_month_hour.csv",
    "cold_water": "cold_water_monthly.csv",
    "hot_water": "hot_water/en12831_3_zero_01_05.csv",
}
# What a successful run writes: taken from the run of the unmodified base scenario (at least
# these); the CSVs are compared byte for byte, run.json (paths, checksums, times) is not.
OUTPUTS = ["profiles.csv", "flexibility.csv", "subaggregates.csv", "run.json"]
COMPARED = ["profiles.csv", "flexibility.csv", "subaggregates.csv"]
UNRELATED = ("notes.txt", b"a file the engine does not own\n")
EXTRA_ARGS: list[str] = []  # ["--no-plots"] when the binary draws figures by default

BASE_TOML = (CASES_DIR / "base.toml").read_text()


def toml_line(table: str, key: str) -> int:
    """1-based line of `key = ...` inside [table] of cases/base.toml."""
    current = None
    for n, line in enumerate(BASE_TOML.splitlines(), 1):
        s = line.strip()
        if s.startswith("["):
            current = s.strip("[]")
        elif current == table and re.match(rf"{re.escape(key)}\s*=", s):
            return n
    raise KeyError(f"{table}.{key} not in base.toml")


# --------------------------------------------------------------------------------------------
# The workspace of one run and the mutations a case applies to it.


class Workspace:
    def __init__(self, root: Path, data_src: Path):
        self.root = root
        self.data = root / "data"
        shutil.copytree(data_src, self.data, ignore=shutil.ignore_patterns("scenarios", "*.md"))
        self.scenario = root / "scenario.toml"
        self.scenario_text: str | bytes = BASE_TOML.replace("@DATA@", "data")
        self.env: dict[str, str] = {}

    def path(self, key: str) -> Path:
        return self.data / FILES[key]

    def write_scenario(self):
        if isinstance(self.scenario_text, bytes):
            self.scenario.write_bytes(self.scenario_text)
        else:
            self.scenario.write_text(self.scenario_text)


Mutation = Callable[[Workspace], None]


def _lines(w: Workspace, key: str) -> list[str]:
    return w.path(key).read_text().splitlines(keepends=True)


def _store(w: Workspace, key: str, lines: list[str]):
    w.path(key).write_text("".join(lines))


def _check_line(lines: list[str], n: int, starts: str | None):
    if not 1 <= n <= len(lines):
        raise AssertionError(f"test setup: line {n} not in file ({len(lines)} lines)")
    if starts is not None and not lines[n - 1].startswith(starts):
        raise AssertionError(f"test setup: line {n} is {lines[n - 1]!r}, expected {starts!r}...")


def set_line(key: str, n: int, text: str, starts: str | None = None) -> Mutation:
    def m(w):
        lines = _lines(w, key)
        _check_line(lines, n, starts)
        lines[n - 1] = text + "\n"
        _store(w, key, lines)
    return m


def set_cell(key: str, n: int, column: int, value: str, starts: str | None = None) -> Mutation:
    """Sets the 1-based `column` of line `n`."""
    def m(w):
        lines = _lines(w, key)
        _check_line(lines, n, starts)
        cells = lines[n - 1].rstrip("\n").split(",")
        cells[column - 1] = value
        lines[n - 1] = ",".join(cells) + "\n"
        _store(w, key, lines)
    return m


def map_data_lines(key: str, first: int, fn: Callable[[list[str]], list[str]]) -> Mutation:
    """Applies fn to the cells of every line from `first` on (the header and the rows)."""
    def m(w):
        lines = _lines(w, key)
        for i in range(first - 1, len(lines)):
            lines[i] = ",".join(fn(lines[i].rstrip("\n").split(","))) + "\n"
        _store(w, key, lines)
    return m


def delete_line(key: str, n: int, starts: str | None = None) -> Mutation:
    def m(w):
        lines = _lines(w, key)
        _check_line(lines, n, starts)
        del lines[n - 1]
        _store(w, key, lines)
    return m


def insert_line(key: str, n: int, text: str) -> Mutation:
    """Inserts `text` so that it becomes line n."""
    def m(w):
        lines = _lines(w, key)
        lines.insert(n - 1, text + "\n")
        _store(w, key, lines)
    return m


def append_line(key: str, text: str) -> Mutation:
    def m(w):
        lines = _lines(w, key)
        lines.append(text + "\n")
        _store(w, key, lines)
    return m


def keep_lines(key: str, last: int) -> Mutation:
    def m(w):
        _store(w, key, _lines(w, key)[:last])
    return m


def write_file(key: str, content: bytes) -> Mutation:
    def m(w):
        w.path(key).write_bytes(content)
    return m


def replace_by_directory(key: str) -> Mutation:
    def m(w):
        p = w.path(key)
        p.unlink()
        p.mkdir()
        (p / "inside.csv").write_text("a,b\n1,2\n")
    return m


def transform_bytes(keys: list[str], fn: Callable[[bytes], bytes]) -> Mutation:
    def m(w):
        for key in keys:
            p = w.path(key)
            p.write_bytes(fn(p.read_bytes()))
    return m


def bom(b: bytes) -> bytes:
    return b"\xef\xbb\xbf" + b


def crlf(b: bytes) -> bytes:
    return b.replace(b"\r\n", b"\n").replace(b"\n", b"\r\n")


def toml_set(table: str, key: str, value: str) -> Mutation:
    """Replaces the value of table.key in the scenario (the line number stays the same)."""
    n = toml_line(table, key)

    def m(w):
        lines = w.scenario_text.splitlines(keepends=True)
        lines[n - 1] = f"{key} = {value}\n"
        w.scenario_text = "".join(lines)
    return m


def toml_replace(old: str, new: str) -> Mutation:
    def m(w):
        if old not in w.scenario_text:
            raise AssertionError(f"test setup: {old!r} not in the scenario")
        w.scenario_text = w.scenario_text.replace(old, new, 1)
    return m


def toml_file(name: str) -> Mutation:
    def m(w):
        w.scenario_text = (CASES_DIR / name).read_text().replace("@DATA@", "data")
    return m


def toml_bytes(fn: Callable[[bytes], bytes]) -> Mutation:
    def m(w):
        text = w.scenario_text
        w.scenario_text = fn(text.encode() if isinstance(text, str) else text)
    return m


def env(name: str, value: str) -> Mutation:
    def m(w):
        w.env[name] = value
    return m


# [dispatch] appended after the base scenario: its first key is on line DISPATCH_LINE.
DISPATCH_LINE = len(BASE_TOML.splitlines()) + 3


def dispatch(*keys: str) -> Mutation:
    """Appends a [dispatch] table with `keys` (one per line, from DISPATCH_LINE on)."""
    def m(w):
        w.scenario_text += "\n[dispatch]\n" + "".join(k + "\n" for k in keys)
    return m


# A product file p.toml beside the scenario, named by the scenario's [dispatch] table.
PRODUCT_KEYS = ['title = "test product"', 'directions = ["down"]', "window_min = 60",
                "start_min = [1080]", "min_mw = 1.0"]


def product(*keys: str) -> Mutation:
    """Writes p.toml from `keys` (line n is keys[n-1]) and names it in [dispatch]."""
    def m(w):
        (w.root / "p.toml").write_text("".join(k + "\n" for k in keys))
        dispatch('products = ["p.toml"]', "start_min = [1080]", "horizon_min = 60")(w)
    return m


def product_with(old: str, new: str | None) -> Mutation:
    """PRODUCT_KEYS with the line starting `old` replaced by `new` (or removed), or `new`
    appended when `old` is empty."""
    keys = [k for k in PRODUCT_KEYS]
    if old:
        i = next(i for i, k in enumerate(keys) if k.startswith(old))
        keys = keys[:i] + ([new] if new is not None else []) + keys[i + 1:]
    else:
        keys.append(new)
    return product(*keys)


def product_line(key: str, keys: list[str] = PRODUCT_KEYS) -> int:
    return next(i for i, k in enumerate(keys, 1) if k.startswith(key))


# --------------------------------------------------------------------------------------------
# The table.


@dataclass
class Case:
    name: str
    group: str
    setup: list[Mutation]
    expect: list[str] = field(default_factory=list)  # case-insensitive substrings of the
    #                                                  message; "a|b": either of them
    rc: int = 2
    args: list[str] = field(default_factory=list)    # extra command-line arguments
    scenario_arg: bool = True                        # pass the scenario path
    out: str = "standard"                            # "standard", "none", "file", "dir-in-way"
    same_as_baseline: bool = True                    # for rc == 0: CSVs equal the baseline
    note: str = ""


SC = "scenario.toml"
T = toml_line
C = [  # noqa: E501 - a table reads better with long lines
    # ---------------------------------------------------------------- [dispatch] and products
    Case("dispatch: unknown direction", "dispatch", [dispatch('directions = ["sideways"]')],
         [f"{SC}:{DISPATCH_LINE}:", "dispatch.directions", "'sideways'", '"up", "down"']),
    Case("dispatch: windows_min is not a list", "dispatch", [dispatch('windows_min = "60"')],
         [f"{SC}:{DISPATCH_LINE}:", "dispatch.windows_min", "array of whole numbers"]),
    Case("dispatch: window 0", "dispatch", [dispatch("windows_min = [0]")],
         [f"{SC}:{DISPATCH_LINE}:", "windows_min", "0", "1 to 1440"]),
    Case("dispatch: window + horizon > 1440", "dispatch",
         [dispatch("windows_min = [1000]", "horizon_min = 720")],
         [f"{SC}:{DISPATCH_LINE}:", "dispatch.windows_min has 1000", "dispatch.horizon_min = 720", "1440"]),
    Case("dispatch: rebound_cap -0.5", "dispatch", [dispatch("rebound_cap = -0.5")],
         [f"{SC}:{DISPATCH_LINE}:", "dispatch.rebound_cap", "-0.5", "-1 (free release)"]),
    Case("dispatch: rebound_cap 11", "dispatch", [dispatch("rebound_cap = 11")],
         [f"{SC}:{DISPATCH_LINE}:", "rebound_cap", "11", "-1 to 10"]),
    Case("dispatch: start_step_min does not divide 1440", "dispatch", [dispatch("start_step_min = 7")],
         [f"{SC}:{DISPATCH_LINE}:", "dispatch.start_step_min", "7", "divide"]),
    Case("dispatch: start_min beside start_step_min", "dispatch",
         [dispatch("start_min = [60]", "start_step_min = 60")],
         [f"{SC}:{DISPATCH_LINE + 1}:", "dispatch.start_step_min", "not both"]),
    Case("dispatch: start_min 1440", "dispatch", [dispatch("start_min = [1440]")],
         [f"{SC}:{DISPATCH_LINE}:", "start_min", "1440", "0 to 1439"]),
    Case("dispatch: unknown key", "dispatch", [dispatch("window_min = [60]")],
         [f"{SC}:{DISPATCH_LINE}:", "window_min", "did you mean", "windows_min"]),
    Case("dispatch: unknown preset", "dispatch", [dispatch('products = ["uvam_nope"]')],
         [f"{SC}:{DISPATCH_LINE}", "dispatch.products", "'uvam_nope'", "not found", "uvam_nope.toml",
          "presets: afrr_block, fcr, mfrr"]),
    Case("dispatch: misspelt preset", "dispatch", [dispatch('products = ["uvam_evenin"]')],
         [f"{SC}:{DISPATCH_LINE}", "'uvam_evenin'", "did you mean 'uvam_evening'"]),
    Case("dispatch: product listed twice", "dispatch", [dispatch('products = ["mfrr", "mfrr"]')],
         [f"{SC}:{DISPATCH_LINE}:", "dispatch.products", "'mfrr' twice", "first at"]),
    Case("dispatch: two product files of one name", "dispatch",
         [product(*PRODUCT_KEYS), toml_replace('products = ["p.toml"]', 'products = ["p.toml", "./p.toml"]')],
         [f"{SC}:{DISPATCH_LINE}", "dispatch.products", "'p'", "listed twice", "stem"]),
    Case("dispatch: product file not found", "dispatch", [dispatch('products = ["nope/p.toml"]')],
         [f"{SC}:{DISPATCH_LINE}", "dispatch.products", "not found", "p.toml", "relative to the scenario"]),
    Case("product: unknown key", "product file", [product_with("", "windw_min = 60")],
         [f"p.toml:{len(PRODUCT_KEYS) + 1}:", "'windw_min'", "did you mean", "window_min"]),
    Case("product: window_min is a string", "product file", [product_with("window_min", 'window_min = "sixty"')],
         [f"p.toml:{product_line('window_min')}:", "window_min", "must be a number"]),
    Case("product: window_min not whole minutes", "product file", [product_with("window_min", "window_min = 60.5")],
         [f"p.toml:{product_line('window_min')}:", "window_min = 60.5", "whole minutes"]),
    Case("product: start_step_min not whole minutes", "product file",
         [product_with("start_min", "band_min = [900, 1200]"), lambda w: (w.root / "p.toml").write_text((w.root / "p.toml").read_text() + "start_step_min = 7.5\n")],
         [f"p.toml:{len(PRODUCT_KEYS) + 1}:", "start_step_min = 7.5", "whole minutes"]),
    Case("product: directions is a string", "product file", [product_with("directions", 'directions = "down"')],
         [f"p.toml:{product_line('directions')}:", "directions", "list of strings"]),
    Case("product: unknown direction", "product file", [product_with("directions", 'directions = ["upward"]')],
         [f"p.toml:{product_line('directions')}:", "directions", "'upward'", "up = more consumption", "upward regulation, less consumption, is \"down\""]),
    Case("product: missing directions", "product file", [product_with("directions", None)],
         ["p.toml", "directions is missing"]),
    Case("product: missing window_min", "product file", [product_with("window_min", None)],
         ["p.toml", "window_min is missing"]),
    Case("product: both start_min and band_min", "product file", [product_with("", "band_min = [900, 1200]")],
         [f"p.toml:{product_line('start_min')}:", "start_min", "band_min", "either"]),
    Case("product: neither start_min nor band_min", "product file", [product_with("start_min", None)],
         [f"p.toml:{product_line('window_min')}:", "start_min", "band_min", "either"]),
    Case("product: band too short for the window", "product file",
         [product_with("start_min", "band_min = [900, 930]")],
         [f"p.toml:{product_line('start_min')}:", "band_min", "no window of 60 min", "[900, 930]"]),
    Case("product: band the wrong way round", "product file",
         [product_with("start_min", "band_min = [1200, 900]")],
         [f"p.toml:{product_line('start_min')}:", "band_min", "first <= last"]),
    Case("product: start 1440", "product file", [product_with("start_min", "start_min = [1440]")],
         [f"p.toml:{product_line('start_min')}:", "start_min", "1440", "0 to 1439"]),
    Case("product: confidence 1", "product file", [product_with("", "confidence = 1.0")],
         [f"p.toml:{len(PRODUCT_KEYS) + 1}:", "confidence", "out of range", "0.5 to 0.999"]),
    Case("product: rebound_cap -0.5", "product file", [product_with("", "rebound_cap = -0.5")],
         [f"p.toml:{len(PRODUCT_KEYS) + 1}:", "rebound_cap", "-1 (free release)"]),
    Case("product: TOML syntax error", "product file", [product_with("", "min_mw = = 1")],
         ["p.toml:"]),
    # ---------------------------------------------------------------- ewh_classes.csv
    # header on line 11; rows 50l (12), 80l (13), 100l (14)
    Case("classes: missing column", "classes.csv", [map_data_lines("classes", 11, lambda c: c[:-1])],
         ["ewh_classes.csv:11:", "diffusion_percent", "expected"]),
    Case("classes: extra column", "classes.csv", [map_data_lines("classes", 11, lambda c: c + (["efficiency"] if c[0] == "class" else ["0.9"]))],
         ["ewh_classes.csv:11:", "efficiency", "expected"]),
    Case("classes: wrong header name", "classes.csv", [set_cell("classes", 11, 3, "volume_l", "class,")],
         ["ewh_classes.csv:11:", "volume_l", "capacity_l"]),
    Case("classes: empty file", "classes.csv", [write_file("classes", b"")],
         ["ewh_classes.csv", "empty"]),
    Case("classes: header only", "classes.csv", [keep_lines("classes", 11)],
         ["ewh_classes.csv:11:", "no data rows"]),
    Case("classes: non-numeric capacity", "classes.csv", [set_cell("classes", 13, 3, "eighty", "80l")],
         ["ewh_classes.csv:13:3", "capacity_l", "'eighty'", "not a number"]),
    Case("classes: NaN power", "classes.csv", [set_cell("classes", 12, 4, "NaN", "50l")],
         ["ewh_classes.csv:12:4", "power_kw", "'NaN'", "finite"]),
    Case("classes: Inf standing loss", "classes.csv", [set_cell("classes", 12, 5, "inf", "50l")],
         ["ewh_classes.csv:12:5", "standing_loss_kwh_per_day", "'inf'", "finite"]),
    Case("classes: negative capacity", "classes.csv", [set_cell("classes", 14, 3, "-100", "100l")],
         ["ewh_classes.csv:14:3", "'-100'", "out of range"]),
    Case("classes: duplicate class row", "classes.csv", [set_cell("classes", 14, 1, "80l", "100l")],
         ["ewh_classes.csv:14:1", "'80l'", "twice"]),
    Case("classes: diffusion shares sum to 108", "classes.csv", [set_cell("classes", 12, 8, "30", "50l")],
         ["ewh_classes.csv", "diffusion_percent", "108", "100"]),
    Case("classes: row with a missing cell", "classes.csv", [set_line("classes", 13, "80l,ARISTON PRO ECO R 80 V/3,80,1.2,1.35,65,20", "80l")],
         ["ewh_classes.csv:13:", "7 cells", "expected 8"]),
    Case("classes: test water below test room", "classes.csv", [set_cell("classes", 12, 6, "15", "50l")],
         ["ewh_classes.csv:12:6", "loss_test_water_c", "above"]),
    Case("classes: 10 l tank vs 12 l/min draw", "classes.csv", [set_cell("classes", 12, 3, "10", "50l")],
         ["ewh_classes.csv:12:", "50l", "10 l", "draw_flow_lpm"],
         note="cross-file check: the value is on line 12 of the classes table"),
    Case("classes: NUL byte", "classes.csv", [transform_bytes(["classes"], lambda b: b.replace(b"1.35", b"1.\x005", 1))],
         ["ewh_classes.csv", "NUL"]),
    Case("classes: blank line inside the table", "classes.csv", [insert_line("classes", 13, "")],
         ["ewh_classes.csv:13:", "blank line"]),
    # ---------------------------------------------------------------- areas.csv
    # header on line 7 (area,installed_mw,B,C,D,E,F); rows Sicily (8), Italy (9)
    Case("areas: missing installed_mw column", "areas.csv", [map_data_lines("areas", 7, lambda c: c[:1] + c[2:])],
         ["areas.csv:7:", "installed_mw"]),
    Case("areas: wrong header name", "areas.csv", [set_cell("areas", 7, 1, "region", "area,")],
         ["areas.csv:7:", "'region", "area,installed_mw"]),
    Case("areas: duplicate zone column", "areas.csv", [set_cell("areas", 7, 7, "E", "area,")],
         ["areas.csv:7:", "zone column 'E'", "twice"],
         note="a header error: the header is line 7"),
    Case("areas: empty file", "areas.csv", [write_file("areas", b"")],
         ["areas.csv", "empty"]),
    Case("areas: header only", "areas.csv", [keep_lines("areas", 7)],
         ["areas.csv:7:", "no data rows"]),
    Case("areas: non-numeric installed power", "areas.csv", [set_cell("areas", 8, 2, "lots", "Sicily")],
         ["areas.csv:8:2", "installed_mw", "'lots'", "not a number"]),
    Case("areas: NaN zone share", "areas.csv", [set_cell("areas", 9, 4, "nan", "Italy")],
         ["areas.csv:9:4", "column 'C'", "'nan'", "finite"]),
    Case("areas: Inf installed power", "areas.csv", [set_cell("areas", 9, 2, "-inf", "Italy")],
         ["areas.csv:9:2", "'-inf'", "finite"]),
    Case("areas: negative zone share", "areas.csv", [set_cell("areas", 8, 4, "-6", "Sicily")],
         ["areas.csv:8:4", "'-6'", "out of range", "0 to 100"]),
    Case("areas: zone share above 100", "areas.csv", [set_cell("areas", 8, 3, "185", "Sicily")],
         ["areas.csv:8:3", "'185'", "0 to 100"]),
    Case("areas: zone shares sum to 109", "areas.csv", [set_cell("areas", 8, 7, "10", "Sicily")],
         ["areas.csv:8:", "Sicily", "109", "at most 100"]),
    Case("areas: all zone shares 0", "areas.csv", [set_line("areas", 8, "Sicily,934.76,0,0,0,0,0", "Sicily")],
         ["areas.csv:8:", "Sicily", "sum to 0"]),
    Case("areas: duplicate area row", "areas.csv", [append_line("areas", "Sicily,1,100,0,0,0,0")],
         ["areas.csv:10:1", "'Sicily'", "twice"]),
    Case("areas: empty area name", "areas.csv", [set_cell("areas", 9, 1, "", "Italy")],
         ["areas.csv:9:1", "empty cell"]),
    Case("areas: row with an extra cell", "areas.csv", [set_line("areas", 9, "Italy,4508.87,19.3,29.2,26.1,24.4,0.9,0", "Italy")],
         ["areas.csv:9:", "8 cells", "expected 7"]),
    Case("areas: zone G without ambient rows", "areas.csv",
         [map_data_lines("areas", 7, lambda c: c + ["G"] if c[0] == "area" else c + ["0"]),
          set_line("areas", 8, "Sicily,934.76,84,6,5,3,0,1", "Sicily")],
         ["ambient_zone_month_hour.csv", "zone 'G'", "Sicily"]),
    Case("areas: a directory instead of the file", "areas.csv", [replace_by_directory("areas")],
         ["areas.csv", "directory|folder"],
         note="the scenario's data.areas names a folder"),
    Case("areas: saved as UTF-16 (Excel 'Unicode text')", "areas.csv",
         [transform_bytes(["areas"], lambda b: b.decode().encode("utf-16"))],
         ["areas.csv", "NUL"]),
    Case("areas: semicolon separated", "areas.csv",
         [transform_bytes(["areas"], lambda b: b"\n".join(l if l.startswith(b"#") else l.replace(b",", b";")
                                                         for l in b.split(b"\n")))],
         ["areas.csv:7:", "'area;installed_mw;B;C;D;E;F'", "area,installed_mw"]),
    Case("areas: decimal comma", "areas.csv", [set_line("areas", 8, "Sicily,934,76,85,6,5,3,0", "Sicily")],
         ["areas.csv:8:", "8 cells", "expected 7"]),
    # ---------------------------------------------------------------- ambient_zone_month_hour.csv
    # header on line 12 (zone,month,hour,temp_c); zone B month m hour h on line 13+24(m-1)+h
    Case("ambient: missing temp_c column", "ambient.csv", [map_data_lines("ambient", 12, lambda c: c[:3])],
         ["ambient_zone_month_hour.csv:12:", "zone,month,hour,temp_c"]),
    Case("ambient: wrong header name", "ambient.csv", [set_line("ambient", 12, "zone,month,hour,temperature", "zone,")],
         ["ambient_zone_month_hour.csv:12:", "temperature", "temp_c"]),
    Case("ambient: empty file", "ambient.csv", [write_file("ambient", b"\n\n")],
         ["ambient_zone_month_hour.csv", "empty"]),
    Case("ambient: header only", "ambient.csv", [keep_lines("ambient", 12)],
         ["ambient_zone_month_hour.csv:12:", "no data rows"]),
    Case("ambient: non-numeric temperature", "ambient.csv", [set_cell("ambient", 13 + 24 * 1 + 5, 4, "warm", "B,2,5,")],
         ["ambient_zone_month_hour.csv:42:4", "temp_c", "'warm'"]),
    Case("ambient: NaN temperature", "ambient.csv", [set_cell("ambient", 13 + 24 * 7 + 14, 4, "NaN", "B,8,14,")],
         ["ambient_zone_month_hour.csv:195:4", "'NaN'", "finite"]),
    Case("ambient: temperature 99 degC", "ambient.csv", [set_cell("ambient", 13 + 3, 4, "99", "B,1,3,")],
         ["ambient_zone_month_hour.csv:16:4", "'99'", "-60 to 60"]),
    Case("ambient: month 13", "ambient.csv", [set_cell("ambient", 13 + 24 * 11 + 2, 2, "13", "B,12,2,")],
         ["ambient_zone_month_hour.csv:279:2", "'13'", "1 to 12"]),
    Case("ambient: hour 24", "ambient.csv", [set_cell("ambient", 13 + 23, 3, "24", "B,1,23,")],
         ["ambient_zone_month_hour.csv:36:3", "'24'", "0 to 23"]),
    Case("ambient: fractional hour", "ambient.csv", [set_cell("ambient", 13 + 7, 3, "7.5", "B,1,7,")],
         ["ambient_zone_month_hour.csv:20:3", "'7.5'", "whole number"]),
    Case("ambient: duplicate hour row", "ambient.csv", [set_cell("ambient", 13 + 24 + 9, 3, "8", "B,2,9,")],
         ["ambient_zone_month_hour.csv:46:", "month 2, hour 8", "twice", "line 45"]),
    Case("ambient: missing hour row", "ambient.csv", [delete_line("ambient", 13 + 24 * 4 + 17, "B,5,17,")],
         ["ambient_zone_month_hour.csv", "zone 'B'", "month 5, hour 17"]),
    Case("ambient: zone without month 12", "ambient.csv",
         [lambda w: _store(w, "ambient", [l for l in _lines(w, "ambient") if not l.startswith("C,12,")])],
         ["ambient_zone_month_hour.csv", "zone 'C'", "month 12"]),
    # ---------------------------------------------------------------- cold_water_monthly.csv
    # header on line 10 (month,cold_water_c); month m on line 10+m
    Case("cold water: missing column", "cold_water.csv", [map_data_lines("cold_water", 10, lambda c: c[:1])],
         ["cold_water_monthly.csv:10:", "month,cold_water_c"]),
    Case("cold water: wrong header", "cold_water.csv", [set_line("cold_water", 10, "month,temp_c", "month,")],
         ["cold_water_monthly.csv:10:", "month,temp_c", "cold_water_c"]),
    Case("cold water: header only", "cold_water.csv", [keep_lines("cold_water", 10)],
         ["cold_water_monthly.csv:10:", "no data rows"]),
    Case("cold water: non-numeric value", "cold_water.csv", [set_cell("cold_water", 15, 2, "cold", "5,")],
         ["cold_water_monthly.csv:15:2", "'cold'", "not a number"]),
    Case("cold water: Inf", "cold_water.csv", [set_cell("cold_water", 12, 2, "Infinity", "2,")],
         ["cold_water_monthly.csv:12:2", "'Infinity'", "finite"]),
    Case("cold water: negative temperature", "cold_water.csv", [set_cell("cold_water", 11, 2, "-3", "1,")],
         ["cold_water_monthly.csv:11:2", "'-3'", "0 to 60"]),
    Case("cold water: duplicate month", "cold_water.csv", [set_cell("cold_water", 17, 1, "6", "7,")],
         ["cold_water_monthly.csv:17:1", "month 6", "twice", "line 16"]),
    Case("cold water: decimal comma", "cold_water.csv", [set_line("cold_water", 13, "3,14,63", "3,")],
         ["cold_water_monthly.csv:13:", "3 cells", "expected 2"]),
    Case("cold water: missing month", "cold_water.csv", [delete_line("cold_water", 19, "9,")],
         ["cold_water_monthly.csv", "month 9"]),
    Case("cold water: February at T*", "cold_water.csv", [set_cell("cold_water", 12, 2, "40.0", "2,")],
         ["cold_water_monthly.csv:12:", "month 2", "40", "T*"],
         note="cross-file check (T* is in the scenario); the value is on line 12"),
    # ---------------------------------------------------------------- hot-water share
    # header on line 11 (hour,share_percent); hour h on line 12+h
    Case("hot water: extra column", "hot_water.csv", [map_data_lines("hot_water", 11, lambda c: c + (["weekend"] if c[0] == "hour" else ["1"]))],
         ["en12831_3_zero_01_05.csv:11:", "weekend", "hour,share_percent"]),
    Case("hot water: wrong header", "hot_water.csv", [set_line("hot_water", 11, "h,share_percent", "hour,")],
         ["en12831_3_zero_01_05.csv:11:", "'h,share_percent'"]),
    Case("hot water: empty file", "hot_water.csv", [write_file("hot_water", b"# only a comment\n")],
         ["en12831_3_zero_01_05.csv", "empty"]),
    Case("hot water: non-numeric share", "hot_water.csv", [set_cell("hot_water", 12 + 20, 2, "5%", "20,")],
         ["en12831_3_zero_01_05.csv:32:2", "'5%'", "not a number"]),
    Case("hot water: negative share", "hot_water.csv", [set_cell("hot_water", 12 + 0, 2, "-1.007", "0,")],
         ["en12831_3_zero_01_05.csv:12:2", "'-1.007'", "out of range"]),
    Case("hot water: shares sum to 110", "hot_water.csv", [lambda w: _hw_add(w, 7, 10.0)],
         ["en12831_3_zero_01_05.csv", "sum to 109.99", "expected 100"]),
    Case("hot water: duplicate hour", "hot_water.csv", [set_cell("hot_water", 12 + 23, 1, "22", "23,")],
         ["en12831_3_zero_01_05.csv:35:1", "hour 22", "twice", "line 34"]),
    Case("hot water: missing hour", "hot_water.csv", [lambda w: _hw_move(w, 6, 7)],
         ["en12831_3_zero_01_05.csv", "no row for hour 6"]),
    Case("hot water: hour 24", "hot_water.csv", [set_cell("hot_water", 12 + 23, 1, "24", "23,")],
         ["en12831_3_zero_01_05.csv:35:1", "'24'", "0 to 23"]),
    # ---------------------------------------------------------------- accepted CSV variants
    *[Case(f"{key}: UTF-8 BOM (must pass)", "accepted", [transform_bytes([key], bom)], rc=0)
      for key in FILES],
    *[Case(f"{key}: CR-only line endings", "line ends",
           [transform_bytes([key], lambda b: b.replace(b"\n", b"\r"))],
           [FILES[key].split("/")[-1], "CR-only line ends", "LF or CRLF"]) for key in FILES],
    Case("areas: 1e400 installed power", "areas", [set_cell("areas", 8, 2, "1e400", "Sicily")],
         ["areas.csv:8:2", "'1e400'", "out of range"]),
    Case("ambient: hour 10^30", "ambient", [set_cell("ambient", 13, 3, "1" + "0" * 30)],
         ["ambient_zone_month_hour.csv:13:3", "out of range", "0 to 23"]),
    *[Case(f"{key}: CRLF line endings (must pass)", "accepted", [transform_bytes([key], crlf)], rc=0)
      for key in FILES],
    Case("all CSVs: BOM + CRLF + trailing blank lines (must pass)", "accepted",
         [transform_bytes(list(FILES), lambda b: bom(crlf(b + b"\n\n")))], rc=0),
    Case("areas: spaces around cells (must pass)", "accepted",
         [map_data_lines("areas", 7, lambda c: [f" {x}\t" for x in c])], rc=0),
    Case("hot water: shares sum to 100.3, within tolerance (must pass)", "accepted",
         [lambda w: _hw_add(w, 7, 0.3)], rc=0, same_as_baseline=False),
    Case("scenario: UTF-8 BOM + CRLF (must pass)", "accepted",
         [toml_bytes(lambda b: bom(crlf(b)))], rc=0),
    Case("--out: nested folder that does not exist yet (must pass)", "accepted", [], rc=0,
         out="nested"),
    # ---------------------------------------------------------------- scenario (TOML)
    Case("scenario: TOML syntax error", "scenario", [toml_file("syntax_error.toml")],
         [f"{SC}:4:", "TOML"]),
    Case("scenario: key defined twice", "scenario", [toml_file("duplicate_key.toml")],
         [f"{SC}:5:", "heaters"]),
    Case("scenario: unknown key -> did you mean", "scenario", [toml_replace("heaters = 64", "heater = 64")],
         [f"{SC}:{T('run', 'heaters')}:", "run.heater", "did you mean 'heaters'"]),
    Case("scenario: unknown key in [data]", "scenario", [toml_replace("hot_water_share =", "hotwater_share =")],
         [f"{SC}:{T('data', 'hot_water_share')}:", "data.hotwater_share", "did you mean 'hot_water_share'"]),
    Case("scenario: unknown table", "scenario", [toml_file("unknown_table.toml")],
         [f"{SC}:5:", "thermall", "did you mean 'thermal'"]),
    Case("scenario: heaters is a string", "scenario", [toml_set("run", "heaters", '"64"')],
         [f"{SC}:{T('run', 'heaters')}:", "run.heaters", "whole number"]),
    Case("scenario: heaters is fractional", "scenario", [toml_set("run", "heaters", "64.5")],
         [f"{SC}:{T('run', 'heaters')}:", "run.heaters", "whole number"]),
    Case("scenario: t0min_profiles = 1e308", "scenario", [toml_set("run", "t0min_profiles", "1e308")],
         [f"{SC}:{T('run', 't0min_profiles')}:", "run.t0min_profiles", "whole number"],
         note="fuzz finding: undefined float-to-int64 conversion before the type check"),
    Case("scenario: months [1e19]", "scenario", [toml_set("run", "months", "[2, 1e19]")],
         [f"{SC}:{T('run', 'months')}:", "run.months", "whole number"]),
    Case("scenario: areas is not an array", "scenario", [toml_set("run", "areas", '"Sicily"')],
         [f"{SC}:{T('run', 'areas')}:", "run.areas", "array of strings"]),
    Case("scenario: heaters = 0", "scenario", [toml_set("run", "heaters", "0")],
         [f"{SC}:{T('run', 'heaters')}:", "run.heaters = 0", "1 to"]),
    Case("scenario: seed = -1", "scenario", [toml_set("run", "seed", "-1")],
         [f"{SC}:{T('run', 'seed')}:", "run.seed = -1", "0 to 4294967295"]),
    Case("scenario: t0min_profiles = 10", "scenario", [toml_set("run", "t0min_profiles", "10")],
         [f"{SC}:{T('run', 't0min_profiles')}:", "t0min_profiles = 10", "100 to"]),
    Case("scenario: months [13]", "scenario", [toml_set("run", "months", "[13]")],
         [f"{SC}:{T('run', 'months')}:", "run.months", "13", "1 to 12"]),
    Case("scenario: months []", "scenario", [toml_set("run", "months", "[]")],
         [f"{SC}:{T('run', 'months')}:", "run.months", "empty"]),
    Case("scenario: months [2, 2]", "scenario", [toml_set("run", "months", "[2, 2]")],
         [f"{SC}:{T('run', 'months')}:", "run.months", "twice"]),
    Case("scenario: unknown area", "scenario", [toml_set("run", "areas", '["Sicilia"]')],
         [f"{SC}:{T('run', 'areas')}:", "'Sicilia'", "did you mean 'Sicily'"],
         note="the area list is on line 9 of the scenario"),
    Case("scenario: windows_min [0]", "scenario", [toml_set("flexibility", "windows_min", "[0]")],
         [f"{SC}:{T('flexibility', 'windows_min')}:", "windows_min", "contains 0", "1 to 180"]),
    Case("scenario: windows_min [181]", "scenario", [toml_set("flexibility", "windows_min", "[15, 181]")],
         [f"{SC}:{T('flexibility', 'windows_min')}:", "windows_min", "181", "1 to 180"]),
    Case("scenario: start_step_min = 7", "scenario", [toml_set("flexibility", "start_step_min", "7")],
         [f"{SC}:{T('flexibility', 'start_step_min')}:", "start_step_min = 7", "1440"]),
    Case("scenario: deadband 0", "scenario", [toml_set("thermal", "deadband_c", "0")],
         [f"{SC}:{T('thermal', 'deadband_c')}:", "deadband_c = 0", "out of range"]),
    Case("scenario: deadband nan", "scenario", [toml_set("thermal", "deadband_c", "nan")],
         [f"{SC}:{T('thermal', 'deadband_c')}:", "deadband_c", "finite"]),
    Case("scenario: base set-point above T_max - deadband/2", "scenario", [toml_set("thermal", "base_setpoint_c", "73.0")],
         [f"{SC}:{T('thermal', 'base_setpoint_c')}:", "base_setpoint_c = 73", "72.5"],
         note="cross-key check; the value is on line 13"),
    Case("scenario: T* above the base lower threshold", "scenario", [toml_set("thermal", "desired_temp_c", "63.0")],
         [f"{SC}:{T('thermal', 'desired_temp_c')}:", "desired_temp_c = 63", "62.5"],
         note="cross-key check; the value is on line 12"),
    Case("scenario: room min range low above high", "scenario", [toml_set("room", "min_temp_c", "[20.0, 18.0]")],
         [f"{SC}:{T('room', 'min_temp_c')}:", "room.min_temp_c", "low is above high"]),
    Case("scenario: room min above room max", "scenario", [toml_set("room", "min_temp_c", "[18.0, 25.0]")],
         [f"{SC}:{T('room', 'min_temp_c')}:", "room.min_temp_c", "room.max_temp_c"],
         note="cross-key check; the value is on line 24"),
    Case("scenario: draw_flow_lpm not a pair", "scenario", [toml_set("demand", "draw_flow_lpm", "[4.0]")],
         [f"{SC}:{T('demand', 'draw_flow_lpm')}:", "draw_flow_lpm", "pair"]),
    Case("scenario: draws of 0.01 l/min (too many draws per hour)", "scenario",
         [toml_set("demand", "draw_flow_lpm", "[0.01, 0.01]")],
         [SC, "hour 0", "draw_flow_lpm"],
         note="the mean number of draws follows from daily_volume_l, draw_duration_min, "
              "draw_flow_lpm and the hot-water shares; the message should name the keys"),
    Case("scenario: missing data file", "scenario", [toml_replace("@DATA@/areas.csv".replace("@DATA@", "data"), "data/area.csv")],
         [f"{SC}:{T('data', 'areas')}:", "'data/area.csv'", "not found"]),
    Case("scenario: T* at or below cold water", "scenario",
         [toml_set("thermal", "desired_temp_c", "13.0")],
         ["cold_water_monthly.csv:12:", "month 2", "13.64", "T* = 13"],
         note="cross-file check; the cold-water value of February is on line 12"),
    Case("scenario: NUL byte", "scenario", [toml_bytes(lambda b: b.replace(b"seed", b"se\x00ed", 1))],
         [f"{SC}:{T('run', 'seed')}:", "TOML"]),
    Case("scenario: a directory", "scenario", [lambda w: setattr(w, "scenario_text", None)],
         [SC, "directory|folder"], note="the scenario argument names a folder"),
    # ---------------------------------------------------------------- command line
    Case("cli: unknown option", "command line", [], ["--frobnicate"], args=["--frobnicate"]),
    Case("cli: --months 13", "command line", [], ["--months", "run.months contains 13", "1 to 12"], args=["--months", "13"]),
    Case("cli: --months abc", "command line", [], ["--months", "'abc'", "1 to 12"], args=["--months", "abc"]),
    Case("cli: --months 2,2", "command line", [], ["--months", "twice"], args=["--months", "2,2"]),
    Case("cli: --months ,", "command line", [], ["--months", "run.months must not be empty"], args=["--months", ","]),
    Case("cli: --heaters 0", "command line", [], ["--heaters", "0", "1 to 100000000"], args=["--heaters", "0"]),
    Case("cli: --heaters -5", "command line", [], ["--heaters", "-5", "1 to 100000000"], args=["--heaters", "-5"]),
    Case("cli: --heaters abc", "command line", [], ["--heaters", "abc"], args=["--heaters", "abc"]),
    Case("cli: --seed -1", "command line", [], ["--seed", "-1", "0 to 4294967295"], args=["--seed", "-1"]),
    Case("cli: --seed 2^32", "command line", [], ["--seed", "4294967296"], args=["--seed", "4294967296"]),
    Case("cli: --threads 0", "command line", [], ["--threads", "0", "1 to 1024"], args=["--threads", "0"]),
    Case("cli: --arch avx9", "command line", [], ["--arch", "'avx9'", "reference"], args=["--arch", "avx9"]),
    Case("cli: EWHFLEX_ARCH=avx9", "command line", [env("EWHFLEX_ARCH", "avx9")],
         ["EWHFLEX_ARCH", "'avx9'", "reference"]),
    Case("cli: unknown area via --areas", "command line", [], ["--areas", "'Sicilia'", "did you mean 'Sicily'"],
         args=["--areas", "Italy,Sicilia"]),
    Case("cli: --areas Sicily,Sicily", "command line", [], ["--areas", "Sicily", "twice"],
         args=["--areas", "Sicily,Sicily"],
         note="accepted today: every output row of Sicily appears twice"),
    Case("cli: --areas ,", "command line", [], ["--areas", "run.areas must not be empty"], args=["--areas", ","]),
    Case("cli: missing --out", "command line", [], ["--out", "required"], out="none"),
    Case("cli: --out ''", "command line", [], ["--out", "empty"], args=["--out", ""], out="none"),
    Case("cli: --out is an existing regular file", "command line", [], ["out.txt", "not a directory"], out="file",
         note="should be rejected before the simulation, as bad input"),
    Case("cli: --out holds a folder named flexibility.csv", "command line", [], ["flexibility.csv", "folder|directory"],
         out="dir-in-way", note="no file may be replaced unless all can be"),
    # An empty value is refused for every option that takes one (issue 20 class 7).
    *[Case(f"cli: {opt} ''", "command line", [], [f"{opt}:", "empty value"], args=[opt, ""])
      for opt in ("--heaters", "--seed", "--months", "--areas", "--threads", "--arch",
                  "--data-dir")],
    *[Case(f"cli: {opt}= (nothing after the =)", "command line", [], [f"{opt}:", "empty value"],
           args=[f"{opt}="]) for opt in ("--seed", "--months")],
    Case("cli: --areas lists a value twice in the scenario", "command line",
         [toml_set("run", "areas", '["Sicily", "Italy", "Sicily"]')],
         [f"{SC}:{T('run', 'areas')}:", "'Sicily' twice", "first at"]),
    Case("cli: nonexistent scenario file", "command line", [lambda w: setattr(w, "scenario_text", "")],
         ["nope.toml", "not found"], scenario_arg=False, args=["nope.toml"]),
]
CASES = C


def _hw_add(w: Workspace, hour: int, delta: float):
    lines = _lines(w, "hot_water")
    n = 12 + hour
    cells = lines[n - 1].rstrip("\n").split(",")
    assert cells[0] == str(hour), cells
    cells[1] = f"{float(cells[1]) + delta:.3f}"
    lines[n - 1] = ",".join(cells) + "\n"
    _store(w, "hot_water", lines)


def _hw_move(w: Workspace, hour: int, into: int):
    """Deletes the row of `hour` and adds its share to `into` (the sum stays 100)."""
    lines = _lines(w, "hot_water")
    src = lines[12 + hour - 1].rstrip("\n").split(",")
    assert src[0] == str(hour), src
    del lines[12 + hour - 1]
    _store(w, "hot_water", lines)
    _hw_add_at(w, into, float(src[1]))


def _hw_add_at(w: Workspace, hour: int, delta: float):
    lines = _lines(w, "hot_water")
    for i, line in enumerate(lines):
        cells = line.rstrip("\n").split(",")
        if cells[0] == str(hour):
            cells[1] = f"{float(cells[1]) + delta:.3f}"
            lines[i] = ",".join(cells) + "\n"
    _store(w, "hot_water", lines)


# --------------------------------------------------------------------------------------------
# Running and checking.


def snapshot(folder: Path) -> dict[str, bytes | None]:
    """Every entry under folder (relative path -> bytes, None for folders)."""
    result: dict[str, bytes | None] = {}
    if not folder.exists():
        return result
    for p in sorted(folder.rglob("*")):
        rel = str(p.relative_to(folder))
        result[rel] = None if p.is_dir() else p.read_bytes()
    return result


@dataclass
class Result:
    case: Case
    ok: bool
    problems: list[str]
    stderr: str
    seconds: float


def run(binary: str, w: Workspace, case: Case, out: Path | None):
    argv = [binary, "run"]
    if case.scenario_arg:
        argv.append(str(w.scenario))
    if out is not None:
        argv += ["--out", str(out)]
    argv += ["-q", *EXTRA_ARGS]
    if not any(a == "--threads" for a in case.args):
        argv += ["--threads", "2"]
    argv += case.args
    environment = {k: v for k, v in os.environ.items() if k != "EWHFLEX_ARCH"}
    environment.update(w.env)
    try:
        p = subprocess.run(argv, cwd=w.root, env=environment, capture_output=True,
                           timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return None, f"timed out after {TIMEOUT_S} s"
    return p, (p.stdout + p.stderr).decode(errors="replace")


def prepare(case: Case, root: Path, data: Path) -> Workspace:
    w = Workspace(root, data)
    for m in case.setup:
        m(w)
    if w.scenario_text is None:  # the scenario argument names a folder
        w.scenario.mkdir()
        (w.scenario / "inside.toml").write_text("[run]\n")
    elif w.scenario_text != "":
        w.write_scenario()
    return w


def check_message(case: Case, rc: int, text: str, problems: list[str], label: str):
    if rc != case.rc:
        problems.append(f"{label}exit code {rc}, expected {case.rc}")
    if rc < 0 or "Sanitizer" in text or "terminate called" in text:
        problems.append(f"{label}crashed (signal {-rc})" if rc < 0 else f"{label}crashed")
    if case.rc == 2:
        if not text.strip():
            problems.append(f"{label}no message on stderr")
        if "internal error" in text:
            problems.append(f"{label}reported as an internal error")
        low = text.lower()
        missing = [k for k in case.expect
                   if not any(alt.lower() in low for alt in k.split("|"))]
        if missing:
            problems.append(f"{label}message lacks {missing}")


def run_case(binary: str, data: Path, baseline: dict[str, bytes], case: Case) -> Result:
    start = time.monotonic()
    problems: list[str] = []
    messages: list[str] = []
    with tempfile.TemporaryDirectory(prefix="ewhflex-cli-") as tmp:
        tmp = Path(tmp)
        try:
            if case.rc == 0:
                variants = ["populated"] if case.out == "standard" else [case.out]
            elif case.out == "standard":
                variants = ["fresh", "populated"]
            else:
                variants = [case.out]
            for variant in variants:
                root = tmp / variant
                root.mkdir()
                w = prepare(case, root, data)
                out: Path | None = root / "out"
                if variant == "populated" or variant == "dir-in-way":
                    out.mkdir()
                    (out / UNRELATED[0]).write_bytes(UNRELATED[1])
                    (out / "profiles.csv").write_bytes(baseline["earlier profiles.csv"])
                    if variant == "dir-in-way":
                        (out / "flexibility.csv").mkdir()
                        (out / "flexibility.csv" / "keep.txt").write_text("keep\n")
                elif variant == "file":
                    out = root / "out.txt"
                    out.write_bytes(UNRELATED[1])
                elif variant == "nested":
                    out = root / "a" / "b" / "out"
                elif variant == "none":
                    out = None
                before = snapshot(root)
                inode = (out / "profiles.csv").stat().st_ino if out and (out / "profiles.csv").is_file() else None
                p, text = run(binary, w, case, out)
                messages.append(text)
                label = f"[{variant}] " if len(variants) > 1 else ""
                if p is None:
                    problems.append(label + text)
                    continue
                check_message(case, p.returncode, text, problems, label)
                after = snapshot(root)
                out_rel = None if out is None else str(out.relative_to(root))

                def outside(snap):
                    return {k: v for k, v in snap.items()
                            if out_rel is None or (k != out_rel and not k.startswith(out_rel + "/")
                                                   and not out_rel.startswith(k + "/"))}
                if outside(after) != outside(before):
                    added = sorted(set(outside(after)) - set(outside(before)))
                    problems.append(f"{label}files next to the inputs changed: {added or 'modified'}")
                if case.rc == 0:
                    if p.returncode != 0:
                        continue
                    for name in OUTPUTS:
                        if not (out / name).is_file():
                            problems.append(f"{label}{name} not written")
                    if variant == "populated" and (out / UNRELATED[0]).read_bytes() != UNRELATED[1]:
                        problems.append(f"{label}the unrelated file in --out changed")
                    extra = sorted(set(os.listdir(out)) - set(OUTPUTS) - {UNRELATED[0]})
                    if extra:
                        problems.append(f"{label}unexpected entries in --out: {extra}")
                    if case.same_as_baseline:
                        for name in COMPARED:
                            if (out / name).is_file() and (out / name).read_bytes() != baseline[name]:
                                problems.append(f"{label}{name} differs from the unmodified data")
                    continue
                # a failure: nothing created, nothing modified
                out_before = {k: v for k, v in before.items() if out_rel and (k == out_rel or k.startswith(out_rel + "/"))}
                out_after = {k: v for k, v in after.items() if out_rel and (k == out_rel or k.startswith(out_rel + "/"))}
                if variant == "fresh":
                    if any(k != out_rel for k in out_after):
                        problems.append(f"{label}--out has entries after the failure: "
                                        f"{sorted(k[len(out_rel) + 1:] for k in out_after if k != out_rel)}")
                elif inode is not None and (out / "profiles.csv").exists() and \
                        (out / "profiles.csv").stat().st_ino != inode:
                    problems.append(f"{label}the earlier profiles.csv in --out was replaced")
                if variant != "fresh" and out_after != out_before:
                    changed = sorted(k for k in set(out_before) | set(out_after)
                                     if out_before.get(k, b"<absent>") != out_after.get(k, b"<absent>"))
                    problems.append(f"{label}--out changed by the failed run: {changed}")
        except Exception as e:  # a broken test setup is a failing case, not a crash of the table
            problems.append(f"test setup failed: {type(e).__name__}: {e}")
    return Result(case, not problems, problems, "\n".join(messages), time.monotonic() - start)


def make_baseline(binary: str, data: Path) -> dict[str, bytes]:
    """The outputs of the unmodified base scenario, and the profiles.csv of an earlier run
    with another seed (what a failed run finds in --out and must leave alone; it differs
    from what the failed run would have written, so a replacement shows)."""
    result: dict[str, bytes] = {}
    with tempfile.TemporaryDirectory(prefix="ewhflex-cli-base-") as tmp:
        w = Workspace(Path(tmp), data)
        w.write_scenario()
        for prefix, args in (("", []), ("earlier ", ["--seed", "1"])):
            out = Path(tmp) / f"out{len(result)}"
            p, text = run(binary, w, Case("baseline", "", [], rc=0, args=args), out)
            if p is None or p.returncode != 0:
                sys.exit(f"bad_inputs.py: the unmodified base scenario does not run: {text}")
            if not prefix:
                written = sorted(p.name for p in out.iterdir() if p.is_file())
                missing = sorted(set(OUTPUTS) - set(written))
                if missing:
                    sys.exit(f"bad_inputs.py: the base scenario did not write {missing}")
                OUTPUTS[:] = written
                COMPARED[:] = [n for n in written if n.endswith(".csv")]
            result.update({prefix + name: (out / name).read_bytes() for name in OUTPUTS})
    if result["profiles.csv"] == result["earlier profiles.csv"]:
        sys.exit("bad_inputs.py: seeds 1 and 20200101 give the same profiles.csv")
    return result


# --------------------------------------------------------------------------------------------
# Cases that need more than one mutation and one run: the shell, the output folder's lock,
# staging and leftovers, outputs that are inputs, sweeps, nesting, special files, sizes.
# Each is a function (binary, workspace) -> list of problems.


def _run(binary, w, args, env=None, timeout=TIMEOUT_S):
    environment = {k: v for k, v in os.environ.items() if k != "EWHFLEX_ARCH"}
    environment.update(env or {})
    try:
        p = subprocess.run([binary, *args], cwd=w.root, env=environment, capture_output=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"timed out after {timeout} s"
    return p.returncode, (p.stdout + p.stderr).decode(errors="replace")


def _expect(rc, text, want_rc, words, problems, label=""):
    if rc is None:
        problems.append(f"{label}{text}")
        return
    if rc != want_rc:
        problems.append(f"{label}exit code {rc}, expected {want_rc}: {text.strip()[:300]}")
    if rc is not None and rc < 0:
        problems.append(f"{label}crashed (signal {-rc})")
    if "internal error" in text and want_rc == 2:
        problems.append(f"{label}reported as an internal error")
    low = text.lower()
    missing = [k for k in words if not any(a.lower() in low for a in k.split("|"))]
    if missing:
        problems.append(f"{label}message lacks {missing}: {text.strip()[:300]}")


def _run_args(w, out, *more):
    return ["run", str(w.scenario), "--out", str(out), "-q", "--threads", "2", *EXTRA_ARGS, *more]


def _dead_pid():
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


def _sweep(w, body, name="sweep.toml"):
    f = w.root / name
    f.write_text(f'scenario = "scenario.toml"\n{body}')
    return f


def special_shell(binary, w):
    problems = []
    # Figures are drawn here (the point of the case), so only two runs draw them.
    for n, folder in enumerate(("O'Brien", "x'; touch PWNED; echo '", "$(touch PWNED)",
                                "`touch PWNED`")):
        rc, text = _run(binary, w, ["run", str(w.scenario), "--out", folder, "--threads", "2",
                                    *([] if n < 2 else EXTRA_ARGS)])
        _expect(rc, text, 0, [], problems, f"[{folder}] ")
        if "matplotlib" in text and "cannot import" not in text:
            problems.append(f"[{folder}] misleading plotter warning: {text.strip()[-200:]}")
        if not (w.root / folder / "profiles.csv").is_file():
            problems.append(f"[{folder}] profiles.csv not written into the folder")
    sw = _sweep(w, '[axes]\n"run.seed" = [1, 2]\n')
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", "s'; touch PWNED; echo '", "-q"])
    _expect(rc, text, 0, [], problems, "[sweep] ")
    if list(w.root.rglob("PWNED")):
        problems.append("a shell ran: PWNED exists")
    return problems


def special_output_is_input(binary, w):
    problems = []
    # The hot-water profile named profiles.csv, --out its folder.
    shutil.copy(w.path("hot_water"), w.data / "profiles.csv")
    w.scenario_text = w.scenario_text.replace("data/hot_water/en12831_3_zero_01_05.csv",
                                              "data/profiles.csv")
    w.write_scenario()
    before = (w.data / "profiles.csv").read_bytes()
    rc, text = _run(binary, w, _run_args(w, w.data))
    _expect(rc, text, 2, ["profiles.csv", "input"], problems, "[same name] ")
    # A hard link and a symbolic link to the classes table in --out.
    for kind in ("hard", "sym"):
        out = w.root / f"out-{kind}"
        out.mkdir()
        (os.link if kind == "hard" else os.symlink)(w.path("classes"), out / "energy.csv")
        rc, text = _run(binary, w, _run_args(w, out))
        _expect(rc, text, 2, ["ewh_classes.csv", "input"], problems, f"[{kind} link] ")
    # A sweep whose output folder holds its base scenario under an output's name.
    sw = _sweep(w, '[axes]\n"run.seed" = [1, 2]\n')
    out = w.root / "sweep-out"
    out.mkdir()
    os.link(w.scenario, out / "cases.csv")
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", str(out), "-q"])
    _expect(rc, text, 2, ["scenario.toml", "input"], problems, "[sweep] ")
    if (w.data / "profiles.csv").read_bytes() != before or \
            w.path("classes").stat().st_nlink != 2:
        problems.append("an input was changed")
    return problems


def special_lock_and_leftovers(binary, w):
    import fcntl
    problems = []
    out = w.root / "out"
    out.mkdir()
    dead = _dead_pid()
    (out / f".ewhflex-staging-{dead}").mkdir()
    (out / f".ewhflex-staging-{dead}" / "profiles.csv").write_text("half")
    (out / f".profiles.csv.tmp-{dead}").write_text("half")
    with open(out / ".ewhflex.lock", "w") as lock:  # another process holds the folder
        fcntl.flock(lock, fcntl.LOCK_EX)
        rc, text = _run(binary, w, _run_args(w, out))
        _expect(rc, text, 2, ["in use by another ewhflex process"], problems, "[locked] ")
        if (out / "profiles.csv").exists():
            problems.append("[locked] wrote into a locked folder")
    rc, text = _run(binary, w, _run_args(w, out))
    _expect(rc, text, 0, [], problems, "[after] ")
    left = sorted(n for n in os.listdir(out) if n.startswith("."))
    if left:
        problems.append(f"leftovers not cleaned: {left}")
    if not (out / "manifest.json").is_file():
        problems.append("no manifest.json")
    # Two runs at once on one folder: one wins, the other is refused; no mix.
    procs = [subprocess.Popen([binary, *_run_args(w, w.root / "both", "--seed", str(seed))],
                              cwd=w.root, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
             for seed in (1, 2)]
    codes = sorted(p.wait() for p in procs)
    if codes not in ([0, 0], [0, 2]):
        problems.append(f"two runs on one folder exited {codes}")
    manifest = json.loads((w.root / "both" / "manifest.json").read_text())
    for entry in manifest["files"]:
        data = (w.root / "both" / entry["name"]).read_bytes()
        if hashlib.sha256(data).hexdigest() != entry["sha256"]:
            problems.append(f"two runs left a mix: {entry['name']} does not match the manifest")
    return problems


def special_sweep_stale_and_labels(binary, w):
    problems = []
    sw = _sweep(w, '[axes]\n"run.seed" = [1, 2]\n')
    out = w.root / "sweep"
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", str(out), "-q", "--seed", "5", *EXTRA_ARGS])
    _expect(rc, text, 0, [], problems, "[--seed 5] ")
    cases = (out / "cases.csv").read_text() if rc == 0 else ""
    if cases != "case,run.seed\n0,5\n1,5\n":
        problems.append(f"labels are not the values that ran: {cases!r}")
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", str(out), "-q", "--seed", "5", *EXTRA_ARGS])
    _expect(rc, text, 0, [], problems, "[rerun] ")
    # Edit installed_mw of Sicily (areas.csv line 8): the rerun must not say "already done".
    lines = w.path("areas").read_text().splitlines(keepends=True)
    lines[7] = lines[7].replace("934.76", "934.77")
    w.path("areas").write_text("".join(lines))
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", str(out), "--seed", "5", *EXTRA_ARGS])
    _expect(rc, text, 2, ["different sweep definition"], problems, "[areas.csv edited] ")
    # A case folder whose file was damaged is run again, not read.
    out2 = w.root / "sweep2"
    _run(binary, w, ["sweep", str(sw), "--out", str(out2), "-q", *EXTRA_ARGS])
    good = (out2 / "profiles.csv").read_bytes()
    (out2 / "cases" / "0001" / "profiles.csv").write_text("half-written")
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", str(out2), *EXTRA_ARGS])
    _expect(rc, text, 0, ["case 2/2 done"], problems, "[damaged case] ")
    if (out2 / "profiles.csv").read_bytes() != good:
        problems.append("the resumed sweep differs from the whole one")
    return problems


def special_sweep_sizes_and_lines(binary, w):
    problems = []
    axes = "".join(f'"{k}" = [{", ".join(str(i + 1) for i in range(256))}]\n'
                   for k in ("run.seed", "run.warmup_days", "run.measured_days",
                             "room.cooled_share", "thermal.deadband_c", "demand.daily_volume_l",
                             "run.replicas", "run.heaters"))
    rc, text = _run(binary, w, ["sweep", str(_sweep(w, "[axes]\n" + axes)), "--out", "o"],
                    timeout=30)
    _expect(rc, text, 2, ["sweep.toml", "more than the limit of 10000"], problems, "[2^64] ")
    sw = _sweep(w, '[axes]\n"thermal.deadband_c" = [5.0,\n  1.0000001e3]\n')
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", "o2"])
    _expect(rc, text, 2, ["sweep.toml:4:3", "case 1", "1000.0001", "0.1 to 20"], problems,
            "[bad axis value] ")
    rc, text = _run(binary, w, ["sweep", str(_sweep(w, '[axes]\n"run.seed" = [1]\n')),
                                "--out", str(w.scenario)])
    _expect(rc, text, 2, ["scenario.toml", "not a directory"], problems, "[--out a file] ")
    rc, text = _run(binary, w, ["sweep", str(_sweep(w, '[axes]\n"run.seed" = [1]\n')),
                                "--out", "/proc/ewhflex-out"])
    _expect(rc, text, 2, ["/proc/ewhflex-out"], problems, "[--out under /proc] ")
    return problems


def special_bad_paths(binary, w):
    problems = []
    rc, text = _run(binary, w, ["run", str(w.scenario), "--out", "/proc/ewhflex", "-q"])
    _expect(rc, text, 2, ["/proc/ewhflex", "expected a writable folder"], problems, "[/proc] ")
    out = os.fsencode(str(w.root)) + b"/out-\xff"
    p = subprocess.run([os.fsencode(binary), b"run", os.fsencode(str(w.scenario)), b"--out", out,
                        b"-q"], capture_output=True, timeout=TIMEOUT_S)
    _expect(p.returncode, (p.stdout + p.stderr).decode(errors="replace"), 2,
            ["--out", "UTF-8"], problems, "[not UTF-8] ")
    os.mkfifo(w.data / "fifo.csv")
    w.scenario_text = w.scenario_text.replace("data/areas.csv", "data/fifo.csv")
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "o"), timeout=30)
    _expect(rc, text, 2, ["fifo.csv", "FIFO"], problems, "[FIFO] ")
    os.symlink("loop2.csv", w.data / "loop1.csv")
    os.symlink("loop1.csv", w.data / "loop2.csv")
    w.scenario_text = w.scenario_text.replace("data/fifo.csv", "data/loop1.csv")
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "o"))
    _expect(rc, text, 2, ["loop1.csv", "loop"], problems, "[symlink loop] ")
    return problems


def special_nesting_and_sizes(binary, w):
    problems = []
    for label, text_ in (("dotted key", "[run]\n" + "a." * 200000 + "a = 1\n"),
                         ("arrays", "x = " + "[" * 100000 + "]" * 100000 + "\n"),
                         ("inline tables", "x = " + "{a = " * 100000 + "1" + "}" * 100000 + "\n")):
        w.scenario.write_text(text_)
        rc, out = _run(binary, w, _run_args(w, w.root / "o"))
        _expect(rc, out, 2, ["scenario.toml:", "deeper than"], problems, f"[{label}] ")
    w.write_scenario()
    big = "x" * (10 << 20)  # a 10 MB cell: the message quotes an excerpt
    lines = w.path("areas").read_text().splitlines(keepends=True)
    lines[7] = "Sicily," + big + ",84,6,5,3,0\n"
    w.path("areas").write_text("".join(lines))
    rc, out = _run(binary, w, _run_args(w, w.root / "o"))
    _expect(rc, out, 2, ["areas.csv:8:2", "bytes in all", "not a number"], problems, "[10 MB cell] ")
    if len(out) > 2000:
        problems.append(f"message of {len(out)} bytes")
    return problems


def special_messages(binary, w):
    problems = []
    rc, text = _run(binary, w, ["--version"])
    _expect(rc, text, 0, [], problems, "[--version] ")
    if not text.startswith("ewhflex "):
        problems.append(f"--version printed {text!r}")
    w.scenario_text = w.scenario_text.replace("cooled_share = 0.30", "cooled_share = 1.0000001")
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "o"))
    _expect(rc, text, 2, ["scenario.toml:", "1.0000001 is out of range", "0 to 1"], problems,
            "[exact number] ")
    w.scenario_text = w.scenario_text.replace("cooled_share = 1.0000001", "cooled_share = 0.3")
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "o", "--heaters", "abc\x01"))
    _expect(rc, text, 2, ["--heaters:", "'abc\\x01'", "not a whole number", "expected 1 to"],
            problems, "[--heaters abc] ")
    rc, text = _run(binary, w, ["run", str(w.scenario), "--out", str(w.root / "o2"), "-q",
                                "--no-plots", "--threads", "1024"])
    _expect(rc, text, 0, [], problems, "[--threads 1024] ")
    if rc == 0:
        run = json.loads((w.root / "o2" / "run.json").read_text())
        if run["threads"] > (os.cpu_count() or 1) or run["threads_requested"] != 1024:
            problems.append(f"run.json threads {run['threads']} of {run['threads_requested']}")
    return problems


def special_memory(binary, w):
    problems = []
    rows = "".join(f"c{i},model,80,1.2,1.35,65,20,{100 / 300!r}\n" for i in range(300))
    lines = w.path("classes").read_text().splitlines(keepends=True)
    w.path("classes").write_text("".join(lines[:11]) + rows)
    w.scenario_text = (w.scenario_text.replace("heaters = 64", "heaters = 64000\nreplicas = 1000")
                       .replace("months = [2, 8]", "months = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]"))
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "o"), timeout=60)
    _expect(rc, text, 2, ["scenario.toml", "GiB of memory", "MemAvailable"], problems)
    if (w.root / "o").exists():
        problems.append("--out created although the run was refused")
    return problems


def special_commands_and_activation(binary, w):
    problems = []
    rc, text = _run(binary, w, ["runn", str(w.scenario), "--out", "o"])
    _expect(rc, text, 2, ["unknown command 'runn'", "did you mean 'run'"], problems, "[runn] ")
    rc, text = _run(binary, w, ["runn"])  # the unknown command alone on the line
    _expect(rc, text, 2, ["unknown command 'runn'", "did you mean 'run'"], problems,
            "[runn alone] ")
    os.symlink("missing-target", w.root / "dangling")
    rc, text = _run(binary, w, _run_args(w, w.root / "dangling"))
    _expect(rc, text, 2, ["dangling", "dangling symbolic link", "missing-target"], problems,
            "[--out a dangling link] ")
    if os.path.lexists(w.root / "missing-target"):
        problems.append("[--out a dangling link] the link's target was created")
    rc, text = _run(binary, w, ["info"], env={"EWHFLEX_ARCH": "avx9"})
    _expect(rc, text, 0, [], problems, "[info] ")
    if text.count("EWHFLEX_ARCH:") != 1:
        problems.append(f"[info] EWHFLEX_ARCH: not named exactly once: {text.strip()[-300:]}")
    # activation.start_step_min = 0 beside start_min: "0 = use the start_min list".
    w.scenario_text += ("\n[activation]\nstart_min = [1020]\nstart_step_min = 0\n"
                        "windows_min = [60]\nhorizon_min = 60\n")
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "act"))
    _expect(rc, text, 0, [], problems, "[start_step_min = 0] ")
    sw = _sweep(w, '[axes]\n"activation.start_step_min" = [0]\n"run.seed" = [1, 2]\n')
    rc, text = _run(binary, w, ["sweep", str(sw), "--out", "act-sweep", "-q", *EXTRA_ARGS])
    _expect(rc, text, 0, [], problems, "[sweep axis start_step_min = [0]] ")
    w.scenario_text = w.scenario_text.replace("start_step_min = 0", "start_step_min = 60")
    w.write_scenario()
    rc, text = _run(binary, w, _run_args(w, w.root / "act2"))
    _expect(rc, text, 2, ["start_step_min = 60", "not both"], problems, "[start_step_min = 60] ")
    return problems


def special_figures_and_sweep_outputs(binary, w):
    problems = []
    out = w.root / "out"
    out.mkdir()
    (out / "figures").write_text("a file, not the figures folder\n")
    for args, label in ((["run", str(w.scenario)], "run"), (["run", str(w.scenario), "-q"], "run -q"),
                        (["sweep", str(_sweep(w, '[axes]\n"run.seed" = [1, 2]\n'))], "sweep")):
        start = time.monotonic()
        rc, text = _run(binary, w, [*args, "--out", str(out), "--threads", "2"])
        _expect(rc, text, 2, ["figures", "not a folder", "--no-plots"], problems, f"[{label}] ")
        if sorted(os.listdir(out)) != ["figures"]:
            problems.append(f"[{label}] wrote {sorted(os.listdir(out))} before refusing")
    # A figures folder without write permission (as root, the run is made as nobody, for whom
    # the permission bits count).
    ro = w.root / "ro-out"
    (ro / "figures").mkdir(parents=True)
    os.chmod(ro, 0o777)
    os.chmod(ro / "figures", 0o555)
    as_user = []
    if os.geteuid() == 0:
        as_user = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]
        for folder in (w.root, *w.root.parents):
            if folder == Path("/tmp") or folder == Path("/"):
                break
            os.chmod(folder, os.stat(folder).st_mode | 0o055)
    if not as_user or shutil.which(as_user[0]):
        # The data folder beside the program may lie where that user cannot read (a clone in
        # a private folder): the run reads the workspace's copy, with the scenarios it needs.
        (w.data / "scenarios").mkdir(exist_ok=True)
        shutil.copy(DEFAULT_DATA / "scenarios" / "paper.toml", w.data / "scenarios")
        for folder, _, files in os.walk(w.data):
            os.chmod(folder, 0o755)
            for f in files:
                os.chmod(Path(folder) / f, 0o644)
        p = subprocess.run([*as_user, binary, "run", str(w.scenario), "--out", str(ro), "-q",
                            "--data-dir", str(w.data)],
                           cwd=w.root, capture_output=True, timeout=TIMEOUT_S)
        _expect(p.returncode, (p.stdout + p.stderr).decode(errors="replace"), 2,
                ["figures", "cannot be written", "--no-plots"], problems, "[read-only figures] ")
        if sorted(os.listdir(ro)) != ["figures"]:
            problems.append(f"[read-only figures] wrote {sorted(os.listdir(ro))} before refusing")
    # A sweep's --out holding a folder where a combined table goes: refused before anything,
    # sweep.json included, is written, and the message says so.
    sw_out = w.root / "sweep-out"
    (sw_out / "profiles.csv").mkdir(parents=True)
    rc, text = _run(binary, w, ["sweep", str(_sweep(w, '[axes]\n"run.seed" = [1, 2]\n')),
                                "--out", str(sw_out), *EXTRA_ARGS])
    _expect(rc, text, 2, ["profiles.csv", "is a folder", "nothing was written"], problems,
            "[sweep, folder profiles.csv] ")
    if sorted(os.listdir(sw_out)) != ["profiles.csv"]:
        problems.append(f"[sweep] wrote {sorted(os.listdir(sw_out))} although refused")
    # An error in the sweep's base scenario is reported at its line and column there.
    w.scenario_text = w.scenario_text.replace("cooled_share = 0.30", "cooled_share = 2.5")
    w.write_scenario()
    rc, text = _run(binary, w, ["sweep", str(_sweep(w, '[axes]\n"run.seed" = [1, 2]\n')),
                                "--out", "o", *EXTRA_ARGS])
    line = T("room", "cooled_share")
    _expect(rc, text, 2, [f"{SC}:{line}:16:", "cooled_share = 2.5", "case 0"], problems,
            "[base scenario] ")
    return problems


SPECIAL = [
    ("shell: quotes and injection in --out (run and sweep), figures drawn", special_shell),
    ("output is an input: same name, hard link, symlink, sweep", special_output_is_input),
    ("output folder: lock, leftovers of a dead run, two runs at once", special_lock_and_leftovers),
    ("sweep: labels after --seed, stale data refused, damaged case rerun",
     special_sweep_stale_and_labels),
    ("sweep: 2^64 cases, line of a bad axis value, --out a file or under /proc",
     special_sweep_sizes_and_lines),
    ("paths: /proc, not UTF-8, FIFO, symlink loop", special_bad_paths),
    ("TOML nesting 10^5 deep, a 10 MB cell", special_nesting_and_sizes),
    ("messages: --version, exact numbers, escaped option values, threads in run.json",
     special_messages),
    ("memory: 300 classes x 12 months x 1000 replicas refused up front", special_memory),
    ("commands: unknown command, dangling --out, info's EWHFLEX_ARCH, start_step_min = 0",
     special_commands_and_activation),
    ("figures and sweep outputs: a file named figures, a folder profiles.csv, base line",
     special_figures_and_sweep_outputs),
]


def run_special(binary: str, data: Path, name: str, fn) -> Result:
    start = time.monotonic()
    case = Case(name, "special", [])
    with tempfile.TemporaryDirectory(prefix="ewhflex-cli-special-") as tmp:
        w = Workspace(Path(tmp), data)
        w.write_scenario()
        try:
            problems = fn(binary, w)
        except Exception as e:
            problems = [f"test setup failed: {type(e).__name__}: {e}"]
    return Result(case, not problems, problems, "", time.monotonic() - start)


def print_markdown():
    group = None
    for c in CASES:
        if c.group != group:
            group = c.group
            print(f"\n**{group}**\n\n| case | exit | message must contain |\n|---|---|---|")
        words = ", ".join("`" + k.replace("|", "` or `") + "`" for k in c.expect) or "-"
        note = f" ({c.note})" if c.note else ""
        print(f"| {c.name}{note} | {c.rc} | {words} |")
    print("\n**special** (several runs each; see the functions special_*)\n")
    for name, fn in SPECIAL:
        print(f"* {name} (`{fn.__name__}`)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("binary")
    ap.add_argument("data", nargs="?", default=str(DEFAULT_DATA))
    ap.add_argument("-k", default="", help="run only cases whose name contains this")
    ap.add_argument("-j", type=int, default=2, help="parallel cases (default 2)")
    ap.add_argument("-v", action="store_true", help="print the message of every case")
    ap.add_argument("--markdown", action="store_true",
                    help="print the table as Markdown (for docs/robustness.md) and exit")
    a = ap.parse_args()
    if a.markdown:
        print_markdown()
        return 0
    binary = str(Path(a.binary).resolve())
    data = Path(a.data).resolve()

    names = [c.name for c in CASES]
    dups = {n for n in names if names.count(n) > 1}
    if dups:
        sys.exit(f"bad_inputs.py: duplicate case names {sorted(dups)}")
    cases = [c for c in CASES if a.k.lower() in c.name.lower()]
    help_text = subprocess.run([binary, "run", "--help"], capture_output=True).stdout
    if b"--no-plots" in help_text:
        EXTRA_ARGS.append("--no-plots")  # figures are not part of the contract under test
    baseline = make_baseline(binary, data)
    start = time.monotonic()
    specials = [(n, f) for n, f in SPECIAL if a.k.lower() in n.lower()]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.j)) as pool:
        results = list(pool.map(lambda c: run_case(binary, data, baseline, c), cases))
        results += list(pool.map(lambda s: run_special(binary, data, *s), specials))
    failed = 0
    group = None
    for r in results:
        if r.case.group != group:
            group = r.case.group
            print(f"-- {group}")
        status = "ok  " if r.ok else "FAIL"
        print(f"{status} {r.case.name} ({r.seconds:.2f} s)")
        if not r.ok:
            failed += 1
            for problem in r.problems:
                print(f"       {problem}")
        if not r.ok or a.v:
            first = r.stderr.strip().splitlines()
            if first:
                print(f"       stderr: {first[0][:400]}")
    must_pass = sum(1 for c in cases if c.rc == 0)
    print(f"\n{len(results) - failed}/{len(results)} cases pass "
          f"({len(cases) - must_pass} bad inputs, {must_pass} must-pass inputs, "
          f"{len(specials)} multi-run cases), "
          f"{failed} fail, {time.monotonic() - start:.1f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
