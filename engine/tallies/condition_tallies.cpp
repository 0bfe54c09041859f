#include "condition_tallies.hpp"

#include <stdexcept>

#include "run_table.hpp"

namespace ewhflex {

void ConditionTallies::add(const ConditionTallies& o) {
    if (o.types_ != types_ || o.months_ != months_)
        throw std::logic_error("ConditionTallies::add: the tables differ in shape");
    for (std::size_t i = 0; i < tallies_.size(); ++i) tallies_[i].add(o.tallies_[i]);
    for (std::size_t i = 0; i < battery_.size(); ++i) battery_[i].add(o.battery_[i]);
}

void ConditionTallies::set_type(std::size_t type, const ConditionTallies& o, std::size_t from) {
    for (std::size_t mi = 0; mi < months_; ++mi) {
        for (int k = 0; k < OPERATING_CONDITIONS; ++k) (*this)(type, mi, k) = o(from, mi, k);
        battery(type, mi) = o.battery(from, mi);
    }
}

double mean_duty(const ConditionTally& t, const RunTable& s) {
    std::int64_t on = 0;
    for (std::int64_t v : t.on) on += v;
    return double(on) / (double(s.heaters) * s.measured_days * kernels::MINUTES_PER_DAY);
}

double cold_share(const ConditionTally& t) {
    return t.episodes == 0 ? 0.0 : double(t.cold_episodes) / double(t.episodes);
}

}  // namespace ewhflex
