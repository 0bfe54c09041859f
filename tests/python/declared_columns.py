"""The engine's declaration of the output tables' columns (engine/output/table_columns.hpp, through
ewhflex._ewhflex.output_columns) against what the Python package makes of a run's tables."""

from ewhflex import _ewhflex
from ewhflex._result import _DIM_NAMES, _GROUP_OF_TABLE

DECLARED = _ewhflex.output_columns()


def check_tables_are_declared(result, tables):
    """Each of `tables` of a run has the declared columns in their order, its key columns in
    front, and every column in its group's Dataset (as a variable, or a coordinate named by
    _DIM_NAMES) carries the declared unit, and none where the declaration has none; each
    value column is a variable over (some of) the key columns, and only they are dimensions."""
    datasets = {g: result.to_xarray(g) for g in result.groups}
    for table in tables:
        columns = DECLARED[table]
        assert list(result.table(table).columns) == [c["name"] for c in columns], table
        keys = [c["key"] for c in columns]
        assert keys == sorted(keys, reverse=True), table  # the keys in front
        ds = datasets[_GROUP_OF_TABLE.get(table, "run")]
        dims = tuple(_DIM_NAMES.get(c["name"], c["name"]) for c in columns if c["key"])
        for c in columns:
            name = _DIM_NAMES.get(c["name"], c["name"])
            assert ds[name].attrs.get("units") == c["unit"], (table, c["name"])
            # a value column is a variable over the table's keys (alpha_per_h over fewer: one
            # value a day), never a dimension
            if not c["key"]:
                assert name not in ds.dims and set(ds[name].dims) <= set(dims), (
                    table, c["name"], ds[name].dims)
