#include "battery.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ewhflex {

using kernels::HOURS_PER_DAY;
using kernels::MINUTES_PER_DAY;

double Battery::power_limit_mw(int sign, int hour) const {
    const BatteryHour& h = hours[std::size_t(hour)];
    return sign > 0 ? h.u_up_mw : h.u_down_mw;
}

double Battery::energy_limit_mwh(int sign, int hour) const {
    const BatteryHour& h = hours[std::size_t(hour)];
    return sign > 0 ? h.e_up_mwh : h.e_down_mwh;
}

namespace {

int hour_of(int minute) {
    return (minute % MINUTES_PER_DAY) / 60;
}

// The energy a flat bid of 1 MW has stored after `hours` of holding it against the leakage.
double stored_per_mw(double alpha_per_h, double hours) {
    return alpha_per_h > 0.0 ? -std::expm1(-alpha_per_h * hours) / alpha_per_h : hours;
}

}  // namespace

double battery_flat_bid(const Battery& b, int sign, int start_min, int window_min) {
    double bid = std::numeric_limits<double>::infinity();
    for (int t = start_min; t < start_min + window_min; ++t)
        bid = std::min(bid, b.power_limit_mw(sign, hour_of(t)));
    for (int t = start_min + 1; t <= start_min + window_min; ++t)
        bid = std::min(bid, b.energy_limit_mwh(sign, hour_of(t)) /
                                stored_per_mw(b.alpha_per_h, double(t - start_min) / 60.0));
    return std::max(bid, 0.0);
}

}  // namespace ewhflex
