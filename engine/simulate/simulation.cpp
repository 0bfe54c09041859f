#include "simulation.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "block_inputs.hpp"
#include "cancel.hpp"
#include "event_block.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

namespace ewhflex {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

namespace {

// Zero tallies of every event of the setup for each replica; none without events.
ReplicaTallies<EventTally> zero_event_tallies(const SimulationSetup& setup, int replicas) {
    if (setup.activation.events.empty()) return {};
    std::vector<EventTally> events;
    for (const EventCondition& e : setup.activation.events) events.emplace_back(e.length_min);
    return {std::size_t(replicas), events};
}

ReplicaTallies<BatteryTally> zero_battery_tallies(const SimulationSetup& setup, int replicas) {
    if (setup.battery.empty()) return {};
    return {std::size_t(replicas), std::vector<BatteryTally>(setup.battery.size())};
}

// The conditions in the order a kernel call takes them: the battery's first, in their order,
// so that they share passes (conditions that count alike share them, minute_step.hpp).
std::vector<std::size_t> battery_first(const SimulationSetup& setup) {
    std::vector<std::size_t> order;
    std::vector<bool> listed(setup.conditions.size(), false);
    for (const BatteryCondition& b : setup.battery) {
        order.push_back(b.condition);
        listed[b.condition] = true;
    }
    for (std::size_t c = 0; c < setup.conditions.size(); ++c)
        if (!listed[c]) order.push_back(c);
    return order;
}

// What one worker thread reuses from block to block: nothing here outlives a block's result.
struct Workspace {
    Workspace(int max_duration, const SimulationSetup& setup, int replicas)
        : flows(max_duration),
          tomorrow(max_duration),
          state(setup.conditions.size()),
          on_count(setup.conditions.size()),
          pass(setup.conditions.size()),
          pass_order(battery_first(setup)),
          tally(std::size_t(replicas), std::vector<ConditionTally>(setup.conditions.size())),
          events(setup.activation, setup.conditions),
          event_tally(zero_event_tallies(setup, replicas)),
          battery_counts(setup.battery.size()),
          switch_counts(setup.battery.size()),
          battery_tally(zero_battery_tallies(setup, replicas)) {}
    FlowRows flows;
    FlowRows tomorrow;  // the next day's flows, for events that run past midnight
    kernels::HouseholdBlock households{};
    kernels::ThermalBlock initial{};
    std::vector<kernels::ThermalBlock> state;
    std::vector<std::array<std::int32_t, MINUTES_PER_DAY>> on_count;
    std::vector<kernels::BlockCondition> pass;  // every condition, stepped in one kernel call
    std::vector<std::size_t> pass_order;        // the condition of each entry of `pass`
    ReplicaTallies<ConditionTally> tally;
    BlockEvents events;
    ReplicaTallies<EventTally> event_tally;
    std::vector<BlockBatteryCounts> battery_counts;    // per battery condition of the setup
    std::vector<kernels::SwitchCounts> switch_counts;  // where the kernels count into them
    ReplicaTallies<BatteryTally> battery_tally;
};

// A measured day in pieces: the base states kept at the event starts, the battery's heat
// sums formed at every hour's start (call boundaries do not change bits).
void step_day_in_pieces(const SimulationSetup& setup, const kernels::Kernel& kernel,
                        const BlockId& id, Workspace& w) {
    const int conditions = int(setup.conditions.size());
    const bool battery = !setup.battery.empty();
    const std::vector<int>& snapshots = w.events.snapshot_minutes();
    auto next_snapshot = snapshots.begin();
    int from = 0;
    for (int minute = 0; minute < MINUTES_PER_DAY; ++minute) {
        const bool snapshot = next_snapshot != snapshots.end() && *next_snapshot == minute;
        const bool hour_start = battery && minute % 60 == 0;
        if (!snapshot && !hour_start) continue;
        if (minute > from)
            kernel.step_block(w.households, w.flows.data(), {from, minute}, w.pass.data(),
                              conditions);
        from = minute;
        if (hour_start)
            for (std::size_t b = 0; b < setup.battery.size(); ++b)
                w.battery_counts[b].count_hour_start(minute / 60,
                                                     w.state[setup.battery[b].condition],
                                                     id.active_heaters, setup.battery[b].limits);
        if (snapshot) {
            w.events.snapshot(minute, w.state);
            ++next_snapshot;
        }
    }
    kernel.step_block(w.households, w.flows.data(), {from, MINUTES_PER_DAY}, w.pass.data(),
                      conditions);
}

void simulate_block(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                    const kernels::Kernel& kernel, const BlockId& id, int replica, Workspace& w) {
    sample_households(s, id, kernel.philox_batch, w.households, w.initial);
    std::fill(w.state.begin(), w.state.end(), w.initial);
    for (auto& c : w.on_count) c.fill(0);
    w.flows.clear();
    const std::size_t conditions = setup.conditions.size();
    const int days = s.run().warmup_days + s.run().measured_days;
    const bool events = !setup.activation.events.empty();
    const bool battery = !setup.battery.empty();
    if (events) w.events.start_block(id, kernel.philox_batch);
    for (std::size_t b = 0; b < setup.battery.size(); ++b) {
        w.battery_counts[b].clear();
        w.switch_counts[b] = w.battery_counts[b].switch_counts(setup.battery[b].limits);
    }
    bool flows_ready = false;  // today's flows were made for yesterday's events
    for (int day = 0; day < days; ++day) {
        if (!flows_ready) w.flows.add_day(draws, id, std::uint32_t(day), kernel.philox_batch);
        flows_ready = false;
        const bool measured = day >= s.run().warmup_days;
        for (std::size_t p = 0; p < conditions; ++p) {
            const std::size_t c = w.pass_order[p];
            w.pass[p] = {&setup.conditions[c], &w.state[c],
                         measured ? w.on_count[c].data() : nullptr,
                         measured && p < setup.battery.size() ? &w.switch_counts[p] : nullptr};
        }
        if (!(measured && (events || battery))) {
            kernel.step_block(w.households, w.flows.data(), {0, MINUTES_PER_DAY}, w.pass.data(),
                              int(conditions));
            w.flows.next_day();
            continue;
        }
        step_day_in_pieces(setup, kernel, id, w);
        if (!events) {
            w.flows.next_day();
            continue;
        }
        w.tomorrow = w.flows;
        w.tomorrow.next_day();
        w.tomorrow.add_day(draws, id, std::uint32_t(day + 1), kernel.philox_batch);
        w.events.run_day(kernel, w.households, w.flows, w.tomorrow,
                         w.event_tally.replica(std::size_t(replica)));
        std::swap(w.flows, w.tomorrow);
        flows_ready = true;
    }
    for (std::size_t c = 0; c < conditions; ++c) {
        ConditionTally& t = w.tally(std::size_t(replica), c);
        for (int m = 0; m < MINUTES_PER_DAY; ++m) t.on[m] += w.on_count[c][m];
        for (int i = 0; i < id.active_heaters; ++i) {
            t.episodes += std::int64_t(w.state[c].episodes[i]);
            t.cold_episodes += std::int64_t(w.state[c].cold_episodes[i]);
        }
    }
    for (std::size_t b = 0; b < w.battery_counts.size(); ++b)
        w.battery_counts[b].add_to(w.battery_tally(std::size_t(replica), b));
}

}  // namespace

long heater_blocks(const RunTable& s) {
    return (s.heaters + BLOCK_HEATERS - 1) / BLOCK_HEATERS;
}

SimulationResult simulate(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                          const kernels::Kernel& kernel, const std::atomic<bool>* cancel) {
    return simulate(s, draws, setup, kernel, {0, heater_blocks(s.run())}, cancel);
}

SimulationResult simulate(const Scenario& s, const DrawModel& draws, const SimulationSetup& setup,
                          const kernels::Kernel& kernel, BlockRange range,
                          const std::atomic<bool>* cancel) {
    const long blocks = range.last - range.first;
    const std::size_t conditions = setup.conditions.size();
    const int replicas = replicas_used(s.run());
    tbb::enumerable_thread_specific<Workspace> workspaces(
        [&] { return Workspace(draws.max_duration_min(), setup, replicas); });
    std::atomic<long> blocks_done{0};
    tbb::parallel_for(tbb::blocked_range<long>(range.first, range.last), [&](const auto& part) {
        Workspace& w = workspaces.local();
        for (long b = part.begin(); b < part.end(); ++b) {
            throw_if_cancelled(cancel);
            const long first = b * BLOCK_HEATERS;
            const BlockId id{s.run().seed, setup.type_id, first,
                             int(std::min<long>(BLOCK_HEATERS, s.run().heaters - first))};
            simulate_block(s, draws, setup, kernel, id, int(b % replicas), w);
        }
        blocks_done.fetch_add(long(part.size()), std::memory_order_release);
    });
    // Every block ran once. Reading the count also orders this thread after every block in a
    // way ThreadSanitizer sees: Debian's libtbb is not instrumented, so TBB's own join is not.
    if (blocks_done.load(std::memory_order_acquire) != blocks)
        throw std::logic_error("simulate: not every heater block was simulated");
    SimulationResult result{{},
                            {std::size_t(replicas), std::vector<ConditionTally>(conditions)},
                            zero_event_tallies(setup, replicas),
                            zero_battery_tallies(setup, replicas)};
    for (const Workspace& w : workspaces) {
        result.replica.add(w.tally);
        result.event_replica.add(w.event_tally);
        result.battery_replica.add(w.battery_tally);
    }
    for (std::size_t c = 0; c < conditions; ++c) result.total.push_back(result.replica.total(c));
    return result;
}

int replicas_used(const RunTable& s) {
    return int(std::min<long>(s.replicas, heater_blocks(s)));
}

std::vector<long> replica_heaters(long heaters, int replicas) {
    std::vector<long> n(std::size_t(replicas), 0);
    for (long first = 0, b = 0; first < heaters; first += BLOCK_HEATERS, ++b)
        n[std::size_t(b % replicas)] += std::min<long>(BLOCK_HEATERS, heaters - first);
    return n;
}

}  // namespace ewhflex
