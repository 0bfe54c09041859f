// The draw model of Sec. II.D (docs/model.md §4) over many heater-days: Poisson counts per
// hour with mean (5), the mixed daily volume, the ranges of start, duration and flow, and
// determinism of the counter-based streams.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <vector>

#include "block_inputs.hpp"
#include "demand_table.hpp"
#include "draw_model.hpp"
#include "kernel_table.hpp"
#include "random_streams.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

constexpr int HEATER_DAYS = 20000;

struct DayDraws {
    std::array<int, 24> per_hour{};
    double volume_l = 0.0;
    std::vector<Draw> draws;
};

DayDraws draws_of(const DrawModel& m, std::uint32_t seed, Stream stream, std::uint32_t type,
                  std::uint32_t heater, std::uint32_t day) {
    DayDraws d;
    m.for_each_draw(seed, stream, type, heater, day, [&](const Draw& x) {
        d.draws.push_back(x);
        d.per_hour[x.start_minute / 60] += 1;
        d.volume_l += double(x.flow_lpm) * x.duration_min;
    });
    return d;
}

class Draws : public ::testing::Test {
  protected:
    const Scenario& s = test::paper_scenario();
    const Inputs& in = test::paper_inputs();
    DrawModel model{s, in.hot_water_share_percent};
    std::uint32_t type = subaggregate_type_id("B", "80l");
};

TEST_F(Draws, MeanDrawsFollowEquation5) {
    // eq. (5): n(h) = w_d w%(h)/100 * 4 / ((tau_s + tau_l)(w_min + w_max)).
    double daily = 0.0;
    for (int h = 0; h < 24; ++h) {
        const double n = s.demand().daily_volume_l * in.hot_water_share_percent[h] / 100.0 * 4.0 /
                         ((s.demand().draw_min_duration_min + s.demand().draw_max_duration_min) *
                          (s.demand().draw_min_flow_lpm + s.demand().draw_max_flow_lpm));
        EXPECT_NEAR(model.mean_draws(h), n, 1e-12 * (1.0 + n)) << "hour " << h;
        daily += model.mean_draws(h);
    }
    // Mean draw volume 5.5 min * 8 l/min = 44 l, so 142 l/day is 142/44 draws.
    EXPECT_NEAR(daily * 5.5 * 8.0, 142.0, 1e-9);
    EXPECT_EQ(model.max_duration_min(), 10);
}

TEST_F(Draws, CountsVolumeAndRangesOverManyHeaterDays) {
    std::array<double, 24> sum{}, sum_sq{};
    double volume = 0.0, volume_sq = 0.0;
    std::array<long, 11> duration_count{};
    long total = 0;
    double flow_sum = 0.0;
    for (int j = 0; j < HEATER_DAYS; ++j) {
        // Heaters and days both vary: 2000 heaters x 10 days.
        const DayDraws d = draws_of(model, s.run().seed, Stream::HeaterDraws, type,
                                    std::uint32_t(j / 10), std::uint32_t(j % 10));
        int previous_hour = 0;
        for (const Draw& x : d.draws) {
            ASSERT_GE(x.start_minute, 0);
            ASSERT_LT(x.start_minute, 1440);
            ASSERT_GE(x.start_minute / 60, previous_hour) << "draws come in hour order";
            previous_hour = x.start_minute / 60;
            ASSERT_GE(x.duration_min, 1);
            ASSERT_LE(x.duration_min, 10);
            ASSERT_GE(x.flow_lpm, 4.0f);
            ASSERT_LE(x.flow_lpm, 12.0f);
            ++duration_count[std::size_t(x.duration_min)];
            flow_sum += x.flow_lpm;
            ++total;
        }
        for (int h = 0; h < 24; ++h) {
            sum[h] += d.per_hour[h];
            sum_sq[h] += double(d.per_hour[h]) * d.per_hour[h];
        }
        volume += d.volume_l;
        volume_sq += d.volume_l * d.volume_l;
    }
    const double n = HEATER_DAYS;
    auto standard_error = [n](double s1, double s2) {
        const double mean = s1 / n;
        return std::sqrt(std::max(0.0, s2 / n - mean * mean) / (n - 1));
    };
    for (int h = 0; h < 24; ++h) {
        const double expected = model.mean_draws(h);
        if (expected == 0.0) {
            EXPECT_EQ(sum[h], 0.0) << "hour " << h << " has no demand";
            continue;
        }
        // 5 sample standard errors; the Poisson value sqrt(n/N) is a lower bound check.
        const double se = std::max(standard_error(sum[h], sum_sq[h]), std::sqrt(expected / n));
        EXPECT_NEAR(sum[h] / n, expected, 5 * se) << "hour " << h;
    }
    EXPECT_NEAR(volume / n, s.demand().daily_volume_l, 5 * standard_error(volume, volume_sq));
    // Durations uniform on 1..10 (binomial SE per value), flows uniform on [4, 12].
    for (int k = 1; k <= 10; ++k)
        EXPECT_NEAR(double(duration_count[std::size_t(k)]) / total, 0.1,
                    5 * std::sqrt(0.1 * 0.9 / total))
            << "duration " << k;
    EXPECT_NEAR(flow_sum / total, 8.0, 5 * (8.0 / std::sqrt(12.0)) / std::sqrt(double(total)));
}

TEST_F(Draws, StartMinutesAreUniformWithinTheHour) {
    std::array<long, 60> offset{};
    long total = 0;
    for (int j = 0; j < HEATER_DAYS; ++j)
        model.for_each_draw(s.run().seed, Stream::HeaterDraws, type, std::uint32_t(j), 0,
                            [&](const Draw& x) {
                                ++offset[std::size_t(x.start_minute % 60)];
                                ++total;
                            });
    // Chi-square over 60 cells: mean 59, sd sqrt(118); 5 sd above the mean.
    const double e = double(total) / 60.0;
    double chi2 = 0.0;
    for (long o : offset) chi2 += (o - e) * (o - e) / e;
    EXPECT_LT(chi2, 59.0 + 5.0 * std::sqrt(2.0 * 59.0));
}

TEST_F(Draws, SameIdentitySameDraws) {
    for (std::uint32_t heater : {0u, 1u, 777u, 123456u}) {
        const DayDraws a = draws_of(model, s.run().seed, Stream::HeaterDraws, type, heater, 3);
        const DrawModel other(s, in.hot_water_share_percent);
        const DayDraws b = draws_of(other, s.run().seed, Stream::HeaterDraws, type, heater, 3);
        ASSERT_EQ(a.draws.size(), b.draws.size());
        for (std::size_t k = 0; k < a.draws.size(); ++k) {
            EXPECT_EQ(a.draws[k].start_minute, b.draws[k].start_minute);
            EXPECT_EQ(a.draws[k].duration_min, b.draws[k].duration_min);
            EXPECT_EQ(std::bit_cast<std::uint32_t>(a.draws[k].flow_lpm),
                      std::bit_cast<std::uint32_t>(b.draws[k].flow_lpm));
        }
    }
}

TEST_F(Draws, DifferentIdentitiesGiveIndependentDraws) {
    // Over many heater-days, changing the seed, stream, type, heater or day changes the draws.
    auto signature = [&](std::uint32_t seed, Stream stream, std::uint32_t t, std::uint32_t day) {
        double v = 0.0;
        for (std::uint32_t j = 0; j < 200; ++j)
            v += draws_of(model, seed, stream, t, j, day).volume_l;
        return v;
    };
    const double base = signature(s.run().seed, Stream::HeaterDraws, type, 0);
    EXPECT_NE(base, signature(s.run().seed + 1, Stream::HeaterDraws, type, 0));
    EXPECT_NE(base, signature(s.run().seed, Stream::T0minDraws, type, 0));
    EXPECT_NE(base,
              signature(s.run().seed, Stream::HeaterDraws, subaggregate_type_id("C", "80l"), 0));
    EXPECT_NE(base, signature(s.run().seed, Stream::HeaterDraws, type, 1));
}

TEST_F(Draws, PoissonInversionMatchesTheCumulativeDistribution) {
    // Word x maps to k with P(N < k) <= u < P(N <= k), u = uniform01_double(x).
    for (int h : {0, 7, 12, 19}) {
        const double lambda = model.mean_draws(h);
        for (std::uint32_t x : {0u, 1u, 0x40000000u, 0x80000000u, 0xC0000000u, 0xFFFFFFFFu,
                                0x12345678u, 0xDEADBEEFu}) {
            const double u = uniform01_double(x);
            double p = std::exp(-lambda), cdf = p;
            int k = 0;
            while (u >= cdf && k < 63) {
                ++k;
                p *= lambda / k;
                cdf += p;
            }
            EXPECT_EQ(model.poisson(x, h), k) << "hour " << h << ", word " << x;
        }
    }
}

// The block's minute-major flow rows (built with the kernels' batched generator) against the
// draws of for_each_draw added one by one, including what runs past midnight into the next day.
class FlowRowsKernel : public test::KernelTest {};

TEST_P(FlowRowsKernel, RowsAreTheSumOfEachHeatersDraws) {
    const kernels::Kernel& k = kernel();
    const Scenario& s = test::paper_scenario();
    const DrawModel model(s, test::paper_inputs().hot_water_share_percent);
    const int tail = model.max_duration_min();
    const int rows = kernels::MINUTES_PER_DAY + tail;
    constexpr int B = kernels::BLOCK_HEATERS;
    for (const auto& [first, active] : {std::pair{0L, 64}, std::pair{192L, 50}}) {
        const BlockId id{s.run().seed, subaggregate_type_id("D", "100l"), first, active};
        FlowRows flows(tail);
        std::vector<std::vector<float>> expected(B, std::vector<float>(std::size_t(rows), 0.0f));
        int past_midnight = 0;
        for (std::uint32_t day = 0; day < 4; ++day) {
            flows.add_day(model, id, day, k.philox_batch);
            for (int i = 0; i < active; ++i)
                model.for_each_draw(s.run().seed, Stream::HeaterDraws, id.type_id,
                                    std::uint32_t(first + i), day, [&](const Draw& d) {
                                        for (int m = d.start_minute;
                                             m < d.start_minute + d.duration_min; ++m)
                                            expected[std::size_t(i)][std::size_t(m)] += d.flow_lpm;
                                        past_midnight += d.start_minute + d.duration_min > 1440;
                                    });
            for (int i = 0; i < B; ++i)
                for (int m = 0; m < rows; ++m)
                    ASSERT_EQ(
                        std::bit_cast<std::uint32_t>(flows.data()[m * B + i]),
                        std::bit_cast<std::uint32_t>(expected[std::size_t(i)][std::size_t(m)]))
                        << k.name << ": heater " << first + i << ", day " << day << ", minute "
                        << m;
            flows.next_day();
            for (auto& e : expected) {
                std::copy(e.begin() + kernels::MINUTES_PER_DAY, e.end(), e.begin());
                std::fill(e.begin() + tail, e.end(), 0.0f);
            }
        }
        // The draws of the late evening must have reached into the next day somewhere.
        EXPECT_GT(past_midnight, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, FlowRowsKernel, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
