// Sliding-window flexibility of SPEC.md section 5 on an area's summed profiles.
#pragma once

#include <span>
#include <vector>

namespace ewhflex {

struct FlexPoint {
    int window_min;
    int start_min;
    double flex_mw;     // max(0, raw_min_mw)
    double raw_min_mw;  // min over t = start .. start + window - 1 (mod 1440) of the margin
};

// margin_mw[t] is P^max - P^b (upward) or P^b - P^min (downward), t = 0..1439; the typical
// day is periodic, so windows that pass midnight wrap. Points are ordered by window, then start.
std::vector<FlexPoint> window_flexibility(std::span<const double> margin_mw,
                                          std::span<const int> windows_min, int start_step_min);

}  // namespace ewhflex
