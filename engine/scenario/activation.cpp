#include "activation.hpp"

#include "activation_table.hpp"
#include "condition_kinds.hpp"

namespace ewhflex {

std::vector<EventSpec> scenario_events(const ActivationTable& s) {
    std::vector<EventSpec> events;
    if (!s.present) return events;
    for (const std::string& d : s.activation_directions)
        for (int start : s.activation_starts())
            for (int window : s.activation_windows_min)
                events.push_back(
                    {find_direction(d)->direction, start, window, s.activation_horizon_min});
    return events;
}

}  // namespace ewhflex
