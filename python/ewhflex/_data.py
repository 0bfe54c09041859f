"""Where the shipped data and scenarios are: a module of its own so that the package's
modules (_scenario, _run) import it without importing the package's __init__."""

import os

from ._paths import DATA_DIR as _BUILT_DATA_DIR


def data_dir():
    """The folder of the shipped data and scenarios: EWHFLEX_DATA_DIR if set, otherwise the
    one this package was built or installed with."""
    return os.environ.get("EWHFLEX_DATA_DIR") or _BUILT_DATA_DIR
