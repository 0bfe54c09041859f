#!/usr/bin/env python3
"""Draw the figures of an ewhflex run or sweep folder: the command line of the ewhflex.plot
package (python/ewhflex/plot), run from the source tree. `python3 tools/plot.py --help` lists
the options; `python3 -m ewhflex.plot` does the same where the package is installed."""

import importlib.util
import os
import sys

# Load ewhflex.plot by itself, as "ewhflex_plot": drawing needs neither the compiled engine
# nor the rest of the package, so the source tree's copy serves before anything is built.
_PACKAGE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "ewhflex",
                        "plot")
_spec = importlib.util.spec_from_file_location(
    "ewhflex_plot", os.path.join(_PACKAGE, "__init__.py"), submodule_search_locations=[_PACKAGE])
_plot = importlib.util.module_from_spec(_spec)
sys.modules["ewhflex_plot"] = _plot
_spec.loader.exec_module(_plot)

from ewhflex_plot.cli import main  # noqa: E402  (after the package is loaded)

if __name__ == "__main__":
    sys.exit(main())
