"""Sweep folders: cases.csv, the swept axes, and the peak flexibility of every case."""

import csv
import json
import math
import os
import re
import sys

from ._common import FLEX_OPTIONAL, FLEX_REQUIRED, InputError, SERIES_COLOURS
from ._read import _parse_int, band_present, flex_from_rows, read_csv


CASES_CSV = "cases.csv"
# Axes that only choose which months / areas a case computes: the month and the area are
# already columns of every table, so these never become x-axes of the sensitivity figures.
RUN_AXES = ("run.months", "run.areas")
PER_CASE_AUTO_MAX = 12       # per-case figures by default only up to this many cases
MAX_MARKER_COMBOS = 4        # other-axis combinations one panel may tell apart by marker
MAX_PANEL_SERIES = 12        # months x combinations one panel may hold before faceting
COMBO_MARKERS = ("o", "s", "^", "D")
COMBO_LINESTYLES = ("-", "--", "-.", ":")
# 12 distinguishable colours (matplotlib tab10, black, light blue) when many months are drawn.
MANY_MONTH_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                      "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aec7e8")

RUN_JSON = "run.json"


def load_parameter_labels(case_dir):
    """x labels of the scenario keys, from the "parameters" of a case's run.json (written from
    the engine's one descriptor per parameter). Empty if that run.json is absent or older."""
    try:
        with open(os.path.join(case_dir, RUN_JSON), encoding="utf-8") as f:
            parameters = json.load(f).get("parameters", {})
    except (OSError, ValueError):
        return {}
    labels = {}
    for name, d in parameters.items():
        if isinstance(d, dict) and isinstance(d.get("label"), str):
            unit = d.get("unit") or ""
            labels[name] = d["label"] + (f" [{unit}]" if unit else "")
    return labels


def axis_label(name, labels):
    """x label of a swept parameter: description with unit, then the scenario key."""
    return f"{labels[name]}\n({name})" if name in labels else name


def _looks_like_path(value):
    return ("/" in value or "\\" in value
            or re.search(r"\.(csv|toml|txt|json|tsv|dat)$", value, re.IGNORECASE) is not None)


def _as_number(value):
    try:
        x = float(value)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


class SweepAxis:
    """One swept parameter: its distinct values, x positions and tick labels."""

    def __init__(self, name, raw_values):
        self.name = name
        distinct = list(dict.fromkeys(raw_values))  # order of first appearance = sweep order
        numbers = [_as_number(v) for v in distinct]
        self.numeric = all(n is not None for n in numbers)
        if self.numeric:
            self.values = sorted(distinct, key=_as_number)
            self.pos = {v: _as_number(v) for v in self.values}
            self.labels = {v: f"{_as_number(v):g}" for v in self.values}
        else:
            self.values = distinct
            self.pos = {v: float(i) for i, v in enumerate(distinct)}
            stems = {v: (os.path.splitext(os.path.basename(v.rstrip("/\\")))[0] or v)
                     if _looks_like_path(v) else v for v in distinct}
            if len(set(stems.values())) < len(stems):  # two paths share a stem: show them whole
                stems = {v: v for v in distinct}
            self.labels = stems

    def short(self, value):
        return self.labels.get(value, value)


class SweepCases:
    """cases.csv: case ids in order, axis names, each case's axis values (strings)."""

    def __init__(self, path):
        self.path = path
        if not os.path.isfile(path):
            raise InputError(f"missing input file: {path}")
        with open(path, newline="", encoding="utf-8-sig") as f:
            records = list(csv.reader(f))
        if not records:
            raise InputError(f"{path}: file is empty (no header row)")
        header = [h.strip() for h in records[0]]
        if not header or header[0] != "case":
            raise InputError(f"{path}: the first column must be 'case', found "
                             f"{', '.join(header) or '(nothing)'}")
        self.axes = header[1:]
        if any(not a for a in self.axes):
            raise InputError(f"{path}: empty axis name in the header")
        dup = sorted({a for a in self.axes if self.axes.count(a) > 1})
        if dup:
            raise InputError(f"{path}: axis column(s) listed twice: {', '.join(dup)}")
        clash = [a for a in self.axes if a in FLEX_REQUIRED + FLEX_OPTIONAL + ("case",)]
        if clash:
            raise InputError(f"{path}: axis name(s) clash with table columns: {', '.join(clash)}")
        self.ids, self.values = [], {}
        for ln, rec in enumerate(records[1:], start=2):
            if not rec or all(not x.strip() for x in rec):
                continue
            if len(rec) != len(header):
                raise InputError(f"{path}:{ln}: expected {len(header)} fields "
                                 f"({', '.join(header)}), found {len(rec)}")
            case = _parse_int(rec[0], path, ln, "case")
            if case < 0:
                raise InputError(f"{path}:{ln}: case {case} is negative")
            if case in self.values:
                raise InputError(f"{path}:{ln}: case {case} listed twice")
            self.ids.append(case)
            self.values[case] = [v.strip() for v in rec[1:]]
        if not self.ids:
            raise InputError(f"{path}: no data rows")
        self.axis = {a: SweepAxis(a, [self.values[c][i] for c in self.ids])
                     for i, a in enumerate(self.axes)}
        self.labels = load_parameter_labels(
            os.path.join(os.path.dirname(path), "cases", self.folder(self.ids[0])))

    @staticmethod
    def folder(case):
        return f"{case:04d}"

    def describe(self, case, short=True):
        vals = self.values[case]
        return ", ".join(f"{a} = {self.axis[a].short(v) if short else v}"
                         for a, v in zip(self.axes, vals))

    @property
    def param_axes(self):
        return [a for a in self.axes if a not in RUN_AXES]


def load_sweep_flexibility(path, cases):
    """Combined flexibility.csv -> {case: flex data as load_flexibility}, has_band."""
    required = ("case",) + tuple(cases.axes) + FLEX_REQUIRED
    rows, opt = read_csv(path, required, FLEX_OPTIONAL)
    has_band = band_present(opt)
    by_case = {}
    for ln, r in rows:
        case = _parse_int(r["case"], path, ln, "case")
        if case not in cases.values:
            raise InputError(f"{path}:{ln}: case {case} is not listed in {CASES_CSV}")
        for a, expected in zip(cases.axes, cases.values[case]):
            if r[a].strip() != expected:
                raise InputError(f"{path}:{ln}: case {case}: column '{a}' is {r[a].strip()!r} but "
                                 f"{CASES_CSV} says {expected!r} (tables of different sweeps?)")
        by_case.setdefault(case, []).append((ln, r))
    missing = [c for c in cases.ids if c not in by_case]
    if missing:
        print(f"plot.py: warning: {path}: no rows for case(s) "
              f"{', '.join(map(str, missing[:10]))}{' …' if len(missing) > 10 else ''}",
              file=sys.stderr)
    return {c: flex_from_rows(rs, path, has_band) for c, rs in by_case.items()}, has_band


def peak_of(series):
    """(start, flex, lo, hi) of the largest finite flex (flex_corrected_mw with a band, else
    flex_mw; earliest start on ties), or None."""
    best = None
    for rec in series:
        if math.isfinite(rec[1]) and (best is None or rec[1] > best[1]):
            best = rec
    return best


def sweep_peaks(flex_by_case):
    """-> {area: {(case, direction, month, window): (start, flex, lo, hi)}}"""
    out = {}
    for case, data in flex_by_case.items():
        for area, by_dir in data.items():
            for direction, months in by_dir.items():
                for month, windows in months.items():
                    for window, series in windows.items():
                        p = peak_of(series)
                        if p is not None:
                            out.setdefault(area, {})[(case, direction, month, window)] = p
    return out


def month_colours(months):
    months = sorted(months)
    if len(months) <= len(SERIES_COLOURS) - 1:  # without the weak yellow
        return {m: SERIES_COLOURS[i] for i, m in enumerate(months)}
    return {m: MANY_MONTH_COLOURS[i % len(MANY_MONTH_COLOURS)] for i, m in enumerate(months)}
