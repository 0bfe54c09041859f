"""Reading the tidy CSVs of a run (standard library only): checked headers, values and
duplicates, with file and line in every error."""

import csv
import math
import os
import sys

from ._common import DIRECTIONS, FLEX_OPTIONAL, FLEX_REQUIRED, InputError, MONTH_ABBR, MONTH_NAMES, PROFILES_OPTIONAL, PROFILES_REQUIRED, SUBAGG_REQUIRED


def _parse_float(text, path, lineno, col, optional=False):
    text = (text or "").strip()
    if text == "":
        if optional:
            return math.nan
        raise InputError(f"{path}:{lineno}: empty value in column '{col}'")
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{path}:{lineno}: column '{col}': not a number: {text!r}") from None


def _parse_int(text, path, lineno, col):
    value = _parse_float(text, path, lineno, col)
    if not math.isfinite(value) or value != int(value):
        raise InputError(f"{path}:{lineno}: column '{col}': not an integer: {text!r}")
    return int(value)


_MONTH_BY_NAME = {n.lower(): i + 1 for names in (MONTH_NAMES, MONTH_ABBR)
                  for i, n in enumerate(names)}


def _parse_month(text, path, lineno):
    """Month as 1..12; accepts integers or English month names / abbreviations."""
    t = (text or "").strip()
    by_name = _MONTH_BY_NAME.get(t.lower())
    if by_name:
        return by_name
    m = _parse_int(t, path, lineno, "month")
    if not 1 <= m <= 12:
        raise InputError(f"{path}:{lineno}: month {m} is outside 1..12")
    return m


def read_csv(path, required, optional=()):
    """Yield (lineno, row dict) for each data row; check the header first.

    Returns (rows, present_optional) where rows is a list of (lineno, dict).
    """
    if not os.path.isfile(path):
        raise InputError(f"missing input file: {path}")
    with open(path, newline="", encoding="utf-8-sig") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"{path}: file is empty (no header row)") from None
        header = [h.strip() for h in header]
        missing = [c for c in required if c not in header]
        if missing:
            raise InputError(
                f"{path}: missing expected column(s): {', '.join(missing)}\n"
                f"  expected at least: {', '.join(required)}\n"
                f"  found:             {', '.join(header)}")
        index = {c: header.index(c) for c in list(required) + [c for c in optional if c in header]}
        present_optional = tuple(c for c in optional if c in header)
        rows = []
        for lineno, rec in enumerate(reader, start=2):
            if not rec or all(not x.strip() for x in rec):
                continue
            if len(rec) < len(header):
                rec = rec + [""] * (len(header) - len(rec))
            rows.append((lineno, {c: rec[i] for c, i in index.items()}))
    if not rows:
        raise InputError(f"{path}: no data rows")
    return rows, present_optional


def load_flexibility(path):
    """-> {area: {direction: {month: {window: [(start_min, flex, lo, hi), ...]}}}}, has_band"""
    rows, opt = read_csv(path, FLEX_REQUIRED, FLEX_OPTIONAL)
    has_band = band_present(opt)
    return flex_from_rows(rows, path, has_band), has_band


def band_present(optional_columns):
    """Whether a flexibility table has the interval and the bias-corrected estimate it is
    centred on (older tables have the interval alone: it is then not drawn)."""
    return all(c in optional_columns for c in FLEX_OPTIONAL)


def flex_from_rows(rows, path, has_band):
    """(lineno, row) pairs of one run -> {area: {direction: {month: {window: [...]}}}}

    With a band, `flex` is the bias-corrected estimate (flex_corrected_mw), which the band
    contains; without, the paper's estimate flex_mw."""
    data, seen = {}, {}
    for ln, r in rows:
        area = r["area"].strip()
        direction = r["direction"].strip().lower()
        if direction not in DIRECTIONS:
            raise InputError(f"{path}:{ln}: direction must be 'up' or 'down', got {r['direction']!r}")
        month = _parse_month(r["month"], path, ln)
        window = _parse_int(r["window_min"], path, ln, "window_min")
        start = _parse_float(r["start_min"], path, ln, "start_min")
        flex = _parse_float(r["flex_mw"], path, ln, "flex_mw")
        if has_band:
            flex = _parse_float(r["flex_corrected_mw"], path, ln, "flex_corrected_mw",
                                optional=True)
        _parse_float(r["raw_min_mw"], path, ln, "raw_min_mw", optional=True)  # validated, not drawn
        lo = _parse_float(r.get("flex_lo_mw"), path, ln, "flex_lo_mw", optional=True) if has_band else math.nan
        hi = _parse_float(r.get("flex_hi_mw"), path, ln, "flex_hi_mw", optional=True) if has_band else math.nan
        key = (area, direction, month, window, start)
        if key in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} direction={direction} "
                             f"month={month} window_min={window} start_min={start:g} "
                             f"(first at line {seen[key]})")
        seen[key] = ln
        (data.setdefault(area, {}).setdefault(direction, {}).setdefault(month, {})
             .setdefault(window, []).append((start, flex, lo, hi)))
    for area in data.values():
        for months in area.values():
            for windows in months.values():
                for series in windows.values():
                    series.sort()
    return data


def load_profiles(path):
    """-> {area: {month: {'minute': [...], 'base': [...], ...}}}, present SE columns"""
    rows, opt = read_csv(path, PROFILES_REQUIRED, PROFILES_OPTIONAL)
    tmp, seen = {}, {}
    for ln, r in rows:
        area = r["area"].strip()
        month = _parse_month(r["month"], path, ln)
        minute = _parse_float(r["minute"], path, ln, "minute")
        vals = [_parse_float(r[c], path, ln, c) for c in ("base_mw", "max_mw", "min_mw")]
        ses = [_parse_float(r[c], path, ln, c, optional=True) if c in opt else math.nan
               for c in PROFILES_OPTIONAL]
        key = (area, month, minute)
        if key in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} month={month} "
                             f"minute={minute:g} (first at line {seen[key]})")
        seen[key] = ln
        tmp.setdefault(area, {}).setdefault(month, []).append((minute, *vals, *ses))
    data = {}
    for area, months in tmp.items():
        for month, recs in months.items():
            recs.sort()
            cols = list(zip(*recs))
            data.setdefault(area, {})[month] = {
                "minute": cols[0], "base": cols[1], "max": cols[2], "min": cols[3],
                "base_se": cols[4], "max_se": cols[5], "min_se": cols[6],
            }
            if len(recs) != 1440:
                print(f"plot.py: warning: {path}: area {area!r} month {month} has "
                      f"{len(recs)} rows (expected 1440)", file=sys.stderr)
    return data, opt


def load_subaggregates(path):
    """-> {area: {zone: {class: {month: (t0min, tsp_unclamped, tsp_used)}}}}"""
    rows, _ = read_csv(path, SUBAGG_REQUIRED)
    data, seen = {}, {}
    for ln, r in rows:
        area, zone, cls = r["area"].strip(), r["zone"].strip(), r["class"].strip()
        month = _parse_month(r["month"], path, ln)
        _parse_float(r["nominal_mw"], path, ln, "nominal_mw", optional=True)  # validated, not drawn
        vals = tuple(_parse_float(r[c], path, ln, c, optional=True)
                     for c in ("t0min_c", "tsp_min_unclamped_c", "tsp_min_c"))
        key = (area, zone, cls, month)
        if key in seen:
            raise InputError(f"{path}:{ln}: duplicate row for area={area!r} zone={zone!r} "
                             f"class={cls!r} month={month} (first at line {seen[key]})")
        seen[key] = ln
        data.setdefault(area, {}).setdefault(zone, {}).setdefault(cls, {})[month] = vals
    return data
