// What the virtual battery (docs/model.md §22) needs of a base condition's heater states in
// the measured minutes, as exact integer tallies: per minute, the heaters that may still be
// switched on (T < T_max) and the heaters on that may not be switched off (T <= T_lo); at
// each hour's start, the heat room below T_max and the heat above T_lo summed over heaters,
// each heater block's sum rounded to micro-kelvin (fixed point, so that blocks, threads and
// ranks add in any order and give the same bits); and, for the refined battery, the same sums
// with each heater's margin capped at every point of a kelvin ladder (each heater's margin in
// whole micro-kelvin, so these sums are exact integers).
#pragma once

#include <array>
#include <cstdint>

#include "heater_block.hpp"
#include "switch_limits.hpp"

namespace ewhflex {

// The micro-kelvin of the fixed-point temperature sums.
inline constexpr double BATTERY_UNITS_PER_K = 1e6;

// The refined battery's ladder (docs/model.md §22): caps of 1, 2, ..., 32 K on a heater's
// margin. Margins of more than 32 K (a tank emptied far below the comfort limit) are rare;
// the refined battery counts 32 K of them.
inline constexpr int BATTERY_LADDER_STEPS = 32;
using BatteryLadder = std::array<std::int64_t, BATTERY_LADDER_STEPS>;

struct BatteryTally {
    // Summed over heaters and measured days, per minute of the day at its start.
    std::array<std::int64_t, kernels::MINUTES_PER_DAY> chargeable{};  // #{T < T_max}
    std::array<std::int64_t, kernels::MINUTES_PER_DAY> sheddable{};   // #{on, T <= T_lo}
    // At each hour's start: sum of (T_max - T)+ and of (T - T_lo)+, in BATTERY_UNITS_PER_K.
    std::array<std::int64_t, kernels::HOURS_PER_DAY> room_below_max{};
    std::array<std::int64_t, kernels::HOURS_PER_DAY> heat_above_lo{};
    // At each hour's start, for the ladder's caps x_j = (j + 1) K: sum of min(m, x_j) for the
    // margins m = (T_max - T)+ and m = (T - T_lo)+, each rounded to BATTERY_UNITS_PER_K.
    std::array<BatteryLadder, kernels::HOURS_PER_DAY> room_capped{};
    std::array<BatteryLadder, kernels::HOURS_PER_DAY> above_capped{};

    void add(const BatteryTally& other);
    // Every count in one fixed order, e.g. to pack the tally into a message and back.
    template <typename Visit>
    void for_each_count(Visit visit) {
        for (auto* counts : {&chargeable, &sheddable})
            for (std::int64_t& v : *counts) visit(v);
        for (auto* sums : {&room_below_max, &heat_above_lo})
            for (std::int64_t& v : *sums) visit(v);
        for (auto* ladders : {&room_capped, &above_capped})
            for (BatteryLadder& ladder : *ladders)
                for (std::int64_t& v : ladder) visit(v);
    }
};

// One heater block's counts of the states at the start of measured minutes, in small
// integers, added to a tally at the end of the block: the kernels count the heaters within
// the switching limits every minute (kernels::SwitchCounts), the heat sums are formed here at
// each hour's start.
class BlockBatteryCounts {
  public:
    void clear();
    // Where a kernel call adds this block's minute counts under `limits`.
    kernels::SwitchCounts switch_counts(SwitchLimits limits);
    // The heat sums of `active` heaters at the start of `hour`.
    void count_hour_start(int hour, const kernels::ThermalBlock& state, int active,
                          SwitchLimits limits);
    void add_to(BatteryTally& tally) const;

  private:
    std::array<std::int32_t, kernels::MINUTES_PER_DAY> chargeable_{}, sheddable_{};
    std::array<std::int64_t, kernels::HOURS_PER_DAY> room_below_max_{}, heat_above_lo_{};
    std::array<BatteryLadder, kernels::HOURS_PER_DAY> room_capped_{}, above_capped_{};
};

}  // namespace ewhflex
