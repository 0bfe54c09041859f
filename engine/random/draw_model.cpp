#include "draw_model.hpp"

#include <cmath>
#include <sstream>

#include "demand_table.hpp"
#include "input_error.hpp"
#include "scenario.hpp"

namespace ewhflex {

DrawModel::DrawModel(const Scenario& s, const HourlyProfile& share_percent)
    : min_duration_(s.demand().draw_min_duration_min),
      max_duration_(s.demand().draw_max_duration_min),
      min_flow_(float(s.demand().draw_min_flow_lpm)),
      flow_span_(float(s.demand().draw_max_flow_lpm - s.demand().draw_min_flow_lpm)) {
    const double per_draw = (s.demand().draw_min_duration_min + s.demand().draw_max_duration_min) *
                            (s.demand().draw_min_flow_lpm + s.demand().draw_max_flow_lpm) / 4.0;
    for (int h = 0; h < 24; ++h) {
        const double lambda = s.demand().daily_volume_l * share_percent[h] / 100.0 / per_draw;
        mean_draws_[h] = lambda;
        // Cumulative Poisson probabilities; the tail beyond the slot budget must be negligible.
        double p = std::exp(-lambda), cumulative = 0.0;
        for (int k = 0; k + 1 < MAX_DRAWS_PER_HOUR; ++k) {
            cumulative += p;
            // (x + 0.5) 2^-32 >= c  <=>  x >= ceil(c 2^32 - 0.5); both steps are exact.
            thresholds_[h].push_back(std::uint64_t(std::ceil(std::ldexp(cumulative, 32) - 0.5)));
            if (1.0 - cumulative < 1e-15) break;
            p *= lambda / (k + 1);
        }
        if (1.0 - cumulative > 1e-12) {
            std::ostringstream m;
            m << "hour " << h << " would need a mean of " << lambda
              << " draws per hour (eq. 5: daily volume x hourly share / mean draw volume), "
                 "more than the "
              << MAX_DRAWS_PER_HOUR
              << " draws per hour the engine represents; expected a smaller "
                 "demand.daily_volume_l or larger demand.draw_duration_min / draw_flow_lpm";
            const Scenario::Source where = s.source_of("demand.daily_volume_l");
            throw InputError(where.where, where.line, 0, m.str());
        }
    }
}

Draw DrawModel::draw(const PhiloxWords& w, int hour) const {
    return {60 * hour + uniform_below(w[0], 60),
            min_duration_ + uniform_below(w[1], max_duration_ - min_duration_ + 1),
            min_flow_ + flow_span_ * uniform01(w[2])};
}

}  // namespace ewhflex
