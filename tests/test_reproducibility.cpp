// Common random numbers and bit-reproducibility (docs/model.md §5): run_model gives the same
// bits for any thread count and any kernel, and a sub-aggregate type is the same households in
// every area that contains its zone.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <array>
#include <cstring>
#include <map>

#include "model_run.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

Scenario small_scenario() {
    return test::small_paper_scenario(300, 2000, {2, 8});  // four full blocks and one of 44
}

ModelRun run_with(const Scenario& s, const kernels::Kernel& k, int threads) {
    // The global limit allows `threads`; the arena makes that many run even above the cores.
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    tbb::task_arena arena(threads);
    ModelRun r;
    arena.execute([&] { r = run_model(s, test::paper_inputs(), k); });
    return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_identical(const ModelRun& a, const ModelRun& b) {
    ASSERT_EQ(a.types.size(), b.types.size());
    for (std::size_t t = 0; t < a.types.size(); ++t)
        EXPECT_EQ(a.types[t].type_id, b.types[t].type_id);
    EXPECT_EQ(std::memcmp(a.quarter_p99_l.data(), b.quarter_p99_l.data(), sizeof(a.quarter_p99_l)),
              0);
    ASSERT_EQ(a.set_points.classes(), b.set_points.classes());
    for (std::size_t c = 0; c < a.set_points.classes(); ++c)
        for (std::size_t m = 0; m < a.set_points.months(); ++m)
            EXPECT_EQ(
                std::memcmp(&a.set_points.at(c, m), &b.set_points.at(c, m), sizeof(SetPoints)), 0);
    ASSERT_EQ(a.tallies.types(), b.tallies.types());
    for (std::size_t t = 0; t < a.tallies.types(); ++t)
        for (std::size_t m = 0; m < a.tallies.months(); ++m) {
            SCOPED_TRACE(testing::Message() << "type " << t << ", month index " << m);
            for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
                EXPECT_EQ(a.tallies(t, m, oc).on, b.tallies(t, m, oc).on)
                    << CONDITION_KINDS[std::size_t(oc)].name;
                EXPECT_EQ(a.tallies(t, m, oc).episodes, b.tallies(t, m, oc).episodes);
                EXPECT_EQ(a.tallies(t, m, oc).cold_episodes, b.tallies(t, m, oc).cold_episodes);
            }
            const BatteryTally &p = a.tallies.battery(t, m), &q = b.tallies.battery(t, m);
            EXPECT_EQ(p.chargeable, q.chargeable);
            EXPECT_EQ(p.sheddable, q.sheddable);
            EXPECT_EQ(p.room_below_max, q.room_below_max);
            EXPECT_EQ(p.heat_above_lo, q.heat_above_lo);
        }
    ASSERT_EQ(a.batteries.size(), b.batteries.size());
    for (std::size_t i = 0; i < a.batteries.size(); ++i)
        for (auto part : {&AreaBattery::value, &AreaBattery::lo, &AreaBattery::hi})
            EXPECT_EQ(
                std::memcmp(&(a.batteries[i].*part), &(b.batteries[i].*part), sizeof(Battery)), 0)
                << "battery of area-month " << i;
    EXPECT_TRUE(a.nominal_mw == b.nominal_mw);
    ASSERT_EQ(a.area_months.size(), b.area_months.size());
    for (std::size_t i = 0; i < a.area_months.size(); ++i) {
        const AreaMonth &x = a.area_months[i], &y = b.area_months[i];
        EXPECT_EQ(x.area, y.area);
        EXPECT_EQ(x.month, y.month);
        for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
            EXPECT_TRUE(same_bits(x.profile_mw[oc], y.profile_mw[oc]))
                << "area-month " << i << ", " << CONDITION_KINDS[std::size_t(oc)].name;
            EXPECT_TRUE(same_bits(x.profile_se_mw[oc], y.profile_se_mw[oc]))
                << "standard errors, area-month " << i << ", "
                << CONDITION_KINDS[std::size_t(oc)].name;
        }
        for (std::size_t d = 0; d < x.flex.size(); ++d) {
            ASSERT_EQ(x.flex[d].size(), y.flex[d].size());
            for (std::size_t k = 0; k < x.flex[d].size(); ++k)
                EXPECT_EQ(std::memcmp(&x.flex[d][k], &y.flex[d][k], sizeof(FlexPoint)), 0)
                    << DIRECTION_KINDS[d].name << " point " << k;
        }
    }
}

const kernels::Kernel& reference_kernel() {
    return kernels::select_kernel("reference");
}

const ModelRun& reference_one_thread() {
    static const ModelRun r = run_with(small_scenario(), reference_kernel(), 1);
    return r;
}

class ThreadCount : public ::testing::TestWithParam<int> {};

TEST_P(ThreadCount, BitIdenticalToOneThread) {
    const ModelRun r = run_with(small_scenario(), kernels::select_kernel("reference"), GetParam());
    expect_identical(reference_one_thread(), r);
}

TEST_P(ThreadCount, BestKernelBitIdenticalToOneThreadReference) {
    const ModelRun r = run_with(small_scenario(), kernels::select_kernel("best"), GetParam());
    expect_identical(reference_one_thread(), r);
}

INSTANTIATE_TEST_SUITE_P(Threads, ThreadCount, ::testing::Values(1, 2, 3, 8),
                         [](const auto& info) { return std::to_string(info.param) + "threads"; });

class EveryKernel : public test::KernelTest {};

TEST_P(EveryKernel, BitIdenticalToReference) {
    const kernels::Kernel& k = kernel();
    expect_identical(reference_one_thread(), run_with(small_scenario(), k, 2));
}

INSTANTIATE_TEST_SUITE_P(Kernels, EveryKernel, test::every_kernel(), test::kernel_name);

TEST(CommonRandomNumbers, ATypeIsTheSameHouseholdsInEveryArea) {
    Scenario alone = small_scenario();
    alone.run().areas = {"Sicily"};
    const ModelRun a = run_with(alone, kernels::select_kernel("best"), 2);
    const ModelRun& both = reference_one_thread();  // areas Sicily and Italy
    std::map<std::uint32_t, std::size_t> index_in_both;
    for (std::size_t t = 0; t < both.types.size(); ++t) index_in_both[both.types[t].type_id] = t;
    const Inputs& in = test::paper_inputs();
    bool saw_b80 = false;
    for (std::size_t t = 0; t < a.types.size(); ++t) {
        const auto it = index_in_both.find(a.types[t].type_id);
        ASSERT_NE(it, index_in_both.end());
        const std::string name =
            in.zones[a.types[t].zone] + "/" + in.classes[a.types[t].ewh_class].name;
        saw_b80 |= name == "B/80l";
        for (std::size_t m = 0; m < a.tallies.months(); ++m)
            for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
                EXPECT_EQ(a.tallies(t, m, oc).on, both.tallies(it->second, m, oc).on) << name;
                EXPECT_EQ(a.tallies(t, m, oc).episodes, both.tallies(it->second, m, oc).episodes)
                    << name;
            }
    }
    EXPECT_TRUE(saw_b80);
    // Sicily has no zone F, so its run has one zone fewer; Italy brings F.
    EXPECT_EQ(a.types.size() + 3, both.types.size());
    // Sicily's profiles agree up to the summation order of at most 15 non-negative terms.
    for (std::size_t mi = 0; mi < 2; ++mi)
        for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc)
            for (int m = 0; m < kernels::MINUTES_PER_DAY; ++m) {
                const double x = a.area_months[mi].profile_mw[oc][m];
                const double y = both.area_months[mi].profile_mw[oc][m];  // area 0 = Sicily
                ASSERT_EQ(both.area_months[mi].area, 0u);
                EXPECT_NEAR(x, y, 16 * 0x1p-52 * std::abs(y)) << "minute " << m;
            }
}

// Every condition of a type's shared simulation (months x operating conditions, stepped in
// one pass on the same households and draws) has the bits of that condition simulated alone.
// A min-OC clamped to the base set-point, which the run steps once for both, is simulated
// alone too, so that the base tally is not compared with itself.
TEST(CommonRandomNumbers, EachConditionIsItsOwnSimulationOnTheSameHouseholds) {
    const Scenario s = small_scenario();
    const Inputs& in = test::paper_inputs();
    const ModelRun& r = reference_one_thread();
    const DrawModel draws(s, in.hot_water_share_percent);
    int clamped = 0, checked = 0;
    for (std::size_t t = 0; t < r.types.size(); ++t) {
        const SubaggregateType& type = r.types[t];
        const EwhClass& c = in.classes[type.ewh_class];
        for (std::size_t mi = 0; mi < s.run().months.size(); ++mi) {
            const int month = s.run().months[mi];
            const SetPoints& sp = r.set_points.at(type.ewh_class, mi);
            clamped += sp.min_c == sp.base_c;
            const std::array<double, OPERATING_CONDITIONS> setpoint{sp.base_c, sp.max_c, sp.min_c};
            for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
                SCOPED_TRACE(testing::Message()
                             << in.zones[type.zone] << "/" << c.name << ", month " << month << ", "
                             << CONDITION_KINDS[std::size_t(oc)].name);
                const SimulationSetup alone{
                    type.type_id,
                    {make_step_params(s, c, in.cold_water_c[std::size_t(month - 1)],
                                      in.ambient_c.at(in.zones[type.zone])[std::size_t(month - 1)],
                                      setpoint[std::size_t(oc)])}};
                const SimulationResult own = simulate(s, draws, alone, reference_kernel());
                EXPECT_EQ(own.total[0].on, r.tallies(t, mi, oc).on);
                EXPECT_EQ(own.total[0].episodes, r.tallies(t, mi, oc).episodes);
                EXPECT_EQ(own.total[0].cold_episodes, r.tallies(t, mi, oc).cold_episodes);
                ++checked;
            }
        }
    }
    EXPECT_EQ(checked, int(r.types.size() * s.run().months.size()) * OPERATING_CONDITIONS);
    // The scenario has both kinds of min-OC: clamped and not.
    EXPECT_GT(clamped, 0);
    EXPECT_LT(clamped, int(r.types.size() * s.run().months.size()));
}

}  // namespace
}  // namespace ewhflex
