// Every compiled kernel against the scalar reference (SPEC.md section 6), bit for bit, on real
// scenario data: the paper's classes, a winter and a summer month, the three operating
// conditions (min-OC from the real T_0^min), real households and draws, minute by minute over
// the whole two-day horizon, for a full and a partial block.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "block_inputs.hpp"
#include "kernel_table.hpp"
#include "kernels.hpp"
#include "model_run.hpp"
#include "t0min.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using kernels::BLOCK_HEATERS;
using kernels::MINUTES_PER_DAY;
using kernels::ThermalBlock;

constexpr int DAYS = 2;

std::uint32_t bits(float x) {
    return std::bit_cast<std::uint32_t>(x);
}

// First lane whose state differs in any bit, or -1.
int first_difference(const ThermalBlock& a, const ThermalBlock& b, int active) {
    for (int i = 0; i < active; ++i)
        if (bits(a.theta_c[i]) != bits(b.theta_c[i]) || bits(a.on[i]) != bits(b.on[i]) ||
            bits(a.hot_fraction[i]) != bits(b.hot_fraction[i]) ||
            bits(a.was_drawing[i]) != bits(b.was_drawing[i]) ||
            bits(a.episodes[i]) != bits(b.episodes[i]) ||
            bits(a.cold_episodes[i]) != bits(b.cold_episodes[i]))
            return i;
    return -1;
}

std::string describe(const ThermalBlock& a, const ThermalBlock& b, int i) {
    std::ostringstream s;
    s.precision(9);
    s << "lane " << i << ": theta " << a.theta_c[i] << " vs " << b.theta_c[i] << ", on " << a.on[i]
      << " vs " << b.on[i] << ", f " << a.hot_fraction[i] << " vs " << b.hot_fraction[i]
      << ", episodes " << a.episodes[i] << " vs " << b.episodes[i] << ", cold "
      << a.cold_episodes[i] << " vs " << b.cold_episodes[i];
    return s.str();
}

const QuarterVolumes& small_p99() {
    static const QuarterVolumes v = [] {
        const Scenario& s = test::paper_scenario();
        const DrawModel model(s, test::paper_inputs().hot_water_share_percent);
        return quarter_volume_p99_l(model, s.seed, 2000);
    }();
    return v;
}

class KernelBitwise : public ::testing::TestWithParam<std::size_t> {};

TEST_P(KernelBitwise, MatchesReferenceEveryMinuteOnRealData) {
    const kernels::Kernel& kernel = kernels::kernel_table()[GetParam()];
    if (!kernel.available())
        GTEST_SKIP() << "kernel '" << kernel.name << "' is not supported on this CPU/OS";
    const Scenario& s = test::paper_scenario();
    const Inputs& in = test::paper_inputs();
    const DrawModel model(s, in.hot_water_share_percent);
    const double delta = s.half_band_c();
    long switches = 0, episodes = 0, cold = 0, combinations = 0;

    for (const EwhClass& c : in.classes)
        for (int month : {2, 8})
            for (const char* zone : {"B", "E"})
                for (const auto& [first, active] : {std::pair{0L, 64}, std::pair{64L, 37}}) {
                    SCOPED_TRACE(testing::Message()
                                 << "class " << c.name << ", month " << month << ", zone " << zone
                                 << ", heaters " << first << "+" << active);
                    ++combinations;
                    const double cold_c = in.cold_water_c[month - 1];
                    const HourlyProfile& ambient = in.ambient_c.at(zone)[month - 1];
                    const double t0min =
                        t0min_c(small_p99(), c.capacity_l, cold_c, s.desired_temp_c);
                    const double setpoints[3] = {s.base_setpoint_c, s.max_temp_c - delta,
                                                 std::min(t0min + delta, s.base_setpoint_c)};
                    std::array<kernels::StepParams, 3> params;
                    for (int oc = 0; oc < 3; ++oc)
                        params[oc] = make_step_params(s, c, cold_c, ambient, setpoints[oc]);

                    const BlockId id{s.seed, subaggregate_type_id(zone, c.name), first, active};
                    const kernels::PhiloxBatchFn ref_philox =
                        kernels::select_kernel("reference").philox_batch;
                    kernels::HouseholdBlock hh, hh_kernel;
                    ThermalBlock initial, initial_kernel;
                    sample_households(s, id, ref_philox, hh, initial);
                    // The kernel's own vectorised generator gives the same households.
                    sample_households(s, id, kernel.philox_batch, hh_kernel, initial_kernel);
                    ASSERT_EQ(
                        std::memcmp(hh.room_min_c, hh_kernel.room_min_c, sizeof hh.room_min_c), 0);
                    ASSERT_EQ(
                        std::memcmp(hh.room_max_c, hh_kernel.room_max_c, sizeof hh.room_max_c), 0);
                    ASSERT_EQ(std::memcmp(hh.cooled, hh_kernel.cooled, sizeof hh.cooled), 0);
                    ASSERT_EQ(hh.active_heaters, active);
                    ASSERT_EQ(hh_kernel.active_heaters, active);
                    ASSERT_EQ(first_difference(initial, initial_kernel, BLOCK_HEATERS), -1);
                    FlowRows flows(model.max_duration_min()),
                        flows_kernel(model.max_duration_min());
                    const std::size_t row_floats =
                        std::size_t(MINUTES_PER_DAY + model.max_duration_min()) * BLOCK_HEATERS;
                    std::array<ThermalBlock, 3> ref, ker, ref_day, ker_day;
                    ref.fill(initial);
                    ker.fill(initial);
                    ref_day.fill(initial);
                    ker_day.fill(initial);
                    for (int day = 0; day < DAYS; ++day) {
                        flows.add_day(model, id, std::uint32_t(day), ref_philox);
                        flows_kernel.add_day(model, id, std::uint32_t(day), kernel.philox_batch);
                        ASSERT_EQ(std::memcmp(flows.data(), flows_kernel.data(),
                                              row_floats * sizeof(float)),
                                  0)
                            << "draws of day " << day << " differ with the kernel's generator";
                        const bool measured = day == DAYS - 1;  // day 0 is warm-up
                        for (int oc = 0; oc < 3; ++oc) {
                            std::array<std::int32_t, MINUTES_PER_DAY> n_ref{}, n_ker{};
                            for (int m = 0; m < MINUTES_PER_DAY; ++m) {
                                const float on_before = ref[oc].on[0];
                                kernels::step_block_reference(
                                    params[oc], hh, ref[oc], flows.data(),
                                    {m, m + 1, measured ? n_ref.data() : nullptr});
                                kernel.step_block(params[oc], hh, ker[oc], flows.data(),
                                                  {m, m + 1, measured ? n_ker.data() : nullptr});
                                switches += ref[oc].on[0] != on_before;
                                const int lane = first_difference(ref[oc], ker[oc], active);
                                if (lane >= 0 || n_ref[m] != n_ker[m]) {
                                    ADD_FAILURE()
                                        << kernel.name << " differs from reference: OC "
                                        << OC_NAMES[oc] << ", day " << day << ", minute " << m
                                        << ", on_count " << n_ref[m] << " vs " << n_ker[m]
                                        << (lane >= 0 ? ", " + describe(ref[oc], ker[oc], lane)
                                                      : std::string());
                                    return;
                                }
                            }
                            // The same day in one call: state kept in registers throughout.
                            std::array<std::int32_t, MINUTES_PER_DAY> d_ref{}, d_ker{};
                            kernels::step_block_reference(
                                params[oc], hh, ref_day[oc], flows.data(),
                                {0, MINUTES_PER_DAY, measured ? d_ref.data() : nullptr});
                            kernel.step_block(
                                params[oc], hh, ker_day[oc], flows.data(),
                                {0, MINUTES_PER_DAY, measured ? d_ker.data() : nullptr});
                            const int a = first_difference(ref_day[oc], ker_day[oc], active);
                            const int b = first_difference(ref_day[oc], ref[oc], active);
                            ASSERT_EQ(a, -1)
                                << "whole-day call, OC " << OC_NAMES[oc] << ", day " << day << ": "
                                << describe(ref_day[oc], ker_day[oc], a);
                            ASSERT_EQ(b, -1)
                                << "whole-day vs minute calls, OC " << OC_NAMES[oc] << ", day "
                                << day << ": " << describe(ref_day[oc], ref[oc], b);
                            ASSERT_EQ(d_ref, d_ker);
                            ASSERT_EQ(d_ref, n_ref);
                        }
                        flows.next_day();
                        flows_kernel.next_day();
                    }
                    for (int oc = 0; oc < 3; ++oc)
                        for (int i = 0; i < active; ++i) {
                            episodes += long(ref[oc].episodes[i]);
                            cold += long(ref[oc].cold_episodes[i]);
                        }
                }
    // The data exercised what matters: thermostat switches and withdrawal episodes.
    EXPECT_EQ(combinations, 24);
    EXPECT_GT(switches, 100);
    EXPECT_GT(episodes, 1000);
    RecordProperty("cold_episodes", int(cold));
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelBitwise, test::every_kernel(), test::kernel_name);

}  // namespace
}  // namespace ewhflex
