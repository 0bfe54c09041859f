// The integer tallies a simulation returns for one stepped condition and for one activation
// event (docs/model.md §5 and §19). Sums of 0/1 thermostat states and of episode counts are
// exact, so adding blocks in any order, on any number of threads or ranks, gives the same bits.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "heater_block.hpp"

namespace ewhflex {

// The tallies of one condition.
struct ConditionTally {
    // Heaters on during each minute of the day, summed over heaters and measured days.
    std::array<std::int64_t, kernels::MINUTES_PER_DAY> on{};
    std::int64_t episodes = 0;
    std::int64_t cold_episodes = 0;

    void add(const ConditionTally& other);
};

// The tallies of one event, summed over heaters and measured days. Minute t counts from the
// event's start, t = 0 .. length - 1.
struct EventTally {
    std::vector<std::int64_t> base_on, event_on;
    std::int64_t base_episodes = 0, base_cold = 0, event_episodes = 0, event_cold = 0;

    explicit EventTally(int length_min = 0)
        : base_on(std::size_t(length_min), 0), event_on(std::size_t(length_min), 0) {}
    void add(const EventTally& other);
};

}  // namespace ewhflex
