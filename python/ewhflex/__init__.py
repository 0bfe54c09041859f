"""ewhflex: the flexibility of electric water heater fleets (Monte Carlo method of Conte et
al.), with the engine itself inside Python.

    import ewhflex
    r = ewhflex.run(months=[2], set={"room.cooled_share": 0.4})
    r.flexibility            # a pandas DataFrame, the values of flexibility.csv
    r.to_netcdf("run.nc")

See docs/python.md.
"""

from . import _ewhflex
from ._ewhflex import InputError
from ._result import Result, SweepResult
from ._battery import battery_flat_bid
from ._data import data_dir
from ._run import info, run, sweep
from ._scenario import Scenario
from . import plot  # noqa: F401 (ewhflex.plot.draw after import ewhflex)

__all__ = ["InputError", "Result", "Scenario", "SweepResult", "battery_flat_bid", "data_dir",
           "info", "run", "plot", "sweep"]


# The engine looks for its data next to its executable, which here is python3: tell it.
_ewhflex.set_data_dir(data_dir())
