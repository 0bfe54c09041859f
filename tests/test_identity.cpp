// Identity, not just distribution (docs/model.md §5): every per-heater random quantity is the
// heater's own, a function of its Philox counter (type, heater, day, slot) alone. Each value
// is recomputed here by hand from its counter with the scalar philox() and compared bit for
// bit, in blocks whose first heater is not 0 and in partial blocks, so that a quantity keyed
// by the lane instead of the heater, by another word, slot, stream or day fails; and every
// discrete uniform is shown to reach every value of its range. The distributions themselves
// are tested in test_household_distributions.cpp and test_draws.cpp.
#include <gtest/gtest.h>

#include <bit>
#include <set>
#include <vector>

#include "activation.hpp"
#include "block_inputs.hpp"
#include "demand_table.hpp"
#include "event_block.hpp"
#include "kernel_table.hpp"
#include "random_streams.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "set_points.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;

std::uint32_t bits(float x) {
    return std::bit_cast<std::uint32_t>(x);
}

// Blocks of two types: the first block, a later one, and a partial one.
std::vector<BlockId> blocks(std::uint32_t seed) {
    const std::uint32_t b = subaggregate_type_id("B", "80l"), d = subaggregate_type_id("D", "100l");
    return {{seed, b, 0, 64}, {seed, b, 64, 64}, {seed, b, 448, 30}, {seed, d, 64, 64}};
}

// Heater first_heater + i's household from its two counters of the household stream, by the
// formulas of docs/model.md §3 (the engine's float arithmetic, -ffp-contract=off).
TEST(Identity, EachHouseholdIsSampledFromItsOwnCounter) {
    Scenario s = test::paper_scenario();
    s.room().room_min_c = {15.0, 19.0};  // every interval distinct, so a swapped bound shows
    s.room().room_max_c = {23.0, 26.5};
    s.room().cooled_share = 0.45;
    const float delta = float(s.thermal().half_band_c());
    for (const kernels::Kernel& k : kernels::kernel_table()) {
        if (!k.available()) continue;
        for (const BlockId& id : blocks(s.run().seed)) {
            kernels::HouseholdBlock hh;
            kernels::ThermalBlock st;
            sample_households(s, id, k.philox_batch, hh, st);
            for (int i = 0; i < id.active_heaters; ++i) {
                SCOPED_TRACE(testing::Message() << k.name << ", heater " << id.first_heater + i);
                const std::uint32_t heater = std::uint32_t(id.first_heater + i);
                const PhiloxWords room = philox(s.run().seed, Stream::Household, id.type_id, heater,
                                                0, HOUSEHOLD_SLOT_ROOM);
                const PhiloxWords state = philox(s.run().seed, Stream::Household, id.type_id,
                                                 heater, 0, HOUSEHOLD_SLOT_STATE);
                EXPECT_EQ(bits(hh.room_min_c[i]),
                          bits(float(s.room().room_min_c.lo) +
                               float(s.room().room_min_c.hi - s.room().room_min_c.lo) *
                                   uniform01(room[0])));
                EXPECT_EQ(bits(hh.room_max_c[i]),
                          bits(float(s.room().room_max_c.lo) +
                               float(s.room().room_max_c.hi - s.room().room_max_c.lo) *
                                   uniform01(room[1])));
                EXPECT_EQ(hh.cooled[i],
                          uniform01_double(room[2]) < s.room().cooled_share ? 1.0f : 0.0f);
                EXPECT_EQ(bits(st.theta_c[i]), bits(-delta + (2.0f * delta) * uniform01(room[3])));
                EXPECT_EQ(st.on[i], float(state[0] >> 31));
            }
        }
    }
    // Two blocks of one type, and one block of two types, are different households.
    const auto room_min = [&](const BlockId& id) {
        kernels::HouseholdBlock hh;
        kernels::ThermalBlock st;
        sample_households(s, id, kernels::select_kernel("reference").philox_batch, hh, st);
        return std::vector<float>(hh.room_min_c, hh.room_min_c + 30);
    };
    const std::vector<BlockId> ids = blocks(s.run().seed);
    EXPECT_NE(room_min(ids[0]), room_min(ids[1]));
    EXPECT_NE(room_min(ids[1]), room_min(ids[3]));
}

// Each draw is DrawModel::draw of its own counter's words: start 60 h + U{0..59}, duration
// tau_s + U{0..tau_l - tau_s}, flow w_min + (w_max - w_min) u; over a few thousand draws every
// start minute of the hour and every duration of the range occurs, and nothing outside it.
TEST(Identity, DrawsAreTheirCountersWordsAndReachEveryValueOfTheirRange) {
    Scenario s = test::paper_scenario();
    s.demand().draw_min_duration_min = 3;
    s.demand().draw_max_duration_min = 7;
    const DrawModel model(s, test::paper_inputs().hot_water_share_percent);
    const std::uint32_t type = subaggregate_type_id("C", "100l");
    std::set<int> starts, durations;
    int checked = 0;
    for (std::uint32_t heater = 500; heater < 650; ++heater)
        for (std::uint32_t day : {0u, 3u}) {
            int previous_hour = -1, j = 0;
            model.for_each_draw(
                s.run().seed, Stream::HeaterDraws, type, heater, day, [&](const Draw& d) {
                    const int hour = d.start_minute / 60;
                    j = hour == previous_hour ? j + 1 : 0;
                    previous_hour = hour;
                    const PhiloxWords w = philox(s.run().seed, Stream::HeaterDraws, type, heater,
                                                 day, draw_slot(hour, j));
                    EXPECT_EQ(d.start_minute, 60 * hour + int((std::uint64_t(w[0]) * 60) >> 32));
                    EXPECT_EQ(d.duration_min, 3 + int((std::uint64_t(w[1]) * 5) >> 32));
                    EXPECT_EQ(bits(d.flow_lpm), bits(float(s.demand().draw_min_flow_lpm) +
                                                     float(s.demand().draw_max_flow_lpm -
                                                           s.demand().draw_min_flow_lpm) *
                                                         uniform01(w[2])));
                    starts.insert(d.start_minute % 60);
                    durations.insert(d.duration_min);
                    ++checked;
                });
        }
    ASSERT_GT(checked, 1000);
    EXPECT_EQ(starts.size(), 60u);
    EXPECT_EQ(*starts.begin(), 0);
    EXPECT_EQ(*starts.rbegin(), 59);
    EXPECT_EQ(durations, (std::set<int>{3, 4, 5, 6, 7}));
}

// uniform_below(x, n) over enough words reaches each of 0 .. n - 1 and nothing else.
TEST(Identity, UniformBelowReachesEveryValue) {
    for (int n : {2, 3, 7, 10, 60}) {
        std::set<int> seen;
        for (std::uint32_t c = 0; c < std::uint32_t(40 * n); ++c)
            seen.insert(uniform_below(philox(1, Stream::Activation, 2, c, 0, 0)[0], n));
        EXPECT_EQ(int(seen.size()), n) << n;
        EXPECT_EQ(*seen.begin(), 0) << n;
        EXPECT_EQ(*seen.rbegin(), n - 1) << n;
    }
}

// The switch minutes that BlockEvents hands to step_transition, noted by a reference kernel.
std::vector<std::vector<float>> switch_minutes;
void note_switch_minutes(const kernels::HouseholdBlock& hh, const float* flow_rows,
                         kernels::MinuteRange range, const kernels::TransitionCondition& t) {
    switch_minutes.emplace_back(t.switch_minute, t.switch_minute + hh.active_heaters);
    kernels::select_kernel("reference").step_transition(hh, flow_rows, range, t);
}

constexpr int START = 600, WINDOW = 120;

// One up event of the block from START for WINDOW minutes with the given stagger: the switch
// minutes of the switch-on and of the release, per active heater.
std::pair<std::vector<float>, std::vector<float>> staggered(const Scenario& s, const BlockId& id,
                                                            int ramp, int release,
                                                            kernels::PhiloxBatchFn philox_batch) {
    const Inputs& in = test::paper_inputs();
    const EwhClass& c = test::class_named(in, "80l");
    const std::vector<kernels::StepParams> conditions{
        make_step_params(s, c, in.cold_water_c[7], in.ambient_c.at("B")[7],
                         s.thermal().base_setpoint_c),
        make_step_params(s, c, in.cold_water_c[7], in.ambient_c.at("B")[7],
                         s.thermal().max_temp_c - s.thermal().half_band_c())};
    const ActivationSetup setup{{{0, 1, START, WINDOW, WINDOW + 60}}, ramp, release};
    BlockEvents events(setup, conditions);
    events.start_block(id, philox_batch);
    std::vector<kernels::ThermalBlock> state(2);
    kernels::HouseholdBlock hh;
    sample_households(s, id, philox_batch, hh, state[0]);
    state[1] = state[0];
    events.snapshot(START, state);
    const FlowRows today(10), tomorrow(10);  // no draws: only the switch minutes matter here
    std::vector<EventTally> tally{EventTally(WINDOW + 60)};
    kernels::Kernel noting = kernels::select_kernel("reference");
    noting.step_transition = note_switch_minutes;
    switch_minutes.clear();
    events.run_day(noting, hh, today, tomorrow, tally);
    if (switch_minutes.size() != 2) {
        ADD_FAILURE() << "expected a switch-on and a release, got " << switch_minutes.size();
        return {};
    }
    return {switch_minutes[0], switch_minutes[1]};
}

// Heater first_heater + i switches on at tau + U{0..ramp-1} from word 0 of its own counter of
// the activation stream (type, heater, day 0, slot 0) and is released at tau + window +
// U{0..release-1} from word 1 (docs/model.md §19); a ramp or release of 0 or 1 minute is no
// stagger. Over the blocks every delay of both ranges occurs.
TEST(Identity, EachHeatersStaggerDelaysComeFromItsOwnCounter) {
    const Scenario s = test::small_paper_scenario(512, 200, {8});
    constexpr int RAMP = 10, RELEASE = 7;
    for (const kernels::Kernel& k : kernels::kernel_table()) {
        if (!k.available()) continue;
        std::set<int> ramp_seen, release_seen;
        std::vector<std::vector<float>> per_block;
        for (const BlockId& id : blocks(s.run().seed)) {
            SCOPED_TRACE(testing::Message() << k.name << ", block " << id.first_heater);
            const auto [on, off] = staggered(s, id, RAMP, RELEASE, k.philox_batch);
            ASSERT_EQ(on.size(), std::size_t(id.active_heaters));
            ASSERT_EQ(off.size(), std::size_t(id.active_heaters));
            for (int i = 0; i < id.active_heaters; ++i) {
                const PhiloxWords w = philox(s.run().seed, Stream::Activation, id.type_id,
                                             std::uint32_t(id.first_heater + i), 0, 0);
                const int a = int((std::uint64_t(w[0]) * RAMP) >> 32);
                const int b = int((std::uint64_t(w[1]) * RELEASE) >> 32);
                EXPECT_EQ(on[std::size_t(i)], float(START + a)) << "heater " << i;
                EXPECT_EQ(off[std::size_t(i)], float(START + WINDOW + b)) << "heater " << i;
                ramp_seen.insert(a);
                release_seen.insert(b);
            }
            per_block.push_back(on);
        }
        EXPECT_NE(per_block[0], per_block[1]) << "two blocks of one type";
        EXPECT_NE(per_block[1], per_block[3]) << "one block of two types";
        EXPECT_EQ(ramp_seen.size(), std::size_t(RAMP));
        EXPECT_EQ(release_seen.size(), std::size_t(RELEASE));
    }
    for (int none : {0, 1}) {
        const auto [on, off] = staggered(s, blocks(s.run().seed)[1], none, none,
                                         kernels::select_kernel("").philox_batch);
        EXPECT_EQ(on, std::vector<float>(64, float(START))) << none;
        EXPECT_EQ(off, std::vector<float>(64, float(START + WINDOW))) << none;
    }
}

}  // namespace
}  // namespace ewhflex
