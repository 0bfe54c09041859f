// Both directions and both sides of every window (docs/model.md §10 and §19): each event
// metric and each window minimum is computed by hand, for up and for down, on data whose
// extreme lies just outside the window (the minute before it, the first minute after it, the
// first minute past the horizon) and whose extreme inside lies on the window's first or last
// minute, so that a bound moved by one minute either way changes the result.
#include <gtest/gtest.h>

#include <vector>

#include "area_profiles.hpp"
#include "condition_kinds.hpp"
#include "condition_tallies.hpp"
#include "event_results.hpp"
#include "flexibility.hpp"
#include "interval.hpp"

namespace ewhflex {
namespace {

constexpr double EPS = 1e-12;

struct Expected {
    double delivered, window_energy, rebound_peak, rebound_energy, net_energy;
    int recovery;
};

void expect_metrics(const EventSpec& spec, const std::vector<double>& delta, const Expected& x) {
    SCOPED_TRACE(direction_kind(spec.direction).name);
    EventResult r;
    event_metrics(spec, delta, r);
    EXPECT_NEAR(r.delivered_mw, x.delivered, EPS);
    EXPECT_NEAR(r.window_energy_mwh, x.window_energy / 60.0, EPS);
    EXPECT_NEAR(r.delivered_mean_mw, x.window_energy / spec.window_min, EPS);
    EXPECT_NEAR(r.rebound_peak_mw, x.rebound_peak, EPS);
    EXPECT_NEAR(r.rebound_energy_mwh, x.rebound_energy / 60.0, EPS);
    EXPECT_NEAR(r.net_energy_mwh, x.net_energy / 60.0, EPS);
    EXPECT_EQ(r.recovery_min, x.recovery);
}

// A window of 3 minutes (t = 0, 1, 2) and a horizon of 4 (t = 3 .. 6). Each deviation has one
// more minute, t = 7, past the horizon: no metric may read it. Energies are in MW-minutes.
TEST(EventWindows, EveryMetricOfBothDirectionsAtBothEndsOfItsWindow) {
    const EventSpec up{Direction::Up, 600, 3, 4}, down{Direction::Down, 600, 3, 4};
    // Up: the window's lowest on its first minute, lower values in the first minute after it
    // and past the horizon; the rebound's highest on its first minute, a higher one past the
    // horizon.
    const std::vector<double> a{1, 4, 2, -5, 3, -1, 0, -100};
    // delivered 1 (not 2 from t = 1 on, not -5 with t = 3), window 1 + 4 + 2; rebound -delta
    // = 5, -3, 1, 0 (not 100 from t = 7): peak 5, energy 6, 90 % (5.4) reached at t = 5;
    // net 1 + 4 + 2 - 5 + 3 - 1 + 0 (not -100).
    expect_metrics(up, a, {1, 7, 5, 6, 4, 3});
    // Down: s delta = -1, -4, -2 in the window; rebound +delta = -5, 3, -1, 0: peak 3 (t = 4),
    // energy 3, reached at t = 4.
    expect_metrics(down, a, {-4, -7, 3, 3, 4, 2});
    // Down: the window's lowest (-9) on its last minute, a lower one (-10) in the first
    // minute after it; the rebound's highest on its first minute, a higher one past the
    // horizon, and a large opposite deviation in the window's last minute that the rebound
    // must not count.
    const std::vector<double> b{3, -1, 9, 10, 6, -2, 1, 50};
    // s delta = -3, 1, -9: delivered -9, window -11; rebound 10, 6, -2, 1: peak 10 (not 50),
    // energy 17 (not 26 with t = 2), 90 % (15.3) reached at t = 4; net 26 (not 76).
    expect_metrics(down, b, {-9, -11, 10, 17, 26, 2});
    // Up: delivered -1, window 11; rebound -delta = -10, -6, 2, -1: peak 2, energy 2 at t = 5.
    expect_metrics(up, b, {-1, 11, 2, 2, 26, 3});
    // No rebound at all: peak and energy 0 (not the largest negative), recovery 0.
    expect_metrics(up, {1, 1, 1, 2, 3, 4, 5, -7}, {1, 3, 0, 0, 17, 0});
}

// Steady profiles of one type (1 MW per heater on, one sample): the base 50 MW all day; the
// max-OC 60 MW (up margin 10) but 51 at 23:49, 57 at 23:50, 58 at 00:09 and 52 at 00:10; the
// min-OC 40 MW (down margin 10) but 49 at 09:59, 44 at 10:00, 43 at 10:29 and 48 at 10:30.
ConditionTallies steady_tallies() {
    ConditionTallies t(1, 1);
    for (int m = 0; m < 1440; ++m) {
        t(0, 0, BASE).on[m] = 50;
        t(0, 0, MAX).on[m] = 60;
        t(0, 0, MIN).on[m] = 40;
    }
    t(0, 0, MAX).on[1429] = 51;
    t(0, 0, MAX).on[1430] = 57;
    t(0, 0, MAX).on[9] = 58;
    t(0, 0, MAX).on[10] = 52;
    t(0, 0, MIN).on[599] = 49;
    t(0, 0, MIN).on[600] = 44;
    t(0, 0, MIN).on[629] = 43;
    t(0, 0, MIN).on[630] = 48;
    return t;
}

// The up window 23:50 + 20 min wraps past midnight (1430 .. 1439, 0 .. 9); the down window is
// 10:00 + 30 min. Each lowest margin lies on the window's first minute, the next lowest on its
// last, and lower ones one minute before and one minute after it.
TEST(EventWindows, MarginsPotentialsAndFlexibilityOfBothDirectionsAtBothEnds) {
    const AreaProfiles steady(Eigen::MatrixXd::Ones(1, 1), steady_tallies(), 1.0);
    const std::vector<double> up = margin_mw(steady, 0, 0, direction_kind(Direction::Up));
    const std::vector<double> down = margin_mw(steady, 0, 0, direction_kind(Direction::Down));
    ASSERT_EQ(up.size(), 1440u);
    EXPECT_EQ(up[1429], 1.0);  // P^max - P^b
    EXPECT_EQ(up[600], 10.0);
    EXPECT_EQ(down[600], 6.0);  // P^b - P^min
    EXPECT_EQ(down[1429], 10.0);

    const EventSpec up_event{Direction::Up, 1430, 20, 5}, down_event{Direction::Down, 600, 30, 5};
    EventAccumulator acc({up_event, down_event}, 1, 1, {50, 50}, 100, 1);
    const std::vector<EventResult> events = acc.results({8}, steady, Interval(2));
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].potential_mw, 7.0);  // a bound moved by one minute takes in 1 or 2
    EXPECT_EQ(events[1].potential_mw, 6.0);  // likewise; the up margin would give 10

    // flexibility.csv's points of the same windows: the same minima, and the energies.
    const std::vector<int> windows{20, 30};
    const auto at = [&](const std::vector<FlexPoint>& points, int window, int start) {
        for (const FlexPoint& p : points)
            if (p.window_min == window && p.start_min == start) return p;
        ADD_FAILURE() << "no point " << window << "/" << start;
        return FlexPoint{};
    };
    const std::vector<FlexPoint> up_points = window_flexibility(up, windows, 10);
    const std::vector<FlexPoint> down_points = window_flexibility(down, windows, 10);
    const FlexPoint u = at(up_points, 20, 1430), d = at(down_points, 30, 600);
    EXPECT_EQ(u.raw_min_mw, events[0].potential_mw);
    EXPECT_EQ(d.raw_min_mw, events[1].potential_mw);
    EXPECT_NEAR(u.energy_mwh, (7.0 + 18 * 10.0 + 8.0) / 60.0, EPS);
    EXPECT_NEAR(d.energy_mwh, (6.0 + 28 * 10.0 + 7.0) / 60.0, EPS);
    // The neighbouring starts take in the minute before or after.
    EXPECT_EQ(at(up_points, 20, 1420).raw_min_mw, 1.0);
    EXPECT_EQ(at(up_points, 20, 0).raw_min_mw, 2.0);
    EXPECT_EQ(at(down_points, 30, 590).raw_min_mw, 1.0);
    EXPECT_EQ(at(down_points, 30, 610).raw_min_mw, 2.0);
}

// A window's minimum and energy over the periodic day, with a start step that does not divide
// the day: starts 0, 7, ..., 1435; the window from 1435 wraps to minutes 0 .. 2.
TEST(EventWindows, FlexibilityWindowMinimumAndEnergyAtBothEndsAndAcrossMidnight) {
    std::vector<double> margin(1440, 9.0);
    margin[1434] = -5.0;  // just before the window from 1435
    margin[1435] = 3.0;   // its first minute
    margin[2] = 4.0;      // its last minute (1435 + 8 - 1 = 1442 = 2 mod 1440)
    margin[3] = -4.0;     // just after it
    const std::vector<FlexPoint> points = window_flexibility(margin, std::vector<int>{8}, 7);
    ASSERT_EQ(points.size(), 206u);  // ceil(1440 / 7)
    const FlexPoint& p = points.back();
    ASSERT_EQ(p.start_min, 1435);
    EXPECT_EQ(p.raw_min_mw, 3.0);
    EXPECT_EQ(p.flex_mw, 3.0);
    EXPECT_NEAR(p.energy_mwh, (3.0 + 6 * 9.0 + 4.0) / 60.0, EPS);
    // The window from 1428 ends at 1435: it sees -5 at 1434; the one from 0 sees -4 at 3.
    EXPECT_EQ(points[204].raw_min_mw, -5.0);
    EXPECT_EQ(points[204].flex_mw, 0.0);
    EXPECT_NEAR(points[204].energy_mwh, (6 * 9.0 - 5.0 + 3.0) / 60.0, EPS);
    EXPECT_EQ(points[0].raw_min_mw, -4.0);
    EXPECT_NEAR(points[0].energy_mwh, (9.0 + 9.0 + 4.0 - 4.0 + 4 * 9.0) / 60.0, EPS);
}

}  // namespace
}  // namespace ewhflex
