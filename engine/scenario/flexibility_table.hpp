// The [flexibility] table: the windows and starts of the potential ΔP± (Sec. IV).
#pragma once

#include <vector>

namespace ewhflex {

struct FlexibilityTable {
    std::vector<int> windows_min{15, 30, 45, 60};
    int start_step_min = 15;
};

}  // namespace ewhflex
