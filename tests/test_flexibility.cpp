// Sliding-window flexibility (docs/model.md §10) against a brute-force minimum over the
// periodic day, including windows that wrap past midnight and negative margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "flexibility.hpp"

namespace ewhflex {
namespace {

constexpr int DAY = 1440;

double brute_min(const std::vector<double>& margin, int start, int window) {
    double m = std::numeric_limits<double>::infinity();
    for (int k = 0; k < window; ++k) m = std::min(m, margin[std::size_t((start + k) % DAY)]);
    return m;
}

TEST(Flexibility, MatchesBruteForceOnRandomMargins) {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> noise(0.0, 1.0);
    const std::vector<int> windows{1, 15, 30, 45, 60, 97, 180};
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> margin(DAY);
        // A smooth daily shape plus noise; some trials mostly negative.
        const double offset = (trial % 4 == 0) ? -3.0 : 2.0;
        for (int t = 0; t < DAY; ++t)
            margin[t] = offset + 2.0 * std::sin(2 * 3.14159265358979 * t / DAY * (1 + trial % 3)) +
                        noise(rng);
        for (int step : {15, 60, 7}) {
            const auto points = window_flexibility(margin, windows, step);
            const int starts = (DAY + step - 1) / step;
            ASSERT_EQ(points.size(), windows.size() * std::size_t(starts));
            std::size_t i = 0;
            for (int w : windows) {
                for (int start = 0; start < DAY; start += step, ++i) {
                    const FlexPoint& p = points[i];
                    ASSERT_EQ(p.window_min, w);  // ordered by window, then start
                    ASSERT_EQ(p.start_min, start);
                    const double raw = brute_min(margin, start, w);
                    EXPECT_EQ(p.raw_min_mw, raw) << "window " << w << " start " << start;
                    EXPECT_EQ(p.flex_mw, std::max(0.0, raw));
                    EXPECT_GE(p.flex_mw, 0.0);
                }
            }
        }
    }
}

TEST(Flexibility, WindowsWrapPastMidnight) {
    std::vector<double> margin(DAY, 5.0);
    margin[10] = -2.0;   // just after midnight
    margin[1430] = 1.0;  // just before midnight
    const std::vector<int> windows{15, 60};
    const auto points = window_flexibility(margin, windows, 15);
    auto at = [&](int window, int start) {
        for (const FlexPoint& p : points)
            if (p.window_min == window && p.start_min == start) return p;
        ADD_FAILURE() << "no point " << window << "/" << start;
        return FlexPoint{};
    };
    // 23:45 + 15 min covers 1425..1439: sees 1.0 but not minute 10.
    EXPECT_EQ(at(15, 1425).raw_min_mw, 1.0);
    // 23:45 + 60 min covers 1425..1439 and 0..44: minute 10 is in the window.
    EXPECT_EQ(at(60, 1425).raw_min_mw, -2.0);
    EXPECT_EQ(at(60, 1425).flex_mw, 0.0);
    EXPECT_EQ(at(60, 1395).raw_min_mw, -2.0);  // 1395..1439 and 0..14
    EXPECT_EQ(at(60, 1380).raw_min_mw, 1.0);   // 1380..1439 exactly: no wrap
    EXPECT_EQ(at(15, 0).raw_min_mw, -2.0);
    EXPECT_EQ(at(15, 15).raw_min_mw, 5.0);
    EXPECT_EQ(at(15, 15).flex_mw, 5.0);
}

TEST(Flexibility, LongerWindowsNeverOfferMore) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 4.0);
    std::vector<double> margin(DAY);
    for (double& m : margin) m = u(rng);
    const std::vector<int> windows{15, 30, 45, 60};
    const auto points = window_flexibility(margin, windows, 15);
    const std::size_t starts = DAY / 15;
    for (std::size_t w = 1; w < windows.size(); ++w)
        for (std::size_t s = 0; s < starts; ++s) {
            EXPECT_LE(points[w * starts + s].raw_min_mw, points[(w - 1) * starts + s].raw_min_mw);
            EXPECT_LE(points[w * starts + s].flex_mw, points[(w - 1) * starts + s].flex_mw);
        }
}

}  // namespace
}  // namespace ewhflex
