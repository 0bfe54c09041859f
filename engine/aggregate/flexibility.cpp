#include "flexibility.hpp"

#include <algorithm>
#include <limits>

namespace ewhflex {

std::vector<FlexPoint> window_flexibility(std::span<const double> margin_mw,
                                          std::span<const int> windows_min, int start_step_min) {
    const int minutes = int(margin_mw.size());
    std::vector<FlexPoint> points;
    for (int window : windows_min) {
        for (int start = 0; start < minutes; start += start_step_min) {
            double lowest = std::numeric_limits<double>::infinity();
            double energy_mwh = 0.0;
            for (int t = start; t < start + window; ++t) {
                const double m = margin_mw[std::size_t(t % minutes)];
                lowest = std::min(lowest, m);
                energy_mwh += m / 60.0;  // one minute at m MW
            }
            points.push_back({window, start, std::max(0.0, lowest), energy_mwh, lowest});
        }
    }
    return points;
}

}  // namespace ewhflex
