// The search for the firm bid b* (docs/model.md §20): a bracket [lo, hi) whose lower end held
// and whose upper end failed, narrowed pass by pass until it is narrower than
// bracket_tolerance(hi). Where a pass's bids go is this file's whole job: each pass's
// candidates report how far the held bids stayed inside the power limit and how long the
// failing ones lasted, and the next bids are placed where those say b* lies, so that a
// dispatch costs a few candidate passes of the window rather than a blind bisection's.
// The bids are formed from deterministic figures only (the bracket, exact power limits,
// minutes), so every kernel, thread count and rank tries the same bids.
#pragma once

#include <span>
#include <vector>

namespace ewhflex {

// The search ends when hi - lo is below this (docs/model.md §20).
double bracket_tolerance(double hi);

// What one candidate showed of its bid over the window.
struct BidProbe {
    double bid;
    bool held;
    // Held: the least of (power limit - bid) over the window's minutes, MW.
    double margin_mw = 0.0;
    // Failed: the minutes it held before its first failing one.
    int held_minutes = 0;
};

class BidSearch {
  public:
    // `hi` is known not to hold. A `guess` inside the bracket places the first pass's two bids
    // around it: at (1 -+ spread) of it, never closer than the pair that closes the bracket
    // when b* lies between them (a spread of 0: that pair).
    BidSearch(double hi, int window_min, double guess = 0.0, double guess_spread = 0.0);

    // Probes of the same fleet, start and direction that searches of other windows ran, as
    // they read for this window (docs/model.md §20, "Probes shared by windows"): before the
    // first pass they narrow the bracket and feed the estimates as a pass's probes do, without
    // counting as a pass. A held bid at or above the lowest failing one is not read.
    void seed(std::span<const BidProbe> known);

    bool done() const;
    // The next pass's bids, increasing, strictly inside (lo, hi): one to three of them.
    std::vector<double> next_bids() const;
    // The pass's candidates in bid order: the held ones raise lo, the first failing one is
    // the new hi (holding is taken as monotone in the bid) and the rest are not read.
    void record(std::span<const BidProbe> probes);

    double lo() const { return lo_; }
    double hi() const { return hi_; }
    int passes() const { return passes_; }

  private:
    // Probes in bid order: the held ones raise lo, the first failing one is the new hi, the
    // rest are not read.
    void take(std::span<const BidProbe> probes);

    double lo_ = 0.0, hi_;
    int window_;
    double guess_, guess_spread_;
    int passes_ = 0;
    bool seeded_ = false;  // seed() moved an end of the bracket
    // How far into the estimates' span each bid of a pass goes from its end, as a share of the
    // span: first a bet that the estimates are tight; doubled, to a third at most, after each
    // pass whose lowest bid held and highest failed (b* lay between them: the estimates were
    // loose, and a pass of bids near them would shrink the bracket by a tenth only), back to
    // the first share after any other pass.
    static constexpr double FIRST_INSIDE = 0.05, MOST_INSIDE = 1.0 / 3.0;
    double inside_ = FIRST_INSIDE;
    // The bracket's width before the last pass: a pass that did not halve it makes the next
    // one try the midpoint too, so that poor estimates cost about twice a bisection's passes at
    // most.
    double width_before_ = 0.0;
    // The two largest held bids with their margins (first: the larger), and the estimate of
    // b* from below that the failing bids gave.
    BidProbe top_held_[2] = {{0.0, true, 0.0, 0}, {0.0, true, 0.0, 0}};
    int held_seen_ = 0;
    double from_failures_ = 0.0;
};

}  // namespace ewhflex
