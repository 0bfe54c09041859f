#include "py_battery.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

#include "battery_readback.hpp"
#include "input_error.hpp"
#include "py_arguments.hpp"

namespace ewhflex::python {
namespace py = pybind11;

namespace {

using kernels::HOURS_PER_DAY;
using kernels::MINUTES_PER_DAY;

constexpr const char* BATTERY_ARGUMENT = "battery=";

// A column of the battery's rows (a list from the DataFrame); InputError names it if absent.
py::list column(const py::dict& columns, const char* name) {
    if (!columns.contains(name))
        throw InputError(BATTERY_ARGUMENT, 0, 0,
                         std::string("has no column '") + name +
                             "'; expected the columns of battery.csv (docs/model.md §22)");
    return columns[name].cast<py::list>();
}

// Row `i`'s value of a limit column: a number, finite and not negative.
double limit(const py::list& values, std::size_t i, const char* name) {
    const double x = values[i].cast<double>();
    if (!std::isfinite(x) || x < 0.0)
        throw InputError(BATTERY_ARGUMENT, 0, 0,
                         fmt::format("row {}: column '{}' is {}; expected a finite number not "
                                     "below 0",
                                     i, name, x));
    return x;
}

std::vector<BatteryRow> battery_rows(const py::dict& columns) {
    const py::list area = column(columns, "area"), month = column(columns, "month"),
                   hour = column(columns, "hour"), p_base = column(columns, "p_base_mw"),
                   u_up = column(columns, "u_up_mw"), u_down = column(columns, "u_down_mw"),
                   e_up = column(columns, "e_up_mwh"), e_down = column(columns, "e_down_mwh"),
                   alpha = column(columns, "alpha_per_h");
    std::vector<BatteryRow> rows;
    for (std::size_t i = 0; i < area.size(); ++i) {
        const std::string row = fmt::format("{}row {}: column ", BATTERY_ARGUMENT, i);
        rows.push_back({py::str(area[i]).cast<std::string>(),
                        int(whole_argument(month[i], row + "month", 1, 12)),
                        int(whole_argument(hour[i], row + "hour", 0, HOURS_PER_DAY - 1)),
                        {limit(p_base, i, "p_base_mw"), limit(u_up, i, "u_up_mw"),
                         limit(u_down, i, "u_down_mw"), limit(e_up, i, "e_up_mwh"),
                         limit(e_down, i, "e_down_mwh")},
                        limit(alpha, i, "alpha_per_h")});
    }
    return rows;
}

int direction_sign(const py::handle& direction) {
    if (py::isinstance<py::str>(direction)) {
        const std::string d = direction.cast<std::string>();
        if (d == "up") return +1;
        if (d == "down") return -1;
    }
    throw InputError("direction=", 0, 0,
                     "value " + quote_value(py::repr(direction).cast<std::string>()) +
                         " is not a direction; expected \"up\" or \"down\"");
}

double flat_bid(const py::dict& columns, const py::handle& area, const py::handle& month,
                const py::handle& direction, const py::handle& start_min,
                const py::handle& window_min) {
    if (!py::isinstance<py::str>(area))
        throw InputError("area=", 0, 0,
                         "value " + quote_value(py::repr(area).cast<std::string>()) +
                             " is not an area name; expected a string such as \"Sicily\"");
    const std::string name = area.cast<std::string>();
    const int m = int(whole_argument(month, "month=", 1, 12));
    const int sign = direction_sign(direction);
    const int start = int(whole_argument(start_min, "start_min=", 0, MINUTES_PER_DAY - 1));
    const int window = int(whole_argument(window_min, "window_min=", 1, MINUTES_PER_DAY));
    const std::vector<AreaMonthBattery> batteries =
        assemble_batteries(battery_rows(columns), [](std::size_t i, const std::string& message) {
            throw InputError(BATTERY_ARGUMENT, 0, 0, fmt::format("row {}: {}", i, message));
        });
    std::vector<std::string> areas, months;
    for (const AreaMonthBattery& b : batteries) {
        if (b.area == name && b.month == m) return battery_flat_bid(b.battery, sign, start, window);
        if (b.area == name) months.push_back(std::to_string(b.month));
        if (std::find(areas.begin(), areas.end(), b.area) == areas.end()) areas.push_back(b.area);
    }
    if (months.empty())
        throw InputError("area=", 0, 0,
                         fmt::format("value {} is not an area of the battery; expected one of {}",
                                     quote_value(name), fmt::join(areas, ", ")));
    throw InputError("month=", 0, 0,
                     fmt::format("the battery of {} has no month {}; expected one of {}",
                                 quote_value(name), m, fmt::join(months, ", ")));
}

}  // namespace

void bind_battery(py::module_& m) {
    m.def("battery_flat_bid", &flat_bid, py::arg("columns"), py::arg("area"), py::arg("month"),
          py::arg("direction"), py::arg("start_min"), py::arg("window_min"),
          "The largest flat bid (MW) of the battery whose battery.csv columns are given as "
          "lists, for an area, month, direction, start and window (docs/battery.md).");
}

}  // namespace ewhflex::python
