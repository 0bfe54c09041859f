#include "condition_list.hpp"

#include "activation_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

namespace ewhflex {

TypeConditions condition_list(const Scenario& s, const Inputs& in, const SubaggregateType& type,
                              const SetPointTable& set_points,
                              const std::vector<EventSpec>& events) {
    TypeConditions tc{{type.type_id, {}, {}}, {}};
    const EwhClass& c = in.classes[type.ewh_class];
    for (std::size_t mi = 0; mi < s.run().months.size(); ++mi) {
        const int month = s.run().months[mi];
        const SetPoints& sp = set_points.at(type.ewh_class, mi);
        const HourlyProfile& ambient = in.ambient_c.at(in.zones[type.zone])[month - 1];
        const double cold = in.cold_water_c[month - 1];
        const std::size_t first = tc.setup.conditions.size();
        std::vector<double> held;  // the set-points of this month's stepped conditions
        for (int kind = 0; kind < OPERATING_CONDITIONS; ++kind) {
            const double setpoint = kind_setpoint_c(sp, kind);
            std::size_t k = 0;
            while (k < held.size() && held[k] != setpoint) ++k;
            if (k == held.size()) {
                held.push_back(setpoint);
                tc.setup.conditions.push_back(make_step_params(s, c, cold, ambient, setpoint));
            }
            tc.stepped_.push_back(first + k);
        }
        tc.setup.battery.push_back({tc.stepped(mi, BASE), switch_limits(s, sp)});
        for (const EventSpec& e : events)
            tc.setup.activation.events.push_back({tc.stepped(mi, BASE),
                                                  tc.stepped(mi, direction_kind(e.direction).held),
                                                  e.start_min, e.window_min, e.length_min()});
    }
    tc.setup.activation.ramp_min = s.activation().activation_ramp_min;
    tc.setup.activation.release_min = s.activation().activation_release_min;
    return tc;
}

}  // namespace ewhflex
