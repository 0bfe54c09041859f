#include "bid_search.hpp"

#include <algorithm>

namespace ewhflex {

double bracket_tolerance(double hi) {
    return std::max(0.1, 0.002 * hi);
}

namespace {

// Two bids this far apart around `centre` close the bracket when b* lies between them: the
// tolerance grows with the upper end, so the pair's own is at least that at its centre.
double closing_width(double centre) {
    return 0.99 * bracket_tolerance(centre);
}

}  // namespace

BidSearch::BidSearch(double hi, int window_min, double guess, double guess_spread)
    : hi_(hi), window_(window_min), guess_(guess), guess_spread_(guess_spread) {}

bool BidSearch::done() const {
    return hi_ - lo_ < bracket_tolerance(hi_);
}

std::vector<double> BidSearch::next_bids() const {
    const double close = closing_width(hi_);
    std::vector<double> bids;
    if (passes_ == 0 && guess_ > lo_ && guess_ < hi_) {
        // A spread narrower than the closing pair is the closing pair.
        const double half = std::max(guess_spread_ * guess_, closing_width(guess_) / 2);
        bids = {guess_ - half, guess_ + half};
    } else if (passes_ == 0 && !seeded_) {
        bids = {hi_ - close};  // many bids are bound by the first minute's limit alone
    } else {
        // Where b* lies by the estimates. From above: a held bid's margin, since a larger bid
        // cannot find more room under the limit than the smaller one left (b + margin), and,
        // from the two largest held bids, the margin's straight line to 0. From below: a bid
        // that failed after m of the window's D minutes delivered b m / D on average, and the
        // stored energy that a smaller bid draws on lasts it at least as long.
        double from_below = std::max(lo_, from_failures_);
        double from_above = hi_;
        if (held_seen_ >= 1) {
            const BidProbe& top = top_held_[0];
            from_above = std::min(from_above, top.bid + top.margin_mw);
            const BidProbe& next = top_held_[1];
            if (held_seen_ >= 2 && next.margin_mw > top.margin_mw)
                from_above = std::min(from_above, top.bid + top.margin_mw * (top.bid - next.bid) /
                                                                (next.margin_mw - top.margin_mw));
        }
        if (from_above <= from_below) {  // the estimates disagree: the bracket alone
            from_below = lo_;
            from_above = hi_;
        }
        const double span = from_above - from_below;
        if (span <= 2 * close) {
            const double centre = from_below + span / 2;
            bids = {centre - closing_width(centre) / 2, centre + closing_width(centre) / 2};
        } else if (span < 8 * close) {
            const double in = std::max(0.6 * close, inside_ * span);  // never the closing pair
            bids = {from_below + in, from_above - in};
        } else {
            bids = {from_below + inside_ * span, from_above - inside_ * span};
        }
        if (passes_ >= 2 && hi_ - lo_ > 0.5 * width_before_) bids.push_back((lo_ + hi_) / 2);
    }
    std::erase_if(bids, [this](double b) { return !(b > lo_ && b < hi_); });
    std::sort(bids.begin(), bids.end());
    bids.erase(std::unique(bids.begin(), bids.end()), bids.end());
    if (bids.empty()) bids.push_back((lo_ + hi_) / 2);
    return bids;
}

void BidSearch::seed(std::span<const BidProbe> known) {
    // The probes that read as a pass's would, in bid order: the held bids inside the bracket
    // below the lowest failing one, then that one.
    const BidProbe* failing = nullptr;
    for (const BidProbe& p : known)
        if (!p.held && p.bid > lo_ && p.bid < (failing ? failing->bid : hi_)) failing = &p;
    std::vector<BidProbe> ordered;
    for (const BidProbe& p : known)
        if (p.held && p.bid > lo_ && p.bid < (failing ? failing->bid : hi_)) ordered.push_back(p);
    std::sort(ordered.begin(), ordered.end(),
              [](const BidProbe& a, const BidProbe& b) { return a.bid < b.bid; });
    if (failing) ordered.push_back(*failing);
    take(ordered);
    seeded_ = seeded_ || !ordered.empty();
}

void BidSearch::record(std::span<const BidProbe> probes) {
    width_before_ = hi_ - lo_;
    ++passes_;
    const bool between = probes.size() >= 2 && probes.front().held && !probes.back().held;
    inside_ = between ? std::min(MOST_INSIDE, 2 * inside_) : FIRST_INSIDE;
    take(probes);
}

void BidSearch::take(std::span<const BidProbe> probes) {
    for (const BidProbe& p : probes) {
        if (!p.held) {
            hi_ = p.bid;
            from_failures_ = std::max(from_failures_, p.bid * p.held_minutes / window_);
            return;
        }
        lo_ = p.bid;
        top_held_[1] = top_held_[0];
        top_held_[0] = p;
        ++held_seen_;
    }
}

}  // namespace ewhflex
