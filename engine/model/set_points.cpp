#include "set_points.hpp"

#include <algorithm>

#include "run_table.hpp"
#include "scenario.hpp"
#include "thermal_table.hpp"
#include "water_constants.hpp"

namespace ewhflex {

SetPointTable::SetPointTable(const Scenario& s, const Inputs& in,
                             const QuarterVolumes& quarter_p99_l)
    : months_(s.run().months.size()) {
    const double delta = s.thermal().half_band_c();
    for (const EwhClass& c : in.classes)
        for (int month : s.run().months) {
            SetPoints sp{};
            sp.t0min_c = t0min_c(quarter_p99_l, c.capacity_l, in.cold_water_c[month - 1],
                                 s.thermal().desired_temp_c);
            sp.min_unclamped_c = sp.t0min_c + delta;
            sp.base_c = s.thermal().base_setpoint_c;
            sp.min_c = std::min(sp.min_unclamped_c, sp.base_c);
            sp.max_c = s.thermal().max_temp_c - delta;
            points_.push_back(sp);
        }
}

SwitchLimits switch_limits(const Scenario& s, const SetPoints& sp) {
    return {float(s.thermal().max_temp_c - sp.base_c), float(sp.t0min_c - sp.base_c)};
}

kernels::StepParams make_step_params(const Scenario& s, const EwhClass& c, double cold_c,
                                     const HourlyProfile& ambient_c, double setpoint_c) {
    // eq. (1) with V in litres and rho in kg/l; the coefficients are formed in double and
    // rounded once to float.
    const double heat_capacity =
        s.water().water_specific_heat * c.capacity_l * s.water().water_density;
    kernels::StepParams p{};
    p.loss_per_min = float(s.water().step_s / (c.shell_resistance_c_per_w * heat_capacity));
    p.draw_per_lpm = float(s.water().step_s / (60.0 * c.capacity_l));
    p.heat_c_per_min = float(s.water().step_s * c.power_w / heat_capacity);
    p.half_band_c = float(s.thermal().half_band_c());
    p.cold_offset_c = float(setpoint_c - cold_c);
    p.desired_offset_c = float(s.thermal().desired_temp_c - setpoint_c);
    p.desired_minus_cold_c = float(s.thermal().desired_temp_c - cold_c);
    p.setpoint_c = float(setpoint_c);
    for (int h = 0; h < 24; ++h) p.ambient_c[h] = float(ambient_c[h]);
    return p;
}

}  // namespace ewhflex
