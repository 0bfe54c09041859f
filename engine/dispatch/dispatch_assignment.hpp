// Which rank computes which dispatches of a run (docs/scale-out.md, "Dispatches"). A unit is
// every dispatch of one area at one start of one month's measured day: the dispatches of a
// unit share their searches' probes (a shorter window's search starts from the longer ones',
// docs/model.md §20), so a unit is computed whole, by one rank. The units are laid end
// to end in the standalone run's order (month, day, start, area) and cut into one contiguous
// range per rank of nearly equal estimated cost: a rank then builds the fleets of few
// (month, day) pairs and steps them through few starts. The cut depends only on the scenario,
// so every rank computes it alike and no message is needed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dispatch_spec.hpp"

namespace ewhflex {

struct RunTable;

struct DispatchUnit {
    std::size_t month_index;
    int day;  // measured day, 0-based
    int start_min;
    std::size_t area;
    std::vector<std::size_t> specs;  // indices into the run's specs at this start, in order
    std::int64_t cost;               // estimated, in heater-minutes per heater
};

// The units of a run in the standalone order: month, measured day, start (ascending), area.
std::vector<DispatchUnit> dispatch_units(const RunTable& run,
                                         const std::vector<DispatchSpec>& specs);

// The rank of each unit: contiguous ranges in rank order, each unit to the rank whose equal
// share of the total cost holds the unit's midpoint, so that a rank's cost is within one
// unit's of the equal share. A rank may get none (more ranks than units, or a costly unit).
std::vector<int> unit_owners(std::span<const std::int64_t> costs, int ranks);

}  // namespace ewhflex
