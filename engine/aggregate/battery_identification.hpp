// The virtual battery of every (area, month) of a run (docs/model.md §22), identified from the
// base condition's heater states (battery_tally.hpp): for the full sample and, the same way,
// for each replica's heaters, whose spread gives the 95 % intervals; the SPEC's first-order
// battery and the refined one beside it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "area_profiles.hpp"
#include "battery.hpp"
#include "condition_tallies.hpp"
#include "inputs.hpp"
#include "interval.hpp"
#include "subaggregate_types.hpp"

namespace ewhflex {

struct Scenario;

struct AreaBattery {
    std::size_t area;  // index into Scenario::areas
    int month;
    Battery value;   // the full sample's
    Battery lo, hi;  // 95 % interval of each hourly figure, centred on the value
    // The refined battery (per-heater minima of what each heater holds), the same way.
    Battery refined, refined_lo, refined_hi;
};

// One sample of the run's heaters: its tallies, its base profiles and heaters x measured days.
struct HeaterSample {
    const ConditionTallies& tallies;
    const AreaProfiles& profiles;
    double samples;
};

// Ordered by area, then month.
std::vector<AreaBattery> area_batteries(const Scenario& s, const Inputs& in,
                                        const std::vector<SubaggregateType>& types,
                                        const Eigen::MatrixXd& nominal_mw, const HeaterSample& full,
                                        const std::vector<HeaterSample>& replicas,
                                        const Interval& interval);

// The batteries of an area and calendar month of `batteries`.
const AreaBattery& battery_of(const std::vector<AreaBattery>& batteries, std::size_t area,
                              int month);

// The battery of one area and month of one sample.
Battery identify_battery(const Scenario& s, const Inputs& in,
                         const std::vector<SubaggregateType>& types,
                         const Eigen::MatrixXd& nominal_mw, const HeaterSample& sample,
                         std::size_t area, std::size_t month);

// The refined battery of one area and month of one sample, from its SPEC battery `spec`: the
// power each heater can hold for an hour from the hour's start and the energy it can take
// (give) in four hours, summed over heaters, and the SPEC battery's alpha.
Battery refine_battery(const Scenario& s, const Inputs& in,
                       const std::vector<SubaggregateType>& types,
                       const Eigen::MatrixXd& nominal_mw, const HeaterSample& sample,
                       std::size_t area, std::size_t month, const Battery& spec);

}  // namespace ewhflex
