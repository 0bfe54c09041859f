// The dispatches of a run (docs/model.md §20): the [dispatch] table's directions x starts x
// windows, then those the scenario's products need, each once.
#pragma once

#include <vector>

#include "activation.hpp"
#include "products.hpp"

namespace ewhflex {

struct DispatchTable;

struct DispatchSpec {
    Direction direction;
    int start_min;              // tau, minute of the measured day
    int window_min;             // D
    int horizon_min;            // H: the release is followed until start + D + H
    double rebound_cap = -1.0;  // c, a share of the bid; -1: free release
    int length_min() const { return window_min + horizon_min; }
    bool operator==(const DispatchSpec&) const = default;
};

// Ordered by direction, start, window, cap; the horizon of a product's window is the
// scenario's, shortened so that window + horizon stays within 1440 minutes.
std::vector<DispatchSpec> scenario_dispatches(const DispatchTable& s,
                                              const std::vector<Product>& products);

}  // namespace ewhflex
