// The whole method on the paper scenario (Sec. IV-V sanity of docs/model.md §18): daily energy
// P^min <= P^b <= P^max, shorter windows offer at least as much flexibility, the min-OC keeps
// cold episodes near or below 1 %, and the set-points follow docs/model.md §8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flexibility_table.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "t0min.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"

namespace ewhflex {
namespace {

using kernels::MINUTES_PER_DAY;

constexpr double Z = 4.5;  // standard errors allowed for statistical comparisons

const Scenario& scenario() {
    static const Scenario s = test::small_paper_scenario(2000, 20000, {2, 8});
    return s;
}

const ModelRun& run() {
    static const ModelRun r =
        run_model(scenario(), test::paper_inputs(), kernels::select_kernel(""));
    return r;
}

std::size_t month_index(int month) {
    const auto& m = scenario().run().months;
    return std::size_t(std::find(m.begin(), m.end(), month) - m.begin());
}

TEST(EndToEnd, ShapesOfTheResult) {
    const ModelRun& r = run();
    const Scenario& s = scenario();
    EXPECT_EQ(r.types.size(), 15u);  // zones B..F (Italy uses all five) x 3 classes
    EXPECT_EQ(r.area_months.size(), s.run().areas.size() * s.run().months.size());
    for (const AreaMonth& am : r.area_months) {
        for (const auto& p : am.profile_mw) EXPECT_EQ(p.size(), std::size_t(MINUTES_PER_DAY));
        for (const std::vector<FlexPoint>& points : am.flex)
            EXPECT_EQ(points.size(), s.flexibility().windows_min.size() * 96);
    }
    // Nominal powers: P_area * zone% * class%; classes sum to 100 %, so a row sums to
    // P_area times the area's zone shares (Sicily's sum to 99).
    const Inputs& in = test::paper_inputs();
    for (std::size_t a = 0; a < s.run().areas.size(); ++a) {
        const Area& area = in.area(s.run().areas[a]);
        double zones = 0;
        for (double z : area.zone_percent) zones += z;
        EXPECT_NEAR(r.nominal_mw.row(Eigen::Index(a)).sum(), area.installed_mw * zones / 100.0,
                    1e-9 * area.installed_mw);
    }
}

TEST(EndToEnd, DailyEnergyOrderedMinBaseMax) {
    const ModelRun& r = run();
    const Scenario& s = scenario();
    const double samples = double(s.run().heaters) * s.run().measured_days;
    for (const AreaMonth& am : r.area_months) {
        SCOPED_TRACE(testing::Message() << s.run().areas[am.area] << ", month " << am.month);
        const std::size_t mi = month_index(am.month);
        double energy[3] = {0, 0, 0}, se[3] = {0, 0, 0};
        for (int oc = 0; oc < 3; ++oc) {
            for (double p : am.profile_mw[oc]) energy[oc] += p;  // MW min
            // A heater's daily mean state lies in [0, 1] with mean d, so its variance is at
            // most d(1 - d): SE of the sub-aggregate duty <= sqrt(d(1 - d)/N), scaled by the
            // nominal power and the 1440 minutes.
            double var = 0;
            for (std::size_t t = 0; t < r.types.size(); ++t) {
                const double d = mean_duty(r.tallies(t, mi, oc), s.run());
                const double nominal = r.nominal_mw(Eigen::Index(am.area), Eigen::Index(t));
                var += nominal * nominal * d * (1 - d) / samples;
            }
            se[oc] = MINUTES_PER_DAY * std::sqrt(var);
        }
        EXPECT_LE(energy[MIN], energy[BASE] + Z * std::hypot(se[MIN], se[BASE]))
            << "min " << energy[MIN] << ", base " << energy[BASE];
        EXPECT_LE(energy[BASE], energy[MAX] + Z * std::hypot(se[BASE], se[MAX]))
            << "base " << energy[BASE] << ", max " << energy[MAX];
        EXPECT_GT(energy[BASE], 0.0);
    }
}

TEST(EndToEnd, ShortWindowsOfferAtLeastAsMuchAsLongOnes) {
    const ModelRun& r = run();
    const Scenario& s = scenario();
    const auto& w = s.flexibility().windows_min;
    const std::size_t i15 = std::size_t(std::find(w.begin(), w.end(), 15) - w.begin());
    const std::size_t i60 = std::size_t(std::find(w.begin(), w.end(), 60) - w.begin());
    ASSERT_LT(i15, w.size());
    ASSERT_LT(i60, w.size());
    for (const AreaMonth& am : r.area_months)
        for (const std::vector<FlexPoint>& points : am.flex)
            for (std::size_t q = 0; q < 96; ++q) {
                const FlexPoint& a = points[i15 * 96 + q];
                const FlexPoint& b = points[i60 * 96 + q];
                ASSERT_EQ(a.start_min, b.start_min);
                ASSERT_EQ(a.window_min, 15);
                ASSERT_EQ(b.window_min, 60);
                EXPECT_GE(a.flex_mw, b.flex_mw) << "start " << a.start_min;
                EXPECT_GE(a.raw_min_mw, b.raw_min_mw) << "start " << a.start_min;
            }
}

TEST(EndToEnd, ColdEpisodesOfTheMinOcAtMostAboutOnePercent) {
    // T_0^min is the initial temperature that keeps 99 % of quarter-hour withdrawals above
    // T*. Where T_0^min + Delta exceeds the base set-point, the min-OC is clamped to the base
    // (docs/model.md §8) and cannot reach 1 %; those sub-aggregates are not asserted here.
    const ModelRun& r = run();
    const Inputs& in = test::paper_inputs();
    constexpr double P = 0.01;
    std::int64_t all = 0, all_cold = 0;
    int unclamped = 0;
    for (std::size_t t = 0; t < r.types.size(); ++t)
        for (std::size_t mi = 0; mi < r.tallies.months(); ++mi) {
            const ConditionTally& tally = r.tallies(t, mi, MIN);
            const std::int64_t n = tally.episodes;
            ASSERT_GT(n, 0);
            const SetPoints& sp = r.set_points.at(r.types[t].ewh_class, mi);
            if (sp.min_unclamped_c > sp.base_c) continue;
            ++unclamped;
            all += n;
            all_cold += tally.cold_episodes;
            // One-sided binomial bound: share <= 1 % + Z SE at p = 1 %.
            EXPECT_LE(cold_share(tally), P + Z * std::sqrt(P * (1 - P) / double(n)))
                << in.zones[r.types[t].zone] << "/" << in.classes[r.types[t].ewh_class].name
                << ", month " << scenario().run().months[mi] << ": " << tally.cold_episodes
                << " of " << n;
        }
    ASSERT_GT(unclamped, 0);
    EXPECT_LE(double(all_cold) / double(all), P + Z * std::sqrt(P * (1 - P) / double(all)));
}

TEST(EndToEnd, SetPoints) {
    const ModelRun& r = run();
    const Scenario& s = scenario();
    const Inputs& in = test::paper_inputs();
    const double delta = s.thermal().half_band_c();
    ASSERT_EQ(r.set_points.classes(), in.classes.size());
    for (std::size_t c = 0; c < in.classes.size(); ++c)
        for (std::size_t mi = 0; mi < s.run().months.size(); ++mi) {
            SCOPED_TRACE(testing::Message()
                         << in.classes[c].name << ", month " << s.run().months[mi]);
            const SetPoints& sp = r.set_points.at(c, mi);
            const double t0min =
                t0min_c(r.quarter_p99_l, in.classes[c].capacity_l,
                        in.cold_water_c[s.run().months[mi] - 1], s.thermal().desired_temp_c);
            EXPECT_EQ(sp.t0min_c, t0min);
            EXPECT_GE(sp.t0min_c, s.thermal().desired_temp_c);
            EXPECT_EQ(sp.min_unclamped_c, sp.t0min_c + delta);
            EXPECT_EQ(sp.min_c, std::min(sp.min_unclamped_c, s.thermal().base_setpoint_c));
            EXPECT_EQ(sp.base_c, 65.0);
            EXPECT_EQ(sp.max_c, 72.5);
            EXPECT_LE(sp.min_c, sp.base_c);
            EXPECT_LE(sp.base_c, sp.max_c);
        }
    // A bigger tank needs a lower initial temperature for the same draws; warmer mains water
    // (August) too.
    for (std::size_t mi = 0; mi < s.run().months.size(); ++mi) {
        EXPECT_GE(r.set_points.at(0, mi).t0min_c, r.set_points.at(1, mi).t0min_c);  // 50 l vs 80 l
        EXPECT_GE(r.set_points.at(1, mi).t0min_c, r.set_points.at(2, mi).t0min_c);  // 80 l vs 100 l
    }
    EXPECT_GE(r.set_points.at(1, month_index(2)).t0min_c,
              r.set_points.at(1, month_index(8)).t0min_c);
}

}  // namespace
}  // namespace ewhflex
