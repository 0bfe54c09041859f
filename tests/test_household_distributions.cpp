// The distribution of every sampled quantity of a household and of its draws (docs/model.md
// section 3), not only its range: means, variances, equal-probability bins and the
// correlations between quantities drawn from the same random words. Each tolerance is Z
// standard errors of the statistic it bounds; Z = 4.5 leaves a two-sided false-alarm
// probability of 7e-6 per check (under 2e-3 over the ~250 checks here). The seeds are fixed,
// so the outcome is deterministic; Z matters when a seed or a sample size changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "block_inputs.hpp"
#include "demand_table.hpp"
#include "kernel_table.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;

constexpr double Z = 4.5;

struct Moments {
    double mean = 0, var = 0;
};
Moments moments(const std::vector<double>& x) {
    Moments m;
    for (double v : x) m.mean += v;
    m.mean /= double(x.size());
    for (double v : x) m.var += (v - m.mean) * (v - m.mean);
    m.var /= double(x.size() - 1);
    return m;
}

// x ~ U[a, b]: mean (SE sigma/sqrt n), variance (b-a)^2/12 (SE sqrt((mu4 - sigma^4)/n),
// mu4 = (b-a)^4/80) and the share of each of 10 equal bins (binomial SE).
void expect_uniform(const std::vector<double>& x, double a, double b, const std::string& what) {
    SCOPED_TRACE(what);
    const double n = double(x.size());
    const double w = b - a;
    const double var = w * w / 12.0;
    const Moments m = moments(x);
    EXPECT_NEAR(m.mean, (a + b) / 2.0, Z * std::sqrt(var / n));
    EXPECT_NEAR(m.var, var, Z * std::sqrt((std::pow(w, 4) / 80.0 - var * var) / n));
    std::vector<double> bins(10, 0.0);
    for (double v : x) {
        ASSERT_GE(v, a);
        ASSERT_LE(v, b);
        bins[std::min<std::size_t>(9, std::size_t((v - a) / w * 10.0))] += 1.0;
    }
    for (std::size_t k = 0; k < bins.size(); ++k)
        EXPECT_NEAR(bins[k] / n, 0.1, Z * std::sqrt(0.1 * 0.9 / n)) << "bin " << k;
}

// x in {0, 1} with P(1) = p: the share (binomial SE).
void expect_bernoulli(const std::vector<double>& x, double p, const std::string& what) {
    SCOPED_TRACE(what);
    double ones = 0;
    for (double v : x) {
        ASSERT_TRUE(v == 0.0 || v == 1.0) << v;
        ones += v;
    }
    EXPECT_NEAR(ones / double(x.size()), p, Z * std::sqrt(p * (1 - p) / double(x.size())));
}

// Independent quantities have correlation 0 with SE 1/sqrt(n).
void expect_uncorrelated(const std::vector<double>& x, const std::vector<double>& y,
                         const std::string& what) {
    const Moments mx = moments(x), my = moments(y);
    double cov = 0;
    for (std::size_t i = 0; i < x.size(); ++i) cov += (x[i] - mx.mean) * (y[i] - my.mean);
    cov /= double(x.size() - 1);
    EXPECT_NEAR(cov / std::sqrt(mx.var * my.var), 0.0, Z / std::sqrt(double(x.size()))) << what;
}

// The paper's scenario, and one whose intervals all differ in width and position, so that a
// bound taken from the wrong parameter shows.
std::vector<Scenario> scenarios() {
    Scenario other = test::paper_scenario();
    other.room().room_min_c = {15.0, 19.0};
    other.room().room_max_c = {23.0, 24.0};
    other.room().cooled_share = 0.65;
    other.thermal().deadband_c = 7.0;
    other.thermal().base_setpoint_c = 60.0;
    return {test::paper_scenario(), other};
}

TEST(HouseholdDistributions, EverySampledHouseholdQuantity) {
    constexpr int BLOCKS = 400;  // 25 600 households
    for (const Scenario& s : scenarios()) {
        SCOPED_TRACE(testing::Message() << "deadband " << s.thermal().deadband_c);
        std::vector<double> room_min, room_max, cooled, theta, on;
        for (int b = 0; b < BLOCKS; ++b) {
            kernels::HouseholdBlock hh;
            kernels::ThermalBlock st;
            sample_households(s,
                              {s.run().seed, subaggregate_type_id("C", "100l"),
                               long(b) * BLOCK_HEATERS, BLOCK_HEATERS},
                              kernels::select_kernel("reference").philox_batch, hh, st);
            for (int i = 0; i < BLOCK_HEATERS; ++i) {
                room_min.push_back(hh.room_min_c[i]);
                room_max.push_back(hh.room_max_c[i]);
                cooled.push_back(hh.cooled[i]);
                theta.push_back(st.theta_c[i]);
                on.push_back(st.on[i]);
                ASSERT_EQ(st.hot_fraction[i], 1.0f);
                ASSERT_EQ(st.was_drawing[i], 0.0f);
                ASSERT_EQ(st.episodes[i], 0.0f);
                ASSERT_EQ(st.cold_episodes[i], 0.0f);
            }
        }
        expect_uniform(room_min, s.room().room_min_c.lo, s.room().room_min_c.hi, "T_e,min");
        expect_uniform(room_max, s.room().room_max_c.lo, s.room().room_max_c.hi, "T_e,max");
        expect_bernoulli(cooled, s.room().cooled_share, "cooled");
        // Initial temperature uniform in the dead band around the set-point.
        expect_uniform(theta, -s.thermal().half_band_c(), s.thermal().half_band_c(), "theta_0");
        expect_bernoulli(on, 0.5, "q_0");
        const std::vector<std::pair<std::string, const std::vector<double>*>> all{
            {"T_e,min", &room_min},
            {"T_e,max", &room_max},
            {"cooled", &cooled},
            {"theta_0", &theta},
            {"q_0", &on}};
        for (std::size_t i = 0; i < all.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                expect_uncorrelated(*all[i].second, *all[j].second,
                                    all[i].first + " vs " + all[j].first);
    }
}

// Draws of many heater-days: the count of each hour is Poisson with the mean of eq. (5)
// (mean and variance), start minutes uniform over the hour's 60 minutes, durations uniform
// over the whole minutes [tau_s, tau_l], flows uniform on [w_min, w_max], and the three
// uncorrelated.
TEST(HouseholdDistributions, EverySampledDrawQuantity) {
    Scenario s = test::paper_scenario();
    s.demand().draw_min_duration_min = 2;
    s.demand().draw_max_duration_min = 7;
    s.demand().draw_min_flow_lpm = 3.0;
    s.demand().draw_max_flow_lpm = 15.0;
    const DrawModel model(s, test::paper_inputs().hot_water_share_percent);
    constexpr int HEATER_DAYS = 8000;
    const std::uint32_t type = subaggregate_type_id("D", "80l");
    std::vector<std::vector<double>> per_hour(24);
    std::vector<double> start, duration, flow;
    for (int j = 0; j < HEATER_DAYS; ++j) {
        std::array<int, 24> count{};
        model.for_each_draw(s.run().seed, Stream::HeaterDraws, type, std::uint32_t(j / 6),
                            std::uint32_t(j % 6), [&](const Draw& d) {
                                ++count[std::size_t(d.start_minute / 60)];
                                start.push_back(d.start_minute % 60);
                                duration.push_back(d.duration_min);
                                flow.push_back(d.flow_lpm);
                            });
        for (int h = 0; h < 24; ++h) per_hour[std::size_t(h)].push_back(count[std::size_t(h)]);
    }
    const double n = HEATER_DAYS;
    for (int h = 0; h < 24; ++h) {
        SCOPED_TRACE(testing::Message() << "hour " << h);
        const double lambda = model.mean_draws(h);
        const Moments m = moments(per_hour[std::size_t(h)]);
        if (lambda == 0.0) {
            EXPECT_EQ(m.mean, 0.0);
            continue;
        }
        // Poisson: variance lambda; the sample variance's SE is sqrt((lambda + 2 lambda^2)/n).
        EXPECT_NEAR(m.mean, lambda, Z * std::sqrt(lambda / n));
        EXPECT_NEAR(m.var, lambda, Z * std::sqrt((lambda + 2 * lambda * lambda) / n));
    }
    ASSERT_GT(start.size(), 15000u);
    const double draws = double(start.size());
    // Discrete uniforms: each value's share.
    const auto expect_each_value = [&](const std::vector<double>& x, int lo, int hi,
                                       const std::string& what) {
        SCOPED_TRACE(what);
        const double p = 1.0 / (hi - lo + 1);
        for (int v = lo; v <= hi; ++v) {
            const double share = double(std::count(x.begin(), x.end(), double(v))) / draws;
            EXPECT_NEAR(share, p, Z * std::sqrt(p * (1 - p) / draws)) << "value " << v;
        }
        EXPECT_EQ(std::count_if(x.begin(), x.end(), [&](double v) { return v < lo || v > hi; }), 0);
    };
    expect_each_value(start, 0, 59, "start minute within the hour");
    expect_each_value(duration, s.demand().draw_min_duration_min, s.demand().draw_max_duration_min,
                      "duration");
    expect_uniform(flow, s.demand().draw_min_flow_lpm, s.demand().draw_max_flow_lpm, "flow");
    expect_uncorrelated(start, duration, "start vs duration");
    expect_uncorrelated(start, flow, "start vs flow");
    expect_uncorrelated(duration, flow, "duration vs flow");
}

}  // namespace
}  // namespace ewhflex
