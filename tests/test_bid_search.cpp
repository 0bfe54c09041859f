// The firm bid's search (engine/dispatch/bid_search.hpp, docs/model.md §20) on synthetic fleets
// whose threshold b* is known: it ends with lo <= b* < hi narrower than the tolerance, lo a bid
// shown to hold and hi one shown to fail, every bid inside the bracket; it reads the margins
// and failure minutes (an estimate that is right closes the bracket in two passes) and still
// ends within about twice a bisection's passes when they mislead it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "bid_search.hpp"

namespace ewhflex {
namespace {

// A fleet as the search sees it: bids up to `threshold` hold with `margin(b)` to spare, larger
// ones fail after `held(b)` of the window's minutes.
struct SyntheticFleet {
    double threshold;
    std::function<double(double)> margin;
    std::function<int(double)> held;
};

struct Outcome {
    double lo, hi;
    int passes = 0;
    std::vector<std::vector<double>> bids;  // per pass
};

Outcome search(const SyntheticFleet& f, double hi, int window, double guess = 0.0,
               double spread = 0.0) {
    BidSearch s(hi, window, guess, spread);
    Outcome out;
    while (!s.done()) {
        const std::vector<double> bids = s.next_bids();
        out.bids.push_back(bids);
        EXPECT_FALSE(bids.empty());
        EXPECT_LE(bids.size(), 3u);
        EXPECT_TRUE(std::is_sorted(bids.begin(), bids.end()));
        std::vector<BidProbe> probes;
        for (double b : bids) {
            EXPECT_GT(b, s.lo());
            EXPECT_LT(b, s.hi());
            BidProbe p{b, b <= f.threshold};
            if (p.held)
                p.margin_mw = f.margin(b);
            else
                p.held_minutes = f.held(b);
            probes.push_back(p);
        }
        s.record(probes);
        if (s.passes() > 60) break;
    }
    out.lo = s.lo();
    out.hi = s.hi();
    out.passes = s.passes();
    return out;
}

// The ending every search must reach: lo <= b* < hi, narrower than the tolerance.
void expect_closed(const Outcome& o, double threshold) {
    EXPECT_LE(o.lo, threshold);
    EXPECT_GT(o.hi, threshold);
    EXPECT_LT(o.hi - o.lo, bracket_tolerance(o.hi));
}

// Passes of a bisection with one bid a pass from [0, hi) to the tolerance at b*, and one more.
int bisection_passes(double hi, double threshold) {
    return int(std::ceil(std::log2(hi / bracket_tolerance(threshold)))) + 1;
}

TEST(BidSearch, ToleranceIsATenthOfAMegawattOrTwoPerMilleOfTheUpperEnd) {
    EXPECT_DOUBLE_EQ(bracket_tolerance(10.0), 0.1);
    EXPECT_DOUBLE_EQ(bracket_tolerance(50.0), 0.1);
    EXPECT_DOUBLE_EQ(bracket_tolerance(500.0), 1.0);
    BidSearch narrow(0.0999, 60);
    EXPECT_TRUE(narrow.done());  // a bracket already narrower: b* = 0
    EXPECT_EQ(narrow.lo(), 0.0);
    EXPECT_FALSE(BidSearch(0.1, 60).done());
}

// Bids tried by a search, over all its passes.
std::size_t bids_tried(const Outcome& o) {
    std::size_t n = 0;
    for (const std::vector<double>& pass : o.bids) n += pass.size();
    return n;
}

// The fleet's room under its limit shrinks one for one with the bid (a down bid bound by the
// heaters it may not switch off): the held bids' margins point at b*, and the search takes
// fewer passes and bids than with margins that show nothing.
TEST(BidSearch, MarginsThatShrinkWithTheBidShortenTheSearch) {
    for (double threshold : {3.7, 41.9, 250.0, 612.3}) {
        const double hi = 1.6 * threshold;
        const auto fails_at_once = [](double) { return 0; };
        const Outcome o =
            search({threshold, [=](double b) { return threshold - b; }, fails_at_once}, hi, 60);
        const Outcome blind =
            search({threshold, [](double) { return 0.0; }, fails_at_once}, hi, 60);
        expect_closed(o, threshold);
        expect_closed(blind, threshold);
        EXPECT_LE(o.passes, 6) << threshold;
        EXPECT_LT(o.passes, blind.passes) << threshold;
        EXPECT_LT(bids_tried(o), bids_tried(blind)) << threshold;
    }
}

// The tanks' stored energy bounds the bid (an up bid of hours): a bid above b* runs out after
// b* D / b minutes, while the limit stays far above every bid that holds until the last minute.
// The failure minutes place the next bids near b*.
TEST(BidSearch, FailureMinutesOfAnEnergyBoundBidShortenTheSearch) {
    for (double threshold : {20.6, 175.2, 640.0}) {
        const int window = 240;
        const auto roomy = [=](double) { return 4.0 * threshold; };
        const Outcome o =
            search({threshold, roomy, [=](double b) { return int(window * threshold / b); }},
                   4.0 * threshold, window);
        const Outcome blind =
            search({threshold, roomy, [](double) { return 0; }}, 4.0 * threshold, window);
        expect_closed(o, threshold);
        expect_closed(blind, threshold);
        EXPECT_LE(o.passes, 5) << threshold;
        EXPECT_LT(o.passes, blind.passes) << threshold;
        EXPECT_LT(bids_tried(o), bids_tried(blind)) << threshold;
    }
}

// Most short bids are bound by the first minute's power limit: the first pass tries the top of
// the bracket alone and, when it holds, that ends the search.
TEST(BidSearch, TheFirstPassTriesTheTopOfTheBracket) {
    const double hi = 865.0;
    const SyntheticFleet f{hi - 0.5, [](double) { return 0.4; }, [](double) { return 0; }};
    const Outcome o = search(f, hi, 15);
    ASSERT_EQ(o.passes, 1);
    ASSERT_EQ(o.bids[0].size(), 1u);
    EXPECT_DOUBLE_EQ(o.bids[0][0], hi - 0.99 * bracket_tolerance(hi));
    expect_closed(o, f.threshold);
}

// A guess places the first pass's pair around it: at (1 -+ spread) of it (a replica's search,
// from the replicas before it), or, with no spread (the whole fleet's, from the replicas' mean),
// the pair that closes the bracket when b* lies between them: then one pass ends the search.
TEST(BidSearch, TheFirstPassIsAPairAroundTheGuess) {
    const SyntheticFleet f{101.0, [](double b) { return 101.0 - b; }, [](double) { return 10; }};
    const Outcome spread = search(f, 400.0, 60, 100.0, 0.01);
    ASSERT_GE(spread.bids.size(), 1u);
    ASSERT_EQ(spread.bids[0].size(), 2u);
    EXPECT_DOUBLE_EQ(spread.bids[0][0], 99.0);
    EXPECT_DOUBLE_EQ(spread.bids[0][1], 101.0);
    expect_closed(spread, f.threshold);

    const double close = 0.99 * bracket_tolerance(101.05);
    const Outcome closing = search(f, 400.0, 60, 101.05);
    ASSERT_EQ(closing.passes, 1);
    ASSERT_EQ(closing.bids[0].size(), 2u);
    EXPECT_DOUBLE_EQ(closing.bids[0][0], 101.05 - close / 2);
    EXPECT_DOUBLE_EQ(closing.bids[0][1], 101.05 + close / 2);
    expect_closed(closing, f.threshold);

    // A guess outside the bracket is not used: the first pass tries the top alone.
    for (double spread_of_guess : {0.0, 0.01}) {
        const Outcome outside = search(f, 400.0, 60, 500.0, spread_of_guess);
        ASSERT_EQ(outside.bids[0].size(), 1u);
        expect_closed(outside, f.threshold);
    }
}

// Margins and failure minutes that mislead every estimate, and fleets where nothing holds or
// everything up to the top does: the search still ends closed, within twice the passes of a
// bisection to the tolerance at b* (the midpoint joins every pass that did not halve the
// bracket).
TEST(BidSearch, MisleadingEstimatesStillEndClosed) {
    const int window = 60;
    const std::vector<std::function<double(double)>> margins{
        [](double) { return 0.0; },                          // no room shown, ever
        [](double) { return 1e6; },                          // far more than there is
        [](double b) { return 0.001 * b; },                  // growing with the bid
        [](double b) { return std::fmod(b * 7.3, 50.0); }};  // noise
    const std::vector<std::function<int(double)>> helds{
        [](double) { return 0; },                    // fails at once
        [=](double) { return window - 1; },          // fails at the last minute
        [=](double b) { return int(b) % window; }};  // noise
    for (double threshold : {0.0, 0.05, 2.0, 77.7, 999.0}) {
        const double hi = 1000.0;
        for (const auto& m : margins)
            for (const auto& h : helds) {
                const Outcome o = search({threshold, m, h}, hi, window);
                expect_closed(o, threshold);
                EXPECT_LE(o.passes, 2 * bisection_passes(hi, threshold)) << threshold;
            }
    }
}

// The bids depend on the probes alone: the same probes give the same bids (the engine's bits
// across kernels, threads and ranks rest on it).
TEST(BidSearch, TheSameProbesGiveTheSameBids) {
    const SyntheticFleet f{175.2, [](double b) { return 700.0 - 3.0 * b; },
                           [](double b) { return int(240 * 175.2 / b); }};
    const Outcome a = search(f, 865.0, 240), b = search(f, 865.0, 240);
    EXPECT_EQ(a.bids, b.bids);
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
}

}  // namespace
}  // namespace ewhflex
