#include "event_block.hpp"

#include <algorithm>
#include <map>

#include "counter_batch.hpp"
#include "random_streams.hpp"

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

BlockEvents::BlockEvents(const ActivationSetup& setup,
                         const std::vector<kernels::StepParams>& conditions)
    : setup_(setup), params_(conditions) {
    std::map<std::pair<int, std::size_t>, std::size_t> group_of;  // (start, base) -> group
    for (std::size_t e = 0; e < setup.events.size(); ++e) {
        const EventCondition& ev = setup.events[e];
        const auto key = std::pair{ev.start_min, ev.base};
        auto it = group_of.find(key);
        if (it == group_of.end()) {
            it = group_of.emplace(key, groups_.size()).first;
            groups_.push_back({ev.base, ev.start_min, 0, {}, {}});
        }
        Group& g = groups_[it->second];
        g.events.push_back(e);
        g.length_min = std::max(g.length_min, ev.length_min);
    }
    std::size_t widest = 0;
    for (const Group& g : groups_) {
        minutes_.push_back(g.start_min);
        widest = std::max(widest, g.events.size());
    }
    std::sort(minutes_.begin(), minutes_.end());
    minutes_.erase(std::unique(minutes_.begin(), minutes_.end()), minutes_.end());
    state_.resize(widest + 1);
    on_.resize(widest + 1);
    pass_.reserve(widest + 1);
}

void BlockEvents::start_block(const BlockId& id, kernels::PhiloxBatchFn philox) {
    active_heaters_ = id.active_heaters;
    CounterBatch batch;
    for (int i = 0; i < BLOCK_HEATERS; ++i) batch.push(std::uint32_t(id.first_heater + i), 0);
    batch.run(philox, id.seed, Stream::Activation, id.type_id, 0);
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        // U{0..n-1}; no delay when n is 0 or 1 (docs/model.md §19: whole minutes).
        ramp_delay_[std::size_t(i)] =
            setup_.ramp_min > 1 ? uniform_below(batch.word(i, 0), setup_.ramp_min) : 0;
        release_delay_[std::size_t(i)] =
            setup_.release_min > 1 ? uniform_below(batch.word(i, 1), setup_.release_min) : 0;
    }
}

void BlockEvents::snapshot(int minute, const std::vector<kernels::ThermalBlock>& state) {
    for (Group& g : groups_) {
        if (g.start_min != minute) continue;
        g.snapshot = state[g.base];
        // Episodes are counted from the start on, for the cold shares of the event window.
        std::fill(std::begin(g.snapshot.episodes), std::end(g.snapshot.episodes), 0.0f);
        std::fill(std::begin(g.snapshot.cold_episodes), std::end(g.snapshot.cold_episodes), 0.0f);
    }
}

void BlockEvents::run_day(const kernels::Kernel& kernel, const kernels::HouseholdBlock& hh,
                          const FlowRows& today, const FlowRows& tomorrow,
                          std::span<EventTally> tally) {
    for (Group& g : groups_) run_group(kernel, hh, today, tomorrow, g, tally);
}

namespace {

std::int64_t block_sum(const float* per_heater, int active) {
    std::int64_t n = 0;
    for (int i = 0; i < active; ++i) n += std::int64_t(per_heater[i]);
    return n;
}

}  // namespace

void BlockEvents::run_group(const kernels::Kernel& kernel, const kernels::HouseholdBlock& hh,
                            const FlowRows& today, const FlowRows& tomorrow, Group& g,
                            std::span<EventTally> tally) {
    const int tau = g.start_min;
    const int ramp = std::max(setup_.ramp_min, 1);
    const int release = std::max(setup_.release_min, 1);
    const std::size_t conditions = g.events.size() + 1;
    // Minutes are counted from the measured day's midnight, 0 .. 2879. Every schedule is
    // uniform between consecutive boundaries, or in one of its transitions.
    std::vector<int> bounds{tau, tau + g.length_min};
    if (tau + g.length_min > MINUTES_PER_DAY) bounds.push_back(MINUTES_PER_DAY);
    for (std::size_t e : g.events) {
        const EventCondition& ev = setup_.events[e];
        for (int b :
             {tau + ramp, tau + ev.window_min, tau + ev.window_min + release, tau + ev.length_min})
            bounds.push_back(b);
    }
    std::sort(bounds.begin(), bounds.end());
    bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
    for (std::size_t c = 0; c < conditions; ++c) {
        state_[c] = g.snapshot;
        on_[c].fill(0);
    }
    auto end_of = [&](std::size_t c) {
        return c == 0 ? tau + g.length_min : tau + setup_.events[g.events[c - 1]].length_min;
    };
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
        const int b0 = bounds[k], b1 = bounds[k + 1];
        const int day_offset = b0 >= MINUTES_PER_DAY ? MINUTES_PER_DAY : 0;
        const float* flows = (day_offset == 0 ? today : tomorrow).data();
        const kernels::MinuteRange range{b0 - day_offset, b1 - day_offset};
        pass_.clear();
        pass_.push_back({&params_[g.base], &state_[0], on_[0].data() + day_offset});
        for (std::size_t c = 1; c < conditions; ++c) {
            if (b0 >= end_of(c)) continue;
            const EventCondition& ev = setup_.events[g.events[c - 1]];
            std::int32_t* on = on_[c].data() + day_offset;
            const kernels::StepParams* base = &params_[ev.base];
            const kernels::StepParams* held = &params_[ev.held];
            const int release_at = tau + ev.window_min;
            if (b0 < tau + ramp || (b0 >= release_at && b0 < release_at + release)) {
                const bool switch_on = b0 < tau + ramp;
                const auto& delay = switch_on ? ramp_delay_ : release_delay_;
                for (int i = 0; i < BLOCK_HEATERS; ++i)
                    switch_minute_[i] =
                        float((switch_on ? tau : release_at) + delay[std::size_t(i)] - day_offset);
                const kernels::TransitionCondition t{switch_on ? base : held,
                                                     switch_on ? held : base, switch_minute_,
                                                     &state_[c], on};
                kernel.step_transition(hh, flows, range, t);
            } else {
                pass_.push_back({b0 < release_at ? held : base, &state_[c], on});
            }
        }
        kernel.step_block(hh, flows, range, pass_.data(), int(pass_.size()));
        for (std::size_t c = 1; c < conditions; ++c) {
            if (end_of(c) != b1) continue;
            EventTally& t = tally[g.events[c - 1]];
            t.base_episodes += block_sum(state_[0].episodes, active_heaters_);
            t.base_cold += block_sum(state_[0].cold_episodes, active_heaters_);
            t.event_episodes += block_sum(state_[c].episodes, active_heaters_);
            t.event_cold += block_sum(state_[c].cold_episodes, active_heaters_);
        }
    }
    for (std::size_t c = 1; c < conditions; ++c) {
        const EventCondition& ev = setup_.events[g.events[c - 1]];
        EventTally& t = tally[g.events[c - 1]];
        for (int m = 0; m < ev.length_min; ++m) {
            t.base_on[std::size_t(m)] += on_[0][std::size_t(tau + m)];
            t.event_on[std::size_t(m)] += on_[c][std::size_t(tau + m)];
        }
    }
}

}  // namespace ewhflex
