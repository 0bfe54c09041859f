// The conditions one sub-aggregate type's simulation steps (docs/model.md §5, §8, §19): for
// every month, one schedule per constant kind and one per event, built from the kinds of
// condition_kinds.hpp. Schedules that hold the same set-point are the same stepped condition
// (same households, same parameters, so the same bits): a min-OC clamped to the base
// set-point is the base-OC itself, stepped once, and an event that holds it deviates by zero.
#pragma once

#include <vector>

#include "activation.hpp"
#include "condition_kinds.hpp"
#include "inputs.hpp"
#include "set_points.hpp"
#include "simulation.hpp"
#include "subaggregate_types.hpp"

namespace ewhflex {

struct Scenario;

struct TypeConditions {
    SimulationSetup setup;
    // The stepped condition (index into setup.conditions) of each (month index, kind).
    std::size_t stepped(std::size_t month, int kind) const {
        return stepped_[month * OPERATING_CONDITIONS + std::size_t(kind)];
    }
    std::vector<std::size_t> stepped_;  // month-major
};

// The events of setup.activation are month-major: (month index, event) in the order of
// `events`, as EventAccumulator expects.
TypeConditions condition_list(const Scenario& s, const Inputs& in, const SubaggregateType& type,
                              const SetPointTable& set_points,
                              const std::vector<EventSpec>& events);

}  // namespace ewhflex
