// The output tables' column declarations (engine/output/table_columns.hpp) for the Python package:
// its units, dimensions and labels come from them.
#pragma once

#include <pybind11/pybind11.h>

namespace ewhflex::python {

void bind_tables(pybind11::module_& m);

}  // namespace ewhflex::python
