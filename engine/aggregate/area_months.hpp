// What a run reports per (area, month) (docs/model.md §10 and §16): the condition profiles
// with their standard errors over the replicas, and the flexibility ΔP± of every window and
// start with a Student-t interval from the replicas' spread.
#pragma once

#include <array>
#include <vector>

#include "area_profiles.hpp"
#include "condition_kinds.hpp"
#include "flexibility.hpp"
#include "interval.hpp"

namespace ewhflex {

struct Scenario;

struct AreaMonth {
    std::size_t area;  // index into Scenario::areas
    int month;
    std::array<std::vector<double>, OPERATING_CONDITIONS> profile_mw;     // 1440 minutes each
    std::array<std::vector<double>, OPERATING_CONDITIONS> profile_se_mw;  // standard errors
    // ΔP± per direction, in the order of DIRECTION_KINDS (Direction indexes it).
    std::array<std::vector<FlexPoint>, DIRECTION_KINDS.size()> flex;
};

// Ordered by area, then month. `replicas` are the replicas' own profiles.
std::vector<AreaMonth> area_months(const Scenario& s, const AreaProfiles& full,
                                   const std::vector<AreaProfiles>& replicas,
                                   const Interval& interval);

}  // namespace ewhflex
