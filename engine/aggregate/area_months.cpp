#include "area_months.hpp"

#include "flexibility_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

namespace ewhflex {
namespace {

using kernels::MINUTES_PER_DAY;

// The flexibility of the full sample with a Student-t interval from the replicas' spread.
std::vector<FlexPoint> flexibility_with_interval(const Scenario& s, const AreaProfiles& full,
                                                 const std::vector<AreaProfiles>& replicas,
                                                 std::size_t area, std::size_t month,
                                                 const DirectionKind& direction,
                                                 const Interval& interval) {
    std::vector<FlexPoint> points =
        window_flexibility(margin_mw(full, area, month, direction), s.flexibility().windows_min,
                           s.flexibility().start_step_min);
    std::vector<std::vector<FlexPoint>> replica_points;
    for (const AreaProfiles& p : replicas)
        replica_points.push_back(window_flexibility(margin_mw(p, area, month, direction),
                                                    s.flexibility().windows_min,
                                                    s.flexibility().start_step_min));
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::vector<double> raw;
        for (const auto& rp : replica_points) raw.push_back(rp[i].raw_min_mw);
        const double half = interval.half_width(raw);
        const double centre = points[i].raw_min_mw - interval.bias(raw, points[i].raw_min_mw);
        points[i].raw_corrected_mw = centre;
        points[i].raw_lo_mw = centre - half;
        points[i].raw_hi_mw = centre + half;
    }
    return points;
}

}  // namespace

std::vector<AreaMonth> area_months(const Scenario& s, const AreaProfiles& full,
                                   const std::vector<AreaProfiles>& replicas,
                                   const Interval& interval) {
    std::vector<AreaMonth> out;
    for (std::size_t a = 0; a < full.areas(); ++a)
        for (std::size_t mi = 0; mi < full.months(); ++mi) {
            AreaMonth am{a, s.run().months[mi], {}, {}, {}};
            for (int k = 0; k < OPERATING_CONDITIONS; ++k) {
                const std::span<const double> profile = full(a, mi, k);
                am.profile_mw[k].assign(profile.begin(), profile.end());
                am.profile_se_mw[k].resize(MINUTES_PER_DAY);
                std::vector<double> values(replicas.size());
                for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                    for (std::size_t r = 0; r < replicas.size(); ++r)
                        values[r] = replicas[r](a, mi, k)[std::size_t(m)];
                    am.profile_se_mw[k][m] = interval.standard_error(values);
                }
            }
            for (const DirectionKind& d : DIRECTION_KINDS)
                am.flex[std::size_t(d.direction)] =
                    flexibility_with_interval(s, full, replicas, a, mi, d, interval);
            out.push_back(std::move(am));
        }
    return out;
}

}  // namespace ewhflex
