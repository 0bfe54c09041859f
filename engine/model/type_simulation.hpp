// One sub-aggregate type's simulation, or a range of its heater blocks, under its condition
// list (condition_list.hpp), and the tallies it gives the run: per (month, kind) for the full
// sample and each replica, and the event tallies.
#pragma once

#include <atomic>
#include <vector>

#include "activation.hpp"
#include "condition_tallies.hpp"
#include "draw_model.hpp"
#include "inputs.hpp"
#include "kernel_table.hpp"
#include "replica_tallies.hpp"
#include "set_points.hpp"
#include "simulation.hpp"
#include "subaggregate_types.hpp"

namespace ewhflex {

struct Scenario;

struct TypeTallies {
    ConditionTallies total;                    // one type x months
    std::vector<ConditionTallies> replicas;    // per replica, the same shape
    ReplicaTallies<EventTally> event_replica;  // events month-major, as in condition_list()
};

TypeTallies simulate_type(const Scenario& s, const Inputs& in, const SubaggregateType& type,
                          const SetPointTable& set_points, const std::vector<EventSpec>& events,
                          const DrawModel& draws, const kernels::Kernel& kernel, BlockRange blocks,
                          const std::atomic<bool>* cancel);

}  // namespace ewhflex
