"""The virtual battery of a run (battery.csv, docs/model.md §22) as a predictor: the largest
flat bid it holds for any start and window, without a new simulation (docs/battery.md)."""

from . import _ewhflex
from ._result import Result, _input_error

# The columns the prediction reads (battery.csv has more, read by name), and the limits'
# columns of the refined battery that take the place of the SPEC battery's.
_COLUMNS = ("area", "month", "hour", "p_base_mw", "u_up_mw", "u_down_mw", "e_up_mwh",
            "e_down_mwh", "alpha_per_h")
_LIMITS = ("u_up_mw", "u_down_mw", "e_up_mwh", "e_down_mwh")
_MODELS = ("refined", "spec")


def _refined(column):
    """u_up_mw -> u_up_refined_mw: the refined battery's column of a limit."""
    stem, unit = column.rsplit("_", 1)
    return f"{stem}_refined_{unit}"


def battery_flat_bid(battery, area, month, direction, start_min, window_min, model="refined"):
    """The largest flat bid (MW) that the battery of `area` in `month` holds in `direction`
    ("up" or "down") from minute `start_min` of the day (0..1439) for `window_min` minutes
    (1..1440): the bid stays within the power limit of every minute of the window, and the
    energy it stores against the leakage, b (1 - exp(-alpha t)) / alpha after t hours, within
    the energy limit of every minute (docs/model.md §22). Past midnight the day repeats.

    model: "refined" (the default; battery.csv's *_refined_* limits, dispatch.csv's
    battery_refined_mw), which over-promises less, or "spec" (the SPEC's first-order
    battery, dispatch.csv's battery_mw); docs/battery.md says where each is reliable.

    battery: a Result (its battery.csv) or a DataFrame with battery.csv's columns, e.g.
    Result.read(folder).battery. The engine's own battery_flat_bid computes it (the one that
    writes battery_mw and battery_refined_mw into dispatch.csv). Bad arguments raise ewhflex.InputError naming the
    argument."""
    frame = battery.battery if isinstance(battery, Result) and "battery" in battery.tables \
        else battery
    if not hasattr(frame, "columns") or not hasattr(frame, "__getitem__"):
        _input_error("battery=", f"value of type {type(battery).__name__} is not a battery; "
                                 "expected a Result with battery.csv or a DataFrame of its "
                                 "columns")
    if model not in _MODELS:
        _input_error("model=", f"value {model!r} is not a battery model; expected \"refined\" "
                               "or \"spec\"")
    source = {c: _refined(c) if model == "refined" and c in _LIMITS else c for c in _COLUMNS}
    missing = [c for c in source.values() if c not in frame.columns]
    if missing:
        _input_error("battery=", f"has no column(s) {', '.join(missing)}; expected the columns "
                                 "of battery.csv (docs/model.md §22)")
    columns = {c: frame[source[c]].tolist() for c in _COLUMNS}
    return _ewhflex.battery_flat_bid(columns, area, month, direction, start_min, window_min)
