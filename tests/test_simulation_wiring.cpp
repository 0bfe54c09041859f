// How simulate() wires its days (docs/model.md sections 3-4): checked against the same blocks
// stepped here by hand, day by day (the day index of the draws, warm-up days uncounted,
// measured days counted, blocks dealt to replicas), and the flow rows of each day checked
// against the draws of DrawModel::for_each_draw, including what runs past midnight.
#include <gtest/gtest.h>

#include <vector>

#include "block_inputs.hpp"
#include "demand_table.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;

// Three full blocks and one of 10 heaters, two warm-up and two measured days, two replicas.
Scenario wiring_scenario() {
    Scenario s = test::small_paper_scenario(3 * BLOCK_HEATERS + 10, 100, {2});
    s.run().warmup_days = 2;
    s.run().measured_days = 2;
    s.run().replicas = 2;
    // Long draws, so that some run past midnight into the next day.
    s.demand().draw_min_duration_min = 20;
    s.demand().draw_max_duration_min = 90;
    return s;
}

struct Fixture {
    Scenario s = wiring_scenario();
    const Inputs& in = test::paper_inputs();
    DrawModel draws{s, in.hot_water_share_percent};
    SimulationSetup setup;
    Fixture() {
        const EwhClass& c = test::class_named(in, "80l");
        setup.type_id = subaggregate_type_id("B", c.name);
        const HourlyProfile& ambient = in.ambient_c.at("B")[1];
        for (double sp : {65.0, 72.5, 55.0})
            setup.conditions.push_back(make_step_params(s, c, in.cold_water_c[1], ambient, sp));
    }
};

// The simulation written out plainly: one block, one day and one condition at a time.
SimulationResult by_hand(const Fixture& f) {
    const Scenario& s = f.s;
    const auto& reference = kernels::select_kernel("reference");
    const std::size_t conditions = f.setup.conditions.size();
    const int replicas = replicas_used(s.run());
    SimulationResult r{std::vector<ConditionTally>(conditions),
                       {std::size_t(replicas), std::vector<ConditionTally>(conditions)}};
    for (long first = 0, block = 0; first < s.run().heaters; first += BLOCK_HEATERS, ++block) {
        const BlockId id{s.run().seed, f.setup.type_id, first,
                         int(std::min<long>(BLOCK_HEATERS, s.run().heaters - first))};
        kernels::HouseholdBlock hh;
        kernels::ThermalBlock initial;
        sample_households(s, id, reference.philox_batch, hh, initial);
        std::vector<kernels::ThermalBlock> state(conditions, initial);
        FlowRows flows(f.draws.max_duration_min());
        for (int day = 0; day < s.run().warmup_days + s.run().measured_days; ++day) {
            flows.add_day(f.draws, id, std::uint32_t(day), reference.philox_batch);
            for (std::size_t c = 0; c < conditions; ++c) {
                std::array<std::int32_t, MINUTES_PER_DAY> on{};
                const bool measured = day >= s.run().warmup_days;
                test::step_one(reference.step_block, f.setup.conditions[c], hh, state[c],
                               flows.data(), 0, MINUTES_PER_DAY, measured ? on.data() : nullptr);
                for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                    r.replica(std::size_t(block % replicas), c).on[std::size_t(m)] += on[m];
                    r.total[c].on[std::size_t(m)] += on[m];
                }
            }
            flows.next_day();
        }
        for (std::size_t c = 0; c < conditions; ++c)
            for (int i = 0; i < id.active_heaters; ++i) {
                for (ConditionTally* t :
                     {&r.total[c], &r.replica(std::size_t(block % replicas), c)}) {
                    t->episodes += std::int64_t(state[c].episodes[i]);
                    t->cold_episodes += std::int64_t(state[c].cold_episodes[i]);
                }
            }
    }
    return r;
}

void expect_same(const ConditionTally& a, const ConditionTally& b) {
    EXPECT_EQ(a.on, b.on);
    EXPECT_EQ(a.episodes, b.episodes);
    EXPECT_EQ(a.cold_episodes, b.cold_episodes);
}

class SimulationWiring : public test::KernelTest {};

TEST_P(SimulationWiring, SimulateIsTheBlocksSteppedByHand) {
    const kernels::Kernel& k = kernel();
    const Fixture f;
    const SimulationResult want = by_hand(f);
    const SimulationResult got = simulate(f.s, f.draws, f.setup, k);
    ASSERT_EQ(got.total.size(), want.total.size());
    ASSERT_EQ(got.replica.replicas(), want.replica.replicas());
    for (std::size_t c = 0; c < want.total.size(); ++c) {
        SCOPED_TRACE(testing::Message() << "condition " << c);
        expect_same(got.total[c], want.total[c]);
        for (std::size_t r = 0; r < want.replica.replicas(); ++r)
            expect_same(got.replica(r, c), want.replica(r, c));
        // The data exercised what is compared: heaters on and withdrawal episodes.
        std::int64_t on = 0;
        for (std::int64_t v : got.total[c].on) on += v;
        EXPECT_GT(on, 0);
        EXPECT_GT(got.total[c].episodes, 50);
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, SimulationWiring, test::every_kernel(), test::kernel_name);

// Every day of a block has its own draws: the flow rows of day d are the draws of day d of
// each heater (DrawModel::for_each_draw, the scalar definition), plus the minutes that the
// draws of day d - 1 ran past midnight, summed in the same order.
TEST(SimulationWiring, FlowRowsOfEachDayAreThatDaysDraws) {
    const Fixture f;
    const BlockId id{f.s.run().seed, f.setup.type_id, BLOCK_HEATERS, BLOCK_HEATERS};
    const auto& reference = kernels::select_kernel("reference");
    FlowRows flows(f.draws.max_duration_min());
    const int tail = f.draws.max_duration_min();
    std::vector<float> carried(std::size_t(tail) * BLOCK_HEATERS, 0.0f);
    int carried_minutes = 0, days_differing = 0;
    std::vector<float> previous_day;
    for (int day = 0; day < 4; ++day) {
        SCOPED_TRACE(testing::Message() << "day " << day);
        flows.add_day(f.draws, id, std::uint32_t(day), reference.philox_batch);
        std::vector<float> want(std::size_t(MINUTES_PER_DAY + tail) * BLOCK_HEATERS, 0.0f);
        for (int m = 0; m < tail; ++m)
            for (int i = 0; i < BLOCK_HEATERS; ++i)
                want[std::size_t(m) * BLOCK_HEATERS + std::size_t(i)] =
                    carried[std::size_t(m) * BLOCK_HEATERS + std::size_t(i)];
        for (int i = 0; i < BLOCK_HEATERS; ++i)
            f.draws.for_each_draw(
                f.s.run().seed, Stream::HeaterDraws, f.setup.type_id,
                std::uint32_t(id.first_heater + i), std::uint32_t(day), [&](const Draw& d) {
                    for (int m = d.start_minute; m < d.start_minute + d.duration_min; ++m)
                        want[std::size_t(m) * BLOCK_HEATERS + std::size_t(i)] += d.flow_lpm;
                });
        const std::vector<float> got(flows.data(), flows.data() + want.size());
        ASSERT_EQ(got, want);
        if (!previous_day.empty())
            days_differing += !std::equal(
                got.begin(), got.begin() + MINUTES_PER_DAY * BLOCK_HEATERS, previous_day.begin());
        previous_day = got;
        for (std::size_t j = 0; j < carried.size(); ++j) {
            carried[j] = want[std::size_t(MINUTES_PER_DAY) * BLOCK_HEATERS + j];
            carried_minutes += carried[j] > 0.0f;
        }
        flows.next_day();
    }
    EXPECT_EQ(days_differing, 3);
    EXPECT_GT(carried_minutes, 0) << "no draw ran past midnight: the carry is untested";
}

// The duty of a tally: on-minutes over heaters x measured days x 1440 minutes.
TEST(SimulationWiring, MeanDutyDividesByHeatersMeasuredDaysAndMinutes) {
    Scenario s = test::paper_scenario();
    s.run().heaters = 10;
    s.run().measured_days = 3;
    ConditionTally t;
    t.on.fill(15);  // 15 of the 30 heater-days on in every minute
    EXPECT_DOUBLE_EQ(mean_duty(t, s.run()), 0.5);
    t.on.fill(0);
    t.on[100] = 30 * 1440;
    EXPECT_DOUBLE_EQ(mean_duty(t, s.run()), 1.0);
}

// eq. (3)-(4) over several measured days: an area's profile is the sum over types of nominal
// power times the type's duty in that minute, the duty being on-counts over heaters x
// measured days.
TEST(SimulationWiring, AreaProfilesAreNominalPowerTimesDutyOverMeasuredDays) {
    Scenario s = test::small_paper_scenario(3 * BLOCK_HEATERS, 100, {2, 8});
    s.run().warmup_days = 1;
    s.run().measured_days = 2;
    s.run().replicas = 3;
    const ModelRun r = run_model(s, test::paper_inputs(), kernels::select_kernel("reference"));
    const double samples = double(s.run().heaters) * s.run().measured_days;
    ASSERT_EQ(r.area_months.size(), s.run().areas.size() * s.run().months.size());
    for (const AreaMonth& am : r.area_months) {
        const std::size_t mi = std::size_t(am.month == s.run().months[0] ? 0 : 1);
        for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc)
            for (int m = 0; m < MINUTES_PER_DAY; m += 7) {
                double want = 0.0;
                for (std::size_t t = 0; t < r.types.size(); ++t)
                    want += r.nominal_mw(Eigen::Index(am.area), Eigen::Index(t)) *
                            double(r.tallies(t, mi, std::size_t(oc)).on[std::size_t(m)]) / samples;
                ASSERT_NEAR(am.profile_mw[std::size_t(oc)][std::size_t(m)], want, 1e-12 * want)
                    << s.run().areas[am.area] << ", month " << am.month << ", "
                    << CONDITION_KINDS[std::size_t(oc)].name << ", minute " << m;
            }
    }
}

}  // namespace
}  // namespace ewhflex
