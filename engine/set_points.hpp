// The set-points of docs/model.md §7-§8: T_0^min per class and month (Sec. II.E) and the
// base, max-OC and min-OC set-points formed from it, plus the constants of eq. (1)-(2) that
// one set-point gives the kernels.
#pragma once

#include <vector>

#include "heater_block.hpp"
#include "inputs.hpp"
#include "scenario.hpp"
#include "t0min.hpp"

namespace ewhflex {

struct SetPoints {
    double t0min_c;
    double min_unclamped_c;  // T_0^min + Delta
    double min_c;            // clamped to at most the base set-point
    double base_c;
    double max_c;  // T_max - Delta
};

// The set-points of every (class, month of the scenario).
class SetPointTable {
  public:
    SetPointTable() = default;
    SetPointTable(const Scenario& s, const Inputs& in, const QuarterVolumes& quarter_p99_l);
    const SetPoints& at(std::size_t ewh_class, std::size_t month_index) const {
        return points_[ewh_class * months_ + month_index];
    }
    std::size_t classes() const { return months_ == 0 ? 0 : points_.size() / months_; }
    std::size_t months() const { return months_; }

  private:
    std::size_t months_ = 0;
    std::vector<SetPoints> points_;  // class-major
};

// The limits the priority controller switches within (docs/model.md §20), in the kernels'
// theta = T - T_sp of the base set-point: the battery (§22) counts the heaters within them.
struct SwitchLimits {
    float theta_max;  // T_max - T_sp: switch on only below it
    float theta_lo;   // T_0^min - T_sp: switch off only above it, the comfort limit
};
SwitchLimits switch_limits(const Scenario& s, const SetPoints& sp);

// The constants of eq. (1)-(2) for one class, month (cold water, ambient) and set-point.
kernels::StepParams make_step_params(const Scenario& s, const EwhClass& c, double cold_c,
                                     const HourlyProfile& ambient_c, double setpoint_c);

}  // namespace ewhflex
