// The set-points of docs/model.md §7-§8: T_0^min per class and month (Sec. II.E) and the
// base, max-OC and min-OC set-points formed from it, plus the constants of eq. (1)-(2) that
// one set-point gives the kernels.
#pragma once

#include <vector>

#include "condition_kinds.hpp"
#include "heater_block.hpp"
#include "inputs.hpp"
#include "switch_limits.hpp"
#include "t0min.hpp"

namespace ewhflex {

struct Scenario;

struct SetPoints {
    double t0min_c;
    double min_unclamped_c;  // T_0^min + Delta
    double min_c;            // clamped to at most the base set-point
    double base_c;
    double max_c;  // T_max - Delta
};

// The set-point a constant condition kind (`OperatingCondition`) holds all day.
inline double kind_setpoint_c(const SetPoints& p, int kind) {
    switch (kind) {
        case BASE:
            return p.base_c;
        case MAX:
            return p.max_c;
        default:
            return p.min_c;  // MIN, the only other kind
    }
}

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

SwitchLimits switch_limits(const Scenario& s, const SetPoints& sp);

// The constants of eq. (1)-(2) for one class, month (cold water, ambient) and set-point.
kernels::StepParams make_step_params(const Scenario& s, const EwhClass& c, double cold_c,
                                     const HourlyProfile& ambient_c, double setpoint_c);

}  // namespace ewhflex
