// The Monte Carlo interval (engine/base/interval.hpp, docs/model.md): the Student-t method itself
// on samples with a known mean, and the engine's intervals on a case whose answer is known
// from a 10x larger run: they cover it at about the stated rate and shrink like 1/sqrt(N).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "data_table.hpp"
#include "flexibility_table.hpp"
#include "interval.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

TEST(Interval, StudentTQuantileAndStandardError) {
    const Interval i(10);
    EXPECT_NEAR(i.t_quantile(), 2.2621571627, 1e-9);  // t(0.975, 9)
    const std::vector<double> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    // sd = sqrt(82.5 / 9), SE = sd / sqrt(10)
    EXPECT_NEAR(i.standard_error(v), std::sqrt(82.5 / 9.0) / std::sqrt(10.0), 1e-12);
    EXPECT_NEAR(i.half_width(v), 2.2621571627 * std::sqrt(82.5 / 9.0) / std::sqrt(10.0), 1e-8);
    EXPECT_TRUE(std::isnan(Interval(1).half_width(std::vector<double>{3.0})));
}

// A bias that scales as 1/sqrt(heaters) (the minimum over a window of noisy minutes) is
// sqrt(R) times larger in a replica of 1/R of the heaters than in the full sample, so the
// full estimate's bias is (mean of the replicas - full) / (sqrt(R) - 1): here truth 0, the
// full sample biased by b, its replicas by sqrt(R) b.
TEST(Interval, BiasOfTheFullEstimateFromTheReplicas) {
    EXPECT_DOUBLE_EQ(Interval(4).bias(std::vector<double>{1, 3, 2, 2}, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(Interval(9).bias(std::vector<double>(9, 1.5), 0.5), 0.5);
    EXPECT_DOUBLE_EQ(Interval(9).bias(std::vector<double>(9, -1.5), -0.5), -0.5);
    EXPECT_EQ(Interval(1).bias(std::vector<double>{3.0}, 2.0), 0.0);
}

// Normal replicas with a known mean: the interval mean +- t*SE covers it 95 % of the time.
TEST(Interval, CoversAKnownMeanAtTheStatedRate) {
    const int trials = 20000, replicas = 10;
    const Interval interval(replicas);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(3.0, 2.0);
    int covered = 0;
    for (int t = 0; t < trials; ++t) {
        std::vector<double> v(replicas);
        double mean = 0.0;
        for (double& x : v) mean += (x = normal(rng)) / replicas;
        covered += std::abs(mean - 3.0) <= interval.half_width(v);
    }
    const double rate = double(covered) / trials;
    const double se = std::sqrt(0.95 * 0.05 / trials);
    EXPECT_NEAR(rate, 0.95, 4.0 * se);
}

// One sub-aggregate type (zone B, one class with 100 % diffusion) in one area, August.
class OneType : public ::testing::Test {
  protected:
    void SetUp() override {
        s_ = test::paper_scenario();
        s_.data().classes_csv = dir_.write(
            "classes.csv",
            "class,model,capacity_l,power_kw,standing_loss_kwh_per_day,loss_test_water_c,"
            "loss_test_ambient_c,diffusion_percent\n80l,ARISTON PRO ECO R 80 V/3,80,1.2,1.35,65,"
            "20,100\n");
        s_.data().areas_csv = dir_.write("areas.csv", "area,installed_mw,B\nTest,100,100\n");
        s_.run().areas = {"Test"};
        s_.run().months = {8};
        s_.run().t0min_profiles = 1000;
        s_.flexibility().windows_min = {15};
        in_ = load_inputs(s_);
    }
    std::vector<FlexPoint> up(long heaters, std::uint32_t seed) {
        Scenario s = s_;
        s.run().heaters = heaters;
        s.run().seed = seed;
        return run_model(s, in_, kernels::select_kernel(""))
            .area_months.at(0)
            .flex[std::size_t(Direction::Up)];
    }
    test::TempDir dir_;
    Scenario s_;
    Inputs in_;
};

// The profiles' standard errors are the replicas' spread: positive in every minute and halved
// by four times the heaters (1/sqrt(N)).
TEST_F(OneType, ProfileStandardErrorsShrinkLikeOneOverSqrtN) {
    const auto mean_se = [&](long heaters) {
        Scenario s = s_;
        s.run().heaters = heaters;
        const AreaMonth am = run_model(s, in_, kernels::select_kernel("")).area_months.at(0);
        double sum = 0;
        int zero = 0;
        for (const std::vector<double>& se : am.profile_se_mw)
            for (double v : se) {
                zero += v <= 0.0;
                sum += v;
            }
        EXPECT_EQ(zero, 0) << heaters << " heaters";
        return sum / (OPERATING_CONDITIONS * kernels::MINUTES_PER_DAY);
    };
    EXPECT_NEAR(mean_se(3200) / mean_se(12800), 2.0, 0.3);
}

// The upward margin does not depend on T_0^min, so runs with other seeds estimate the same
// quantity; the 10x larger run is the reference. Its own noise (1/sqrt(10) of a small run's)
// widens the spread of estimate - reference by sqrt(1 + 1/10), so the expected coverage of a
// 95 % interval is P(|Z| < 1.96 / 1.049) = 0.938.
TEST_F(OneType, IntervalsCoverTheReferenceAndShrinkLikeOneOverSqrtN) {
    const long small = 3200;
    const std::vector<FlexPoint> reference = up(10 * small, 1000);
    const int seeds = 16;
    std::vector<double> per_seed;
    double width_small = 0.0;
    for (int k = 0; k < seeds; ++k) {
        const std::vector<FlexPoint> p = up(small, std::uint32_t(1 + k));
        int covered = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            covered += reference[i].raw_min_mw >= p[i].raw_lo_mw &&
                       reference[i].raw_min_mw <= p[i].raw_hi_mw;
            width_small += (p[i].raw_hi_mw - p[i].raw_lo_mw) / double(p.size() * seeds);
        }
        per_seed.push_back(double(covered) / double(p.size()));
    }
    double mean = 0.0, var = 0.0;
    for (double c : per_seed) mean += c / seeds;
    for (double c : per_seed) var += (c - mean) * (c - mean) / (seeds - 1);
    const double se = std::max(std::sqrt(var / seeds), std::sqrt(0.938 * 0.062 / 96.0 / seeds));
    EXPECT_NEAR(mean, 0.938, 4.0 * se) << "coverage of the reference, per-seed SE " << se;

    // 4x the heaters: intervals half as wide. The width is t * sd(replicas) / sqrt(R): each
    // start's sd has a relative SE of 1/sqrt(2 (R - 1)) = 0.24; averaged over the starts of
    // several seeds the mean width is known to a few percent; the bound allows 4 sigma of
    // 0.24 / sqrt(8 effectively independent values) on each side.
    double width_large = 0.0;
    for (int k = 0; k < 4; ++k) {
        const std::vector<FlexPoint> p = up(4 * small, std::uint32_t(101 + k));
        for (const FlexPoint& f : p) width_large += (f.raw_hi_mw - f.raw_lo_mw) / (4.0 * 96.0);
    }
    const double ratio = width_small / width_large;
    const double rel = 0.24 / std::sqrt(8.0);
    EXPECT_NEAR(ratio, 2.0, 2.0 * 4.0 * rel)
        << "width at N " << width_small << ", at 4N " << width_large;
}

}  // namespace
}  // namespace ewhflex
