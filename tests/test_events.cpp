// Activation events (docs/model.md, "Activation events"): the set-point change in the kernels
// (bit for bit against the reference, staggering included), the event beside its base in a
// simulation (independence from other events, the next day's draws, thread counts), the
// physics (per-heater energy balance, a long hold tending to the steady operating condition,
// an event at the base set-point deviating by exactly zero) and the per-event metrics.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "activation_table.hpp"
#include "block_inputs.hpp"
#include "event_results.hpp"
#include "file_access.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "random_streams.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "simulation.hpp"
#include "sweep.hpp"
#include "test_support.hpp"
#include "thermal_table.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;
using kernels::StepParams;
using kernels::ThermalBlock;

bool same_state(const ThermalBlock& a, const ThermalBlock& b, int active) {
    for (int i = 0; i < active; ++i)
        if (std::bit_cast<std::uint32_t>(a.theta_c[i]) !=
                std::bit_cast<std::uint32_t>(b.theta_c[i]) ||
            a.on[i] != b.on[i] || a.hot_fraction[i] != b.hot_fraction[i] ||
            a.was_drawing[i] != b.was_drawing[i] || a.episodes[i] != b.episodes[i] ||
            a.cold_episodes[i] != b.cold_episodes[i])
            return false;
    return true;
}

// The paper's 80 l class in zone B in August: base, max and min set-points.
struct TypeCase {
    Scenario s = test::small_paper_scenario(256, 2000, {8});
    const Inputs& in = test::paper_inputs();
    const EwhClass& c = test::class_named(in, "80l");
    const char* zone = "B";
    std::uint32_t type_id = subaggregate_type_id("B", "80l");
    StepParams params(double setpoint_c) const {
        return make_step_params(s, c, in.cold_water_c[7], in.ambient_c.at(zone)[7], setpoint_c);
    }
    double max_c() const { return s.thermal().max_temp_c - s.thermal().half_band_c(); }
    double min_c() const { return 52.0; }  // a min-OC below base, as T_0^min gives for 80 l
};

// One block's households, initial state and first day's flows, drawn with `philox`.
struct FirstDay {
    kernels::HouseholdBlock hh;
    ThermalBlock initial;
    FlowRows flows;
    FirstDay(const TypeCase& tc, const DrawModel& model, const BlockId& id,
             kernels::PhiloxBatchFn philox)
        : flows(model.max_duration_min()) {
        sample_households(tc.s, id, philox, hh, initial);
        flows.add_day(model, id, 0, philox);
    }
};

// The kernel under test (skipped where the processor lacks it), TypeCase's type and its base,
// max and min conditions.
class EventKernel : public ::testing::TestWithParam<std::size_t> {
  protected:
    void SetUp() override {
        if (!kernel.available()) GTEST_SKIP() << kernel.name << " not supported here";
    }
    const kernels::Kernel& kernel = kernels::kernel_table()[GetParam()];
    const TypeCase tc;
    const DrawModel model{tc.s, tc.in.hot_water_share_percent};
    const StepParams base = tc.params(tc.s.thermal().base_setpoint_c), up = tc.params(tc.max_c()),
                     down = tc.params(tc.min_c());
};

// Heaters switching each at its own minute, spread over the day: every kernel gives the
// reference's bits and counts, whether the day is one call or many.
TEST_P(EventKernel, StaggeredTransitionMatchesReferenceBitForBit) {
    const kernels::Kernel& ref = kernels::select_kernel("reference");
    for (const auto& [first, active] : {std::pair{0L, 64}, std::pair{64L, 37}}) {
        const FirstDay day(tc, model, {tc.s.run().seed, tc.type_id, first, active},
                           ref.philox_batch);
        const auto& [hh, initial, flows] = day;
        alignas(64) float switch_minute[BLOCK_HEATERS];
        for (int i = 0; i < BLOCK_HEATERS; ++i)
            switch_minute[i] = float((i * 397) % MINUTES_PER_DAY);
        for (const StepParams* to : {&up, &down}) {
            ThermalBlock a = initial, b = initial, c = initial;
            std::array<std::int32_t, MINUTES_PER_DAY> na{}, nb{}, nc{};
            ref.step_transition(hh, flows.data(), {0, MINUTES_PER_DAY},
                                {&base, to, switch_minute, &a, na.data()});
            for (int m = 0; m < MINUTES_PER_DAY; m += 90)
                kernel.step_transition(hh, flows.data(), {m, m + 90},
                                       {&base, to, switch_minute, &b, nb.data()});
            kernel.step_transition(hh, flows.data(), {0, MINUTES_PER_DAY},
                                   {&base, to, switch_minute, &c, nc.data()});
            EXPECT_TRUE(same_state(a, b, active)) << kernel.name << " in pieces, block " << first;
            EXPECT_TRUE(same_state(a, c, active)) << kernel.name << " whole day, block " << first;
            EXPECT_EQ(na, nb);
            EXPECT_EQ(na, nc);
        }
    }
}

// A transition to the same set-point is the uniform step, bit for bit: an event whose held
// set-point equals the base (a clamped min-OC) cannot move anything.
TEST_P(EventKernel, TransitionToTheSameSetPointIsTheUniformStep) {
    const StepParams copy = base;
    const FirstDay day(tc, model, {tc.s.run().seed, tc.type_id, 128, 64}, kernel.philox_batch);
    const auto& [hh, initial, flows] = day;
    alignas(64) float switch_minute[BLOCK_HEATERS];
    for (int i = 0; i < BLOCK_HEATERS; ++i) switch_minute[i] = float(100 + 7 * i);
    ThermalBlock a = initial, b = initial;
    std::array<std::int32_t, MINUTES_PER_DAY> na{}, nb{};
    kernel.step_transition(hh, flows.data(), {0, MINUTES_PER_DAY},
                           {&base, &copy, switch_minute, &a, na.data()});
    const kernels::BlockCondition uniform{&base, &b, nb.data()};
    kernel.step_block(hh, flows.data(), {0, MINUTES_PER_DAY}, &uniform, 1);
    EXPECT_TRUE(same_state(a, b, 64));
    EXPECT_EQ(na, nb);
}

// A set-point change is acted on at once: in the switch minute the power is that of eq. (2)
// applied to the unchanged tank temperature against the new band, whatever the thermostat
// held before. Stepping on to the end of the minute first would count the old state.
TEST_P(EventKernel, TheThermostatDecidesAgainBeforeTheMinutesPowerIsCounted) {
    const FirstDay day(tc, model, {tc.s.run().seed, tc.type_id, 0, 64}, kernel.philox_batch);
    const auto& [hh, initial, flows] = day;
    alignas(64) float switch_minute[BLOCK_HEATERS];
    std::fill(std::begin(switch_minute), std::end(switch_minute), 600.0f);
    for (const StepParams* to : {&up, &down}) {
        ThermalBlock st = initial;
        std::array<std::int32_t, MINUTES_PER_DAY> on{};
        const kernels::BlockCondition before{&base, &st, on.data()};
        kernel.step_block(hh, flows.data(), {0, 600}, &before, 1);
        const double half_band = tc.s.thermal().half_band_c();
        int expected = 0, unchanged = 0;
        for (int i = 0; i < 64; ++i) {
            const double t_c = double(st.theta_c[i]) + base.setpoint_c - to->setpoint_c;
            expected += t_c < -half_band || (st.on[i] > 0.5f && t_c <= half_band);
            unchanged += st.on[i] > 0.5f;
        }
        ASSERT_NE(expected, unchanged) << "the change must move some thermostats";
        kernel.step_transition(hh, flows.data(), {600, 601},
                               {&base, to, switch_minute, &st, on.data()});
        EXPECT_EQ(on[600], expected) << "to " << to->setpoint_c;
    }
}

// On each side of the switch minute a transition is the uniform step: before it the `from`
// condition, from it on `to`, after theta has moved by T_sp,from - T_sp,to and the thermostat
// has decided on the new band (docs/model.md §19). With every heater switching at one minute
// (mid-hour, so the room loss changes inside an hour) both sides can be stepped by
// step_block and compared bit for bit: power, temperatures, episodes and cold episodes (the
// T* test of eq. (6) against the new set-point), in a partial block.
TEST_P(EventKernel, TransitionIsTheUniformStepOnEachSideOfTheSwitch) {
    constexpr int ACTIVE = 41, SWITCH = 515;
    const FirstDay day(tc, model, {tc.s.run().seed, tc.type_id, 64, ACTIVE}, kernel.philox_batch);
    const auto& [hh, initial, flows] = day;
    alignas(64) float switch_minute[BLOCK_HEATERS];
    std::fill(std::begin(switch_minute), std::end(switch_minute), float(SWITCH));
    for (const StepParams* to : {&up, &down}) {
        ThermalBlock a = initial, b = initial;
        std::array<std::int32_t, MINUTES_PER_DAY> na{}, nb{};
        kernel.step_transition(hh, flows.data(), {0, MINUTES_PER_DAY},
                               {&base, to, switch_minute, &a, na.data()});
        const kernels::BlockCondition before{&base, &b, nb.data()}, after{to, &b, nb.data()};
        kernel.step_block(hh, flows.data(), {0, SWITCH}, &before, 1);
        const float shift = base.setpoint_c - to->setpoint_c, half_band = to->half_band_c;
        for (int i = 0; i < ACTIVE; ++i) {
            b.theta_c[i] += shift;  // the tank temperature is unchanged
            const bool on =
                b.theta_c[i] < -half_band || (b.on[i] > 0.5f && b.theta_c[i] <= half_band);
            b.on[i] = on ? 1.0f : 0.0f;
        }
        kernel.step_block(hh, flows.data(), {SWITCH, MINUTES_PER_DAY}, &after, 1);
        EXPECT_TRUE(same_state(a, b, ACTIVE)) << kernel.name << " to " << to->setpoint_c;
        EXPECT_EQ(na, nb) << kernel.name << " to " << to->setpoint_c;
    }
}

// An episode that starts in a heater's switch minute is judged against T* with the new
// set-point's offset (eq. (6) on theta = T - T_sp,to): every heater holds T* + 5 K when it
// switches up in the minute where most heaters start a draw, so it is not cold, while the old
// set-point's offset (T* - T_sp,base with theta against T_sp,max) would call it cold.
TEST_P(EventKernel, AnEpisodeStartingInTheSwitchMinuteIsJudgedOnTheNewSetPoint) {
    constexpr int ACTIVE = 64;
    const FirstDay day(tc, model, {tc.s.run().seed, tc.type_id, 128, ACTIVE}, kernel.philox_batch);
    const auto& [hh, initial, flows] = day;
    const auto starts = [&](int m, int i) {
        return flows.data()[m * BLOCK_HEATERS + i] > 0.0f &&
               !(flows.data()[(m - 1) * BLOCK_HEATERS + i] > 0.0f);
    };
    int minute = 1, most = 0;
    for (int m = 1; m < MINUTES_PER_DAY; ++m) {
        int n = 0;
        for (int i = 0; i < ACTIVE; ++i) n += starts(m, i);
        if (n > most) most = n, minute = m;
    }
    ASSERT_GT(most, 1);
    ThermalBlock st = initial;
    alignas(64) float switch_minute[BLOCK_HEATERS];
    const float t_c = float(tc.s.thermal().desired_temp_c) + 5.0f;
    ASSERT_LT(t_c, float(tc.s.thermal().desired_temp_c) + up.setpoint_c - base.setpoint_c);
    for (int i = 0; i < BLOCK_HEATERS; ++i) {
        switch_minute[i] = float(minute);
        st.theta_c[i] = t_c - base.setpoint_c;
        st.was_drawing[i] = i < ACTIVE && flows.data()[(minute - 1) * BLOCK_HEATERS + i] > 0.0f;
        st.episodes[i] = st.cold_episodes[i] = 0.0f;
    }
    std::array<std::int32_t, MINUTES_PER_DAY> on{};
    kernel.step_transition(hh, flows.data(), {minute, minute + 1},
                           {&base, &up, switch_minute, &st, on.data()});
    for (int i = 0; i < ACTIVE; ++i) {
        EXPECT_EQ(st.episodes[i], starts(minute, i) ? 1.0f : 0.0f) << i;
        EXPECT_EQ(st.cold_episodes[i], 0.0f) << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, EventKernel, test::every_kernel(), test::kernel_name);

// One type's simulation with events: conditions 0 base, 1 max, 2 min, 3 a copy of base.
struct EventRun {
    TypeCase tc;
    SimulationSetup setup;
    EventRun(int warmup, std::vector<EventCondition> events, int ramp = 0, int release = 0) {
        tc.s.run().warmup_days = warmup;
        tc.s.run().replicas = 2;
        setup.type_id = tc.type_id;
        setup.conditions = {tc.params(tc.s.thermal().base_setpoint_c), tc.params(tc.max_c()),
                            tc.params(tc.min_c()), tc.params(tc.s.thermal().base_setpoint_c)};
        setup.activation = {std::move(events), ramp, release};
    }
    SimulationResult run(const kernels::Kernel& k, int threads = 2) const {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  std::size_t(threads));
        tbb::task_arena arena(threads);
        const DrawModel draws(tc.s, tc.in.hot_water_share_percent);
        SimulationResult r;
        arena.execute([&] { r = simulate(tc.s, draws, setup, k); });
        return r;
    }
};

EventTally total(const SimulationResult& r, std::size_t event) {
    return r.event_replica.total(event);
}

void expect_same(const EventTally& a, const EventTally& b) {
    EXPECT_EQ(a.base_on, b.base_on);
    EXPECT_EQ(a.event_on, b.event_on);
    EXPECT_EQ(a.base_episodes, b.base_episodes);
    EXPECT_EQ(a.base_cold, b.base_cold);
    EXPECT_EQ(a.event_episodes, b.event_episodes);
    EXPECT_EQ(a.event_cold, b.event_cold);
}

const std::vector<EventCondition> SOME_EVENTS{
    {0, 1, 1020, 240, 960}, {0, 2, 1020, 60, 780}, {0, 1, 300, 15, 735}, {0, 3, 600, 60, 200}};

TEST(EventSimulation, StaggeredEventsMatchTheReferenceOnEveryKernelAndThreadCount) {
    const EventRun run(1, SOME_EVENTS, 30, 45);
    const SimulationResult ref = run.run(kernels::select_kernel("reference"), 1);
    for (const kernels::Kernel& k : kernels::kernel_table()) {
        if (!k.available()) continue;
        for (int threads : {1, 3}) {
            const SimulationResult r = run.run(k, threads);
            for (std::size_t rep = 0; rep < ref.event_replica.replicas(); ++rep)
                for (std::size_t e = 0; e < SOME_EVENTS.size(); ++e) {
                    SCOPED_TRACE(testing::Message() << k.name << ", " << threads << " threads, "
                                                    << "replica " << rep << ", event " << e);
                    expect_same(r.event_replica(rep, e), ref.event_replica(rep, e));
                }
        }
    }
    // The staggered event really differs from its base, and the base from the other events'.
    const EventTally up = total(ref, 0);
    EXPECT_NE(up.base_on, up.event_on);
}

// The transitions a simulation asks for, noted by a reference kernel: whether each raises the
// set-point (a switch-on of an up event) and the switch minutes of the block's heaters.
std::vector<std::pair<bool, std::vector<float>>> noted_transitions;
void noting_transition(const kernels::HouseholdBlock& hh, const float* flow_rows,
                       kernels::MinuteRange range, const kernels::TransitionCondition& t) {
    noted_transitions.push_back({t.from->setpoint_c < t.to->setpoint_c,
                                 {t.switch_minute, t.switch_minute + hh.active_heaters}});
    kernels::select_kernel("reference").step_transition(hh, flow_rows, range, t);
}

// Heater i switches on at tau + a_i and is released at tau + window + b_i, with a_i and b_i
// uniform on 0 .. 59 (ramp and release of 60 minutes) and independent (docs/model.md §19,
// words 0 and 1 of the heater's own counter): how late a heater switched on says nothing of
// when it is released. Equal delays would hold every heater for exactly the window.
TEST(EventSimulation, SwitchAndReleaseDelaysAreUniformAndIndependent) {
    kernels::Kernel noting = kernels::select_kernel("reference");
    noting.step_transition = noting_transition;
    const EventRun run(0, {{0, 1, 600, 120, 300}}, 60, 60);
    noted_transitions.clear();
    run.run(noting, 1);
    // Per block and day: the switch-on over [600, 660), then the release over [720, 780).
    std::vector<int> a, b;
    for (std::size_t k = 0; k + 1 < noted_transitions.size(); k += 2) {
        const auto& [on_rises, on] = noted_transitions[k];
        const auto& [release_rises, release] = noted_transitions[k + 1];
        ASSERT_TRUE(on_rises && !release_rises);
        for (std::size_t i = 0; i < on.size(); ++i) {
            a.push_back(int(on[i]) - 600);
            b.push_back(int(release[i]) - 720);
        }
    }
    ASSERT_GE(a.size(), std::size_t(run.tc.s.run().heaters));
    const double n = double(a.size()), mean_se = std::sqrt((60.0 * 60.0 - 1.0) / 12.0 / n);
    double mean_a = 0, mean_b = 0;
    int equal = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_TRUE(a[i] >= 0 && a[i] < 60 && b[i] >= 0 && b[i] < 60) << a[i] << ", " << b[i];
        mean_a += a[i] / n;
        mean_b += b[i] / n;
        equal += a[i] == b[i];
    }
    EXPECT_NEAR(mean_a, 29.5, 4.5 * mean_se);
    EXPECT_NEAR(mean_b, 29.5, 4.5 * mean_se);
    // P(a = b) = 1/60 when independent: its count is binomial (n, 1/60).
    EXPECT_LT(equal, n / 60 + 4.5 * std::sqrt(n / 60 * (59.0 / 60)));
}

// An event's episodes, cold ones among them, are counted from its start on, the event's and
// its base's apart. A base just above T* has cold episodes all day; from 20:00 on, held at
// the max-OC, the event has fewer of them than its base, and neither counts more cold
// episodes than episodes (as it would with the day's earlier cold episodes left in).
TEST(EventSimulation, ColdEpisodesAreCountedFromTheStartForEventAndBaseApart) {
    EventRun run(1, {{0, 1, 1200, 120, 240}});
    run.setup.conditions[0] = run.tc.params(run.tc.s.thermal().desired_temp_c + 2.0);
    const EventTally t = total(run.run(kernels::select_kernel("")), 0);
    EXPECT_GT(t.base_cold, 0);
    EXPECT_LE(t.base_cold, t.base_episodes);
    EXPECT_LE(t.event_cold, t.event_episodes);
    EXPECT_LT(t.event_cold, t.base_cold);
    // From midnight through the whole day, on each of two measured days, the base
    // continuation is the base-OC itself: the same episodes and cold episodes, none of the
    // previous day's carried in.
    EventRun whole_day(1, {{0, 1, 0, 60, MINUTES_PER_DAY}});
    whole_day.tc.s.run().measured_days = 2;
    whole_day.setup.conditions[0] = run.setup.conditions[0];
    const SimulationResult r = whole_day.run(kernels::select_kernel(""));
    const EventTally day = total(r, 0);
    EXPECT_EQ(day.base_episodes, r.total[0].episodes);
    EXPECT_EQ(day.base_cold, r.total[0].cold_episodes);
    EXPECT_GT(day.base_cold, 0);
}

TEST(EventSimulation, AnEventDoesNotDependOnTheOtherEventsNorMovesTheOperatingConditions) {
    const kernels::Kernel& k = kernels::select_kernel("");
    const EventRun all(1, SOME_EVENTS, 20, 10), alone(1, {SOME_EVENTS[1]}, 20, 10), none(1, {});
    const SimulationResult a = all.run(k), b = alone.run(k), c = none.run(k);
    expect_same(total(a, 1), total(b, 0));
    for (std::size_t cond = 0; cond < 4; ++cond) {
        EXPECT_EQ(a.total[cond].on, c.total[cond].on) << "condition " << cond;
        EXPECT_EQ(a.total[cond].episodes, c.total[cond].episodes);
    }
    EXPECT_TRUE(c.event_replica.empty());
}

// Held at a set-point equal to the base (condition 3, the way a min-OC clamped to the base
// would be): the event is its base, minute by minute and episode by episode.
TEST(EventSimulation, AnEventAtTheBaseSetPointDeviatesByExactlyZero) {
    const EventRun run(1, {{0, 3, 700, 240, 960}, {0, 0, 100, 60, 600}}, 40, 30);
    const SimulationResult r = run.run(kernels::select_kernel(""));
    for (std::size_t e = 0; e < 2; ++e) {
        const EventTally t = total(r, e);
        EXPECT_EQ(t.base_on, t.event_on) << "event " << e;
        EXPECT_EQ(t.base_episodes, t.event_episodes);
        EXPECT_EQ(t.base_cold, t.event_cold);
        EXPECT_GT(t.base_episodes, 0);
    }
}

// Past midnight the event and its base run on the streams of the next day: the base
// continuation of an event started at 20:00 of measured day 0 (warm-up 1) is, after midnight,
// the base-OC profile of a run whose measured day is that next day (warm-up 2).
TEST(EventSimulation, PastMidnightTheBaseRunsOnTheNextDaysDraws) {
    const kernels::Kernel& k = kernels::select_kernel("");
    const EventRun with_event(1, {{0, 1, 1200, 60, 600}}), next_day(2, {});
    const EventTally t = total(with_event.run(k), 0);
    const ConditionTally base_next = next_day.run(k).total[0];
    for (int m = 0; m < 1200 + 600 - MINUTES_PER_DAY; ++m)
        ASSERT_EQ(t.base_on[std::size_t(MINUTES_PER_DAY - 1200 + m)], base_next.on[std::size_t(m)])
            << "minute " << m << " after midnight";
    // Before midnight it is the measured day's own base-OC.
    const ConditionTally base_today = with_event.run(k).total[0];
    for (int m = 1200; m < MINUTES_PER_DAY; ++m)
        ASSERT_EQ(t.base_on[std::size_t(m - 1200)], base_today.on[std::size_t(m)]) << m;
}

// A hold through a whole day tends to the steady operating condition: fast for up (the
// element heats the tanks to the new band within hours), slowly for down (they cool through
// losses and draws; an independent model of the same physics, Sicily in August: -21.4 MW
// against a steady -12.1 MW in hours 12-18 of the hold, -17.1 against -14.2 in hours 18-24).
// The hold is the longest an event can be (window + horizon <= 1440 minutes: an event runs
// at most into the next day), 23 h 59 min from 00:00 of the measured day. Over hours 12-18
// the up deviation must be within 10 % of the steady max-base margin plus four standard
// errors of a duty difference over the 360 minutes; the down deviation must have the steady
// sign, be no smaller in size than the steady one (it has not yet cooled to the new band),
// and be closer to it over hours 18-24 than over hours 12-18, by at least a quarter.
TEST(EventPhysics, ALongHoldTendsToTheSteadyOperatingCondition) {
    const int hold = MINUTES_PER_DAY - 1;
    EventRun run(2, {{0, 1, 0, hold, hold + 1}, {0, 2, 0, hold, hold + 1}});
    run.tc.s.run().heaters = 4096;
    run.tc.s.run().replicas = 4;
    const SimulationResult r = run.run(kernels::select_kernel(""));
    const double n = double(run.tc.s.run().heaters);
    auto mean_duty = [&](const auto& on, int from, int to) {
        double sum = 0;
        for (int m = from; m < to; ++m) sum += double(on[std::size_t(m)]);
        return sum / (n * (to - from));
    };
    // Steady and event deviations from the base over [from, to).
    struct Deviation {
        double steady, event;
    };
    auto deviation = [&](std::size_t e, int from, int to) {
        const EventTally t = total(r, e);
        const double base = mean_duty(r.total[0].on, from, to);
        return Deviation{mean_duty(r.total[e + 1].on, from, to) - base,
                         mean_duty(t.event_on, from, to) - mean_duty(t.base_on, from, to)};
    };
    // Duty differences of two correlated fleets: at most twice a duty's standard error.
    const double se = 2.0 * std::sqrt(0.25 / n / 360.0) * std::sqrt(30.0);
    const Deviation up = deviation(0, 12 * 60, 18 * 60);
    EXPECT_GT(up.steady, 0.0);
    EXPECT_NEAR(up.event, up.steady, 0.1 * up.steady + 4.0 * se) << "up";
    const Deviation down = deviation(1, 12 * 60, 18 * 60);
    const Deviation later = deviation(1, 18 * 60, hold);
    EXPECT_LT(down.steady, 0.0);
    EXPECT_LT(down.event, down.steady + 4.0 * se) << "down";
    EXPECT_LT(std::abs(later.event - later.steady),
              0.75 * std::abs(down.event - down.steady) + 4.0 * se)
        << "down, hours 12-18: " << down.event << " vs steady " << down.steady
        << "; hours 18-24: " << later.event << " vs steady " << later.steady;
}

// Against an independent implementation of the same event model (docs/model.md §19):
// Sicily in August, N = 2·10^4, a hold from 00:00; its mean deviations in hours 12-18 and
// 18-24 of the hold were up 9.6 / 6.1 MW and down -21.4 / -17.1 MW, beside steady margins of
// 9.9 / 7.9 and -12.1 / -14.2 MW. Both are Monte Carlo estimates with N = 2·10^4 whose
// six-hour means have standard errors of about 0.2 MW: they must agree within 1 MW.
TEST(EventPhysics, AgreesWithAnIndependentModelOfALongHold) {
    Scenario s = test::with_events(test::paper_scenario(), 0, MINUTES_PER_DAY - 1, 1);
    s.run().areas = {"Sicily"};
    s.run().months = {8};
    s.run().heaters = 20000;
    validate_scenario(s);
    const ModelRun r = run_model(s, test::paper_inputs(), kernels::select_kernel(""));
    ASSERT_EQ(r.events.size(), 2u);
    const AreaMonth& am = r.area_months.at(0);
    const auto mean = [](auto value, int from_h, int to_h) {
        const int to = std::min(to_h * 60, MINUTES_PER_DAY - 1);
        double sum = 0;
        for (int m = from_h * 60; m < to; ++m) sum += value(std::size_t(m));
        return sum / (to - from_h * 60);
    };
    struct Expected {
        Direction direction;
        int held;
        double event_12_18, event_18_24, steady_12_18, steady_18_24;
    };
    for (const Expected& x : {Expected{Direction::Up, MAX, 9.6, 6.1, 9.9, 7.9},
                              Expected{Direction::Down, MIN, -21.4, -17.1, -12.1, -14.2}}) {
        const EventResult& e = r.events[std::size_t(x.direction)];
        ASSERT_EQ(e.spec.direction, x.direction);
        const auto event = [&](std::size_t m) { return e.event_mw[m] - e.base_mw[m]; };
        const auto steady = [&](std::size_t m) {
            return am.profile_mw[std::size_t(x.held)][m] - am.profile_mw[BASE][m];
        };
        SCOPED_TRACE(direction_kind(x.direction).name);
        EXPECT_NEAR(mean(event, 12, 18), x.event_12_18, 1.0);
        EXPECT_NEAR(mean(event, 18, 24), x.event_18_24, 1.0);
        EXPECT_NEAR(mean(steady, 12, 18), x.steady_12_18, 1.0);
        EXPECT_NEAR(mean(steady, 18, 24), x.steady_18_24, 1.0);
    }
}

// Per heater, minute by minute with the reference kernel: the element's energy equals the
// change of stored energy plus room losses plus hot water drawn, for the event (switching at
// its own minute, T continuous across the change) and for the base alike.
TEST(EventPhysics, EnergyBalancePerHeaterForEventAndBase) {
    const kernels::Kernel& ref = kernels::select_kernel("reference");
    const TypeCase tc;
    const DrawModel model(tc.s, tc.in.hot_water_share_percent);
    const StepParams base = tc.params(tc.s.thermal().base_setpoint_c);
    const double heat_capacity =
        tc.s.water().water_specific_heat * tc.c.capacity_l * tc.s.water().water_density;
    const double cold_c = tc.in.cold_water_c[7];
    for (long heater : {3L, 17L, 40L}) {
        const FirstDay day(tc, model, {tc.s.run().seed, tc.type_id, heater, 1}, ref.philox_batch);
        const auto& [hh, initial, flows] = day;
        for (const double held_c : {tc.max_c(), tc.min_c(), tc.s.thermal().base_setpoint_c}) {
            const StepParams held = tc.params(held_c);
            ThermalBlock st = initial;
            alignas(64) float on_at[BLOCK_HEATERS], off_at[BLOCK_HEATERS];
            std::fill(std::begin(on_at), std::end(on_at), 300.0f);
            std::fill(std::begin(off_at), std::end(off_at), 900.0f);
            std::array<std::int32_t, MINUTES_PER_DAY> on{};
            double element_j = 0, loss_j = 0, drawn_j = 0;
            // The set-point heater 0 holds in minute m; theta is relative to it after the step.
            auto setpoint = [&](int m) {
                return m >= 300 && m < 900 ? held_c : tc.s.thermal().base_setpoint_c;
            };
            const double t_start = double(st.theta_c[0]) + setpoint(-1);
            double worst_j = 0;
            for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                // T at the start of the minute, before any set-point change: the change must
                // leave it as it is.
                const double t_before = double(st.theta_c[0]) + setpoint(m - 1);
                if (m == 300)
                    ref.step_transition(hh, flows.data(), {m, m + 1},
                                        {&base, &held, on_at, &st, on.data()});
                else if (m == 900)
                    ref.step_transition(hh, flows.data(), {m, m + 1},
                                        {&held, &base, off_at, &st, on.data()});
                else {
                    const kernels::BlockCondition one{m >= 300 && m < 900 ? &held : &base, &st,
                                                      on.data()};
                    ref.step_block(hh, flows.data(), {m, m + 1}, &one, 1);
                }
                const double ambient = tc.in.ambient_c.at(tc.zone)[7][std::size_t(m / 60)];
                const double room = ambient < hh.room_min_c[0] ? hh.room_min_c[0]
                                    : (ambient > hh.room_max_c[0] && hh.cooled[0] > 0.5f)
                                        ? hh.room_max_c[0]
                                        : ambient;
                const double flow = flows.data()[m * BLOCK_HEATERS];
                element_j += on[std::size_t(m)] * tc.c.power_w * tc.s.water().step_s;
                loss_j += (t_before - room) / tc.c.shell_resistance_c_per_w * tc.s.water().step_s;
                if (flow > 0)
                    drawn_j += tc.s.water().water_specific_heat * tc.s.water().water_density *
                               tc.s.water().step_s / 60.0 * double(st.hot_fraction[0]) * flow *
                               (t_before - cold_c);
                const double stored_j =
                    heat_capacity * (double(st.theta_c[0]) + setpoint(m) - t_start);
                worst_j = std::max(worst_j, std::abs(element_j - (stored_j + loss_j + drawn_j)));
            }
            // Float rounding of theta: a few 1e-7 K per minute; 0.01 K of the tank over the day.
            EXPECT_LT(worst_j, 0.01 * heat_capacity) << "heater " << heater << ", held " << held_c;
            EXPECT_GT(element_j, 0.0);
        }
    }
}

TEST(EventMetrics, FollowTheirDefinitions) {
    const EventSpec up{Direction::Up, 60, 3, 4};
    // delta: +5 +3 +4 in the window, then -2 -6 0 +1 after it.
    const std::vector<double> delta{5, 3, 4, -2, -6, 0, 1};
    EventResult r;
    event_metrics(up, delta, r);
    EXPECT_DOUBLE_EQ(r.delivered_mw, 3.0);
    EXPECT_DOUBLE_EQ(r.delivered_mean_mw, 4.0);
    EXPECT_DOUBLE_EQ(r.window_energy_mwh, 12.0 / 60.0);
    EXPECT_DOUBLE_EQ(r.rebound_peak_mw, 6.0);
    EXPECT_DOUBLE_EQ(r.rebound_energy_mwh, 8.0 / 60.0);
    EXPECT_EQ(r.recovery_min, 2);  // 2 of 8 after one minute, 8 of 8 after two
    EXPECT_DOUBLE_EQ(r.net_energy_mwh, 5.0 / 60.0);
    const EventSpec down{Direction::Down, 60, 3, 4};
    event_metrics(down, delta, r);  // s = -1: the window delivers -5, -3, -4
    EXPECT_DOUBLE_EQ(r.delivered_mw, -5.0);
    EXPECT_DOUBLE_EQ(r.rebound_peak_mw, 1.0);
    EXPECT_DOUBLE_EQ(r.rebound_energy_mwh, 1.0 / 60.0);
    EXPECT_EQ(r.recovery_min, 4);
    // A rebound of 4, 4, 1.5, 0.5: 90 % of it has accrued after three minutes (half after two).
    event_metrics(up, {1, 1, 1, -4, -4, -1.5, -0.5}, r);
    EXPECT_DOUBLE_EQ(r.rebound_energy_mwh, 10.0 / 60.0);
    EXPECT_EQ(r.recovery_min, 3);
}

// Two types in one area, four replicas of 25 heaters, one measured day: the area's curves are
// each type's counts per heater-day times its nominal power; each replica's deviation is
// scaled by its own heaters, so that they average to the full sample's; the delivered
// interval is centred on the bias-corrected estimate of the flexibility intervals; and the
// cold shares count the area's heaters (nominal / P^n of each type), not its megawatts, the
// event's and the base's each their own; the potential is the up margin's minimum over the
// window, which wraps past midnight.
TEST(EventAccumulator, ScalesPerHeaterDayWeighsColdSharesByHeatersAndCorrectsTheBias) {
    const EventSpec up{Direction::Up, 1439, 2, 1};
    const std::vector<long> replica_heaters{25, 25, 25, 25};
    EventAccumulator acc({up}, 1, 1, replica_heaters, 100, 1);
    // Event heaters on per replica and minute (the base has none on); replica 3 is lowest in
    // minute 1, the others in minute 0, so the replicas' minimum is biased below the full's.
    const int on[4][3] = {{5, 9, 1}, {6, 8, 2}, {7, 9, 0}, {9, 3, 4}};
    // Per replica: base episodes and cold ones, then the event's.
    auto tallies = [&](int base_episodes, int base_cold, int episodes, int cold) {
        ReplicaTallies<EventTally> replicas(4, {EventTally(3)});
        for (std::size_t r = 0; r < 4; ++r) {
            EventTally& t = replicas(r, 0);
            for (int m = 0; m < 3; ++m) t.event_on[m] = on[r][m];
            t.base_episodes = base_episodes;
            t.base_cold = base_cold;
            t.event_episodes = episodes;
            t.event_cold = cold;
        }
        return replicas;
    };
    const double nominal = 2.0;  // MW, for each type
    acc.add_type(Eigen::VectorXd::Constant(1, nominal), 1000.0, tallies(10, 1, 12, 3));
    acc.add_type(Eigen::VectorXd::Constant(1, nominal), 4000.0, tallies(10, 9, 12, 11));
    // Steady profiles of one 1 MW type over one sample: the base 7 MW, max-OC m + 8 MW and
    // min-OC 0 MW in minute m, so the up margin is m + 1 MW and the down margin 7 MW.
    ConditionTallies steady_tallies(1, 1);
    for (int m = 0; m < 1440; ++m) {
        steady_tallies(0, 0, BASE).on[m] = 7;
        steady_tallies(0, 0, MAX).on[m] = m + 8;
    }
    const AreaProfiles steady(Eigen::MatrixXd::Ones(1, 1), steady_tallies, 1.0);
    const Interval interval(4);
    const std::vector<EventResult> results = acc.results({8}, steady, interval);
    ASSERT_EQ(results.size(), 1u);
    const EventResult& e = results[0];
    std::vector<double> replica_delivered;
    for (int m = 0; m < 3; ++m) {
        std::vector<double> replica(4);
        double all = 0;
        for (int r = 0; r < 4; ++r) {
            replica[r] = 2 * nominal * on[r][m] / 25.0;
            all += on[r][m];
        }
        EXPECT_DOUBLE_EQ(e.event_mw[m], 2 * nominal * all / 100.0) << m;
        EXPECT_DOUBLE_EQ(e.base_mw[m], 0.0) << m;
        EXPECT_NEAR(e.delta_se_mw[m], interval.standard_error(replica), 1e-12) << m;
    }
    for (int r = 0; r < 4; ++r)
        replica_delivered.push_back(2 * nominal * std::min(on[r][0], on[r][1]) / 25.0);
    EXPECT_DOUBLE_EQ(e.delivered_mw, 2 * nominal * (5 + 6 + 7 + 9) / 100.0);
    const double centre = e.delivered_mw - interval.bias(replica_delivered, e.delivered_mw);
    ASSERT_GT(std::abs(centre - e.delivered_mw), 0.1);  // the case has a bias to correct
    EXPECT_NEAR(e.delivered_lo_mw, centre - interval.half_width(replica_delivered), 1e-12);
    EXPECT_NEAR(e.delivered_hi_mw, centre + interval.half_width(replica_delivered), 1e-12);
    // 2 MW of 1 kW heaters are 4 times as many heaters as 2 MW of 4 kW heaters.
    EXPECT_NEAR(e.cold_share_base, (4.0 * 1 + 1.0 * 9) / (4.0 * 10 + 1.0 * 10), 1e-15);
    EXPECT_NEAR(e.cold_share_event, (4.0 * 3 + 1.0 * 11) / (4.0 * 12 + 1.0 * 12), 1e-15);
    EXPECT_EQ(e.potential_mw, 1.0);  // minutes 1439 and 0
}

TEST(EventScenario, ActivationTableIsReadAndChecked) {
    test::TempDir dir;
    const std::string head = "[run]\nheaters = 64\n[activation]\n";
    const Scenario s = load_scenario(dir.write(
        "a.toml", head + "directions = [\"down\"]\nstart_min = [1020, 60]\nwindows_min = [240]\n"
                         "horizon_min = 600\nramp_min = 30\nrelease_min = 15\n"));
    EXPECT_TRUE(s.activation().present);
    EXPECT_EQ(s.activation().activation_starts(), (std::vector<int>{60, 1020}));
    const std::vector<EventSpec> events = scenario_events(s.activation());
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[1].direction, Direction::Down);
    EXPECT_EQ(events[1].length_min(), 840);
    EXPECT_FALSE(load_scenario(dir.write("b.toml", "[run]\nheaters = 64\n")).activation().present);
    EXPECT_EQ(load_scenario(dir.write("c.toml", head + "start_step_min = 360\n"))
                  .activation()
                  .activation_starts(),
              (std::vector<int>{0, 360, 720, 1080}));
    test::expect_input_error(
        [&] { load_scenario(dir.write("d.toml", head + "windows_min = [30]\nramp_min = 40\n")); },
        {"d.toml", "ramp_min = 40", "window of 30"});
    test::expect_input_error(
        [&] {
            load_scenario(dir.write("e.toml", head + "start_min = [0]\nstart_step_min = 60\n"));
        },
        {"e.toml:5", "not both"});
    test::expect_input_error(
        [&] { load_scenario(dir.write("f.toml", head + "windows_min = [900]\n")); },
        {"f.toml", "exceeds 1440"});
    test::expect_input_error(
        [&] { load_scenario(dir.write("g.toml", head + "directions = [\"sideways\"]\n")); },
        {"g.toml:4", "sideways"});
}

}  // namespace
}  // namespace ewhflex

namespace ewhflex {
namespace {

// Sweep axes vary [activation] keys like any other: the combined events.csv and
// activation.csv carry the swept value; a sweep without [activation] writes neither.
TEST(EventSweep, AxesOverActivationKeysAndCombinedEventTables) {
    test::TempDir dir;
    const std::string head = "scenario = \"" + (std::string(EWHFLEX_SOURCE_DIR) + "/data") +
                             "/scenarios/activation.toml\"\n[set]\n\"run.heaters\" = 128\n"
                             "\"run.t0min_profiles\" = 200\n\"run.warmup_days\" = 1\n"
                             "\"run.replicas\" = 2\n\"run.months\" = [8]\n"
                             "\"run.areas\" = [\"Sicily\"]\n"
                             "\"activation.start_min\" = [1020]\n"
                             "\"activation.start_step_min\" = 60\n";
    // start_min and start_step_min together are refused in every case.
    test::expect_input_error(
        [&] {
            load_sweep(dir.write("bad.toml", head + "[axes]\n\"activation.ramp_min\" = [0]\n"), {});
        },
        {"not both"});
    const std::string ok = "scenario = \"" + (std::string(EWHFLEX_SOURCE_DIR) + "/data") +
                           "/scenarios/activation.toml\"\n[set]\n\"run.heaters\" = 128\n"
                           "\"run.t0min_profiles\" = 200\n\"run.warmup_days\" = 1\n"
                           "\"run.replicas\" = 2\n\"run.months\" = [8]\n"
                           "\"run.areas\" = [\"Sicily\"]\n\"activation.horizon_min\" = 60\n"
                           "[axes]\n\"activation.windows_min\" = [[30], [60, 120]]\n";
    const Sweep sw = load_sweep(dir.write("ok.toml", ok), {});
    ASSERT_EQ(sw.size(), 2u);
    EXPECT_EQ(sw.build(1).scenario.activation().activation_windows_min,
              (std::vector<int>{60, 120}));
    run_sweep(sw, dir.path() / "out", kernels::select_kernel(""), 2, {});
    const std::string events = read_file(dir.path() / "out" / "events.csv");
    EXPECT_EQ(events.substr(0, events.find('\n')),
              "case,activation.windows_min,area,month,direction,start_min,window_min,"
              "potential_mw,delivered_mw,delivered_lo_mw,delivered_hi_mw,delivered_mean_mw,"
              "window_energy_mwh,rebound_peak_mw,rebound_energy_mwh,recovery_min,"
              "net_energy_mwh,cold_share_base,cold_share_event,delivered_corrected_mw");
    // 2 directions x 24 starts x (1 + 2) windows.
    EXPECT_EQ(std::count(events.begin(), events.end(), '\n'), 1 + 2 * 24 * 3);
    EXPECT_NE(events.find("\n1,60;120,Sicily,8,down,1020,120,"), std::string::npos);
    const std::string activation = read_file(dir.path() / "out" / "activation.csv");
    EXPECT_EQ(std::count(activation.begin(), activation.end(), '\n'),
              1 + 2 * 24 * ((30 + 60) + (60 + 60) + (120 + 60)));

    const std::string plain = "scenario = \"" + (std::string(EWHFLEX_SOURCE_DIR) + "/data") +
                              "/scenarios/paper.toml\"\n[set]\n\"run.heaters\" = 64\n"
                              "\"run.t0min_profiles\" = 200\n\"run.warmup_days\" = 1\n"
                              "\"run.months\" = [8]\n\"run.areas\" = [\"Sicily\"]\n";
    const Sweep none = load_sweep(dir.write("plain.toml", plain), {});
    run_sweep(none, dir.path() / "plain", kernels::select_kernel(""), 2, {});
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "plain" / "flexibility.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "plain" / "events.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "plain" / "cases" / "0000" / "events.csv"));
}

}  // namespace
}  // namespace ewhflex
