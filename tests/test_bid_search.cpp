// The firm bid's search (engine/dispatch/bid_search.hpp, docs/model.md §20) on synthetic fleets
// whose threshold b* is known: it ends with lo <= b* < hi narrower than the tolerance, lo a bid
// shown to hold and hi one shown to fail, every bid inside the bracket; it reads the margins
// and failure minutes (an estimate that is right closes the bracket in two passes) and still
// ends within about twice a bisection's passes when they mislead it; and, probe by probe, each
// pass's bids are those §20's estimates and placements give.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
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
    // The rule reads the tolerance of the upper end, not the lower: 1000 - 998.002 = 1.998 is
    // below tol(1000) = 2 though above tol(998.002) = 1.996.
    BidSearch close(1000.0, 60);
    const BidProbe held{998.002, true, 0.0, 0};
    close.record(std::span(&held, 1));
    EXPECT_TRUE(close.done());
    EXPECT_EQ(close.lo(), 998.002);
}

// Bids tried by a search, over all its passes.
std::size_t bids_tried(const Outcome& o) {
    std::size_t n = 0;
    for (const std::vector<double>& pass : o.bids) n += pass.size();
    return n;
}

// A search that reads what its probes show ends closed within `passes`, in fewer passes and
// bids than the same search of a fleet whose probes show nothing (`blind`).
void expect_shorter_than_blind(const Outcome& o, const Outcome& blind, double threshold,
                               int passes) {
    expect_closed(o, threshold);
    expect_closed(blind, threshold);
    EXPECT_LE(o.passes, passes) << threshold;
    EXPECT_LT(o.passes, blind.passes) << threshold;
    EXPECT_LT(bids_tried(o), bids_tried(blind)) << threshold;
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
        expect_shorter_than_blind(o, blind, threshold, 6);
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
        expect_shorter_than_blind(o, blind, threshold, 5);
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

    // A spread narrower than the closing pair is the closing pair.
    const Outcome narrow = search(f, 400.0, 60, 101.05, 1e-4);
    ASSERT_EQ(narrow.bids[0].size(), 2u);
    EXPECT_DOUBLE_EQ(narrow.bids[0][0], 101.05 - close / 2);
    EXPECT_DOUBLE_EQ(narrow.bids[0][1], 101.05 + close / 2);

    // A guess outside the bracket is not used: the first pass tries the top alone.
    for (double spread_of_guess : {0.0, 0.01}) {
        const Outcome outside = search(f, 400.0, 60, 500.0, spread_of_guess);
        ASSERT_EQ(outside.bids[0].size(), 1u);
        expect_closed(outside, f.threshold);
    }
}

BidProbe held(double bid, double margin_mw) {
    return {bid, true, margin_mw, 0};
}
BidProbe failed(double bid, int held_minutes) {
    return {bid, false, 0.0, held_minutes};
}

// The bids a search over [0, hi) places after the passes shown (each pass's probes in bid order).
std::vector<double> bids_after(double hi, int window,
                               const std::vector<std::vector<BidProbe>>& passes) {
    BidSearch s(hi, window);
    for (const std::vector<BidProbe>& pass : passes) s.record(pass);
    return s.next_bids();
}

void expect_bids(const std::vector<double>& got, const std::vector<double>& expected) {
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-9) << i;
}

// docs/model.md §20, "Where the bids go", case by case: U from the largest held bid's margin
// and the line through the two largest held bids' margins, L from the failing bids' b m / D
// (the first failing bid of a pass is the new upper end, the rest are not read), the bracket
// alone when U <= L, and the three placements by U - L against w = 0.99 tol(hi).
TEST(BidSearch, BidsLieWhereTheEstimatesPutThem) {
    const int window = 60;
    // U = 100 + 50, L = lo = 100; a wide span: 5 % in from either end.
    expect_bids(bids_after(1000.0, window, {{held(100.0, 50.0)}}), {102.5, 147.5});
    // The margins 300 at 100 and 150 at 200 meet 0 at 300, below 200 + 150.
    expect_bids(bids_after(1000.0, window, {{held(100.0, 300.0), held(200.0, 150.0)}}),
                {205.0, 295.0});
    // The same held bids seen over two passes: the line is still theirs (and the second pass,
    // [200, 1000) after [100, 1000), did not halve the bracket: its midpoint too).
    expect_bids(bids_after(1000.0, window, {{held(100.0, 300.0)}, {held(200.0, 150.0)}}),
                {205.0, 295.0, 600.0});
    // 800 failed after 30 of 60 minutes: L = 400; 900's probe is not read (hi = 800, not 900).
    // The pass's lowest bid held and its highest failed: 10 % in, twice the first share.
    expect_bids(
        bids_after(1000.0, window, {{held(100.0, 1e6), failed(800.0, 30), failed(900.0, 20)}}),
        {440.0, 760.0});
    // U = 110 <= L = 250: the estimates disagree, the bracket [100, 500) alone (10 % in).
    expect_bids(bids_after(1000.0, window, {{held(100.0, 10.0), failed(500.0, 30)}}),
                {140.0, 460.0});
    // L = 500, U = 504 against w = 0.99 * 1.2: 2w < U - L < 8w.
    const double w = 0.99 * bracket_tolerance(600.0);
    expect_bids(bids_after(1000.0, window, {{held(400.0, 104.0), failed(600.0, 50)}}),
                {500.0 + 0.6 * w, 504.0 - 0.6 * w});
    // 998 failed after 995 of 998 minutes: L = 995, U = 900 + 96 = 996, U - L <= 2w with
    // w = 0.99 tol(998): the pair 0.99 tol(995.5) apart about 995.5 (the tolerance at its own
    // centre), which closes the bracket when b* lies between them.
    const int long_window = 998;
    const double w_narrow = 0.99 * bracket_tolerance(995.5);
    const std::vector<BidProbe> narrow{held(900.0, 96.0), failed(998.0, 995)};
    const std::vector<double> pair = bids_after(1000.0, long_window, {narrow});
    expect_bids(pair, {995.5 - w_narrow / 2, 995.5 + w_narrow / 2});
    ASSERT_EQ(pair.size(), 2u);
    BidSearch closing(1000.0, long_window);
    closing.record(narrow);
    const BidProbe between[] = {held(pair[0], 0.5), failed(pair[1], 997)};
    closing.record(between);
    EXPECT_TRUE(closing.done());
    // A bid of the pair below lo is dropped: U = 500.5, L = lo = 500, the pair about 500.25.
    expect_bids(bids_after(1000.0, window, {{held(500.0, 0.5)}}),
                {500.25 + 0.99 * bracket_tolerance(500.25) / 2});
}

// Each bid goes 5 % of the estimates' span in from its end, twice as far after each pass whose
// lowest bid held and highest failed (to a third at most), and 5 % again after any other pass.
TEST(BidSearch, BidsGoFurtherInAfterEachPassThatBStarLayBetween) {
    const int window = 60;
    // Passes that halve the bracket (no midpoint), each with b* between its bids; L = lo and
    // U = hi throughout (the margins reach past hi, the failures end at once).
    BidSearch s(10000.0, window);
    const double shares[] = {0.1, 0.2, 1.0 / 3.0, 1.0 / 3.0};
    double lo = 0.0, hi = 10000.0;
    for (double share : shares) {
        lo += 0.3 * (hi - lo);
        hi -= 0.3 * (hi - lo);
        const BidProbe pass[] = {held(lo, 1e9), failed(hi, 0)};
        s.record(pass);
        const double span = hi - lo;
        expect_bids(s.next_bids(), {lo + share * span, hi - share * span});
    }
    // A pass whose highest bid held too: back to 5 %.
    const BidProbe both_held[] = {held(lo + 0.3 * (hi - lo), 1e9), held(lo + 0.6 * (hi - lo), 1e9)};
    s.record(both_held);
    lo = both_held[1].bid;
    expect_bids(s.next_bids(), {lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo)});
    // A pass whose lowest bid failed: 5 % too.
    BidSearch t(10000.0, window);
    const BidProbe first[] = {held(1000.0, 1e9), failed(9000.0, 0)};
    t.record(first);
    const BidProbe lowest_failed[] = {failed(5000.0, 0), failed(6000.0, 0)};
    t.record(lowest_failed);
    expect_bids(t.next_bids(), {1200.0, 4800.0});
    // A pass of three with b* between its second and third bids: 10 %.
    BidSearch three(10000.0, window);
    const BidProbe held_held_failed[] = {held(1000.0, 1e9), held(2000.0, 1e9), failed(9000.0, 0)};
    three.record(held_held_failed);
    expect_bids(three.next_bids(), {2700.0, 8300.0});
    // The share in the middle regime too, where it exceeds 0.6w: L = 600 * 50 / 60 = 500,
    // U = 400 + 108.3, U - L = 8.3 between 2w and 8w (w = 0.99 tol(600)), d = 0.1 * 8.3.
    BidSearch middle(1000.0, window);
    const BidProbe pair[] = {held(400.0, 108.3), failed(600.0, 50)};
    middle.record(pair);
    ASSERT_GT(0.1 * 8.3, 0.6 * 0.99 * bracket_tolerance(600.0));
    expect_bids(middle.next_bids(), {500.0 + 0.83, 508.3 - 0.83});
}

// A pass after the first that did not halve the bracket makes the next one try its midpoint
// too; one that did does not.
TEST(BidSearch, APassThatDidNotHalveTheBracketAddsItsMidpoint) {
    const int window = 60;
    const std::vector<BidProbe> top{failed(990.0, 0)};
    // [50, 980) after [0, 990): not halved; U = 980, L = 50, 10 % in (b* lay between).
    expect_bids(bids_after(1000.0, window, {top, {held(50.0, 1e6), failed(980.0, 0)}}),
                {143.0, 515.0, 887.0});
    // [400, 500) after [0, 990): halved; U = 500, L = 400.
    expect_bids(bids_after(1000.0, window, {top, {held(400.0, 1e6), failed(500.0, 0)}}),
                {410.0, 490.0});
}

// The bids a search over [0, hi) places after `known` was seeded (and after the passes shown).
BidSearch seeded(double hi, int window, const std::vector<BidProbe>& known, double guess = 0.0,
                 double spread = 0.0) {
    BidSearch s(hi, window, guess, spread);
    s.seed(known);
    return s;
}

// docs/model.md §20, "Probes shared by windows": the probes another window's search ran narrow
// the bracket before the first pass and feed the estimates as a pass's probes do, without
// counting as a pass; a held bid at or above the lowest failing one is not read, nor is a
// probe outside the bracket.
TEST(BidSearch, SeededProbesNarrowTheBracketAndFeedTheEstimates) {
    const int window = 60;
    // lo = 100, hi = 800, U = 150 <= L = 400: the bracket alone, 5 % in from either end.
    BidSearch a = seeded(1000.0, window, {failed(800.0, 30), held(100.0, 50.0), held(60.0, 1e6)});
    EXPECT_EQ(a.lo(), 100.0);
    EXPECT_EQ(a.hi(), 800.0);
    EXPECT_EQ(a.passes(), 0);
    expect_bids(a.next_bids(), {135.0, 765.0});
    // The two largest held bids' margins meet 0 at 300: U = 300, L = lo = 200.
    expect_bids(seeded(1000.0, window, {held(200.0, 150.0), held(100.0, 300.0)}).next_bids(),
                {205.0, 295.0});
    // Of two failing bids the lower is the upper end and its b m / D the estimate from below;
    // the held bid above it is not read: L = 200, U = hi = 400.
    BidSearch b = seeded(1000.0, window, {held(500.0, 10.0), failed(700.0, 10), failed(400.0, 30)});
    EXPECT_EQ(b.lo(), 0.0);
    EXPECT_EQ(b.hi(), 400.0);
    expect_bids(b.next_bids(), {210.0, 390.0});
    // Probes outside the bracket are not read: the first pass is the top of the bracket.
    const double top = 300.0 - 0.99 * bracket_tolerance(300.0);
    expect_bids(seeded(300.0, window, {failed(500.0, 10), held(350.0, 1.0)}).next_bids(), {top});
    // Seeded inside the bracket, a guess still places the first pass about it.
    const double half = 0.01 * 250.0;
    expect_bids(
        seeded(1000.0, window, {held(100.0, 1e6), failed(800.0, 50)}, 250.0, 0.01).next_bids(),
        {250.0 - half, 250.0 + half});
    // A seed that closes the bracket ends the search before any pass.
    BidSearch closed = seeded(1000.0, window, {held(100.0, 0.0), failed(100.05, 59)});
    EXPECT_TRUE(closed.done());
    EXPECT_EQ(closed.lo(), 100.0);
    EXPECT_EQ(closed.passes(), 0);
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
