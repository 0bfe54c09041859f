// The user-acceptable minimum temperature T_0^min of Sec. II.E.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "draw_model.hpp"

namespace ewhflex {

inline constexpr int QUARTERS_PER_DAY = 96;
using QuarterVolumes = std::array<double, QUARTERS_PER_DAY>;

// W~_99(q): the nearest-rank 99th percentile, over `profiles` one-day draw profiles, of the
// mixed volume drawn in each quarter hour (eq. (7) without the dimensionally wrong factor 15;
// draws running past midnight are cut). Depends on the draw model only, not on class or month.
// `cancel`, when given, is polled between chunks of profiles (throws Cancelled, cancel.hpp).
QuarterVolumes quarter_volume_p99_l(const DrawModel& model, std::uint32_t seed, long profiles,
                                    const std::atomic<bool>* cancel = nullptr);

// eq. (10) in closed form: T_0^min(q) = T_o + (T* - T_o) k / W_0(k), k = W~_99(q)/V, and
// eq. (11): the maximum over all 96 quarters.
double t0min_quarter_c(double volume_l, double capacity_l, double cold_c, double desired_c);
double t0min_c(const QuarterVolumes& p99_l, double capacity_l, double cold_c, double desired_c);

}  // namespace ewhflex
