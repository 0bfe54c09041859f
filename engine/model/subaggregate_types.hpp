// The sub-aggregate types of a run (docs/model.md §9): each (climate zone, EWH class) that at
// least one selected area holds, and the nominal power it stands for in each area.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "inputs.hpp"

namespace ewhflex {

struct RunTable;

struct SubaggregateType {
    std::size_t zone;       // index into Inputs::zones
    std::size_t ewh_class;  // index into Inputs::classes
    std::uint32_t type_id;
};

std::vector<SubaggregateType> subaggregate_types(const RunTable& run, const Inputs& in);

// Nominal power in MW of each (selected area, type): P_area * zone% * class%.
Eigen::MatrixXd nominal_powers_mw(const RunTable& run, const Inputs& in,
                                  const std::vector<SubaggregateType>& types);

}  // namespace ewhflex
