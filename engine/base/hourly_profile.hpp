// One value per hour of a day (0 = 00:00-00:59): the ambient temperatures and the hourly
// hot-water shares of the inputs, and what the draws are drawn from.
#pragma once

#include <array>

namespace ewhflex {

using HourlyProfile = std::array<double, 24>;

}  // namespace ewhflex
