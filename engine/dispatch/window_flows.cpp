#include "window_flows.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "parallel_items.hpp"

namespace ewhflex {
namespace {

// f(flow) for the block's flows of minutes [from, to), in order, from its cursor's flow (no
// search through a day of flows for every block of every pass).
template <class F>
void each_flow(const FleetBlock& block, int from, int to, const F& f) {
    const std::size_t first = block.cursor_flow;
    const std::vector<SparseFlow>& flows = block.flows;
    if (first > flows.size() || (first > 0 && flows[first - 1].minute >= from) ||
        (first < flows.size() && flows[first].minute < from))
        throw std::logic_error("dispatch: a block's flows read from position " +
                               std::to_string(first) + ", not its cursor minute " +
                               std::to_string(from) + "'s");
    for (std::size_t i = first; i < flows.size() && flows[i].minute < to; ++i) f(flows[i]);
}

}  // namespace

WindowFlows::WindowFlows(std::span<const FleetBlock* const> blocks, int from, int minutes)
    : blocks_(blocks.size()), first_(std::size_t(minutes) * blocks.size() + 1, 0) {
    if (minutes == 0) return;  // a pass the controller does not step
    const int to = from + minutes;
    // Each block's flows per minute, then their starts as a running sum in minute-major order,
    // then each block's flows copied to their places (a block's flows of a minute follow each
    // other in its array).
    parallel_items(blocks_, 8, [&](std::size_t b) {
        each_flow(*blocks[b], from, to, [&](const SparseFlow& f) {
            ++first_[std::size_t(f.minute - from) * blocks_ + b + 1];
        });
    });
    for (std::size_t i = 1; i < first_.size(); ++i) {
        if (first_[i] > std::numeric_limits<std::uint32_t>::max() - first_[i - 1])
            throw std::length_error("dispatch: more than 2^32 draws in a window of " +
                                    std::to_string(minutes) + " minutes");
        first_[i] += first_[i - 1];
    }
    lane_.resize(first_.back());
    lpm_.resize(first_.back());
    parallel_items(blocks_, 8, [&](std::size_t b) {
        std::size_t at = 0;
        int minute = -1;
        each_flow(*blocks[b], from, to, [&](const SparseFlow& f) {
            if (f.minute != minute) {
                minute = f.minute;
                at = first_[std::size_t(minute - from) * blocks_ + b];
            }
            lane_[at] = f.lane;
            lpm_[at++] = f.lpm;
        });
    });
}

}  // namespace ewhflex
