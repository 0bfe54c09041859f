// One Monte Carlo simulation: N heaters of one sub-aggregate type (zone, class) in one month,
// stepped under the three operating conditions on the same households and draws.
#pragma once

#include <array>
#include <cstdint>

#include "draw_model.hpp"
#include "heater_block.hpp"
#include "kernel_table.hpp"
#include "scenario.hpp"

namespace ewhflex {

enum OperatingCondition { BASE = 0, MAX = 1, MIN = 2 };
inline constexpr int OPERATING_CONDITIONS = 3;
inline constexpr const char* OC_NAMES[OPERATING_CONDITIONS] = {"base", "max", "min"};

struct SimulationSetup {
    std::uint32_t type_id;
    std::array<kernels::StepParams, OPERATING_CONDITIONS> step;  // base, max, min
};

// Integer tallies: sums of 0/1 thermostat states and of episode counts are exact, so adding
// blocks in any order, on any number of threads, gives the same bits.
struct SimulationTally {
    // Heaters on during each minute of the day, summed over heaters and measured days.
    std::array<std::array<std::int64_t, kernels::MINUTES_PER_DAY>, OPERATING_CONDITIONS> on{};
    std::array<std::int64_t, OPERATING_CONDITIONS> episodes{};
    std::array<std::int64_t, OPERATING_CONDITIONS> cold_episodes{};

    void add(const SimulationTally& other);
};

SimulationTally simulate(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                         const kernels::Kernel& kernel);

}  // namespace ewhflex
