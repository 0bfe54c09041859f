// The hot-water draws of Sec. II.D: per hour a Poisson number of draws with mean (5), each
// with a uniform start minute in the hour, a uniform whole duration and a uniform mixed flow.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hourly_profile.hpp"
#include "random_streams.hpp"

namespace ewhflex {

struct Scenario;

struct Draw {
    int start_minute;  // minute of the day, may be followed past midnight by the duration
    int duration_min;
    float flow_lpm;  // mixed flow at T*
};

class DrawModel {
  public:
    DrawModel(const Scenario& scenario, const HourlyProfile& share_percent);

    // eq. (5): n(h) = w_d * w%(h)/100 * 4 / ((tau_s + tau_l)(w_min + w_max)).
    double mean_draws(int hour) const { return mean_draws_[hour]; }
    int max_duration_min() const { return max_duration_; }

    // Calls visit(const Draw&) for every draw of one day of one heater or profile, in a fixed
    // order (hour, then draw index).
    template <class Visit>
    void for_each_draw(std::uint32_t seed, Stream stream, std::uint32_t type_id,
                       std::uint32_t index, std::uint32_t day, Visit&& visit) const {
        for (int group = 0; group < 6; ++group) {
            const PhiloxWords counts =
                philox(seed, stream, type_id, index, day, count_slot(4 * group));
            for (int k = 0; k < 4; ++k) {
                const int hour = 4 * group + k;
                const int n = poisson(counts[k], hour);
                for (int j = 0; j < n; ++j)
                    visit(
                        draw(philox(seed, stream, type_id, index, day, draw_slot(hour, j)), hour));
            }
        }
    }

    // Poisson inversion of one 32-bit word: the number of k with u >= P(n <= k), u the word
    // as a uniform in (0,1). Compared as integers, so the common case "no draw" is one compare.
    int poisson(std::uint32_t word, int hour) const {
        const std::vector<std::uint64_t>& t = thresholds_[hour];
        int k = 0;
        while (k < int(t.size()) && word >= t[k]) ++k;
        return k;
    }
    Draw draw(const PhiloxWords& words, int hour) const;

  private:
    std::array<double, 24> mean_draws_{};
    // thresholds_[h][k]: the least word x with uniform01_double(x) >= P(n <= k); a word at or
    // above it means more than k draws. The last k of the table is the slot budget.
    std::array<std::vector<std::uint64_t>, 24> thresholds_;
    int min_duration_, max_duration_;
    float min_flow_, flow_span_;
};

}  // namespace ewhflex
