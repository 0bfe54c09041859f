#include "dispatch_spec.hpp"

#include <algorithm>
#include <tuple>

#include "condition_kinds.hpp"
#include "dispatch_table.hpp"

namespace ewhflex {

std::vector<DispatchSpec> scenario_dispatches(const DispatchTable& s,
                                              const std::vector<Product>& products) {
    std::vector<DispatchSpec> out;
    if (!s.present) return out;
    for (const std::string& d : s.dispatch_directions)
        for (int start : s.dispatch_starts())
            for (int window : s.dispatch_windows_min)
                out.push_back({find_direction(d)->direction, start, window, s.dispatch_horizon_min,
                               s.dispatch_rebound_cap});
    for (const Product& p : products)
        for (Direction d : p.directions)
            for (int start : p.starts)
                out.push_back({d, start, p.window_min,
                               std::min(s.dispatch_horizon_min, 1440 - p.window_min),
                               p.rebound_cap});
    auto key = [](const DispatchSpec& x) {
        return std::tuple(int(x.direction), x.start_min, x.window_min, x.rebound_cap,
                          x.horizon_min);
    };
    std::sort(out.begin(), out.end(),
              [&](const auto& a, const auto& b) { return key(a) < key(b); });
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace ewhflex
