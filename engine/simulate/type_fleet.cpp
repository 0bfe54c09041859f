#include "type_fleet.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "cancel.hpp"
#include "parallel_items.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

namespace {

using AlignedFloats = std::vector<float, xsimd::aligned_allocator<float, 64>>;

// Dense flow rows of a whole dispatch day, zero except where a caller scattered flows (and
// cleared them again): one per worker thread.
struct DayRows {
    AlignedFloats rows = AlignedFloats(std::size_t(DISPATCH_DAY_MINUTES) * BLOCK_HEATERS, 0.0f);
    std::vector<std::int32_t> on = std::vector<std::int32_t>(DISPATCH_DAY_MINUTES, 0);
};

// Appends the nonzero flows of `rows` (one day) as minutes offset .. offset + 1439.
void keep_sparse(const float* rows, int offset, std::vector<SparseFlow>& out) {
    for (int m = 0; m < MINUTES_PER_DAY; ++m)
        for (int lane = 0; lane < BLOCK_HEATERS; ++lane)
            if (const float v = rows[m * BLOCK_HEATERS + lane]; v != 0.0f)
                out.push_back({std::uint16_t(m + offset), std::uint8_t(lane), v});
}

// Every heater of `state` changes set-point from `from` to `to` at minute m (docs/model.md
// §19 without staggering), stepped through that minute.
void switch_at(const kernels::Kernel& kernel, const FleetBlock& b, const float* rows, int m,
               const kernels::StepParams& from, const kernels::StepParams& to,
               kernels::ThermalBlock& state, std::int32_t* on) {
    const int offset = m >= MINUTES_PER_DAY ? MINUTES_PER_DAY : 0;
    alignas(64) float minute[BLOCK_HEATERS];
    std::fill(std::begin(minute), std::end(minute), float(m - offset));
    const kernels::TransitionCondition t{&from, &to, minute, &state, on + offset};
    kernel.step_transition(b.households, rows + std::size_t(offset) * BLOCK_HEATERS,
                           {m - offset, m - offset + 1}, t);
}

}  // namespace

std::size_t FleetBlock::first_at(int m) const {
    return std::size_t(std::lower_bound(flows.begin(), flows.end(), m,
                                        [](const SparseFlow& f, int v) { return f.minute < v; }) -
                       flows.begin());
}

void FleetBlock::step(const kernels::Kernel& kernel, const float* rows, int from, int to,
                      std::span<const kernels::BlockCondition> conds) const {
    std::vector<kernels::BlockCondition> day(conds.begin(), conds.end());
    for (int offset : {0, MINUTES_PER_DAY}) {
        const int begin = std::max(from, offset), end = std::min(to, offset + MINUTES_PER_DAY);
        if (begin >= end) continue;
        for (std::size_t c = 0; c < day.size(); ++c)
            day[c].on_count = conds[c].on_count ? conds[c].on_count + offset : nullptr;
        kernel.step_block(households, rows + std::size_t(offset) * BLOCK_HEATERS,
                          {begin - offset, end - offset}, day.data(), int(day.size()));
    }
}

std::size_t FleetBlock::scatter(int from, int to, int offset, float* rows) const {
    std::size_t i = first_at(from);
    for (; i < flows.size() && flows[i].minute < to; ++i)
        rows[std::size_t(flows[i].minute - offset) * BLOCK_HEATERS + flows[i].lane] = flows[i].lpm;
    return i;
}

TypeFleet::TypeFleet(const Scenario& s, const DrawModel& draws, std::uint32_t type_id,
                     const kernels::StepParams& base, int measured_day,
                     const kernels::Kernel& kernel, const std::atomic<bool>* cancel)
    : base_(base), blocks_(std::size_t(heater_blocks(s.run()))) {
    const int replicas = replicas_used(s.run());
    const int day = s.run().warmup_days + measured_day;
    tbb::enumerable_thread_specific<FlowRows> flow_rows(
        [&] { return FlowRows(draws.max_duration_min()); });
    parallel_items(blocks_.size(), 1, [&](std::size_t b) {
        throw_if_cancelled(cancel);
        FleetBlock& block = blocks_[b];
        block.first_heater = long(b) * BLOCK_HEATERS;
        block.replica = int(long(b) % replicas);
        const BlockId id{s.run().seed, type_id, block.first_heater,
                         int(std::min<long>(BLOCK_HEATERS, s.run().heaters - block.first_heater))};
        FlowRows& flows = flow_rows.local();
        flows.clear();
        sample_households(s, id, kernel.philox_batch, block.households, block.state);
        kernels::BlockCondition cond{&base_, &block.state, nullptr};
        for (int d = 0; d < day; ++d) {
            flows.add_day(draws, id, std::uint32_t(d), kernel.philox_batch);
            kernel.step_block(block.households, flows.data(), {0, MINUTES_PER_DAY}, &cond, 1);
            flows.next_day();
        }
        flows.add_day(draws, id, std::uint32_t(day), kernel.philox_batch);
        keep_sparse(flows.data(), 0, block.flows);
        flows.next_day();
        flows.add_day(draws, id, std::uint32_t(day + 1), kernel.philox_batch);
        keep_sparse(flows.data(), MINUTES_PER_DAY, block.flows);
        block.flows.shrink_to_fit();
    });
}

void TypeFleet::advance_to(int minute, const kernels::Kernel& kernel) {
    if (minute <= cursor_) return;
    tbb::enumerable_thread_specific<DayRows> scratch;
    parallel_items(blocks_.size(), 1, [&](std::size_t b) {
        FleetBlock& block = blocks_[b];
        float* rows = scratch.local().rows.data();
        block.cursor_flow = block.scatter(cursor_, minute, 0, rows);
        const kernels::BlockCondition cond{&base_, &block.state, nullptr};
        block.step(kernel, rows, cursor_, minute, {&cond, 1});
        std::fill(rows + std::size_t(cursor_) * BLOCK_HEATERS,
                  rows + std::size_t(minute) * BLOCK_HEATERS, 0.0f);
    });
    cursor_ = minute;
}

std::vector<std::vector<std::int64_t>> TypeFleet::on_counts(const kernels::StepParams& held,
                                                            int held_min, int length, int replicas,
                                                            const kernels::Kernel& kernel) const {
    using Counts = std::vector<std::vector<std::int64_t>>;
    const int from = cursor_, to = cursor_ + length;
    tbb::enumerable_thread_specific<DayRows> scratch;
    tbb::enumerable_thread_specific<Counts> partial(
        [&] { return Counts(std::size_t(replicas), std::vector<std::int64_t>(length, 0)); });
    const bool switched = &held != &base_ && held_min > 0;
    parallel_items(blocks_.size(), 1, [&](std::size_t b) {
        const FleetBlock& block = blocks_[b];
        DayRows& day = scratch.local();
        float* rows = day.rows.data();
        std::int32_t* on = day.on.data();
        std::fill(on + from, on + to, 0);
        block.scatter(from, to, 0, rows);
        kernels::ThermalBlock state = block.state;
        if (switched) {
            const int release = from + held_min;
            switch_at(kernel, block, rows, from, base_, held, state, on);
            const kernels::BlockCondition held_cond{&held, &state, on};
            block.step(kernel, rows, from + 1, std::min(release, to), {&held_cond, 1});
            if (release < to) {
                switch_at(kernel, block, rows, release, held, base_, state, on);
                const kernels::BlockCondition base_cond{&base_, &state, on};
                block.step(kernel, rows, release + 1, to, {&base_cond, 1});
            }
        } else {
            const kernels::BlockCondition base_cond{&base_, &state, on};
            block.step(kernel, rows, from, to, {&base_cond, 1});
        }
        std::fill(rows + std::size_t(from) * BLOCK_HEATERS, rows + std::size_t(to) * BLOCK_HEATERS,
                  0.0f);
        std::vector<std::int64_t>& mine = partial.local()[std::size_t(block.replica)];
        for (int m = from; m < to; ++m) mine[std::size_t(m - from)] += on[m];
    });
    Counts total(std::size_t(replicas), std::vector<std::int64_t>(length, 0));
    for (const Counts& p : partial)
        for (std::size_t r = 0; r < total.size(); ++r)
            for (std::size_t m = 0; m < total[r].size(); ++m) total[r][m] += p[r][m];
    return total;
}

}  // namespace ewhflex
