// Conditions as set-point schedules (docs/model.md §8, §19): the constant kinds and the
// events of a type come from one condition list, share their stepped conditions, and the
// runs that step them are the same whether the types run one by one or in parallel, fresh or
// from the sweep's cache.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cstring>

#include "activation_table.hpp"
#include "condition_list.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

// February and August of the paper's inputs, with one up and one down event at 10:00 and a
// horizon that stays inside the measured day.
Scenario event_scenario(long heaters) {
    Scenario s = test::with_events(test::small_paper_scenario(heaters, 2000, {2, 8}), 600, 60, 120);
    s.run().areas = {"Sicily"};
    s.run().warmup_days = 1;
    s.run().replicas = 2;
    return s;
}

const SetPointTable& set_points(const Scenario& s) {
    static const SetPointTable table = [&] {
        const DrawModel draws(s, test::paper_inputs().hot_water_share_percent);
        return SetPointTable(s, test::paper_inputs(),
                             quarter_volume_p99_l(draws, s.run().seed, s.run().t0min_profiles));
    }();
    return table;
}

// Every constant kind holds its set-point in the stepped condition the list gives it, equal
// set-points share one stepped condition, an event's base and held set-points are the
// stepped conditions of the base kind and of its direction's held kind, and the events'
// staggered switch-on and release are the scenario's [activation] ramp_min and release_min.
TEST(ConditionList, ConstantKindsAndEventsShareTheirSteppedConditions) {
    Scenario s = event_scenario(128);
    s.activation().activation_ramp_min = 20;
    s.activation().activation_release_min = 10;
    const Inputs& in = test::paper_inputs();
    const std::vector<EventSpec> events = scenario_events(s.activation());
    bool clamped_seen = false;
    for (const SubaggregateType& type : subaggregate_types(s.run(), in)) {
        const TypeConditions tc = condition_list(s, in, type, set_points(s), events);
        ASSERT_EQ(tc.setup.activation.events.size(), s.run().months.size() * events.size());
        EXPECT_EQ(tc.setup.activation.ramp_min, 20);
        EXPECT_EQ(tc.setup.activation.release_min, 10);
        std::size_t distinct = 0;
        for (std::size_t mi = 0; mi < s.run().months.size(); ++mi) {
            const SetPoints& sp = set_points(s).at(type.ewh_class, mi);
            EXPECT_EQ(kind_setpoint_c(sp, BASE), sp.base_c);
            EXPECT_EQ(kind_setpoint_c(sp, MAX), sp.max_c);
            EXPECT_EQ(kind_setpoint_c(sp, MIN), sp.min_c);
            for (int k = 0; k < OPERATING_CONDITIONS; ++k) {
                const double want = kind_setpoint_c(sp, k);
                EXPECT_EQ(tc.setup.conditions[tc.stepped(mi, k)].setpoint_c, float(want));
                for (int j = 0; j < k; ++j)
                    EXPECT_EQ(tc.stepped(mi, j) == tc.stepped(mi, k),
                              kind_setpoint_c(sp, j) == want);
            }
            distinct += std::size_t(
                std::max({tc.stepped(mi, BASE), tc.stepped(mi, MAX), tc.stepped(mi, MIN)}) + 1 -
                tc.stepped(mi, BASE));
            clamped_seen = clamped_seen || tc.stepped(mi, MIN) == tc.stepped(mi, BASE);
            for (std::size_t e = 0; e < events.size(); ++e) {
                const EventCondition& ev = tc.setup.activation.events[mi * events.size() + e];
                EXPECT_EQ(ev.base, tc.stepped(mi, BASE));
                EXPECT_EQ(ev.held, tc.stepped(mi, direction_kind(events[e].direction).held));
                EXPECT_EQ(ev.start_min, events[e].start_min);
                EXPECT_EQ(ev.length_min, events[e].length_min());
            }
        }
        EXPECT_EQ(tc.setup.conditions.size(), distinct) << "a set-point stepped twice";
    }
    EXPECT_TRUE(clamped_seen) << "the 50 l class in February has its min-OC clamped to base";
}

// The base an event runs beside is the constant base schedule itself: before midnight its
// counts are the base-OC's, minute for minute, and an event that holds a min-OC clamped to
// the base is the base too.
TEST(ConditionList, AnEventsBaseIsTheConstantBaseSchedule) {
    const Scenario s = event_scenario(256);
    const Inputs& in = test::paper_inputs();
    const std::vector<EventSpec> events = scenario_events(s.activation());
    const DrawModel draws(s, in.hot_water_share_percent);
    const auto& kernel = kernels::select_kernel("");
    for (const SubaggregateType& type : subaggregate_types(s.run(), in)) {
        if (in.classes[type.ewh_class].name != "50l") continue;
        const TypeConditions tc = condition_list(s, in, type, set_points(s), events);
        const SimulationResult r = simulate(s, draws, tc.setup, kernel);
        for (std::size_t e = 0; e < tc.setup.activation.events.size(); ++e) {
            const EventCondition& ev = tc.setup.activation.events[e];
            const std::size_t mi = e / events.size();
            EventTally sum(ev.length_min);
            for (std::size_t rep = 0; rep < r.event_replica.replicas(); ++rep)
                sum.add(r.event_replica(rep, e));
            const ConditionTally& base = r.total[tc.stepped(mi, BASE)];
            for (int m = 0; m < ev.length_min; ++m)
                ASSERT_EQ(sum.base_on[std::size_t(m)], base.on[std::size_t(ev.start_min + m)])
                    << "event " << e << ", minute " << m;
            if (ev.held == ev.base)
                EXPECT_EQ(sum.event_on, sum.base_on);
            else
                EXPECT_NE(sum.event_on, sum.base_on);
        }
    }
}

bool same_events(const std::vector<EventResult>& a, const std::vector<EventResult>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].base_mw != b[i].base_mw || a[i].event_mw != b[i].event_mw ||
            a[i].delta_se_mw != b[i].delta_se_mw ||
            std::memcmp(&a[i].delivered_mw, &b[i].delivered_mw, sizeof(double)) != 0 ||
            a[i].cold_share_event != b[i].cold_share_event)
            return false;
    return true;
}

ModelRun run_on(int threads, const Scenario& s, SimulationCache* cache = nullptr) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    tbb::task_arena arena(threads);
    ModelRun r;
    arena.execute(
        [&] { r = run_model(s, test::paper_inputs(), kernels::select_kernel(""), {}, cache); });
    return r;
}

// Event runs step their types in parallel and add their tallies in type order, so the events
// do not depend on the thread count; a second run with the same simulation key takes every
// type from the cache, events included, and gets the same bits; another event set misses.
TEST(ConditionList, EventRunsAreParallelAndCached) {
    const Scenario s = event_scenario(192);
    const ModelRun one = run_on(1, s);
    SimulationCache cache;
    const ModelRun two = run_on(2, s, &cache);
    ASSERT_FALSE(one.events.empty());
    EXPECT_TRUE(same_events(one.events, two.events)) << "1 thread vs 2";
    EXPECT_EQ(cache.hits(), 0);
    const ModelRun cached = run_on(2, s, &cache);
    EXPECT_EQ(cache.hits(), int(one.types.size()));
    EXPECT_TRUE(same_events(one.events, cached.events)) << "fresh vs cached";
    Scenario later = s;
    later.activation().activation_start_min = {660};
    const ModelRun moved = run_on(2, later, &cache);
    EXPECT_EQ(cache.hits(), int(one.types.size())) << "another event set must not hit";
    EXPECT_FALSE(same_events(one.events, moved.events));
    // A cache filled by a run without events, whose [activation] values are the same, must not
    // serve the run with them.
    SimulationCache plain_first;
    Scenario plain = s;
    plain.activation().present = false;
    run_on(2, plain, &plain_first);
    const ModelRun with = run_on(2, s, &plain_first);
    EXPECT_EQ(plain_first.hits(), 0) << "a simulation without events served one with them";
    EXPECT_TRUE(same_events(one.events, with.events));
}

}  // namespace
}  // namespace ewhflex
