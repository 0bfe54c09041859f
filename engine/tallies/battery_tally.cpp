#include "battery_tally.hpp"

#include <algorithm>

namespace ewhflex {

using kernels::HOURS_PER_DAY;
using kernels::MINUTES_PER_DAY;

void BatteryTally::add(const BatteryTally& o) {
    for (int m = 0; m < MINUTES_PER_DAY; ++m) {
        chargeable[m] += o.chargeable[m];
        sheddable[m] += o.sheddable[m];
    }
    for (int h = 0; h < HOURS_PER_DAY; ++h) {
        room_below_max[h] += o.room_below_max[h];
        heat_above_lo[h] += o.heat_above_lo[h];
    }
}

namespace {

// A block's sum in fixed point, rounded once to nearest (half up: the sum is not negative;
// a truncating conversion is much cheaper than llround's).
std::int64_t fixed_point(double kelvin) {
    return std::int64_t(kelvin * BATTERY_UNITS_PER_K + 0.5);
}

}  // namespace

void BlockBatteryCounts::clear() {
    chargeable_.fill(0);
    sheddable_.fill(0);
    room_below_max_.fill(0);
    heat_above_lo_.fill(0);
}

kernels::SwitchCounts BlockBatteryCounts::switch_counts(SwitchLimits limits) {
    return {limits.theta_max, limits.theta_lo, chargeable_.data(), sheddable_.data()};
}

void BlockBatteryCounts::count_hour_start(int hour, const kernels::ThermalBlock& state, int active,
                                          SwitchLimits limits) {
    // Each heater's positive part is formed in float as the controller forms it (docs/model.md
    // §20); the block's sum, in double in lane order, is the same whatever thread runs it.
    double room = 0.0, above = 0.0;
    for (int i = 0; i < active; ++i) {
        room += double(std::max(limits.theta_max - state.theta_c[i], 0.0f));
        above += double(std::max(state.theta_c[i] - limits.theta_lo, 0.0f));
    }
    room_below_max_[std::size_t(hour)] += fixed_point(room);
    heat_above_lo_[std::size_t(hour)] += fixed_point(above);
}

void BlockBatteryCounts::add_to(BatteryTally& t) const {
    for (int m = 0; m < MINUTES_PER_DAY; ++m) {
        t.chargeable[m] += chargeable_[m];
        t.sheddable[m] += sheddable_[m];
    }
    for (int h = 0; h < HOURS_PER_DAY; ++h) {
        t.room_below_max[h] += room_below_max_[h];
        t.heat_above_lo[h] += heat_above_lo_[h];
    }
}

}  // namespace ewhflex
