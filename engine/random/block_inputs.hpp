// The random inputs of one SoA block of heaters: households (Sec. II.C, docs/model.md §3)
// and the minute-by-minute mixed flows of each simulated day (Sec. II.D).
#pragma once

#include <cstdint>
#include <vector>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "counter_batch.hpp"
#include "draw_model.hpp"
#include "heater_block.hpp"

namespace ewhflex {

struct Scenario;

struct BlockId {
    std::uint32_t seed;
    std::uint32_t type_id;
    long first_heater;
    int active_heaters;  // <= BLOCK_HEATERS
};

// Room thresholds and cooling per household, plus the initial state theta_0 = -Delta + 2
// Delta u and q_0 ~ Bernoulli(1/2), which the three operating conditions share.
// `philox` is the kernel's vectorised generator; every arch gives the same words.
void sample_households(const Scenario& s, const BlockId& id, kernels::PhiloxBatchFn philox,
                       kernels::HouseholdBlock& households, kernels::ThermalBlock& initial);

// Mixed flows of a block, minute-major, with room after midnight for draws that run into the
// next day (docs/model.md §4).
class FlowRows {
  public:
    explicit FlowRows(int max_duration_min);

    // Adds the draws of `day` to the rows of today; what earlier days left past midnight is
    // already there.
    void add_day(const DrawModel& model, const BlockId& id, std::uint32_t day,
                 kernels::PhiloxBatchFn philox);
    // Moves what ran past midnight to the start of the next day and clears the rest.
    void next_day();
    // Zero flows everywhere, for the next block.
    void clear();

    // Only the cells that draws wrote are cleared: a draw-free cell costs nothing, where
    // clearing all rows would cost more than stepping them.
    struct Span {
        int column, begin, end;  // minutes [begin, end) of one heater's column
    };

    const float* data() const { return rows_.data(); }

  private:
    std::vector<float, xsimd::aligned_allocator<float, 64>> rows_;
    std::vector<Span> written_;
    CounterBatch counts_, draws_;  // reused from day to day
    std::vector<std::int8_t> draw_hour_;
};

}  // namespace ewhflex
