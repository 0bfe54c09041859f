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
        for (int j = 0; j < BATTERY_LADDER_STEPS; ++j) {
            room_capped[h][j] += o.room_capped[h][j];
            above_capped[h][j] += o.above_capped[h][j];
        }
    }
}

namespace {

// A block's sum in fixed point, rounded once to nearest (half up: the sum is not negative;
// a truncating conversion is much cheaper than llround's).
std::int64_t fixed_point(double kelvin) {
    return std::int64_t(kelvin * BATTERY_UNITS_PER_K + 0.5);
}

constexpr std::int64_t UNITS_PER_K = std::int64_t(BATTERY_UNITS_PER_K);

}  // namespace

void BlockBatteryCounts::clear() {
    chargeable_.fill(0);
    sheddable_.fill(0);
    room_below_max_.fill(0);
    heat_above_lo_.fill(0);
    for (auto* ladders : {&room_capped_, &above_capped_})
        for (BatteryLadder& ladder : *ladders) ladder.fill(0);
}

kernels::SwitchCounts BlockBatteryCounts::switch_counts(SwitchLimits limits) {
    return {limits.theta_max, limits.theta_lo, chargeable_.data(), sheddable_.data()};
}

void BlockBatteryCounts::count_hour_start(int hour, const kernels::ThermalBlock& state, int active,
                                          SwitchLimits limits) {
    // Each heater's positive part is formed in float as the controller forms it (docs/model.md
    // §20); the block's sum, in double in lane order, is the same whatever thread runs it.
    // The ladder's sums from a histogram of the margins in whole kelvin (the last bin: 32 K
    // and more): sum of min(m, x_j) = the margins below x_j plus x_j for each margin at or
    // above it. In integers, so exact.
    std::array<std::int64_t, BATTERY_LADDER_STEPS + 1> room_sum{}, room_count{}, above_sum{},
        above_count{};
    double room = 0.0, above = 0.0;
    for (int i = 0; i < active; ++i) {
        const float room_i = std::max(limits.theta_max - state.theta_c[i], 0.0f);
        const float above_i = std::max(state.theta_c[i] - limits.theta_lo, 0.0f);
        room += double(room_i);
        above += double(above_i);
        const std::int64_t r = fixed_point(room_i), a = fixed_point(above_i);
        const auto bin = [](std::int64_t m) {
            return std::size_t(std::min<std::int64_t>(m / UNITS_PER_K, BATTERY_LADDER_STEPS));
        };
        room_sum[bin(r)] += r;
        ++room_count[bin(r)];
        above_sum[bin(a)] += a;
        ++above_count[bin(a)];
    }
    const std::size_t h = std::size_t(hour);
    room_below_max_[h] += fixed_point(room);
    heat_above_lo_[h] += fixed_point(above);
    std::int64_t room_below = 0, above_below = 0;      // margins below the cap
    std::int64_t room_at = active, above_at = active;  // margins at or above it
    for (std::size_t j = 0; j < std::size_t(BATTERY_LADDER_STEPS); ++j) {
        room_below += room_sum[j];
        room_at -= room_count[j];
        above_below += above_sum[j];
        above_at -= above_count[j];
        const std::int64_t cap = std::int64_t(j + 1) * UNITS_PER_K;
        room_capped_[h][j] += room_below + cap * room_at;
        above_capped_[h][j] += above_below + cap * above_at;
    }
}

void BlockBatteryCounts::add_to(BatteryTally& t) const {
    for (int m = 0; m < MINUTES_PER_DAY; ++m) {
        t.chargeable[m] += chargeable_[m];
        t.sheddable[m] += sheddable_[m];
    }
    for (int h = 0; h < HOURS_PER_DAY; ++h) {
        t.room_below_max[h] += room_below_max_[h];
        t.heat_above_lo[h] += heat_above_lo_[h];
        for (int j = 0; j < BATTERY_LADDER_STEPS; ++j) {
            t.room_capped[h][j] += room_capped_[h][j];
            t.above_capped[h][j] += above_capped_[h][j];
        }
    }
}

}  // namespace ewhflex
