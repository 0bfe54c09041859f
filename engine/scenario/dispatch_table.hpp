// The [dispatch] table: bids held by the priority controller (docs/model.md §20-§21).
#pragma once

#include <string>
#include <vector>

namespace ewhflex {

struct DispatchTable {
    // [dispatch] (docs/model.md §20-§21): bids held by the priority controller, directions x
    // starts x windows, each followed by a horizon of free (or capped) release; and the
    // products (data/products/*.toml, or files) whose qualification the run reports.
    bool present = false;  // the scenario has a [dispatch] table
    std::vector<std::string> dispatch_directions{"up", "down"};
    std::vector<int> dispatch_start_min{1080};  // minutes of the day (default 18:00)
    int dispatch_start_step_min = 0;            // > 0: every k minutes instead of the list
    std::vector<int> dispatch_windows_min{60};
    int dispatch_horizon_min = 720;      // H
    double dispatch_rebound_cap = -1.0;  // c, a share of the bid; -1: free release
    std::vector<std::string> dispatch_products;
    // The dispatch start minutes, ascending.
    std::vector<int> dispatch_starts() const;
};

}  // namespace ewhflex
