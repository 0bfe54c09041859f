// The virtual battery of an area's fleet in one month (docs/model.md §22): a generalized
// battery dx/dt = u - alpha x per hour of the measured day, identified from the base
// condition's heater states, and its prediction of a flat bid held from a start for a window.
#pragma once

#include <array>

#include "heater_block.hpp"

namespace ewhflex {

// One hour of the battery, in MW and MWh of the area.
struct BatteryHour {
    double p_base_mw = 0.0;   // the hour's mean base power
    double u_up_mw = 0.0;     // the smallest, over the hour's minutes, of the up power limit
    double u_down_mw = 0.0;   // the same for down
    double e_up_mwh = 0.0;    // heat the tanks can still take at the hour's start
    double e_down_mwh = 0.0;  // heat above the comfort limit at the hour's start
};

struct Battery {
    std::array<BatteryHour, kernels::HOURS_PER_DAY> hours{};
    double alpha_per_h = 0.0;  // leakage: the capacity-weighted mean of 1 / (R C)

    // Power and energy limits of a direction (sign +1 up, -1 down) in hour h.
    double power_limit_mw(int sign, int hour) const;
    double energy_limit_mwh(int sign, int hour) const;
};

// The largest flat bid b (MW) of direction `sign` the battery holds from minute `start_min` of
// the day for `window_min` minutes: b <= u(t) for every minute t of [start, start + window) and
// b (1 - e^{-alpha (t - start)}) / alpha <= e(t) for every minute t of (start, start + window],
// u and e of the hour that holds t (past midnight, the day repeats). Never negative.
double battery_flat_bid(const Battery& b, int sign, int start_min, int window_min);

}  // namespace ewhflex
