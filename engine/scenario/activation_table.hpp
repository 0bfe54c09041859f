// The [activation] table: activation events (docs/model.md §19).
#pragma once

#include <string>
#include <vector>

namespace ewhflex {

struct ActivationTable {
    // [activation] (docs/model.md section 19): the events are the product directions x
    // starts x windows, each run beside the base until start + window + horizon.
    bool present = false;  // the scenario has an [activation] table
    std::vector<std::string> activation_directions{"up", "down"};
    std::vector<int> activation_start_min{1020};  // minutes of the day (default 17:00)
    int activation_start_step_min = 0;            // > 0: every k minutes instead of the list
    std::vector<int> activation_windows_min{60};
    int activation_horizon_min = 720;  // H
    int activation_ramp_min = 0;       // heater i switches at start + U{0..ramp-1}
    int activation_release_min = 0;    // and returns at start + window + U{0..release-1}
    // The event start minutes, ascending.
    std::vector<int> activation_starts() const;
};

}  // namespace ewhflex
