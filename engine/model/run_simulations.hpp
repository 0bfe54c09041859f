// Scheduling of a run's simulations: the pieces of this process (work_split.hpp: whole types
// when it runs alone, (type, heater-block range) pieces under several ranks), each a type's
// simulation (type_simulation.hpp) or taken from the sweep's cache, run in parallel by TBB
// with, nested, their heater blocks; under several ranks the tallies are summed into rank 0.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "condition_tallies.hpp"
#include "draw_model.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "replica_tallies.hpp"
#include "set_points.hpp"
#include "simulation_cache.hpp"
#include "subaggregate_types.hpp"

namespace ewhflex {

struct Scenario;

// The tallies of every type: full sample and per replica, indexed (type, month, kind).
struct RunTallies {
    ConditionTallies total;
    std::vector<ConditionTallies> replicas;
};

struct SimulationJobs {
    const std::vector<SubaggregateType>& types;
    const SetPointTable& set_points;
    const std::vector<EventSpec>& events;
    const DrawModel& draws;
    const kernels::Kernel& kernel;
    SimulationCache* cache = nullptr;  // used only when the process runs alone
    const std::atomic<bool>* cancel = nullptr;
    int rank = 0, ranks = 1;  // this process among those the run is spread over
    std::function<void(int done, int total)> on_piece_done;
    // Given each type's event tallies (all ranks' summed, on rank 0 only) in type order,
    // whatever order the pieces finished in, so that sums in double do not depend on timing.
    std::function<void(std::size_t type, const ReplicaTallies<EventTally>&)> on_type_events;
};

// On rank 0 (and when alone) the tallies of every block; on the other ranks their own only.
RunTallies run_simulations(const Scenario& s, const Inputs& in, const SimulationJobs& jobs);

}  // namespace ewhflex
