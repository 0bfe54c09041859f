// T_0^min of Sec. II.E (docs/model.md §7): the closed form of eq. (10) against a numerical
// root, the maximum over quarters, and the nearest-rank 99th percentile of the quarter volumes
// against a brute force that keeps every value.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "draw_model.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "t0min.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

constexpr double EPS = 0x1p-52;

// g(x) = ln(x - To) - k (T* - To)/(x - To) - ln(T* - To), increasing in x > To; eq. (10) is g = 0.
double g(double x, double k, double cold, double desired) {
    return std::log(x - cold) - k * (desired - cold) / (x - cold) - std::log(desired - cold);
}

// Bisection in double on [T*, To + (T* - To)(1 + k)]: g(T*) = -k <= 0 and, with y = 1 + k,
// g = ln(1 + k) - k/(1 + k) > 0 for k > 0.
double root_by_bisection(double k, double cold, double desired) {
    double lo = desired, hi = cold + (desired - cold) * (1.0 + k);
    for (int i = 0; i < 2000 && hi - lo > 0.0; ++i) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        (g(mid, k, cold, desired) < 0.0 ? lo : hi) = mid;
    }
    return lo + (hi - lo) / 2;
}

TEST(T0min, ClosedFormMatchesTheRootOfEquation10) {
    const double desired = 40.0;
    for (double cold : {5.0, 13.64, 22.89, 30.0}) {
        for (double log10k = -4.0; log10k <= std::log10(50.0) + 1e-12; log10k += 0.05) {
            const double k = std::pow(10.0, log10k);
            for (double capacity : {50.0, 80.0, 100.0}) {
                const double closed = t0min_quarter_c(k * capacity, capacity, cold, desired);
                const double root = root_by_bisection(k, cold, desired);
                // Error of the bisection root: g is evaluated with a few roundings of the size
                // of its terms; divided by g'(x) that is the uncertainty of x. Add a few ulps
                // of x for the closed form itself.
                const double y = root - cold;
                const double terms = std::abs(std::log(y)) + k * (desired - cold) / y +
                                     std::abs(std::log(desired - cold));
                const double slope = 1.0 / y + k * (desired - cold) / (y * y);
                const double tol = 16 * EPS * terms / slope + 16 * EPS * root;
                EXPECT_NEAR(closed, root, tol) << "k " << k << ", To " << cold;
                EXPECT_GT(closed, desired);
                EXPECT_NEAR(g(closed, k, cold, desired), 0.0, 16 * EPS * terms);
            }
        }
    }
}

TEST(T0min, ZeroVolumeGivesDesiredTemperature) {
    EXPECT_EQ(t0min_quarter_c(0.0, 80.0, 13.64, 40.0), 40.0);
    EXPECT_EQ(t0min_quarter_c(0.0, 50.0, 22.0, 45.0), 45.0);
}

TEST(T0min, IncreasesWithVolumeAndDecreasesWithCapacity) {
    double previous = 40.0;
    for (double v = 1.0; v < 400.0; v *= 1.5) {
        const double t = t0min_quarter_c(v, 80.0, 13.64, 40.0);
        EXPECT_GT(t, previous);
        previous = t;
        EXPECT_GT(t0min_quarter_c(v, 50.0, 13.64, 40.0), t0min_quarter_c(v, 100.0, 13.64, 40.0));
    }
}

TEST(T0min, DayValueIsTheMaximumOverAllQuarters) {
    QuarterVolumes v{};
    EXPECT_EQ(t0min_c(v, 80.0, 13.64, 40.0), 40.0);
    for (int trial = 0; trial < 50; ++trial) {
        for (int q = 0; q < QUARTERS_PER_DAY; ++q)
            v[q] = double((q * 7919 + trial * 104729) % 997) / 10.0;  // 0 .. 99.6 l
        const int peak = (trial * 37) % QUARTERS_PER_DAY;             // odd and even quarters alike
        v[peak] = 120.0 + trial;
        double expected = 40.0;
        for (int q = 0; q < QUARTERS_PER_DAY; ++q)
            expected = std::max(expected, t0min_quarter_c(v[q], 80.0, 13.64, 40.0));
        EXPECT_EQ(t0min_c(v, 80.0, 13.64, 40.0), expected);
        EXPECT_EQ(t0min_c(v, 80.0, 13.64, 40.0), t0min_quarter_c(v[peak], 80.0, 13.64, 40.0));
    }
}

// The volumes of every profile, kept in full; the percentile is then a sort.
QuarterVolumes brute_force_p99(const DrawModel& model, std::uint32_t seed, long profiles) {
    std::vector<std::vector<double>> all(QUARTERS_PER_DAY);
    for (long j = 0; j < profiles; ++j) {
        QuarterVolumes volume{};
        model.for_each_draw(seed, Stream::T0minDraws, 0, std::uint32_t(j), 0, [&](const Draw& d) {
            for (int m = d.start_minute; m < d.start_minute + d.duration_min && m < 1440; ++m)
                volume[std::size_t(m / 15)] += d.flow_lpm;
        });
        for (int q = 0; q < QUARTERS_PER_DAY; ++q) all[q].push_back(volume[q]);
    }
    // Nearest rank: the smallest r with r >= 0.99 L, i.e. 100 r >= 99 L.
    long rank = 99 * profiles / 100;
    if (100 * rank < 99 * profiles) ++rank;
    QuarterVolumes p99{};
    for (int q = 0; q < QUARTERS_PER_DAY; ++q) {
        std::sort(all[q].begin(), all[q].end());
        p99[q] = all[q][std::size_t(rank - 1)];
    }
    return p99;
}

class QuarterPercentile : public ::testing::TestWithParam<long> {};

TEST_P(QuarterPercentile, EqualsBruteForceAndIsThreadCountIndependent) {
    const Scenario& s = test::paper_scenario();
    const DrawModel model(s, test::paper_inputs().hot_water_share_percent);
    const long profiles = GetParam();
    const QuarterVolumes expected = brute_force_p99(model, s.run().seed, profiles);
    QuarterVolumes one{}, two{};
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = quarter_volume_p99_l(model, s.run().seed, profiles);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = quarter_volume_p99_l(model, s.run().seed, profiles);
    }
    bool any_positive = false;
    for (int q = 0; q < QUARTERS_PER_DAY; ++q) {
        EXPECT_EQ(one[q], expected[q]) << "quarter " << q;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(two[q]), std::bit_cast<std::uint64_t>(one[q]))
            << "quarter " << q;
        any_positive |= one[q] > 0.0;
    }
    EXPECT_TRUE(any_positive);
}

// 3000 fits one parallel chunk; 10007 spans several, so the merge of thread-local tops runs.
INSTANTIATE_TEST_SUITE_P(Profiles, QuarterPercentile, ::testing::Values(3000L, 10007L));

}  // namespace
}  // namespace ewhflex
