// The draws of a pass's blocks over the minutes it steps under the controller, minute by
// minute: each minute's flows of every block side by side, in the pass's block order. A
// fleet keeps each block's flows of the dispatch day in an array of its own (FleetBlock), so a
// minute stepped block after block would read one line from each of thousands of arrays, each
// on a page of its own; here it reads one stream.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "type_fleet.hpp"

namespace ewhflex {

class WindowFlows {
  public:
    // Minutes [from, from + minutes) of the fleet's dispatch day, for `blocks` in pass order,
    // read from each block's cursor_flow on: `from` is their fleets' cursor minute.
    WindowFlows(std::span<const FleetBlock* const> blocks, int from, int minutes);

    // Minute `from + t`'s flows of block b into the row of 64 lanes (zero where none).
    void fill_row(int t, std::size_t b, float* row) const {
        std::fill(row, row + kernels::BLOCK_HEATERS, 0.0f);
        const std::size_t at = std::size_t(t) * blocks_ + b;
        for (std::uint32_t i = first_[at]; i < first_[at + 1]; ++i) row[lane_[i]] = lpm_[i];
    }

  private:
    std::size_t blocks_;
    // first_[t * blocks + b]: block b's first flow at minute from + t; one more at the end.
    std::vector<std::uint32_t> first_;
    std::vector<std::uint8_t> lane_;
    std::vector<float> lpm_;
};

}  // namespace ewhflex
