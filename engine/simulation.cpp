#include "simulation.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "block_inputs.hpp"

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

void SimulationTally::add(const SimulationTally& o) {
    for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
        for (int m = 0; m < MINUTES_PER_DAY; ++m) on[oc][m] += o.on[oc][m];
        episodes[oc] += o.episodes[oc];
        cold_episodes[oc] += o.cold_episodes[oc];
    }
}

namespace {

// What one worker thread reuses from block to block: nothing here outlives a block's result.
struct Workspace {
    explicit Workspace(int max_duration) : flows(max_duration) {}
    FlowRows flows;
    kernels::HouseholdBlock households;
    kernels::ThermalBlock initial;
    std::array<kernels::ThermalBlock, OPERATING_CONDITIONS> state;
    std::array<std::array<std::int32_t, MINUTES_PER_DAY>, OPERATING_CONDITIONS> on_count;
    SimulationTally tally;
};

void simulate_block(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                    const kernels::Kernel& kernel, const BlockId& id, Workspace& w) {
    sample_households(s, id, kernel.philox_block, w.households, w.initial);
    w.state.fill(w.initial);
    for (auto& c : w.on_count) c.fill(0);
    w.flows.clear();
    const int days = s.warmup_days + s.measured_days;
    for (int day = 0; day < days; ++day) {
        w.flows.add_day(draws, id, std::uint32_t(day), kernel.philox_block);
        const bool measured = day >= s.warmup_days;
        for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
            kernels::MinuteSpan span{0, MINUTES_PER_DAY,
                                     measured ? w.on_count[oc].data() : nullptr};
            kernel.step_block(setup.step[oc], w.households, w.state[oc], w.flows.data(), span);
        }
        w.flows.next_day();
    }
    for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
        for (int m = 0; m < MINUTES_PER_DAY; ++m) w.tally.on[oc][m] += w.on_count[oc][m];
        for (int i = 0; i < id.active_heaters; ++i) {
            w.tally.episodes[oc] += std::int64_t(w.state[oc].episodes[i]);
            w.tally.cold_episodes[oc] += std::int64_t(w.state[oc].cold_episodes[i]);
        }
    }
}

}  // namespace

SimulationTally simulate(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                         const kernels::Kernel& kernel) {
    const long blocks = (s.heaters + BLOCK_HEATERS - 1) / BLOCK_HEATERS;
    tbb::enumerable_thread_specific<Workspace> workspaces(
        [&draws] { return Workspace(draws.max_duration_min()); });
    tbb::parallel_for(tbb::blocked_range<long>(0, blocks), [&](const auto& range) {
        Workspace& w = workspaces.local();
        for (long b = range.begin(); b < range.end(); ++b) {
            const long first = b * BLOCK_HEATERS;
            const BlockId id{s.seed, setup.type_id, first,
                             int(std::min<long>(BLOCK_HEATERS, s.heaters - first))};
            simulate_block(s, draws, setup, kernel, id, w);
        }
    });
    SimulationTally total;
    for (const Workspace& w : workspaces) total.add(w.tally);
    return total;
}

}  // namespace ewhflex
