// The activation events of one heater block (docs/model.md, "Activation events"): the base
// state is kept at each event start of a measured day, then every event and a continuation of
// its base are stepped from that state, past midnight on the next day's flows, until the
// event's horizon ends. Both start from the same bits and see the same flows, so their
// difference is the set-point command's effect alone.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "activation.hpp"
#include "block_inputs.hpp"
#include "condition_tally.hpp"
#include "heater_block.hpp"
#include "kernel_table.hpp"

namespace ewhflex {

class BlockEvents {
  public:
    BlockEvents(const ActivationSetup& setup, const std::vector<kernels::StepParams>& conditions);

    // The switch and release delays of this block's heaters, from their own stream keyed by
    // (type, heater): the same in every month and whatever other events are requested.
    void start_block(const BlockId& id, kernels::PhiloxBatchFn philox);
    // Minutes of the measured day at which base states are kept, ascending.
    const std::vector<int>& snapshot_minutes() const { return minutes_; }
    // Keeps the base states of the events that start at `minute`; `state` is indexed like
    // SimulationSetup::conditions.
    void snapshot(int minute, const std::vector<kernels::ThermalBlock>& state);
    // Steps every event of the measured day, with the flows of that day and of the next, and
    // adds the block's counts into `tally` (one per event of the setup).
    void run_day(const kernels::Kernel& kernel, const kernels::HouseholdBlock& households,
                 const FlowRows& today, const FlowRows& tomorrow, std::span<EventTally> tally);

  private:
    // The events sharing a base condition and a start: they share one base continuation.
    struct Group {
        std::size_t base;
        int start_min;
        int length_min;  // the longest event's
        std::vector<std::size_t> events;
        kernels::ThermalBlock snapshot{};
    };
    void run_group(const kernels::Kernel& kernel, const kernels::HouseholdBlock& households,
                   const FlowRows& today, const FlowRows& tomorrow, Group& g,
                   std::span<EventTally> tally);

    const ActivationSetup& setup_;
    const std::vector<kernels::StepParams>& params_;
    std::vector<Group> groups_;
    std::vector<int> minutes_;
    int active_heaters_ = 0;
    std::array<int, kernels::BLOCK_HEATERS> ramp_delay_{}, release_delay_{};
    // Reused from group to group: [0] the base continuation, [1 + k] the group's event k.
    std::vector<kernels::ThermalBlock> state_;
    std::vector<std::array<std::int32_t, 2 * kernels::MINUTES_PER_DAY>> on_;
    std::vector<kernels::BlockCondition> pass_;
    alignas(64) float switch_minute_[kernels::BLOCK_HEATERS]{};  // written before each use
};

}  // namespace ewhflex
