// One Monte Carlo simulation: N heaters of one sub-aggregate type (zone, class), stepped under
// several conditions (months x operating conditions) on the same households and the same
// draws (docs/model.md §5: common random numbers). The draws are generated once per block
// and day and shared by every condition.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "activation.hpp"
#include "battery_tally.hpp"
#include "condition_tally.hpp"
#include "draw_model.hpp"
#include "heater_block.hpp"
#include "kernel_table.hpp"
#include "replica_tallies.hpp"

namespace ewhflex {

struct RunTable;
struct Scenario;

// A condition whose heater states the battery counts (docs/model.md §22): a month's base.
struct BatteryCondition {
    std::size_t condition;  // index into SimulationSetup::conditions
    SwitchLimits limits;
};

struct SimulationSetup {
    std::uint32_t type_id;
    std::vector<kernels::StepParams> conditions;  // the distinct (month, set-point) pairs
    ActivationSetup activation{};                 // no events: none stepped
    std::vector<BatteryCondition> battery{};      // none: nothing counted for a battery
};

// A simulation's tallies: the full sample's per condition, and per replica (replica_tallies.hpp)
// those of every condition, of every event and of every battery condition of the setup (empty
// without them).
struct SimulationResult {
    std::vector<ConditionTally> total;  // per condition of the setup
    ReplicaTallies<ConditionTally> replica;
    ReplicaTallies<EventTally> event_replica{};
    ReplicaTallies<BatteryTally> battery_replica{};
};

// Heater blocks of BLOCK_HEATERS heaters (the last may be partial) that make the N heaters.
long heater_blocks(const RunTable& s);
// Blocks [first, last) of the N heaters: a part of the simulation whose tallies, added to the
// other parts', give the whole simulation's (each block's draws depend on its index only).
struct BlockRange {
    long first;
    long last;
};

// `cancel`, when given, is polled between heater blocks; setting it makes simulate throw
// Cancelled (cancel.hpp). Without a range every block is simulated.
SimulationResult simulate(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                          const kernels::Kernel& kernel, const std::atomic<bool>* cancel = nullptr);
SimulationResult simulate(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                          const kernels::Kernel& kernel, BlockRange blocks,
                          const std::atomic<bool>* cancel = nullptr);

// The replicas a run uses: as many as requested, but no more than there are heater blocks.
int replicas_used(const RunTable& s);
// Heaters in each replica (blocks dealt round-robin).
std::vector<long> replica_heaters(long heaters, int replicas);

}  // namespace ewhflex
