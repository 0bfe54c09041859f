"""Figures of ewhflex runs and sweeps, split by what they draw:

  flexibility   the paper's Figs. 3-6 (up / down flexibility against time of day)
  profiles      base, max-OC and min-OC power profiles
  setpoints     T_0^min and min-OC set-points per EWH class
  sensitivity   (sweeps) peak flexibility against each swept parameter
  year          (month sweeps) peak flexibility against month
  events        (with [activation]) activation events
  dispatch      (with [dispatch]) firm MW, dispatched response, product qualification
  battery       (with battery.csv) the virtual battery's envelope, and its flat bid vs the
                firm MW of the dispatches
  cli           the command line (tools/plot.py, python3 -m ewhflex.plot)

draw(result_or_folder, out) is the one call most users need.
"""

import multiprocessing
import os
import tempfile

from ._common import KINDS, InputError
from ._options import DrawOptions

__all__ = ["InputError", "draw"]


def _draw_in_child(args, pipe):
    from ._common import use_agg
    from .cli import draw_folder
    try:
        pipe.send(("ok", draw_folder(use_agg(), args)))
    except InputError as e:
        pipe.send(("input", str(e)))
    except BaseException as e:  # reported to the parent, which raises it
        pipe.send(("error", f"{type(e).__name__}: {e}"))


def draw(source, out=None, *, formats=("png",), only=None, dpi=100.0, workers=None,
         base_setpoint=None, se_multiplier=1.96, per_case=None):
    """Draws the figures of `source` (an ewhflex.Result, a run folder or a sweep folder) into
    `out` (default: FOLDER/figures; required for a Result) and its index.md; returns the
    paths of the figure files written. Drawing happens in child processes (forked, with
    matplotlib's Agg backend), so the caller's matplotlib state is untouched. Bad or missing
    inputs raise ewhflex.plot.InputError (a ValueError)."""
    if hasattr(source, "files") and hasattr(source, "tables"):  # an ewhflex.Result
        if out is None:
            raise ValueError("draw(result, out): out (the figure folder) is required")
        with tempfile.TemporaryDirectory(prefix="ewhflex-plot-") as folder:
            for name, text in source.files.items():
                with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
                    f.write(text)
            return draw(folder, out, formats=formats, only=only, dpi=dpi, workers=workers,
                        base_setpoint=base_setpoint, se_multiplier=se_multiplier,
                        per_case=per_case)
    args = DrawOptions(os.fspath(source), os.fspath(out) if out is not None else None,
                       [formats] if isinstance(formats, str) else list(formats),
                       list(only or KINDS), float(dpi), workers or 0, base_setpoint,
                       se_multiplier, per_case)
    receive, send = multiprocessing.Pipe(duplex=False)
    child = multiprocessing.get_context("fork").Process(target=_draw_in_child, args=(args, send))
    child.start()
    send.close()
    try:
        status, message = receive.recv()
    except EOFError:
        status, message = "error", "the drawing process ended without a result"
    child.join()
    if status == "input":
        raise InputError(message)
    if status == "error":
        raise RuntimeError(f"ewhflex.plot.draw: {message}")
    return message[1]

