// The dispatch controller's codes and counts of one block (ControllerCodesFn, heater_block.hpp;
// docs/model.md §20), written once as a template on the lane type like the minute step: each
// kernel computes them in its own instruction set, right after the minute step has left the
// block's states in L1, and the reference one heater at a time. The bins are exact float
// operations (clamps, a truncation, sums of whole numbers below 2^24) and exactly rounded
// ones (theta + 16, times the scale), and the entries are whole numbers below 2^24 too, so
// every kernel gives the reference's codes.
#pragma once

#include <algorithm>
#include <bit>

#include "heater_block.hpp"
#include "lane_ops.hpp"

namespace ewhflex::kernels {
namespace {

// std::clamp's result, lane by lane.
template <class F>
inline F clamp_lanes(F v, F lo, F hi) {
    return select(v < lo, lo, select(hi < v, hi, v));
}

template <class F>
inline ControllerCounts controller_codes(const ThermalBlock& st, int active,
                                         const ControllerBins& bins, std::uint32_t* codes) {
    constexpr int W = LANES<F>;
    const F below = F(float(CONTROLLER_BINS_BELOW)), zero = F(0.0f);
    const F last_low = F(float(CONTROLLER_BINS_BELOW - 1));
    const F last_high = F(float(CONTROLLER_BINS_ABOVE - 1));
    const F fine = F(float(bins.fine)), last_fine = F(float(bins.fine - 1));
    const F scale = F(float(bins.fine) / 32.0f);
    const F theta_max = F(bins.theta_max), theta_lo = F(bins.theta_lo);
    const F may_on_entry = F(float(bins.may_on_entry)),
            may_off_entry = F(float(bins.may_off_entry));
    const F none_entry = F(float(bins.none_entry));
    ControllerCounts n;
    for (int h = 0; h < active; h += W) {
        const F theta = load_lanes(st.theta_c + h, F{});
        const Mask<F> on = load_lanes(st.on + h, F{}) > F(0.5f);
        const Mask<F> below_max = theta < theta_max;
        const Mask<F> may_on = mask_and(mask_not(on), below_max);
        const Mask<F> may_off = mask_and(on, theta > theta_lo);
        const unsigned lanes = active_lane_bits<F>(active, h);
        n.on += std::popcount(lane_bits(on) & lanes);
        n.on_below_max += std::popcount(lane_bits(mask_and(on, below_max)) & lanes);
        n.may_on += std::popcount(lane_bits(may_on) & lanes);
        n.may_off += std::popcount(lane_bits(may_off) & lanes);
        // Each part of the bin clamped into its own range and truncated, then selected.
        const F low = whole(clamp_lanes(theta + F(64.0f), zero, last_low));
        const F high = below + fine + whole(clamp_lanes(theta - F(16.0f), zero, last_high));
        const F mid_bin = whole(clamp_lanes((theta + F(16.0f)) * scale, zero, fine));
        const F mid = below + select(last_fine < mid_bin, last_fine, mid_bin);
        const F bin = select(theta < F(-16.0f), low, select(theta >= F(16.0f), high, mid));
        store_whole(codes + h, select(may_off, may_off_entry + bin,
                                      select(may_on, may_on_entry + bin, none_entry)));
    }
    // The lanes past the active heaters, which the last lane group may have written.
    std::fill(codes + active, codes + BLOCK_HEATERS, bins.none_entry);
    return n;
}

}  // namespace
}  // namespace ewhflex::kernels
