#include "area_profiles.hpp"

#include <algorithm>
#include <limits>

namespace ewhflex {

using kernels::MINUTES_PER_DAY;

AreaProfiles::AreaProfiles(const Eigen::MatrixXd& nominal_mw, const ConditionTallies& tallies,
                           double samples)
    : areas_(std::size_t(nominal_mw.rows())),
      months_(tallies.months()),
      profiles_(areas_ * months_ * OPERATING_CONDITIONS * MINUTES_PER_DAY) {
    // An area's profile is summed over the types in their order, one product at a time, rather
    // than by a matrix product, whose blocking (and so the order of its additions) depends on
    // the matrix sizes: an area's bits must not depend on which other areas a run requests
    // (the types only they hold add exact zeros).
    std::vector<double> duty(MINUTES_PER_DAY);
    for (std::size_t mi = 0; mi < months_; ++mi)
        for (int k = 0; k < OPERATING_CONDITIONS; ++k)
            for (std::size_t t = 0; t < tallies.types(); ++t) {
                for (int m = 0; m < MINUTES_PER_DAY; ++m)
                    duty[std::size_t(m)] = double(tallies(t, mi, k).on[m]) / samples;
                for (std::size_t a = 0; a < areas_; ++a) {
                    const double nominal = nominal_mw(Eigen::Index(a), Eigen::Index(t));
                    double* profile = profiles_.data() + index(a, mi, k) * MINUTES_PER_DAY;
                    for (int m = 0; m < MINUTES_PER_DAY; ++m)
                        profile[m] += nominal * duty[std::size_t(m)];
                }
            }
}

std::vector<double> margin_mw(const AreaProfiles& p, std::size_t area, std::size_t month,
                              const DirectionKind& direction) {
    const std::span<const double> upper = p(area, month, direction.upper);
    const std::span<const double> lower = p(area, month, direction.lower);
    std::vector<double> d(MINUTES_PER_DAY);
    for (int m = 0; m < MINUTES_PER_DAY; ++m) d[m] = upper[m] - lower[m];
    return d;
}

double window_potential_mw(const AreaProfiles& p, std::size_t area, std::size_t month,
                           const DirectionKind& direction, int start, int window) {
    const std::vector<double> margin = margin_mw(p, area, month, direction);
    double lowest = std::numeric_limits<double>::infinity();
    for (int t = start; t < start + window; ++t)
        lowest = std::min(lowest, margin[std::size_t(t % MINUTES_PER_DAY)]);
    return std::max(0.0, lowest);
}

}  // namespace ewhflex
