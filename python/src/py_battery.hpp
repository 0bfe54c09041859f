// The battery's flat-bid prediction for Python (ewhflex.battery_flat_bid): the engine's own
// battery_flat_bid (battery.hpp) on the battery.csv rows of an area-month, with the
// arguments checked as the package checks its others (py_arguments.hpp).
#pragma once

#include <pybind11/pybind11.h>

namespace ewhflex::python {

void bind_battery(pybind11::module_& m);

}  // namespace ewhflex::python
